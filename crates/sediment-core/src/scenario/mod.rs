//! Scenario parameters: every number of the physical model with its default, and validation.
//!
//! Owns the serde types a user writes in a scenario or sweep file and the checks that turn a
//! bad value into a [`ScenarioError`] naming the field and its allowed range. It does not
//! build the initial state (see [`crate::bed`]) nor interpret the parameters.
//!
//! One file per section with its types, defaults and validation: `grains.rs`, `drag.rs`,
//! `stop.rs`, `observe.rs`, `sleep.rs`; the small ones (box, collision, fluid, run, steady)
//! are here with the scenario itself, the error type and the range checks they all share.
//!
//! Units: lengths in l0, times in t0, masses in grain masses (every grain has mass 1).
//! Unknown fields are rejected at deserialisation (`deny_unknown_fields`) so a typo is an
//! error, not a silently ignored setting.

pub use crate::drag::CdModel;
use serde::{Deserialize, Serialize};
use thiserror::Error;

mod drag;
mod grains;
mod observe;
mod sleep;
mod stop;
pub use drag::{
    Drag, DragLaw, DragLawChoice, KickScheme, DEFAULT_CD_MODEL, DEFAULT_DENSITY_RATIO,
    DEFAULT_VISCOSITY,
};
pub use grains::{ExplicitGrain, Grains, InitialState};
pub use observe::{
    FluxVelocity, FramesConfig, HopReference, Observe, PdfConfig, ProfilesConfig, RegimeCriterion,
    RegimesConfig,
};
pub use sleep::{Sleep, SleepPolicy, Stillness, WakeRule};
pub use stop::Stop;

/// A scenario parameter outside its allowed range.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("scenario field `{field}` = {value}: must be {allowed}")]
pub struct ScenarioError {
    /// Dotted path of the offending field, e.g. `fluid.u_star`.
    pub field: &'static str,
    /// The value found, formatted.
    pub value: String,
    /// The allowed range, in words.
    pub allowed: String,
}

/// Everything that defines one simulation run. `Scenario::default()` is MODEL.md's
/// standard scene (L = 32, h = 16, six layers, log profile, quadratic drag).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// The simulation box.
    #[serde(rename = "box")]
    pub domain: Domain,
    /// Grain sizes and the initial state.
    pub grains: Grains,
    /// Gravitational acceleration g (l0/t0²), pointing to −y. Zero is allowed (gas tests).
    pub gravity: f64,
    /// Collision rule and the TC model.
    pub collision: Collision,
    /// The fluid velocity profile.
    pub fluid: Fluid,
    /// The drag law and its coupling to the event-driven motion.
    pub drag: Drag,
    /// Run length, sampling and seed.
    pub run: Run,
    /// Adaptive run length: stop once q_sat is known well enough (off by default).
    pub stop: Stop,
    /// Which observables to collect; anything not asked for costs nothing.
    pub observe: Observe,
    /// How the steady state is detected in q(t).
    pub steady: SteadyConfig,
    /// The quiescent-bed shortcut: grains at rest in the bed are frozen.
    pub sleep: Sleep,
}

/// The box: periodic in x, plate at y = 0, reflecting fluid surface at y = h.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Domain {
    /// Box width L (l0), periodic.
    pub width: f64,
    /// Fluid depth h (l0): the surface wall's height.
    pub height: f64,
}

/// The pair collision rule and the TC model (MODEL.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Collision {
    /// Normal restitution r in [0, 1].
    pub restitution: f64,
    /// Tangential restitution β in [−1, 1]; −1 means smooth disks (no tangential change).
    pub tangential_restitution: f64,
    /// TC time t_c (t0) > 0: a pair collision is elastic when either grain collided (with a
    /// grain or a wall) less than t_c ago.
    pub t_c: f64,
    /// Normal closing speed (l0/t0) below which a collision (pair or sleeper bounce) is
    /// elastic, ≥ 0 (DynamO's ElasticV); 0, the default, is off.
    pub elastic_speed: f64,
}

