//! Each grain's mean horizontal velocity over a sample interval, from its net displacement.
//!
//! Owns, per grain, its position at the previous sample and the periodic wraps of x since
//! then, and turns them into ū_i = Δx_i / Δt_s at each sample: the exact time average of
//! v_x over the interval, whatever the kicks and contacts did inside it. It does not decide
//! when samples happen ([`crate::simulation`]) nor what is built from ū ([`crate::observe`]).
//!
//! ## Why not v_x at the sample instant
//! Under Strang splitting the samples fall between the two half drag kicks of a sync point.
//! For a grain in free flight v_x there is the interval's mean, but a grain its contacts
//! hold carries the half kick (a Δt_d/2, a its drag acceleration at rest) in the sample and
//! gives it back to its neighbours within the next few collisions, so it samples as moving
//! while it stays where it is. On the standard bed at rest that reads q ≈ +0.02 l0²/t0
//! instead of 0 (log u* = 1: 0.0188 against 0.0002 from the displacements; the bias halves
//! with Δt_d). Sampling elsewhere in the interval only moves the bias (half-way between
//! kicks it reads −0.006), because a held grain's velocity is locked to the kick's phase.
//! The displacement is what a sediment flux counts, so it is the default
//! (`observe.flux_velocity = "interval_mean"`); `"instant"` keeps the old reading.
//!
//! ## How
//! x advances only by free flight, so Δx_i = x_i(t_k) − x_i(t_{k−1}) + the shifts the
//! periodic wrap took away in between, which the event loop reports (`Displacements::wrapped`) at
//! the two places it wraps x (a cell crossing through the box's side, and the
//! normalisation at sync points). Differences of positions within the box keep round-off at
//! 10⁻¹⁴ l0 whatever the run length. The first sample of a run, and a second sample at the
//! same instant, have no interval: there ū_i is v_x at the instant.

use crate::physics::grain::GrainSet;
use crate::scenario::FluxVelocity;
use serde::{Deserialize, Serialize};

/// Positions at the previous sample, and the wraps since.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub(crate) struct Displacements {
    /// Instant of the previous sample (t0); meaningless while `x_prev` is empty.
    t_prev: f64,
    /// x (l0) of each grain at the previous sample; empty before the first sample.
    x_prev: Vec<f64>,
    /// Per grain, Σ (x before − x after) over the wraps since the previous sample (l0):
    /// what to add to the change of x to get the displacement.
    wrap_shift: Vec<f64>,
    /// ū of each grain at the latest sample (l0/t0): scratch handed to the observers, not
    /// state, so a checkpoint leaves it out.
    #[serde(skip)]
    mean_vx: Vec<f64>,
}

impl Displacements {
    /// Grain `i`'s x was changed by a periodic wrap from `before` to `after`.
    #[inline]
    pub(crate) fn wrapped(&mut self, i: usize, before: f64, after: f64) {
        if let Some(s) = self.wrap_shift.get_mut(i) {
            *s += before - after;
        }
    }

    /// Closes the interval at sample instant `t` and returns the velocity of every grain
    /// the fluxes use: ū over the interval, or v_x at `t` if `which` is `Instant`.
    pub(crate) fn sample(&mut self, t: f64, grains: &GrainSet, which: FluxVelocity) -> &[f64] {
        let x_now = grains.grains.iter().map(|g| g.x + g.vx * (t - g.t));
        let dt = t - self.t_prev;
        let no_interval = self.x_prev.len() != grains.len() || dt <= 0.0;
        if no_interval || which == FluxVelocity::Instant {
            // Refilled in place: with `Instant` this runs at every sample.
            self.mean_vx.clear();
            self.mean_vx.extend(grains.grains.iter().map(|g| g.vx));
            self.x_prev.clear();
            self.x_prev.extend(x_now);
            self.wrap_shift.clear();
            self.wrap_shift.resize(grains.len(), 0.0);
        } else {
            // After a restore the scratch is empty.
            self.mean_vx.resize(grains.len(), 0.0);
            let moves = self.x_prev.iter_mut().zip(&mut self.wrap_shift);
            for ((x, (prev, shift)), u) in x_now.zip(moves).zip(&mut self.mean_vx) {
                *u = (x - *prev + *shift) / dt;
                (*prev, *shift) = (x, 0.0);
            }
        }
        self.t_prev = t;
        &self.mean_vx
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::grain::Grain;

    impl Displacements {
        fn sample_mean(&mut self, t: f64, grains: &GrainSet) -> &[f64] {
            self.sample(t, grains, FluxVelocity::IntervalMean)
        }
    }

    fn one(x: f64, vx: f64, t: f64) -> GrainSet {
        GrainSet {
            grains: vec![Grain::new(x, 1.0, vx, 0.0, 0.5, t)],
        }
    }

    #[test]
    fn the_first_sample_reads_the_instant_velocity() {
        let mut d = Displacements::default();
        assert_eq!(d.sample_mean(0.0, &one(3.0, 2.5, 0.0)), &[2.5]);
    }

    #[test]
    fn a_held_grain_that_jiggles_in_place_has_no_mean_velocity() {
        let mut d = Displacements::default();
        d.sample_mean(0.0, &one(3.0, 0.0, 0.0));
        // Back where it was at t = 0.1, moving at the instant.
        let u = d.sample_mean(0.1, &one(3.0, 0.7, 0.1))[0];
        assert!(u.abs() < 1e-12, "{u}");
    }

    #[test]
    fn a_wrap_through_the_side_counts_as_the_distance_flown() {
        let (l, v) = (8.0, 3.0);
        let mut d = Displacements::default();
        d.sample_mean(0.0, &one(7.5, v, 0.0));
        // Crosses x = L at t = 1/6 and is put back at 0; the clock stays behind.
        d.wrapped(0, l, 0.0);
        let u = d.sample_mean(0.5, &one(0.0, v, 1.0 / 6.0))[0];
        assert!((u - v).abs() < 1e-12, "{u}");
        // The wrap is spent: the next interval starts from the new position.
        let u = d.sample_mean(1.0, &one(0.0, v, 1.0 / 6.0))[0];
        assert!((u - v).abs() < 1e-12, "{u}");
    }
}
