//! Observers: what is measured at each sample instant, and only if the scenario asks.
//!
//! Owns the accumulation of q(t), the energy series, the velocity histogram and the height
//! profiles, and holds the regimes ([`crate::regimes`]) and segregation
//! ([`crate::segregation`]) observers, passing them the contacts the event loop reports. Histograms and profiles are accumulated per block of `m` samples (m = the MSER
//! batch size), so that once the steady-state analysis has chosen its truncation point (a
//! multiple of m) the steady part is summed exactly, without storing every sample. An
//! observable that was not asked for is `None` and its loop never runs. Samples read the
//! grains at the sample instant without advancing them. It does not decide when samples
//! happen (see [`crate::simulation`]).

use crate::displacement::Displacements;
use crate::event::Contact;
use crate::flight::vertical_at;
use crate::frames::FrameRecorder;
use crate::grain::GrainSet;
use crate::hops::HeightBins;
use crate::output::MovieFrames;
use crate::output::{
    EnergySeries, FluxSeries, HeightProfiles, RegimeSeries, SegregationSeries, VelocityPdf,
};
use crate::regimes::{PdfSplit, RegimeSnapshot, RegimesAccumulator};
use crate::scenario::{FluxVelocity, PdfConfig, Scenario, SteadyConfig};
use crate::segregation::{large_above, SegregationAccumulator};
use serde::{Deserialize, Serialize};

/// Geometry a sample needs.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
struct Frame {
    width: f64,
    height: f64,
    gravity: f64,
}

/// Velocity histogram, one block of counts per `block` samples.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
struct PdfAccumulator {
    cfg: PdfConfig,
    /// Row-major blocks × height_bins × bins.
    counts: Vec<u32>,
    under: Vec<u64>,
    over: Vec<u64>,
    /// Row-major blocks × bins: Σ v_x per velocity bin (all heights), for the flux of the
    /// grains above the PDF's interior minimum.
    sum_vx: Vec<f64>,
    /// Per block: Σ v_x of the overflow.
    over_vx: Vec<f64>,
}

/// Height profiles, one block per `block` samples.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
struct ProfileAccumulator {
    bins: usize,
    /// Row-major blocks × bins.
    count: Vec<u32>,
    sum_vx: Vec<f64>,
    /// Row-major blocks × bins: count of large grains.
    count_large: Vec<u32>,
    /// Diameter above which a grain is large, fixed at the first sample (`None`: one size).
    large_above: Option<f64>,
}

/// All observers of a run. Serialisable: it is part of a checkpoint.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Observers {
    frame: Frame,
    block: usize,
    samples: usize,
    dt_sample: f64,
    flux_velocity: FluxVelocity,
    displacements: Displacements,
    flux: Option<FluxSeries>,
    energy: Option<EnergySeries>,
    pdf: Option<PdfAccumulator>,
    profiles: Option<ProfileAccumulator>,
    regimes: Option<RegimesAccumulator>,
    segregation: Option<SegregationAccumulator>,
    /// Absent in checkpoints written before frames existed: such a run keeps none.
    #[serde(default)]
    frames: Option<FrameRecorder>,
}

impl Observers {
    /// Observers the scenario asks for.
    pub fn new(s: &Scenario) -> Self {
        let o = &s.observe;
        Observers {
            frame: Frame {
                width: s.domain.width,
                height: s.domain.height,
                gravity: s.gravity,
            },
            block: s.steady.mser_batch.max(1) as usize,
            samples: 0,
            dt_sample: s.run.sample_interval,
            flux_velocity: o.flux_velocity,
            displacements: Displacements::default(),
            flux: o.flux.then(FluxSeries::default),
            energy: o.energy.then(EnergySeries::default),
            pdf: o.pdf.clone().map(|cfg| PdfAccumulator {
                cfg,
                counts: Vec::new(),
                under: Vec::new(),
                over: Vec::new(),
                sum_vx: Vec::new(),
                over_vx: Vec::new(),
            }),
            profiles: o.profiles.as_ref().map(|p| ProfileAccumulator {
                bins: p.bins as usize,
                count: Vec::new(),
                sum_vx: Vec::new(),
                count_large: Vec::new(),
                large_above: None,
            }),
            regimes: o.regimes.map(|cfg| {
                let heights = o.profiles.as_ref().map(|p| HeightBins {
                    bins: (p.bins as usize).min(u16::MAX as usize + 1),
                    height: s.domain.height,
                    block: s.steady.mser_batch.max(1) as usize,
                });
                RegimesAccumulator::new(
                    cfg,
                    s.domain.width,
                    s.domain.height,
                    s.gravity,
                    s.drag.interval,
                    heights,
                )
            }),
            segregation: o
                .segregation
                .then(|| SegregationAccumulator::new(s.gravity)),
            frames: o
                .frames
                .map(|cfg| FrameRecorder::new(cfg, s.domain.width, s.gravity)),
        }
    }

