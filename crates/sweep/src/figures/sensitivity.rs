//! `sensitivity_<profile>`: for a profile with several ensembles (a `vary` sweep), each
//! ensemble's headline figures (`headline` in summary.h5), a panel per figure: threshold,
//! b, n, q at the two reference u*, their ratio, the hop onsets. The base (or first)
//! ensemble is on top, with a guide at its value in every panel.
//!
//! Owns which numbers go into the panels; the drawing is [`dot_panels`].

use super::draw::dot_panels;
use crate::define::expand::{label_choices, label_profile};
use crate::store::{headline_col as col, HeadlineRow};
use std::path::{Path, PathBuf};

/// Stem prefix of the figures in `DIR/plots/` (`sensitivity_<profile>`).
pub const PREFIX: &str = "sensitivity_";

/// `sensitivity_<profile>`: the headline figures of every ensemble of a profile that has
/// more than one, a panel per figure, the base (or first) ensemble on top with a guide
/// at its value.
pub fn figures(out: &Path, rows: &[HeadlineRow]) -> anyhow::Result<Vec<PathBuf>> {
    let mut profiles: Vec<&str> = rows.iter().map(|r| label_profile(&r.ensemble)).collect();
    profiles.dedup();
    let mut stems = Vec::new();
    for profile in profiles {
        let mut mine: Vec<&HeadlineRow> = rows
            .iter()
            .filter(|r| label_profile(&r.ensemble) == profile)
            .collect();
        if mine.len() < 2 {
            continue;
        }
        // The base ensemble first: the guide of every panel is its value.
        mine.sort_by_key(|r| r.ensemble != profile);
        let labels: Vec<String> = mine.iter().map(|r| choice_label(&r.ensemble)).collect();
        let stem = out.join(format!("{PREFIX}{profile}"));
        let title = format!("What each choice does: {profile} profile, one change at a time");
        dot_panels::dot_panels(&stem, &title, &labels, &sensitivity_panels(&mine), 4)?;
        stems.push(stem);
    }
    Ok(stems)
}

/// An ensemble's label without its profile, JSON punctuation dropped: `drag.cd_rho=0.2`,
/// `drag=law:empirical,density_ratio:0.377`; the profile alone reads `base`.
pub fn choice_label(ensemble: &str) -> String {
    match label_choices(ensemble) {
        None => "base".into(),
        Some(rest) => rest.replace(['"', '{', '}'], "").replace(';', ", "),
    }
}

fn sensitivity_panels(rows: &[&HeadlineRow]) -> Vec<dot_panels::Panel> {
    let series = |label: &str, at: usize| dot_panels::DotSeries {
        label: label.into(),
        value: rows.iter().map(|r| r.values[at]).collect(),
        err: rows.iter().map(|r| r.values[at + 1]).collect(),
    };
    let (middle, half): (Vec<f64>, Vec<f64>) = rows
        .iter()
        .map(|r| bracket(r.values[col::LAST_RESTING], r.values[col::FIRST_MOVING]))
        .unzip();
    let bracket = dot_panels::DotSeries {
        label: "grid: last resting to first moving".into(),
        value: middle,
        err: half,
    };
    let at = |k: usize| rows.first().map_or(f64::NAN, |r| r.values[k]);
    let panel = |title: String, series| dot_panels::Panel { title, series };
    vec![
        panel(
            "threshold u*".into(),
            vec![
                bracket,
                series("shifted quadratic u_t", col::U_T_SHIFTED),
                series("power law u_t", col::U_T_POWER),
            ],
        ),
        panel(
            "shifted quadratic b".into(),
            vec![series("b", col::B_SHIFTED)],
        ),
        panel(
            "power-law exponent n".into(),
            vec![series("n", col::N_POWER)],
        ),
        panel(
            format!("q_sat at u* = {}", at(col::Q_LOW)),
            vec![series("q", col::Q_LOW + 1)],
        ),
        panel(
            format!("q_sat at u* = {}", at(col::Q_HIGH)),
            vec![series("q", col::Q_HIGH + 1)],
        ),
        panel(
            format!("q({}) / q({})", at(col::Q_HIGH), at(col::Q_LOW)),
            vec![series("ratio", col::Q_RATIO)],
        ),
        panel(
            "hop saltation onset u*".into(),
            vec![
                series("by flux", col::HOP_ONSET),
                series("by number", col::HOP_ONSET_BY_NUMBER),
            ],
        ),
    ]
}

/// Middle and half-width of the grid bracket [last resting, first moving]; the first
/// moving u* alone when nothing below it rests.
fn bracket(resting: f64, moving: f64) -> (f64, f64) {
    if resting.is_finite() {
        ((resting + moving) / 2.0, (moving - resting) / 2.0)
    } else {
        (moving, f64::NAN)
    }
}
