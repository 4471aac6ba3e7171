//! The `drag` section: the drag law as written (`auto` resolved against the profile), its
//! parameters with their defaults, the correlations by name, the kick scheme, and their
//! validation. The laws themselves, and the correlations' formulas, are physics'
//! (`physics/drag/`), resolved from this section in `simulation/params.rs`.
//!
//! One name a concept: [`DragConfig`] is the section as written; [`DragLawChoice`] the law
//! as written (`auto` among them) and [`DragLaw`] the law in force once `auto` is resolved
//! ([`Scenario::drag_law`]), a name without coefficients; [`CdModelChoice`] a correlation
//! by name. Physics' `drag::Drag` (the law in force with its coefficients) and
//! `drag::CdModel` (a correlation's formula) are what they resolve to. A `…Choice` is what a
//! scenario writes, a `…Config` a section of it; physics' types have the bare names.

use super::{err, positive, Profile, Scenario, ScenarioError};
use serde::{Deserialize, Serialize};

/// Drag law and kick scheme.
///
/// The empirical law's three parameters are optional: absent means the default below, and
/// giving one with another law is an error (a value that would silently do nothing). A
/// scenario serialises them only under the empirical law, resolved to the values in force,
/// so an empirical job's JSON records the numbers it ran with, and the default left
/// implicit and the default spelled out are one job (one identity, docs/sweep.md).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DragConfig {
    /// Which law; `auto` picks docs/model.md's default for the profile (log → quadratic,
    /// parabolic → linear).
    pub law: DragLawChoice,
    /// Linear-law coefficient γ (1/t0), > 0.
    pub gamma: f64,
    /// Quadratic-law coefficient C_D ρ_f/ρ_p, > 0.
    pub cd_rho: f64,
    /// Kick interval Δt_d (t0), > 0. Also the interval at which all grains are brought to a
    /// common time and the event queue is rebuilt (the checkpoint points).
    pub interval: f64,
    /// Operator splitting of the kicks; see [`KickScheme`].
    pub scheme: KickScheme,
    /// Empirical law: density ratio ρ_f/ρ_p, > 0 (default [`DEFAULT_DENSITY_RATIO`]).
    pub density_ratio: Option<f64>,
    /// Empirical law: kinematic viscosity ν (l0²/t0), > 0 (default [`DEFAULT_VISCOSITY`]).
    pub viscosity: Option<f64>,
    /// Empirical law: the correlation C_D(Re) by name, one of
    /// [`CdModelChoice::name`] (default [`DEFAULT_CD_MODEL`]).
    pub cd_model: Option<String>,
}

/// Default ρ_f/ρ_p of the empirical law: Dallavalle's fast-slip limit C_D∞ ρ_f/ρ_p =
/// 0.3969 × 0.168 = 0.0667 is then the quadratic law's default `cd_rho` (to 0.03 %), so the
/// two laws differ only where Re is finite. A grain about six times denser than the fluid
/// (a heavy mineral in water). See the crate docs.
pub const DEFAULT_DENSITY_RATIO: f64 = 0.168;
/// Default ν of the empirical law (l0²/t0): water (10⁻⁶ m²/s) for a small grain of 0.25 mm
/// (l0 = 0.5 mm, t0 = √(12 l0/g) = 24.7 ms). See the crate docs.
pub const DEFAULT_VISCOSITY: f64 = 0.1;
/// Default correlation of the empirical law.
pub const DEFAULT_CD_MODEL: CdModelChoice = CdModelChoice::Dallavalle;

/// A correlation C_D(Re) of the empirical law as a scenario names it (`drag.cd_model`). Its
/// formula is physics' `drag::CdModel` of the same variant, which the simulation resolves
/// it to; the references are there.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CdModelChoice {
    /// Dallavalle (1948): C_D = (0.63 + 4.8/√Re)².
    Dallavalle,
    /// Cheng (1997), natural sediment: C_D = [(32/Re)^(2/3) + 1]^(3/2).
    Cheng,
    /// Schiller & Naumann (1933), spheres: C_D = 24/Re (1 + 0.15 Re^0.687) for Re ≤ 1000,
    /// 0.44 beyond.
    SchillerNaumann,
}

impl CdModelChoice {
    /// Every correlation, in the order the docs list them.
    pub const ALL: [CdModelChoice; 3] = [
        CdModelChoice::Dallavalle,
        CdModelChoice::Cheng,
        CdModelChoice::SchillerNaumann,
    ];

    /// The name used in scenario files (`drag.cd_model`).
    pub fn name(self) -> &'static str {
        match self {
            CdModelChoice::Dallavalle => "dallavalle",
            CdModelChoice::Cheng => "cheng",
            CdModelChoice::SchillerNaumann => "schiller_naumann",
        }
    }

    /// The correlation called `name`, if any.
    pub fn from_name(name: &str) -> Option<CdModelChoice> {
        CdModelChoice::ALL.into_iter().find(|m| m.name() == name)
    }
}

impl DragConfig {
    /// ρ_f/ρ_p in force under the empirical law.
    pub fn resolved_density_ratio(&self) -> f64 {
        self.density_ratio.unwrap_or(DEFAULT_DENSITY_RATIO)
    }

    /// ν (l0²/t0) in force under the empirical law.
    pub fn resolved_viscosity(&self) -> f64 {
        self.viscosity.unwrap_or(DEFAULT_VISCOSITY)
    }

