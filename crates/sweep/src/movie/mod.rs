//! `sweep movie`: a stored job replayed from its scenario and drawn as an animated GIF (and
//! optionally an extended-XYZ trajectory), checked against the job's stored q(t).
//!
//! The stages: [`replay`] (the job file, the frame schedule, the engine stepped to each
//! frame, the q check), [`render`] (a frame to palette indices), [`text`] (glyphs),
//! [`gif`] and [`xyz`] (the two output formats). This module validates the request, runs
//! them and writes both outputs under temporary names, renamed only when everything
//! succeeded ([`crate::atomic`]), so a failure leaves no output behind.

pub mod clip;
pub mod gif;
pub mod render;
pub mod replay;
pub mod text;
pub mod xyz;

use crate::atomic;
use crate::execute::runner::GIT_COMMIT;
use render::{ColorMode, Layout, Renderer};
use sediment_core::SimError;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use thiserror::Error;

/// Why a movie could not be made.
#[derive(Debug, Error)]
pub enum MovieError {
    /// A bad option or an unusable job: the message names the option and its allowed range.
    #[error("{0}")]
    Input(String),
    /// The job file is not of this build's layout (older, or damaged).
    #[error("JOB.h5 {path}: not a job file of this layout ({reason}); an older file must be rerun with this build")]
    Layout {
        /// The job file.
        path: PathBuf,
        /// What the layout check found.
        reason: String,
    },
    /// The engine refused or failed during the replay.
    #[error("replay: {0}")]
    Sim(#[from] SimError),
    /// Writing an output failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
}

/// Frames per second allowed (GIF delays are whole hundredths of a second).
pub const FPS_RANGE: std::ops::RangeInclusive<u32> = 1..=100;

/// A validated `sweep movie` request.
#[derive(Debug, Clone)]
pub struct MovieRequest {
    /// The job file to replay.
    pub job: PathBuf,
    /// First frame instant (t0) [default 0].
    pub from: Option<f64>,
    /// Last frame instant (t0) [default the end of the run].
    pub to: Option<f64>,
    /// Simulated time between frames (t0) [default the job's sample interval].
    pub every: Option<f64>,
    /// Frames per second of the GIF.
    pub fps: u32,
    /// Grain colours.
    pub color: ColorMode,
    /// The GIF to write.
    pub out: PathBuf,
    /// The extended-XYZ trajectory to write, if asked for.
    pub xyz: Option<PathBuf>,
}

impl MovieRequest {
    /// Checks what can be checked without the job file: `--fps`, `--color`, the outputs.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        job: PathBuf,
        from: Option<f64>,
        to: Option<f64>,
        every: Option<f64>,
        fps: u32,
        color: &str,
        out: PathBuf,
        xyz: Option<PathBuf>,
    ) -> Result<Self, MovieError> {
        let color = ColorMode::parse(color).ok_or_else(|| {
            MovieError::Input(format!(
                "--color {color:?}: unknown colour mode; allowed: {}",
                ColorMode::ALLOWED
            ))
        })?;
        if !FPS_RANGE.contains(&fps) {
            return Err(MovieError::Input(format!(
                "--fps {fps}: allowed {} … {}",
                FPS_RANGE.start(),
                FPS_RANGE.end()
            )));
        }
        for (opt, p) in [("--out", Some(&out)), ("--xyz", xyz.as_ref())] {
            let Some(p) = p else { continue };
            if p.is_dir() {
                return Err(MovieError::Input(format!(
                    "{opt} {}: is a directory; name the file to write",
                    p.display()
                )));
            }
            if let Some(dir) = p.parent().filter(|d| !d.as_os_str().is_empty()) {
                if !dir.is_dir() {
                    return Err(MovieError::Input(format!(
                        "{opt} {}: directory {} does not exist",
                        p.display(),
                        dir.display()
                    )));
                }
            }
        }
        if xyz.as_ref() == Some(&out) {
            return Err(MovieError::Input(format!(
                "--xyz {}: the same file as --out",
                out.display()
            )));
        }
        Ok(MovieRequest {
            job,
            from,
            to,
            every,
            fps,
            color,
            out,
            xyz,
        })
    }
}

/// What a movie took and found.
#[derive(Debug, Clone)]
pub struct MovieReport {
    /// Frames written.
    pub frames: usize,
    /// Instants of the first and last frame (t0).
    pub t_first: f64,
    /// See `t_first`.
    pub t_last: f64,
    /// Image size (px).
    pub size: (usize, usize),
    /// The replay's check against the stored q(t).
    pub check: replay::ReplayCheck,
    /// Wall time drawing and encoding the frames (GIF and XYZ).
    pub render: Duration,
    /// Wall time of the whole command, replay included.
    pub total: Duration,
    /// The job's `git_commit` when it differs from this build's.
    pub other_commit: Option<String>,
    /// The outputs.
    pub out: PathBuf,
    /// See `out`.
    pub xyz: Option<PathBuf>,
}

