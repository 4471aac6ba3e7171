use super::*;

const DT: f64 = 0.5;

/// Instants 0, 0.5, …, (n − 1) × 0.5 (exact in binary) and q = 0 at each.
fn sleeping(n: usize) -> (Vec<f64>, Vec<f64>) {
    ((0..n).map(|i| i as f64 * DT).collect(), vec![0.0; n])
}

/// The rule with its defaults (k 5, floor 0.02, settle 5 t0).
fn rule() -> BurstRule {
    BurstRule::default()
}

/// A sleeping bed over 30 t0: the settling collapse (q = 10 up to t = 5, the settle
/// time itself included), three bursts of known length and height, the last reaching
/// the end, and one excursion below the floor.
fn three_blocks() -> (Vec<f64>, Vec<f64>) {
    let (t, mut q) = sleeping(61);
    for (range, h) in [
        (2..=10, 10.0),
        (14..=16, 2.0),
        (30..=34, 1.0),
        (57..=60, 4.0),
    ] {
        for i in range {
            q[i] = h;
        }
    }
    q[40] = 0.015;
    (t, q)
}

#[test]
fn known_blocks_on_a_sleeping_bed_are_found_exactly() {
    let (t, q) = three_blocks();
    let b = detect(&t, &q, DT, &rule());
    // Samples at t = 5.5 … 30: 50, 25 t0.
    assert_eq!((b.samples, b.time), (50, 25.0));
    // No noise: the floor decides.
    assert_eq!((b.median, b.sd, b.threshold), (0.0, 0.0, 0.02));
    let got: Vec<(f64, usize, f64, f64, bool)> = b
        .bursts
        .iter()
        .map(|x| (x.start, x.samples, x.duration, x.flux, x.censored))
        .collect();
    assert_eq!(
        got,
        [
            (6.5, 3, 1.5, 3.0, false),
            (14.5, 5, 2.5, 2.5, false),
            (28.0, 4, 2.0, 8.0, true),
        ]
    );
    assert_eq!(b.waiting_times(), [8.0, 13.5]);
    assert_eq!(b.rate(), 3.0 / 25.0);
    assert_eq!(b.mean_duration(), 2.0);
    assert_eq!(b.time_fraction(), 12.0 / 50.0);
    // 3 + 2.5 + 8 l0² in bursts over 25 t0; the sub-floor sample is not a burst's.
    assert_eq!(b.burst_flux(), 13.5 / 25.0);
    assert!(b.intermittent() && b.censored());
}

#[test]
fn samples_up_to_the_settle_time_are_left_out() {
    let (t, q) = three_blocks();
    // The collapse ends at t = 5 exactly: with settle 5 not one of its samples counts.
    let all = detect(
        &t,
        &q,
        DT,
        &BurstRule {
            settle: 0.0,
            ..rule()
        },
    );
    assert_eq!(all.samples, 60);
    assert_eq!(all.bursts.len(), 4);
    assert_eq!((all.bursts[0].start, all.bursts[0].samples), (0.5, 9));
    let cut = detect(
        &t,
        &q,
        DT,
        &BurstRule {
            settle: 4.9,
            ..rule()
        },
    );
    // The collapse's last sample, at t = 5, is now after settle; the bed has not rested
    // yet there, so it is the collapse's tail, not a burst: counting starts at 5.5.
    assert_eq!((cut.samples, cut.bursts.len()), (50, 3));
    assert_eq!((cut.bursts[0].start, cut.bursts[0].samples), (6.5, 3));
    // A run no longer than settle has nothing to say.
    let none = detect(
        &t,
        &q,
        DT,
        &BurstRule {
            settle: 30.0,
            ..rule()
        },
    );
    assert_eq!((none.samples, none.bursts.len()), (0, 0));
    assert!(none.threshold.is_nan() && none.rate().is_nan() && none.time_fraction().is_nan());
    assert!(none.burst_flux().is_nan());
    assert!(!none.intermittent());
}

#[test]
fn the_floor_decides_until_the_noise_lifts_the_threshold_above_it() {
    let (t, mut q) = sleeping(61);
    // Quiet samples ±0.001 around 0.002: m + 5 s < 0.02.
    for (i, x) in q.iter_mut().enumerate() {
        *x = 0.002 + if i % 2 == 0 { 0.001 } else { -0.001 };
    }
    q[30] = 0.019; // below the floor: no burst
    q[40] = 0.021; // above it: a burst of one sample
    let b = detect(&t, &q, DT, &rule());
    assert_eq!(b.threshold, 0.02);
    assert_eq!(b.bursts.len(), 1);
    assert_eq!(b.bursts[0].start, 19.5);
    // Without the floor, m + k s decides, and both stand out.
    let bare = detect(
        &t,
        &q,
        DT,
        &BurstRule {
            q_floor: 0.0,
            ..rule()
        },
    );
    assert_eq!(bare.threshold, bare.median + 5.0 * bare.sd);
    assert!(bare.threshold < 0.019, "{}", bare.threshold);
    assert_eq!(bare.bursts.len(), 2);
}

