//! Reading summary.h5 back whole, after validating it against the schema; an object added
//! after a summary was written reads as empty or NaN (the `opt_*` helpers).

use super::bed_age::read_bed_age;
use super::bursts::read_bursts;
use super::fluid::read_fluid;
use super::headline::read_headline;
use super::optional::{opt_f64, opt_f64s, opt_matrix};
use super::stationarity::read_stationarity;
use super::stress_budget::read_stress_budget;
use super::thresholds::read_thresholds;
use super::{
    group_name, EnsembleTable, FitRecord, FluxSeriesTable, RegimesTable, SplitTable,
    StressBudgetPoints, Summary, SummaryJobs,
};
use crate::store::schema::{self, summary as s};
use crate::store::{
    get_attr_f64s, get_attr_strs, get_f64, get_f64_matrix, get_f64s, get_str, get_strs, get_u64,
    get_u64s, h5, open_verified, validate_layout, StoreError,
};
use hdf5::{File, Group};
use sediment_core::SplitCriterion;
use std::path::Path;

/// Reads summary.h5 back whole, after checking it against [`schema::SUMMARY_FILE`]
/// (a file of an older layout is refused with the object it lacks).
pub fn read_summary(path: &Path) -> Result<Summary, StoreError> {
    let file = open_verified(path)?;
    validate_layout(&file, schema::SUMMARY_FILE).map_err(|reason| StoreError::Invalid {
        path: path.to_path_buf(),
        reason,
    })?;
    read_contents(&file).map_err(h5(path))
}

fn read_contents(file: &File) -> hdf5::Result<Summary> {
    let g = file.group(s::JOBS.path)?;
    let jobs = SummaryJobs {
        job_id: get_strs(&g, &s::JOB_ID)?,
        profile: get_strs(&g, &s::PROFILE)?,
        ensemble: get_strs(&g, &s::ENSEMBLE)?,
        u_star: get_f64s(&g, &s::U_STAR)?,
        seed: get_u64s(&g, &s::SEED)?,
        seed_index: get_u64s(&g, &s::SEED_INDEX)?,
        q_sat: get_f64s(&g, &s::Q_SAT)?,
        q_sat_stderr: get_f64s(&g, &s::Q_SAT_STDERR)?,
        transient_length: get_f64s(&g, &s::TRANSIENT_LENGTH)?,
        t_stop: get_f64s(&g, &s::T_STOP)?,
        stop_reason: get_strs(&g, &s::STOP_REASON)?,
        wall_seconds: get_f64s(&g, &s::WALL_SECONDS)?,
        engine_version: get_strs(&g, &s::ENGINE_VERSION)?,
        git_commit: get_strs(&g, &s::GIT_COMMIT)?,
    };
    // Ensembles in the order of the jobs' labels (as aggregation wrote them), so that a
    // summary read back equals the one written.
    let ens = file.group(s::ENSEMBLES_PARENT)?;
    let mut labels: Vec<String> = jobs.ensemble.clone();
    labels.sort();
    labels.dedup();
    let mut ensembles = Vec::new();
    let mut groups = Vec::new();
    for label in &labels {
        let g = ens.group(&group_name(label))?;
        ensembles.push(read_ensemble(&g, label)?);
        groups.push(g);
    }
    let fits_g = file.group(s::FITS_PARENT)?;
    let mut fits = Vec::new();
    for label in &labels {
        let Ok(parent) = fits_g.group(&group_name(label)) else {
            continue;
        };
        for law in parent.member_names()? {
            fits.push(read_fit(&parent.group(&law)?, label, &law)?);
        }
    }
    Ok(Summary {
        sweep_name: get_str(file, &s::SWEEP_NAME)?,
        fingerprint: get_str(file, &s::FINGERPRINT)?,
        jobs_total: get_u64(file, &s::JOBS_TOTAL)?,
        jobs,
        ensembles,
        fits,
        headline: read_headline(file)?,
        bursts: read_bursts(file, &groups)?,
        thresholds: read_thresholds(file)?,
        stationarity: read_stationarity(file, &groups)?,
        bed_age: read_bed_age(file)?,
        stress_budget: read_budgets(&groups)?,
    })
}

