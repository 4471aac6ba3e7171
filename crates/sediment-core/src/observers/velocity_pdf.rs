//! The velocity histogram and its split: counts of v_x per block of samples (so the steady
//! part is summed exactly once the MSER cut is known), the normalised PDF over the steady
//! part, and the flux split at its interior minimum (`PdfSplit`, the cruder of the three
//! criteria of [`crate::split`]). Owns nothing of when samples happen.

use super::bins::{bin_of, edges, BoxGeometry};
use super::observer::{Observer, RunEnd, Sample};
use crate::observers::split::PdfSplit;
use crate::output::VelocityPdf;
use crate::physics::flight::vertical_at;
use crate::physics::grain::GrainSet;
use crate::scenario::PdfConfig;
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// Velocity histogram, one block of counts per `block` samples.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub(crate) struct PdfAccumulator {
    cfg: PdfConfig,
    /// Row-major blocks × height_bins × bins.
    counts: Vec<u32>,
    under: Vec<u64>,
    over: Vec<u64>,
    /// Row-major blocks × bins: Σ flux velocity u per velocity bin (all heights), for the flux of the
    /// grains above the PDF's interior minimum.
    #[serde(rename = "sum_vx")]
    sum_u: Vec<f64>,
    /// Per block: Σ v_x of the overflow.
    over_vx: Vec<f64>,
}

impl PdfAccumulator {
    /// An empty histogram of `cfg`'s bins.
    pub(crate) fn new(cfg: PdfConfig) -> Self {
        PdfAccumulator {
            cfg,
            counts: Vec::new(),
            under: Vec::new(),
            over: Vec::new(),
            sum_u: Vec::new(),
            over_vx: Vec::new(),
        }
    }

    fn row(&self) -> usize {
        (self.cfg.bins * self.cfg.height_bins) as usize
    }

    /// Counts each grain's v_x at `t`; sums its flux velocity `u` per bin.
    fn sample(&mut self, t: f64, grains: &GrainSet, u: &[f64], f: BoxGeometry, new_block: bool) {
        let (nb, nh) = (self.cfg.bins as usize, self.cfg.height_bins as usize);
        if new_block {
            self.counts.extend(std::iter::repeat_n(0, self.row()));
            self.under.push(0);
            self.over.push(0);
            self.sum_u.extend(std::iter::repeat_n(0.0, nb));
            self.over_vx.push(0.0);
        }
        let base = self.counts.len() - self.row();
        let vbase = self.sum_u.len() - nb;
        let last = self.under.len() - 1;
        for (g, &u) in grains.grains.iter().zip(u) {
            let hb = if nh == 1 {
                0
            } else {
                let (y, _) = vertical_at(g, t, f.gravity);
                bin_of(y, 0.0, f.height, nh).unwrap_or(if y < 0.0 { 0 } else { nh - 1 })
            };
            match bin_of(g.vx, self.cfg.v_min, self.cfg.v_max, nb) {
                Some(b) => {
                    self.counts[base + hb * nb + b] += 1;
                    self.sum_u[vbase + b] += u;
                }
                None if g.vx < self.cfg.v_min => self.under[last] += 1,
                None => {
                    self.over[last] += 1;
                    self.over_vx[last] += u;
                }
            }
        }
    }

    fn steady(&self, first_block: usize, f: BoxGeometry, samples: u64) -> VelocityPdf {
        let row = self.row();
        let mut total = vec![0u64; row];
        for block in self.counts.chunks_exact(row).skip(first_block) {
            for (t, &c) in total.iter_mut().zip(block) {
                *t += c as u64;
            }
        }
        let n_in: u64 = total.iter().sum();
        let dv = (self.cfg.v_max - self.cfg.v_min) / self.cfg.bins as f64;
        let norm = if n_in > 0 {
            1.0 / (n_in as f64 * dv)
        } else {
            0.0
        };
        VelocityPdf {
            v_edges: edges(self.cfg.v_min, self.cfg.v_max, self.cfg.bins as usize),
            height_edges: edges(0.0, f.height, self.cfg.height_bins as usize),
            density: total.iter().map(|&c| c as f64 * norm).collect(),
            underflow: self.under.iter().skip(first_block).sum(),
            overflow: self.over.iter().skip(first_block).sum(),
            samples,
        }
    }
}

