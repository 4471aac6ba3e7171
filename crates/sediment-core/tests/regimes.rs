//! The regimes and segregation observers on real runs and built beds: the flux split adds
//! up, the bed surface and the segregation index are what their definitions predict, a
//! launched grain is saltation, and the observers change nothing else.

mod common;
use sediment_core::scenario::{DragLawChoice, ExplicitGrain, InitialState};
use sediment_core::{surface, RegimeNow, Scenario, Simulation};

/// Rows of a triangular lattice of spacing `d` over `width` (a multiple of `d`), the first
/// row on the plate; the disks' diameter is d (1 − 10⁻⁹), so neighbours do not overlap.
fn lattice_rows(rows: usize, d: f64, width: f64) -> Vec<ExplicitGrain> {
    let per_row = (width / d).round() as usize;
    let s = width / per_row as f64;
    let d = d * (1.0 - 1e-9);
    let mut out = Vec::new();
    for row in 0..rows {
        let y = 0.5 * d + row as f64 * s * 0.75f64.sqrt();
        for k in 0..per_row {
            let x = (k as f64 + 0.5 * (row % 2) as f64) * s;
            out.push(ExplicitGrain {
                x,
                y,
                vx: 0.0,
                vy: 0.0,
                d,
            });
        }
    }
    out
}

/// A still box (no drag) holding `grains`, run for `t_end`.
fn explicit(grains: Vec<ExplicitGrain>, width: f64, t_end: f64) -> Scenario {
    let mut s = Scenario::default();
    s.domain.width = width;
    s.domain.height = 8.0;
    s.grains.init = InitialState::Explicit { grains };
    s.drag.law = DragLawChoice::None;
    s.collision.t_c = 1e-4;
    s.run.t_end = t_end;
    s
}

fn run(s: &Scenario) -> sediment_core::RunOutput {
    let mut sim = Simulation::new(s).unwrap();
    sim.run_to_end().unwrap();
    sim.finish()
}

#[test]
fn creep_and_saltation_flux_add_up_to_q_at_every_sample() {
    let mut s = common::small_bed(8.0);
    s.fluid.u_star = 8.0;
    let out = run(&s);
    let q = &out.flux.as_ref().unwrap().q;
    let regimes = out.regimes.as_ref().unwrap();
    assert_eq!(regimes.t.len(), q.len());
    let r = &regimes.free_flight;
    let scale = q.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, &qk) in q.iter().enumerate() {
        let sum = r.q_creep[k] + r.q_saltation[k];
        assert!(
            (sum - qk).abs() <= 1e-13 * scale,
            "sample {k}: {sum} vs {qk}"
        );
        let f = r.frac_rest[k] + r.frac_creep[k] + r.frac_saltation[k];
        assert!((f - 1.0).abs() < 1e-12, "sample {k}: fractions sum to {f}");
    }
    // Not vacuous: both classes carry flux in this run.
    assert!(r.q_saltation.iter().any(|&x| x > 0.0));
    assert!(r.q_creep_sat > 0.0 && r.q_saltation_sat > 0.0);
    let st = out.steady.as_ref().unwrap();
    let sat = r.q_creep_sat + r.q_saltation_sat;
    assert!(
        (sat - st.q_sat).abs() <= 1e-12 * st.q_sat.abs(),
        "{sat} vs {}",
        st.q_sat
    );
}

#[test]
fn the_hop_split_adds_up_to_q_at_every_sample_and_sees_more_saltation_than_free_flights() {
    // The same run read by hops from the bed: every grain sample booked once, to one class.
    let mut s = common::small_bed(8.0);
    s.fluid.u_star = 8.0;
    let out = run(&s);
    let q = &out.flux.as_ref().unwrap().q;
    let r = out.regimes.as_ref().unwrap();
    let h = &r.hop;
    assert_eq!(h.q_creep.len(), q.len());
    let scale = q.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, &qk) in q.iter().enumerate() {
        let sum = h.q_creep[k] + h.q_saltation[k];
        assert!(
            (sum - qk).abs() <= 1e-13 * scale,
            "sample {k}: {sum} vs {qk}"
        );
        let f = h.frac_rest[k] + h.frac_creep[k] + h.frac_saltation[k];
        assert_eq!(h.frac_rest[k], r.free_flight.frac_rest[k], "one rest speed");
        assert!((f - 1.0).abs() < 1e-12, "sample {k}: fractions sum to {f}");
    }
    let st = out.steady.as_ref().unwrap();
    let sat = h.q_creep_sat + h.q_saltation_sat;
    assert!(
        (sat - st.q_sat).abs() <= 1e-12 * st.q_sat.abs(),
        "{sat} vs {}",
        st.q_sat
    );
    // A mid-air collision ends a free flight but not a hop, and a hop's take-off lies at
    // or below the bed surface plus a grain: at u* = 8 hops carry at least the flux of
    // contact-free flights, and some of it.
    assert!(h.flights_saltation > 0 && h.q_saltation_sat > 0.0);
    assert!(
        h.q_saltation_sat >= r.free_flight.q_saltation_sat,
        "hop {} < free flight {}",
        h.q_saltation_sat,
        r.free_flight.q_saltation_sat
    );
    assert!(h.definition.starts_with("hop:"), "{}", h.definition);
}

