//! Writing a job file: every group of [`super::super::schema::JOB_FILE`] from a run's
//! output, atomically, stamped with its checksum. Owns which value goes into each object;
//! records with a schema group go through [`super::super::record_io`].

use super::JobMeta;
use crate::atomic;
use crate::store::record_io::write_record;
use crate::store::schema::job as s;
use crate::store::{
    create_file, h5, put_f64, put_f64_matrix, put_f64s, put_matrix, put_str, put_u64, put_u64s,
    schema_group, StoreError,
};
use hdf5::File;
use sediment_core::{
    BedGrain, BedState, MovieFrames, RegimeSeries, RunOutput, SegregationSeries, SplitCriterion,
};
use std::path::Path;

/// Writes a job file atomically at `path`, without a final bed state (as job files were
/// written before it existed: such a file cannot be continued). The runner writes
/// [`write_job_with_bed`].
pub fn write_job(path: &Path, meta: &JobMeta, out: &RunOutput) -> Result<(), StoreError> {
    write_file(path, meta, out, None)
}

/// Writes a job file atomically at `path`, with `bed`, the grains the run ended with
/// (group `final_state`), so that a run can be continued from it.
pub fn write_job_with_bed(
    path: &Path,
    meta: &JobMeta,
    out: &RunOutput,
    bed: &BedState,
) -> Result<(), StoreError> {
    write_file(path, meta, out, Some(bed))
}

fn write_file(
    path: &Path,
    meta: &JobMeta,
    out: &RunOutput,
    bed: Option<&BedState>,
) -> Result<(), StoreError> {
    atomic::write_with(path, |tmp| -> Result<(), StoreError> {
        let file = create_file(tmp).map_err(h5(path))?;
        write_contents(&file, meta, out).map_err(h5(path))?;
        if let Some(bed) = bed {
            write_final_state(&file, bed).map_err(h5(path))?;
        }
        crate::store::digest::stamp(&file).map_err(h5(path))?;
        file.close().map_err(h5(path))
    })
    .map_err(|e| match e {
        StoreError::Io { error, .. } => StoreError::Io {
            path: path.to_path_buf(),
            error,
        },
        other => other,
    })
}

fn write_contents(file: &File, meta: &JobMeta, out: &RunOutput) -> hdf5::Result<()> {
    write_meta(file, meta)?;
    // An observable switched off gives empty series: the layout is always complete.
    write_record(file, &s::FLUX, &out.flux.clone().unwrap_or_default())?;
    write_record(file, &s::ENERGY, &out.energy.clone().unwrap_or_default())?;
    write_pdf(file, out)?;
    write_record(
        file,
        &s::PROFILES,
        &out.profiles.clone().unwrap_or_default(),
    )?;
    write_regimes(file, out)?;
    let off = SegregationSeries::off();
    write_record(
        file,
        &s::SEGREGATION,
        out.segregation.as_ref().unwrap_or(&off),
    )?;
    write_grain_stress(file, out)?;
    write_fluid(file, out)?;
    write_steady(file, out)?;
    write_stationarity(file, out)?;
    write_stop(file, out)?;
    write_frames(file, out)
}

/// The run's movie frames (empty datasets when off).
fn write_frames(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    let f = out.frames.clone().unwrap_or_else(|| MovieFrames {
        width: f64::NAN,
        criterion: "off (observe.frames = null)".into(),
        ..MovieFrames::default()
    });
    put_frames(&schema_group(file, &s::FRAMES)?, &f)
}

