//! Job files (`jobs/<id>.h5`, and what `sweep single` writes): writing one from an engine
//! `RunOutput` and the bed the run ended with, validating one against
//! [`schema::JOB_FILE`], reading back what aggregation needs and the final bed a continued
//! run starts from ([`read_job_bed`]).
//!
//! Object names come from [`schema::job`]; this module decides only what value goes into
//! each (an observable switched off gives empty datasets, so the layout is always complete).

use super::schema::{self, job as s};
use super::{
    create_file, digest, get_f64, get_f64_matrix, get_f64s, get_matrix, get_str, get_u64, get_u64s,
    h5, open_verified, put_f64, put_f64_matrix, put_f64s, put_matrix, put_str, put_u64, put_u64s,
    schema_group, validate_layout, StoreError,
};
use crate::atomic;
use hdf5::File;
use sediment_core::{
    BedGrain, BedState, HopSplit, MovieFrames, RegimeSeries, RunOutput, SegregationSeries,
    Stationarity, StopReason, StopRecord,
};
use std::path::Path;

/// Identity and bookkeeping of a job, stored as root attributes.
#[derive(Debug, Clone, PartialEq)]
pub struct JobMeta {
    /// Stable job id.
    pub job_id: String,
    /// Profile name.
    pub profile: String,
    /// Shear velocity.
    pub u_star: f64,
    /// Engine seed (`run.seed`).
    pub seed: u64,
    /// Replica index within the sweep.
    pub seed_index: u32,
    /// Canonical JSON of the full scenario.
    pub scenario_json: String,
    /// sha256 of `scenario_json`.
    pub params_hash: String,
    /// Engine version that produced the file.
    pub engine_version: String,
    /// Commit of the sweep binary.
    pub git_commit: String,
    /// Wall time spent, summed over resumes (s).
    pub wall_seconds: f64,
    /// Events executed by the engine.
    pub events: u64,
    /// Number of grains.
    pub n_grains: u64,
    /// Ensemble label (profile plus `vary` values).
    pub ensemble: String,
    /// The job whose final bed the run started from (a continuation link), if any.
    pub after_job: Option<String>,
}

/// What aggregation needs from a job file.
#[derive(Debug, Clone, PartialEq)]
pub struct JobRecord {
    /// Root attributes.
    pub meta: JobMeta,
    /// Saturated flux (NaN if no steady state was found).
    pub q_sat: f64,
    /// Its standard error.
    pub q_sat_stderr: f64,
    /// Transient length (t0).
    pub transient_length: f64,
    /// How the run ended (group `stop`).
    pub stop: StopRecord,
    /// The stationarity test of the steady part (group `stationarity`; `None`: absent, as
    /// in job files written before it: [`crate::analyze::aggregate`] then recomputes it
    /// from `flux/q`).
    pub stationarity: Option<Stationarity>,
    /// q(t) sample times.
    pub flux_t: Vec<f64>,
    /// q(t).
    pub flux_q: Vec<f64>,
    /// Velocity bin edges.
    pub pdf_edges: Vec<f64>,
    /// PDF over velocity, summed over height bins.
    pub pdf: Vec<f64>,
    /// Share of the grain samples of the PDF's steady part outside its velocity range.
    pub pdf_outside: f64,
    /// Steady creep flux (NaN: regimes off or no steady state).
    pub q_creep_sat: f64,
    /// Its standard error.
    pub q_creep_sat_stderr: f64,
    /// Steady saltation flux.
    pub q_saltation_sat: f64,
    /// Its standard error.
    pub q_saltation_sat_stderr: f64,
    /// The hop split's steady creep flux, its error, the steady saltation flux and its error
    /// (NaN: regimes off, no steady state, or a job file written before the hop split).
    pub hop_q_creep_sat: (f64, f64),
    /// See [`JobRecord::hop_q_creep_sat`].
    pub hop_q_saltation_sat: (f64, f64),
    /// Steady flux of the grains faster than the velocity PDF's interior minimum (NaN:
    /// no minimum).
    pub q_pdf_fast_sat: f64,
    /// Steady share of the moving grains in each split's saltation, counted by number:
    /// contact-free flights, hops, faster than the PDF's minimum (NaN: not measured).
    pub saltating_share_sat: SplitShares,
    /// The split the readings lead with (`hop`, `free_flight`; empty: before the choice).
    pub lead_criterion: String,
    /// Height bin edges of the profiles (l0).
    pub profile_y_edges: Vec<f64>,
    /// The hop split's steady number densities per height bin: rest, creep, saltation
    /// (empty: not measured).
    pub hop_density: [Vec<f64>; 3],
    /// Height bin edges of the PDF (l0).
    pub pdf_height_edges: Vec<f64>,
    /// The PDF per height bin, height bins × velocity bins, normalised over all.
    pub pdf_by_height: Vec<f64>,
    /// Steady top-wall hits per t0.
    pub top_hits_per_t0: f64,
    /// Steady segregation index (NaN: segregation off or no steady state).
    pub segregation_index_sat: f64,
    /// Its standard error.
    pub segregation_index_sat_stderr: f64,
}

