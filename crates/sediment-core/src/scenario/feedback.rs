//! The `fluid.feedback` section: the optional two-way coupling of the fluid to the grains,
//! its parameters with their defaults, and the checks that relate it to the `drag` section
//! (one fluid density, one viscosity) and to the box.
//!
//! Absent (the default) the fluid is the source's fixed profile and a scenario serialises
//! as it did before the section existed, so no job id moves. Present, even empty, the
//! coupling is on with its defaults. The physics (the column, its average, the profile
//! table) is `physics/fluid_column.rs`'s, resolved in `simulation/params.rs`; the model is
//! docs/model.md's *Fluid feedback*.

use super::drag::DEFAULT_VISCOSITY;
use super::{err, positive, DragLaw, Profile, Scenario, ScenarioError, DEFAULT_DENSITY_RATIO};
use serde::{Deserialize, Serialize};

/// Fluid feedback: the grains' drag slows the fluid.
///
/// ρ_f/ρ_p and ν_f are one concept with the empirical drag law's `drag.density_ratio` and
/// `drag.viscosity`: under that law an absent value here takes the drag's, and a value that
/// differs from the drag's is refused. Under the other laws an absent value is the
/// empirical law's default. An absent value serialises as absent.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Feedback {
    /// ρ_f/ρ_p, > 0: the fluid's density over the small grain's (see
    /// [`Scenario::feedback_density_ratio`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density_ratio: Option<f64>,
    /// ν_f (l0²/t0), > 0: the fluid's kinematic viscosity, parabolic profile only (the log
    /// profile's mixing length has none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub viscosity: Option<f64>,
    /// T_f (t0): the averaging time of the grain-borne stress, at least
    /// [`MIN_RESPONSE_KICKS`] drag intervals.
    pub response_time: f64,
    /// Δy (l0): the column's height resolution, in [(h − y0)/[`MAX_CELLS`], h − y0].
    pub resolution: f64,
}

impl Default for Feedback {
    fn default() -> Self {
        Feedback {
            density_ratio: None,
            viscosity: None,
            response_time: DEFAULT_RESPONSE_TIME,
            resolution: DEFAULT_RESOLUTION,
        }
    }
}

/// Default T_f (t0): a hop's flight time (a one-diameter hop lasts ≈ 0.4 t0, a saltation
/// hop of a few diameters about 1 t0), so the fluid answers the grains' mean, not each
/// hop; 100 drag intervals at the default Δt_d.
pub const DEFAULT_RESPONSE_TIME: f64 = 1.0;

/// Default Δy (l0): a tenth of a small grain's diameter, as the bed surface's slabs.
pub const DEFAULT_RESOLUTION: f64 = 0.05;

/// T_f must span at least this many drag intervals: the average then weighs each kick at
/// most 1 − e^(−1/10) ≈ 10 %, so the fluid cannot follow one kick's fluctuation.
pub const MIN_RESPONSE_KICKS: f64 = 10.0;

/// The most cells the column may have: a bound on memory and on the cost of a kick
/// (the standard scene at the default Δy has 310).
pub const MAX_CELLS: f64 = 1e5;

/// The range of C_D = `drag.cd_rho` / (ρ_f/ρ_p) accepted under the quadratic law with
/// feedback on. 0.3 is the least a cylinder's (or a sphere's) drag coefficient reaches,
/// past the drag crisis; 100 is a cylinder's near Re ≈ 0.05 (Lamb's Oseen drag), far into
/// the viscous range where a constant C_D no longer describes the drag at all.
pub const CD_RANGE: (f64, f64) = (0.3, 100.0);

impl Scenario {
    /// ρ_f/ρ_p in force with feedback on: the section's, else the empirical drag law's
    /// (given or default), else [`DEFAULT_DENSITY_RATIO`]. `None` with feedback off.
    ///
    /// ρ_p is the **small** grain's 2-D density, grain mass 1 over the area of a disk of
    /// diameter `grains.d_small` (16/π ≈ 5.093 l0⁻² for d = 0.5): the small grains are 80 %
    /// of the bed and set the length scale, and the empirical law's default ratio is a small
    /// grain's.
    pub fn feedback_density_ratio(&self) -> Option<f64> {
        let f = self.fluid.feedback.as_ref()?;
        Some(
            f.density_ratio
                .unwrap_or(if self.drag_law() == DragLaw::Empirical {
                    self.drag.resolved_density_ratio()
                } else {
                    DEFAULT_DENSITY_RATIO
                }),
        )
    }

