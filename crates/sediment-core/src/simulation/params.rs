//! Resolving a scenario into the physics' parameters: the one place where configuration
//! becomes physics.
//!
//! Part of [`super`]. Owns [`Params`], the loop's constants resolved once per run (the box,
//! gravity, the cell size, the contact model, the fluid, the drag law, the schedule), and
//! the `from_scenario` constructors of the physics types: [`FluidProfile`],
//! [`FeedbackParams`] (fluid feedback), [`Drag`], the contact model (`Contacts`) and the
//! initial state's inputs ([`BedSpec`]). As rapier's
//! `IntegrationParameters` are plain data the pipeline derives what it needs from, the
//! scenario is plain configuration and the physics modules know nothing of it: every value
//! that crosses from one to the other crosses here.
//!
//! It does not validate (the scenario's checks run first, so every value is in range),
//! make the scenario's own choices (`auto` and the empirical law's defaults are resolved by
//! [`Scenario::drag_law`] and the `resolved_*` of
//! [`DragConfig`](crate::scenario::DragConfig)), build the grains ([`crate::physics::bed`]
//! does, from the spec) or hold any state. The observers read their own sections of the
//! scenario.

use crate::physics::bed::{BedSpec, Layout};
use crate::physics::collision::{Contacts, Restitution};
use crate::physics::drag::{CdModel, Drag};
use crate::physics::fluid::FluidProfile;
use crate::physics::fluid_column::FeedbackParams;
use crate::physics::grain::Grain;
use crate::scenario::{CdModelChoice, DragLaw, InitialState, KickScheme, Profile, Scenario, Sleep};

/// Parameters of the loop resolved once from the scenario.
#[derive(Debug, Clone, Copy)]
pub(super) struct Params {
    pub(super) width: f64,
    pub(super) height: f64,
    pub(super) gravity: f64,
    /// Least size of a cell (l0): the largest diameter, plus the gap under which sleep
    /// decisions look for touching neighbours, so the 3×3 block reaches them.
    pub(super) cell_size: f64,
    /// Every contact's prediction and rule, and the TC choice.
    pub(super) contacts: Contacts,
    pub(super) fluid: FluidProfile,
    /// Fluid feedback's constants; `None` (the default) keeps the profile fixed.
    pub(super) feedback: Option<FeedbackParams>,
    pub(super) drag: Drag,
    pub(super) dt_drag: f64,
    pub(super) scheme: KickScheme,
    pub(super) t_end: f64,
    pub(super) dt_sample: f64,
    pub(super) sleep: Sleep,
    /// Off, a grain squeezed against a sleeper no longer wakes it (`sleep.rs`): only this
    /// crate's unit tests turn it off, to rebuild the trap the rule prevents for the trap
    /// guard to catch; the field does not exist outside them.
    #[cfg(test)]
    pub(super) pinned_wake: bool,
}

impl Params {
    pub(super) fn new(s: &Scenario) -> Self {
        let reach = s.sleep.stillness().map_or(0.0, |p| p.contact_gap);
        Params {
            width: s.domain.width,
            height: s.domain.height,
            gravity: s.gravity,
            cell_size: s.max_diameter() + reach,
            contacts: Contacts::from_scenario(s),
            fluid: FluidProfile::from_scenario(s),
            feedback: FeedbackParams::from_scenario(s),
            drag: Drag::from_scenario(s),
            dt_drag: s.drag.interval,
            scheme: s.drag.scheme,
            t_end: s.run.t_end,
            dt_sample: s.run.sample_interval,
            sleep: s.sleep,
            #[cfg(test)]
            pinned_wake: true,
        }
    }

    /// Whether a grain squeezed against a sleeper wakes it: always, outside this crate's
    /// unit tests.
    pub(super) fn pinned_wake(&self) -> bool {
        #[cfg(test)]
        return self.pinned_wake;
        #[cfg(not(test))]
        true
    }

    /// Instant of sync point number `k`, snapped to t_end at the end.
    pub(super) fn sync_time(&self, k: u64) -> f64 {
        let t = k as f64 * self.dt_drag;
        if t >= self.t_end - 1e-9 * self.dt_drag {
            self.t_end
        } else {
            t
        }
    }

    pub(super) fn sample_time(&self, k: u64) -> f64 {
        k as f64 * self.dt_sample
    }

    /// True if instant `ts` coincides with sync instant `t_sync` (up to round-off).
    pub(super) fn at_sync(&self, ts: f64, t_sync: f64) -> bool {
        (ts - t_sync).abs() <= 1e-9 * self.dt_drag
    }
}

