//! The fluid under feedback, over q's steady part: the profile u_f(y) the grains have
//! slowed, the stress τ_f(y) the fluid carries, the fluid speed at the bed surface and the
//! share of the driving stress the grains carry there.
//!
//! Owns the accumulation from the loop's samples (each sample reads the column the engine
//! holds, [`FluidNow`]; per block of samples the sums, so the steady part is averaged
//! exactly and its batch-means errors taken as [`crate::grain_stress`] takes τ_g's) and the
//! [`FluidFeedback`] record. On only with fluid feedback on and the height profiles on: its
//! heights are the profiles' bin edges above y0, where the fluid acts (τ_g's heights, so
//! τ_f and τ_g read on one grid).
//!
//! **What the fluid carries.** τ(y) is the stress that drives the fluid (log: ρ_f u*²;
//! parabolic: ρ_f ν_f u* (h − y)); τ_g(y) the column's average over T_f of the drag on the
//! grains above y (its node values, linear between nodes: at a cell's middle exactly what
//! the column's profile uses); τ_f = τ − τ_g kept within [0, τ], as the column keeps it.
//! **At the surface** y_s ([`crate::surface`]: where the area fraction falls to
//! `observe.regimes.surface_fraction` of its interior value, 0.5 by default, the regimes
//! observer's bed surface), read at every sample: u_f(y_s), the fixed profile's speed at
//! the same height, and the grains' share 1 − τ_f(y_s)/τ(y_s), in [0, 1].

use super::observer::{FluidNow, Observer, RunEnd, Sample};
use super::segregation::mean_diameter;
use super::surface::{self, Slabs};
use crate::observers::steady;
use crate::output::FluidFeedback;
use crate::physics::fluid::FluidProfile;
use crate::physics::fluid_column::FeedbackParams;
use crate::scenario::{RegimesConfig, Scenario};
use serde::{Deserialize, Serialize};

/// Scalars read at the bed surface, per sample: y_s, u_f(y_s), the fixed profile's speed
/// there, the grains' share of τ there.
const SURFACE: usize = 4;

/// [`FluidProfile`]'s parameters, serialisable (the observer is part of a checkpoint).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
enum Fixed {
    Log { u_star: f64, y0: f64, kappa: f64 },
    Parabolic { u_star: f64, y0: f64, h: f64 },
}

impl From<FluidProfile> for Fixed {
    fn from(p: FluidProfile) -> Self {
        match p {
            FluidProfile::Log { u_star, y0, kappa } => Fixed::Log { u_star, y0, kappa },
            FluidProfile::Parabolic { u_star, y0, h } => Fixed::Parabolic { u_star, y0, h },
        }
    }
}

impl From<Fixed> for FluidProfile {
    fn from(p: Fixed) -> Self {
        match p {
            Fixed::Log { u_star, y0, kappa } => FluidProfile::Log { u_star, y0, kappa },
            Fixed::Parabolic { u_star, y0, h } => FluidProfile::Parabolic { u_star, y0, h },
        }
    }
}

/// The fluid observer. Serialisable: part of a checkpoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct FluidAccumulator {
    /// Heights (l0): the profiles' bin edges above y0.
    y: Vec<f64>,
    /// The fixed profile at `y` (l0/t0).
    u_fixed: Vec<f64>,
    /// The driving stress τ at `y` (grain masses / t0²).
    tau: Vec<f64>,
    profile: Fixed,
    fluid_density: f64,
    viscosity: f64,
    density_ratio: f64,
    drag_coefficient: f64,
    response_time: f64,
    resolution: f64,
    surface_fraction: f64,
    gravity: f64,
    batches: usize,
    /// The bed surface's slabs, from the first sample's grains.
    slabs: Option<Slabs>,
    /// Row-major blocks × (2 × heights + [`SURFACE`]): Σ over the block's samples of u_f
    /// and τ_f at each height, then the surface scalars.
    sums: Vec<f64>,
    /// Samples per block.
    samples: Vec<u64>,
    dt_sample: f64,
}

impl FluidAccumulator {
    fn row(&self) -> usize {
        2 * self.y.len() + SURFACE
    }

    /// τ(y), the stress that drives the fluid.
    fn driving(&self, y: f64) -> f64 {
        match self.profile {
            Fixed::Log { u_star, .. } => self.fluid_density * u_star * u_star,
            Fixed::Parabolic { u_star, h, .. } => {
                self.fluid_density * self.viscosity * u_star * (h - y).max(0.0)
            }
        }
    }
}

