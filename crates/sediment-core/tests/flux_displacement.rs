//! The flux is the grains' net displacement: q integrated over the run equals Σ Δx / L,
//! periodic wraps included (`observe.flux_velocity = interval_mean`), and `instant` keeps
//! the old reading Σ v_x / L at the sample instant.

mod common;
use sediment_core::scenario::{FluxVelocity, KickScheme};
use sediment_core::{EventHandler, Simulation};

/// Runs `s` one sync point at a time, unwrapping every grain's x between sync points
/// (|v| Δt_d ≪ L/2 here), and returns the observer's q series, its sample instants, and
/// each grain's unwrapped x at every sample instant (samples fall on sync points).
fn run_tracking(s: &sediment_core::Scenario) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
    let width = s.domain.width;
    let mut sim = Simulation::new(s).unwrap();
    let mut x: Vec<f64> = sim.grains().grains.iter().map(|g| g.x).collect();
    let mut last: Vec<f64> = x.clone();
    let mut at_time = vec![(sim.time(), x.clone())];
    while !sim.is_finished() {
        sim.step().unwrap();
        for ((g, x), last) in sim.grains().grains.iter().zip(&mut x).zip(&mut last) {
            let d = (g.x - *last + 0.5 * width).rem_euclid(width) - 0.5 * width;
            *x += d;
            *last = g.x;
        }
        at_time.push((sim.time(), x.clone()));
    }
    let flux = sim.finish().flux.unwrap();
    let x_at: Vec<Vec<f64>> = flux
        .t
        .iter()
        .map(|&t| {
            let k = at_time
                .iter()
                .position(|(ts, _)| (ts - t).abs() < 1e-9)
                .expect("samples fall on sync points");
            at_time[k].1.clone()
        })
        .collect();
    (flux.t, flux.q, x_at)
}

#[test]
fn interval_mean_flux_is_the_net_displacement_between_samples() {
    // Grains hop and wrap through the box's sides many times in 3 t0.
    let s = common::small_bed(3.0);
    let (t, q, x) = run_tracking(&s);
    let width = s.domain.width;
    let (mut wrapped, mut moved) = (0.0f64, 0.0f64);
    for k in 1..t.len() {
        let dx: f64 = x[k].iter().zip(&x[k - 1]).map(|(a, b)| a - b).sum();
        let from_displacement = dx / (width * (t[k] - t[k - 1]));
        assert!(
            (q[k] - from_displacement).abs() < 1e-9 * (1.0 + from_displacement.abs()),
            "sample {k} at t = {}: q {} against {from_displacement} from displacements",
            t[k],
            q[k]
        );
        moved += from_displacement.abs();
        let span = x[k]
            .iter()
            .zip(&x[0])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        wrapped = wrapped.max(span);
    }
    assert!(
        moved > 1.0,
        "the bed must move for the test to mean anything"
    );
    assert!(wrapped > width, "some grain must wrap: it went {wrapped}");
}

/// Σ v_x / L just before each sync point's kick.
struct MomentumAtSync(Vec<(f64, f64)>, f64);
impl EventHandler for MomentumAtSync {
    const SEES_EVENTS: bool = false;
    fn before_sync(&mut self, sim: &Simulation, t: f64) {
        self.0.push((t, sim.grains().momentum_x() / self.1));
    }
}

#[test]
fn instant_flux_is_the_momentum_at_the_sample_instant() {
    // Lie splitting samples at the sync point before its kick, where before_sync reads.
    let mut s = common::small_bed(1.0);
    s.drag.scheme = KickScheme::Lie;
    s.observe.flux_velocity = FluxVelocity::Instant;
    let mut sim = Simulation::new(&s).unwrap();
    let mut seen = MomentumAtSync(Vec::new(), s.domain.width);
    while !sim.is_finished() {
        sim.step_with(&mut seen).unwrap();
    }
    let flux = sim.finish().flux.unwrap();
    let mut matched = 0;
    for (t, q) in flux.t.iter().zip(&flux.q).skip(1) {
        let (_, p) = seen.0.iter().find(|(ts, _)| (ts - t).abs() < 1e-9).unwrap();
        assert!((q - p).abs() < 1e-12, "t = {t}: sampled {q}, momentum {p}");
        matched += 1;
    }
    assert!(matched >= 9);
    // The interval mean of the same run reads otherwise once grains collide.
    s.observe.flux_velocity = FluxVelocity::IntervalMean;
    let mut sim2 = Simulation::new(&s).unwrap();
    sim2.run_to_end().unwrap();
    let q2 = sim2.finish().flux.unwrap().q;
    assert_eq!(q2.len(), flux.q.len());
    assert_eq!(q2[0], flux.q[0], "the first sample has no interval");
    assert!(q2
        .iter()
        .zip(&flux.q)
        .skip(1)
        .any(|(a, b)| (a - b).abs() > 1e-6));
}
