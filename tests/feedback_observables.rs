//! A tiny sweep with fluid feedback on (`fluid.feedback`) writes the fluid under feedback
//! to its job files (`fluid`) and its summary (`ensemble/<e>/fluid_*`), `sweep aggregate`
//! prints the surface speed and the grains' share per u*, `sweep plot` draws
//! `fluid_profile_<e>` and `fluid_surface_<e>`, and the report's overview says feedback was
//! on and has a Fluid feedback section with both figures; the opt-in Owen law is fitted
//! where the definition names it. With feedback off none of it appears and the overview
//! says off.

#[path = "support.rs"]
mod support;
use scraper::{Html, Selector};
use support::*;

fn sel(s: &str) -> Selector {
    Selector::parse(s).unwrap()
}

/// The overview's fact named `key`, as text.
fn fact(doc: &Html, key: &str) -> String {
    let dts: Vec<_> = doc.select(&sel("dl.facts dt")).collect();
    let dds: Vec<_> = doc.select(&sel("dl.facts dd")).collect();
    let i = dts
        .iter()
        .position(|dt| dt.text().collect::<String>() == key)
        .unwrap_or_else(|| panic!("no fact {key}"));
    dds[i].text().collect()
}

/// The tiny sweep with feedback on at its defaults, and Owen's law named in `fits`.
fn fed_back(name: &str) -> String {
    tiny_def(name, 3.0, &[2.0, 5.0, 10.0], &[], 2)
        .replacen(r#""base": {"#, r#""base": {"fluid": {"feedback": {}}, "#, 1)
        .replacen('{', r#"{"fits": {"owen": {}}, "#, 1)
}

#[test]
fn with_feedback_on_the_fluid_is_stored_printed_drawn_and_reported() {
    let d = scratch("feedback-on");
    let out = run_definition(&d, "fed", &fed_back("fed"), "out");
    // The job files: the fluid group, its profile monotone and never above the fixed one,
    // the surface speed below the fixed profile's at the same height, the share in [0, 1].
    let jobs = job_files(&out);
    assert_eq!(jobs.len(), 6);
    for job in &jobs {
        let r = sweep::store::read_job(job).unwrap();
        let f = r.fluid.as_ref().expect("a fluid group with feedback on");
        assert_eq!(
            f.y.len(),
            8,
            "the profiles' 8 bin edges above y0: {:?}",
            f.y
        );
        assert!(f.duration > 0.0);
        assert_eq!(f.density_ratio, 0.168);
        assert!((f.drag_coefficient - 0.0667 / 0.168).abs() < 1e-12);
        for k in 0..f.y.len() {
            assert!(f.u[k] <= f.u_fixed[k] * (1.0 + 1e-12), "{k}: {f:?}");
            // Within [0, τ] (τ_f's mean over samples rounds where it equals τ).
            assert!(
                f.tau_f[k] >= 0.0 && f.tau_f[k] <= f.tau[k] * (1.0 + 1e-12),
                "{k}: {f:?}"
            );
            if k > 0 {
                assert!(f.u[k] >= f.u[k - 1], "{k}: {f:?}");
            }
        }
        assert!(
            f.surface_u < f.surface_u_fixed,
            "{}: u_f(y_s) {} against the fixed {}",
            r.meta.u_star,
            f.surface_u,
            f.surface_u_fixed
        );
        assert!((0.0..=1.0).contains(&f.grain_share), "{f:?}");
        assert!(f.surface_height > 0.5 && f.surface_height < 8.0, "{f:?}");
    }
    let table = ok(sweep().arg("aggregate").arg(&out));
    assert!(
        table.contains("fluid feedback (rho_f/rho_p = 0.168, C_D = 0.3970, T_f = 1 t0, dy = 0.05 l0), at the bed surface y_s:"),
        "{table}"
    );
    let summary = sweep::store::read_summary(&out.join("summary.h5")).unwrap();
    let e = &summary.ensembles[0];
    let f = &e.fluid;
    assert!(f.measured());
    assert_eq!(f.y.len(), 8);
    assert_eq!(f.u.len(), 3 * 8);
    assert_eq!(f.surface_u.len(), 3);
    for i in 0..3 {
        assert!(f.surface_u[i] < f.surface_u_fixed[i], "{f:?}");
        assert!((0.0..=1.0).contains(&f.grain_share[i]), "{f:?}");
        // The printed line of each u*.
        let line = format!(
            "{:>8}  {:>8.3}  {:>10.4}",
            e.u_star[i], f.surface_height[i], f.surface_u[i]
        );
        assert!(table.contains(&line), "{line:?} not in\n{table}");
    }
    // Owen's law, opt-in, is fitted here because the definition names it.
    assert!(table.contains("owen"), "{table}");
    assert!(summary.fits.iter().any(|r| r.law == "owen"));

    ok(sweep().arg("plot").arg(&out));
    for stem in ["fluid_profile_log", "fluid_surface_log"] {
        let svg = std::fs::read_to_string(out.join(format!("plots/{stem}.svg"))).unwrap();
        assert!(svg.contains("<svg"), "{stem}");
    }
    ok(sweep().arg("report").arg(&out));
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    let doc = Html::parse_document(&page);
    assert!(doc.errors.is_empty(), "HTML parse errors: {:?}", doc.errors);
    let on = fact(&doc, "fluid feedback");
    assert!(
        on.starts_with("on: ρ_f/ρ_p = 0.168, C_D = 0.397") && on.contains("T_f = 1 t0"),
        "{on}"
    );
    assert_eq!(doc.select(&sel("nav a[href=\"#fluid\"]")).count(), 1);
    let section = page.split("<h2 id=\"fluid\">").nth(1).expect("the section");
    let section = section.split("<h2 ").next().unwrap();
    for stem in ["fluid_profile_log", "fluid_surface_log"] {
        assert!(section.contains(&format!("id=\"fig-{stem}\"")), "{stem}");
        // Once on the page: in its section, not again under Figures.
        assert_eq!(doc.select(&sel(&format!("figure#fig-{stem}"))).count(), 1);
    }
    assert_eq!(doc.select(&sel("table.fluid tbody tr")).count(), 3);
}

#[test]
fn with_feedback_off_nothing_of_it_appears_and_the_report_says_off() {
    let d = scratch("feedback-off");
    let text = tiny_def("plain", 2.0, &[2.0, 5.0, 10.0], &[], 1);
    let out = run_definition(&d, "plain", &text, "out");
    for job in job_files(&out) {
        let r = sweep::store::read_job(&job).unwrap();
        assert!(r.fluid.is_none());
        let objects = sweep::store::objects(&job).unwrap();
        assert!(!objects.iter().any(|(g, _, _)| g == "fluid"), "{objects:?}");
    }
    let table = ok(sweep().arg("aggregate").arg(&out));
    assert!(!table.contains("fluid feedback"), "{table}");
    // Opt-in laws are not fitted where the definition does not name them.
    for law in ["owen", "kawamura", "lettau"] {
        assert!(!table.contains(law), "{law}: {table}");
    }
    let summary_path = out.join("summary.h5");
    let summary = sweep::store::read_summary(&summary_path).unwrap();
    assert!(!summary.ensembles[0].fluid.measured());
    assert!(summary
        .fits
        .iter()
        .all(|f| !["owen", "kawamura", "lettau"].contains(&f.law.as_str())));
    let objects = sweep::store::objects(&summary_path).unwrap();
    assert!(
        !objects.iter().any(|(_, n, _)| n.starts_with("fluid_")),
        "{objects:?}"
    );
    ok(sweep().arg("plot").arg(&out));
    assert!(!out.join("plots/fluid_profile_log.svg").exists());
    assert!(!out.join("plots/fluid_surface_log.svg").exists());
    ok(sweep().arg("report").arg(&out));
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    let doc = Html::parse_document(&page);
    assert!(fact(&doc, "fluid feedback").starts_with("off"), "{page}");
    assert_eq!(
        doc.select(&sel("#fluid, a[href=\"#fluid\"], table.fluid"))
            .count(),
        0
    );
}
