//! `sweep report DIR` for a definition with `bed_age`: `sweep aggregate` prints and stores
//! the windows of bed age, `sweep plot` draws `bed_age_<e>`, and the report has a Bed age
//! section with the figure, a row per window and a row per decay form; without `bed_age`,
//! none of them.

#[path = "support.rs"]
mod support;
use scraper::{Html, Selector};
use support::*;
use sweep::report::html::pm;

fn sel(s: &str) -> Selector {
    Selector::parse(s).unwrap()
}

fn text_of(e: scraper::ElementRef) -> String {
    e.text().collect::<String>()
}

#[test]
fn windows_of_bed_age_are_stored_drawn_and_reported_in_their_section() {
    let d = scratch("report-bed-age");
    let text = tiny_def("aged", 3.0, &[1.0, 8.0], &[], 2).replacen(
        '{',
        r#"{"bed_age": {"windows": [0, 1, 2, 3]}, "#,
        1,
    );
    let out = run_definition(&d, "aged", &text, "out");
    let table = ok(sweep().arg("aggregate").arg(&out));
    assert!(table.contains("bed age (fresh runs; "), "{table}");
    assert!(table.contains("    (2, 3] t0: "), "{table}");
    let summary = sweep::store::read_summary(&out.join("summary.h5")).unwrap();
    let t = summary.bed_age.as_ref().expect("bed_age tables");
    // One row per u* and window, three forms per u*.
    assert_eq!(t.windows.len(), 2 * 3);
    assert_eq!(t.fits.len(), 2 * 3);
    assert!(t.windows.iter().all(|w| w.n_seeds == 2), "{:?}", t.windows);
    ok(sweep().arg("report").arg(&out));
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    let doc = Html::parse_document(&page);
    assert!(doc.errors.is_empty(), "HTML parse errors: {:?}", doc.errors);
    assert_eq!(doc.select(&sel("nav a[href=\"#bed-age\"]")).count(), 1);
    assert_eq!(doc.select(&sel("h2#bed-age")).count(), 1);
    // The figure is in the section (once on the page), before the next section.
    assert_eq!(doc.select(&sel("figure#fig-bed_age_log")).count(), 1);
    let section = page.split("<h2 id=\"bed-age\">").nth(1).unwrap();
    let section = section.split("<h2 ").next().unwrap();
    assert!(section.contains("id=\"fig-bed_age_log\""));
    assert!(out.join("plots/bed_age_log.svg").exists());
    // The windows' table: a row per u* and window, q as mean ± its error.
    let rows: Vec<Vec<String>> = doc
        .select(&sel("table.bed-age tbody tr"))
        .map(|tr| tr.select(&sel("td")).map(text_of).collect())
        .collect();
    assert_eq!(rows.len(), t.windows.len());
    for (r, w) in rows.iter().zip(&t.windows) {
        assert_eq!(r[1], format!("({}, {}]", w.age_lo, w.age_hi));
        assert_eq!(r[3], format!("{}/{}", w.n_moving, w.n_seeds));
        assert_eq!(r[4], pm(w.q_mean, w.q_sem));
    }
    let fits = doc.select(&sel("table.bed-age-fits tbody tr")).count();
    assert_eq!(fits, t.fits.len());

    // The section dropped from the definition (analysis only: `--extend` takes it, no job
    // added): no tables in the summary, no section, link or figure in the report.
    let plain = write(
        &d,
        "plain.json",
        &tiny_def("aged", 3.0, &[1.0, 8.0], &[], 2),
    );
    ok(sweep()
        .arg("prepare")
        .arg(&plain)
        .arg("--out")
        .arg(&out)
        .arg("--extend"));
    ok(sweep().arg("aggregate").arg(&out));
    let summary = sweep::store::read_summary(&out.join("summary.h5")).unwrap();
    assert!(summary.bed_age.is_none());
    std::fs::remove_dir_all(out.join("plots")).unwrap();
    ok(sweep().arg("report").arg(&out));
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    let doc = Html::parse_document(&page);
    assert_eq!(
        doc.select(&sel("#bed-age, a[href=\"#bed-age\"]")).count(),
        0
    );
    assert_eq!(
        doc.select(&sel("table.bed-age, table.bed-age-fits"))
            .count(),
        0
    );
    assert!(!out.join("plots/bed_age_log.svg").exists());
}