    /// The event loop moved grain `i` by a periodic wrap, from x = `before` to `after`.
    #[inline]
    pub(crate) fn wrapped(&mut self, i: usize, before: f64, after: f64) {
        self.displacements.wrapped(i, before, after);
    }

    /// The event loop reports a contact at instant `t`, before any velocity changes.
    #[inline]
    pub(crate) fn contact(&mut self, grains: &GrainSet, c: Contact, t: f64) {
        if let Some(r) = &mut self.regimes {
            r.contact(grains, c, t);
        }
    }

    /// The event loop is at sync point `t`, before streaming the grains and the drag kick.
    #[inline]
    pub(crate) fn before_sync(&mut self, grains: &GrainSet, t: f64) {
        if let Some(r) = &mut self.regimes {
            r.before_sync(grains, t);
        }
    }

    /// The regimes at sync point `t` (every grain's clock at `t`), if observed.
    pub fn regimes_now(&self, grains: &GrainSet, t: f64) -> Option<RegimeSnapshot> {
        self.regimes.as_ref().and_then(|r| r.now(grains, t))
    }

    /// The regimes and segregation series, steady values over q's steady part from sample
    /// `first` (`None`: q has no steady state).
    pub fn finish_regimes(
        &self,
        first: Option<usize>,
        cfg: &SteadyConfig,
    ) -> (Option<RegimeSeries>, Option<SegregationSeries>) {
        let split = match (&self.pdf, first) {
            (Some(p), Some(k)) => {
                p.fast_split(k / self.block, self.frame, self.samples, self.block)
            }
            _ => PdfSplit::NONE,
        };
        let regimes = self
            .regimes
            .as_ref()
            .map(|r| r.finish(first, cfg, self.dt_sample, split));
        let segregation = self
            .segregation
            .as_ref()
            .map(|s| s.finish(self.dt_sample, cfg));
        (regimes, segregation)
    }

    /// The movie frames kept, if `observe.frames`.
    pub fn finish_frames(&self) -> Option<MovieFrames> {
        let criterion = match &self.regimes {
            Some(r) => r.criterion_name(),
            None => "none",
        };
        self.frames.as_ref().map(|f| f.finish(criterion))
    }

    /// Number of samples taken.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The flux series so far, if collected.
    pub fn flux(&self) -> Option<&FluxSeries> {
        self.flux.as_ref()
    }

    /// Records every requested observable at instant `t`. Fluxes (q, its height profile,
    /// its split) are built from each grain's velocity of `observe.flux_velocity`
    /// ([`crate::displacement`]); distributions (the PDF's counts, the classes, the energy)
    /// from the instant's state.
    pub fn sample(&mut self, t: f64, grains: &GrainSet) {
        let f = self.frame;
        let new_block = self.samples % self.block == 0;
        let u = self.displacements.sample(t, grains, self.flux_velocity);
        if let Some(flux) = &mut self.flux {
            flux.t.push(t);
            flux.q.push(u.iter().sum::<f64>() / f.width);
        }
        if let Some(e) = &mut self.energy {
            let n = grains.len().max(1) as f64;
            let (mut kx, mut ky) = (0.0, 0.0);
            for g in &grains.grains {
                let (_, vy) = vertical_at(g, t, f.gravity);
                kx += 0.5 * g.vx * g.vx;
                ky += 0.5 * vy * vy;
            }
            e.t.push(t);
            e.kx.push(kx / n);
            e.ky.push(ky / n);
        }
        if let Some(p) = &mut self.pdf {
            p.sample(t, grains, u, f, new_block);
        }
        if let Some(p) = &mut self.profiles {
            p.sample(t, grains, u, f, new_block);
        }
        if let Some(r) = &mut self.regimes {
            r.sample(t, grains, u);
        }
        if let Some(s) = &mut self.segregation {
            s.sample(t, grains);
        }
        if let Some(fr) = self.frames.as_mut().filter(|fr| fr.wants(self.samples)) {
            let (classes, y_s) = match &self.regimes {
                Some(r) => r.frame_classes(grains, t),
                None => (Vec::new(), f64::NAN),
            };
            fr.record(self.samples, t, grains, u, &classes, y_s);
        }
        self.samples += 1;
    }

