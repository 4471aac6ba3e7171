//! The observer interface, in the spirit of DynamO's output plugins: an observer is
//! initialised from the scenario (or absent, if the scenario does not ask for it), hears
//! the loop's samples, contacts, sync points and drag kicks, and finishes into a typed
//! record.
//!
//! Owns the trait and what the loop shows an observer at each call ([`Sample`], [`Kick`],
//! [`RunEnd`]). Every hook has an empty default, so an observer implements only what it
//! reads. Observers read and never write: a run with an observer off is bit-identical in
//! its physics. The fan-out over all of them is [`crate::observe`]'s.

use super::bins::BoxGeometry;
use super::split::PdfSplit;
use super::split::SteadyPart;
use crate::physics::event::Contact;
use crate::physics::fluid_column::{ColumnStress, FluidColumn};
use crate::physics::grain::GrainSet;
use crate::scenario::Scenario;

/// A sample instant as an observer sees it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sample<'a> {
    /// The instant (t0). Grains are read at it with `flight::vertical_at`, not advanced.
    pub t: f64,
    /// Whether this sample opens a new block of `block` samples (the MSER batch).
    pub new_block: bool,
    /// The grains.
    pub grains: &'a GrainSet,
    /// Each grain's flux velocity (l0/t0): what q sums (`observe.flux_velocity`).
    pub u: &'a [f64],
    /// The box.
    pub geometry: BoxGeometry,
    /// With fluid feedback on, the fluid column as it is at the instant.
    pub fluid: Option<FluidNow<'a>>,
}

/// The fluid column with feedback on, as a sample sees it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FluidNow<'a> {
    /// The grid and the profile in force.
    pub column: &'a FluidColumn,
    /// The averaged τ_g the profile follows from.
    pub stress: &'a ColumnStress,
}

/// A drag kick as an observer sees it: every grain at the common instant `t`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Kick<'a> {
    /// The kick's duration (t0): the drag acted over this long.
    pub dt: f64,
    /// The grains, after the kick (positions are those of the instant).
    pub grains: &'a GrainSet,
    /// Each grain's horizontal impulse from the kick (mass 1: Δv_x, l0/t0); 0 for a grain
    /// the fluid did not act on.
    pub impulse_x: &'a [f64],
}

/// The end of the run as an observer's `finish` sees it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RunEnd<'a> {
    /// q's steady part and how its errors are taken.
    pub steady: SteadyPart<'a>,
    /// q's steady mean (NaN without a steady state).
    pub q_sat: f64,
    /// Samples taken.
    pub samples: usize,
    /// Samples per block.
    pub block: usize,
    /// Interval between samples (t0).
    pub dt_sample: f64,
    /// The box.
    pub geometry: BoxGeometry,
    /// The velocity-PDF split over the steady part, which the regimes observer reports
    /// beside its own ([`PdfSplit::NONE`] without a PDF).
    pub pdf_split: PdfSplit,
}

impl RunEnd<'_> {
    /// First block of the steady part (0: the whole run, as without a steady state).
    pub fn first_block(&self) -> usize {
        self.steady.first.unwrap_or(0) / self.block
    }

    /// Samples from the first steady block on, at most `blocks` blocks' worth.
    pub fn samples_in(&self, blocks: usize) -> u64 {
        (self.samples.saturating_sub(self.first_block() * self.block)).min(blocks * self.block)
            as u64
    }
}

/// One observer of a run.
pub(crate) trait Observer {
    /// What it finishes into.
    type Record;

    /// The observer the scenario asks for (`None`: not asked for, and it costs nothing).
    fn init(s: &Scenario) -> Option<Self>
    where
        Self: Sized;

    /// A sample instant.
    fn on_sample(&mut self, _s: &Sample<'_>) {}

    /// A contact at instant `t`, before any velocity changes.
    fn on_contact(&mut self, _grains: &GrainSet, _c: Contact, _t: f64) {}

    /// A sync point at `t`, before the grains are streamed and kicked.
    fn on_sync(&mut self, _grains: &GrainSet, _t: f64) {}

    /// A drag kick.
    fn on_kick(&mut self, _k: &Kick<'_>) {}

    /// Whether it wants [`Observer::on_kick`] (the loop then records each grain's
    /// impulse, which it otherwise skips).
    fn hears_kicks(&self) -> bool {
        false
    }

    /// Its record of the run.
    fn finish(&self, end: &RunEnd<'_>) -> Self::Record;
}
