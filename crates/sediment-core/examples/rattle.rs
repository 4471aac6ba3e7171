//! Where a standard-scene bed spends its events, and which of its grains move (issue #11).
//!
//! `rattle PROFILE U WARMUP WINDOW [KEY=VALUE ...]` runs the standard scene (t_c = 1e-5,
//! seed 1) for WARMUP t0, then over WINDOW t0 prints the CPU seconds and events per t0,
//! the mean q, the share of events and of q by height (bins of 0.5 l0, by the lower-index
//! grain of each event), and, by starting height, how many grains stayed within 0.01 l0 of
//! where the window began, and the window's flux from the grains' displacements, from the
//! observer's samples, from the velocities before each kick and from Σ v_x half-way between
//! kicks. The observer's reading is the interval mean (the displacements again, up to the
//! window's first interval); `observe.flux_velocity=instant` shows the old instant reading,
//! which carries half a kick on a held bed. KEY=VALUE overrides any scenario field by its JSON path
//! (`'sleep.policy={"stillness":{}}'`, `collision.elastic_speed=0.03`). The events of grains that stay
//! still bound what any scheme that leaves moving grains exact can save.
//!
//! ```text
//! cargo build --release -p sediment-core --example rattle
//! target/release/examples/rattle log 1.25 8 4
//! ```
use sediment_core::Simulation;
use sediment_core::{EventHandler, PhysicalEvent};
use std::ops::ControlFlow;

#[path = "support/scene_args.rs"]
mod scene_args;
use scene_args::standard_scene_from;

struct Tally {
    by_height: [u64; 16],
    q_sum: f64,
    q_n: u64,
    width: f64,
    q_by_height: [f64; 16],
    /// Drag interval and the next mid-interval instant (q sampled there as well).
    dt_drag: f64,
    next_mid: f64,
    mid_sum: f64,
    mid_n: u64,
}
impl Tally {
    /// Σ v_x / L at every mid-interval instant up to `t` (velocities are constant between
    /// events in x, so the state before the event at `t` is the state at those instants).
    fn mid_samples(&mut self, sim: &Simulation, t: f64) {
        while self.next_mid <= t {
            self.mid_sum += sim.grains().momentum_x() / self.width;
            self.mid_n += 1;
            self.next_mid += self.dt_drag;
        }
    }
}
impl EventHandler for Tally {
    fn before_event(
        &mut self,
        sim: &Simulation,
        t: f64,
        e: Option<PhysicalEvent>,
    ) -> ControlFlow<()> {
        self.mid_samples(sim, t);
        let i = match e {
            Some(PhysicalEvent::Pair(a, _))
            | Some(PhysicalEvent::Plate(a))
            | Some(PhysicalEvent::Surface(a)) => a,
            None => return ControlFlow::Continue(()),
        };
        let y = sim.grains().grains[i].y;
        self.by_height[((y / 0.5) as usize).min(15)] += 1;
        ControlFlow::Continue(())
    }
    fn before_sync(&mut self, sim: &Simulation, t: f64) {
        self.mid_samples(sim, t);
        self.q_sum += sim.grains().momentum_x() / self.width;
        self.q_n += 1;
        for g in &sim.grains().grains {
            self.q_by_height[((g.y / 0.5) as usize).min(15)] += g.vx / self.width;
        }
    }
}

