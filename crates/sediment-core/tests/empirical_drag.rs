//! The empirical drag law: each correlation against its reference, the Stokes and Newton
//! limits, the terminal velocity of a settling grain, and the kick's order and stability.
//!
//! Every reference here is computed independently of the engine: the correlations are
//! re-typed from their papers, relaxations are integrated by fine RK4, terminal velocities
//! are found by bisection.

mod common;
use sediment_core::drag::{CdModel, Drag};
use sediment_core::scenario::{CdModelChoice, DragLawChoice, FluxVelocity, KickScheme};
use sediment_core::{Profile, Scenario, Simulation};

/// C_D(Re) as printed in each reference (not the engine's code).
fn cd_paper(model: CdModel, re: f64) -> f64 {
    match model {
        CdModel::Dallavalle => (0.63 + 4.8 / re.sqrt()).powi(2),
        CdModel::Cheng => ((32.0 / re).powf(2.0 / 3.0) + 1.0).powf(1.5),
        CdModel::SchillerNaumann if re <= 1000.0 => 24.0 / re * (1.0 + 0.15 * re.powf(0.687)),
        CdModel::SchillerNaumann => 0.44,
    }
}

/// C_D Re from the same formulas, rearranged to stay finite at Re = 0.
fn cd_re_paper(model: CdModel, re: f64) -> f64 {
    match model {
        CdModel::Dallavalle => (0.63 * re.sqrt() + 4.8).powi(2),
        CdModel::Cheng => (32.0_f64.powf(2.0 / 3.0) + re.powf(2.0 / 3.0)).powf(1.5),
        CdModel::SchillerNaumann if re <= 1000.0 => 24.0 * (1.0 + 0.15 * re.powf(0.687)),
        CdModel::SchillerNaumann => 0.44 * re,
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn each_correlation_evaluates_its_published_formula() {
    // Values worked out by hand (Python, f64) from the formulas as printed.
    let table: [(CdModel, [(f64, f64); 4]); 3] = [
        (
            CdModel::Dallavalle,
            [
                (0.1, 249.922),
                (1.0, 29.4849),
                (100.0, 1.2321),
                (1e4, 0.459684),
            ],
        ),
        (
            CdModel::Cheng,
            [
                (0.1, 330.314),
                (1.0, 36.8784),
                (100.0, 1.77836),
                (1e4, 1.03275),
            ],
        ),
        (
            CdModel::SchillerNaumann,
            [(0.1, 247.401), (1.0, 27.6), (100.0, 1.09173), (1e4, 0.44)],
        ),
    ];
    for (model, rows) in table {
        for (re, want) in rows {
            let got = model.cd(re);
            assert!(rel(got, want) < 5e-6, "{model:?} Re={re}: {got} vs {want}");
        }
    }
}

#[test]
fn sphere_correlations_follow_the_standard_drag_curve() {
    // The standard drag curve of a smooth sphere, from the correlations of Clift, Grace &
    // Weber (1978, Bubbles, Drops and Particles, Table 5.2), to 4 digits.
    let curve = [
        (0.1, 244.3),
        (1.0, 27.16),
        (10.0, 4.258),
        (100.0, 1.087),
        (500.0, 0.5549),
        (1000.0, 0.4711),
        (1e4, 0.4052),
    ];
    for (re, c) in curve {
        // Schiller–Naumann: within 3 % up to Re = 500 (Clift et al. quote −4/+5 % below
        // Re = 800), within 10 % in the Newton range where it is the constant 0.44.
        let sn = CdModel::SchillerNaumann.cd(re);
        let tol = if re <= 500.0 { 0.03 } else { 0.10 };
        assert!(rel(sn, c) < tol, "Schiller–Naumann Re={re}: {sn} vs {c}");
        // Dallavalle lies above the sphere curve (by +2 % at Re = 0.1, up to +30 % near
        // Re = 1000) and below Cheng's natural-grain curve: a rough-grain fit.
        let dv = CdModel::Dallavalle.cd(re);
        let ch = CdModel::Cheng.cd(re);
        assert!(
            dv > c && dv < 1.31 * c && dv < ch,
            "Dallavalle Re={re}: {dv}"
        );
        if re <= 10.0 {
            assert!(rel(dv, c) < 0.10, "Dallavalle Re={re}: {dv} vs {c}");
        }
    }
}

#[test]
fn cheng_correlation_gives_chengs_settling_formula() {
    // Cheng (1997) eq. (12): Re_s = (√(25 + 1.2 d*²) − 5)^1.5 with d*³ = Δg d³/ν², the
    // terminal Reynolds number his C_D implies through C_D Re² = (4/3) d*³, up to his
    // rounding of 5.04 to 5 and 1.211 to 1.2 (0.2–0.7 % in Re over this range).
    for dstar in [1.0_f64, 3.0, 10.0, 30.0, 100.0, 300.0] {
        let formula = ((25.0 + 1.2 * dstar * dstar).sqrt() - 5.0).powf(1.5);
        let target = 4.0 / 3.0 * dstar.powi(3);
        let re = bisect(|re| CdModel::Cheng.cd(re) * re * re - target, 1e-9, 1e9);
        assert!(rel(re, formula) < 0.01, "d*={dstar}: Re={re} vs {formula}");
    }
}

/// Root of an increasing `f` in [lo, hi] by geometric bisection, to round-off.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..400 {
        let mid = (lo * hi).sqrt();
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (lo * hi).sqrt()
}

fn empirical(model: CdModel, density_ratio: f64, viscosity: f64) -> Drag {
    Drag::Empirical {
        model,
        density_ratio,
        viscosity,
    }
}

/// Slip factor |w₁|/|w₀| of one kick of a grain of diameter d at slip w0 (vertical).
fn kick_factor(drag: Drag, w0: f64, d: f64, dt: f64) -> f64 {
    let (mut vx, mut vy) = (0.0, w0);
    drag.kick(&mut vx, &mut vy, 0.0, d, dt);
    assert_eq!(vx, 0.0);
    vy / w0
}

#[test]
fn stokes_limit_is_the_linear_law_with_gamma_from_the_stokes_constant() {
    let (d, r, nu) = (0.5, 0.168, 0.1);
    for model in CdModel::ALL {
        // Re = 1e-14: the first correction to γ is 2(A/B)√Re = 2.6e-8 (Dallavalle), far
        // smaller for the others.
        let w0 = 1e-14 * nu / d;
        let gamma = 0.75 * model.stokes_constant() * nu * r / (d * d);
        for gamma_dt in [1e-3, 0.1, 1.0, 10.0] {
            let dt = gamma_dt / gamma;
            let got = kick_factor(empirical(model, r, nu), w0, d, dt);
            let linear = kick_factor(Drag::Linear { gamma }, w0, d, dt);
            assert!(
                rel(got, linear) < 1e-7 * gamma_dt.max(1.0),
                "{model:?} γΔt={gamma_dt}: {got} vs {linear}"
            );
        }
    }
    // Schiller–Naumann's limit is Stokes' drag: γ = 18 ν ρ_f/(ρ_p d²).
    assert_eq!(CdModel::SchillerNaumann.stokes_constant() * 0.75, 18.0);
}

#[test]
fn a_grain_in_a_viscous_fluid_relaxes_like_the_stokes_linear_law() {
    // Schiller–Naumann in a fluid so viscous that Re ≈ 4e-4: γ = 18 ν ρ_f/(ρ_p d²) = 1/t0,
    // up to the correction 0.15 Re^0.687 = 7e-4. The grain follows v_x = u_f (1 − e^{−γt})
    // as under the linear law: sampled between Strang half kicks at the instant, and as its
    // exact mean over each sample interval by the default flux velocity.
    let (nu, d) = (10.0, 0.5);
    let mut s = lone_empirical(CdModel::SchillerNaumann, nu);
    s.drag.density_ratio = Some(d * d / (18.0 * nu));
    s.gravity = 0.0;
    s.fluid.profile = Profile::Parabolic;
    s.fluid.u_star = 1e-4;
    s.run.t_end = 3.0;
    let dt_s = s.run.sample_interval;
    for which in [FluxVelocity::Instant, FluxVelocity::IntervalMean] {
        s.observe.flux_velocity = which;
        let mut sim = Simulation::new(&s).unwrap();
        sim.run_to_end().unwrap();
        let y = sim.grains().grains[0].y;
        let u_f = 1e-4 * (y - 0.5) * (s.domain.height - 0.5 * (y + 0.5));
        assert!(u_f * d / nu < 5e-4);
        let flux = sim.finish().flux.unwrap();
        for (k, (t, q)) in flux.t.iter().zip(&flux.q).enumerate() {
            let vx = q * s.domain.width;
            let stokes = match which {
                FluxVelocity::IntervalMean if k > 0 => {
                    u_f * (1.0 - ((-(t - dt_s)).exp() - (-t).exp()) / dt_s)
                }
                _ => u_f * (1.0 - (-t).exp()),
            };
            assert!(
                (vx - stokes).abs() < 1e-3 * u_f,
                "{which:?} t = {t}: {vx} vs {stokes}"
            );
        }
    }
}

#[test]
fn newton_limit_is_the_quadratic_law_with_the_limiting_cd() {
    let (d, r) = (0.5, 0.168);
    for model in CdModel::ALL {
        // Re = w d/ν = 1e12: Dallavalle's C_D is 1 + 2(B/A)/√Re = 1 + 1.5e-5 times its limit.
        let (w0, nu) = (10.0, 10.0 * d / 1e12);
        let quad = Drag::Quadratic {
            cd_rho: model.cd_infinity() * r,
        };
        for c_dt in [1e-3, 0.1, 1.0, 100.0] {
            let dt = c_dt / (0.75 * model.cd_infinity() * r / d * w0);
            let got = kick_factor(empirical(model, r, nu), w0, d, dt);
            let want = kick_factor(quad, w0, d, dt);
            assert!(
                rel(1.0 - got, 1.0 - want) < 2e-5,
                "{model:?} γΔt={c_dt}: {got} vs {want}"
            );
        }
    }
}

/// ln of the slip after time `t` of dw/dt = −(3/4)(r/d) C_D(wd/ν) w², by RK4 in ln w with
/// steps of at most 0.01/γ(w): the converged reference. Schiller–Naumann's rate jumps at
/// Re = 1000, across which RK4 is only first order: a step ends exactly there, each side
/// integrated with its own branch.
fn reference_ln_slip(model: CdModel, r: f64, nu: f64, d: f64, w0: f64, t: f64) -> f64 {
    let y_switch = (1000.0 * nu / d).ln();
    let sn = model == CdModel::SchillerNaumann;
    // d ln w/dt = −(3/4)(r/d) C_D w = −(3/4)(r ν/d²) (C_D Re).
    let rate = |lnw: f64, above: bool| {
        let re = lnw.exp() * d / nu;
        let cd_re = if sn && above {
            0.44 * re
        } else if sn {
            24.0 * (1.0 + 0.15 * re.powf(0.687))
        } else {
            cd_re_paper(model, re)
        };
        0.75 * r * nu / (d * d) * cd_re
    };
    let rk4 = |y: f64, h: f64, above: bool| {
        let k1 = -rate(y, above);
        let k2 = -rate(y + 0.5 * h * k1, above);
        let k3 = -rate(y + 0.5 * h * k2, above);
        let k4 = -rate(y + h * k3, above);
        y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    };
    let (mut y, mut s) = (w0.ln(), 0.0);
    let mut above = sn && y > y_switch;
    while s < t {
        let mut h = (0.01 / rate(y, above)).min(t - s);
        let mut next = rk4(y, h, above);
        if above && next < y_switch {
            // Bisect for the step that lands on the switch.
            let (mut lo, mut hi) = (0.0, h);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if rk4(y, mid, true) > y_switch {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            (h, next, above) = (hi, y_switch, false);
        }
        y = next;
        s += h;
    }
    y
}

#[test]
fn kick_is_the_exact_relaxation_and_stable_for_any_gamma_dt() {
    let (d, r, nu) = (0.5, 0.168, 0.1);
    for model in CdModel::ALL {
        for w0 in [0.05, 5.0, 500.0] {
            let gamma0 = 0.75 * r / d * model.cd(w0 * d / nu) * w0;
            let mut last = 1.0;
            for gamma_dt in [1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3, 1e4] {
                let dt = gamma_dt / gamma0;
                let drag = empirical(model, r, nu);
                // The velocity update: never past u_f, never reversed, monotone in Δt.
                let f = kick_factor(drag, w0, d, dt);
                assert!(
                    (0.0..=1.0).contains(&f) && f <= last,
                    "{model:?} {w0} {gamma_dt}"
                );
                last = f;
                // The relaxation in ln Re, which stays representable where the slip
                // underflows: against fine RK4 of the ODE.
                let y0 = (w0 * d / nu).ln();
                let got = model.relax(y0, 0.75 * r * nu / (d * d) * dt) - y0;
                let want = reference_ln_slip(model, r, nu, d, w0, dt) - w0.ln();
                assert!(
                    (got - want).abs() < 1e-9 * want.abs().max(1.0),
                    "{model:?} w0={w0} γΔt={gamma_dt}: Δln w {got} vs {want}"
                );
            }
        }
    }
}

#[test]
fn two_half_kicks_equal_one_full_kick() {
    for model in CdModel::ALL {
        let drag = empirical(model, 0.168, 0.1);
        let (mut ax, mut ay) = (0.3, -1.0);
        let (mut bx, mut by) = (0.3, -1.0);
        drag.kick(&mut ax, &mut ay, 6.0, 0.6, 0.01);
        drag.kick(&mut bx, &mut by, 6.0, 0.6, 0.005);
        drag.kick(&mut bx, &mut by, 6.0, 0.6, 0.005);
        assert!(
            (ax - bx).abs() < 1e-13 && (ay - by).abs() < 1e-13,
            "{model:?}: ({ax}, {ay}) vs ({bx}, {by})"
        );
    }
}

/// A lone grain (d = 0.5) under the empirical law in a scenario.
fn lone_empirical(model: CdModel, viscosity: f64) -> Scenario {
    let mut s = common::lone_grain();
    s.drag.law = DragLawChoice::Empirical;
    let choice = match model {
        CdModel::Dallavalle => CdModelChoice::Dallavalle,
        CdModel::Cheng => CdModelChoice::Cheng,
        CdModel::SchillerNaumann => CdModelChoice::SchillerNaumann,
    };
    s.drag.cd_model = Some(choice.name().to_string());
    s.drag.viscosity = Some(viscosity);
    s
}

#[test]
fn a_settling_grain_reaches_the_terminal_velocity_of_its_correlation() {
    for model in CdModel::ALL {
        for nu in [0.01, 0.1, 1.0] {
            let mut s = lone_empirical(model, nu);
            s.domain.height = 400.0; // room to fall at terminal speed for 10 t0
            s.fluid.u_star = 0.0; // still fluid
            s.drag.interval = 1e-3;
            s.run.t_end = 10.0;
            let (g, d, r) = (s.gravity, 0.5, s.drag.resolved_density_ratio());
            let w_s = bisect(
                |w| 0.75 * r / d * cd_paper(model, w * d / nu) * w * w - g,
                1e-9,
                1e4,
            );
            let mut sim = Simulation::new(&s).unwrap();
            sim.run_to_end().unwrap();
            assert_eq!(sim.counters().plate_contacts, 0);
            let e = sim.finish().energy.unwrap();
            let v = (2.0 * e.ky.last().unwrap()).sqrt();
            // Strang splitting of gravity and drag moves the fixed point by O((γΔt)²): up to
            // 1.4e-5 here (Cheng at ν = 1, γΔt = 0.016).
            assert!(rel(v, w_s) < 5e-5, "{model:?} ν={nu}: {v} vs w_s = {w_s}");
        }
    }
}

/// Position error at t = 2 of a grain relaxing from rest towards u_f (no gravity), against
/// the converged reference x(t) = x0 + u_f t − ∫ w dt.
fn position_error(model: CdModel, scheme: KickScheme, dt: f64) -> f64 {
    let mut s = lone_empirical(model, 0.1);
    s.gravity = 0.0;
    s.fluid.profile = Profile::Parabolic;
    s.fluid.u_star = 0.1;
    s.drag.scheme = scheme;
    s.drag.interval = dt;
    s.run.t_end = 2.0;
    let mut sim = Simulation::new(&s).unwrap();
    let g0 = sim.grains().grains[0];
    let u_f = 0.1 * (g0.y - 0.5) * (s.domain.height - 0.5 * (g0.y + 0.5));
    sim.run_to_end().unwrap();
    // ∫_0^2 w dt by composite Simpson on the RK4 reference slip (Re from 44 down to ~1).
    let (n, t) = (2000, 2.0);
    let w = |tt: f64| {
        if tt == 0.0 {
            u_f
        } else {
            reference_ln_slip(model, s.drag.resolved_density_ratio(), 0.1, 0.5, u_f, tt).exp()
        }
    };
    let h = t / n as f64;
    let mut integral = w(0.0) + w(t);
    for k in 1..n {
        integral += if k % 2 == 1 { 4.0 } else { 2.0 } * w(k as f64 * h);
    }
    integral *= h / 3.0;
    let x_exact = g0.x + u_f * t - integral;
    let l = s.domain.width;
    let e = (sim.grains().grains[0].x - x_exact).rem_euclid(l);
    e.min(l - e)
}

fn observed_order(model: CdModel, scheme: KickScheme) -> f64 {
    let dts = [0.04, 0.02, 0.01, 0.005];
    let xs: Vec<f64> = dts.iter().map(|d: &f64| d.ln()).collect();
    let ys: Vec<f64> = dts
        .iter()
        .map(|&dt| position_error(model, scheme, dt).ln())
        .collect();
    let (mx, my) = (xs.iter().sum::<f64>() / 4.0, ys.iter().sum::<f64>() / 4.0);
    let num: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let den: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    num / den
}

#[test]
fn empirical_kicks_converge_at_first_order_under_lie_and_second_under_strang() {
    for model in CdModel::ALL {
        for (scheme, order) in [(KickScheme::Lie, 1.0), (KickScheme::Strang, 2.0)] {
            let p = observed_order(model, scheme);
            eprintln!("{model:?}, {scheme:?}: observed order {p:.3}");
            assert!((p - order).abs() < 0.15, "{model:?} {scheme:?}: order {p}");
        }
    }
}