/// τ_g at `y` from its node values, linear between nodes, clamped to the grid.
fn tau_g_at(nodes: &[f64], tau_g: &[f64], y: f64) -> f64 {
    let k = nodes.partition_point(|&n| n <= y);
    if k == 0 {
        return tau_g[0];
    }
    if k >= nodes.len() {
        return tau_g[nodes.len() - 1];
    }
    let (a, b) = (nodes[k - 1], nodes[k]);
    let w = (y - a) / (b - a);
    tau_g[k - 1] + w * (tau_g[k] - tau_g[k - 1])
}

/// τ_f = τ − τ_g within [0, τ] (0 where τ is).
fn carried(tau: f64, tau_g: f64) -> f64 {
    (tau - tau_g).clamp(0.0, tau.max(0.0))
}

impl Observer for FluidAccumulator {
    type Record = FluidFeedback;

    /// On with fluid feedback and the height profiles, on the profiles' bin edges above y0.
    fn init(s: &Scenario) -> Option<Self> {
        let feedback = FeedbackParams::from_scenario(s)?;
        let bins = s.observe.profiles.as_ref()?.bins as usize;
        let profile = FluidProfile::from_scenario(s);
        let h = s.domain.height;
        let y: Vec<f64> = super::bins::edges(0.0, h, bins)
            .into_iter()
            .filter(|&y| profile.acts_at(y))
            .collect();
        let mut o = FluidAccumulator {
            u_fixed: y.iter().map(|&y| profile.velocity(y)).collect(),
            tau: Vec::new(),
            y,
            profile: profile.into(),
            fluid_density: feedback.fluid_density,
            viscosity: feedback.viscosity,
            density_ratio: s.feedback_density_ratio()?,
            drag_coefficient: s.feedback_drag_coefficient().unwrap_or(f64::NAN),
            response_time: feedback.dt_response,
            resolution: feedback.dy,
            surface_fraction: s
                .observe
                .regimes
                .as_ref()
                .map_or(RegimesConfig::default().surface_fraction, |r| {
                    r.surface_fraction
                }),
            gravity: s.gravity,
            batches: s.steady.batches as usize,
            slabs: None,
            sums: Vec::new(),
            samples: Vec::new(),
            dt_sample: s.run.sample_interval,
        };
        o.tau = o.y.iter().map(|&y| o.driving(y)).collect();
        Some(o)
    }

    fn on_sample(&mut self, s: &Sample<'_>) {
        let Some(FluidNow { column, stress }) = s.fluid else {
            return;
        };
        let slabs = *self.slabs.get_or_insert_with(|| {
            let d_min = s
                .grains
                .grains
                .iter()
                .map(|g| 2.0 * g.radius)
                .fold(f64::INFINITY, f64::min);
            Slabs::new(
                s.geometry.width,
                s.geometry.height,
                d_min,
                mean_diameter(s.grains),
            )
        });
        let row = self.row();
        if s.new_block || self.samples.is_empty() {
            self.sums.extend(std::iter::repeat_n(0.0, row));
            self.samples.push(0);
        }
        let nodes = column.nodes();
        let tau_g = stress.tau_g_at_nodes();
        let profile = FluidProfile::from(self.profile);
        let speed = |y: f64| {
            if profile.acts_at(y) {
                column.velocity(y)
            } else {
                0.0
            }
        };
        let n = self.y.len();
        let mut values = Vec::with_capacity(row);
        values.extend(self.y.iter().map(|&y| speed(y)));
        values.extend(
            self.y
                .iter()
                .zip(&self.tau)
                .map(|(&y, &tau)| carried(tau, tau_g_at(nodes, &tau_g, y))),
        );
        let mut phi = Vec::with_capacity(slabs.n);
        let y_s = surface::bed_surface(
            s.grains,
            s.t,
            self.gravity,
            slabs,
            self.surface_fraction,
            &mut phi,
        );
        let fixed = if profile.acts_at(y_s) {
            profile.velocity(y_s)
        } else {
            0.0
        };
        let tau_s = self.driving(y_s);
        let share = if tau_s > 0.0 {
            1.0 - carried(tau_s, tau_g_at(nodes, &tau_g, y_s)) / tau_s
        } else {
            f64::NAN
        };
        values.extend([y_s, speed(y_s), fixed, share]);
        debug_assert_eq!(values.len(), 2 * n + SURFACE);
        let base = self.sums.len() - row;
        for (acc, v) in self.sums[base..].iter_mut().zip(values) {
            *acc += v;
        }
        *self.samples.last_mut().expect("a block is open") += 1;
    }