    /// Final observables, averaging histograms and profiles from sample `first` on (rounded
    /// down to a block boundary; 0 = the whole run).
    pub fn finish(
        &self,
        first: usize,
    ) -> (
        Option<FluxSeries>,
        Option<EnergySeries>,
        Option<VelocityPdf>,
        Option<HeightProfiles>,
    ) {
        let first_block = first / self.block;
        let f = self.frame;
        let samples_from = |blocks: usize| -> u64 {
            (self.samples.saturating_sub(first_block * self.block)).min(blocks * self.block) as u64
        };
        let pdf = self.pdf.as_ref().map(|p| {
            let blocks = p.under.len();
            p.finish(first_block, f, samples_from(blocks))
        });
        let profiles = self.profiles.as_ref().map(|p| {
            let blocks = p.count.len() / p.bins.max(1);
            p.finish(first_block, f, samples_from(blocks))
        });
        (self.flux.clone(), self.energy.clone(), pdf, profiles)
    }
}

fn bin_of(v: f64, lo: f64, hi: f64, n: usize) -> Option<usize> {
    if !(v >= lo && v < hi) {
        return None;
    }
    Some((((v - lo) / (hi - lo) * n as f64) as usize).min(n - 1))
}

fn edges(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|k| lo + (hi - lo) * k as f64 / n as f64)
        .collect()
}

impl PdfAccumulator {
    fn row(&self) -> usize {
        (self.cfg.bins * self.cfg.height_bins) as usize
    }