/// The frames objects of `m` into `g`: a job file's `frames` group, or a clip of
/// `movies.h5` (the same objects, [`crate::store::movies`]).
pub(crate) fn put_frames(g: &hdf5::Group, m: &MovieFrames) -> hdf5::Result<()> {
    let (rows, cols) = (m.len(), m.grains());
    put_f64s(g, &s::FRAMES_T, &m.t)?;
    put_u64s(g, &s::FRAMES_SAMPLE, &m.sample)?;
    put_f64s(g, &s::FRAMES_RADIUS, &m.radius)?;
    put_matrix(g, &s::FRAMES_X, rows, cols, &m.x)?;
    put_matrix(g, &s::FRAMES_Y, rows, cols, &m.y)?;
    put_matrix(g, &s::FRAMES_U, rows, cols, &m.u)?;
    put_matrix(g, &s::FRAMES_CLASS, rows, cols, &m.class)?;
    put_f64s(g, &s::FRAMES_BED_SURFACE, &m.bed_surface)?;
    put_f64(g, &s::FRAMES_WIDTH, m.width)?;
    put_str(g, &s::FRAMES_CRITERION, &m.criterion)
}

/// The bed the run ended with, one array per quantity indexed by grain id.
fn write_final_state(file: &File, bed: &BedState) -> hdf5::Result<()> {
    let g = schema_group(file, &s::FINAL_STATE)?;
    let column = |f: fn(&BedGrain) -> f64| bed.grains.iter().map(f).collect::<Vec<f64>>();
    put_f64s(&g, &s::FINAL_STATE_X, &column(|g| g.x))?;
    put_f64s(&g, &s::FINAL_STATE_Y, &column(|g| g.y))?;
    put_f64s(&g, &s::FINAL_STATE_VX, &column(|g| g.vx))?;
    put_f64s(&g, &s::FINAL_STATE_VY, &column(|g| g.vy))?;
    put_f64s(&g, &s::FINAL_STATE_RADIUS, &column(|g| g.radius))?;
    put_f64(&g, &s::FINAL_STATE_WIDTH, bed.width)?;
    put_f64(&g, &s::FINAL_STATE_HEIGHT, bed.height)?;
    put_f64(&g, &s::FINAL_STATE_T, bed.t)
}

fn write_meta(file: &File, m: &JobMeta) -> hdf5::Result<()> {
    put_str(file, &s::JOB_ID, &m.job_id)?;
    put_str(file, &s::PROFILE, &m.profile)?;
    put_f64(file, &s::U_STAR, m.u_star)?;
    put_u64(file, &s::SEED, m.seed)?;
    put_u64(file, &s::SEED_INDEX, u64::from(m.seed_index))?;
    put_str(file, &s::SCENARIO_JSON, &m.scenario_json)?;
    put_str(file, &s::PARAMS_HASH, &m.params_hash)?;
    put_str(file, &s::ENGINE_VERSION, &m.engine_version)?;
    put_str(file, &s::GIT_COMMIT, &m.git_commit)?;
    put_f64(file, &s::WALL_SECONDS, m.wall_seconds)?;
    put_u64(file, &s::EVENTS, m.events)?;
    put_u64(file, &s::N_GRAINS, m.n_grains)?;
    put_str(file, &s::ENSEMBLE, &m.ensemble)?;
    match &m.after_job {
        Some(id) => put_str(file, &s::AFTER_JOB, id),
        None => Ok(()),
    }
}

fn write_pdf(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    let pdf = out.pdf.clone().unwrap_or_default();
    let g = schema_group(file, &s::PDF)?;
    let bins = pdf.v_edges.len().saturating_sub(1);
    let rows = pdf.density.len().checked_div(bins).unwrap_or(0);
    put_f64s(&g, &s::PDF_EDGES, &pdf.v_edges)?;
    put_f64s(&g, &s::PDF_HEIGHT_EDGES, &pdf.height_edges)?;
    put_f64_matrix(&g, &s::PDF_DENSITY, rows, bins, &pdf.density)?;
    put_u64(&g, &s::PDF_UNDERFLOW, pdf.underflow)?;
    put_u64(&g, &s::PDF_OVERFLOW, pdf.overflow)?;
    put_u64(&g, &s::PDF_SAMPLES, pdf.samples)
}

