//! Named numerics presets: the numerical choices docs/model.md leaves to the method (the TC time
//! t_c, the velocity floor, the drag interval and scheme, the quiescent-bed shortcut),
//! bundled under one name.
//!
//! Owns each preset's values, in one place: a sweep definition, `sweep single` and the
//! benchmarks name a preset ([`Numerics::Production`] unless told otherwise) instead of
//! copying its numbers. It does not own the physics (profile, drag law, grains): a preset
//! sets only fields that a converged run would not depend on.
//!
//! [`Scenario::default()`] stays docs/model.md's scene, whose numerics are [`Numerics::Model`];
//! a preset is applied on top of the defaults and below everything a user writes, so an
//! explicit field always wins. What each preset costs and how far it is from the converged
//! model is measured in BENCHMARKS.md (*The TC time t_c*, *Fast default*).

use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};

/// A named set of numerical choices.
///
/// The default is [`Numerics::Production`], what runs unless a user names another; the
/// default *scenario* is [`Numerics::Model`]'s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Numerics {
    /// docs/model.md's numerics: t_c = 10⁻⁶, no velocity floor, no sleeping, Δt_d = 0.01 t0,
    /// Strang splitting. The converged reference every shortcut is judged against.
    Model,
    /// What the shipped sweeps run: t_c = 10⁻⁵, the velocity floor
    /// `collision.elastic_speed` = 0.1 l0/t0 and the quiescent-bed shortcut under the
    /// stillness policy at its defaults ([`crate::scenario::Stillness`], wake 0.1 l0/t0).
    /// The cheapest setting found within 2σ of the converged model (the `Model` preset) in
    /// q_sat, its split and the velocity PDF where the bed moves near threshold; where it
    /// saltates, the contact-free q_saltation and the PDF depart (docs/results.md). The two
    /// shortcuts need each other: a collision below the floor is elastic, so the floor alone
    /// sets a resting bed creeping, and sleeping is what stops its contacts. The figures,
    /// point by point: BENCHMARKS.md, *Fast default*; how the preset was chosen, and the
    /// figures this comment used to carry: docs/notes/fast-default.md.
    #[default]
    Production,
    /// t_c = 10⁻⁵ with no shortcut: the production preset before the shortcuts, kept as the
    /// baseline the shortcuts' savings are quoted against and so that the studies measured
    /// with it (`sweeps/bench-*.json`) keep their meaning.
    Bare,
}

impl Numerics {
    /// Every preset, in the order docs and errors list them.
    pub const ALL: [Numerics; 3] = [Numerics::Model, Numerics::Production, Numerics::Bare];

    /// The preset's name as written in JSON and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Numerics::Model => "model",
            Numerics::Production => "production",
            Numerics::Bare => "bare",
        }
    }

    /// The preset named `name`, if any.
    pub fn from_name(name: &str) -> Option<Numerics> {
        Self::ALL.into_iter().find(|n| n.name() == name)
    }

    /// The scenario fields this preset sets, as a nested JSON object to merge over the
    /// defaults. Every preset spells out t_c, so a definition that names a preset never
    /// depends on the engine's default t_c.
    pub fn overrides(self) -> Value {
        match self {
            Numerics::Model => json!({"collision": {"t_c": 1e-6}}),
            Numerics::Bare => json!({"collision": {"t_c": 1e-5}}),
            // Bare's numerics with the two shortcuts on: the t_c lives in one place.
            Numerics::Production => {
                let mut v = Numerics::Bare.overrides();
                deep_merge(
                    &mut v,
                    &json!({
                        "collision": {"elastic_speed": 0.1},
                        "sleep": {"policy": {"stillness": {}}},
                    }),
                );
                v
            }
        }
    }

    /// [`Scenario::default()`] with this preset applied.
    pub fn scenario(self) -> Scenario {
        let mut v = serde_json::to_value(Scenario::default()).expect("a scenario serialises");
        deep_merge(&mut v, &self.overrides());
        serde_json::from_value(v).expect("a preset's overrides are scenario fields")
    }

    /// Applies this preset's fields to `s`, leaving every other field as it is.
    pub fn apply(self, s: &mut Scenario) {
        let mut v = serde_json::to_value(&*s).expect("a scenario serialises");
        deep_merge(&mut v, &self.overrides());
        *s = serde_json::from_value(v).expect("a preset's overrides are scenario fields");
    }
}

impl std::fmt::Display for Numerics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Merges `patch` into `target`: objects merge key by key, anything else replaces. How a
/// preset, and every override of a sweep definition, goes over a scenario's JSON (the
/// sweep crate's canonical JSON helpers re-export it).
pub fn deep_merge(target: &mut Value, patch: &Value) {
    match (target, patch) {
        (Value::Object(t), Value::Object(p)) => {
            for (k, v) in p {
                match t.get_mut(k) {
                    Some(slot) if slot.is_object() && v.is_object() => deep_merge(slot, v),
                    _ => {
                        t.insert(k.clone(), v.clone());
                    }
                }
            }
        }
        (t, p) => *t = p.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_preset_is_the_default_scenario() {
        assert_eq!(Numerics::Model.scenario(), Scenario::default());
    }

    #[test]
    fn every_preset_gives_a_valid_scenario_and_sets_t_c() {
        for n in Numerics::ALL {
            let s = n.scenario();
            s.validate().unwrap();
            assert!(n.overrides()["collision"]["t_c"].is_f64(), "{n}");
            assert_eq!(Numerics::from_name(n.name()), Some(n));
        }
        let p = Numerics::Production.scenario();
        assert_eq!((p.collision.t_c, p.collision.elastic_speed), (1e-5, 0.1));
        assert_eq!(
            p.sleep.stillness(),
            Some(&crate::scenario::Stillness::default())
        );
        assert!(!Numerics::Model.scenario().sleep.enabled());
    }

    #[test]
    fn apply_changes_only_the_preset_fields() {
        let mut s = Scenario::default();
        s.fluid.u_star = 3.0;
        s.run.t_end = 7.0;
        Numerics::Production.apply(&mut s);
        let mut expected = Numerics::Production.scenario();
        expected.fluid.u_star = 3.0;
        expected.run.t_end = 7.0;
        assert_eq!(s, expected);
    }
}
