//! Scenario parameters: every number of the physical model with its default, and validation.
//!
//! Owns the serde types a user writes in a scenario or sweep file and the checks that turn a
//! bad value into a [`ScenarioError`] naming the field and its allowed range. It does not
//! build the initial state (see [`crate::bed`]) nor interpret the parameters.
//!
//! One file per section with its types, defaults and validation: `domain.rs` (the `box`
//! section), `grains.rs`, `collision.rs`, `fluid.rs`, `feedback.rs` (`fluid.feedback`),
//! `drag.rs`, `run.rs`, `stop.rs`, `observe.rs`, `steady.rs`, `sleep.rs`. Here: the scenario itself, the error type, the
//! checks that relate two sections (the box holds the grains, y0 lies in the box) and the
//! range checks every section shares.
//!
//! Units: lengths in l0, times in t0, masses in grain masses (every grain has mass 1).
//! Unknown fields are rejected at deserialisation (`deny_unknown_fields`) so a typo is an
//! error, not a silently ignored setting.

use serde::{Deserialize, Serialize};
use thiserror::Error;

mod collision;
mod domain;
mod drag;
mod feedback;
mod fluid;
mod grains;
mod observe;
mod run;
mod sleep;
mod steady;
mod stop;
pub use collision::Collision;
pub use domain::Domain;
pub use drag::{
    CdModelChoice, DragConfig, DragLaw, DragLawChoice, KickScheme, DEFAULT_CD_MODEL,
    DEFAULT_DENSITY_RATIO, DEFAULT_VISCOSITY,
};
pub use feedback::{
    Feedback, CD_RANGE, DEFAULT_RESOLUTION, DEFAULT_RESPONSE_TIME, MAX_CELLS, MIN_RESPONSE_KICKS,
};
pub use fluid::MAX_SURFACE_SPEED;
pub use fluid::{Fluid, Profile};
pub use grains::{ExplicitGrain, Grains, InitialState};
pub use observe::{
    FluxVelocity, FramesConfig, HopReference, Observe, PdfConfig, ProfilesConfig, RegimeCriterion,
    RegimesConfig,
};
pub use run::{Run, MAX_T_END};
pub use sleep::{Sleep, SleepPolicy, Stillness, WakeRule};
pub use steady::SteadyConfig;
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

/// Everything that defines one simulation run. `Scenario::default()` is docs/model.md's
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
    pub drag: DragConfig,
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

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            domain: Domain::default(),
            grains: Grains::default(),
            gravity: 12.0,
            collision: Collision::default(),
            fluid: Fluid::default(),
            drag: DragConfig::default(),
            run: Run::default(),
            stop: Stop::default(),
            observe: Observe::default(),
            steady: SteadyConfig::default(),
            sleep: Sleep::default(),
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
        d.validate()?;
        self.grains.validate_sizes()?;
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
        self.validate_capacity()?;
        self.validate_init()?;
        non_negative("gravity", self.gravity)?;
        self.collision.validate()?;
        self.fluid.validate(d.height)?;
        self.validate_drag()?;
        self.validate_feedback()?;
        self.run.validate()?;
        self.validate_work()?;
        self.validate_stop()?;
        self.validate_observe()?;
        self.steady.validate()?;
        self.sleep.validate()
    }
}

/// The most grains of the smaller diameter a box may hold, packed at 0.9: 700 times the
/// standard scene's 372, a bound on memory (positions, cells, queue) well above any scene
/// studied (the wide box has 1488).
pub const MAX_BOX_GRAINS: f64 = 2.6e5;

/// The most samples a run may record (`run.t_end / run.sample_interval`): each sampled
/// series is then at most 80 MB.
pub const MAX_SAMPLES: f64 = 1e7;

/// The most drag kicks a run may take (`run.t_end / drag.interval`): every kick visits
/// every awake grain, so this bounds a job's work where no event would.
pub const MAX_KICKS: f64 = 1e9;

impl Scenario {
    /// The box must not hold more than [`MAX_BOX_GRAINS`] of the smaller grains: a box of
    /// 1e308 l0 would otherwise ask for more memory than exists.
    fn validate_capacity(&self) -> Result<(), ScenarioError> {
        let d = self.grains.d_small.min(self.grains.d_large);
        let per_grain = std::f64::consts::PI * d * d / 4.0 / 0.9;
        let max_width = MAX_BOX_GRAINS * per_grain / self.domain.height;
        if self.domain.width > max_width {
            return Err(err(
                "box.width",
                self.domain.width,
                format!(
                    "at most {max_width:.4e} l0 with box.height = {} and grains of {d} l0 (a \
                     box holds at most {MAX_BOX_GRAINS:e} grains)",
                    self.domain.height
                ),
            ));
        }
        Ok(())
    }

