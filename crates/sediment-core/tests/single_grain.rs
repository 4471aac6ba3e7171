//! One grain: exact flight and bounce under gravity; drag relaxation and its order.

mod common;
use sediment_core::scenario::{DragLawChoice, FluxVelocity, KickScheme};
use sediment_core::{Profile, Simulation};

#[test]
fn bouncing_grain_matches_the_analytic_flight() {
    let mut s = common::lone_grain();
    s.drag.law = DragLawChoice::None;
    s.run.t_end = 10.0;
    let mut sim = Simulation::new(&s).unwrap();
    let (y0, r, g) = (sim.grains().grains[0].y, 0.25, s.gravity);
    assert!(y0 > 1.0);
    let t_fall = (2.0 * (y0 - r) / g).sqrt();
    let mut worst: f64 = 0.0;
    while !sim.is_finished() {
        sim.step().unwrap();
        // Elastic plate: y(t) is the fall parabola repeated with period 2 t_fall.
        let phase = (sim.time() + t_fall) % (2.0 * t_fall) - t_fall;
        let analytic = y0 - 0.5 * g * phase * phase;
        worst = worst.max((sim.grains().grains[0].y - analytic).abs());
    }
    assert!(worst < 1e-9, "max deviation {worst:e}");
    assert_eq!(
        sim.counters().plate_contacts as f64,
        (10.0 / (2.0 * t_fall) + 0.5).floor()
    );
}

/// Position error at t = 2 of a grain relaxing from rest towards u_f (no gravity).
fn drag_position_error(linear: bool, scheme: KickScheme, dt: f64) -> f64 {
    let mut s = common::lone_grain();
    s.gravity = 0.0;
    s.fluid.profile = Profile::Parabolic;
    s.fluid.u_star = 0.1;
    s.drag.law = if linear {
        DragLawChoice::Linear
    } else {
        DragLawChoice::Quadratic
    };
    s.drag.scheme = scheme;
    s.drag.interval = dt;
    s.run.t_end = 2.0;
    let mut sim = Simulation::new(&s).unwrap();
    let g0 = sim.grains().grains[0];
    let u_f = 0.1 * (g0.y - 0.5) * (s.domain.height - 0.5 * (g0.y + 0.5));
    sim.run_to_end().unwrap();
    let t = 2.0;
    let x_exact = if linear {
        g0.x + u_f * t - u_f * (1.0 - (-t).exp())
    } else {
        let c = 0.75 * s.drag.cd_rho / 0.5;
        g0.x + u_f * t - (1.0 + c * u_f * t).ln() / c
    };
    let l = s.domain.width;
    let x = sim.grains().grains[0].x;
    let d = (x - x_exact).rem_euclid(l);
    d.min(l - d)
}

fn observed_order(linear: bool, scheme: KickScheme) -> f64 {
    let dts = [0.04, 0.02, 0.01, 0.005];
    let errs: Vec<f64> = dts
        .iter()
        .map(|&dt| drag_position_error(linear, scheme, dt))
        .collect();
    // Least-squares slope of log error against log Δt.
    let xs: Vec<f64> = dts.iter().map(|d| d.ln()).collect();
    let ys: Vec<f64> = errs.iter().map(|e| e.ln()).collect();
    let (mx, my) = (xs.iter().sum::<f64>() / 4.0, ys.iter().sum::<f64>() / 4.0);
    let num: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let den: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    num / den
}

#[test]
fn lie_kicks_converge_at_first_order() {
    for linear in [true, false] {
        let p = observed_order(linear, KickScheme::Lie);
        eprintln!("Lie, linear law = {linear}: observed order {p:.3}");
        assert!((p - 1.0).abs() < 0.15, "linear={linear}: order {p}");
    }
}

#[test]
fn strang_kicks_converge_at_second_order() {
    for linear in [true, false] {
        let p = observed_order(linear, KickScheme::Strang);
        eprintln!("Strang, linear law = {linear}: observed order {p:.3}");
        assert!((p - 2.0).abs() < 0.15, "linear={linear}: order {p}");
    }
}

/// The lone grain dragged from rest by the linear law under Strang kicks, without
/// gravity: (u_f, flux series) with the fluxes read by `which`.
fn relaxing_grain(which: FluxVelocity) -> (f64, f64, sediment_core::FluxSeries, f64) {
    let mut s = common::lone_grain();
    s.gravity = 0.0;
    s.fluid.profile = Profile::Parabolic;
    s.fluid.u_star = 0.1;
    s.drag.law = DragLawChoice::Linear;
    s.observe.flux_velocity = which;
    s.run.t_end = 3.0;
    let mut sim = Simulation::new(&s).unwrap();
    sim.run_to_end().unwrap();
    let y = sim.grains().grains[0].y;
    let u_f = 0.1 * (y - 0.5) * (s.domain.height - 0.5 * (y + 0.5));
    let flux = sim.finish().flux.unwrap();
    (u_f, s.domain.width, flux, s.drag.interval)
}

#[test]
fn drag_relaxes_velocity_to_the_exact_law_at_sample_instants_under_strang() {
    let (u_f, width, flux, _) = relaxing_grain(FluxVelocity::Instant);
    for (t, q) in flux.t.iter().zip(&flux.q) {
        let vx = q * width;
        let exact = u_f * (1.0 - (-t).exp());
        assert!((vx - exact).abs() < 1e-12 * u_f, "t = {t}: {vx} vs {exact}");
    }
}

#[test]
fn interval_mean_flux_is_the_exact_mean_of_the_kicked_velocity() {
    // Between sync points t_j the velocity is constant: the exact law's value half a drag
    // interval on, u_f (1 − e^{−(t_j + Δt_d/2)}) (the second half kick is exact too).
    let (u_f, width, flux, dt) = relaxing_grain(FluxVelocity::IntervalMean);
    for k in 1..flux.t.len() {
        let (t0, t1) = (flux.t[k - 1], flux.t[k]);
        let n = ((t1 - t0) / dt).round() as usize;
        let mean = (0..n)
            .map(|j| u_f * (1.0 - (-(t0 + (j as f64 + 0.5) * dt)).exp()))
            .sum::<f64>()
            / n as f64;
        let vx = flux.q[k] * width;
        assert!((vx - mean).abs() < 1e-11 * u_f, "t = {t1}: {vx} vs {mean}");
    }
}