impl std::fmt::Display for MovieReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let c = &self.check;
        writeln!(
            f,
            "{} frames, t = {} … {} t0, {}×{} px → {}{}",
            self.frames,
            self.t_first,
            self.t_last,
            self.size.0,
            self.size.1,
            self.out.display(),
            self.xyz
                .as_ref()
                .map(|x| format!(" and {}", x.display()))
                .unwrap_or_default()
        )?;
        writeln!(
            f,
            "replay check: q at the {} frame instants against the stored q(t): max |Δq| = {:e}, bit-identical at {}/{}",
            c.frames, c.max_abs_diff, c.identical, c.frames
        )?;
        if let Some(commit) = &self.other_commit {
            writeln!(
                f,
                "note: the job was made by build {commit}, this is {GIT_COMMIT}: the replay may differ from the stored run"
            )?;
        }
        writeln!(
            f,
            "render {:.2} s (drawing and encoding), total {:.2} s (replay included)",
            self.render.as_secs_f64(),
            self.total.as_secs_f64()
        )
    }
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> MovieError + '_ {
    move |source| MovieError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Makes the movie: validates the request against the job, replays it, writes the GIF
/// (and the XYZ) atomically.
pub fn run(req: &MovieRequest) -> Result<MovieReport, MovieError> {
    let started = Instant::now();
    let job = replay::load(&req.job)?;
    let sched = replay::schedule(&job, req.from, req.to, req.every)?;
    let s = &job.scenario;
    if req.color == ColorMode::Regime && !replay::has_regimes(s) {
        return Err(MovieError::Input(format!(
            "--color regime: the job ran without the regimes observer (observe.regimes); allowed for it: size, speed ({})",
            req.job.display()
        )));
    }
    let layout = Layout::new(s.domain.width, s.domain.height);
    let radii: Vec<f64> = sediment_core::Simulation::new(s)?
        .grains()
        .grains
        .iter()
        .map(|g| g.radius)
        .collect();
    let large_radius = render::large_radius(&radii);
    let mut renderer = Renderer::new(layout, req.color, s, &radii);
    let (w, h) = renderer.size();
    let mut render_time = Duration::ZERO;
    let mut frames = (0usize, f64::NAN, f64::NAN);

    let mut body = |gif_path: &Path,
                    xyz_path: Option<&Path>|
     -> Result<replay::ReplayCheck, MovieError> {
        let mut gif = gif::GifWriter::create(gif_path, w, h, req.fps).map_err(io_err(gif_path))?;
        let mut xyz = match xyz_path {
            Some(p) => Some((BufWriter::new(File::create(p).map_err(io_err(p))?), p)),
            None => None,
        };
        let check = replay::run(&job, sched, |f| {
            let t0 = Instant::now();
            gif.frame(renderer.render(f)).map_err(io_err(gif_path))?;
            if let Some((x, p)) = &mut xyz {
                xyz::write_frame(x, f, layout.width_l0, layout.height_l0, large_radius)
                    .map_err(io_err(p))?;
            }
            render_time += t0.elapsed();
            if frames.0 == 0 {
                frames.1 = f.t;
            }
            frames.0 += 1;
            frames.2 = f.t;
            Ok(())
        })?;
        let t0 = Instant::now();
        gif.finish().map_err(io_err(gif_path))?;
        if let Some((mut x, p)) = xyz {
            x.flush().map_err(io_err(p))?;
            x.into_inner()
                .map_err(|e| io_err(p)(e.into_error()))?
                .sync_all()
                .map_err(io_err(p))?;
        }
        render_time += t0.elapsed();
        Ok(check)
    };
    // write_with's closures return (): the check travels out through this slot.
    let mut check = None;
    let mut write = |gif_tmp: &Path, xyz_tmp: Option<&Path>| -> Result<(), MovieError> {
        check = Some(body(gif_tmp, xyz_tmp)?);
        Ok(())
    };
    atomic::write_with(&req.out, |gif_tmp| match &req.xyz {
        Some(xyz_out) => atomic::write_with(xyz_out, |xyz_tmp| write(gif_tmp, Some(xyz_tmp))),
        None => write(gif_tmp, None),
    })?;
    let check = check.expect("a successful write ran the replay");
    Ok(MovieReport {
        frames: frames.0,
        t_first: frames.1,
        t_last: frames.2,
        size: (w, h),
        check,
        render: render_time,
        total: started.elapsed(),
        other_commit: (job.git_commit != GIT_COMMIT).then(|| job.git_commit.clone()),
        out: req.out.clone(),
        xyz: req.xyz.clone(),
    })
}

impl From<std::io::Error> for MovieError {
    fn from(source: std::io::Error) -> Self {
        MovieError::Io {
            path: PathBuf::new(),
            source,
        }
    }
}
