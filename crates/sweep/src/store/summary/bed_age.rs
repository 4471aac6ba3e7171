//! The aging bed's part of a summary (groups `bed_age` and `bed_age_fits`; absent where
//! the definition has no `bed_age`): its rows and their objects' writing and reading. The
//! windows and fits are computed in [`crate::analyze::bed_age`].

use crate::decay::MAX_PARAMS;
use crate::store::schema::bed_age as s;
use crate::store::{
    get_f64, get_f64_matrix, get_f64s, get_strs, get_u64s, put_f64, put_f64_matrix, put_f64s,
    put_strs, put_u64s, schema_group,
};
use hdf5::File;

/// The windows of bed age and the decay forms fitted to them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BedAgeTables {
    /// The window mean of q above which a seed moves (l0²/t0).
    pub moving_q: f64,
    /// One row per ensemble, u* and window, in that order.
    pub windows: Vec<BedAgeWindow>,
    /// One row per ensemble, u* and form, in that order.
    pub fits: Vec<BedAgeFit>,
}

/// One window of one u*: statistics over the fresh seeds of each seed's window mean.
#[derive(Debug, Clone, PartialEq)]
pub struct BedAgeWindow {
    /// Ensemble label.
    pub ensemble: String,
    /// The u*.
    pub u_star: f64,
    /// Lower edge (t0, excluded).
    pub age_lo: f64,
    /// Upper edge (t0, included).
    pub age_hi: f64,
    /// Mean over the seeds of their mean sample time in the window (t0).
    pub age_mean: f64,
    /// Seeds with samples in the window.
    pub n_seeds: u64,
    /// Seeds whose window mean of q exceeds [`BedAgeTables::moving_q`].
    pub n_moving: u64,
    /// Mean of q (l0²/t0).
    pub q_mean: f64,
    /// Its standard error over the seeds.
    pub q_sem: f64,
    /// Mean segregation index (NaN: not measured).
    pub segregation_mean: f64,
    /// Its standard error.
    pub segregation_sem: f64,
    /// Mean packing fraction φ (NaN: no bed surface or final bed).
    pub phi_mean: f64,
    /// Its standard error.
    pub phi_sem: f64,
}

/// One decay form fitted to one u*'s window means.
#[derive(Debug, Clone, PartialEq)]
pub struct BedAgeFit {
    /// Ensemble label.
    pub ensemble: String,
    /// The u*.
    pub u_star: f64,
    /// The form's name ([`crate::decay::DecayForm::name`]).
    pub form: String,
    /// Fitted parameters in the form's order (empty: not fitted).
    pub values: Vec<f64>,
    /// Their standard errors (NaN: the data do not determine them).
    pub stderr: Vec<f64>,
    /// χ² (NaN: not fitted).
    pub chi2: f64,
    /// Degrees of freedom.
    pub dof: u64,
    /// Windows used.
    pub n_points: u64,
    /// The fitted form of lowest χ²/dof at its u*.
    pub preferred: bool,
    /// Why it was not fitted, or what limits the fit (empty: nothing).
    pub note: String,
}

impl BedAgeFit {
    /// Whether the form was fitted.
    pub fn fitted(&self) -> bool {
        !self.values.is_empty()
    }
}

pub(super) fn write_bed_age(file: &File, t: &BedAgeTables) -> hdf5::Result<()> {
    let g = schema_group(file, &s::BED_AGE)?;
    let w = &t.windows;
    let f64s = |f: fn(&BedAgeWindow) -> f64| w.iter().map(f).collect::<Vec<_>>();
    let u64s = |f: fn(&BedAgeWindow) -> u64| w.iter().map(f).collect::<Vec<_>>();
    put_f64(&g, &s::MOVING_Q, t.moving_q)?;
    let labels: Vec<String> = w.iter().map(|r| r.ensemble.clone()).collect();
    put_strs(&g, &s::WINDOW_ENSEMBLE, &labels)?;
    put_f64s(&g, &s::WINDOW_U_STAR, &f64s(|r| r.u_star))?;
    put_f64s(&g, &s::WINDOW_AGE_LO, &f64s(|r| r.age_lo))?;
    put_f64s(&g, &s::WINDOW_AGE_HI, &f64s(|r| r.age_hi))?;
    put_f64s(&g, &s::WINDOW_AGE_MEAN, &f64s(|r| r.age_mean))?;
    put_u64s(&g, &s::WINDOW_N_SEEDS, &u64s(|r| r.n_seeds))?;
    put_u64s(&g, &s::WINDOW_N_MOVING, &u64s(|r| r.n_moving))?;
    put_f64s(&g, &s::WINDOW_Q_MEAN, &f64s(|r| r.q_mean))?;
    put_f64s(&g, &s::WINDOW_Q_SEM, &f64s(|r| r.q_sem))?;
    put_f64s(
        &g,
        &s::WINDOW_SEGREGATION_MEAN,
        &f64s(|r| r.segregation_mean),
    )?;
    put_f64s(&g, &s::WINDOW_SEGREGATION_SEM, &f64s(|r| r.segregation_sem))?;
    put_f64s(&g, &s::WINDOW_PHI_MEAN, &f64s(|r| r.phi_mean))?;
    put_f64s(&g, &s::WINDOW_PHI_SEM, &f64s(|r| r.phi_sem))?;
    write_fits(file, &t.fits)
}

