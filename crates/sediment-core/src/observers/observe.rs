//! The fan-out over every observer of a run: builds the ones the scenario asks for, calls
//! each through the `Observer` interface (`observer.rs`) at the loop's samples, contacts, sync points and
//! drag kicks, and gathers their typed records at the end ([`Records`]).
//!
//! Owns the list of observers (one field each, in [`Observers`]; `each_observer!` is the
//! one place that names them all), the flux velocities a sample hands every observer
//! ([`crate::displacement`]), and the movie frames, which read the regimes observer's
//! classes at each frame and so are called after it. It does not decide when samples
//! happen (see [`crate::simulation`]). An observable that was not asked for is `None` and
//! costs nothing.
//!
//! **Adding an observable**: write its observer and record in a module of its own
//! (`impl Observer`, and `record_fields!` for the record), add a field here and to
//! [`Records`], and list it in `each_observer!`; then declare its group in the sweep
//! crate's schema and its rows in docs/layout.md (see docs/developing.md).

use super::bins::BoxGeometry;
use super::fluid::FluidAccumulator;
use super::grain_stress::GrainStressAccumulator;
use super::observer::{FluidNow, Kick, Observer, RunEnd, Sample};
use super::profiles::ProfileAccumulator;
use super::split::PdfSplit;
use super::split::SteadyPart;
use super::velocity_pdf::PdfAccumulator;
use crate::observers::displacement::Displacements;
use crate::observers::frames::FrameRecorder;
use crate::observers::regimes::{RegimeSnapshot, RegimesAccumulator};
use crate::observers::segregation::SegregationAccumulator;
use crate::output::{
    EnergySeries, FluidFeedback, FluxSeries, GrainStress, HeightProfiles, MovieFrames,
    RegimeSeries, SegregationSeries, VelocityPdf,
};
use crate::physics::event::Contact;
use crate::physics::grain::GrainSet;
use crate::scenario::{FluxVelocity, Scenario, SteadyConfig};
use serde::{Deserialize, Serialize};

/// All observers of a run. Serialisable: it is part of a checkpoint.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Observers {
    #[serde(rename = "frame")]
    geometry: BoxGeometry,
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
    /// Absent in checkpoints written before τ_g existed: such a run keeps none.
    #[serde(default)]
    grain_stress: Option<GrainStressAccumulator>,
    /// With fluid feedback on; absent (and not written) with it off.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    fluid: Option<FluidAccumulator>,
    /// Absent in checkpoints written before frames existed: such a run keeps none.
    #[serde(default)]
    frames: Option<FrameRecorder>,
}

/// Every observer's record of a run (`None`: not asked for).
#[derive(Debug, Clone, PartialEq)]
pub struct Records {
    /// q(t).
    pub flux: Option<FluxSeries>,
    /// Kinetic energy per grain.
    pub energy: Option<EnergySeries>,
    /// The steady velocity PDF.
    pub pdf: Option<VelocityPdf>,
    /// The steady height profiles.
    pub profiles: Option<HeightProfiles>,
    /// Regimes and the flux splits.
    pub regimes: Option<RegimeSeries>,
    /// Size segregation.
    pub segregation: Option<SegregationSeries>,
    /// The steady grain-borne shear stress profile.
    pub grain_stress: Option<GrainStress>,
    /// The fluid under feedback.
    pub fluid: Option<FluidFeedback>,
    /// Movie frames.
    pub frames: Option<MovieFrames>,
}

/// Runs `$body` with `$o` bound to each observer that is on (frames aside).
macro_rules! each_observer {
    ($self:expr, $o:ident => $body:expr) => {{
        if let Some($o) = &mut $self.flux {
            $body;
        }
        if let Some($o) = &mut $self.energy {
            $body;
        }
        if let Some($o) = &mut $self.pdf {
            $body;
        }
        if let Some($o) = &mut $self.profiles {
            $body;
        }
        if let Some($o) = &mut $self.regimes {
            $body;
        }
        if let Some($o) = &mut $self.segregation {
            $body;
        }
        if let Some($o) = &mut $self.grain_stress {
            $body;
        }
        if let Some($o) = &mut $self.fluid {
            $body;
        }
    }};
}

