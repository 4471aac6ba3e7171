use super::fit::fit_forms;
use super::*;
use crate::decay::DecayForm;
use crate::store::BedAgeWindow;

/// Two seeds sampled at t = 0 … 6, windows (0, 2] and (2, 6]: the numbers by hand.
fn two_seeds() -> [AgeSeries; 2] {
    let t: Vec<f64> = (0..7).map(f64::from).collect();
    let seed = |q: [f64; 7], seg: [f64; 7], surface: [f64; 7]| AgeSeries {
        t: t.clone(),
        q: q.to_vec(),
        segregation_t: t.clone(),
        segregation: seg.to_vec(),
        bed_t: t.clone(),
        bed_surface: surface.to_vec(),
        grain_area: 8.0,
        width: 2.0,
    };
    [
        seed(
            [9.0, 1.0, 3.0, 0.0, 2.0, 4.0, 6.0],
            [0.0, 0.5, 0.7, 1.0, 1.0, 1.0, f64::NAN],
            [5.0, 4.0, 5.0, 5.0, 5.0, 5.0, 5.0],
        ),
        seed(
            [9.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.02],
            [0.0, 0.1, 0.3, 0.2, 0.2, 0.2, 0.2],
            [5.0, 5.0, 5.0, 4.0, 4.0, 4.0, 4.0],
        ),
    ]
}

#[test]
fn window_means_are_the_seeds_means_of_their_samples_in_the_window() {
    let seeds = two_seeds();
    let refs: Vec<&AgeSeries> = seeds.iter().collect();
    // (0, 2]: samples t = 1, 2. Seed 0: q 2, segregation 0.6, φ = 8/(2·4), 8/(2·5) → 0.9.
    // Seed 1: q 0, segregation 0.2, φ 0.8.
    let w = window_row("log", 1.5, 0.0, 2.0, &refs);
    assert_eq!((w.age_lo, w.age_hi, w.age_mean), (0.0, 2.0, 1.5));
    assert_eq!((w.n_seeds, w.n_moving), (2, 1));
    assert_eq!(w.q_mean, 1.0);
    // The sample sd of {2, 0} is √2; over √2 seeds: 1.
    assert!((w.q_sem - 1.0).abs() < 1e-15, "{}", w.q_sem);
    assert!((w.segregation_mean - 0.4).abs() < 1e-15);
    assert!((w.segregation_sem - 0.2).abs() < 1e-15);
    assert!((w.phi_mean - 0.85).abs() < 1e-15);
    assert!((w.phi_sem - 0.05).abs() < 1e-15);
    // (2, 6]: t = 3 … 6. Seed 0: q 3, segregation 1 (its NaN sample left out), φ 0.8.
    // Seed 1: q 0.005 (moving only above 0.01), segregation 0.2, φ 1.
    let w = window_row("log", 1.5, 2.0, 6.0, &refs);
    assert_eq!((w.age_mean, w.n_seeds, w.n_moving), (4.5, 2, 1));
    assert!((w.q_mean - 1.5025).abs() < 1e-15, "{}", w.q_mean);
    assert!((w.segregation_mean - 0.6).abs() < 1e-15);
    assert!((w.phi_mean - 0.9).abs() < 1e-15);
    // A window past every run's end has no seed and no numbers.
    let w = window_row("log", 1.5, 6.0, 9.0, &refs);
    assert_eq!(w.n_seeds, 0);
    assert!(w.q_mean.is_nan() && w.q_sem.is_nan());
}

#[test]
fn a_file_without_segregation_or_final_bed_gives_nan_there_and_q_still() {
    let [mut s, _] = two_seeds();
    s.segregation = Vec::new();
    s.segregation_t = Vec::new();
    s.grain_area = f64::NAN;
    let w = window_row("log", 1.5, 0.0, 2.0, &[&s, &s]);
    assert_eq!(w.q_mean, 2.0);
    assert_eq!(w.q_sem, 0.0);
    assert!(w.segregation_mean.is_nan() && w.phi_mean.is_nan());
}

