//! The fixed profile's stress budget in a summary (`ensemble/<e>/stress_budget_*`): its
//! table and its objects' writing and reading. The budget itself is
//! [`crate::analyze::stress_budget`].

use super::optional::{opt_f64, opt_f64s};
use crate::store::schema::summary as s;
use crate::store::{put_f64, put_f64s};
use hdf5::Group;

/// One ensemble's stress budget per u*.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StressBudgetPoints {
    /// ρ_f/ρ_p of the ensemble's scenario, the ratio `share` is at.
    pub density_ratio: f64,
    /// τ_g(y_s), the grain-borne stress at the ensemble's mean steady bed surface
    /// (l0/t0², unit mass).
    pub tau_g_bed: Vec<f64>,
    /// Its standard error over the seeds.
    pub tau_g_bed_sem: Vec<f64>,
    /// r_c = τ_g(y_s) / (ρ_p τ̂(y_s)): the least ρ_f/ρ_p at which the fluid has the stress
    /// the fixed profile hands the grains above the bed.
    pub ratio_needed: Vec<f64>,
    /// τ_g(y_s) / τ(y_s) at `density_ratio`.
    pub share: Vec<f64>,
    /// The highest height where τ_g reaches τ at `density_ratio` (l0; NaN: nowhere).
    pub y_spent: Vec<f64>,
}

/// One ensemble's stress-budget objects.
pub(super) fn write_stress_budget(g: &Group, p: &StressBudgetPoints) -> hdf5::Result<()> {
    put_f64(g, &s::ENS_STRESS_BUDGET_DENSITY_RATIO, p.density_ratio)?;
    put_f64s(g, &s::ENS_STRESS_BUDGET_TAU_G, &p.tau_g_bed)?;
    put_f64s(g, &s::ENS_STRESS_BUDGET_TAU_G_SEM, &p.tau_g_bed_sem)?;
    put_f64s(g, &s::ENS_STRESS_BUDGET_RATIO_NEEDED, &p.ratio_needed)?;
    put_f64s(g, &s::ENS_STRESS_BUDGET_SHARE, &p.share)?;
    put_f64s(g, &s::ENS_STRESS_BUDGET_Y_SPENT, &p.y_spent)
}

/// One ensemble's stress budget; `None` where the summary has none for it.
pub(super) fn read_stress_budget(g: &Group) -> hdf5::Result<Option<StressBudgetPoints>> {
    let ratio = opt_f64(g, &s::ENS_STRESS_BUDGET_DENSITY_RATIO)?;
    if ratio.is_nan() {
        return Ok(None);
    }
    Ok(Some(StressBudgetPoints {
        density_ratio: ratio,
        tau_g_bed: opt_f64s(g, &s::ENS_STRESS_BUDGET_TAU_G)?,
        tau_g_bed_sem: opt_f64s(g, &s::ENS_STRESS_BUDGET_TAU_G_SEM)?,
        ratio_needed: opt_f64s(g, &s::ENS_STRESS_BUDGET_RATIO_NEEDED)?,
        share: opt_f64s(g, &s::ENS_STRESS_BUDGET_SHARE)?,
        y_spent: opt_f64s(g, &s::ENS_STRESS_BUDGET_Y_SPENT)?,
    }))
}