/// The fluid velocity profile u_f(y) = u* f(y).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Fluid {
    /// Logarithmic or parabolic.
    pub profile: Profile,
    /// Shear velocity u* (l0/t0), ≥ 0.
    pub u_star: f64,
    /// Height y0 (l0) below which the fluid does nothing, in [0, h).
    pub y0: f64,
    /// von Kármán constant κ > 0 (log profile only).
    pub kappa: f64,
}

/// Velocity profiles of MODEL.md.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Profile {
    /// u_f = (u*/κ) ln(y/y0) for y > y0 (turbulent, aeolian).
    Log,
    /// u_f = u* (y − y0)(h − (y + y0)/2) for y > y0 (laminar open channel).
    Parabolic,
}

impl Profile {
    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Profile::Log => "log",
            Profile::Parabolic => "parabolic",
        }
    }
}

/// Run length, sampling and seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Run {
    /// Simulated duration (t0), > 0.
    pub t_end: f64,
    /// Interval between observable samples (t0), > 0.
    pub sample_interval: f64,
    /// Seed of the initial state.
    pub seed: u64,
}

/// Steady-state detection parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SteadyConfig {
    /// MSER batch size m (samples per batch); MSER-5 is the standard choice.
    pub mser_batch: u32,
    /// Number of batches for the batch-means standard error, ≥ 2.
    pub batches: u32,
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            domain: Domain::default(),
            grains: Grains::default(),
            gravity: 12.0,
            collision: Collision::default(),
            fluid: Fluid::default(),
            drag: Drag::default(),
            run: Run::default(),
            stop: Stop::default(),
            observe: Observe::default(),
            steady: SteadyConfig::default(),
            sleep: Sleep::default(),
        }
    }
}

impl Default for Domain {
    fn default() -> Self {
        Domain {
            width: 32.0,
            height: 16.0,
        }
    }
}

impl Default for Collision {
    fn default() -> Self {
        Collision {
            restitution: 0.4,
            tangential_restitution: -1.0,
            t_c: 1e-6,
            elastic_speed: 0.0,
        }
    }
}

impl Default for Fluid {
    fn default() -> Self {
        Fluid {
            profile: Profile::Log,
            u_star: 10.0,
            y0: 0.5,
            kappa: 0.4,
        }
    }
}

impl Default for Run {
    fn default() -> Self {
        Run {
            t_end: 100.0,
            sample_interval: 0.1,
            seed: 1,
        }
    }
}

impl Default for SteadyConfig {
    fn default() -> Self {
        SteadyConfig {
            mser_batch: 5,
            batches: 20,
        }
    }
}

impl Scenario {
    /// Mean grain diameter of the mixture (l0).
    pub fn mean_diameter(&self) -> f64 {
        let g = &self.grains;
        g.large_fraction * g.d_large + (1.0 - g.large_fraction) * g.d_small
    }

    /// Largest grain diameter present (l0).
    pub fn max_diameter(&self) -> f64 {
        let g = &self.grains;
        let mix = if g.large_fraction > 0.0 {
            g.d_large.max(g.d_small)
        } else {
            g.d_small
        };
        match &g.init {
            InitialState::Explicit { grains } => grains.iter().map(|e| e.d).fold(mix, f64::max),
            _ => mix,
        }
    }