    /// ν_f (l0²/t0) in force with feedback on: the section's, else the empirical law's
    /// (given or default), else [`DEFAULT_VISCOSITY`]. `None` with feedback off.
    pub fn feedback_viscosity(&self) -> Option<f64> {
        let f = self.fluid.feedback.as_ref()?;
        Some(
            f.viscosity
                .unwrap_or(if self.drag_law() == DragLaw::Empirical {
                    self.drag.resolved_viscosity()
                } else {
                    DEFAULT_VISCOSITY
                }),
        )
    }

    /// ρ_f, the fluid's mass per unit area (grain masses per l0²) with feedback on:
    /// ρ_f/ρ_p times the small grain's 2-D density 1/(π (d_small/2)²).
    pub fn feedback_fluid_density(&self) -> Option<f64> {
        let r = 0.5 * self.grains.d_small;
        Some(self.feedback_density_ratio()? / (std::f64::consts::PI * r * r))
    }

    /// The quadratic law's drag coefficient C_D = `drag.cd_rho` / (ρ_f/ρ_p), defined once
    /// feedback gives the fluid a density; `None` with feedback off or under another law.
    /// 0.397 at the defaults (Dallavalle's fast-slip limit).
    pub fn feedback_drag_coefficient(&self) -> Option<f64> {
        let ratio = self.feedback_density_ratio()?;
        (self.drag_law() == DragLaw::Quadratic).then(|| self.drag.cd_rho / ratio)
    }

