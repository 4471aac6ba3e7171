//! The definition's `bursts` section: the rule by which `sweep aggregate` finds bursts in
//! each job's q(t) (`{"k": 5, "q_floor": 0.02, "settle": 5, "merge_gap": 1}`, every field
//! optional), its defaults and its check.
//!
//! Owns what the rule's four numbers are and which values are allowed. What they mean is
//! [`crate::analyze::bursts`]'s. The section is analysis only, like `fits`: it enters the
//! definition's fingerprint when it differs from the defaults (so a definition without it
//! keeps the fingerprint it had before bursts existed) and never a job's id or params hash.

use serde::{Deserialize, Serialize};

/// A field of the rule out of its range: which (`k`, without the section's name), its
/// value and the range allowed. The expansion reports it as a definition error naming
/// `bursts.<field>`.
#[derive(Debug, Clone, PartialEq)]
pub struct OutOfRange {
    /// The field.
    pub field: &'static str,
    /// Its value.
    pub value: f64,
    /// The range allowed, in words (`> 0`).
    pub range: &'static str,
}

impl OutOfRange {
    /// What is wrong, in the definition errors' words.
    pub fn reason(&self) -> String {
        format!("{}: must be finite and {}", self.value, self.range)
    }
}

/// The rule a burst is found by: q above max(`q_floor`, median + `k` · robust sd) after
/// `settle` (the rule in full: [`crate::analyze::bursts`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BurstRule {
    /// Robust standard deviations above the median a sample must lie, > 0.
    pub k: f64,
    /// The lowest threshold (l0²/t0), ≥ 0: it decides on a sleeping bed, whose q is exactly
    /// 0 between bursts (no noise to scale by).
    pub q_floor: f64,
    /// Samples up to this time (t0) are left out, ≥ 0: the fresh bed's settling.
    pub settle: f64,
    /// Two runs above the threshold separated by a dip shorter than this (t0) are one
    /// burst, ≥ 0: an event whose flux dips for a sample or two is one event, not several
    /// (on the first front's resting beds, 0.1 t0 samples split events about 24 t0 apart
    /// into bursts 0.2–3 t0 apart).
    pub merge_gap: f64,
}

impl Default for BurstRule {
    /// k = 5, q_floor = 0.02 l0²/t0 (just above the largest excursion of the converged
    /// model's resting bed at log u* = 1, |q| ≤ 0.018 over 14.5 t0: BENCHMARKS.md, *Fast
    /// default*), settle = 5 t0, merge_gap = 1 t0.
    fn default() -> Self {
        BurstRule {
            k: 5.0,
            q_floor: 0.02,
            settle: 5.0,
            merge_gap: 1.0,
        }
    }
}

impl BurstRule {
    /// Whether the rule is the default one (then left out of the serialised definition,
    /// so the fingerprint of a definition without `bursts` is the one it always had).
    pub fn is_default(&self) -> bool {
        *self == BurstRule::default()
    }

    /// Each field in its range; the error names the field and the range.
    pub(super) fn check(&self) -> Result<(), OutOfRange> {
        let fields = [
            ("k", self.k, "> 0", self.k > 0.0),
            ("q_floor", self.q_floor, ">= 0", self.q_floor >= 0.0),
            ("settle", self.settle, ">= 0", self.settle >= 0.0),
            ("merge_gap", self.merge_gap, ">= 0", self.merge_gap >= 0.0),
        ];
        for (name, v, range, ok) in fields {
            if !(v.is_finite() && ok) {
                return Err(OutOfRange {
                    field: name,
                    value: v,
                    range,
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_field_is_optional_and_defaults_to_the_documented_rule() {
        let r: BurstRule = serde_json::from_str(r#"{"k": 3}"#).unwrap();
        assert_eq!(
            (r.k, r.q_floor, r.settle, r.merge_gap),
            (3.0, 0.02, 5.0, 1.0)
        );
        let d: BurstRule = serde_json::from_str("{}").unwrap();
        assert!(d.is_default());
        assert!(serde_json::from_str::<BurstRule>(r#"{"kk": 3}"#).is_err());
    }

    #[test]
    fn out_of_range_fields_are_named_with_their_range() {
        let err = |r: BurstRule| r.check().unwrap_err();
        let d = BurstRule::default();
        let e = err(BurstRule { k: 0.0, ..d });
        assert_eq!((e.field, e.range), ("k", "> 0"));
        assert_eq!(e.reason(), "0: must be finite and > 0");
        assert_eq!(err(BurstRule { k: -1.0, ..d }).value, -1.0);
        let e = err(BurstRule { q_floor: -0.1, ..d });
        assert_eq!(e.reason(), "-0.1: must be finite and >= 0");
        assert_eq!(err(BurstRule { settle: -5.0, ..d }).field, "settle");
        assert_eq!(
            err(BurstRule {
                merge_gap: -1.0,
                ..d
            })
            .field,
            "merge_gap"
        );
        assert_eq!(
            err(BurstRule {
                k: f64::INFINITY,
                ..d
            })
            .field,
            "k"
        );
        // The ends of the allowed ranges pass.
        BurstRule {
            q_floor: 0.0,
            settle: 0.0,
            merge_gap: 0.0,
            ..d
        }
        .check()
        .unwrap();
    }
}