    /// Counts each grain's v_x at `t`; sums its flux velocity `u` per bin.
    fn sample(&mut self, t: f64, grains: &GrainSet, u: &[f64], f: Frame, new_block: bool) {
        let (nb, nh) = (self.cfg.bins as usize, self.cfg.height_bins as usize);
        if new_block {
            self.counts.extend(std::iter::repeat_n(0, self.row()));
            self.under.push(0);
            self.over.push(0);
            self.sum_vx.extend(std::iter::repeat_n(0.0, nb));
            self.over_vx.push(0.0);
        }
        let base = self.counts.len() - self.row();
        let vbase = self.sum_vx.len() - nb;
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
                    self.sum_vx[vbase + b] += u;
                }
                None if g.vx < self.cfg.v_min => self.under[last] += 1,
                None => {
                    self.over[last] += 1;
                    self.over_vx[last] += u;
                }
            }
        }
    }

    fn finish(&self, first_block: usize, f: Frame, samples: u64) -> VelocityPdf {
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
    fn fast_split(&self, first_block: usize, f: Frame, samples: usize, block: usize) -> PdfSplit {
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
        for blk in self.sum_vx.chunks_exact(nb).skip(first_block) {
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

impl ProfileAccumulator {
    /// Bins each grain by its height at `t`, with its flux velocity `u`.
    fn sample(&mut self, t: f64, grains: &GrainSet, u: &[f64], f: Frame, new_block: bool) {
        if self.count.is_empty() {
            self.large_above = large_above(grains);
        }
        if new_block {
            self.count.extend(std::iter::repeat_n(0, self.bins));
            self.sum_vx.extend(std::iter::repeat_n(0.0, self.bins));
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
            self.sum_vx[base + b] += u;
            self.count_large[base + b] += (2.0 * g.radius > split) as u32;
        }
    }

    fn finish(&self, first_block: usize, f: Frame, samples: u64) -> HeightProfiles {
        let n = self.bins;
        let (mut count, mut sum, mut large) = (vec![0u64; n], vec![0.0; n], vec![0u64; n]);
        for ((c, s), cl) in self
            .count
            .chunks_exact(n)
            .zip(self.sum_vx.chunks_exact(n))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grain::Grain;

    fn still_grains(vx: &[f64]) -> GrainSet {
        GrainSet {
            grains: vx
                .iter()
                .enumerate()
                .map(|(k, &v)| Grain::new(k as f64, 1.0 + k as f64, v, 0.0, 0.25, 0.0))
                .collect(),
        }
    }

    #[test]
    fn flux_is_total_horizontal_momentum_over_width() {
        let s = Scenario::default();
        let mut o = Observers::new(&s);
        o.sample(0.0, &still_grains(&[1.0, 2.0, 5.0]));
        assert!((o.flux().unwrap().q[0] - 8.0 / 32.0).abs() < 1e-15);
    }

    #[test]
    fn pdf_integrates_to_one_and_profiles_integrate_to_the_flux() {
        let s = Scenario::default();
        let mut o = Observers::new(&s);
        let grains = still_grains(&[0.5, 1.5, 2.5, 3.5]);
        for k in 0..10 {
            o.sample(0.1 * k as f64, &grains);
        }
        let (_, _, pdf, prof) = o.finish(0);
        let pdf = pdf.unwrap();
        let dv = pdf.v_edges[1] - pdf.v_edges[0];
        let integral: f64 = pdf.density.iter().sum::<f64>() * dv;
        assert!((integral - 1.0).abs() < 1e-12);
        let prof = prof.unwrap();
        let dy = prof.y_edges[1] - prof.y_edges[0];
        let q: f64 = prof.flux.iter().sum::<f64>() * dy;
        assert!((q - 8.0 / 32.0).abs() < 1e-12);
        assert_eq!(prof.samples, 10);
    }

    #[test]
    fn unrequested_observables_are_absent() {
        let mut s = Scenario::default();
        s.observe.pdf = None;
        s.observe.profiles = None;
        s.observe.energy = false;
        let mut o = Observers::new(&s);
        o.sample(0.0, &still_grains(&[1.0]));
        let (flux, energy, pdf, prof) = o.finish(0);
        assert!(flux.is_some() && energy.is_none() && pdf.is_none() && prof.is_none());
    }

    #[test]
    fn interior_minimum_is_found_between_two_populations_only() {
        // A creep peak near 0 and a second population around bin 30.
        let bimodal: Vec<u64> = (0..60)
            .map(|k| {
                let k = k as f64;
                (10_000.0 * (-(k / 3.0).powi(2)).exp()
                    + 2_000.0 * (-((k - 30.0) / 6.0).powi(2)).exp()) as u64
            })
            .collect();
        let m = interior_minimum(&bimodal).unwrap();
        assert!((8..20).contains(&m), "minimum at {m}");
        // A decaying tail with a few stray counts far out has none.
        let mut tail: Vec<u64> = (0..60)
            .map(|k| (10_000.0 * (-(k as f64) / 4.0).exp()) as u64)
            .collect();
        tail[50] = 9;
        assert_eq!(interior_minimum(&tail), None);
    }

    #[test]
    fn steady_part_excludes_early_blocks() {
        let s = Scenario::default();
        let mut o = Observers::new(&s);
        for k in 0..10 {
            let v = if k < 5 { -1.5 } else { 2.5 };
            o.sample(0.1 * k as f64, &still_grains(&[v]));
        }
        let (_, _, pdf, _) = o.finish(5);
        let pdf = pdf.unwrap();
        let dv = pdf.v_edges[1] - pdf.v_edges[0];
        let b = ((2.5 - pdf.v_edges[0]) / dv) as usize;
        assert!((pdf.density[b] * dv - 1.0).abs() < 1e-12);
        assert_eq!(pdf.samples, 5);
    }
}