    pub(super) fn validate_feedback(&self) -> Result<(), ScenarioError> {
        let Some(f) = &self.fluid.feedback else {
            return Ok(());
        };
        let empirical = self.drag_law() == DragLaw::Empirical;
        if let Some(r) = f.density_ratio {
            positive("fluid.feedback.density_ratio", r)?;
            let drag = self.drag.resolved_density_ratio();
            if empirical && r != drag {
                return Err(one_concept("density_ratio", r, drag));
            }
        }
        if let Some(nu) = f.viscosity {
            positive("fluid.feedback.viscosity", nu)?;
            if self.fluid.profile != Profile::Parabolic {
                return Err(err(
                    "fluid.feedback.viscosity",
                    nu,
                    "unset unless fluid.profile = \"parabolic\" (the log profile's mixing \
                     length has no viscosity)"
                        .into(),
                ));
            }
            let drag = self.drag.resolved_viscosity();
            if empirical && nu != drag {
                return Err(one_concept("viscosity", nu, drag));
            }
        }
        let least = MIN_RESPONSE_KICKS * self.drag.interval;
        if !(f.response_time.is_finite() && f.response_time >= least) {
            return Err(err(
                "fluid.feedback.response_time",
                f.response_time,
                format!("finite and >= {MIN_RESPONSE_KICKS} drag.interval = {least} t0"),
            ));
        }
        let depth = self.domain.height - self.fluid.y0;
        let finest = depth / MAX_CELLS;
        if !(f.resolution.is_finite() && f.resolution >= finest && f.resolution <= depth) {
            return Err(err(
                "fluid.feedback.resolution",
                f.resolution,
                format!(
                    "in [{finest:e}, {depth}] l0 (at most the fluid's depth box.height − \
                     fluid.y0, at least {MAX_CELLS:e} cells in it)"
                ),
            ));
        }
        if let Some(cd) = self.feedback_drag_coefficient() {
            let (lo, hi) = CD_RANGE;
            if !(lo..=hi).contains(&cd) {
                let ratio = self.feedback_density_ratio().expect("feedback is on");
                let cd_rho = self.drag.cd_rho;
                return Err(err(
                    "fluid.feedback.density_ratio",
                    ratio,
                    format!(
                        "in [{:.4e}, {:.4e}] with drag.cd_rho = {cd_rho}, so that the quadratic \
                         law's C_D = drag.cd_rho / density_ratio lies in [{lo}, {hi}] (it is \
                         {cd:.4e})",
                        cd_rho / hi,
                        cd_rho / lo
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// A feedback value that differs from the empirical drag law's: one concept, one value.
fn one_concept(name: &'static str, value: f64, drag: f64) -> ScenarioError {
    let field = match name {
        "density_ratio" => "fluid.feedback.density_ratio",
        _ => "fluid.feedback.viscosity",
    };
    err(
        field,
        value,
        format!(
            "unset or equal to drag.{name} = {drag} (under the empirical law the drag and \
             the fluid share one {name})"
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn on(json: &str) -> Scenario {
        serde_json::from_str(json).unwrap()
    }

    fn field_of(json: &str) -> (&'static str, String) {
        let e = on(json).validate().unwrap_err();
        (e.field, e.to_string())
    }

    #[test]
    fn without_the_section_a_scenario_serialises_as_before() {
        let text = serde_json::to_string(&Scenario::default()).unwrap();
        assert!(!text.contains("feedback"), "{text}");
        let s = on(r#"{"fluid": {"feedback": {}}}"#);
        s.validate().unwrap();
        let back: Scenario = serde_json::from_str(&serde_json::to_string(&s).unwrap()).unwrap();
        assert_eq!(back, s);
        assert_eq!(s.fluid.feedback, Some(Feedback::default()));
    }

    #[test]
    fn the_defaults_resolve_to_the_small_grains_density_and_dallavalles_cd() {
        let s = on(r#"{"fluid": {"feedback": {}}}"#);
        assert_eq!(s.feedback_density_ratio(), Some(0.168));
        let rho_p = 16.0 / std::f64::consts::PI;
        assert!((s.feedback_fluid_density().unwrap() - 0.168 * rho_p).abs() < 1e-15);
        let cd = s.feedback_drag_coefficient().unwrap();
        assert!((cd - 0.0667 / 0.168).abs() < 1e-15, "{cd}");
        assert_eq!(Scenario::default().feedback_drag_coefficient(), None);
    }

    #[test]
    fn under_the_empirical_law_the_fluid_takes_the_drags_density_and_viscosity() {
        let s = on(r#"{"fluid": {"profile": "parabolic", "feedback": {}},
                       "drag": {"law": "empirical", "density_ratio": 0.4, "viscosity": 0.2}}"#);
        s.validate().unwrap();
        assert_eq!(s.feedback_density_ratio(), Some(0.4));
        assert_eq!(s.feedback_viscosity(), Some(0.2));
        let (field, msg) = field_of(
            r#"{"fluid": {"feedback": {"density_ratio": 0.3}}, "drag": {"law": "empirical"}}"#,
        );
        assert_eq!(field, "fluid.feedback.density_ratio");
        assert!(msg.contains("drag.density_ratio = 0.168"), "{msg}");
        let (field, msg) = field_of(
            r#"{"fluid": {"profile": "parabolic", "feedback": {"viscosity": 0.3}},
                "drag": {"law": "empirical", "viscosity": 0.2}}"#,
        );
        assert_eq!(field, "fluid.feedback.viscosity");
        assert!(msg.contains("drag.viscosity = 0.2"), "{msg}");
        // The same value twice is one value.
        on(r#"{"fluid": {"feedback": {"density_ratio": 0.168}}, "drag": {"law": "empirical"}}"#)
            .validate()
            .unwrap();
    }

    #[test]
    fn bad_values_name_their_field_and_range() {
        let cases = [
            (r#"{"density_ratio": 0}"#, "fluid.feedback.density_ratio"),
            (r#"{"density_ratio": -1}"#, "fluid.feedback.density_ratio"),
            (r#"{"response_time": 0.05}"#, "fluid.feedback.response_time"),
            (r#"{"resolution": 0}"#, "fluid.feedback.resolution"),
            (r#"{"resolution": 15.6}"#, "fluid.feedback.resolution"),
            (r#"{"resolution": 1e-300}"#, "fluid.feedback.resolution"),
            (r#"{"viscosity": 0.1}"#, "fluid.feedback.viscosity"),
            // C_D = 0.0667 / 0.001 = 67 is accepted, 0.0667 / 0.0005 = 133 is not; nor is
            // 0.0667 / 0.5 = 0.13.
            (
                r#"{"density_ratio": 0.0005}"#,
                "fluid.feedback.density_ratio",
            ),
            (r#"{"density_ratio": 0.5}"#, "fluid.feedback.density_ratio"),
        ];
        for (section, want) in cases {
            let (field, msg) = field_of(&format!(r#"{{"fluid": {{"feedback": {section}}}}}"#));
            assert_eq!(field, want, "{section}: {msg}");
            assert!(!msg.contains('\n'), "{msg}");
        }
        on(
            r#"{"fluid": {"feedback": {"density_ratio": 0.001, "response_time": 0.1,
                                       "resolution": 15.5}}}"#,
        )
        .validate()
        .unwrap();
        let (_, msg) = field_of(r#"{"fluid": {"feedback": {"response_time": 0.05}}}"#);
        assert!(msg.contains(">= 10 drag.interval = 0.1 t0"), "{msg}");
    }
}
