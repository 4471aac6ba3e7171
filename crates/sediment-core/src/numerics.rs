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
    /// Chosen on a measured front (BENCHMARKS.md, *Fast default*; issue #23) against the
    /// converged model (the `Model` preset; `results/reference-moving`: 5 seeds at log
    /// u* = 1.5 and 2, 3 at parabolic 0.1 and 0.2, 60 t0), on the model's own window
    /// (`sweep compare --until 60`): q_sat within 1.3σ at the four moving points (log
    /// 1.5: +6 %, z = +0.91; log 2: −2 %, −1.25; parabolic 0.1: +18 %, +0.33 over the
    /// model's bistable seeds; parabolic 0.2: +0.3 %, +0.08), q_creep, q_saltation and the
    /// transient length within 1.7σ, the velocity PDF passing the permutation test (p ≥
    /// 0.175 on equal windows). 26–40× fewer events than the model there. The floor 0.03
    /// it replaced read q_sat +21 % at log 1.5 (z = +3.47) and failed the PDF test at log
    /// 1.5 and 2. At the resting points, on the model's own window
    /// (`results/reference-rest`, one seed × 20 t0 a point), production's mean q is within 1.1–1.9σ of the model's at
    /// log 1 and parabolic 0.05 and at −1.2σ and −2.3σ (two samples of 5 seeds) at log
    /// 1.25, where its fresh beds creep as the model's does and then rest; from an aged
    /// resting bed the model, the bare numerics and production all hold it at rest.
    /// The two shortcuts need each other there: the floor alone (no sleeping) sets a
    /// resting bed creeping (q = 0.30 over 10 t0 from an aged bed at log 1.25), because a
    /// collision below the floor is elastic and a resting bed's contacts keep their
    /// energy until sleeping stops them. Bursts near threshold are the same from
    /// t_c = 10⁻⁵ to 10⁻⁶ (docs/results.md, *Are the bursts the model's?*). Where the bed
    /// saltates (`results/reference-saltating`, log u* = 5, 6, 20, 5 seeds × 100 t0):
    /// q_sat within 0.9σ (the floor 0.03 read it 0.2–1.2 % high, z up to +3.9), the
    /// contact-free split's q_saltation 20–25 % high at 5 and 6 (under 1.3 % of q_sat; z = +3.1, +3.7, as under 0.03), the PDF flagged
    /// at 6 (p = 0.016). At parabolic u* = 0.3, which no model run covers, it reads
    /// 2.7 % below t_c = 10⁻⁵ without shortcut over 5 seeds (z = −1.6).
    #[default]
    Production,
    /// t_c = 10⁻⁵ with no shortcut: the production preset until 2026-12-21, kept as the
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
