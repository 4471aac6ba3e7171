//! Writing summary.h5: the root, the per-job columns, each ensemble, each fit, then the
//! optional parts through their own modules, in one atomic write.

use super::bed_age::write_bed_age;
use super::bursts::{write_burst_jobs, write_burst_points, write_burst_rule};
use super::fluid::write_fluid;
use super::headline::write_headline;
use super::stationarity::{write_stationarity, write_stationarity_points};
use super::stress_budget::write_stress_budget;
use super::thresholds::write_thresholds;
use super::{group_name, EnsembleTable, FitRecord, SplitTable, Summary};
use crate::atomic;
use crate::store::schema::summary as s;
use crate::store::{
    create_file, h5, new_group, put_attr_f64s, put_attr_strs, put_f64, put_f64_matrix, put_f64s,
    put_str, put_strs, put_u64, put_u64s, schema_group, StoreError,
};
use hdf5::{File, Group};
use sediment_core::SplitCriterion;
use std::path::Path;

/// Writes summary.h5 atomically.
pub fn write_summary(path: &Path, sm: &Summary) -> Result<(), StoreError> {
    atomic::write_with(path, |tmp| -> Result<(), StoreError> {
        let file = create_file(tmp).map_err(h5(path))?;
        write_contents(&file, sm).map_err(h5(path))?;
        crate::store::digest::stamp(&file).map_err(h5(path))?;
        file.close().map_err(h5(path))
    })
}

fn write_contents(file: &File, sm: &Summary) -> hdf5::Result<()> {
    put_str(file, &s::SWEEP_NAME, &sm.sweep_name)?;
    put_str(file, &s::FINGERPRINT, &sm.fingerprint)?;
    put_u64(file, &s::JOBS_TOTAL, sm.jobs_total)?;
    put_u64(file, &s::JOBS_DONE, sm.jobs.job_id.len() as u64)?;
    let j = &sm.jobs;
    let g = schema_group(file, &s::JOBS)?;
    put_strs(&g, &s::JOB_ID, &j.job_id)?;
    put_strs(&g, &s::PROFILE, &j.profile)?;
    put_strs(&g, &s::ENSEMBLE, &j.ensemble)?;
    put_f64s(&g, &s::U_STAR, &j.u_star)?;
    put_u64s(&g, &s::SEED, &j.seed)?;
    put_u64s(&g, &s::SEED_INDEX, &j.seed_index)?;
    put_f64s(&g, &s::Q_SAT, &j.q_sat)?;
    put_f64s(&g, &s::Q_SAT_STDERR, &j.q_sat_stderr)?;
    put_f64s(&g, &s::TRANSIENT_LENGTH, &j.transient_length)?;
    put_f64s(&g, &s::T_STOP, &j.t_stop)?;
    put_strs(&g, &s::STOP_REASON, &j.stop_reason)?;
    put_f64s(&g, &s::WALL_SECONDS, &j.wall_seconds)?;
    put_strs(&g, &s::ENGINE_VERSION, &j.engine_version)?;
    put_strs(&g, &s::GIT_COMMIT, &j.git_commit)?;
    let bursts = sm.bursts.as_ref();
    if let Some(b) = bursts {
        write_burst_rule(file, b)?;
        write_burst_jobs(&g, &b.jobs)?;
    }
    let stationarity = sm.stationarity.as_ref();
    if let Some(st) = stationarity {
        write_stationarity(file, &g, st)?;
    }
    let ens = new_group(file, s::ENSEMBLES_PARENT)?;
    for (i, e) in sm.ensembles.iter().enumerate() {
        let g = write_ensemble(&ens, e)?;
        if let Some(b) = bursts {
            write_burst_points(&g, &b.ensembles[i], b.waiting_edges.len().saturating_sub(1))?;
        }
        if let Some(st) = stationarity {
            write_stationarity_points(&g, &st.ensembles[i])?;
        }
        if let Some(Some(p)) = sm.stress_budget.get(i) {
            write_stress_budget(&g, p)?;
        }
    }
    let fits = new_group(file, s::FITS_PARENT)?;
    for f in &sm.fits {
        let parent = match fits.group(&group_name(&f.ensemble)) {
            Ok(g) => g,
            Err(_) => new_group(&fits, &group_name(&f.ensemble))?,
        };
        write_fit(&parent, f)?;
    }
    write_headline(file, &sm.headline)?;
    if let Some(b) = &sm.bed_age {
        write_bed_age(file, b)?;
    }
    write_thresholds(file, &sm.thresholds)
}
fn write_ensemble(parent: &Group, e: &EnsembleTable) -> hdf5::Result<Group> {
    let g = new_group(parent, &group_name(&e.label))?;
    let rows = e.u_star.len();
    put_f64s(&g, &s::ENS_U_STAR, &e.u_star)?;
    put_f64s(&g, &s::ENS_Q_MEAN, &e.q_mean)?;
    put_f64s(&g, &s::ENS_Q_SEM, &e.q_sem)?;
    put_u64s(&g, &s::ENS_N_SEEDS, &e.n_seeds)?;
    put_f64s(&g, &s::ENS_TRANSIENT_MEAN, &e.transient_mean)?;
    put_f64s(&g, &s::ENS_T_STOP_MEAN, &e.t_stop_mean)?;
    put_u64s(&g, &s::ENS_N_CONVERGED, &e.n_converged)?;
    put_u64s(&g, &s::ENS_N_RUNS, &e.n_runs)?;
    put_f64s(&g, &s::ENS_PDF_EDGES, &e.pdf_edges)?;
    let bins = e.pdf_edges.len().saturating_sub(1);
    put_f64_matrix(&g, &s::ENS_PDF, rows, bins, &e.pdf)?;
    put_f64s(&g, &s::ENS_PDF_OUTSIDE, &e.pdf_outside)?;
    let f = &e.flux;
    put_u64s(&g, &s::ENS_FLUX_FIRST_SEED, &f.first_seed)?;
    put_f64_matrix(&g, &s::ENS_FLUX_T, rows, f.cols, &f.t)?;
    put_f64_matrix(&g, &s::ENS_FLUX_Q_FIRST, rows, f.cols, &f.q_first)?;
    put_u64s(&g, &s::ENS_FLUX_N_FIRST, &f.n_first)?;
    put_f64_matrix(&g, &s::ENS_FLUX_Q_MEAN, rows, f.cols, &f.q_mean)?;
    put_u64s(&g, &s::ENS_FLUX_N_MEAN, &f.n_mean)?;
    let r = &e.regimes;
    put_f64s(&g, &s::ENS_SEGREGATION_MEAN, &r.segregation_mean)?;
    put_f64s(&g, &s::ENS_SEGREGATION_SEM, &r.segregation_sem)?;
    put_f64s(&g, &s::ENS_TOP_HITS_MEAN, &r.top_hits_mean)?;
    if !r.bed_surface_mean.is_empty() {
        put_f64s(&g, &s::ENS_BED_SURFACE_MEAN, &r.bed_surface_mean)?;
        put_f64s(&g, &s::ENS_BED_SURFACE_SEM, &r.bed_surface_sem)?;
    }
    for c in SplitCriterion::ALL {
        write_split(&g, r.split(c), s::split_names(c))?;
    }
    put_str(&g, &s::ENS_REGIME_CRITERION, &r.lead_criterion)?;
    let hb = r.density_y_edges.len().saturating_sub(1);
    put_f64s(&g, &s::ENS_DENSITY_Y_EDGES, &r.density_y_edges)?;
    let names = [
        &s::ENS_HOP_DENSITY_REST,
        &s::ENS_HOP_DENSITY_CREEP,
        &s::ENS_HOP_DENSITY_SALTATION,
    ];
    for (o, d) in names.into_iter().zip(&r.hop_density) {
        put_f64_matrix(&g, o, if hb > 0 { rows } else { 0 }, hb, d)?;
    }
    put_f64s(&g, &s::ENS_PDF_HEIGHT_EDGES, &r.pdf_height_edges)?;
    let hp = r.pdf_height_edges.len().saturating_sub(1);
    put_f64_matrix(&g, &s::ENS_PDF_BY_HEIGHT, rows * hp, bins, &r.pdf_by_height)?;
    let gb = r.grain_stress_y_edges.len().saturating_sub(1);
    let gr = if gb > 0 { rows } else { 0 };
    put_f64s(&g, &s::ENS_GRAIN_STRESS_Y_EDGES, &r.grain_stress_y_edges)?;
    put_f64_matrix(&g, &s::ENS_GRAIN_STRESS_TAU, gr, gb, &r.grain_stress_tau)?;
    put_f64_matrix(
        &g,
        &s::ENS_GRAIN_STRESS_TAU_SEM,
        gr,
        gb,
        &r.grain_stress_tau_sem,
    )?;
    write_fluid(&g, &e.fluid, rows)?;
    Ok(g)
}