/// The regimes' common group and one group per split ([`RegimeSeries::off`]'s empty
/// series and NaN values when the observer is off).
fn write_regimes(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    let off = RegimeSeries::off();
    let r = out.regimes.as_ref().unwrap_or(&off);
    write_record(file, &s::REGIMES, r)?;
    for c in SplitCriterion::ALL {
        write_record(file, s::split_group(c), r.split(c))?;
    }
    Ok(())
}

/// τ_g(y), when the run measured it (the group is absent otherwise).
fn write_grain_stress(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    match &out.grain_stress {
        Some(g) => write_record(file, &s::GRAIN_STRESS, g),
        None => Ok(()),
    }
}

/// The fluid under feedback, when the run measured it (the group is absent otherwise, so a
/// run with feedback off writes the file it wrote before the group existed).
fn write_fluid(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    match &out.fluid {
        Some(f) => write_record(file, &s::FLUID, f),
        None => Ok(()),
    }
}

fn write_steady(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    let g = schema_group(file, &s::STEADY)?;
    match &out.steady {
        Some(st) => {
            put_f64(&g, &s::STEADY_Q_SAT, st.q_sat)?;
            put_f64(&g, &s::STEADY_Q_SAT_STDERR, st.q_sat_stderr)?;
            put_f64(&g, &s::STEADY_TRANSIENT_LENGTH, st.transient_length)?;
            put_u64(
                &g,
                &s::STEADY_FIRST_STEADY_SAMPLE,
                st.first_steady_sample as u64,
            )?;
            put_str(&g, &s::STEADY_METHOD, &st.method)
        }
        None => {
            put_f64(&g, &s::STEADY_Q_SAT, f64::NAN)?;
            put_f64(&g, &s::STEADY_Q_SAT_STDERR, f64::NAN)?;
            put_f64(&g, &s::STEADY_TRANSIENT_LENGTH, f64::NAN)?;
            put_str(
                &g,
                &s::STEADY_METHOD,
                "none: no steady state (flux off or series too short)",
            )
        }
    }
}

/// The stationarity test, when the run has one (the group is empty otherwise).
fn write_stationarity(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    let g = schema_group(file, &s::STATIONARITY)?;
    let Some(st) = &out.stationarity else {
        return Ok(());
    };
    put_f64(&g, &s::STATIONARITY_MEAN_FIRST, st.mean_first)?;
    put_f64(&g, &s::STATIONARITY_MEAN_LAST, st.mean_last)?;
    put_f64(&g, &s::STATIONARITY_DIFFERENCE, st.difference)?;
    put_f64(&g, &s::STATIONARITY_DIFFERENCE_ERR, st.difference_err)?;
    put_f64(&g, &s::STATIONARITY_Z, st.z)?;
    put_f64(&g, &s::STATIONARITY_P_VALUE, st.p_value)?;
    put_f64(&g, &s::STATIONARITY_Z_THRESHOLD, st.z_threshold)?;
    put_str(&g, &s::STATIONARITY_VERDICT, st.verdict())?;
    put_f64(&g, &s::STATIONARITY_TAU_INT, st.tau_int)?;
    put_f64(&g, &s::STATIONARITY_WINDOW, st.window)?;
    put_u64(
        &g,
        &s::STATIONARITY_WINDOW_FOUND,
        u64::from(st.window_found),
    )?;
    put_f64(&g, &s::STATIONARITY_Q_SAT_ERR_IAT, st.q_sat_err_iat)?;
    put_str(&g, &s::STATIONARITY_METHOD, &st.method)
}

fn write_stop(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    let g = schema_group(file, &s::STOP)?;
    let st = &out.stop;
    put_str(&g, &s::STOP_REASON, st.reason.name())?;
    put_f64(&g, &s::STOP_T_STOP, st.t_stop)?;
    put_f64(&g, &s::STOP_T_MAX, st.t_max)?;
    put_u64(&g, &s::STOP_ADAPTIVE, u64::from(st.adaptive))?;
    put_str(&g, &s::STOP_RULE, &st.rule)
}
