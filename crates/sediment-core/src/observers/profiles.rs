//! Height profiles: grain counts, flux velocities and the large grains' counts per height
//! bin, per block of samples, averaged over the steady part at the end. Owns nothing of
//! when samples happen.

use super::bins::{bin_of, edges, BoxGeometry};
use super::observer::{Observer, RunEnd, Sample};
use crate::observers::segregation::large_above;
use crate::output::HeightProfiles;
use crate::physics::flight::vertical_at;
use crate::physics::grain::GrainSet;
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// Height profiles, one block per `block` samples.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub(crate) struct ProfileAccumulator {
    bins: usize,
    /// Row-major blocks × bins.
    count: Vec<u32>,
    #[serde(rename = "sum_vx")]
    sum_u: Vec<f64>,
    /// Row-major blocks × bins: count of large grains.
    count_large: Vec<u32>,
    /// Diameter above which a grain is large, fixed at the first sample (`None`: one size).
    large_above: Option<f64>,
}

impl ProfileAccumulator {
    /// Empty profiles of `bins` height bins.
    fn new(bins: usize) -> Self {
        ProfileAccumulator {
            bins,
            count: Vec::new(),
            sum_u: Vec::new(),
            count_large: Vec::new(),
            large_above: None,
        }
    }

    /// Bins each grain by its height at `t`, with its flux velocity `u`.
    fn sample(&mut self, t: f64, grains: &GrainSet, u: &[f64], f: BoxGeometry, new_block: bool) {
        if self.count.is_empty() {
            self.large_above = large_above(grains);
        }
        if new_block {
            self.count.extend(std::iter::repeat_n(0, self.bins));
            self.sum_u.extend(std::iter::repeat_n(0.0, self.bins));
            self.count_large.extend(std::iter::repeat_n(0, self.bins));
        }
        let base = self.count.len() - self.bins;
        let split = self.large_above.unwrap_or(f64::INFINITY);
        for (g, &u) in grains.grains.iter().zip(u) {
            let (y, _) = vertical_at(g, t, f.gravity);
            let b = bin_of(y, 0.0, f.height, self.bins).unwrap_or(if y < 0.0 {
                0
            } else {
                self.bins - 1
            });
            self.count[base + b] += 1;
            self.sum_u[base + b] += u;
            self.count_large[base + b] += (2.0 * g.radius > split) as u32;
        }
    }

    fn steady(&self, first_block: usize, f: BoxGeometry, samples: u64) -> HeightProfiles {
        let n = self.bins;
        let (mut count, mut sum, mut large) = (vec![0u64; n], vec![0.0; n], vec![0u64; n]);
        for ((c, s), cl) in self
            .count
            .chunks_exact(n)
            .zip(self.sum_u.chunks_exact(n))
            .zip(self.count_large.chunks_exact(n))
            .skip(first_block)
        {
            for b in 0..n {
                count[b] += c[b] as u64;
                sum[b] += s[b];
                large[b] += cl[b] as u64;
            }
        }
        let dy = f.height / n as f64;
        let area = f.width * dy * samples.max(1) as f64;
        HeightProfiles {
            y_edges: edges(0.0, f.height, n),
            density: count.iter().map(|&c| c as f64 / area).collect(),
            mean_vx: count
                .iter()
                .zip(&sum)
                .map(|(&c, &s)| if c > 0 { s / c as f64 } else { f64::NAN })
                .collect(),
            flux: sum.iter().map(|&s| s / area).collect(),
            density_large: large.iter().map(|&c| c as f64 / area).collect(),
            density_small: count
                .iter()
                .zip(&large)
                .map(|(&c, &l)| (c - l) as f64 / area)
                .collect(),
            samples,
        }
    }
}

impl Observer for ProfileAccumulator {
    type Record = HeightProfiles;

    fn init(s: &Scenario) -> Option<Self> {
        s.observe
            .profiles
            .as_ref()
            .map(|p| ProfileAccumulator::new(p.bins as usize))
    }

    fn on_sample(&mut self, s: &Sample<'_>) {
        self.sample(s.t, s.grains, s.u, s.geometry, s.new_block);
    }

    fn finish(&self, end: &RunEnd<'_>) -> HeightProfiles {
        let samples = end.samples_in(self.count.len() / self.bins.max(1));
        self.steady(end.first_block(), end.geometry, samples)
    }
}