    /// Checks every field against its allowed range; the first violation is returned.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let d = &self.domain;
        positive("box.width", d.width)?;
        positive("box.height", d.height)?;
        let g = &self.grains;
        positive("grains.d_small", g.d_small)?;
        positive("grains.d_large", g.d_large)?;
        in_range("grains.large_fraction", g.large_fraction, 0.0, 1.0)?;
        let dmax = self.max_diameter();
        if d.width < 3.0 * dmax {
            return Err(err(
                "box.width",
                d.width,
                format!("at least 3 grain diameters ({})", 3.0 * dmax),
            ));
        }
        if d.height < 3.0 * dmax {
            return Err(err(
                "box.height",
                d.height,
                format!("at least 3 grain diameters ({})", 3.0 * dmax),
            ));
        }
        self.validate_init()?;
        non_negative("gravity", self.gravity)?;
        let c = &self.collision;
        in_range("collision.restitution", c.restitution, 0.0, 1.0)?;
        in_range(
            "collision.tangential_restitution",
            c.tangential_restitution,
            -1.0,
            1.0,
        )?;
        positive("collision.t_c", c.t_c)?;
        non_negative("collision.elastic_speed", c.elastic_speed)?;
        let f = &self.fluid;
        non_negative("fluid.u_star", f.u_star)?;
        if !(f.y0.is_finite() && f.y0 >= 0.0 && f.y0 < d.height) {
            return Err(err(
                "fluid.y0",
                f.y0,
                format!("in [0, box.height = {})", d.height),
            ));
        }
        if f.profile == Profile::Log && f.y0 <= 0.0 {
            return Err(err("fluid.y0", f.y0, "> 0 for the log profile".into()));
        }
        positive("fluid.kappa", f.kappa)?;
        self.validate_drag()?;
        positive("run.t_end", self.run.t_end)?;
        positive("run.sample_interval", self.run.sample_interval)?;
        self.validate_stop()?;
        self.validate_observe()?;
        if self.steady.mser_batch < 1 {
            return Err(err(
                "steady.mser_batch",
                self.steady.mser_batch,
                ">= 1".into(),
            ));
        }
        if self.steady.batches < 2 {
            return Err(err("steady.batches", self.steady.batches, ">= 2".into()));
        }
        self.sleep.validate()
    }
}

fn err(field: &'static str, value: impl std::fmt::Display, allowed: String) -> ScenarioError {
    ScenarioError {
        field,
        value: value.to_string(),
        allowed,
    }
}

fn finite(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(err(field, v, "finite".into()))
    }
}

fn positive(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(err(field, v, "finite and > 0".into()))
    }
}

fn non_negative(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(err(field, v, "finite and >= 0".into()))
    }
}