/// One split's share of the moving grains in saltation, for each of the three splits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplitShares {
    /// Contact-free flights.
    pub free: f64,
    /// Hops from the bed.
    pub hop: f64,
    /// Faster than the velocity PDF's interior minimum.
    pub pdf: f64,
}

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
        super::digest::stamp(&file).map_err(h5(path))?;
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
    let flux = out.flux.clone().unwrap_or_default();
    let g = schema_group(file, &s::FLUX)?;
    put_f64s(&g, &s::FLUX_T, &flux.t)?;
    put_f64s(&g, &s::FLUX_Q, &flux.q)?;
    let energy = out.energy.clone().unwrap_or_default();
    let g = schema_group(file, &s::ENERGY)?;
    put_f64s(&g, &s::ENERGY_T, &energy.t)?;
    put_f64s(&g, &s::ENERGY_KX, &energy.kx)?;
    put_f64s(&g, &s::ENERGY_KY, &energy.ky)?;
    write_pdf(file, out)?;
    write_profiles(file, out)?;
    write_regimes(file, out)?;
    write_segregation(file, out)?;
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
/// `movies.h5` (the same objects, [`super::movies`]).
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

/// The frames objects of `g`, as [`put_frames`] wrote them.
pub(crate) fn get_frames(g: &hdf5::Group) -> hdf5::Result<MovieFrames> {
    Ok(MovieFrames {
        t: get_f64s(g, &s::FRAMES_T)?,
        sample: get_u64s(g, &s::FRAMES_SAMPLE)?,
        width: get_f64(g, &s::FRAMES_WIDTH)?,
        radius: get_f64s(g, &s::FRAMES_RADIUS)?,
        x: get_matrix(g, &s::FRAMES_X)?.0,
        y: get_matrix(g, &s::FRAMES_Y)?.0,
        u: get_matrix(g, &s::FRAMES_U)?.0,
        class: get_matrix(g, &s::FRAMES_CLASS)?.0,
        bed_surface: get_f64s(g, &s::FRAMES_BED_SURFACE)?,
        criterion: get_str(g, &s::FRAMES_CRITERION)?,
    })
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

/// Reads the bed a job's run ended with (group `final_state`), exactly as the engine
/// handed it over: what a continued run starts from. A file without it (written before
/// job files kept it, or by [`write_job`]) is [`StoreError::Invalid`] saying so.
pub fn read_job_bed(path: &Path) -> Result<BedState, StoreError> {
    let file = open_verified(path)?;
    let Ok(g) = file.group(s::FINAL_STATE.path) else {
        return Err(StoreError::Invalid {
            path: path.to_path_buf(),
            reason: format!(
                "holds no final bed state (group `{}`): not a job file, or one written \
                 before job files kept it, so it cannot be continued",
                s::FINAL_STATE.path
            ),
        });
    };
    let read = || -> hdf5::Result<(Vec<Vec<f64>>, [f64; 3])> {
        let columns = [
            &s::FINAL_STATE_X,
            &s::FINAL_STATE_Y,
            &s::FINAL_STATE_VX,
            &s::FINAL_STATE_VY,
            &s::FINAL_STATE_RADIUS,
        ]
        .into_iter()
        .map(|o| get_f64s(&g, o))
        .collect::<hdf5::Result<Vec<_>>>()?;
        let scalars = [
            get_f64(&g, &s::FINAL_STATE_WIDTH)?,
            get_f64(&g, &s::FINAL_STATE_HEIGHT)?,
            get_f64(&g, &s::FINAL_STATE_T)?,
        ];
        Ok((columns, scalars))
    };
    let (c, [width, height, t]) = read().map_err(h5(path))?;
    let n = c[0].len();
    if c.iter().any(|col| col.len() != n) {
        let lens: Vec<usize> = c.iter().map(Vec::len).collect();
        return Err(StoreError::Invalid {
            path: path.to_path_buf(),
            reason: format!(
                "`{}` arrays differ in length (x, y, vx, vy, radius: {lens:?})",
                s::FINAL_STATE.path
            ),
        });
    }
    let grains = (0..n)
        .map(|i| BedGrain {
            x: c[0][i],
            y: c[1][i],
            vx: c[2][i],
            vy: c[3][i],
            radius: c[4][i],
        })
        .collect();
    Ok(BedState {
        width,
        height,
        t,
        grains,
    })
}

/// A job file's per-sample flux split: the sample instants and q_creep, q_saltation at
/// each (the `regimes` group; empty where the observer was off).
pub struct RegimeFlux {
    /// Sample instants (t0).
    pub t: Vec<f64>,
    /// Flux of resting and creeping grains per sample (l0²/t0).
    pub q_creep: Vec<f64>,
    /// Flux of saltating grains per sample (l0²/t0).
    pub q_saltation: Vec<f64>,
}

/// Reads a job file's per-sample flux split.
pub fn read_job_regime_flux(path: &Path) -> Result<RegimeFlux, StoreError> {
    let file = open_verified(path)?;
    let read = || -> hdf5::Result<RegimeFlux> {
        let g = file.group(s::REGIMES.path)?;
        Ok(RegimeFlux {
            t: get_f64s(&g, &s::REGIMES_T)?,
            q_creep: get_f64s(&g, &s::REGIMES_Q_CREEP)?,
            q_saltation: get_f64s(&g, &s::REGIMES_Q_SALTATION)?,
        })
    };
    read().map_err(h5(path))
}

/// Reads a job file's movie frames (`None`: the file has none, or they are empty).
pub fn read_job_frames(path: &Path) -> Result<Option<MovieFrames>, StoreError> {
    let file = open_verified(path)?;
    let read = || -> hdf5::Result<Option<MovieFrames>> {
        let Ok(g) = file.group(s::FRAMES.path) else {
            return Ok(None);
        };
        let m = get_frames(&g)?;
        Ok(Some(m).filter(|m| !m.is_empty()))
    };
    read().map_err(h5(path))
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

fn write_profiles(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    let p = out.profiles.clone().unwrap_or_default();
    let g = schema_group(file, &s::PROFILES)?;
    put_f64s(&g, &s::PROFILES_Y_EDGES, &p.y_edges)?;
    put_f64s(&g, &s::PROFILES_DENSITY, &p.density)?;
    put_f64s(&g, &s::PROFILES_MEAN_VX, &p.mean_vx)?;
    put_f64s(&g, &s::PROFILES_FLUX, &p.flux)?;
    put_f64s(&g, &s::PROFILES_DENSITY_LARGE, &p.density_large)?;
    put_f64s(&g, &s::PROFILES_DENSITY_SMALL, &p.density_small)?;
    put_u64(&g, &s::PROFILES_SAMPLES, p.samples)
}

/// An observer switched off gives empty series, NaN values and `off` in words.
fn write_regimes(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    let off = RegimeSeries {
        q_creep_sat: f64::NAN,
        q_creep_sat_stderr: f64::NAN,
        q_saltation_sat: f64::NAN,
        q_saltation_sat_stderr: f64::NAN,
        pdf_min_velocity: f64::NAN,
        q_pdf_fast_sat: f64::NAN,
        top_hits_per_t0: f64::NAN,
        criterion: "off (observe.regimes = null)".into(),
        saltating_share_sat: f64::NAN,
        pdf_fast_share_sat: f64::NAN,
        lead_criterion: "off".into(),
        hop: HopSplit {
            saltating_share_sat: f64::NAN,
            q_creep_sat: f64::NAN,
            q_creep_sat_stderr: f64::NAN,
            q_saltation_sat: f64::NAN,
            q_saltation_sat_stderr: f64::NAN,
            criterion: "off (observe.regimes = null)".into(),
            ..HopSplit::default()
        },
        ..RegimeSeries::default()
    };
    let r = out.regimes.as_ref().unwrap_or(&off);
    let g = schema_group(file, &s::REGIMES)?;
    put_f64s(&g, &s::REGIMES_T, &r.t)?;
    put_f64s(&g, &s::REGIMES_Q_CREEP, &r.q_creep)?;
    put_f64s(&g, &s::REGIMES_Q_SALTATION, &r.q_saltation)?;
    put_f64s(&g, &s::REGIMES_FRAC_REST, &r.frac_rest)?;
    put_f64s(&g, &s::REGIMES_FRAC_CREEP, &r.frac_creep)?;
    put_f64s(&g, &s::REGIMES_FRAC_SALTATION, &r.frac_saltation)?;
    put_f64s(&g, &s::REGIMES_BED_SURFACE, &r.bed_surface)?;
    put_f64s(&g, &s::REGIMES_TOP_HITS, &r.top_hits)?;
    put_f64(&g, &s::REGIMES_Q_CREEP_SAT, r.q_creep_sat)?;
    put_f64(&g, &s::REGIMES_Q_SALTATION_SAT, r.q_saltation_sat)?;
    put_f64(&g, &s::REGIMES_Q_CREEP_SAT_STDERR, r.q_creep_sat_stderr)?;
    put_f64(
        &g,
        &s::REGIMES_Q_SALTATION_SAT_STDERR,
        r.q_saltation_sat_stderr,
    )?;
    put_f64(&g, &s::REGIMES_PDF_MIN_VELOCITY, r.pdf_min_velocity)?;
    put_f64(&g, &s::REGIMES_Q_PDF_FAST_SAT, r.q_pdf_fast_sat)?;
    put_f64(&g, &s::REGIMES_TOP_HITS_PER_T0, r.top_hits_per_t0)?;
    put_str(&g, &s::REGIMES_CRITERION, &r.criterion)?;
    put_f64(&g, &s::REGIMES_SALTATING_SHARE_SAT, r.saltating_share_sat)?;
    put_f64(&g, &s::REGIMES_PDF_FAST_SHARE_SAT, r.pdf_fast_share_sat)?;
    put_str(&g, &s::REGIMES_LEAD_CRITERION, &r.lead_criterion)?;
    write_hops(&g, &r.hop)
}

/// The hop split, beside the contact-free flights' in `regimes`.
fn write_hops(g: &hdf5::Group, h: &HopSplit) -> hdf5::Result<()> {
    put_f64s(g, &s::REGIMES_HOP_Q_CREEP, &h.q_creep)?;
    put_f64s(g, &s::REGIMES_HOP_Q_SALTATION, &h.q_saltation)?;
    put_f64s(g, &s::REGIMES_HOP_FRAC_BED, &h.frac_bed)?;
    put_f64s(g, &s::REGIMES_HOP_FRAC_LOW, &h.frac_low)?;
    put_f64s(g, &s::REGIMES_HOP_FRAC_SALTATION, &h.frac_saltation)?;
    put_f64(g, &s::REGIMES_HOP_Q_CREEP_SAT, h.q_creep_sat)?;
    put_f64(g, &s::REGIMES_HOP_Q_CREEP_SAT_STDERR, h.q_creep_sat_stderr)?;
    put_f64(g, &s::REGIMES_HOP_Q_SALTATION_SAT, h.q_saltation_sat)?;
    put_f64(
        g,
        &s::REGIMES_HOP_Q_SALTATION_SAT_STDERR,
        h.q_saltation_sat_stderr,
    )?;
    put_u64(g, &s::REGIMES_HOPS_LOW, h.hops_low)?;
    put_u64(g, &s::REGIMES_HOPS_SALTATION, h.hops_saltation)?;
    put_f64(
        g,
        &s::REGIMES_HOP_SALTATING_SHARE_SAT,
        h.saltating_share_sat,
    )?;
    put_f64s(g, &s::REGIMES_HOP_DENSITY_REST, &h.density_rest)?;
    put_f64s(g, &s::REGIMES_HOP_DENSITY_CREEP, &h.density_creep)?;
    put_f64s(g, &s::REGIMES_HOP_DENSITY_SALTATION, &h.density_saltation)?;
    put_str(g, &s::REGIMES_HOP_CRITERION, &h.criterion)
}

fn write_segregation(file: &File, out: &RunOutput) -> hdf5::Result<()> {
    let off = SegregationSeries {
        index_sat: f64::NAN,
        index_sat_stderr: f64::NAN,
        index_transient_length: f64::NAN,
        definition: "off (observe.segregation = false)".into(),
        ..SegregationSeries::default()
    };
    let r = out.segregation.as_ref().unwrap_or(&off);
    let g = schema_group(file, &s::SEGREGATION)?;
    put_f64s(&g, &s::SEGREGATION_T, &r.t)?;
    put_f64s(&g, &s::SEGREGATION_MEAN_HEIGHT_LARGE, &r.mean_height_large)?;
    put_f64s(&g, &s::SEGREGATION_MEAN_HEIGHT_SMALL, &r.mean_height_small)?;
    put_f64s(&g, &s::SEGREGATION_INDEX, &r.index)?;
    put_f64(&g, &s::SEGREGATION_INDEX_SAT, r.index_sat)?;
    put_f64(&g, &s::SEGREGATION_INDEX_SAT_STDERR, r.index_sat_stderr)?;
    put_f64(
        &g,
        &s::SEGREGATION_INDEX_TRANSIENT_LENGTH,
        r.index_transient_length,
    )?;
    put_str(&g, &s::SEGREGATION_DEFINITION, &r.definition)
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

/// The stationarity test of a job file (`None`: the group is absent or incomplete, and
/// aggregation tests the series itself). The first steady sample is the steady group's.
fn read_stationarity(file: &File) -> hdf5::Result<Option<Stationarity>> {
    let Ok(g) = file.group(s::STATIONARITY.path) else {
        return Ok(None);
    };
    if s::STATIONARITY
        .attrs
        .iter()
        .any(|o| g.attr(o.name).is_err())
    {
        return Ok(None);
    }
    let steady = file.group(s::STEADY.path)?;
    let first = match steady.attr(s::STEADY_FIRST_STEADY_SAMPLE.name) {
        Ok(_) => get_u64(&steady, &s::STEADY_FIRST_STEADY_SAMPLE)? as usize,
        Err(_) => 0,
    };
    Ok(Some(Stationarity {
        mean_first: get_f64(&g, &s::STATIONARITY_MEAN_FIRST)?,
        mean_last: get_f64(&g, &s::STATIONARITY_MEAN_LAST)?,
        difference: get_f64(&g, &s::STATIONARITY_DIFFERENCE)?,
        difference_err: get_f64(&g, &s::STATIONARITY_DIFFERENCE_ERR)?,
        z: get_f64(&g, &s::STATIONARITY_Z)?,
        p_value: get_f64(&g, &s::STATIONARITY_P_VALUE)?,
        z_threshold: get_f64(&g, &s::STATIONARITY_Z_THRESHOLD)?,
        steady: get_str(&g, &s::STATIONARITY_VERDICT)? == "steady",
        tau_int: get_f64(&g, &s::STATIONARITY_TAU_INT)?,
        window: get_f64(&g, &s::STATIONARITY_WINDOW)?,
        window_found: get_u64(&g, &s::STATIONARITY_WINDOW_FOUND)? != 0,
        q_sat_err_iat: get_f64(&g, &s::STATIONARITY_Q_SAT_ERR_IAT)?,
        first_steady_sample: first,
        method: get_str(&g, &s::STATIONARITY_METHOD)?,
    }))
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

fn read_stop(file: &File) -> hdf5::Result<StopRecord> {
    let g = file.group(s::STOP.path)?;
    let name = get_str(&g, &s::STOP_REASON)?;
    let reason: StopReason = serde_json::from_value(serde_json::Value::String(name.clone()))
        .map_err(|_| hdf5::Error::from(format!("unknown stop/reason {name:?}")))?;
    Ok(StopRecord {
        reason,
        t_stop: get_f64(&g, &s::STOP_T_STOP)?,
        t_max: get_f64(&g, &s::STOP_T_MAX)?,
        adaptive: get_u64(&g, &s::STOP_ADAPTIVE)? != 0,
        rule: get_str(&g, &s::STOP_RULE)?,
    })
}

/// Reads the `stop` group of a job file.
pub fn read_job_stop(path: &Path) -> Result<StopRecord, StoreError> {
    read_stop(&open_verified(path)?).map_err(h5(path))
}

/// Reads a job file's `wall_seconds`: the job seconds it took, resumed sessions included
/// (the cost model's measurement).
pub fn read_job_seconds(path: &Path) -> Result<f64, StoreError> {
    let file = open_verified(path)?;
    get_f64(&file, &s::WALL_SECONDS).map_err(h5(path))
}

fn read_meta(file: &File) -> hdf5::Result<JobMeta> {
    Ok(JobMeta {
        job_id: get_str(file, &s::JOB_ID)?,
        profile: get_str(file, &s::PROFILE)?,
        u_star: get_f64(file, &s::U_STAR)?,
        seed: get_u64(file, &s::SEED)?,
        seed_index: get_u64(file, &s::SEED_INDEX)? as u32,
        scenario_json: get_str(file, &s::SCENARIO_JSON)?,
        params_hash: get_str(file, &s::PARAMS_HASH)?,
        engine_version: get_str(file, &s::ENGINE_VERSION)?,
        git_commit: get_str(file, &s::GIT_COMMIT)?,
        wall_seconds: get_f64(file, &s::WALL_SECONDS)?,
        events: get_u64(file, &s::EVENTS)?,
        n_grains: get_u64(file, &s::N_GRAINS)?,
        ensemble: get_str(file, &s::ENSEMBLE)?,
        after_job: match file.attr(s::AFTER_JOB.name) {
            Ok(_) => Some(get_str(file, &s::AFTER_JOB)?),
            Err(_) => None,
        },
    })
}

/// Checks that `path` is a complete job file for the parameters hashed as
/// `params_hash`: it opens, holds every object [`schema::JOB_FILE`] requires with its
/// kind, and the stored hash matches.
pub fn validate_job(path: &Path, params_hash: &str) -> Result<(), StoreError> {
    let invalid = |reason: String| StoreError::Invalid {
        path: path.to_path_buf(),
        reason,
    };
    let file = File::open(path).map_err(|e| {
        invalid(format!(
            "does not open as HDF5 ({})",
            crate::one_line::hdf5_brief(&e.to_string())
        ))
    })?;
    validate_layout(&file, schema::JOB_FILE).map_err(invalid)?;
    digest::verify(&file).map_err(invalid)?;
    let stored = get_str(&file, &s::PARAMS_HASH).map_err(h5(path))?;
    if stored != params_hash {
        return Err(invalid(format!(
            "stored params_hash {stored} does not match the job's {params_hash} (stale result)"
        )));
    }
    Ok(())
}

/// Reads what aggregation needs from a job file.
pub fn read_job(path: &Path) -> Result<JobRecord, StoreError> {
    let file = open_verified(path)?;
    let read = || -> hdf5::Result<JobRecord> {
        let steady = file.group(s::STEADY.path)?;
        let flux = file.group(s::FLUX.path)?;
        let pdf = file.group(s::PDF.path)?;
        let pdf_edges = get_f64s(&pdf, &s::PDF_EDGES)?;
        let (density, _) = get_f64_matrix(&pdf, &s::PDF_DENSITY)?;
        let regimes = file.group(s::REGIMES.path)?;
        let segregation = file.group(s::SEGREGATION.path)?;
        let meta = read_meta(&file)?;
        let outside = get_u64(&pdf, &s::PDF_UNDERFLOW)? + get_u64(&pdf, &s::PDF_OVERFLOW)?;
        let grain_samples = get_u64(&pdf, &s::PDF_SAMPLES)? * meta.n_grains;
        // Job files written before the hop split lack it (optional in the schema).
        let optional = |o: &schema::Object| -> hdf5::Result<f64> {
            if regimes.attr(o.name).is_err() {
                return Ok(f64::NAN);
            }
            get_f64(&regimes, o)
        };
        let hop = |value: &schema::Object, err: &schema::Object| -> hdf5::Result<(f64, f64)> {
            Ok((optional(value)?, optional(err)?))
        };
        let optional_f64s = |o: &schema::Object| -> hdf5::Result<Vec<f64>> {
            match regimes.dataset(o.name) {
                Ok(_) => get_f64s(&regimes, o),
                Err(_) => Ok(Vec::new()),
            }
        };
        let profiles = file.group(s::PROFILES.path)?;
        let (pdf_by_height, _) = get_f64_matrix(&pdf, &s::PDF_DENSITY)?;
        Ok(JobRecord {
            q_pdf_fast_sat: get_f64(&regimes, &s::REGIMES_Q_PDF_FAST_SAT)?,
            saltating_share_sat: SplitShares {
                free: optional(&s::REGIMES_SALTATING_SHARE_SAT)?,
                hop: optional(&s::REGIMES_HOP_SALTATING_SHARE_SAT)?,
                pdf: optional(&s::REGIMES_PDF_FAST_SHARE_SAT)?,
            },
            lead_criterion: match regimes.attr(s::REGIMES_LEAD_CRITERION.name) {
                Ok(_) => get_str(&regimes, &s::REGIMES_LEAD_CRITERION)?,
                Err(_) => String::new(),
            },
            profile_y_edges: get_f64s(&profiles, &s::PROFILES_Y_EDGES)?,
            hop_density: [
                optional_f64s(&s::REGIMES_HOP_DENSITY_REST)?,
                optional_f64s(&s::REGIMES_HOP_DENSITY_CREEP)?,
                optional_f64s(&s::REGIMES_HOP_DENSITY_SALTATION)?,
            ],
            pdf_height_edges: get_f64s(&pdf, &s::PDF_HEIGHT_EDGES)?,
            pdf_by_height,
            hop_q_creep_sat: hop(
                &s::REGIMES_HOP_Q_CREEP_SAT,
                &s::REGIMES_HOP_Q_CREEP_SAT_STDERR,
            )?,
            hop_q_saltation_sat: hop(
                &s::REGIMES_HOP_Q_SALTATION_SAT,
                &s::REGIMES_HOP_Q_SALTATION_SAT_STDERR,
            )?,
            q_creep_sat: get_f64(&regimes, &s::REGIMES_Q_CREEP_SAT)?,
            q_creep_sat_stderr: get_f64(&regimes, &s::REGIMES_Q_CREEP_SAT_STDERR)?,
            q_saltation_sat: get_f64(&regimes, &s::REGIMES_Q_SALTATION_SAT)?,
            q_saltation_sat_stderr: get_f64(&regimes, &s::REGIMES_Q_SALTATION_SAT_STDERR)?,
            top_hits_per_t0: get_f64(&regimes, &s::REGIMES_TOP_HITS_PER_T0)?,
            segregation_index_sat: get_f64(&segregation, &s::SEGREGATION_INDEX_SAT)?,
            segregation_index_sat_stderr: get_f64(&segregation, &s::SEGREGATION_INDEX_SAT_STDERR)?,
            meta,
            q_sat: get_f64(&steady, &s::STEADY_Q_SAT)?,
            q_sat_stderr: get_f64(&steady, &s::STEADY_Q_SAT_STDERR)?,
            transient_length: get_f64(&steady, &s::STEADY_TRANSIENT_LENGTH)?,
            stop: read_stop(&file)?,
            stationarity: read_stationarity(&file)?,
            flux_t: get_f64s(&flux, &s::FLUX_T)?,
            flux_q: get_f64s(&flux, &s::FLUX_Q)?,
            pdf: sum_rows(&density, pdf_edges.len().saturating_sub(1)),
            pdf_edges,
            pdf_outside: outside as f64 / grain_samples.max(1) as f64,
        })
    };
    read().map_err(h5(path))
}

/// Sums a row-major `rows × bins` array over its rows.
fn sum_rows(v: &[f64], bins: usize) -> Vec<f64> {
    let mut out = vec![0.0; bins];
    if bins > 0 {
        for row in v.chunks(bins) {
            for (o, x) in out.iter_mut().zip(row) {
                *o += x;
            }
        }
    }
    out
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::store::dump;
    use sediment_core::StopReason;
    use sediment_core::{Counters, FluxSeries, SteadyState, StopRecord, VelocityPdf};
    use std::path::PathBuf;

    pub(crate) fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("sweep-store-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    pub(crate) fn meta() -> JobMeta {
        JobMeta {
            job_id: "0123456789abcdef".into(),
            profile: "log".into(),
            u_star: 2.5,
            seed: u64::MAX - 3,
            seed_index: 1,
            scenario_json: "{}".into(),
            params_hash: "abc".into(),
            engine_version: "0.1.0".into(),
            git_commit: "deadbeef".into(),
            wall_seconds: 1.25,
            events: 1234,
            n_grains: 60,
            ensemble: "log".into(),
            after_job: Some("fedcba9876543210".into()),
        }
    }

    pub(crate) fn output() -> RunOutput {
        RunOutput {
            n_grains: 60,
            t_end: 1.0,
            flux: Some(FluxSeries {
                t: vec![0.0, 0.5, 1.0],
                q: vec![0.1, 0.2, 0.3],
            }),
            energy: None,
            pdf: Some(VelocityPdf {
                v_edges: vec![0.0, 1.0, 2.0],
                height_edges: vec![0.0, 1.0, 2.0],
                density: vec![0.25, 0.25, 0.125, 0.375],
                underflow: 0,
                overflow: 1,
                samples: 3,
            }),
            profiles: None,
            regimes: None,
            segregation: None,
            frames: Some(sediment_core::MovieFrames {
                t: vec![0.5, 1.0],
                sample: vec![1, 2],
                width: 4.0,
                radius: vec![0.25, 0.5],
                x: vec![0.5, 1.5, 0.6, 1.4],
                y: vec![1.0, 2.0, 1.1, 2.2],
                u: vec![0.4, 0.4, 0.6, 0.6],
                class: vec![1, 3, 1, 2],
                bed_surface: vec![1.5, 1.5],
                criterion: "hop".into(),
            }),
            steady: Some(SteadyState {
                q_sat: 0.25,
                q_sat_stderr: 0.01,
                transient_length: 0.5,
                first_steady_sample: 1,
                method: "test".into(),
            }),
            stationarity: Some(sediment_core::Stationarity {
                mean_first: 0.2,
                mean_last: 0.3,
                difference: 0.1,
                difference_err: 0.025,
                z: 4.0,
                p_value: 6.3e-5,
                z_threshold: 3.0,
                steady: false,
                tau_int: 0.3,
                window: 1.2,
                window_found: true,
                q_sat_err_iat: 0.02,
                first_steady_sample: 1,
                method: "test".into(),
            }),
            stop: StopRecord {
                reason: StopReason::RelErr,
                t_stop: 1.0,
                t_max: 4.0,
                adaptive: true,
                rule: "test rule".into(),
            },
            counters: Counters::default(),
        }
    }

    /// A final bed of two grains whose values need every bit of an f64.
    pub(crate) fn bed() -> BedState {
        BedState {
            width: 4.0,
            height: 8.0,
            t: 1.0,
            grains: vec![
                BedGrain {
                    x: 0.1 + 0.2,
                    y: 1.0 / 3.0,
                    vx: -1e-300,
                    vy: std::f64::consts::PI,
                    radius: 0.25,
                },
                BedGrain {
                    x: 3.999_999_999_999_999,
                    y: 7.0,
                    vx: 5e-324,
                    vy: -0.0,
                    radius: 0.3,
                },
            ],
        }
    }

    #[test]
    fn the_final_bed_is_written_and_read_back_bit_for_bit() {
        let d = scratch("bed");
        let p = d.join("j.h5");
        write_job_with_bed(&p, &meta(), &output(), &bed()).unwrap();
        validate_job(&p, "abc").unwrap();
        read_job(&p).unwrap();
        let back = read_job_bed(&p).unwrap();
        let bits = |b: &BedState| -> Vec<u64> {
            let mut v = vec![b.width.to_bits(), b.height.to_bits(), b.t.to_bits()];
            for g in &b.grains {
                v.extend([g.x, g.y, g.vx, g.vy, g.radius].map(f64::to_bits));
            }
            v
        };
        assert_eq!(bits(&back), bits(&bed()));
    }

    #[test]
    fn a_job_file_without_a_final_bed_validates_reads_and_says_it_cannot_be_continued() {
        // What `write_job` writes is what job files were before the final state.
        let d = scratch("nobed");
        let p = d.join("j.h5");
        write_job(&p, &meta(), &output()).unwrap();
        validate_job(&p, "abc").unwrap();
        read_job(&p).unwrap();
        let e = read_job_bed(&p).unwrap_err().to_string();
        assert!(
            e.contains("holds no final bed state (group `final_state`)"),
            "{e}"
        );
        assert!(e.starts_with(&p.display().to_string()), "{e}");
        // Arrays of different lengths are refused, not truncated.
        write_job_with_bed(&p, &meta(), &output(), &bed()).unwrap();
        {
            let f = File::open_rw(&p).unwrap();
            let g = f.group("final_state").unwrap();
            g.unlink("vy").unwrap();
            put_f64s(&g, &s::FINAL_STATE_VY, &[1.0]).unwrap();
            digest::stamp(&f).unwrap();
        }
        let e = read_job_bed(&p).unwrap_err().to_string();
        assert!(e.contains("differ in length"), "{e}");
    }

    #[test]
    fn movie_frames_are_written_and_read_back_and_absent_ones_read_as_none() {
        let d = scratch("frames");
        let path = d.join("job.h5");
        let out = output();
        write_job(&path, &meta(), &out).unwrap();
        assert_eq!(read_job_frames(&path).unwrap(), out.frames);
        let m = out.frames.as_ref().unwrap();
        assert!(
            (m.q(1) - 0.3).abs() < 1e-7,
            "the frame's q is the job's q at sample 2"
        );
        let mut off = output();
        off.frames = None;
        write_job(&path, &meta(), &off).unwrap();
        assert_eq!(read_job_frames(&path).unwrap(), None);
        validate_job(&path, "abc").unwrap();
    }

    #[test]
    fn regimes_and_segregation_are_written_and_read_back() {
        let d = scratch("regimes");
        let p = d.join("j.h5");
        let mut out = output();
        out.regimes = Some(sediment_core::RegimeSeries {
            t: vec![0.0, 0.5, 1.0],
            q_creep: vec![0.1, 0.15, 0.2],
            q_saltation: vec![0.0, 0.05, 0.1],
            frac_rest: vec![1.0, 0.5, 0.5],
            frac_creep: vec![0.0, 0.4, 0.3],
            frac_saltation: vec![0.0, 0.1, 0.2],
            bed_surface: vec![3.0, 3.1, 3.2],
            top_hits: vec![0.0, 2.0, 0.0],
            q_creep_sat: 0.175,
            q_creep_sat_stderr: 0.01,
            q_saltation_sat: 0.075,
            q_saltation_sat_stderr: 0.02,
            pdf_min_velocity: f64::NAN,
            q_pdf_fast_sat: f64::NAN,
            top_hits_per_t0: 1.0,
            criterion: "test".into(),
            ..Default::default()
        });
        out.segregation = Some(sediment_core::SegregationSeries {
            t: vec![0.0, 0.5, 1.0],
            mean_height_large: vec![1.0, 1.2, 1.4],
            mean_height_small: vec![1.0, 1.0, 1.0],
            index: vec![0.0, 0.4, 0.8],
            index_sat: 0.6,
            index_sat_stderr: 0.1,
            index_transient_length: 0.5,
            definition: "test".into(),
        });
        write_job(&p, &meta(), &out).unwrap();
        validate_job(&p, "abc").unwrap();
        let r = read_job(&p).unwrap();
        assert_eq!(
            (r.q_creep_sat, r.q_saltation_sat, r.q_saltation_sat_stderr),
            (0.175, 0.075, 0.02)
        );
        assert_eq!((r.top_hits_per_t0, r.segregation_index_sat), (1.0, 0.6));
        // Off: NaN values, and the layout is still complete.
        write_job(&p, &meta(), &output()).unwrap();
        validate_job(&p, "abc").unwrap();
        let r = read_job(&p).unwrap();
        assert!(r.q_creep_sat.is_nan() && r.segregation_index_sat.is_nan());
    }

    #[test]
    fn job_file_round_trips_and_validates() {
        let d = scratch("roundtrip");
        let p = d.join("j.h5");
        write_job(&p, &meta(), &output()).unwrap();
        validate_job(&p, "abc").unwrap();
        let r = read_job(&p).unwrap();
        assert_eq!(r.meta, meta());
        assert_eq!(r.flux_q, vec![0.1, 0.2, 0.3]);
        assert_eq!(r.q_sat, 0.25);
        assert_eq!(r.pdf, vec![0.375, 0.625]);
        // One overflow in 3 samples of 60 grains.
        assert_eq!(r.pdf_outside, 1.0 / 180.0);
        assert_eq!(r.stop, output().stop);
        assert!(r.stop.converged());
        assert_eq!(read_job_stop(&p).unwrap(), output().stop);
        assert_eq!(r.stationarity, output().stationarity);
        assert_eq!(
            std::fs::read_dir(&d).unwrap().count(),
            1,
            "no temporary left"
        );
    }

    #[test]
    fn a_job_file_without_the_stationarity_test_validates_and_reads_none() {
        let d = scratch("no-stationarity");
        let p = d.join("j.h5");
        let mut out = output();
        out.stationarity = None;
        write_job(&p, &meta(), &out).unwrap();
        validate_job(&p, "abc").unwrap();
        let f = File::open(&p).unwrap();
        assert!(f
            .group(s::STATIONARITY.path)
            .unwrap()
            .attr_names()
            .unwrap()
            .is_empty());
        assert_eq!(read_job(&p).unwrap().stationarity, None);
    }

    #[test]
    fn stale_hash_and_truncation_are_rejected() {
        let d = scratch("invalid");
        let p = d.join("j.h5");
        write_job(&p, &meta(), &output()).unwrap();
        let e = validate_job(&p, "other").unwrap_err().to_string();
        assert!(e.contains("params_hash"), "{e}");
        let bytes = std::fs::read(&p).unwrap();
        std::fs::write(&p, &bytes[..bytes.len() / 2]).unwrap();
        assert!(validate_job(&p, "abc").is_err());
        std::fs::write(&p, b"").unwrap();
        assert!(validate_job(&p, "abc").is_err());
    }

    #[test]
    fn a_job_file_without_its_stop_record_is_rejected() {
        // What a file written before the stop record existed looks like.
        let d = scratch("nostop");
        let p = d.join("j.h5");
        write_job(&p, &meta(), &output()).unwrap();
        File::open_rw(&p).unwrap().unlink("stop").unwrap();
        let e = validate_job(&p, "abc").unwrap_err().to_string();
        assert!(e.contains("group `stop` is missing"), "{e}");
    }

    #[test]
    fn rewriting_gives_an_identical_dump() {
        let d = scratch("dump");
        let (a, b) = (d.join("a.h5"), d.join("b.h5"));
        write_job(&a, &meta(), &output()).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(1100));
        let mut m = meta();
        m.wall_seconds = 99.0;
        write_job(&b, &m, &output()).unwrap();
        assert_ne!(dump(&a, &[]).unwrap(), dump(&b, &[]).unwrap());
        assert_eq!(
            dump(&a, &["wall_seconds"]).unwrap(),
            dump(&b, &["wall_seconds"]).unwrap()
        );
        assert!(dump(&a, &[])
            .unwrap()
            .iter()
            .any(|l| l.starts_with("/pdf/density [2, 2]")));
    }
}
