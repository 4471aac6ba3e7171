//! Build a scenario, run it to the end and read the observables: the saturated flux q_sat
//! of the log profile at one shear velocity, with its split into creep and saltation.
//!
//! ```text
//! cargo run --release -p sediment-core --example run_scenario -- [U_STAR] [T_END]
//! ```
//! (defaults 10 and 20 t0: a few seconds). The scene is docs/model.md's standard scene (L = 32,
//! six layers of a bidisperse bed) under the production numerics, what the shipped sweeps
//! run.

use sediment_core::{Numerics, Profile, Simulation};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let u_star: f64 = args.next().map_or(Ok(10.0), |a| a.parse())?;
    let t_end: f64 = args.next().map_or(Ok(20.0), |a| a.parse())?;

    // Every parameter is a field of `Scenario`, at docs/model.md's default; a numerics preset
    // sets the numerical choices (t_c, velocity floor, sleeping) in one go.
    let mut s = Numerics::Production.scenario();
    s.fluid.profile = Profile::Log;
    s.fluid.u_star = u_star;
    s.run.t_end = t_end;
    s.run.seed = 1;

    // `new` validates the scenario (a bad value is an error naming its field) and builds
    // the seeded bed; `run_to_end` steps from sync point to sync point.
    let mut sim = Simulation::new(&s)?;
    sim.run_to_end()?;
    let out = sim.finish();

    // q(t), sampled every `run.sample_interval`: print one sample per t0.
    let flux = out.flux.as_ref().expect("observe.flux is on by default");
    let per_t0 = (1.0 / s.run.sample_interval).round() as usize;
    for (t, q) in flux.t.iter().zip(&flux.q).step_by(per_t0) {
        println!("t = {t:5.1}  q = {q:9.3}");
    }

    // The steady state: MSER truncation of q(t), then batch means.
    match &out.steady {
        Some(st) => println!(
            "log u* = {u_star}: q_sat = {:.3} ± {:.3} after a transient of {:.1} t0",
            st.q_sat, st.q_sat_stderr, st.transient_length
        ),
        None => println!("the run is too short for a steady state"),
    }
    if let Some(r) = out.regimes.as_ref().map(|r| &r.hop) {
        println!(
            "of which creep {:.3} ± {:.3}, saltation {:.3} ± {:.3}",
            r.q_creep_sat, r.q_creep_sat_stderr, r.q_saltation_sat, r.q_saltation_sat_stderr
        );
    }
    let c = &out.counters;
    println!(
        "{} grains, {} events: {} pair collisions ({} made elastic by the TC model), {} plate contacts",
        out.n_grains,
        c.events(),
        c.pair_collisions,
        c.tc_elastic,
        c.plate_contacts
    );
    Ok(())
}
