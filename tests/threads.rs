//! Thread-count independence: the same sweep run with 1 and with 2 worker threads gives
//! identical job files: every dataset and attribute equal bit for bit except
//! `wall_seconds` (see `sweep::store::dump`).

#[path = "support.rs"]
mod support;
use support::*;

#[test]
fn one_and_two_threads_give_identical_job_files() {
    let d = scratch("threads");
    let def = write(&d, "t.json", &tiny_def("t", 1.5, &[2.0, 5.0], &[0.5], 2));
    let (one, two) = (d.join("one"), d.join("two"));
    ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&one)
        .args(["--threads", "1"]));
    ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&two)
        .args(["--threads", "2"]));
    let a = job_files(&one);
    let b = job_files(&two);
    assert_eq!(a.len(), 6);
    assert_eq!(
        a.iter()
            .map(|p| p.file_name().unwrap().to_owned())
            .collect::<Vec<_>>(),
        b.iter()
            .map(|p| p.file_name().unwrap().to_owned())
            .collect::<Vec<_>>()
    );
    for (x, y) in a.iter().zip(&b) {
        let dx = sweep::store::dump(x, &["wall_seconds"]).unwrap();
        let dy = sweep::store::dump(y, &["wall_seconds"]).unwrap();
        assert_eq!(dx, dy, "{} differs", x.display());
    }
}