fn read_ensemble(g: &Group, label: &str) -> hdf5::Result<EnsembleTable> {
    let (pdf, _) = get_f64_matrix(g, &s::ENS_PDF)?;
    let (t, cols) = get_f64_matrix(g, &s::ENS_FLUX_T)?;
    Ok(EnsembleTable {
        label: label.to_string(),
        u_star: get_f64s(g, &s::ENS_U_STAR)?,
        q_mean: get_f64s(g, &s::ENS_Q_MEAN)?,
        q_sem: get_f64s(g, &s::ENS_Q_SEM)?,
        n_seeds: get_u64s(g, &s::ENS_N_SEEDS)?,
        transient_mean: get_f64s(g, &s::ENS_TRANSIENT_MEAN)?,
        t_stop_mean: get_f64s(g, &s::ENS_T_STOP_MEAN)?,
        n_converged: get_u64s(g, &s::ENS_N_CONVERGED)?,
        n_runs: get_u64s(g, &s::ENS_N_RUNS)?,
        pdf_edges: get_f64s(g, &s::ENS_PDF_EDGES)?,
        pdf,
        pdf_outside: get_f64s(g, &s::ENS_PDF_OUTSIDE)?,
        flux: FluxSeriesTable {
            cols,
            first_seed: get_u64s(g, &s::ENS_FLUX_FIRST_SEED)?,
            t,
            q_first: get_f64_matrix(g, &s::ENS_FLUX_Q_FIRST)?.0,
            n_first: get_u64s(g, &s::ENS_FLUX_N_FIRST)?,
            q_mean: get_f64_matrix(g, &s::ENS_FLUX_Q_MEAN)?.0,
            n_mean: get_u64s(g, &s::ENS_FLUX_N_MEAN)?,
        },
        regimes: RegimesTable {
            splits: read_splits(g)?,
            lead_criterion: match g.attr(s::ENS_REGIME_CRITERION.name) {
                Ok(_) => get_str(g, &s::ENS_REGIME_CRITERION)?,
                Err(_) => String::new(),
            },
            density_y_edges: opt_f64s(g, &s::ENS_DENSITY_Y_EDGES)?,
            hop_density: [
                opt_matrix(g, &s::ENS_HOP_DENSITY_REST)?,
                opt_matrix(g, &s::ENS_HOP_DENSITY_CREEP)?,
                opt_matrix(g, &s::ENS_HOP_DENSITY_SALTATION)?,
            ],
            pdf_height_edges: opt_f64s(g, &s::ENS_PDF_HEIGHT_EDGES)?,
            pdf_by_height: opt_matrix(g, &s::ENS_PDF_BY_HEIGHT)?,
            grain_stress_y_edges: opt_f64s(g, &s::ENS_GRAIN_STRESS_Y_EDGES)?,
            grain_stress_tau: opt_matrix(g, &s::ENS_GRAIN_STRESS_TAU)?,
            grain_stress_tau_sem: opt_matrix(g, &s::ENS_GRAIN_STRESS_TAU_SEM)?,
            segregation_mean: get_f64s(g, &s::ENS_SEGREGATION_MEAN)?,
            segregation_sem: get_f64s(g, &s::ENS_SEGREGATION_SEM)?,
            top_hits_mean: get_f64s(g, &s::ENS_TOP_HITS_MEAN)?,
            bed_surface_mean: opt_f64s(g, &s::ENS_BED_SURFACE_MEAN)?,
            bed_surface_sem: opt_f64s(g, &s::ENS_BED_SURFACE_SEM)?,
        },
        fluid: read_fluid(g)?,
    })
}

fn read_fit(g: &Group, ensemble: &str, law: &str) -> hdf5::Result<FitRecord> {
    Ok(FitRecord {
        ensemble: ensemble.to_string(),
        law: law.to_string(),
        formula: get_str(g, &s::FIT_FORMULA)?,
        params: get_attr_strs(g, &s::FIT_PARAMS)?,
        values: get_attr_f64s(g, &s::FIT_VALUES)?,
        stderr: get_attr_f64s(g, &s::FIT_STDERR)?,
        chi2_red: get_f64(g, &s::FIT_CHI2_RED)?,
        dof: get_u64(g, &s::FIT_DOF)?,
        n_points: get_u64(g, &s::FIT_N_POINTS)?,
        u_star_min: get_f64(g, &s::FIT_U_STAR_MIN)?,
        u_star_max: get_f64(g, &s::FIT_U_STAR_MAX)?,
        requested_u_star_min: get_f64(g, &s::FIT_REQUESTED_U_STAR_MIN)?,
        requested_u_star_max: get_f64(g, &s::FIT_REQUESTED_U_STAR_MAX)?,
        flag: match g.attr(s::FIT_FLAG.name) {
            Ok(_) => Some(get_str(g, &s::FIT_FLAG)?),
            Err(_) => None,
        },
    })
}

/// One split of an ensemble group; the default (empty, NaN) where it is optional and the
/// summary predates it.
fn read_split(g: &Group, n: &s::SplitNames) -> hdf5::Result<SplitTable> {
    if !n.q_creep_mean.required && g.dataset(n.q_creep_mean.name).is_err() {
        return Ok(SplitTable::default());
    }
    Ok(SplitTable {
        q_creep_mean: get_f64s(g, &n.q_creep_mean)?,
        q_creep_sem: get_f64s(g, &n.q_creep_sem)?,
        q_saltation_mean: get_f64s(g, &n.q_saltation_mean)?,
        q_saltation_sem: get_f64s(g, &n.q_saltation_sem)?,
        saltation_fraction: get_f64s(g, &n.saltation_fraction)?,
        saltation_onset_u_star: get_f64(g, &n.onset)?,
        saltation_onset_u_star_err: get_f64(g, &n.onset_err)?,
        all_saltating_u_star: get_f64(g, &n.all)?,
        all_saltating_u_star_err: get_f64(g, &n.all_err)?,
        share_mean: opt_f64s(g, &n.share_mean)?,
        share_sem: opt_f64s(g, &n.share_sem)?,
        onset_by_number_u_star: opt_f64(g, &n.onset_by_number)?,
        onset_by_number_u_star_err: opt_f64(g, &n.onset_by_number_err)?,
        all_by_number_u_star: opt_f64(g, &n.all_by_number)?,
        all_by_number_u_star_err: opt_f64(g, &n.all_by_number_err)?,
    })
}

/// Every split's table, in [`SplitCriterion::ALL`]'s order.
fn read_splits(g: &Group) -> hdf5::Result<[SplitTable; 3]> {
    let mut out: [SplitTable; 3] = Default::default();
    for (t, c) in out.iter_mut().zip(SplitCriterion::ALL) {
        *t = read_split(g, s::split_names(c))?;
    }
    Ok(out)
}

/// Every ensemble's stress budget; empty where the summary predates the budget (no
/// ensemble has one).
fn read_budgets(groups: &[Group]) -> hdf5::Result<Vec<Option<StressBudgetPoints>>> {
    let budgets = groups
        .iter()
        .map(read_stress_budget)
        .collect::<hdf5::Result<Vec<_>>>()?;
    if budgets.iter().all(Option::is_none) {
        return Ok(Vec::new());
    }
    Ok(budgets)
}
