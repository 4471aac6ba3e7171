//! Reading a job file: validation against the schema (or the legacy layout), what
//! aggregation needs ([`read_job`]), and the single groups other commands read (the final
//! bed, movie frames, a split's series, the stop record, the series the windows of bed age
//! read). Owns nothing of writing.

use super::{legacy, JobMeta, JobRecord};
use crate::store::record_io::read_record;
use crate::store::schema::{self, job as s};
use crate::store::{
    digest, get_f64, get_f64_matrix, get_f64s, get_matrix, get_str, get_u64, get_u64s, h5,
    open_verified, validate_layout, StoreError,
};
use hdf5::File;
use sediment_core::{
    BedGrain, BedState, MovieFrames, RegimeSeries, SplitCriterion, Stationarity, StopReason,
    StopRecord,
};
use std::path::Path;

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

/// A job file's per-sample flux split under one criterion: the sample instants and
/// q_creep, q_saltation at each (empty where the observer was off or the split has no
/// series).
pub struct SplitSeries {
    /// Sample instants (t0).
    pub t: Vec<f64>,
    /// Flux of resting and creeping grains per sample (l0²/t0).
    pub q_creep: Vec<f64>,
    /// Flux of saltating grains per sample (l0²/t0).
    pub q_saltation: Vec<f64>,
}

/// Reads a job file's per-sample flux split under criterion `c`.
pub fn read_job_split_series(path: &Path, c: SplitCriterion) -> Result<SplitSeries, StoreError> {
    let file = open_verified(path)?;
    let regimes = read_regimes(&file).map_err(h5(path))?;
    let split = regimes.split(c);
    Ok(SplitSeries {
        t: regimes.t.clone(),
        q_creep: split.q_creep.clone(),
        q_saltation: split.q_saltation.clone(),
    })
}

/// Reads a job file's regimes and every split in full, per-sample series included,
/// whichever layout the file has (the legacy one too).
pub fn read_job_regimes(path: &Path) -> Result<RegimeSeries, StoreError> {
    let file = open_verified(path)?;
    read_regimes(&file).map_err(h5(path))
}

/// The regimes and every split, from the layout the file has.
fn read_regimes(file: &File) -> hdf5::Result<RegimeSeries> {
    if legacy::is_legacy(file) {
        return legacy::read_regimes(file);
    }
    let mut r: RegimeSeries = read_record(file, &s::REGIMES)?;
    for c in SplitCriterion::ALL {
        *r.split_mut(c) = read_record(file, s::split_group(c))?;
    }
    Ok(r)
}

/// Mean of the samples `v` taken at `t` ≥ `start` (NaN: none, or `start` NaN).
fn steady_mean(t: &[f64], v: &[f64], start: f64) -> f64 {
    let kept: Vec<f64> = t
        .iter()
        .zip(v)
        .filter(|(t, _)| **t >= start)
        .map(|(_, v)| *v)
        .collect();
    if kept.is_empty() {
        return f64::NAN;
    }
    kept.iter().sum::<f64>() / kept.len() as f64
}

/// `r` without its per-sample series: what aggregation keeps of every job.
fn steady_only(mut r: RegimeSeries) -> RegimeSeries {
    r.t = Vec::new();
    r.bed_surface = Vec::new();
    r.top_hits = Vec::new();
    for c in SplitCriterion::ALL {
        let s = r.split_mut(c);
        for v in [
            &mut s.q_creep,
            &mut s.q_saltation,
            &mut s.frac_rest,
            &mut s.frac_creep,
            &mut s.frac_saltation,
        ] {
            *v = Vec::new();
        }
    }
    r
}

/// A job file's series by sample time that the windows of bed age read
/// ([`crate::analyze::bed_age`]): q, the segregation index and the bed surface, each with
/// its own sample instants, and the grains' area and the box width from the final bed.
/// What a file lacks (an observer off, a file older than `final_state`) is empty or NaN.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AgeSeries {
    /// Sample instants of q (`flux/t`, t0).
    pub t: Vec<f64>,
    /// q per sample (`flux/q`).
    pub q: Vec<f64>,
    /// Sample instants of the segregation index (`segregation/t`).
    pub segregation_t: Vec<f64>,
    /// The segregation index per sample (`segregation/index`).
    pub segregation: Vec<f64>,
    /// Sample instants of the regimes (`regimes/t`).
    pub bed_t: Vec<f64>,
    /// The bed surface per sample (`regimes/bed_surface`, l0).
    pub bed_surface: Vec<f64>,
    /// Σ π r² over the grains of `final_state/radius` (NaN: no final bed).
    pub grain_area: f64,
    /// `final_state/width` (NaN: no final bed).
    pub width: f64,
}

