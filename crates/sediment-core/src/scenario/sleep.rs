//! The `sleep` section: which grains may sleep (the policy) and what wakes them (the wake
//! rule). The quiescent-bed shortcut itself lives in `simulation/sleep.rs`; the crate docs,
//! *Sleeping grains*, say what it does and what it costs.
//!
//! One policy survives the study of the sleeping criteria (docs/notes/sleeping.md,
//! docs/notes/fast-default.md): **stillness**. The criteria it replaced (slow for a few sync
//! points; static equilibrium) were measured and rejected there: slowness froze the
//! sub-threshold creep, and the equilibrium test cost more CPU than no sleeping at all.

use super::{err, non_negative, positive, ScenarioError};
use serde::{Deserialize, Serialize};

/// The quiescent-bed shortcut: a policy deciding who sleeps and a rule deciding who wakes.
///
/// JSON: `{"policy": "off"}` or `{"policy": {"stillness": {}}, "wake": {"speed": 0.1}}`
/// (omitted fields at their defaults).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Sleep {
    /// Who may fall asleep, and when.
    pub policy: SleepPolicy,
    /// What wakes a sleeper.
    pub wake: WakeRule,
}

/// Who may fall asleep.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SleepPolicy {
    /// No grain ever sleeps: the converged model's setting.
    #[default]
    Off,
    /// A grain still for a whole window, on the plate or on sleepers, amid still grains.
    Stillness(Stillness),
}

/// The stillness policy. At each sync point an awake grain within `displacement` of where
/// its current rest spell began counts one more sync point at rest; one beyond it starts a
/// new spell where it is. After `window` sync points at rest, a grain falls asleep if it
/// touches (within `contact_gap`) the plate or a sleeper, nothing awake touches it from
/// below, and every awake grain it touches has itself been at rest for a whole window
/// (sleeping amid stillness). A creeping grain, however slow, leaves its spot and stays
/// awake; a grain beside a moving one does not sleep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Stillness {
    /// Sync points at rest before a grain may sleep, ≥ 1 (100 are 1 t0 at Δt_d = 0.01).
    pub window: u32,
    /// Distance (l0) a grain may wander from where its rest spell began and still count as
    /// at rest, > 0: 2 % of a small grain's diameter, far above TC rattling (≈ g·t_c² a
    /// bounce), far below a creeping grain's travel over a window at the slowest creep
    /// resolved (0.01 l0/t0).
    pub displacement: f64,
    /// Gap (l0) under which two surfaces count as touching, for support, for stillness
    /// around a grain and for waking its neighbours, > 0: at least the fall of a woken grain
    /// over one Δt_d (g Δt_d²/2 = 6·10⁻⁴), so a wake reaches the next layer.
    pub contact_gap: f64,
    /// Least speed (l0/t0) at which a grain leaves a sleeper after a soft contact, ≥ 0;
    /// below the TC bounce speed g·t_c (0 included) it is g·t_c, as off the plate. A grain
    /// resting on a sleeper bounces on it with period 2·(this)/g: at g·t_c it chatters near
    /// 1/(2 t_c); at v its hops are v²/2g high (4·10⁻⁶ l0 at 0.01) and v/(g·t_c) times rarer
    /// (docs/notes/sleeping.md, *Sleeping amid stillness*). It changes only contacts with
    /// sleepers.
    pub bounce_speed: f64,
}

impl Default for Stillness {
    fn default() -> Self {
        Stillness {
            window: 100,
            displacement: 0.01,
            contact_gap: 0.01,
            bounce_speed: 0.01,
        }
    }
}

/// What wakes a sleeper: an impact whose normal closing speed exceeds `speed`, or, at a
/// sync point, an awake grain faster than `speed` touching it (within the policy's
/// `contact_gap`). A woken sleeper wakes the sleepers resting on it too, up the bed, so no
/// sleeper ever rests on an awake grain; and a grain squeezed against a sleeper (pinned
/// between it and the plate or another sleeper) wakes it whatever its speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WakeRule {
    /// Speed (l0/t0) above which an impact or a touching grain wakes a sleeper, > 0: what
    /// a rattling grain never reaches (≈ g·t_c), and low enough that a grain rolling over a
    /// frozen bed wakes it (why 0.1 rather than 0.5: docs/notes/sleeping.md, *A cheaper
    /// sleeper contact*).
    pub speed: f64,
}

impl Default for WakeRule {
    fn default() -> Self {
        WakeRule { speed: 0.1 }
    }
}

impl Sleep {
    /// The stillness policy's parameters, or `None` when no grain may sleep.
    pub fn stillness(&self) -> Option<&Stillness> {
        match &self.policy {
            SleepPolicy::Off => None,
            SleepPolicy::Stillness(s) => Some(s),
        }
    }

    /// True if grains may sleep at all.
    pub fn enabled(&self) -> bool {
        self.stillness().is_some()
    }

    /// The shortcut on, under the stillness policy at its defaults.
    pub fn stillness_default() -> Self {
        Self::stillness_over(Stillness::default().window)
    }

    /// The shortcut on, under the stillness policy over a `window` of sync points, its
    /// other parameters and the wake rule at their defaults.
    pub fn stillness_over(window: u32) -> Self {
        Sleep {
            policy: SleepPolicy::Stillness(Stillness {
                window,
                ..Stillness::default()
            }),
            wake: WakeRule::default(),
        }
    }

    /// Checks every field against its allowed range, naming it (`sleep.policy.stillness.window`).
    pub(super) fn validate(&self) -> Result<(), ScenarioError> {
        positive("sleep.wake.speed", self.wake.speed)?;
        let Some(s) = self.stillness() else {
            return Ok(());
        };
        if s.window < 1 {
            return Err(err(
                "sleep.policy.stillness.window",
                s.window,
                ">= 1".into(),
            ));
        }
        positive("sleep.policy.stillness.displacement", s.displacement)?;
        positive("sleep.policy.stillness.contact_gap", s.contact_gap)?;
        non_negative("sleep.policy.stillness.bounce_speed", s.bounce_speed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_json_names_the_policy_and_fills_what_it_omits() {
        let off: Sleep = serde_json::from_str(r#"{"policy": "off"}"#).unwrap();
        assert_eq!(off, Sleep::default());
        assert!(!off.enabled());
        let on: Sleep =
            serde_json::from_str(r#"{"policy": {"stillness": {"window": 50}}}"#).unwrap();
        let s = on.stillness().unwrap();
        assert_eq!((s.window, s.bounce_speed), (50, 0.01));
        assert_eq!(on.wake, WakeRule::default());
        let back: Sleep = serde_json::from_value(serde_json::to_value(on).unwrap()).unwrap();
        assert_eq!(back, on);
    }

    #[test]
    fn the_retired_fields_are_refused_by_name() {
        let e = serde_json::from_str::<Sleep>(r#"{"enabled": true}"#).unwrap_err();
        assert!(e.to_string().contains("enabled"), "{e}");
        let e = serde_json::from_str::<Sleep>(r#"{"policy": "balance"}"#).unwrap_err();
        assert!(e.to_string().contains("balance"), "{e}");
    }

    #[test]
    fn a_bad_field_is_named_with_its_range() {
        let e = Sleep::stillness_over(0).validate().unwrap_err().to_string();
        assert!(
            e.contains("sleep.policy.stillness.window") && e.contains(">= 1"),
            "{e}"
        );
        let mut s = Sleep::default();
        s.wake.speed = 0.0;
        assert!(s
            .validate()
            .unwrap_err()
            .to_string()
            .contains("sleep.wake.speed"));
    }
}