fn write_fits(file: &File, fits: &[BedAgeFit]) -> hdf5::Result<()> {
    let g = schema_group(file, &s::BED_AGE_FITS)?;
    let strs =
        |f: fn(&BedAgeFit) -> &str| fits.iter().map(|r| f(r).to_string()).collect::<Vec<_>>();
    let u64s = |f: fn(&BedAgeFit) -> u64| fits.iter().map(f).collect::<Vec<_>>();
    let padded = |f: fn(&BedAgeFit) -> &[f64]| {
        fits.iter()
            .flat_map(|r| (0..MAX_PARAMS).map(move |k| f(r).get(k).copied().unwrap_or(f64::NAN)))
            .collect::<Vec<_>>()
    };
    put_strs(&g, &s::FIT_ENSEMBLE, &strs(|r| &r.ensemble))?;
    put_f64s(
        &g,
        &s::FIT_U_STAR,
        &fits.iter().map(|r| r.u_star).collect::<Vec<_>>(),
    )?;
    put_strs(&g, &s::FIT_FORM, &strs(|r| &r.form))?;
    let rows = fits.len();
    put_f64_matrix(&g, &s::FIT_VALUES, rows, MAX_PARAMS, &padded(|r| &r.values))?;
    put_f64_matrix(&g, &s::FIT_STDERR, rows, MAX_PARAMS, &padded(|r| &r.stderr))?;
    put_f64s(
        &g,
        &s::FIT_CHI2,
        &fits.iter().map(|r| r.chi2).collect::<Vec<_>>(),
    )?;
    put_u64s(&g, &s::FIT_DOF, &u64s(|r| r.dof))?;
    put_u64s(&g, &s::FIT_N_POINTS, &u64s(|r| r.n_points))?;
    put_u64s(&g, &s::FIT_PREFERRED, &u64s(|r| u64::from(r.preferred)))?;
    put_strs(&g, &s::FIT_NOTE, &strs(|r| &r.note))
}

/// The aging bed's tables; `None` where the summary has none.
pub(super) fn read_bed_age(file: &File) -> hdf5::Result<Option<BedAgeTables>> {
    let Ok(g) = file.group(s::BED_AGE.path) else {
        return Ok(None);
    };
    let labels = get_strs(&g, &s::WINDOW_ENSEMBLE)?;
    let col = |o| get_f64s(&g, o);
    let (u, lo, hi, age) = (
        col(&s::WINDOW_U_STAR)?,
        col(&s::WINDOW_AGE_LO)?,
        col(&s::WINDOW_AGE_HI)?,
        col(&s::WINDOW_AGE_MEAN)?,
    );
    let (n, moving) = (
        get_u64s(&g, &s::WINDOW_N_SEEDS)?,
        get_u64s(&g, &s::WINDOW_N_MOVING)?,
    );
    let (q, q_sem) = (col(&s::WINDOW_Q_MEAN)?, col(&s::WINDOW_Q_SEM)?);
    let (seg, seg_sem) = (
        col(&s::WINDOW_SEGREGATION_MEAN)?,
        col(&s::WINDOW_SEGREGATION_SEM)?,
    );
    let (phi, phi_sem) = (col(&s::WINDOW_PHI_MEAN)?, col(&s::WINDOW_PHI_SEM)?);
    let windows = (0..labels.len())
        .map(|i| BedAgeWindow {
            ensemble: labels[i].clone(),
            u_star: u[i],
            age_lo: lo[i],
            age_hi: hi[i],
            age_mean: age[i],
            n_seeds: n[i],
            n_moving: moving[i],
            q_mean: q[i],
            q_sem: q_sem[i],
            segregation_mean: seg[i],
            segregation_sem: seg_sem[i],
            phi_mean: phi[i],
            phi_sem: phi_sem[i],
        })
        .collect();
    Ok(Some(BedAgeTables {
        moving_q: get_f64(&g, &s::MOVING_Q)?,
        windows,
        fits: read_fits(file)?,
    }))
}

fn read_fits(file: &File) -> hdf5::Result<Vec<BedAgeFit>> {
    let g = file.group(s::BED_AGE_FITS.path)?;
    let labels = get_strs(&g, &s::FIT_ENSEMBLE)?;
    let u = get_f64s(&g, &s::FIT_U_STAR)?;
    let forms = get_strs(&g, &s::FIT_FORM)?;
    let (values, cols) = get_f64_matrix(&g, &s::FIT_VALUES)?;
    let (stderr, _) = get_f64_matrix(&g, &s::FIT_STDERR)?;
    let chi2 = get_f64s(&g, &s::FIT_CHI2)?;
    let dof = get_u64s(&g, &s::FIT_DOF)?;
    let n_points = get_u64s(&g, &s::FIT_N_POINTS)?;
    let preferred = get_u64s(&g, &s::FIT_PREFERRED)?;
    let notes = get_strs(&g, &s::FIT_NOTE)?;
    Ok((0..labels.len())
        .map(|i| {
            let row = |v: &[f64]| v[i * cols..(i + 1) * cols].to_vec();
            // A fitted form's values are all finite; padding and a form not fitted are NaN.
            let v: Vec<f64> = row(&values)
                .into_iter()
                .take_while(|x| !x.is_nan())
                .collect();
            let mut e = row(&stderr);
            e.truncate(v.len());
            BedAgeFit {
                ensemble: labels[i].clone(),
                u_star: u[i],
                form: forms[i].clone(),
                values: v,
                stderr: e,
                chi2: chi2[i],
                dof: dof[i],
                n_points: n_points[i],
                preferred: preferred[i] != 0,
                note: notes[i].clone(),
            }
        })
        .collect())
}