impl Observers {
    /// Observers the scenario asks for.
    pub fn new(s: &Scenario) -> Self {
        Observers {
            geometry: BoxGeometry {
                width: s.domain.width,
                height: s.domain.height,
                gravity: s.gravity,
            },
            block: s.steady.mser_batch.max(1) as usize,
            samples: 0,
            dt_sample: s.run.sample_interval,
            flux_velocity: s.observe.flux_velocity,
            displacements: Displacements::default(),
            flux: Observer::init(s),
            energy: Observer::init(s),
            pdf: Observer::init(s),
            profiles: Observer::init(s),
            regimes: Observer::init(s),
            segregation: Observer::init(s),
            grain_stress: Observer::init(s),
            fluid: Observer::init(s),
            frames: s
                .observe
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
        each_observer!(self, o => o.on_contact(grains, c, t));
    }

    /// The event loop is at sync point `t`, before streaming the grains and the drag kick.
    #[inline]
    pub(crate) fn before_sync(&mut self, grains: &GrainSet, t: f64) {
        each_observer!(self, o => o.on_sync(grains, t));
    }

    /// Whether some observer reads the drag kicks ([`Observers::kick`]).
    pub(crate) fn hears_kicks(&self) -> bool {
        self.grain_stress.as_ref().is_some_and(|o| o.hears_kicks())
    }

    /// The loop kicked every grain over `dt`, each by `impulse_x` horizontally.
    pub(crate) fn kick(&mut self, dt: f64, grains: &GrainSet, impulse_x: &[f64]) {
        let k = Kick {
            dt,
            grains,
            impulse_x,
        };
        each_observer!(self, o => o.on_kick(&k));
    }

    /// The regimes at sync point `t` (every grain's clock at `t`), if observed.
    pub fn regimes_now(&self, grains: &GrainSet, t: f64) -> Option<RegimeSnapshot> {
        self.regimes.as_ref().and_then(|r| r.now(grains, t))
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
    /// from the instant's state; the fluid observer reads `fluid`, the column with
    /// feedback on.
    pub(crate) fn sample(&mut self, t: f64, grains: &GrainSet, fluid: Option<FluidNow<'_>>) {
        let u = self.displacements.sample(t, grains, self.flux_velocity);
        let s = Sample {
            t,
            new_block: self.samples % self.block == 0,
            grains,
            u,
            geometry: self.geometry,
            fluid,
        };
        each_observer!(self, o => o.on_sample(&s));
        if let Some(fr) = self.frames.as_mut().filter(|fr| fr.wants(self.samples)) {
            let (classes, y_s) = match &self.regimes {
                Some(r) => r.frame_classes(grains, t),
                None => (Vec::new(), f64::NAN),
            };
            fr.record(self.samples, t, grains, s.u, &classes, y_s);
        }
        self.samples += 1;
    }

    /// Every record, histograms and profiles averaged over the steady part from sample
    /// `first` (rounded down to a block boundary; `None`: no steady state, the whole run),
    /// whose mean flux is `q_sat`.
    pub fn finish(&self, first: Option<usize>, q_sat: f64, cfg: &SteadyConfig) -> Records {
        let steady = SteadyPart { first, cfg };
        let mut end = RunEnd {
            steady,
            q_sat,
            samples: self.samples,
            block: self.block,
            dt_sample: self.dt_sample,
            geometry: self.geometry,
            pdf_split: PdfSplit::NONE,
        };
        if let (Some(p), Some(k)) = (&self.pdf, first) {
            end.pdf_split = p.fast_split(k / self.block, self.geometry, self.samples, self.block);
        }
        let criterion = self.regimes.as_ref().map_or("none", |r| r.criterion_name());
        Records {
            flux: self.flux.as_ref().map(|o| o.finish(&end)),
            energy: self.energy.as_ref().map(|o| o.finish(&end)),
            pdf: self.pdf.as_ref().map(|o| o.finish(&end)),
            profiles: self.profiles.as_ref().map(|o| o.finish(&end)),
            regimes: self.regimes.as_ref().map(|o| o.finish(&end)),
            segregation: self.segregation.as_ref().map(|o| o.finish(&end)),
            grain_stress: self.grain_stress.as_ref().map(|o| o.finish(&end)),
            fluid: self.fluid.as_ref().map(|o| o.finish(&end)),
            frames: self.frames.as_ref().map(|f| f.finish(criterion)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observers::velocity_pdf::interior_minimum;
    use crate::physics::grain::Grain;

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
        o.sample(0.0, &still_grains(&[1.0, 2.0, 5.0]), None);
        assert!((o.flux().unwrap().q[0] - 8.0 / 32.0).abs() < 1e-15);
    }

    #[test]
    fn pdf_integrates_to_one_and_profiles_integrate_to_the_flux() {
        let s = Scenario::default();
        let mut o = Observers::new(&s);
        let grains = still_grains(&[0.5, 1.5, 2.5, 3.5]);
        for k in 0..10 {
            o.sample(0.1 * k as f64, &grains, None);
        }
        let r = o.finish(Some(0), f64::NAN, &SteadyConfig::default());
        let (pdf, prof) = (r.pdf, r.profiles);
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
        o.sample(0.0, &still_grains(&[1.0]), None);
        let r = o.finish(Some(0), f64::NAN, &SteadyConfig::default());
        let (flux, energy, pdf, prof) = (r.flux, r.energy, r.pdf, r.profiles);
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
            o.sample(0.1 * k as f64, &still_grains(&[v]), None);
        }
        let pdf = o.finish(Some(5), f64::NAN, &SteadyConfig::default()).pdf;
        let pdf = pdf.unwrap();
        let dv = pdf.v_edges[1] - pdf.v_edges[0];
        let b = ((2.5 - pdf.v_edges[0]) / dv) as usize;
        assert!((pdf.density[b] * dv - 1.0).abs() < 1e-12);
        assert_eq!(pdf.samples, 5);
    }
}
