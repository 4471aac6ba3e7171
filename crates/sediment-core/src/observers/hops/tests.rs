use super::*;

const G: f64 = 12.0;

/// Grains 0 and 1 are test grains on the bed top at y = 1, grain 2 is part of the
/// bed; all three asleep (the bed itself) until launched.
fn grains() -> GrainSet {
    let mut gs = GrainSet {
        grains: vec![
            Grain::new(1.0, 1.0, 0.0, 0.0, 0.25, 0.0),
            Grain::new(3.0, 1.0, 0.0, 0.0, 0.25, 0.0),
            Grain::new(5.0, 0.75, 0.0, 0.0, 0.25, 0.0),
        ],
    };
    for g in &mut gs.grains {
        g.asleep = true;
    }
    gs
}

/// Sets grain `i` awake on a parabola launched at `t0` from height y0 with (vx, vy),
/// its clock at `t0` (the record of its last velocity change).
fn launch(gs: &mut GrainSet, i: usize, t0: f64, y0: f64, vx: f64, vy: f64) {
    let g = &mut gs.grains[i];
    (g.y, g.vx, g.vy, g.t, g.asleep) = (y0, vx, vy, t0, false);
}

const BED: BedRule = BedRule {
    contact_time: 0.1,
    speed: 1.0,
};

fn tracker(gs: &GrainSet) -> HopTracker {
    // Saltation above 0.5 l0 over take-off.
    let level = SaltationLevel {
        rise: 0.5,
        reference: HopReference::TakeOff,
    };
    HopTracker::new(gs, 0.0, BED, level, G, None)
}

/// Samples k = `from` .. `to` (at t = 0.1 k) with the grains' flux velocity their v_x,
/// at rest where it is 0.
fn samples(h: &mut HopTracker, gs: &GrainSet, from: usize, to: usize) {
    for k in from..to {
        let rest: Vec<bool> = gs.grains.iter().map(|g| g.vx == 0.0).collect();
        let u: Vec<f64> = gs.grains.iter().map(|g| g.vx).collect();
        h.sample(k, k as f64 * 0.1, gs, &rest, &u);
    }
}

#[test]
fn two_grains_colliding_in_the_air_make_one_hop_each() {
    let mut gs = grains();
    let mut h = tracker(&gs);
    // Both leave the bed at t = 0 with v_y = 6 (apex 1.5 above take-off at t = 0.5).
    launch(&mut gs, 0, 0.0, 1.0, 2.0, 6.0);
    launch(&mut gs, 1, 0.0, 1.0, -2.0, 6.0);
    h.bed(&gs, 0, 0.0);
    h.bed(&gs, 1, 0.0);
    samples(&mut h, &gs, 0, 3);
    // They meet at t = 0.3, rising, 1.26 above take-off: both airborne, the contact
    // is mid-air and ends neither hop; they swap v_x.
    h.pair(&gs, 0, 1, 0.3);
    let y = 1.0 + 6.0 * 0.3 - 0.5 * G * 0.09;
    launch(&mut gs, 0, 0.3, y, -2.0, 6.0 - G * 0.3);
    launch(&mut gs, 1, 0.3, y, 2.0, 6.0 - G * 0.3);
    samples(&mut h, &gs, 3, 10);
    // Both land at t = 1 on the plate-side bed (a bed contact each).
    h.bed(&gs, 0, 1.0);
    h.bed(&gs, 1, 1.0);
    let s = h.finish(1.0);
    assert_eq!((s.hops_saltation, s.hops_low), (2, 0));
    for k in 0..10 {
        assert_eq!(s.n_saltation[k], 2, "sample {k}");
        assert_eq!(s.creep[k], 0.0, "sample {k}: grain 2 rests at v_x = 0");
    }
    // The flux identity: every sample's v_x is booked once.
    assert_eq!(s.saltation[0], 0.0);
    assert_eq!(s.saltation[5], 0.0, "±2 cancel");
}

