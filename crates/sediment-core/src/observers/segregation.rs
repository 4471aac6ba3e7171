//! Size segregation: mean heights of the large and the small grains and a dimensionless
//! index, sampled with the other observables.
//!
//! Owns the split of the grains into two size classes and the segregation series. Which
//! grain is large is read off the grains themselves at the first sample: a grain is large
//! if its diameter exceeds the midpoint of the smallest and largest diameters present (for
//! docs/model.md's 0.5/0.6 mixture: d > 0.55). With a single size there is no large class and
//! the index is NaN. The per-class density profiles are binned with the other height
//! profiles ([`crate::observe`]), so they share its bins and steady part.
//!
//! **Index.** S = (ȳ_large − ȳ_small) / d_mean, the difference of the mean centre heights
//! above the plate in mean diameters (d_mean: mean diameter of the grains present). S > 0:
//! large grains above, as kinetic sieving in sheared beds predicts (Savage & Lun 1988, J.
//! Fluid Mech. 189:311; review: Gray 2018, Annu. Rev. Fluid Mech. 50:407; in bedload:
//! Ferdowsi et al. 2017, Nat. Commun. 8:1363). It is chosen over a normalised form such as
//! (ȳ_L − ȳ_S)/(ȳ_L + ȳ_S) because its unit (grain diameters) is the one segregation
//! moves in and does not depend on how thick the bed is. A random mixture does not give
//! exactly 0: a large grain resting on the plate has its centre 0.05 l0 higher than a small
//! one, so compare the index with its value at the start (the deposited bed is a random
//! mixture). Its steady value is [`crate::observers::steady::analyze`] of the index series itself
//! (its own MSER cut): segregation has its own time scale, unrelated to q's transient.

use super::observer::{Observer, RunEnd, Sample};
use crate::observers::steady;
use crate::output::SegregationSeries;
use crate::physics::flight::vertical_at;
use crate::physics::grain::GrainSet;
use crate::scenario::{Scenario, SteadyConfig};
use serde::{Deserialize, Serialize};

/// The definition in words, as stored with the series.
pub const DEFINITION: &str = "index = (mean centre height of large grains - mean centre height \
    of small grains) / mean diameter; large: diameter above the midpoint of the smallest and \
    largest present";

/// Diameter (l0) above which a grain is large: the midpoint of the smallest and largest
/// diameters present, or `None` if all grains have one size (within 10⁻⁹ relative).
pub fn large_above(grains: &GrainSet) -> Option<f64> {
    let (lo, hi) = grains
        .grains
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), g| {
            (lo.min(2.0 * g.radius), hi.max(2.0 * g.radius))
        });
    (hi > lo * (1.0 + 1e-9)).then_some(0.5 * (lo + hi))
}

/// Mean diameter of the grains present (l0); 0 for none.
pub fn mean_diameter(grains: &GrainSet) -> f64 {
    let n = grains.len().max(1) as f64;
    grains.grains.iter().map(|g| 2.0 * g.radius).sum::<f64>() / n
}

/// Size classes, fixed at the first sample.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
struct Classes {
    /// Diameter above which a grain is large (l0); `None`: one size only.
    large_above: Option<f64>,
    /// Mean diameter (l0).
    d_mean: f64,
}

/// The segregation observer. Serialisable: part of a checkpoint.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub(crate) struct SegregationAccumulator {
    gravity: f64,
    classes: Option<Classes>,
    /// Grains per class (fixed with the classes).
    n_large: u32,
    n_small: u32,
    t: Vec<f64>,
    /// Per sample Σ y of each class (sums, not means, so that an empty class stays finite
    /// in a checkpoint's JSON).
    sum_large: Vec<f64>,
    sum_small: Vec<f64>,
}

impl SegregationAccumulator {
    pub(crate) fn new(gravity: f64) -> Self {
        SegregationAccumulator {
            gravity,
            classes: None,
            n_large: 0,
            n_small: 0,
            t: Vec::new(),
            sum_large: Vec::new(),
            sum_small: Vec::new(),
        }
    }

    fn sample(&mut self, t: f64, grains: &GrainSet) {
        let c = *self.classes.get_or_insert_with(|| Classes {
            large_above: large_above(grains),
            d_mean: mean_diameter(grains),
        });
        let split = c.large_above.unwrap_or(f64::INFINITY);
        let (mut sl, mut nl, mut ss, mut ns) = (0.0, 0usize, 0.0, 0usize);
        for g in &grains.grains {
            let (y, _) = vertical_at(g, t, self.gravity);
            if 2.0 * g.radius > split {
                sl += y;
                nl += 1;
            } else {
                ss += y;
                ns += 1;
            }
        }
        (self.n_large, self.n_small) = (nl as u32, ns as u32);
        self.t.push(t);
        self.sum_large.push(sl);
        self.sum_small.push(ss);
    }

    fn series(&self, dt_sample: f64, cfg: &SteadyConfig) -> SegregationSeries {
        let mean = |s: &[f64], n: u32| -> Vec<f64> {
            s.iter()
                .map(|&x| if n > 0 { x / n as f64 } else { f64::NAN })
                .collect()
        };
        let (yl, ys) = (
            mean(&self.sum_large, self.n_large),
            mean(&self.sum_small, self.n_small),
        );
        let d_mean = self.classes.map_or(f64::NAN, |c| c.d_mean);
        let index: Vec<f64> = yl.iter().zip(&ys).map(|(a, b)| (a - b) / d_mean).collect();
        let st = if index.iter().all(|x| x.is_finite()) {
            steady::analyze(&index, dt_sample, cfg)
        } else {
            None
        };
        SegregationSeries {
            t: self.t.clone(),
            mean_height_large: yl,
            mean_height_small: ys,
            index,
            index_sat: st.as_ref().map_or(f64::NAN, |s| s.q_sat),
            index_sat_stderr: st.as_ref().map_or(f64::NAN, |s| s.q_sat_stderr),
            index_transient_length: st.as_ref().map_or(f64::NAN, |s| s.transient_length),
            definition: DEFINITION.to_string(),
        }
    }
}

impl Observer for SegregationAccumulator {
    type Record = SegregationSeries;

    fn init(s: &Scenario) -> Option<Self> {
        s.observe
            .segregation
            .then(|| SegregationAccumulator::new(s.gravity))
    }

    fn on_sample(&mut self, s: &Sample<'_>) {
        self.sample(s.t, s.grains);
    }

    fn finish(&self, end: &RunEnd<'_>) -> SegregationSeries {
        self.series(end.dt_sample, end.steady.cfg)
    }
}