/// Irwin–Hall noise (twelve uniforms of an xorshift generator, less six): unit
/// variance, bounded by ±6, deterministic.
fn noise(n: usize, seed: u64) -> Vec<f64> {
    let mut x = seed;
    let mut uniform = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| (0..12).map(|_| uniform()).sum::<f64>() - 6.0)
        .collect()
}

#[test]
fn bursts_over_a_noisy_creeping_bed_are_found_exactly() {
    // 200 t0 at Δt = 0.1 around q = 0.3 ± 0.1, bursts of +3 at known samples.
    let n = 2002;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * 0.1).collect();
    let mut q: Vec<f64> = noise(n, 0x9e37_79b9_7f4a_7c15)
        .iter()
        .map(|z| 0.3 + 0.1 * z)
        .collect();
    let blocks = [(300, 3), (800, 7), (1500, 2)];
    for &(i, len) in &blocks {
        for x in &mut q[i..i + len] {
            *x += 3.0;
        }
    }
    let b = detect(&t, &q, 0.1, &rule());
    // The threshold is m + 5 s of the samples after t = 5, computed here afresh.
    let kept: Vec<f64> = (0..n).filter(|&i| t[i] > 5.0).map(|i| q[i]).collect();
    let mut sorted = kept.clone();
    sorted.sort_by(f64::total_cmp);
    let m = sorted[sorted.len() / 2];
    let mut dev: Vec<f64> = kept.iter().map(|x| (x - m).abs()).collect();
    dev.sort_by(f64::total_cmp);
    let s = 1.4826 * dev[dev.len() / 2];
    assert_eq!(kept.len() % 2, 1);
    assert_eq!((b.median, b.threshold), (m, m + 5.0 * s));
    assert!((0.7..0.9).contains(&b.threshold), "{}", b.threshold);
    let got: Vec<(f64, usize)> = b.bursts.iter().map(|x| (x.start, x.samples)).collect();
    let want: Vec<(f64, usize)> = blocks.iter().map(|&(i, len)| (t[i] - 0.1, len)).collect();
    assert_eq!(got, want);
    let waits = b.waiting_times();
    assert!(
        (waits[0] - 50.0).abs() < 1e-9 && (waits[1] - 70.0).abs() < 1e-9,
        "{waits:?}"
    );
    let in_bursts: f64 = blocks
        .iter()
        .flat_map(|&(i, len)| q[i..i + len].iter().map(|x| x * 0.1))
        .sum();
    assert!((b.burst_flux() - in_bursts / b.time).abs() < 1e-12);
    assert_eq!(b.time, b.samples as f64 * 0.1);
    // Creeping above the floor throughout: found exactly, but not a resting bed.
    assert!(!b.intermittent() && !b.censored());
}

#[test]
fn a_bed_moving_most_of_the_time_is_not_intermittent() {
    // Considered: t = 5.5 … 30, 50 samples. Moving (q = 1) from t = 15: 31 of them.
    let (t, mut q) = sleeping(61);
    for x in &mut q[30..] {
        *x = 1.0;
    }
    let moving = detect(&t, &q, DT, &rule());
    assert_eq!((moving.samples, moving.above_floor), (50, 31));
    assert!(!moving.intermittent(), "at rest in 19 of 50 samples");
    // The median is the moving bed's: no burst above it, a burst flux of +0 (not −0,
    // NaN).
    assert_eq!(moving.median, 1.0);
    assert!(moving.bursts.is_empty());
    assert_eq!(moving.burst_flux().to_bits(), 0f64.to_bits());
    // At rest in exactly half the samples: still intermittent.
    let (t, mut q) = sleeping(61);
    for x in &mut q[36..] {
        *x = 1.0;
    }
    let half = detect(&t, &q, DT, &rule());
    assert_eq!(half.above_floor, 25);
    assert!(half.intermittent());
}

#[test]
fn runs_closer_than_the_merge_gap_are_one_burst() {
    // Two runs at t = 10–11 and 11.5–12.5 (a dip of one 0.5 t0 sample between, q = 0.01
    // at rest), a third 1.5 t0 after the second.
    let (t, mut q) = sleeping(61);
    for i in [21, 22, 24, 25, 26, 29] {
        q[i] = 2.0;
    }
    q[23] = 0.01;
    let joined = detect(&t, &q, DT, &rule());
    let got: Vec<(f64, usize, f64)> = joined
        .bursts
        .iter()
        .map(|b| (b.start, b.samples, b.flux))
        .collect();
    // The dip's sample belongs to the joined burst, its flux included.
    assert_eq!(got, [(10.0, 6, 5.0 + 0.005), (14.0, 1, 1.0)]);
    // A gap of exactly merge_gap (the third run: 1 t0 = two samples) separates.
    let exact = detect(
        &t,
        &q,
        DT,
        &BurstRule {
            merge_gap: 1.0,
            ..rule()
        },
    );
    assert_eq!(exact.bursts.len(), 2);
    let wider = detect(
        &t,
        &q,
        DT,
        &BurstRule {
            merge_gap: 1.5,
            ..rule()
        },
    );
    assert_eq!((wider.bursts.len(), wider.bursts[0].samples), (1, 9));
    let apart = detect(
        &t,
        &q,
        DT,
        &BurstRule {
            merge_gap: 0.0,
            ..rule()
        },
    );
    assert_eq!(apart.bursts.len(), 3);
    assert_eq!(apart.waiting_times(), [1.5, 2.5]);
    // Round-off in merge_gap / Δt does not shrink the gap: 0.3 / 0.1 is three samples.
    assert_eq!(gap_samples(0.3, 0.1), 3);
    assert_eq!(gap_samples(0.0, 0.1), 1);
}