#[test]
fn a_low_hop_is_creep_and_a_grain_in_lasting_contact_is_in_the_bed() {
    let mut gs = grains();
    let mut h = tracker(&gs);
    // A hop of v_y = 2 rises 1/6 l0 (< 0.5) and lasts 1/3 t0: a low hop.
    launch(&mut gs, 0, 0.0, 1.0, 1.0, 2.0);
    h.bed(&gs, 0, 0.0);
    samples(&mut h, &gs, 0, 3);
    h.bed(&gs, 0, 1.0 / 3.0);
    // Then it rolls along the bed, touching it every 0.05 t0 (< 0.1): in the bed.
    launch(&mut gs, 0, 1.0 / 3.0, 1.0, 1.0, 0.0);
    for k in 3..8 {
        samples(&mut h, &gs, k, k + 1);
        for t in [k as f64 * 0.1 + 0.05, k as f64 * 0.1 + 0.1] {
            // On the sleeping bed (the engine's `Contact::Sleeper`).
            h.bed(&gs, 0, t);
        }
    }
    let s = h.finish(0.8);
    assert_eq!((s.hops_low, s.hops_saltation), (1, 0));
    assert_eq!(&s.n_low[..3], &[1, 1, 1]);
    assert_eq!(&s.n_bed[3..8], &[1, 1, 1, 1, 1]);
    assert!(s.saltation.iter().all(|&q| q == 0.0));
    assert!(s.creep.iter().all(|&q| q == 1.0));
}

#[test]
fn a_top_wall_reflection_mid_hop_leaves_it_one_hop() {
    let mut gs = grains();
    let mut h = tracker(&gs);
    launch(&mut gs, 0, 0.0, 1.0, 1.0, 6.0);
    h.bed(&gs, 0, 0.0);
    samples(&mut h, &gs, 0, 2);
    // A wall at y = 2.0 reflects it at the instant it gets there, rising.
    let t_w = (6.0 - (36.0f64 - 2.0 * G * 1.0).sqrt()) / G;
    h.air(&gs, 0, t_w);
    let vy = -(36.0f64 - 2.0 * G * 1.0).sqrt();
    launch(&mut gs, 0, t_w, 2.0, 1.0, vy);
    samples(&mut h, &gs, 2, 6);
    h.bed(&gs, 0, 0.6);
    samples(&mut h, &gs, 6, 7);
    let s = h.finish(0.6);
    assert_eq!(
        (s.hops_saltation, s.hops_low),
        (1, 0),
        "one hop, 1.0 above take-off"
    );
    assert_eq!(&s.n_saltation[..6], &[1; 6]);
    assert_eq!((s.n_saltation[6], s.n_bed[6]), (0, 1));
}

#[test]
fn a_hop_ends_on_a_creeping_grain_and_not_on_an_airborne_one() {
    let mut gs = grains();
    let mut h = tracker(&gs);
    // Grain 1 creeps: it touches the bed (grain 2) often.
    launch(&mut gs, 1, 0.0, 1.0, 0.5, 0.0);
    // Grain 0 saltates from t = 0.
    launch(&mut gs, 0, 0.0, 1.0, 3.0, 6.0);
    h.bed(&gs, 0, 0.0);
    for k in 0..9 {
        samples(&mut h, &gs, k, k + 1);
        for t in [k as f64 * 0.1 + 0.02, k as f64 * 0.1 + 0.07] {
            // Each bounce off the bed gives it its record anew: level, at 0.5 l0/t0.
            h.bed(&gs, 1, t);
            launch(&mut gs, 1, t, 1.0, 0.5, 0.0);
        }
    }
    // At t = 0.9 grain 0 lands on the creeping grain 1 (in the bed): its hop ends.
    assert!(h.in_bed(&gs, 1, 0.9) && !h.in_bed(&gs, 0, 0.9));
    h.pair(&gs, 0, 1, 0.9);
    assert!(h.recent(0, 0.9) && h.recent(1, 0.9));
    let s = h.finish(0.9);
    assert_eq!((s.hops_saltation, s.hops_low), (1, 0));
    assert!(s.n_saltation.iter().all(|&n| n == 1));
    assert!(
        s.n_bed.iter().all(|&n| n == 1),
        "grain 1 stays creep: {:?}",
        s.n_bed
    );
    // Had grain 1 been airborne (no contact for 0.1 t0), the contact would be mid-air.
    let mut gs = grains();
    launch(&mut gs, 0, 0.0, 1.0, 3.0, 6.0);
    launch(&mut gs, 1, 0.0, 1.0, 0.5, 0.0);
    let mut h2 = tracker(&gs);
    h2.bed(&gs, 0, 0.0);
    h2.bed(&gs, 1, 0.0);
    h2.pair(&gs, 0, 1, 0.5);
    assert!(!h2.recent(0, 0.5) && !h2.recent(1, 0.5));
    assert_eq!(
        h2.now(&gs, 0.5),
        vec![HopNow::Saltation, HopNow::Hop, HopNow::Hop]
    );
}

