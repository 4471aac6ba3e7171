use super::*;
use crate::physics::grain::Grain;
use crate::scenario::SteadyConfig;

const G: f64 = 12.0;
const D: f64 = 0.5;

/// Two touching rows of resting disks (d = 0.5) over a 4-wide box: the bed top row's
/// centres at y = 0.25 + 0.5 √3/2, and a test grain (the last) given by the caller.
fn bed_and(test: Grain) -> GrainSet {
    let mut grains = Vec::new();
    for row in 0..2 {
        let y = 0.5 * D + row as f64 * D * 0.75f64.sqrt();
        for k in 0..8 {
            let x = (k as f64 + 0.5 * row as f64) * D;
            grains.push(Grain::new(x, y, 0.0, 0.0, 0.5 * D, 0.0));
        }
    }
    grains.push(test);
    GrainSet { grains }
}

/// The tests' trajectories are made, so the flux velocity is the instant's v_x.
fn instant_vx(grains: &GrainSet) -> Vec<f64> {
    grains.grains.iter().map(|g| g.vx).collect()
}

/// The observer at a saltation height of 1 mean diameter, the geometry these trajectories
/// were made for (the default moved to 2 d; the level is a parameter, its value not what is
/// tested here).
fn observer() -> RegimesAccumulator {
    let cfg = RegimesConfig {
        saltation_height: 1.0,
        ..RegimesConfig::default()
    };
    RegimesAccumulator::new(cfg, 4.0, 4.0, G, 0.01, None)
}

/// Runs the made trajectory of the last grain: samples every 0.1 t0 up to `t_end` with
/// the grain moved by `motion(t)` (position and velocity set at the sample's instant,
/// its clock there), contacts with bed grain 8 at the instants in `contacts`.
fn run(
    test: Grain,
    t_end: f64,
    contacts: &[f64],
    motion: impl Fn(f64) -> (f64, f64, f64, f64),
) -> RegimeSeries {
    let mut grains = bed_and(test);
    let last = grains.len() - 1;
    let mut o = observer();
    let mut pending = contacts.to_vec();
    let steps = (t_end / 0.1).round() as usize;
    for k in 0..=steps {
        let t = k as f64 * 0.1;
        while let Some(&tc) = pending.first() {
            if tc > t {
                break;
            }
            let (x, y, vx, vy) = motion(tc);
            let g = &mut grains.grains[last];
            (g.x, g.y, g.vx, g.vy, g.t) = (x, y, vx, vy, tc);
            o.contact(&grains, Contact::Pair(last, 8), tc);
            pending.remove(0);
        }
        let (x, y, vx, vy) = motion(t);
        let g = &mut grains.grains[last];
        (g.x, g.y, g.vx, g.vy, g.t) = (x, y, vx, vy, t);
        for b in &mut grains.grains[..last] {
            b.t = t;
        }
        o.before_sync(&grains, t);
        o.sample(t, &grains, &instant_vx(&grains));
    }
    o.series(
        SteadyPart {
            first: Some(0),
            cfg: &SteadyConfig::default(),
        },
        f64::NAN,
        0.1,
        PdfSplit::NONE,
    )
}

fn top_row() -> f64 {
    0.5 * D + D * 0.75f64.sqrt()
}

#[test]
fn a_grain_sliding_along_the_bed_top_is_creep() {
    // On top of the bed at vx = 2, bumping into it every 0.05 t0.
    let y = top_row() + D * 0.75f64.sqrt();
    let slide = |t: f64| (0.25 + 2.0 * t, y, 2.0, 0.0);
    let contacts: Vec<f64> = (1..40).map(|k| k as f64 * 0.05 + 0.001).collect();
    let r = run(
        Grain::new(0.25, y, 2.0, 0.0, 0.25, 0.0),
        2.0,
        &contacts,
        slide,
    );
    let n = 17.0;
    for k in 0..r.t.len() {
        assert_eq!(r.free_flight.q_saltation[k], 0.0);
        assert!((r.free_flight.q_creep[k] - 2.0 / 4.0).abs() < 1e-15);
        assert!((r.free_flight.frac_creep[k] - 1.0 / n).abs() < 1e-15);
        assert!((r.free_flight.frac_rest[k] - 16.0 / n).abs() < 1e-15);
    }
}