    /// The correlation in force under the empirical law; `None` if `cd_model` names none.
    pub fn resolved_cd_model(&self) -> Option<CdModelChoice> {
        match &self.cd_model {
            None => Some(DEFAULT_CD_MODEL),
            Some(name) => CdModelChoice::from_name(name),
        }
    }
}

impl Serialize for DragConfig {
    fn serialize<S: serde::Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        /// The fields in declaration order; the empirical ones only when in use.
        #[derive(Serialize)]
        struct Repr<'a> {
            law: DragLawChoice,
            gamma: f64,
            cd_rho: f64,
            interval: f64,
            scheme: KickScheme,
            #[serde(skip_serializing_if = "Option::is_none")]
            density_ratio: Option<f64>,
            #[serde(skip_serializing_if = "Option::is_none")]
            viscosity: Option<f64>,
            #[serde(skip_serializing_if = "Option::is_none")]
            cd_model: Option<&'a str>,
        }
        let empirical = self.law == DragLawChoice::Empirical;
        let resolved_name = self.resolved_cd_model().map(CdModelChoice::name);
        Repr {
            law: self.law,
            gamma: self.gamma,
            cd_rho: self.cd_rho,
            interval: self.interval,
            scheme: self.scheme,
            density_ratio: self
                .density_ratio
                .or(empirical.then_some(DEFAULT_DENSITY_RATIO)),
            viscosity: self.viscosity.or(empirical.then_some(DEFAULT_VISCOSITY)),
            cd_model: match (&self.cd_model, empirical) {
                (Some(name), _) => Some(resolved_name.unwrap_or(name.as_str())),
                (None, true) => resolved_name,
                (None, false) => None,
            },
        }
        .serialize(ser)
    }
}

/// The drag law as written in a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DragLawChoice {
    /// Log profile → quadratic, parabolic → linear.
    Auto,
    /// F = γ (u_f − v).
    Linear,
    /// F = (3/4)(C_D ρ_f/ρ_p)/d |u_f − v| (u_f − v).
    Quadratic,
    /// F = (3/4)(ρ_f/ρ_p)(C_D(Re)/d) |u_f − v| (u_f − v), Re = |u_f − v| d/ν, with C_D(Re)
    /// from `cd_model` ([`CdModelChoice`]). Never chosen by `auto`.
    Empirical,
    /// No drag at all (gas tests); the sync points still happen every `interval`.
    None,
}

/// How the drag kicks split with the ballistic flights.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KickScheme {
    /// Lie splitting: a full kick at the end of each interval; samples see the state before
    /// the kick. First order in Δt_d.
    Lie,
    /// Strang splitting: half kicks either side of every interval (merged into one full kick
    /// at interior points); samples see the state between the two halves. Second order.
    Strang,
}

impl Default for DragConfig {
    fn default() -> Self {
        DragConfig {
            law: DragLawChoice::Auto,
            gamma: 1.0,
            cd_rho: 0.0667,
            interval: 0.01,
            scheme: KickScheme::Strang,
            density_ratio: None,
            viscosity: None,
            cd_model: None,
        }
    }
}

/// The drag law after resolving `auto` against the profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DragLaw {
    /// F = γ (u_f − v).
    Linear,
    /// F = (3/4)(C_D ρ_f/ρ_p)/d |u_f − v| (u_f − v).
    Quadratic,
    /// F = (3/4)(ρ_f/ρ_p)(C_D(Re)/d) |u_f − v| (u_f − v).
    Empirical,
    /// No drag.
    None,
}

impl Scenario {
    /// The drag law in force: `auto` resolved by docs/model.md's defaults.
    pub fn drag_law(&self) -> DragLaw {
        match (self.drag.law, self.fluid.profile) {
            (DragLawChoice::Auto, Profile::Log) | (DragLawChoice::Quadratic, _) => {
                DragLaw::Quadratic
            }
            (DragLawChoice::Auto, Profile::Parabolic) | (DragLawChoice::Linear, _) => {
                DragLaw::Linear
            }
            (DragLawChoice::Empirical, _) => DragLaw::Empirical,
            (DragLawChoice::None, _) => DragLaw::None,
        }
    }

    pub(super) fn validate_drag(&self) -> Result<(), ScenarioError> {
        let d = &self.drag;
        positive("drag.gamma", d.gamma)?;
        positive("drag.cd_rho", d.cd_rho)?;
        positive("drag.interval", d.interval)?;
        if let Some(r) = d.density_ratio {
            positive("drag.density_ratio", r)?;
        }
        if let Some(nu) = d.viscosity {
            positive("drag.viscosity", nu)?;
        }
        if let Some(name) = &d.cd_model {
            if CdModelChoice::from_name(name).is_none() {
                let names: Vec<_> = CdModelChoice::ALL.iter().map(|m| m.name()).collect();
                return Err(err(
                    "drag.cd_model",
                    format!("{name:?}"),
                    format!("one of {}", names.join(", ")),
                ));
            }
        }
        let law = self.drag_law();
        if law != DragLaw::Empirical {
            let given = [
                ("drag.density_ratio", d.density_ratio.map(|v| v.to_string())),
                ("drag.viscosity", d.viscosity.map(|v| v.to_string())),
                (
                    "drag.cd_model",
                    d.cd_model.as_ref().map(|n| format!("{n:?}")),
                ),
            ];
            if let Some((field, Some(value))) = given.into_iter().find(|(_, v)| v.is_some()) {
                return Err(err(
                    field,
                    value,
                    format!(
                        "unset unless drag.law = \"empirical\" (the law in force is {})",
                        format!("{law:?}").to_lowercase()
                    ),
                ));
            }
        }
        Ok(())
    }
}
