//! The elastic hard-disk gas: conservation, no overlaps, and the Enskog collision rate.

mod common;
use sediment_core::Simulation;

fn kinetic_energy(sim: &Simulation) -> f64 {
    sim.grains()
        .grains
        .iter()
        .map(|g| 0.5 * (g.vx * g.vx + g.vy * g.vy))
        .sum()
}

#[test]
fn elastic_gas_conserves_energy_and_never_overlaps_over_a_million_collisions() {
    let s = common::elastic_gas(1000, 0.3, 0.5, sediment_core::scenario::MAX_T_END);
    let mut sim = Simulation::new(&s).unwrap();
    let e0 = kinetic_energy(&sim);
    let mut worst_overlap: f64 = 0.0;
    let mut worst_drift: f64 = 0.0;
    while sim.counters().pair_collisions < 1_000_000 {
        sim.step().unwrap();
        worst_overlap = worst_overlap.max(sim.max_overlap());
        worst_drift = worst_drift.max((kinetic_energy(&sim) / e0 - 1.0).abs());
    }
    eprintln!(
        "{} collisions: energy drift {worst_drift:.2e}, overlap {worst_overlap:.2e}",
        sim.counters().pair_collisions
    );
    assert!(worst_drift < 1e-10, "relative energy drift {worst_drift:e}");
    assert!(
        worst_overlap < 1e-9,
        "overlap {worst_overlap:e} of a diameter"
    );
}

/// Enskog: per-grain collision frequency ω = 2 σ n χ √(π T / m) in 2-D, with Henderson's
/// contact value χ = (1 − 7φ/16)/(1 − φ)² and T = ⟨v²⟩/2 per degree of freedom (m = 1).
#[test]
fn collision_rate_of_equal_disks_matches_enskog_within_5_percent() {
    let (n, phi) = (2000u32, 0.2);
    let s = common::elastic_gas(n, phi, 1.0, sediment_core::scenario::MAX_T_END);
    let mut sim = Simulation::new(&s).unwrap();
    // Let the lattice melt and the velocities thermalise first.
    while sim.counters().pair_collisions < 200_000 {
        sim.step().unwrap();
    }
    let (c0, t0) = (sim.counters().pair_collisions, sim.time());
    while sim.counters().pair_collisions < c0 + 1_000_000 {
        sim.step().unwrap();
    }
    let rate = (sim.counters().pair_collisions - c0) as f64 / (sim.time() - t0);
    let temperature = kinetic_energy(&sim) / n as f64 / 1.0; // Σ v²/2 / N = T (2 dof × T/2)
    let area = s.domain.width * (s.domain.height - 1.0);
    let density = n as f64 / area;
    let chi = (1.0 - 7.0 * phi / 16.0) / (1.0 - phi).powi(2);
    let omega = 2.0 * 1.0 * density * chi * (std::f64::consts::PI * temperature).sqrt();
    let enskog = 0.5 * n as f64 * omega;
    let ratio = rate / enskog;
    eprintln!("collision rate {rate:.1}/t0, Enskog {enskog:.1}/t0, ratio {ratio:.4}");
    assert!(
        (ratio - 1.0).abs() < 0.05,
        "measured {rate:.0}/t0, Enskog {enskog:.0}/t0, ratio {ratio:.4}"
    );
}