fn thread_cpu() -> f64 {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").unwrap();
    1e-9 * text
        .split_whitespace()
        .next()
        .unwrap()
        .parse::<f64>()
        .unwrap()
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let warm: f64 = a[3].parse().unwrap();
    let win: f64 = a[4].parse().unwrap();
    let mut s = standard_scene_from(&a[1], &a[2]);
    s.run.t_end = warm + win;
    let mut json = serde_json::to_value(&s).unwrap();
    for kv in &a[5..] {
        let (k, v) = kv.split_once('=').unwrap();
        let mut node = &mut json;
        let parts: Vec<&str> = k.split('.').collect();
        for p in &parts[..parts.len() - 1] {
            node = node.get_mut(*p).unwrap();
        }
        node[parts[parts.len() - 1]] =
            serde_json::from_str(v).unwrap_or(serde_json::Value::String(v.into()));
    }
    let s: sediment_core::Scenario = serde_json::from_value(json).unwrap();
    let mut sim = Simulation::new(&s).unwrap();
    while sim.time() < warm - 1e-9 {
        sim.step().unwrap();
    }
    let c0 = *sim.counters();
    let cpu0 = thread_cpu();
    let mut tally = Tally {
        by_height: [0; 16],
        q_sum: 0.0,
        q_n: 0,
        width: s.domain.width,
        q_by_height: [0.0; 16],
        dt_drag: s.drag.interval,
        next_mid: sim.time() + 0.5 * s.drag.interval,
        mid_sum: 0.0,
        mid_n: 0,
    };
    let start: Vec<(f64, f64)> = sim.grains().grains.iter().map(|g| (g.x, g.y)).collect();
    while !sim.is_finished() {
        sim.step_with(&mut tally).unwrap();
    }
    let cpu = (thread_cpu() - cpu0) / win;
    let c1 = *sim.counters();
    let pairs = (c1.pair_collisions - c0.pair_collisions) as f64 / win;
    let tc = (c1.tc_elastic - c0.tc_elastic) as f64 / win;
    let plate = (c1.plate_contacts - c0.plate_contacts) as f64 / win;
    let asleep = sim.grains().grains.iter().filter(|g| g.asleep).count();
    println!(
        "{} u*={} {:?}: cpu/t0 {cpu:.3} pairs/t0 {pairs:.3e} tc {tc:.3e} plate/t0 {plate:.3e} q_win {:.4} asleep_end {asleep}",
        a[1], a[2], &a[5..], tally.q_sum / tally.q_n as f64
    );
    let tot: u64 = tally.by_height.iter().sum();
    let f: Vec<String> = tally
        .by_height
        .iter()
        .map(|&c| format!("{:.2}", c as f64 / tot as f64))
        .collect();
    println!("  event share by height bin (0.5 l0): {}", f.join(" "));
    let qh: Vec<String> = tally
        .q_by_height
        .iter()
        .map(|&q| format!("{:.3}", q / tally.q_n as f64))
        .collect();
    println!("  q by height bin: {}", qh.join(" "));
    // Grains by their start height: how far each moved over the window.
    let l = s.domain.width;
    let mut n = [0u32; 16];
    let mut still = [0u32; 16];
    let mut disp = [0.0f64; 16];
    let mut sum_dx = 0.0;
    for (g, &(x0, y0)) in sim.grains().grains.iter().zip(&start) {
        let mut dx = (g.x - x0).rem_euclid(l);
        if dx > l / 2.0 {
            dx -= l;
        }
        sum_dx += dx;
        let d = (dx * dx + (g.y - y0).powi(2)).sqrt();
        let b = ((y0 / 0.5) as usize).min(15);
        n[b] += 1;
        disp[b] += d;
        if d < 0.01 {
            still[b] += 1;
        }
    }
    let dd: Vec<String> = (0..16)
        .filter(|&b| n[b] > 0)
        .map(|b| {
            format!(
                "[{}] n{} still{} mean|d|{:.2e}",
                b,
                n[b],
                still[b],
                disp[b] / n[b] as f64
            )
        })
        .collect();
    println!(
        "  displacement over window by start-height bin: {}",
        dd.join("; ")
    );
    // The flux three ways over the window: from the grains' displacements (what moved),
    // from the observer's samples (`observe.flux_velocity`: interval means, or Σ v_x between
    // the two half kicks of a sync point if `instant`) and
    // from the velocities just before each sync point's kick (`q_win` above).
    let out = sim.finish();
    let flux = out.flux.expect("the standard scene observes the flux");
    let window: Vec<f64> = flux
        .t
        .iter()
        .zip(&flux.q)
        .filter(|(t, _)| **t > warm + 1e-9)
        .map(|(_, q)| *q)
        .collect();
    println!(
        "  q over the window: from displacements {:.4}, observer samples {:.4} ({} samples), before the kicks {:.4}, mid-interval {:.4}",
        sum_dx / (l * win),
        window.iter().sum::<f64>() / window.len() as f64,
        window.len(),
        tally.q_sum / tally.q_n as f64,
        tally.mid_sum / tally.mid_n as f64
    );
}
