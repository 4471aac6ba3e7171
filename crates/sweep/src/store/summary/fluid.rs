//! The fluid under feedback per ensemble (`ensemble/<e>/fluid_*`): its table, written only
//! where the jobs measured it, so a summary of feedback-off jobs holds what it held before
//! the part existed, and read back empty where it is absent.

use super::optional::{opt_f64, opt_f64s, opt_matrix};
use crate::store::schema::summary as s;
use crate::store::{put_f64, put_f64_matrix, put_f64s};
use hdf5::Group;

/// The fluid under feedback of one ensemble, per u* over the seeds (mean and standard
/// error as for τ_g: the seeds' scatter over √n, one seed its batch-means error). Empty
/// (`y` empty) where no job measured it.
#[derive(Debug, Clone, PartialEq)]
pub struct FluidTable {
    /// Heights (l0): the jobs' `fluid/y`.
    pub y: Vec<f64>,
    /// Mean u_f, u* × heights (l0/t0).
    pub u: Vec<f64>,
    /// Its standard error.
    pub u_sem: Vec<f64>,
    /// The fixed profile, u* × heights.
    pub u_fixed: Vec<f64>,
    /// The driving stress τ(y), u* × heights.
    pub tau: Vec<f64>,
    /// Mean τ_f, u* × heights.
    pub tau_f: Vec<f64>,
    /// Its standard error.
    pub tau_f_sem: Vec<f64>,
    /// Mean bed surface y_s per u* (l0).
    pub surface_height: Vec<f64>,
    /// Its standard error.
    pub surface_height_sem: Vec<f64>,
    /// Mean u_f(y_s) per u*.
    pub surface_u: Vec<f64>,
    /// Its standard error.
    pub surface_u_sem: Vec<f64>,
    /// Mean speed of the fixed profile at the same heights per u*.
    pub surface_u_fixed: Vec<f64>,
    /// Mean share of τ the grains carry at the surface per u*.
    pub grain_share: Vec<f64>,
    /// Its standard error.
    pub grain_share_sem: Vec<f64>,
    /// ρ_f/ρ_p (NaN: not measured, or the jobs differ).
    pub density_ratio: f64,
    /// The quadratic law's C_D (NaN under the other laws).
    pub drag_coefficient: f64,
    /// T_f (t0).
    pub response_time: f64,
    /// Δy (l0).
    pub resolution: f64,
}

impl Default for FluidTable {
    fn default() -> Self {
        FluidTable {
            y: Vec::new(),
            u: Vec::new(),
            u_sem: Vec::new(),
            u_fixed: Vec::new(),
            tau: Vec::new(),
            tau_f: Vec::new(),
            tau_f_sem: Vec::new(),
            surface_height: Vec::new(),
            surface_height_sem: Vec::new(),
            surface_u: Vec::new(),
            surface_u_sem: Vec::new(),
            surface_u_fixed: Vec::new(),
            grain_share: Vec::new(),
            grain_share_sem: Vec::new(),
            density_ratio: f64::NAN,
            drag_coefficient: f64::NAN,
            response_time: f64::NAN,
            resolution: f64::NAN,
        }
    }
}

impl FluidTable {
    /// Whether the jobs measured the fluid under feedback.
    pub fn measured(&self) -> bool {
        !self.y.is_empty()
    }

    /// The row of u* index `i` of a u* × heights matrix.
    pub fn row<'a>(&self, m: &'a [f64], i: usize) -> &'a [f64] {
        let n = self.y.len();
        &m[i * n..(i + 1) * n]
    }
}

/// Writes `t` into the ensemble group `g` (`rows` u*), where measured.
pub(super) fn write_fluid(g: &Group, t: &FluidTable, rows: usize) -> hdf5::Result<()> {
    if !t.measured() {
        return Ok(());
    }
    let n = t.y.len();
    put_f64s(g, &s::ENS_FLUID_Y, &t.y)?;
    for (o, m) in [
        (&s::ENS_FLUID_U, &t.u),
        (&s::ENS_FLUID_U_SEM, &t.u_sem),
        (&s::ENS_FLUID_U_FIXED, &t.u_fixed),
        (&s::ENS_FLUID_TAU, &t.tau),
        (&s::ENS_FLUID_TAU_F, &t.tau_f),
        (&s::ENS_FLUID_TAU_F_SEM, &t.tau_f_sem),
    ] {
        put_f64_matrix(g, o, rows, n, m)?;
    }
    for (o, v) in [
        (&s::ENS_FLUID_SURFACE_HEIGHT, &t.surface_height),
        (&s::ENS_FLUID_SURFACE_HEIGHT_SEM, &t.surface_height_sem),
        (&s::ENS_FLUID_SURFACE_U, &t.surface_u),
        (&s::ENS_FLUID_SURFACE_U_SEM, &t.surface_u_sem),
        (&s::ENS_FLUID_SURFACE_U_FIXED, &t.surface_u_fixed),
        (&s::ENS_FLUID_GRAIN_SHARE, &t.grain_share),
        (&s::ENS_FLUID_GRAIN_SHARE_SEM, &t.grain_share_sem),
    ] {
        put_f64s(g, o, v)?;
    }
    put_f64(g, &s::ENS_FLUID_DENSITY_RATIO, t.density_ratio)?;
    put_f64(g, &s::ENS_FLUID_DRAG_COEFFICIENT, t.drag_coefficient)?;
    put_f64(g, &s::ENS_FLUID_RESPONSE_TIME, t.response_time)?;
    put_f64(g, &s::ENS_FLUID_RESOLUTION, t.resolution)
}

/// The table of the ensemble group `g`: empty where it holds none.
pub(super) fn read_fluid(g: &Group) -> hdf5::Result<FluidTable> {
    Ok(FluidTable {
        y: opt_f64s(g, &s::ENS_FLUID_Y)?,
        u: opt_matrix(g, &s::ENS_FLUID_U)?,
        u_sem: opt_matrix(g, &s::ENS_FLUID_U_SEM)?,
        u_fixed: opt_matrix(g, &s::ENS_FLUID_U_FIXED)?,
        tau: opt_matrix(g, &s::ENS_FLUID_TAU)?,
        tau_f: opt_matrix(g, &s::ENS_FLUID_TAU_F)?,
        tau_f_sem: opt_matrix(g, &s::ENS_FLUID_TAU_F_SEM)?,
        surface_height: opt_f64s(g, &s::ENS_FLUID_SURFACE_HEIGHT)?,
        surface_height_sem: opt_f64s(g, &s::ENS_FLUID_SURFACE_HEIGHT_SEM)?,
        surface_u: opt_f64s(g, &s::ENS_FLUID_SURFACE_U)?,
        surface_u_sem: opt_f64s(g, &s::ENS_FLUID_SURFACE_U_SEM)?,
        surface_u_fixed: opt_f64s(g, &s::ENS_FLUID_SURFACE_U_FIXED)?,
        grain_share: opt_f64s(g, &s::ENS_FLUID_GRAIN_SHARE)?,
        grain_share_sem: opt_f64s(g, &s::ENS_FLUID_GRAIN_SHARE_SEM)?,
        density_ratio: opt_f64(g, &s::ENS_FLUID_DENSITY_RATIO)?,
        drag_coefficient: opt_f64(g, &s::ENS_FLUID_DRAG_COEFFICIENT)?,
        response_time: opt_f64(g, &s::ENS_FLUID_RESPONSE_TIME)?,
        resolution: opt_f64(g, &s::ENS_FLUID_RESOLUTION)?,
    })
}
