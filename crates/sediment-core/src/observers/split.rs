//! The flux split's statistics: the steady means of a split's per-sample series, the
//! steady share by number, and the velocity-PDF split's numbers (`PdfSplit`) as a
//! [`FluxSplit`].
//!
//! Owns those steady statistics. The split's shape, [`FluxSplit`] and [`SplitCriterion`](crate::output::SplitCriterion),
//! is a record of [`crate::output`]; how each criterion classifies a grain sample is its own
//! module's: [`crate::hops`], [`crate::regimes`] (contact-free flights),
//! [`crate::velocity_pdf`] (the PDF's minimum).

use crate::observers::steady;
use crate::output::FluxSplit;
use crate::scenario::SteadyConfig;

/// The steady means of a split's per-sample series: what every split is read with.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SteadyPart<'a> {
    /// First steady sample (`None`: q has no steady state).
    pub first: Option<usize>,
    /// How the errors are taken.
    pub cfg: &'a SteadyConfig,
}

impl SteadyPart<'_> {
    /// Mean of `x` over the steady part and its batch-means error (NaN, NaN without one).
    pub fn mean(&self, x: &[f64]) -> (f64, f64) {
        self.first
            .and_then(|k| steady::batch_means(&x[k.min(x.len())..], self.cfg.batches as usize))
            .unwrap_or((f64::NAN, f64::NAN))
    }

    /// Σ `num` over the steady part divided by Σ `den` over the same samples: the share of
    /// the moving grains in a class, a ratio of means (NaN without a steady part or
    /// without moving grains).
    pub fn share(&self, num: &[u32], den: &[u32]) -> f64 {
        let Some(k) = self.first else { return f64::NAN };
        let n: u64 = num.iter().skip(k).map(|&x| x as u64).sum();
        let d: u64 = den.iter().skip(k).map(|&x| x as u64).sum();
        if d == 0 {
            f64::NAN
        } else {
            n as f64 / d as f64
        }
    }
}

/// The velocity-PDF split of a run's steady part, as [`crate::observe`] computes it from
/// the histogram (NaN and 0 where the PDF has no interior minimum or was not collected).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PdfSplit {
    /// Velocity of the interior minimum (l0/t0).
    pub min_velocity: f64,
    /// Steady flux of the grains faster than it (l0²/t0).
    pub q_fast: f64,
    /// Grain samples faster than it over the steady part.
    pub n_fast: u64,
}

impl PdfSplit {
    /// No split: no minimum, or no PDF.
    pub(crate) const NONE: PdfSplit = PdfSplit {
        min_velocity: f64::NAN,
        q_fast: f64::NAN,
        n_fast: 0,
    };
}

impl PdfSplit {
    /// The split as a [`FluxSplit`]: the fast grains' steady flux is saltation, the rest of
    /// `q_sat` creep; the share by number over the moving grains `n_moving` per sample. No
    /// per-sample series and no per-run errors (the seeds give them).
    pub(crate) fn flux_split(&self, q_sat: f64, n_moving: &[u32], steady: SteadyPart) -> FluxSplit {
        let share = match steady.first {
            Some(k) if self.min_velocity.is_finite() => {
                let d: u64 = n_moving.iter().skip(k).map(|&x| x as u64).sum();
                if d == 0 {
                    f64::NAN
                } else {
                    self.n_fast as f64 / d as f64
                }
            }
            _ => f64::NAN,
        };
        FluxSplit {
            q_creep_sat: q_sat - self.q_fast,
            q_saltation_sat: self.q_fast,
            saltating_share: share,
            split_velocity: self.min_velocity,
            ..FluxSplit::none(PDF_DEFINITION)
        }
    }
}

/// The velocity-PDF split in words.
const PDF_DEFINITION: &str = "pdf: over q's steady part, the grain samples faster than the \
    steady v_x PDF's interior minimum (the deepest local minimum above the main peak of its \
    5-bin running sum followed by a rise of at least 10 % and 3 sqrt(counts), reaching 1 % \
    of the peak; bin centre) and the overflow are saltation, the rest of q_sat creep; none \
    where the PDF has no such minimum";
