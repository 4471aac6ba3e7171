//! The definition's `bed_age` section: the windows of bed age `sweep aggregate` reads q,
//! segregation and packing over (`{"windows": [0, 40, 100, 200]}`: the edges, in t0), and
//! its check.
//!
//! Owns what the section may say and which edges are allowed. What the windows measure is
//! [`crate::analyze::bed_age`]'s. The section is analysis only, like `fits` and `bursts`:
//! absent it serialises to nothing (a definition without it keeps its fingerprint),
//! present it enters the fingerprint, and never a job's id or params hash.

use serde::{Deserialize, Serialize};

/// The windows of bed age: consecutive edges (t0) make the windows (a, b] of each job's
/// sample times (a fresh job's time is its bed's age).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BedAge {
    /// Strictly increasing edges, the first ≥ 0, the last ≤ every job's `run.t_end`; at
    /// least three (two windows).
    pub windows: Vec<f64>,
}

/// What is wrong with a `bed_age` section: the field (`windows` or `windows[i]`, without
/// the section's name) and why, in the definition errors' words.
#[derive(Debug, Clone, PartialEq)]
pub struct BadWindows {
    /// The field.
    pub field: String,
    /// What is wrong, with the range allowed.
    pub reason: String,
}

impl BedAge {
    /// The windows as (lower, upper) edges, in order.
    pub fn pairs(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.windows.windows(2).map(|w| (w[0], w[1]))
    }

    /// At least two windows, edges finite, the first ≥ 0, each above the one before, the
    /// last ≤ `t_end` (the shortest job's run length).
    pub(super) fn check(&self, t_end: f64) -> Result<(), BadWindows> {
        let bad = |field: String, reason: String| Err(BadWindows { field, reason });
        let w = &self.windows;
        if w.len() < 3 {
            return bad(
                "windows".into(),
                format!(
                    "{} edges: give at least 3 (two windows), strictly increasing from >= 0 to <= run.t_end ({t_end})",
                    w.len()
                ),
            );
        }
        for (i, &v) in w.iter().enumerate() {
            let field = format!("windows[{i}]");
            if !v.is_finite() || v < 0.0 {
                return bad(field, format!("{v}: must be finite and >= 0"));
            }
            if i > 0 && v <= w[i - 1] {
                return bad(
                    field,
                    format!("{v}: must be above the edge before it ({})", w[i - 1]),
                );
            }
        }
        let last = w[w.len() - 1];
        if last > t_end {
            return bad(
                format!("windows[{}]", w.len() - 1),
                format!("{last}: the last edge must be <= run.t_end ({t_end}, the shortest job's)"),
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(edges: &[f64], t_end: f64) -> Result<(), BadWindows> {
        BedAge {
            windows: edges.to_vec(),
        }
        .check(t_end)
    }

    #[test]
    fn good_windows_pass_and_pair_up() {
        let b = BedAge {
            windows: vec![0.0, 40.0, 100.0],
        };
        b.check(100.0).unwrap();
        assert_eq!(b.pairs().collect::<Vec<_>>(), [(0.0, 40.0), (40.0, 100.0)]);
        let parsed: BedAge = serde_json::from_str(r#"{"windows": [0, 40, 100]}"#).unwrap();
        assert_eq!(parsed, b);
        assert!(serde_json::from_str::<BedAge>(r#"{"window": [0, 1, 2]}"#).is_err());
    }

    #[test]
    fn each_bad_edge_is_named_with_the_range_allowed() {
        let e = check(&[0.0, 40.0], 100.0).unwrap_err();
        assert_eq!(e.field, "windows");
        assert!(
            e.reason.starts_with("2 edges: give at least 3"),
            "{}",
            e.reason
        );
        let e = check(&[-1.0, 40.0, 100.0], 100.0).unwrap_err();
        assert_eq!(
            (e.field.as_str(), e.reason.as_str()),
            ("windows[0]", "-1: must be finite and >= 0")
        );
        let e = check(&[0.0, 40.0, 40.0], 100.0).unwrap_err();
        assert_eq!(
            (e.field.as_str(), e.reason.as_str()),
            ("windows[2]", "40: must be above the edge before it (40)")
        );
        let e = check(&[0.0, 50.0, 20.0, 60.0], 100.0).unwrap_err();
        assert_eq!(e.field, "windows[2]");
        let e = check(&[0.0, f64::NAN, 60.0], 100.0).unwrap_err();
        assert_eq!(e.field, "windows[1]");
        let e = check(&[0.0, 40.0, 120.0], 100.0).unwrap_err();
        assert_eq!(
            (e.field.as_str(), e.reason.as_str()),
            (
                "windows[2]",
                "120: the last edge must be <= run.t_end (100, the shortest job's)"
            )
        );
        // The ends of the allowed range pass.
        check(&[0.0, 50.0, 100.0], 100.0).unwrap();
    }
}