    fn finish(&self, end: &RunEnd<'_>) -> FluidFeedback {
        let row = self.row();
        let first = end.first_block().min(self.samples.len());
        let blocks: Vec<(&[f64], u64)> = self
            .sums
            .chunks_exact(row)
            .zip(&self.samples)
            .skip(first)
            .filter(|(_, &n)| n > 0)
            .map(|(b, &n)| (b, n))
            .collect();
        let total: u64 = blocks.iter().map(|(_, n)| n).sum();
        // The mean over every steady sample, and the batch-means error of the block means.
        let column = |j: usize| -> (f64, f64) {
            let mean = blocks.iter().map(|(b, _)| b[j]).sum::<f64>() / total as f64;
            let per_block: Vec<f64> = blocks.iter().map(|(b, n)| b[j] / *n as f64).collect();
            let err = steady::batch_means(&per_block, self.batches).map_or(f64::NAN, |(_, e)| e);
            (mean, err)
        };
        let n = self.y.len();
        let (u, u_stderr): (Vec<f64>, Vec<f64>) = (0..n).map(column).unzip();
        let (tau_f, tau_f_stderr): (Vec<f64>, Vec<f64>) = (n..2 * n).map(column).unzip();
        let (surface_height, surface_height_stderr) = column(2 * n);
        let (surface_u, surface_u_stderr) = column(2 * n + 1);
        let (surface_u_fixed, _) = column(2 * n + 2);
        let (grain_share, grain_share_stderr) = column(2 * n + 3);
        FluidFeedback {
            y: self.y.clone(),
            u,
            u_stderr,
            u_fixed: self.u_fixed.clone(),
            tau: self.tau.clone(),
            tau_f,
            tau_f_stderr,
            surface_height,
            surface_height_stderr,
            surface_u,
            surface_u_stderr,
            surface_u_fixed,
            grain_share,
            grain_share_stderr,
            density_ratio: self.density_ratio,
            fluid_density: self.fluid_density,
            drag_coefficient: self.drag_coefficient,
            response_time: self.response_time,
            resolution: self.resolution,
            duration: total as f64 * self.dt_sample,
            definition: DEFINITION.into(),
        }
    }
}

const DEFINITION: &str = "over q's steady part, the mean over samples of: u_f(y), the fed-back \
    fluid speed at the height y; tau_f(y) = tau(y) - tau_g(y) within [0, tau(y)], with \
    tau(y) the stress that drives the fluid (log: rho_f u*^2; parabolic: rho_f nu_f u* (h - \
    y)) and tau_g(y) the fluid column's average over T_f of the drag on the grains above y \
    per unit width (linear between the column's nodes); at the bed surface y_s (where the \
    area fraction falls to observe.regimes.surface_fraction of its interior value, read at \
    each sample): u_f(y_s), the fixed profile's speed at y_s, and the grains' share \
    1 - tau_f(y_s)/tau(y_s)";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tau_g_is_linear_between_nodes_and_clamped_outside() {
        let nodes = [0.5, 1.0, 1.5];
        let tau_g = [3.0, 1.0, 0.0];
        assert_eq!(tau_g_at(&nodes, &tau_g, 0.75), 2.0);
        assert_eq!(tau_g_at(&nodes, &tau_g, 1.0), 1.0);
        assert_eq!(tau_g_at(&nodes, &tau_g, 0.1), 3.0);
        assert_eq!(tau_g_at(&nodes, &tau_g, 9.0), 0.0);
    }

    #[test]
    fn the_fluid_carries_within_zero_and_tau() {
        assert_eq!(carried(2.0, 3.0), 0.0);
        assert_eq!(carried(2.0, -1.0), 2.0);
        assert_eq!(carried(2.0, 0.5), 1.5);
    }

    #[test]
    fn off_without_feedback_or_profiles() {
        let s = Scenario::default();
        assert!(FluidAccumulator::init(&s).is_none());
        let mut on: Scenario = serde_json::from_str(r#"{"fluid": {"feedback": {}}}"#).unwrap();
        let o = FluidAccumulator::init(&on).unwrap();
        // 64 bins over 16: the edges above y0 = 0.5, 0.75 to 16.
        assert_eq!(o.y.len(), 62);
        assert_eq!(o.y[0], 0.75);
        assert!(o.tau.iter().all(|&t| t == o.tau[0] && t > 0.0));
        on.observe.profiles = None;
        assert!(FluidAccumulator::init(&on).is_none());
    }
}
