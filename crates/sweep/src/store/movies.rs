//! `movies.h5`: the movie clips of a sweep, each a job's kept frames
//! ([`sediment_core::frames`]) with the ensemble, u* and reason it was chosen for.
//!
//! Written by `sweep aggregate` from the job files ([`crate::analyze::movies`] picks the
//! clips), read by `sweep report`, which draws them. A committed results directory keeps
//! this file and no job files, so its report still shows the motion. Object names come
//! from [`schema::movies`] and the job file's `frames` objects.

use super::job_file::{get_frames, put_frames};
use super::schema::{self, movies as s};
use super::{
    create_file, get_f64, get_str, get_u64, h5, new_group, put_f64, put_str, put_u64,
    validate_layout, StoreError,
};
use crate::atomic;
use hdf5::Group;
use sediment_core::MovieFrames;
use std::path::Path;

/// One clip: a job's frames and why they are shown.
#[derive(Debug, Clone, PartialEq)]
pub struct MovieClip {
    /// Ensemble label.
    pub ensemble: String,
    /// Shear velocity.
    pub u_star: f64,
    /// Why this u* (`lowest moving u*`, `saltation onset`, `largest u*`).
    pub reason: String,
    /// The job the frames come from.
    pub job_id: String,
    /// Its replica index.
    pub seed_index: u32,
    /// Its scenario, canonical JSON.
    pub scenario_json: String,
    /// The frames.
    pub frames: MovieFrames,
}

impl MovieClip {
    /// The clip's group name: unique per ensemble and u*.
    pub fn group(&self) -> String {
        format!("{}@u{}", super::group_name(&self.ensemble), self.u_star)
    }
}

/// Writes `movies.h5` atomically (an empty file, when there is no clip, is not written
/// and an old one is removed: a report never shows clips of another aggregation).
pub fn write_movies(path: &Path, clips: &[MovieClip]) -> Result<(), StoreError> {
    if clips.is_empty() {
        return match std::fs::remove_file(path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(StoreError::Io {
                path: path.to_path_buf(),
                error: e,
            }),
            _ => Ok(()),
        };
    }
    atomic::write_with(path, |tmp| -> Result<(), StoreError> {
        let file = create_file(tmp).map_err(h5(path))?;
        let parent = new_group(&file, s::CLIPS_PARENT).map_err(h5(path))?;
        for c in clips {
            write_clip(&parent, c).map_err(h5(path))?;
        }
        super::digest::stamp(&file).map_err(h5(path))?;
        file.close().map_err(h5(path))
    })
}

fn write_clip(parent: &Group, c: &MovieClip) -> hdf5::Result<()> {
    let g = new_group(parent, &c.group())?;
    put_str(&g, &s::ENSEMBLE, &c.ensemble)?;
    put_f64(&g, &s::U_STAR, c.u_star)?;
    put_str(&g, &s::REASON, &c.reason)?;
    put_str(&g, &s::JOB_ID, &c.job_id)?;
    put_u64(&g, &s::SEED_INDEX, u64::from(c.seed_index))?;
    put_str(&g, &s::SCENARIO_JSON, &c.scenario_json)?;
    put_frames(&g, &c.frames)
}

/// Reads every clip of `movies.h5` (none if the file does not exist), after checking it
/// against [`schema::MOVIES_FILE`].
pub fn read_movies(path: &Path) -> Result<Vec<MovieClip>, StoreError> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let file = super::open_verified(path)?;
    validate_layout(&file, schema::MOVIES_FILE).map_err(|reason| StoreError::Invalid {
        path: path.to_path_buf(),
        reason,
    })?;
    let read = || -> hdf5::Result<Vec<MovieClip>> {
        let parent = file.group(s::CLIPS_PARENT)?;
        let mut clips = Vec::new();
        for name in parent.member_names()? {
            clips.push(read_clip(&parent.group(&name)?)?);
        }
        clips.sort_by(|a, b| {
            (&a.ensemble, a.u_star)
                .partial_cmp(&(&b.ensemble, b.u_star))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        Ok(clips)
    };
    read().map_err(h5(path))
}

fn read_clip(g: &Group) -> hdf5::Result<MovieClip> {
    Ok(MovieClip {
        ensemble: get_str(g, &s::ENSEMBLE)?,
        u_star: get_f64(g, &s::U_STAR)?,
        reason: get_str(g, &s::REASON)?,
        job_id: get_str(g, &s::JOB_ID)?,
        seed_index: get_u64(g, &s::SEED_INDEX)? as u32,
        scenario_json: get_str(g, &s::SCENARIO_JSON)?,
        frames: get_frames(g)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::job_file::tests::scratch;

    fn clip(u: f64) -> MovieClip {
        MovieClip {
            ensemble: "log;box.width=16".into(),
            u_star: u,
            reason: "largest u*".into(),
            job_id: "0123456789abcdef".into(),
            seed_index: 0,
            scenario_json: "{}".into(),
            frames: MovieFrames {
                t: vec![1.0, 1.1],
                sample: vec![10, 11],
                width: 4.0,
                radius: vec![0.25, 0.5, 0.25],
                x: vec![0.5, 1.5, 2.5, 0.6, 1.6, 2.6],
                y: vec![1.0, 2.0, 3.0, 1.1, 2.1, 3.1],
                u: vec![0.0, 1.0, 2.0, 0.0, 1.5, 2.5],
                class: vec![0, 1, 3, 0, 2, 3],
                bed_surface: vec![1.5, 1.6],
                criterion: "hop".into(),
            },
        }
    }

    #[test]
    fn clips_round_trip_and_hold_only_the_declared_objects() {
        let dir = scratch("movies");
        let path = dir.join("movies.h5");
        let clips = vec![clip(2.0), clip(10.0)];
        write_movies(&path, &clips).unwrap();
        assert_eq!(read_movies(&path).unwrap(), clips);
        let objects = crate::store::objects(&path).unwrap();
        for (group, name, _) in &objects {
            let g = schema::find_group(schema::MOVIES_FILE, group);
            let g = g.unwrap_or_else(|| panic!("undeclared group {group}"));
            assert!(
                g.datasets.iter().chain(g.attrs).any(|o| o.name == name),
                "undeclared {group}/{name}"
            );
        }
        // No clip: no file, and an old one is gone.
        write_movies(&path, &[]).unwrap();
        assert!(!path.exists());
        assert!(read_movies(&path).unwrap().is_empty());
    }
}