impl Contacts {
    /// The contact model of a validated scenario: its `collision` section, gravity, the box,
    /// and the stillness policy's `bounce_speed` (0 when no grain sleeps).
    pub(crate) fn from_scenario(s: &Scenario) -> Self {
        Contacts {
            restitution: Restitution {
                normal: s.collision.restitution,
                tangential: s.collision.tangential_restitution,
            },
            t_c: s.collision.t_c,
            elastic_speed: s.collision.elastic_speed,
            bounce_speed: 0.0,
            gravity: s.gravity,
            width: s.domain.width,
            height: s.domain.height,
        }
        .with_bounce_speed(s.sleep.stillness().map_or(0.0, |p| p.bounce_speed))
    }
}

impl FluidProfile {
    /// The profile a scenario describes: its `fluid` section, the surface at the box's
    /// height.
    pub fn from_scenario(s: &Scenario) -> Self {
        let f = &s.fluid;
        match f.profile {
            Profile::Log => FluidProfile::Log {
                u_star: f.u_star,
                y0: f.y0,
                kappa: f.kappa,
            },
            Profile::Parabolic => FluidProfile::Parabolic {
                u_star: f.u_star,
                y0: f.y0,
                h: s.domain.height,
            },
        }
    }
}

impl FeedbackParams {
    /// Fluid feedback's constants from a validated scenario's `fluid.feedback`, with ρ_f/ρ_p
    /// and ν_f as [`Scenario::feedback_density_ratio`] and [`Scenario::feedback_viscosity`]
    /// resolve them; `None` when the section is absent.
    pub fn from_scenario(s: &Scenario) -> Option<Self> {
        let f = s.fluid.feedback.as_ref()?;
        Some(FeedbackParams {
            fluid_density: s.feedback_fluid_density()?,
            viscosity: s.feedback_viscosity()?,
            dt_response: f.response_time,
            dy: f.resolution,
        })
    }
}

impl Drag {
    /// The resolved law of a validated scenario.
    pub fn from_scenario(s: &Scenario) -> Self {
        match s.drag_law() {
            DragLaw::Linear => Self::Linear {
                gamma: s.drag.gamma,
            },
            DragLaw::Quadratic => Self::Quadratic {
                cd_rho: s.drag.cd_rho,
            },
            DragLaw::Empirical => Self::Empirical {
                model: cd_model(
                    s.drag
                        .resolved_cd_model()
                        .expect("a validated scenario names a known correlation"),
                ),
                density_ratio: s.drag.resolved_density_ratio(),
                viscosity: s.drag.resolved_viscosity(),
            },
            DragLaw::None => Self::None,
        }
    }
}

impl BedSpec {
    /// What a validated scenario's initial state is built from: the box, its `grains`
    /// section, and a bed's grain count ([`Scenario::bed_size`]).
    pub fn from_scenario(s: &Scenario) -> Self {
        let g = &s.grains;
        let layout = match g.init {
            InitialState::Bed { layers, speed } => Layout::Deposit {
                n: s.bed_size(layers),
                speed,
            },
            InitialState::Lattice { n, speed } => Layout::Lattice {
                n: n as usize,
                speed,
            },
            InitialState::Explicit { ref grains } => Layout::Given(
                grains
                    .iter()
                    .map(|e| Grain::new(e.x, e.y, e.vx, e.vy, 0.5 * e.d, 0.0))
                    .collect(),
            ),
        };
        BedSpec {
            width: s.domain.width,
            height: s.domain.height,
            d_small: g.d_small,
            d_large: g.d_large,
            large_fraction: g.large_fraction,
            max_diameter: s.max_diameter(),
            layout,
        }
    }
}

/// The formula of the correlation a scenario names.
fn cd_model(choice: CdModelChoice) -> CdModel {
    match choice {
        CdModelChoice::Dallavalle => CdModel::Dallavalle,
        CdModelChoice::Cheng => CdModel::Cheng,
        CdModelChoice::SchillerNaumann => CdModel::SchillerNaumann,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empirical_law_read_back_from_its_json_resolves_to_the_same_drag() {
        let s: Scenario = serde_json::from_str(r#"{"drag": {"law": "empirical"}}"#).unwrap();
        let back: Scenario = serde_json::from_str(&serde_json::to_string(&s).unwrap()).unwrap();
        assert_eq!(Drag::from_scenario(&back), Drag::from_scenario(&s));
    }

    #[test]
    fn the_standard_scene_deposits_six_layers_of_its_mean_diameter() {
        let s = Scenario::default();
        let spec = BedSpec::from_scenario(&s);
        // 6 × round(32 / 0.52): the mean diameter of 20 % grains of 0.6 among 0.5.
        let n = 6 * 62;
        assert_eq!((s.bed_size(6), spec.max_diameter), (n, 0.6));
        assert_eq!(spec.layout, Layout::Deposit { n, speed: 0.01 });
    }

    #[test]
    fn each_named_correlation_resolves_to_its_own_formula() {
        let resolved = CdModelChoice::ALL.map(cd_model);
        assert_eq!(resolved, CdModel::ALL);
    }
}