    /// The samples and drag kicks a run asks for must stay countable ([`MAX_SAMPLES`],
    /// [`MAX_KICKS`]): an interval of 1e-15 t0 would be a job that never ends.
    fn validate_work(&self) -> Result<(), ScenarioError> {
        let t_end = self.run.t_end;
        let least = t_end / MAX_SAMPLES;
        if self.run.sample_interval < least {
            return Err(err(
                "run.sample_interval",
                self.run.sample_interval,
                format!("at least run.t_end / {MAX_SAMPLES:e} = {least:e} t0"),
            ));
        }
        let least = t_end / MAX_KICKS;
        if self.drag.interval < least {
            return Err(err(
                "drag.interval",
                self.drag.interval,
                format!("at least run.t_end / {MAX_KICKS:e} = {least:e} t0"),
            ));
        }
        Ok(())
    }
}

pub(super) fn err(
    field: &'static str,
    value: impl std::fmt::Display,
    allowed: String,
) -> ScenarioError {
    ScenarioError {
        field,
        value: short_number(value.to_string()),
        allowed,
    }
}

/// A value as the message shows it: a number too long to read (1e308 printed in full is
/// 309 digits) in scientific notation, anything else as it was given.
fn short_number(text: String) -> String {
    match text.parse::<f64>() {
        Ok(v) if text.len() > 16 => format!("{v:e}"),
        _ => text,
    }
}

pub(super) fn finite(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(err(field, v, "finite".into()))
    }
}

pub(super) fn positive(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(err(field, v, "finite and > 0".into()))
    }
}

pub(super) fn non_negative(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(err(field, v, "finite and >= 0".into()))
    }
}

pub(super) fn in_range(field: &'static str, v: f64, lo: f64, hi: f64) -> Result<(), ScenarioError> {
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
    fn the_fluid_speed_and_the_run_length_are_bounded_at_their_stated_maxima() {
        // The log profile at h = 16, y0 = 0.5, κ = 0.4: u_f(h) = u* ln(32) / 0.4.
        let log_max = MAX_SURFACE_SPEED * 0.4 / 32f64.ln();
        let ok = |f: &dyn Fn(&mut Scenario)| {
            let mut s = Scenario::default();
            f(&mut s);
            s.validate()
        };
        ok(&|s| s.fluid.u_star = log_max * (1.0 - 1e-12)).unwrap();
        let e = ok(&|s| s.fluid.u_star = log_max * (1.0 + 1e-12)).unwrap_err();
        assert_eq!(e.field, "fluid.u_star");
        let e = ok(&|s| s.fluid.u_star = 1e308).unwrap_err();
        assert_eq!((e.field, e.value.as_str()), ("fluid.u_star", "1e308"));
        // Parabolic: u_f(h) = u* (h − y0)² / 2.
        let par_max = MAX_SURFACE_SPEED / (15.5f64 * 15.5 / 2.0);
        let parabolic = |u: f64| {
            move |s: &mut Scenario| {
                s.fluid.profile = Profile::Parabolic;
                s.fluid.u_star = u;
            }
        };
        ok(&parabolic(par_max * (1.0 - 1e-12))).unwrap();
        assert_eq!(
            ok(&parabolic(par_max * (1.0 + 1e-12))).unwrap_err().field,
            "fluid.u_star"
        );
        ok(&|s| s.run.t_end = MAX_T_END).unwrap();
        // The box's capacity, the samples and the kicks.
        let e = ok(&|s| s.domain.width = 1e308).unwrap_err();
        assert_eq!((e.field, e.value.as_str()), ("box.width", "1e308"));
        let e = ok(&|s| s.grains.d_small = 1e-6).unwrap_err();
        assert_eq!(e.field, "box.width");
        let e = ok(&|s| s.run.sample_interval = 1e-9).unwrap_err();
        assert_eq!(e.field, "run.sample_interval");
        let e = ok(&|s| s.drag.interval = 1e-15).unwrap_err();
        assert_eq!(e.field, "drag.interval");
        ok(&|s| {
            s.run.t_end = MAX_T_END;
            s.domain.width = 128.0;
        })
        .unwrap();
        let e = ok(&|s| s.run.t_end = 1e308).unwrap_err();
        assert_eq!((e.field, e.value.as_str()), ("run.t_end", "1e308"));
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
        // The log profile's two open choices (docs/model.md): the base through κ, and C_D.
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
        let gas = crate::harness::perf::elastic_gas_scenario(100, 0.3, 100.0);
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
        let resolved = |d: &DragConfig| {
            (
                d.resolved_cd_model(),
                d.resolved_density_ratio(),
                d.resolved_viscosity(),
            )
        };
        assert_eq!(resolved(&back.drag), resolved(&s.drag));
    }

    #[test]
    fn correlation_names_round_trip() {
        for m in CdModelChoice::ALL {
            assert_eq!(CdModelChoice::from_name(m.name()), Some(m));
        }
        assert_eq!(CdModelChoice::from_name("stokes"), None);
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
