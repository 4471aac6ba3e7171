use super::fits::{fit_guarded, fit_record};
use super::table::fit_line;
use super::FitAttempt;
use crate::define::FitRange;
use crate::laws::Law;

#[test]
fn the_table_marks_a_fit_that_is_no_result_and_says_why() {
    // The quick sweep's grid, at rest at u* = 1: the cubic passes through the four
    // moving points, the power law reaches below still fluid.
    let u = [1.0, 2.0, 4.0, 8.0, 16.0];
    let truth = [0.05, 1.2, 1.0, 2.0];
    let q: Vec<f64> = u.iter().map(|&u| Law::Cubic.eval(&truth, u)).collect();
    let s: Vec<f64> = q.iter().map(|q| 0.05 * q + 1e-3).collect();
    let attempt = |law: Law, q: &[f64], s: &[f64]| FitAttempt {
        ensemble: "log".into(),
        law,
        range: FitRange::default(),
        result: fit_guarded(law, &u, q, s),
    };
    let cubic = fit_line(&attempt(Law::Cubic, &q, &s));
    let lines: Vec<&str> = cubic.lines().collect();
    assert_eq!(lines.len(), 2, "{cubic}");
    assert!(lines[0].trim_start().starts_with("cubic"), "{cubic}");
    assert!(
        lines[1].contains("FLAGGED, not a result: 4 points above u_t for 4 parameters"),
        "{cubic}"
    );
    let quadratic = fit_line(&attempt(Law::Quadratic, &q, &s));
    assert!(!quadratic.contains("FLAGGED"), "{quadratic}");
    // And the record keeps the reason, an empty one for a result.
    let rec = fit_record(&attempt(Law::Cubic, &q, &s)).unwrap();
    assert!(rec.flagged() && rec.flag.unwrap().starts_with("4 points above u_t"));
    let rec = fit_record(&attempt(Law::Quadratic, &q, &s)).unwrap();
    assert_eq!(rec.flag.as_deref(), Some(""));
}
