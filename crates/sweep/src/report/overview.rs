//! The Overview section: the sweep's reading of the model, whether fluid feedback was on
//! (and with what parameters), its jobs and their states,
//! wall time and provenance (fingerprint, engine version, the commits that ran the jobs
//! and wrote the page).

use super::html::{esc, num};
use super::Page;
use crate::results::status::JobState;
use sediment_core::scenario::{DragLaw, Profile};
use sediment_core::Scenario;
use std::collections::BTreeSet;
use std::fmt::Write;

impl Page<'_> {
    pub(super) fn overview(&self, b: &mut String) {
        let s = self.summary;
        let count = |st: JobState| self.statuses.iter().filter(|j| j.state == st).count();
        let states = [
            JobState::Done,
            JobState::Interrupted,
            JobState::Failed,
            JobState::Pending,
        ]
        .iter()
        .filter(|&&st| count(st) > 0)
        .map(|&st| format!("{} {}", count(st), st.name()))
        .collect::<Vec<_>>()
        .join(", ");
        let wall: f64 = s.jobs.wall_seconds.iter().filter(|w| w.is_finite()).sum();
        let distinct = |v: &[String]| {
            let set: BTreeSet<&str> = v.iter().map(String::as_str).collect();
            set.into_iter().collect::<Vec<_>>().join(", ")
        };
        b.push_str("<h2 id=\"overview\">Overview</h2>\n<dl class=\"facts\">\n");
        let mut fact = |k: &str, v: String| {
            let _ = writeln!(b, "<dt>{}</dt><dd>{v}</dd>", esc(k));
        };
        let readings: BTreeSet<String> = self
            .expanded
            .jobs
            .iter()
            .map(|j| reading(&j.scenario))
            .collect();
        fact(
            "reading",
            readings
                .iter()
                .map(|r| esc(r))
                .collect::<Vec<_>>()
                .join("<br>"),
        );
        let feedback: BTreeSet<String> = self
            .expanded
            .jobs
            .iter()
            .map(|j| super::fluid::feedback_fact(&j.scenario))
            .collect();
        fact(
            "fluid feedback",
            feedback
                .iter()
                .map(|r| esc(r))
                .collect::<Vec<_>>()
                .join("<br>"),
        );
        fact(
            "jobs",
            format!("{} in the sweep: {}", s.jobs_total, esc(&states)),
        );
        fact(
            "wall time",
            format!(
                "{} s summed over the {} finished jobs ({} h of one core)",
                num(wall),
                s.jobs.job_id.len(),
                num(wall / 3600.0)
            ),
        );
        fact(
            "fingerprint",
            format!("<code>{}</code>", esc(&s.fingerprint)),
        );
        fact(
            "engine version",
            format!("<code>{}</code>", esc(&distinct(&s.jobs.engine_version))),
        );
        fact(
            "git commit",
            format!(
                "<code>{}</code> (of the jobs' runs)",
                esc(&distinct(&s.jobs.git_commit))
            ),
        );
        fact(
            "report written by",
            format!(
                "<code>sweep {}</code>, git commit <code>{}</code>, from <code>summary.h5</code>",
                esc(env!("CARGO_PKG_VERSION")),
                esc(crate::execute::runner::GIT_COMMIT)
            ),
        );
        b.push_str("</dl>\n");
        let missing = s.jobs_total as usize - s.jobs.job_id.len();
        if missing > 0 {
            let _ = writeln!(
                b,
                "<p class=\"note\">{missing} of {} jobs are not finished and are left out of every table and figure below.</p>",
                s.jobs_total
            );
        }
    }
}

/// The reading of docs/model.md's open choices a job's scenario makes, in words: the profile
/// with κ and y0 (the logarithm's base) and the drag law with its magnitude, so that two
/// reports of one profile under two readings are never confused.
pub fn reading(s: &Scenario) -> String {
    let f = &s.fluid;
    let profile = match f.profile {
        Profile::Log => {
            let base = if (f.kappa - 0.4).abs() < 1e-9 {
                "the natural log"
            } else if (f.kappa - 0.4 * std::f64::consts::LN_10).abs() < 1e-3 {
                "the base-10 reading, 0.4 ln 10"
            } else {
                "set by the sweep"
            };
            format!(
                "log profile, κ = {} ({base}), y0 = {}",
                num(f.kappa),
                num(f.y0)
            )
        }
        Profile::Parabolic => format!("parabolic profile, y0 = {}", num(f.y0)),
    };
    let d = &s.drag;
    let drag = match s.drag_law() {
        DragLaw::Quadratic => format!("quadratic drag, C_D ρ_f/ρ_p = {}", num(d.cd_rho)),
        DragLaw::Linear => format!("linear drag, γ = {}", num(d.gamma)),
        DragLaw::Empirical => format!(
            "empirical drag ({}), ρ_f/ρ_p = {}, ν = {}",
            d.resolved_cd_model().map_or("?", |m| m.name()),
            num(d.resolved_density_ratio()),
            num(d.resolved_viscosity())
        ),
        DragLaw::None => "no drag".to_string(),
    };
    format!("{profile}; {drag}")
}
