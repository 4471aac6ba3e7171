//! The grain-borne shear stress profile τ_g(y): per height, the horizontal drag force on
//! the grains whose centres lie above it, per unit box width, averaged over q's steady
//! part. At the plate it is the whole drag on the bed per unit width; where it reaches the
//! fluid's stress τ = u*², the fixed profile hands the grains all the momentum the fluid
//! carries (the fluid-feedback diagnostic needs it).
//!
//! Owns the accumulation from the loop's drag kicks (each grain's impulse, binned by its
//! centre height at the kick, per block of samples so the steady part is summed exactly)
//! and the [`GrainStress`] record. It counts every grain the fluid acts on, asleep or not:
//! an awake grain adds the drag the engine applies, a sleeping one (not kicked) the drag
//! the kick would give it at rest, which its contacts hold. So a resting bed carries the
//! same τ_g with sleeping on and off. Kicks between two samples belong to the later
//! sample's block; kicks after the last sample are not counted.

use super::bins::{bin_of, edges};
use super::observer::{Kick, Observer, RunEnd, Sample};
use crate::observers::steady;
use crate::output::GrainStress;
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// The τ_g observer. Serialisable: part of a checkpoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct GrainStressAccumulator {
    bins: usize,
    height: f64,
    width: f64,
    batches: usize,
    /// Σ impulse per height bin since the last sample.
    pending: Vec<f64>,
    /// Σ kick durations since the last sample (t0).
    pending_dt: f64,
    /// Row-major blocks × bins: Σ impulse per height bin.
    impulse: Vec<f64>,
    /// Per block: Σ kick durations (t0).
    dt: Vec<f64>,
}

impl Observer for GrainStressAccumulator {
    type Record = GrainStress;

    /// On with the height profiles, on their bins.
    fn init(s: &Scenario) -> Option<Self> {
        let bins = s.observe.profiles.as_ref()?.bins as usize;
        Some(GrainStressAccumulator {
            bins,
            height: s.domain.height,
            width: s.domain.width,
            batches: s.steady.batches as usize,
            pending: vec![0.0; bins],
            pending_dt: 0.0,
            impulse: Vec::new(),
            dt: Vec::new(),
        })
    }

    fn on_kick(&mut self, k: &Kick<'_>) {
        for (g, &p) in k.grains.grains.iter().zip(k.impulse_x) {
            if p != 0.0 {
                let b = bin_of(g.y, 0.0, self.height, self.bins).unwrap_or(if g.y < 0.0 {
                    0
                } else {
                    self.bins - 1
                });
                self.pending[b] += p;
            }
        }
        self.pending_dt += k.dt;
    }

    fn hears_kicks(&self) -> bool {
        true
    }

    fn on_sample(&mut self, s: &Sample<'_>) {
        if s.new_block {
            self.impulse.extend(std::iter::repeat_n(0.0, self.bins));
            self.dt.push(0.0);
        }
        let base = self.impulse.len() - self.bins;
        for (acc, p) in self.impulse[base..].iter_mut().zip(&mut self.pending) {
            *acc += std::mem::take(p);
        }
        *self.dt.last_mut().expect("a block is open") += std::mem::take(&mut self.pending_dt);
    }

    fn finish(&self, end: &RunEnd<'_>) -> GrainStress {
        let first = end.first_block().min(self.dt.len());
        let blocks: Vec<Vec<f64>> = self
            .impulse
            .chunks_exact(self.bins)
            .skip(first)
            .map(above)
            .collect();
        let dts = &self.dt[first..];
        let duration: f64 = dts.iter().sum();
        let tau = (0..self.bins)
            .map(|b| blocks.iter().map(|blk| blk[b]).sum::<f64>() / (self.width * duration))
            .collect();
        let tau_stderr = (0..self.bins)
            .map(|b| {
                let per_block: Vec<f64> = blocks
                    .iter()
                    .zip(dts)
                    .map(|(blk, &dt)| blk[b] / (self.width * dt))
                    .collect();
                steady::batch_means(&per_block, self.batches).map_or(f64::NAN, |(_, e)| e)
            })
            .collect();
        GrainStress {
            y_edges: edges(0.0, self.height, self.bins),
            tau,
            tau_stderr,
            duration,
            definition: DEFINITION.into(),
        }
    }
}

/// Per bin, the sum over it and every bin above: what the grains above its lower edge
/// carry.
fn above(per_bin: &[f64]) -> Vec<f64> {
    let mut out = per_bin.to_vec();
    for b in (0..out.len().saturating_sub(1)).rev() {
        out[b] += out[b + 1];
    }
    out
}

const DEFINITION: &str = "tau_g(y) = (1/L) sum over the grains with centre height >= y of \
    the drag force on them (impulse of each drag kick / its duration, mass 1; a sleeping \
    grain, not kicked, counts the kick it would get at rest), averaged over q's steady \
    part; at y = 0 the whole drag on the grains per unit width";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::grain::{Grain, GrainSet};

    #[test]
    fn each_height_carries_the_drag_on_the_grains_above_it() {
        let mut s = Scenario::default();
        s.domain.width = 2.0;
        s.domain.height = 4.0;
        s.observe.profiles.as_mut().unwrap().bins = 4;
        let mut o = GrainStressAccumulator::init(&s).unwrap();
        let grains = GrainSet {
            grains: vec![
                Grain::new(0.5, 0.5, 0.0, 0.0, 0.25, 0.0),
                Grain::new(1.0, 2.5, 0.0, 0.0, 0.25, 0.0),
            ],
        };
        let geometry = super::super::bins::BoxGeometry {
            width: 2.0,
            height: 4.0,
            gravity: 12.0,
        };
        for k in 0..4 {
            o.on_kick(&Kick {
                dt: 0.5,
                grains: &grains,
                impulse_x: &[0.1, 0.3],
            });
            o.on_sample(&Sample {
                t: k as f64,
                new_block: k % 2 == 0,
                grains: &grains,
                u: &[0.0, 0.0],
                geometry,
                fluid: None,
            });
        }
        let cfg = crate::scenario::SteadyConfig::default();
        let end = RunEnd {
            steady: crate::observers::split::SteadyPart {
                first: Some(0),
                cfg: &cfg,
            },
            q_sat: 0.0,
            samples: 4,
            block: 2,
            dt_sample: 1.0,
            geometry,
            pdf_split: crate::observers::split::PdfSplit::NONE,
        };
        let r = o.finish(&end);
        // Forces 0.2 and 0.6 per unit mass over a width of 2.
        let want = [0.4, 0.3, 0.3, 0.0];
        for (t, w) in r.tau.iter().zip(want) {
            assert!((t - w).abs() < 1e-15, "{:?}", r.tau);
        }
        assert_eq!(r.duration, 2.0);
    }
}