fn write_split(g: &Group, t: &SplitTable, n: &s::SplitNames) -> hdf5::Result<()> {
    put_f64s(g, &n.q_creep_mean, &t.q_creep_mean)?;
    put_f64s(g, &n.q_creep_sem, &t.q_creep_sem)?;
    put_f64s(g, &n.q_saltation_mean, &t.q_saltation_mean)?;
    put_f64s(g, &n.q_saltation_sem, &t.q_saltation_sem)?;
    put_f64s(g, &n.saltation_fraction, &t.saltation_fraction)?;
    put_f64(g, &n.onset, t.saltation_onset_u_star)?;
    put_f64(g, &n.onset_err, t.saltation_onset_u_star_err)?;
    put_f64(g, &n.all, t.all_saltating_u_star)?;
    put_f64(g, &n.all_err, t.all_saltating_u_star_err)?;
    put_f64s(g, &n.share_mean, &t.share_mean)?;
    put_f64s(g, &n.share_sem, &t.share_sem)?;
    put_f64(g, &n.onset_by_number, t.onset_by_number_u_star)?;
    put_f64(g, &n.onset_by_number_err, t.onset_by_number_u_star_err)?;
    put_f64(g, &n.all_by_number, t.all_by_number_u_star)?;
    put_f64(g, &n.all_by_number_err, t.all_by_number_u_star_err)
}
fn write_fit(parent: &Group, f: &FitRecord) -> hdf5::Result<()> {
    let g = new_group(parent, &f.law)?;
    put_attr_strs(&g, &s::FIT_PARAMS, &f.params)?;
    put_attr_f64s(&g, &s::FIT_VALUES, &f.values)?;
    put_attr_f64s(&g, &s::FIT_STDERR, &f.stderr)?;
    put_f64(&g, &s::FIT_CHI2_RED, f.chi2_red)?;
    put_u64(&g, &s::FIT_DOF, f.dof)?;
    put_u64(&g, &s::FIT_N_POINTS, f.n_points)?;
    put_f64(&g, &s::FIT_U_STAR_MIN, f.u_star_min)?;
    put_f64(&g, &s::FIT_U_STAR_MAX, f.u_star_max)?;
    put_f64(&g, &s::FIT_REQUESTED_U_STAR_MIN, f.requested_u_star_min)?;
    put_f64(&g, &s::FIT_REQUESTED_U_STAR_MAX, f.requested_u_star_max)?;
    if let Some(flag) = &f.flag {
        put_str(&g, &s::FIT_FLAG, flag)?;
    }
    put_str(&g, &s::FIT_FORMULA, &f.formula)
}