#[test]
fn every_grain_sample_is_in_one_class_density_and_the_shares_count_moving_grains() {
    let mut s = common::small_bed(8.0);
    s.fluid.u_star = 8.0;
    let out = run(&s);
    let r = out.regimes.as_ref().unwrap();
    let h = &r.hop;
    let p = out.profiles.as_ref().unwrap();
    let n = out.n_grains as f64;
    let dy = p.y_edges[1] - p.y_edges[0];
    // Number per l0² × bin area = grains per sample: every steady grain sample is booked
    // to exactly one class and one bin, open hops at the end included.
    let per_sample: f64 = [&h.density_rest, &h.density_creep, &h.density_saltation]
        .iter()
        .flat_map(|d| d.iter())
        .sum::<f64>()
        * dy
        * s.domain.width;
    assert!((per_sample - n).abs() < 1e-9 * n, "{per_sample} vs {n}");
    // The densities agree with the profiles' total density, bin by bin.
    for (b, &d) in p.density.iter().enumerate() {
        let sum = h.density_rest[b] + h.density_creep[b] + h.density_saltation[b];
        assert!(
            (sum - d).abs() <= 1e-12 * d.max(1.0),
            "bin {b}: {sum} vs {d}"
        );
    }
    // Saltating grains live higher up than creeping ones.
    let mean_y = |d: &[f64]| {
        let w: f64 = d.iter().sum();
        d.iter()
            .enumerate()
            .map(|(b, &x)| x * (p.y_edges[b] + 0.5 * dy))
            .sum::<f64>()
            / w
    };
    assert!(mean_y(&h.density_saltation) > mean_y(&h.density_creep));
    // The share by number is the steady ratio of saltating to moving grain samples.
    let first = out.steady.as_ref().unwrap().first_steady_sample;
    let (mut salt, mut moving) = (0.0, 0.0);
    for k in first..r.t.len() {
        salt += h.frac_saltation[k];
        moving += 1.0 - h.frac_rest[k];
    }
    let share = salt / moving;
    assert!(
        (h.saltating_share - share).abs() < 1e-9,
        "{} vs {share}",
        h.saltating_share
    );
    let free = &r.free_flight;
    assert!(free.saltating_share >= 0.0 && free.saltating_share <= h.saltating_share);
    assert_eq!(r.lead_criterion, "hop");
}

#[test]
fn a_movie_frame_holds_the_grains_of_its_sample_and_its_q() {
    let mut s = common::small_bed(4.0);
    s.fluid.u_star = 8.0;
    let out = run(&s);
    let q = &out.flux.as_ref().unwrap().q;
    let m = out.frames.as_ref().unwrap();
    let keep = sediment_core::scenario::FramesConfig::default().count as usize;
    assert_eq!(m.len(), keep.min(q.len()));
    // The last frames of the run, one per sample, ending at its last sample.
    assert_eq!(*m.sample.last().unwrap() as usize, q.len() - 1);
    assert!(m.sample.windows(2).all(|w| w[1] == w[0] + 1));
    assert_eq!(m.x.len(), m.len() * out.n_grains);
    for f in 0..m.len() {
        let k = m.sample[f] as usize;
        let scale = q[k].abs().max(1.0);
        assert!(
            (m.q(f) - q[k]).abs() < 1e-5 * scale,
            "frame {f}: {} vs {}",
            m.q(f),
            q[k]
        );
    }
    assert!(m
        .x
        .iter()
        .all(|&x| (0.0..s.domain.width as f32).contains(&x)));
    assert!(m.class.iter().all(|&c| c <= 3), "every grain classed");
    assert!(m.class.contains(&3), "saltation at u* = 8");
    assert_eq!(m.criterion, "hop");
}

