//! Objects of `summary.h5` for the aging bed (the definition's `bed_age` windows,
//! `analyze/bed_age/`): group `bed_age`, one row per ensemble, u* and window of bed age,
//! and group `bed_age_fits`, one row per ensemble, u* and decay form. Both optional:
//! absent where the definition has no `bed_age`, and in summaries aggregated before it.

use super::{opt, GroupSchema, Kind::*, Object};

/// Ensemble label of each window row.
pub const WINDOW_ENSEMBLE: Object = opt("ensemble", Strs);
/// Its u*.
pub const WINDOW_U_STAR: Object = opt("u_star", F64s);
/// The window's lower edge of bed age (t0, excluded).
pub const WINDOW_AGE_LO: Object = opt("age_lo", F64s);
/// Its upper edge (t0, included).
pub const WINDOW_AGE_HI: Object = opt("age_hi", F64s);
/// Mean over the seeds of each seed's mean sample time in the window (t0): where the fits
/// place the window.
pub const WINDOW_AGE_MEAN: Object = opt("age_mean", F64s);
/// Seeds with samples in the window.
pub const WINDOW_N_SEEDS: Object = opt("n_seeds", U64s);
/// Seeds whose window mean of q exceeds `moving_q`.
pub const WINDOW_N_MOVING: Object = opt("n_moving", U64s);
/// Mean over the seeds of each seed's window mean of `flux/q`.
pub const WINDOW_Q_MEAN: Object = opt("q_mean", F64s);
/// Its standard error over the seeds.
pub const WINDOW_Q_SEM: Object = opt("q_sem", F64s);
/// Mean over the seeds of each seed's window mean of `segregation/index`.
pub const WINDOW_SEGREGATION_MEAN: Object = opt("segregation_mean", F64s);
/// Its standard error over the seeds.
pub const WINDOW_SEGREGATION_SEM: Object = opt("segregation_sem", F64s);
/// Mean over the seeds of each seed's window mean of the packing fraction φ.
pub const WINDOW_PHI_MEAN: Object = opt("phi_mean", F64s);
/// Its standard error over the seeds.
pub const WINDOW_PHI_SEM: Object = opt("phi_sem", F64s);
/// The window mean of q above which a seed moves (l0²/t0).
pub const MOVING_Q: Object = opt("moving_q", F64);
/// `bed_age`: q, segregation and packing per window of bed age, over the fresh seeds.
pub const BED_AGE: GroupSchema = GroupSchema {
    path: "bed_age",
    datasets: &[
        WINDOW_ENSEMBLE,
        WINDOW_U_STAR,
        WINDOW_AGE_LO,
        WINDOW_AGE_HI,
        WINDOW_AGE_MEAN,
        WINDOW_N_SEEDS,
        WINDOW_N_MOVING,
        WINDOW_Q_MEAN,
        WINDOW_Q_SEM,
        WINDOW_SEGREGATION_MEAN,
        WINDOW_SEGREGATION_SEM,
        WINDOW_PHI_MEAN,
        WINDOW_PHI_SEM,
    ],
    attrs: &[MOVING_Q],
};

/// Ensemble label of each fit row.
pub const FIT_ENSEMBLE: Object = opt("ensemble", Strs);
/// Its u*.
pub const FIT_U_STAR: Object = opt("u_star", F64s);
/// The decay form (`exponential`, `power`, `logarithmic`).
pub const FIT_FORM: Object = opt("form", Strs);
/// Fitted parameters in the form's order, rows × 3, NaN-padded (all NaN: not fitted).
pub const FIT_VALUES: Object = opt("values", F64Matrix);
/// Their standard errors, rows × 3.
pub const FIT_STDERR: Object = opt("stderr", F64Matrix);
/// χ² of the fit (weights 1/q_sem²; NaN: not fitted).
pub const FIT_CHI2: Object = opt("chi2", F64s);
/// Degrees of freedom: windows used minus parameters.
pub const FIT_DOF: Object = opt("dof", U64s);
/// Windows used.
pub const FIT_N_POINTS: Object = opt("n_points", U64s);
/// 1 on the fitted form of lowest χ²/dof of its u*, else 0.
pub const FIT_PREFERRED: Object = opt("preferred", U64s);
/// Why the form was not fitted, or what limits the fit (empty: nothing).
pub const FIT_NOTE: Object = opt("note", Strs);
/// `bed_age_fits`: the decay forms fitted to each u*'s window means of q.
pub const BED_AGE_FITS: GroupSchema = GroupSchema {
    path: "bed_age_fits",
    datasets: &[
        FIT_ENSEMBLE,
        FIT_U_STAR,
        FIT_FORM,
        FIT_VALUES,
        FIT_STDERR,
        FIT_CHI2,
        FIT_DOF,
        FIT_N_POINTS,
        FIT_PREFERRED,
        FIT_NOTE,
    ],
    attrs: &[],
};