/// Windows at the ages of the committed aging sweep with q of `form` at `p` exactly.
fn noiseless(form: DecayForm, p: &[f64]) -> Vec<BedAgeWindow> {
    let ages = [20.05, 70.05, 150.05, 250.05, 350.05, 450.05];
    ages.iter()
        .map(|&t| BedAgeWindow {
            ensemble: "log".into(),
            u_star: 2.0,
            age_lo: t - 20.0,
            age_hi: t + 20.0,
            age_mean: t,
            n_seeds: 5,
            n_moving: 5,
            q_mean: form.eval(p, t),
            q_sem: 0.1 + 0.001 * t,
            segregation_mean: f64::NAN,
            segregation_sem: f64::NAN,
            phi_mean: f64::NAN,
            phi_sem: f64::NAN,
        })
        .collect()
}

#[test]
fn each_form_is_recovered_from_noiseless_windows_and_preferred() {
    let truths: [(DecayForm, &[f64]); 3] = [
        (DecayForm::Exponential, &[10.56, 1.7, 113.0]),
        (DecayForm::Power, &[6.67, 0.1234]),
        (DecayForm::Logarithmic, &[5.77, 0.53]),
    ];
    for (form, p) in truths {
        let fits = fit_forms("log", 2.0, &noiseless(form, p), 500.0);
        assert_eq!(fits.len(), 3);
        let f = fits.iter().find(|f| f.form == form.name()).unwrap();
        assert!(f.fitted(), "{f:?}");
        for (got, want) in f.values.iter().zip(p) {
            assert!(
                (got - want).abs() < 1e-6 * want.abs(),
                "{form:?}: {:?}",
                f.values
            );
        }
        assert!(f.chi2 < 1e-12, "{form:?}: chi2 {}", f.chi2);
        assert_eq!((f.n_points, f.dof), (6, 6 - p.len() as u64));
        assert!(f.stderr.iter().all(|e| e.is_finite() && *e > 0.0), "{f:?}");
        assert!(f.note.is_empty(), "{}", f.note);
        assert!(f.preferred, "{form:?} not preferred: {fits:?}");
        assert_eq!(fits.iter().filter(|f| f.preferred).count(), 1);
    }
}

#[test]
fn a_bed_at_rest_or_too_few_windows_is_not_fitted_and_says_why() {
    let mut rest = noiseless(DecayForm::Logarithmic, &[0.0, 0.0]);
    for w in &mut rest {
        w.n_moving = 0;
        w.q_sem = 0.0;
    }
    for f in fit_forms("log", 1.35, &rest, 500.0) {
        assert!(!f.fitted() && !f.preferred && f.chi2.is_nan());
        assert!(f.note.starts_with("bed at rest"), "{}", f.note);
    }
    let three = &noiseless(DecayForm::Power, &[6.0, 0.2])[..3];
    let fits = fit_forms("log", 2.0, three, 500.0);
    assert!(
        !fits[0].fitted(),
        "three windows for the exponential's three parameters"
    );
    assert!(
        fits[0].note.contains("no degree of freedom"),
        "{}",
        fits[0].note
    );
    assert!(fits[1].fitted() && fits[2].fitted());
}

#[test]
fn a_nonlinear_parameter_beyond_its_scan_is_flagged() {
    // q rising with age: the power law's best p is 0, the scan's end.
    let rising = noiseless(DecayForm::Logarithmic, &[1.0, -0.5]);
    let fits = fit_forms("log", 2.0, &rising, 500.0);
    assert!(
        fits[1]
            .note
            .starts_with("p at the end of its scan (0 to 2)"),
        "{}",
        fits[1].note
    );
}

#[test]
fn the_tables_hold_a_row_per_window_and_form_in_order() {
    let def = BedAge {
        windows: vec![0.0, 2.0, 6.0],
    };
    let [a, b] = two_seeds();
    let points = vec![
        (
            "log".to_string(),
            (1.5, vec![(1, b.clone()), (0, a.clone())]),
        ),
        ("log".to_string(), (2.0, vec![(0, a), (1, b)])),
    ];
    let t = tables_of(&def, points.into_iter());
    assert_eq!(t.moving_q, MOVING);
    let keys: Vec<(f64, f64)> = t.windows.iter().map(|w| (w.u_star, w.age_lo)).collect();
    assert_eq!(keys, [(1.5, 0.0), (1.5, 2.0), (2.0, 0.0), (2.0, 2.0)]);
    // The seeds in seed-index order whatever order they came in.
    let mut same = t.windows[2].clone();
    same.u_star = 1.5;
    assert_eq!(t.windows[0], same);
    let forms: Vec<&str> = t.fits.iter().map(|f| f.form.as_str()).collect();
    assert_eq!(forms, ["exponential", "power", "logarithmic"].repeat(2));
}