#[test]
fn bed_surface_of_a_lattice_lies_where_the_top_row_chords_fill_half_the_interior() {
    let (d, width, rows) = (0.5, 8.0, 6);
    let grains = lattice_rows(rows, d, width);
    let y_top = grains.iter().map(|g| g.y).fold(0.0, f64::max);
    let set = sediment_core::grain::GrainSet {
        grains: grains
            .iter()
            .map(|g| sediment_core::grain::Grain::new(g.x, g.y, 0.0, 0.0, 0.5 * g.d, 0.0))
            .collect(),
    };
    let slabs = surface::Slabs::new(width, 8.0, d, d);
    let mut phi = Vec::new();
    for fraction in [0.2, 0.5, 0.8] {
        let y_s = surface::bed_surface(&set, 0.0, 12.0, slabs, fraction, &mut phi);
        // Above the top row's centres only that row is present: its chords 2√(r² − u²)
        // per period d. The interior of a triangular packing is π/(2√3) = 0.9069 (the
        // one-diameter window adds < 0.03, i.e. < 0.002 l0 here); slabs of d/10 average
        // the chord and the crossing is interpolated between slab centres: within d/50.
        let phi_int = std::f64::consts::PI / (2.0 * 3f64.sqrt());
        let half_chord = 0.5 * fraction * phi_int * d;
        let u = (0.25 * d * d - half_chord * half_chord).sqrt();
        assert!(
            (y_s - (y_top + u)).abs() < 0.02 * d,
            "fraction {fraction}: y_s {y_s}, predicted {}",
            y_top + u
        );
    }
    // Half the interior: a tenth of a diameter below the bed's top.
    let y_s = surface::bed_surface(&set, 0.0, 12.0, slabs, 0.5, &mut phi);
    assert!((y_top + 0.5 * d - y_s) < 0.1 * d && y_s < y_top + 0.5 * d);
}

/// Rows of small grains (d 0.5) and one row of large grains (d 0.6), the large row at the
/// bottom or on top; returns the grains and the index the definition predicts.
fn layered(large_on_top: bool) -> (Vec<ExplicitGrain>, f64) {
    let width = 6.0;
    let small_rows = 3;
    let row = |y: f64, d: f64| -> Vec<ExplicitGrain> {
        let n = (width / (d * 1.01)).floor() as usize;
        (0..n)
            .map(|k| ExplicitGrain {
                x: (k as f64 + 0.5) * width / n as f64,
                y,
                vx: 0.0,
                vy: 0.0,
                d,
            })
            .collect()
    };
    let mut grains = Vec::new();
    let mut y = 0.0;
    let mut put = |d: f64, grains: &mut Vec<ExplicitGrain>| {
        let r = row(y + 0.5 * d + 1e-3, d);
        y += d + 2e-3;
        grains.extend(r);
    };
    if !large_on_top {
        put(0.6, &mut grains);
    }
    for _ in 0..small_rows {
        put(0.5, &mut grains);
    }
    if large_on_top {
        put(0.6, &mut grains);
    }
    let mean = |big: bool| {
        let c: Vec<f64> = grains
            .iter()
            .filter(|g| (g.d > 0.55) == big)
            .map(|g| g.y)
            .collect();
        c.iter().sum::<f64>() / c.len() as f64
    };
    let d_mean = grains.iter().map(|g| g.d).sum::<f64>() / grains.len() as f64;
    let index = (mean(true) - mean(false)) / d_mean;
    (grains, index)
}

#[test]
fn segregation_index_of_built_beds_is_what_its_definition_predicts() {
    for top in [true, false] {
        let (grains, predicted) = layered(top);
        let out = run(&explicit(grains, 6.0, 0.05));
        let g = out.segregation.unwrap();
        // Rows 0.5 apart (0.6 for the large row): large on top sit 2 diameters above the
        // small rows' mean, at the bottom 1.9 below.
        assert!(
            (g.index[0] - predicted).abs() < 1e-12,
            "large on top {top}: {} vs {predicted}",
            g.index[0]
        );
        assert!(if top {
            predicted > 1.9
        } else {
            predicted < -1.8
        });
        let profiles = out.profiles.unwrap();
        let total: f64 = profiles.density_large.iter().sum();
        assert!(total > 0.0);
        for b in 0..profiles.density.len() {
            let both = profiles.density_large[b] + profiles.density_small[b];
            assert!((both - profiles.density[b]).abs() <= 1e-12 * profiles.density[b]);
        }
    }
}