/// Smoothing window of the velocity-PDF split (bins).
const SPLIT_SMOOTHING: usize = 5;

/// Interior minimum of a histogram (see [`crate::regimes`], "The velocity-PDF split"): the
/// deepest local minimum above the main peak of the `SPLIT_SMOOTHING`-bin running sum that
/// is followed by a value higher by at least 10 % and 3 √(counts), and at least 1 % of the
/// peak.
pub fn interior_minimum(counts: &[u64]) -> Option<usize> {
    let n = counts.len();
    let h = SPLIT_SMOOTHING / 2;
    let s: Vec<f64> = (0..n)
        .map(|k| {
            counts[k.saturating_sub(h)..(k + h + 1).min(n)]
                .iter()
                .sum::<u64>() as f64
        })
        .collect();
    let peak = (0..n).fold(0, |best, k| if s[k] > s[best] { k } else { best });
    // Largest value after each bin.
    let mut after = vec![0.0f64; n];
    for k in (0..n.saturating_sub(1)).rev() {
        after[k] = after[k + 1].max(s[k + 1]);
    }
    let mut best: Option<usize> = None;
    for k in peak + 1..n.saturating_sub(1) {
        let local = s[k] <= s[k - 1] && s[k] <= s[k + 1];
        let rise = after[k] - s[k];
        // A population, not a few stray counts in the tail: at least 1 % of the peak.
        let population = after[k] >= 0.01 * s[peak];
        let significant = rise >= 0.1 * s[k] && rise >= 3.0 * (s[k] + after[k]).sqrt();
        if local && population && significant && best.is_none_or(|b| s[k] < s[b]) {
            best = Some(k);
        }
    }
    best
}

impl PdfAccumulator {
    /// The split at the interior minimum over the blocks from `first_block` on
    /// ([`PdfSplit::NONE`] where there is none).
    pub(crate) fn fast_split(
        &self,
        first_block: usize,
        f: BoxGeometry,
        samples: usize,
        block: usize,
    ) -> PdfSplit {
        let nb = self.cfg.bins as usize;
        let mut counts = vec![0u64; nb];
        for blk in self.counts.chunks_exact(self.row()).skip(first_block) {
            for (k, &c) in blk.iter().enumerate() {
                counts[k % nb] += c as u64;
            }
        }
        let Some(m) = interior_minimum(&counts) else {
            return PdfSplit::NONE;
        };
        let over: u64 = self.over.iter().skip(first_block).sum();
        let n_fast = counts[m + 1..].iter().sum::<u64>() + over;
        let mut fast = 0.0;
        for blk in self.sum_u.chunks_exact(nb).skip(first_block) {
            fast += blk[m + 1..].iter().sum::<f64>();
        }
        fast += self.over_vx.iter().skip(first_block).sum::<f64>();
        let steady_samples = samples.saturating_sub(first_block * block).max(1);
        let dv = (self.cfg.v_max - self.cfg.v_min) / nb as f64;
        PdfSplit {
            min_velocity: self.cfg.v_min + (m as f64 + 0.5) * dv,
            q_fast: fast / (f.width * steady_samples as f64),
            n_fast,
        }
    }
}

impl Observer for PdfAccumulator {
    type Record = VelocityPdf;

    fn init(s: &Scenario) -> Option<Self> {
        s.observe.pdf.clone().map(PdfAccumulator::new)
    }

    fn on_sample(&mut self, s: &Sample<'_>) {
        self.sample(s.t, s.grains, s.u, s.geometry, s.new_block);
    }

    fn finish(&self, end: &RunEnd<'_>) -> VelocityPdf {
        let samples = end.samples_in(self.under.len());
        self.steady(end.first_block(), end.geometry, samples)
    }
}