fn in_range(field: &'static str, v: f64, lo: f64, hi: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(err(field, v, format!("in [{lo}, {hi}]")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scenario_is_valid() {
        Scenario::default().validate().unwrap();
    }

    #[test]
    fn default_round_trips_through_json() {
        let s = Scenario::default();
        let text = serde_json::to_string(&s).unwrap();
        let back: Scenario = serde_json::from_str(&text).unwrap();
        assert_eq!(s, back);
    }

    #[test]
    fn unknown_fields_are_rejected() {
        let e = serde_json::from_str::<Scenario>(r#"{"fluid": {"u_stra": 3}}"#).unwrap_err();
        assert!(e.to_string().contains("u_stra"), "{e}");
    }

    fn field_of(mutate: impl FnOnce(&mut Scenario)) -> &'static str {
        let mut s = Scenario::default();
        mutate(&mut s);
        s.validate().unwrap_err().field
    }

    #[test]
    fn bad_scenarios_name_the_field() {
        assert_eq!(field_of(|s| s.domain.width = -1.0), "box.width");
        assert_eq!(field_of(|s| s.fluid.u_star = f64::NAN), "fluid.u_star");
        assert_eq!(field_of(|s| s.fluid.u_star = f64::INFINITY), "fluid.u_star");
        assert_eq!(
            field_of(|s| s.collision.restitution = 1.5),
            "collision.restitution"
        );
        assert_eq!(
            field_of(|s| s.collision.restitution = -0.1),
            "collision.restitution"
        );
        assert_eq!(field_of(|s| s.collision.t_c = 0.0), "collision.t_c");
        let bounce = |v: f64| {
            move |s: &mut Scenario| {
                s.sleep.policy = SleepPolicy::Stillness(Stillness {
                    bounce_speed: v,
                    ..Stillness::default()
                });
            }
        };
        assert_eq!(
            field_of(bounce(-0.01)),
            "sleep.policy.stillness.bounce_speed"
        );
        assert_eq!(
            field_of(bounce(f64::NAN)),
            "sleep.policy.stillness.bounce_speed"
        );
        assert_eq!(field_of(|s| s.drag.interval = -0.01), "drag.interval");
        assert_eq!(field_of(|s| s.run.t_end = 0.0), "run.t_end");
        assert_eq!(
            field_of(|s| s.grains.init = InitialState::Bed {
                layers: 40,
                speed: 0.0
            }),
            "grains.init.layers"
        );
        assert_eq!(field_of(|s| s.fluid.y0 = 20.0), "fluid.y0");
        // The log profile's two open choices (MODEL.md): the base through κ, and C_D.
        assert_eq!(field_of(|s| s.fluid.kappa = 0.0), "fluid.kappa");
        assert_eq!(field_of(|s| s.fluid.kappa = f64::NAN), "fluid.kappa");
        assert_eq!(field_of(|s| s.drag.cd_rho = -0.65), "drag.cd_rho");
        assert_eq!(
            field_of(|s| s.observe.pdf = Some(PdfConfig {
                v_max: -5.0,
                ..PdfConfig::default()
            })),
            "observe.pdf.v_max"
        );
    }

    #[test]
    fn bad_stop_rules_name_the_field() {
        let on = |s: &mut Scenario| s.stop.enabled = true;
        assert_eq!(
            field_of(|s| s.stop.target_rel_err = 1.5),
            "stop.target_rel_err"
        );
        assert_eq!(
            field_of(|s| s.stop.target_rel_err = -0.01),
            "stop.target_rel_err"
        );
        assert_eq!(
            field_of(|s| s.stop.target_rel_err = f64::NAN),
            "stop.target_rel_err"
        );
        assert_eq!(field_of(|s| s.stop.abs_err = -1e-3), "stop.abs_err");
        assert_eq!(
            field_of(|s| {
                s.stop.target_rel_err = 0.0;
                s.stop.abs_err = 0.0;
            }),
            "stop.abs_err"
        );
        assert_eq!(field_of(|s| s.stop.min_steady = -1.0), "stop.min_steady");
        assert_eq!(
            field_of(|s| s.stop.check_interval = f64::INFINITY),
            "stop.check_interval"
        );
        assert_eq!(
            field_of(|s| {
                on(s);
                s.stop.check_interval = 0.001;
            }),
            "stop.check_interval"
        );
        assert_eq!(
            field_of(|s| {
                on(s);
                s.observe.flux = false;
            }),
            "stop.enabled"
        );
        assert_eq!(
            field_of(|s| {
                on(s);
                s.stop.min_steady = s.run.t_end;
            }),
            "stop.min_steady"
        );
    }

    #[test]
    fn a_disabled_stop_rule_does_not_constrain_the_run() {
        // The default min_steady (50 t0) is longer than this run; only an enabled rule cares.
        let mut s = Scenario::default();
        s.run.t_end = 1.0;
        s.validate().unwrap();
        s.stop.enabled = true;
        let e = s.validate().unwrap_err();
        assert!(e.to_string().contains("run.t_end = 1"), "{e}");
        s.stop.min_steady = 0.5;
        s.validate().unwrap();
        // Nor does a disabled rule's check interval bind a gas that syncs every 100 t0
        // (`sweep bench` runs one).
        let gas = crate::perf::elastic_gas_scenario(100, 0.3, 100.0);
        gas.validate().unwrap();
    }

    #[test]
    fn unknown_stop_fields_are_rejected() {
        let e = serde_json::from_str::<Scenario>(r#"{"stop": {"target": 0.1}}"#).unwrap_err();
        assert!(e.to_string().contains("target"), "{e}");
        let s: Scenario = serde_json::from_str(r#"{"stop": {"enabled": true}}"#).unwrap();
        assert!(s.stop.enabled && s.stop.target_rel_err == 0.02);
    }

    #[test]
    fn error_message_states_the_allowed_range() {
        let mut s = Scenario::default();
        s.collision.restitution = 2.0;
        let msg = s.validate().unwrap_err().to_string();
        assert!(
            msg.contains("collision.restitution") && msg.contains("[0, 1]"),
            "{msg}"
        );
    }

    #[test]
    fn bad_empirical_drag_parameters_name_the_field_and_range() {
        let emp = |s: &mut Scenario| s.drag.law = DragLawChoice::Empirical;
        let msg_of = |mutate: &dyn Fn(&mut Scenario)| {
            let mut s = Scenario::default();
            mutate(&mut s);
            s.validate().unwrap_err().to_string()
        };
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(
                field_of(|s| {
                    emp(s);
                    s.drag.viscosity = Some(bad);
                }),
                "drag.viscosity"
            );
            assert_eq!(
                field_of(|s| {
                    emp(s);
                    s.drag.density_ratio = Some(bad);
                }),
                "drag.density_ratio"
            );
        }
        let msg = msg_of(&|s| {
            emp(s);
            s.drag.viscosity = Some(0.0);
        });
        assert!(
            msg.contains("drag.viscosity") && msg.contains("> 0"),
            "{msg}"
        );
        let msg = msg_of(&|s| {
            emp(s);
            s.drag.cd_model = Some("stokes".into());
        });
        assert!(
            msg.contains("drag.cd_model")
                && msg.contains("\"stokes\"")
                && msg.contains("one of dallavalle, cheng, schiller_naumann"),
            "{msg}"
        );
        // A parameter of the empirical law under another law would silently do nothing.
        let msg = msg_of(&|s| s.drag.viscosity = Some(0.1));
        assert!(
            msg.contains("drag.viscosity")
                && msg.contains("unset unless drag.law = \"empirical\"")
                && msg.contains("quadratic"),
            "{msg}"
        );
        assert_eq!(
            field_of(|s| {
                s.drag.law = DragLawChoice::Linear;
                s.drag.cd_model = Some("cheng".into());
            }),
            "drag.cd_model"
        );
        assert_eq!(
            field_of(|s| s.drag.density_ratio = Some(0.168)),
            "drag.density_ratio"
        );
        let mut s = Scenario::default();
        emp(&mut s);
        s.drag.cd_model = Some("schiller_naumann".into());
        s.drag.viscosity = Some(0.01);
        s.validate().unwrap();
    }

    #[test]
    fn empirical_parameters_serialise_resolved_and_only_under_the_empirical_law() {
        let keys = |s: &Scenario| {
            let v = serde_json::to_value(s).unwrap();
            let mut k: Vec<String> = v["drag"].as_object().unwrap().keys().cloned().collect();
            k.sort();
            k
        };
        // Other laws: the JSON (and a sweep job's id) is what it was before the law existed.
        assert_eq!(
            keys(&Scenario::default()),
            ["cd_rho", "gamma", "interval", "law", "scheme"]
        );
        // The empirical law records the values it runs with, defaults included.
        let s: Scenario = serde_json::from_str(r#"{"drag": {"law": "empirical"}}"#).unwrap();
        let v = serde_json::to_value(&s).unwrap();
        assert_eq!(v["drag"]["density_ratio"], DEFAULT_DENSITY_RATIO);
        assert_eq!(v["drag"]["viscosity"], DEFAULT_VISCOSITY);
        assert_eq!(v["drag"]["cd_model"], "dallavalle");
        let text = serde_json::to_string(&s).unwrap();
        let back: Scenario = serde_json::from_str(&text).unwrap();
        assert_eq!(serde_json::to_string(&back).unwrap(), text);
        assert_eq!(
            crate::drag::Drag::from_scenario(&back),
            crate::drag::Drag::from_scenario(&s)
        );
    }

    #[test]
    fn auto_drag_law_follows_the_profile() {
        let mut s = Scenario::default();
        assert_eq!(s.drag_law(), DragLaw::Quadratic);
        s.fluid.profile = Profile::Parabolic;
        assert_eq!(s.drag_law(), DragLaw::Linear);
        s.drag.law = DragLawChoice::Quadratic;
        assert_eq!(s.drag_law(), DragLaw::Quadratic);
    }
}