#[test]
fn a_grain_on_a_high_parabola_is_saltation_from_take_off_to_landing() {
    // Leaves the bed top at t = 0 with v_y = 6: apex 1.5 l0 (3 d) above it at t = 0.5,
    // lands back at t = 1.0; then rests on the bed.
    let y0 = top_row() + D * 0.75f64.sqrt();
    let fly = move |t: f64| {
        if t <= 1.0 {
            (
                1.0 + 3.0 * t,
                y0 + 6.0 * t - 0.5 * G * t * t,
                3.0,
                6.0 - G * t,
            )
        } else {
            (4.0, y0, 0.0, 0.0)
        }
    };
    // The contact at landing is taken with the grain's record at take-off, as in the
    // engine (the record is its last velocity change): the apex comes from the parabola.
    let mut grains = bed_and(Grain::new(1.0, y0, 3.0, 6.0, 0.25, 0.0));
    let last = grains.len() - 1;
    let mut o = observer();
    for k in 0..=20 {
        let t = k as f64 * 0.1;
        if (t - 1.0).abs() < 1e-9 {
            // Landing: the record is still the take-off one (no sync in between).
            o.contact(&grains, Contact::Pair(last, 8), 1.0);
            let (x, y, vx, vy) = fly(1.5);
            let g = &mut grains.grains[last];
            (g.x, g.y, g.vx, g.vy, g.t) = (x, y, vx, vy, 1.0);
        }
        for b in &mut grains.grains[..last] {
            b.t = t;
        }
        if t > 1.0 {
            grains.grains[last].t = t;
        }
        o.sample(t, &grains, &instant_vx(&grains));
    }
    let r = o.series(
        SteadyPart {
            first: Some(0),
            cfg: &SteadyConfig::default(),
        },
        f64::NAN,
        0.1,
        PdfSplit::NONE,
    );
    assert!(r.bed_surface[0] < y0 + 0.5 * D && r.bed_surface[0] > y0 - D);
    for k in 0..r.t.len() {
        let t = r.t[k];
        if t < 1.0 - 1e-9 {
            assert!(
                (r.free_flight.q_saltation[k] - 3.0 / 4.0).abs() < 1e-15,
                "t = {t}"
            );
            assert_eq!(r.free_flight.q_creep[k], 0.0);
        } else {
            // The landing sample and after: at rest (v = 0 from t = 1).
            assert_eq!(r.free_flight.q_saltation[k], 0.0, "t = {t}");
            assert!((r.free_flight.frac_rest[k] - 1.0).abs() < 1e-15);
        }
    }
    assert_eq!(
        (
            r.free_flight.flights_saltation,
            r.free_flight.flights_open_at_end
        ),
        (1, 0)
    );
}

#[test]
fn a_low_hop_is_creep_and_a_grain_at_rest_is_rest() {
    // A hop of v_y = 2 rises 1/6 l0 (a third of a diameter): creep.
    let y0 = top_row() + D * 0.75f64.sqrt();
    let hop = move |t: f64| {
        let t = t % (1.0 / 3.0);
        (1.0, y0 + 2.0 * t - 0.5 * G * t * t, 1.0, 2.0 - G * t)
    };
    let contacts: Vec<f64> = (1..6).map(|k| k as f64 / 3.0).collect();
    let r = run(
        Grain::new(1.0, y0, 1.0, 2.0, 0.25, 0.0),
        2.0,
        &contacts,
        hop,
    );
    assert!(r.free_flight.q_saltation.iter().all(|&q| q == 0.0));
    assert!(r
        .free_flight
        .q_creep
        .iter()
        .all(|&q| (q - 0.25).abs() < 1e-15));
    let still = |_: f64| (1.0, y0, 0.0, 0.0);
    let r = run(Grain::new(1.0, y0, 0.0, 0.0, 0.25, 0.0), 1.0, &[], still);
    assert!(r.free_flight.frac_rest.iter().all(|&f| f == 1.0));
    assert!(r
        .free_flight
        .q_creep
        .iter()
        .chain(&r.free_flight.q_saltation)
        .all(|&q| q == 0.0));
}

#[test]
fn a_flight_still_open_at_the_end_is_classified_from_its_apex_so_far() {
    let y0 = top_row() + D * 0.75f64.sqrt();
    let fly = move |t: f64| (1.0, y0 + 6.0 * t - 0.5 * G * t * t, 1.0, 6.0 - G * t);
    // Ends at t = 0.3, rising, 1.26 l0 above take-off: already saltation.
    let r = run(Grain::new(1.0, y0, 1.0, 6.0, 0.25, 0.0), 0.3, &[], fly);
    assert!(r
        .free_flight
        .q_saltation
        .iter()
        .all(|&q| (q - 0.25).abs() < 1e-15));
    assert_eq!(r.free_flight.flights_open_at_end, 1);
    // v_y = 3 would rise 0.375 l0, above the saltation level (y_s ≈ top row + 0.22,
    // plus one diameter: top row + 0.72, take-off at top row + 0.43); cut at t = 0.1,
    // 0.24 l0 up, it is still below the level and is booked as creep: the bias the
    // module docs name.
    let slow = move |t: f64| (1.0, y0 + 3.0 * t - 0.5 * G * t * t, 1.0, 3.0 - G * t);
    let r = run(Grain::new(1.0, y0, 1.0, 3.0, 0.25, 0.0), 0.1, &[], slow);
    assert!(r
        .free_flight
        .q_creep
        .iter()
        .all(|&q| (q - 0.25).abs() < 1e-15));
    let r = run(Grain::new(1.0, y0, 1.0, 3.0, 0.25, 0.0), 0.3, &[], slow);
    assert!(r
        .free_flight
        .q_saltation
        .iter()
        .all(|&q| (q - 0.25).abs() < 1e-15));
}

#[test]
fn highest_point_of_a_rising_parabola_is_its_apex() {
    let g = Grain::new(0.0, 1.0, 0.0, 6.0, 0.25, 0.0);
    // v²/(2g) = 36/24 = 1.5 above the start, reached at t = 0.5.
    assert!((highest_until(&g, 2.0, 12.0) - 2.5).abs() < 1e-15);
    let rising = highest_until(&g, 0.25, 12.0);
    assert!((rising - (1.0 + 6.0 * 0.25 - 6.0 * 0.0625)).abs() < 1e-15);
    let falling = Grain::new(0.0, 1.0, 0.0, -1.0, 0.25, 0.0);
    assert_eq!(highest_until(&falling, 0.5, 12.0), 1.0);
}