#[test]
fn waiting_times_fall_in_fixed_log_bins() {
    let e = waiting_edges();
    assert_eq!((e.len(), e[0], e[12], e[24]), (25, 1e-3, 1.0, 1e3));
    assert!(e.windows(2).all(|w| w[1] > w[0]));
    assert!((e[13] - 10f64.powf(0.25)).abs() < 1e-15);
    let h = histogram(&[1.0, 1.5, 8.0, 13.5, 1e-5, 5e3, f64::NAN], &e);
    let at = |v: f64| e.partition_point(|&x| x <= v) - 1;
    assert_eq!(h.iter().sum::<f64>(), 6.0);
    assert_eq!(h[at(1.0)], 2.0, "1 and 1.5 share [1, 1.78)");
    assert_eq!((h[0], h[23]), (1.0, 1.0), "outside: the end bins");
    assert_eq!(h[at(8.0)] + h[at(13.5)], 2.0);
}

#[test]
fn a_bed_still_settling_after_settle_counts_from_its_first_rest() {
    // Moving (q = 1) up to t = 12, at rest after, one burst of 1 t0 at t = 20–21.
    let (t, mut q) = sleeping(61);
    for x in &mut q[..=24] {
        *x = 1.0;
    }
    for x in &mut q[41..=42] {
        *x = 3.0;
    }
    let b = detect(&t, &q, DT, &rule());
    // The noise is that of the 50 samples after t = 5 (14 moving, 36 resting).
    assert_eq!((b.median, b.threshold), (0.0, 0.02));
    // Considered from t = 12.5, the first sample at rest: 36 samples, 18 t0.
    assert_eq!((b.samples, b.time, b.above_floor), (36, 18.0, 2));
    let got: Vec<(f64, usize)> = b.bursts.iter().map(|x| (x.start, x.samples)).collect();
    assert_eq!(got, [(20.0, 2)]);
    assert_eq!(b.rate(), 1.0 / 18.0);
    assert!(b.intermittent() && !b.censored());
    // A bed moving throughout sits at its own median, below q_b: nothing is cut, no
    // burst, and it is not intermittent.
    let (t, q) = (t.clone(), vec![1.0; t.len()]);
    let moving = detect(&t, &q, DT, &rule());
    assert_eq!((moving.samples, moving.bursts.len()), (50, 0));
    assert!(!moving.intermittent());
}

#[test]
fn a_u_star_pools_its_intermittent_seeds_only() {
    let (t, q) = three_blocks();
    let a = detect(&t, &q, DT, &rule());
    let (t2, mut q2) = sleeping(61);
    q2[20] = 1.0;
    let b = detect(&t2, &q2, DT, &rule());
    let (t3, q3) = sleeping(61);
    let quiet = detect(&t3, &q3, DT, &rule());
    let mut flagged = a.clone();
    flagged.samples = 2; // not intermittent: left out
    let p = point(&[&a, &b, &quiet, &flagged], &waiting_edges());
    assert_eq!((p.n_intermittent, p.count), (3, 4));
    let rates = [3.0 / 25.0, 1.0 / 25.0, 0.0];
    assert_eq!(p.rate, stats::mean_sem(&rates));
    // Pooled: every intermittent seed's 25 considered t0.
    assert_eq!(p.time, 75.0);
    // Every intermittent seed has a burst flux, the quiet bed's 0 included.
    assert_eq!(p.burst_flux.n, 3);
    assert_eq!(
        p.burst_flux.mean,
        stats::mean(&[13.5 / 25.0, 0.5 / 25.0, 0.0])
    );
    // Seeds whose burst flux is not known are left out, and counted out.
    let partial = flux_over_seeds([0.2, f64::NAN, 0.4]);
    assert_eq!((partial.n, partial.mean), (2, stats::mean(&[0.2, 0.4])));
    assert_eq!(p.duration_mean, (1.5 + 2.5 + 2.0 + 0.5) / 4.0);
    assert_eq!(p.waiting_hist.iter().sum::<f64>(), 2.0);
}