/// Reads what the windows of bed age need from a job file ([`AgeSeries`]), whichever
/// layout it has.
pub fn read_job_age_series(path: &Path) -> Result<AgeSeries, StoreError> {
    let file = open_verified(path)?;
    let read = || -> hdf5::Result<AgeSeries> {
        let flux = file.group(s::FLUX.path)?;
        let (segregation_t, segregation) = match file.group(s::SEGREGATION.path) {
            Ok(g) => (
                get_f64s(&g, &s::SEGREGATION_T)?,
                get_f64s(&g, &s::SEGREGATION_INDEX)?,
            ),
            Err(_) => (Vec::new(), Vec::new()),
        };
        let regimes = read_regimes(&file)?;
        let (grain_area, width) = match file.group(s::FINAL_STATE.path) {
            Ok(g) if g.dataset(s::FINAL_STATE_RADIUS.name).is_ok() => {
                let r = get_f64s(&g, &s::FINAL_STATE_RADIUS)?;
                let area = std::f64::consts::PI * r.iter().map(|r| r * r).sum::<f64>();
                (area, get_f64(&g, &s::FINAL_STATE_WIDTH)?)
            }
            _ => (f64::NAN, f64::NAN),
        };
        Ok(AgeSeries {
            t: get_f64s(&flux, &s::FLUX_T)?,
            q: get_f64s(&flux, &s::FLUX_Q)?,
            segregation_t,
            segregation,
            bed_t: regimes.t,
            bed_surface: regimes.bed_surface,
            grain_area,
            width,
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
    let layout = if legacy::is_legacy(&file) {
        legacy::legacy_job_file()
    } else {
        schema::JOB_FILE
    };
    validate_layout(&file, layout).map_err(invalid)?;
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
        let pdf = file.group(s::PDF.path)?;
        let pdf_edges = get_f64s(&pdf, &s::PDF_EDGES)?;
        let (pdf_by_height, _) = get_f64_matrix(&pdf, &s::PDF_DENSITY)?;
        let segregation = file.group(s::SEGREGATION.path)?;
        let meta = read_meta(&file)?;
        let outside = get_u64(&pdf, &s::PDF_UNDERFLOW)? + get_u64(&pdf, &s::PDF_OVERFLOW)?;
        let grain_samples = get_u64(&pdf, &s::PDF_SAMPLES)? * meta.n_grains;
        let profiles = file.group(s::PROFILES.path)?;
        let grain_stress = match file.group(s::GRAIN_STRESS.path) {
            Ok(_) => Some(read_record(&file, &s::GRAIN_STRESS)?),
            Err(_) => None,
        };
        let fluid = match file.group(s::FLUID.path) {
            Ok(_) => Some(read_record(&file, &s::FLUID)?),
            Err(_) => None,
        };
        let regimes = read_regimes(&file)?;
        let transient_length = get_f64(&steady, &s::STEADY_TRANSIENT_LENGTH)?;
        Ok(JobRecord {
            fluid,
            bed_surface_steady: steady_mean(&regimes.t, &regimes.bed_surface, transient_length),
            regimes: steady_only(regimes),
            profile_y_edges: get_f64s(&profiles, &s::PROFILES_Y_EDGES)?,
            pdf_height_edges: get_f64s(&pdf, &s::PDF_HEIGHT_EDGES)?,
            segregation_index_sat: get_f64(&segregation, &s::SEGREGATION_INDEX_SAT)?,
            segregation_index_sat_stderr: get_f64(&segregation, &s::SEGREGATION_INDEX_SAT_STDERR)?,
            grain_stress,
            meta,
            q_sat: get_f64(&steady, &s::STEADY_Q_SAT)?,
            q_sat_stderr: get_f64(&steady, &s::STEADY_Q_SAT_STDERR)?,
            transient_length,
            stop: read_stop(&file)?,
            stationarity: read_stationarity(&file)?,
            flux: read_record(&file, &s::FLUX)?,
            pdf: sum_rows(&pdf_by_height, pdf_edges.len().saturating_sub(1)),
            pdf_by_height,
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
mod steady_mean_tests {
    use super::steady_mean;

    #[test]
    fn the_steady_mean_keeps_the_samples_from_the_transients_end() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let v = [10.0, 1.0, 2.0, 3.0];
        assert_eq!(steady_mean(&t, &v, 1.0), 2.0);
        assert_eq!(steady_mean(&t, &v, 0.0), 4.0);
        assert!(steady_mean(&t, &v, 3.5).is_nan(), "no steady sample");
        assert!(steady_mean(&t, &v, f64::NAN).is_nan(), "no steady part");
    }
}