#[test]
fn a_fast_grain_is_not_the_bed_however_recently_it_touched_it() {
    // Grain 1 skims the bed top at 3 l0/t0 with bed contacts every 0.05 t0; grain 0,
    // airborne, meets it: a collision in a sheared layer, not a landing.
    let mut gs = grains();
    let mut h = tracker(&gs);
    launch(&mut gs, 0, 0.0, 1.0, 1.0, 6.0);
    launch(&mut gs, 1, 0.0, 1.0, 3.0, 0.0);
    h.bed(&gs, 0, 0.0);
    for k in 0..6 {
        samples(&mut h, &gs, k, k + 1);
        for t in [k as f64 * 0.1 + 0.02, k as f64 * 0.1 + 0.07] {
            h.bed(&gs, 1, t);
            launch(&mut gs, 1, t, 1.0, 3.0, 0.0);
        }
    }
    assert!(h.recent(1, 0.6) && !h.in_bed(&gs, 1, 0.6));
    h.pair(&gs, 0, 1, 0.6);
    assert!(!h.recent(0, 0.6), "the hop of grain 0 goes on");
    // Grain 1's own skimming is motion in the bed: bed contacts under 0.1 t0 apart.
    let s = h.finish(0.6);
    assert!(s.n_bed.iter().all(|&n| n == 1), "{:?}", s.n_bed);
    assert_eq!(s.n_saltation[..6], [1; 6]);
}

#[test]
fn under_the_bed_surface_reference_a_hop_must_clear_y_s_not_its_take_off() {
    // A hop 1.5 above its take-off (saltation by take-off) that stays below a bed
    // surface 1.2 above the take-off plus the 0.5 rise: a low hop by y_s.
    let run = |reference: HopReference| {
        let mut gs = grains();
        let level = SaltationLevel {
            rise: 0.5,
            reference,
        };
        let mut h = HopTracker::new(&gs, 0.0, BED, level, G, None);
        h.set_surface(2.2);
        launch(&mut gs, 0, 0.0, 1.0, 1.0, 6.0);
        h.bed(&gs, 0, 0.0);
        samples(&mut h, &gs, 0, 10);
        h.bed(&gs, 0, 1.0);
        let s = h.finish(1.0);
        (s.hops_saltation, s.hops_low)
    };
    assert_eq!(run(HopReference::TakeOff), (1, 0));
    assert_eq!(run(HopReference::BedSurface), (0, 1));
}

#[test]
fn an_open_hop_at_the_end_is_classified_from_its_apex_so_far() {
    let mut gs = grains();
    let mut h = tracker(&gs);
    launch(&mut gs, 0, 0.0, 1.0, 1.0, 6.0);
    h.bed(&gs, 0, 0.0);
    samples(&mut h, &gs, 0, 3);
    h.before_sync(&gs, 0.3);
    let s = h.finish(0.3);
    assert_eq!(
        (s.hops_saltation, s.hops_low),
        (1, 0),
        "1.26 above take-off at t = 0.3"
    );
    assert_eq!(&s.n_saltation[..3], &[1, 1, 1]);
    // Cut at t = 0.1, only 0.54 up... still above 0.5; at 0.05, in the bed still.
    let mut early = tracker(&gs);
    early.bed(&gs, 0, 0.0);
    samples(&mut early, &gs, 0, 1);
    early.before_sync(&gs, 0.08);
    let s = early.finish(0.08);
    assert_eq!((s.hops_saltation, s.hops_low, s.n_bed[0]), (0, 0, 1));
}