#[test]
fn a_grain_launched_high_above_a_resting_bed_is_saltation_in_its_flight() {
    // One row resting on an 8-wide plate, 2 % apart (a resting lattice of several rows
    // costs minutes of TC contacts); one grain leaves its top at v = (2, 6): apex 1.5 l0
    // (3 d) above its start, lands about 1 t0 later.
    let (d, width) = (0.5, 8.0);
    let mut grains = lattice_rows(1, d, width);
    for g in &mut grains {
        g.d = 0.98 * d;
        g.y = 0.49 * d;
    }
    let y_top = grains.iter().map(|g| g.y).fold(0.0, f64::max);
    grains.push(ExplicitGrain {
        x: 0.1,
        y: y_top + d,
        vx: 2.0,
        vy: 6.0,
        d,
    });
    let s = explicit(grains, width, 3.0);
    let mut sim = Simulation::new(&s).unwrap();
    let last = sim.n_grains() - 1;
    while sim.time() < 0.5 - 1e-9 {
        sim.step().unwrap();
    }
    let now = sim.regimes_now().unwrap();
    assert_eq!(now.grains[last], RegimeNow::Saltation);
    assert!(now.grains[..last].iter().all(|&c| c == RegimeNow::Rest));
    // By hops: the row rattles on the plate (in the bed), the launched grain is airborne
    // and 1.5 l0 above its take-off.
    assert_eq!(now.hops[last], sediment_core::HopNow::Saltation);
    assert!(now.hops[..last]
        .iter()
        .all(|&c| c == sediment_core::HopNow::Bed));
    assert!((now.bed_surface - y_top).abs() < 0.5 * d);
    sim.run_to_end().unwrap();
    let out = sim.finish();
    let r = out.regimes.unwrap();
    // It lands back on the top row about 1 t0 later (6/12 up, a little longer down: it
    // took off 0.5 l0 above the row's centres): every sample of the flight is saltation.
    for (k, &t) in r.t.iter().enumerate() {
        if t > 0.0 && t < 0.95 {
            let f = &r.free_flight;
            assert!((f.q_saltation[k] - 2.0 / width).abs() < 1e-12, "t = {t}");
            assert!((f.frac_saltation[k] - 1.0 / (sim_n(&r))).abs() < 1e-12);
        }
    }
    assert!(r.free_flight.flights_saltation >= 1);
    for (k, &t) in r.t.iter().enumerate() {
        if t > 0.0 && t < 0.95 {
            assert!(
                (r.hop.q_saltation[k] - 2.0 / width).abs() < 1e-12,
                "t = {t}"
            );
        }
    }
    assert!(r.hop.flights_saltation >= 1);
    // (After landing the single row on the elastic plate (v → −v) throws it up again: no
    // claim about later samples.)
}

fn sim_n(r: &sediment_core::RegimeSeries) -> f64 {
    // Fractions are per grain: 1 / N is the smallest nonzero one.
    1.0 / r
        .free_flight
        .frac_rest
        .iter()
        .chain(&r.free_flight.frac_creep)
        .chain(&r.free_flight.frac_saltation)
        .copied()
        .filter(|&f| f > 0.0)
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn the_observers_change_nothing_else_and_checkpoint_bit_identically() {
    let s = common::small_bed(3.0);
    let mut off = s.clone();
    off.observe.regimes = None;
    off.observe.segregation = false;
    off.observe.frames = None;
    let (a, b) = (run(&s), run(&off));
    assert!(a.regimes.is_some() && a.segregation.is_some() && a.frames.is_some());
    assert!(b.regimes.is_none() && b.segregation.is_none() && b.frames.is_none());
    assert_eq!(a.counters, b.counters);
    let bits = |o: &sediment_core::RunOutput| -> Vec<u64> {
        o.flux
            .as_ref()
            .unwrap()
            .q
            .iter()
            .map(|x| x.to_bits())
            .collect()
    };
    assert_eq!(bits(&a), bits(&b));

    let reference = serde_json::to_string(&a).unwrap();
    let mut sim = Simulation::new(&s).unwrap();
    for _ in 0..123 {
        sim.step().unwrap();
    }
    let (text, cp) = common::checkpoint_through_json(&sim);
    assert_eq!(serde_json::to_string(&cp).unwrap(), text);
    let mut resumed = Simulation::restore(cp).unwrap();
    resumed.run_to_end().unwrap();
    assert_eq!(serde_json::to_string(&resumed.finish()).unwrap(), reference);
}

#[test]
fn bad_regimes_parameters_name_the_field_and_range() {
    type Spoil = fn(&mut Scenario);
    let cases: [(Spoil, &str); 6] = [
        (
            |s| s.observe.regimes.as_mut().unwrap().rest_speed = 0.0,
            "observe.regimes.rest_speed",
        ),
        (
            |s| s.observe.regimes.as_mut().unwrap().surface_fraction = 1.0,
            "observe.regimes.surface_fraction",
        ),
        (
            |s| s.observe.regimes.as_mut().unwrap().saltation_height = f64::NAN,
            "observe.regimes.saltation_height",
        ),
        (
            |s| s.observe.regimes.as_mut().unwrap().bed_contact_time = -0.1,
            "observe.regimes.bed_contact_time",
        ),
        (
            |s| s.observe.frames.as_mut().unwrap().count = 0,
            "observe.frames.count",
        ),
        (
            |s| s.observe.frames.as_mut().unwrap().every = 0,
            "observe.frames.every",
        ),
    ];
    for (spoil, field) in cases {
        let mut s = Scenario::default();
        spoil(&mut s);
        let msg = s.validate().unwrap_err().to_string();
        assert!(msg.contains(field) && msg.contains("must be"), "{msg}");
        assert_eq!(msg.lines().count(), 1);
    }
}
