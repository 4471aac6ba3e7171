//! Progress display: indicatif bars on a terminal (an overall bar with jobs done/total,
//! ETA and events/s, and one line per running job with its simulated time), plain log
//! lines otherwise.
//!
//! Owns everything printed while jobs run. It is fed by the runner (job started,
//! finished, failed) and by the jobs' tick callbacks; it never decides anything. The ETA
//! is the cost model's ([`crate::define::cost`]): every job's projection, scaled by the
//! measured ratio over the jobs finished and the simulated time of the running ones.

use crate::define::cost::{self, Eta, Standing};
use crate::execute::job::Tick;
use crate::output;
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Interval between heartbeat lines in plain mode.
const HEARTBEAT: Duration = Duration::from_secs(30);

/// What the ETA knows of one job to run: its projection and where it ended.
#[derive(Debug, Clone, Copy)]
pub struct Planned {
    /// Projected job seconds of the whole job ([`cost::projected`]).
    pub projected: f64,
    /// The job's `run.t_end` (t0).
    pub t_end: f64,
    /// Simulated time it resumes from (t0), 0 for a fresh job.
    pub t_start: f64,
}

impl Planned {
    /// The projected job seconds of the part of the job this run does.
    pub fn share(&self) -> f64 {
        self.projected * (1.0 - self.t_start / self.t_end).max(0.0)
    }
}

/// Shared progress state of a sweep run.
pub struct Progress {
    mode: Mode,
    started: Instant,
    total: u64,
    threads: usize,
    done: AtomicU64,
    events: AtomicU64,
    running: Mutex<BTreeMap<usize, Running>>,
    plan: Vec<Planned>,
    /// Per planned job: job seconds of this session once it ended (failed: `None` too,
    /// and left out of the ETA).
    ended: Mutex<Vec<Option<Ended>>>,
    last_heartbeat: Mutex<Instant>,
}

#[derive(Debug, Clone, Copy)]
enum Ended {
    Done { seconds: f64 },
    Failed,
}

enum Mode {
    Bars {
        multi: MultiProgress,
        overall: ProgressBar,
    },
    Plain,
}

struct Running {
    label: String,
    tick: Option<Tick>,
    base_events: Option<u64>,
    bar: Option<ProgressBar>,
    started: Instant,
}

/// Whether stdout is a terminal (bars) or not (plain lines).
pub fn interactive() -> bool {
    std::io::stdout().is_terminal()
}

impl Progress {
    /// Progress for the jobs of `plan`, to run now on `threads` workers.
    pub fn new(plan: Vec<Planned>, threads: usize, interactive: bool) -> Self {
        let total = plan.len();
        let mode = if interactive {
            let multi = MultiProgress::with_draw_target(ProgressDrawTarget::stdout());
            let overall = multi.add(ProgressBar::new(total as u64));
            overall.set_style(
                ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:30.cyan/blue}] {pos}/{len} jobs  {msg}",
                )
                .expect("template is valid")
                .progress_chars("=> "),
            );
            overall.enable_steady_tick(Duration::from_millis(500));
            Mode::Bars { multi, overall }
        } else {
            Mode::Plain
        };
        Progress {
            mode,
            started: Instant::now(),
            total: total as u64,
            threads,
            done: AtomicU64::new(0),
            events: AtomicU64::new(0),
            running: Mutex::new(BTreeMap::new()),
            ended: Mutex::new(vec![None; total]),
            plan,
            last_heartbeat: Mutex::new(Instant::now()),
        }
    }

    /// The cost model's remaining wall time of the jobs of this run.
    fn eta(&self) -> String {
        let ended = self.ended.lock().expect("progress lock").clone();
        let running = self.running.lock().expect("progress lock");
        let mut jobs = Vec::with_capacity(self.plan.len());
        for (k, p) in self.plan.iter().enumerate() {
            // This session's share of the job: from where it resumed to its end.
            let (proj, span) = (p.share(), p.t_end - p.t_start);
            let standing = match ended[k] {
                Some(Ended::Done { seconds }) => Standing::Done { seconds },
                Some(Ended::Failed) => continue,
                None => match running.get(&k).and_then(|r| r.tick.map(|t| (r, t))) {
                    Some((r, t)) => Standing::Partial {
                        t: t.sim_time - p.t_start,
                        seconds: r.started.elapsed().as_secs_f64(),
                    },
                    None => Standing::Pending,
                },
            };
            jobs.push((proj, span, standing));
        }
        drop(running);
        let eta = Eta::new(&jobs);
        if eta.correction == 1.0 && self.done.load(Ordering::Relaxed) == 0 {
            // Nothing measured yet: the table alone.
            return format!(
                "ETA ~{} (projected)",
                cost::human(eta.wall_seconds(self.threads))
            );
        }
        format!("ETA {}", cost::human(eta.wall_seconds(self.threads)))
    }

    /// Prints a line above the bars (or plainly).
    pub fn println(&self, line: &str) {
        match &self.mode {
            Mode::Bars { multi, .. } => {
                let _ = multi.println(line);
            }
            Mode::Plain => output::line(line),
        }
    }

    /// A job has started.
    pub fn job_started(&self, index: usize, label: &str) {
        let bar = match &self.mode {
            Mode::Bars { multi, .. } => {
                let bar = multi.add(ProgressBar::new(1000));
                bar.set_style(
                    ProgressStyle::with_template("  {prefix:32} [{bar:20}] {msg}")
                        .expect("template is valid")
                        .progress_chars("=> "),
                );
                bar.set_prefix(label.to_string());
                Some(bar)
            }
            Mode::Plain => {
                output::line(&format!(
                    "[{}/{}] start {label}",
                    self.done.load(Ordering::Relaxed),
                    self.total
                ));
                None
            }
        };
        let running = Running {
            label: label.to_string(),
            tick: None,
            base_events: None,
            bar,
            started: Instant::now(),
        };
        self.running
            .lock()
            .expect("progress lock")
            .insert(index, running);
    }

    /// A running job reports where it stands.
    pub fn job_tick(&self, index: usize, tick: Tick) {
        let mut running = self.running.lock().expect("progress lock");
        if let Some(r) = running.get_mut(&index) {
            // Events of earlier sessions (a resumed job) do not count towards events/s.
            let base = *r.base_events.get_or_insert(tick.events);
            let before = r.tick.map_or(base, |t| t.events.max(base));
            self.events
                .fetch_add(tick.events.saturating_sub(before), Ordering::Relaxed);
            r.tick = Some(tick);
            if let Some(bar) = &r.bar {
                bar.set_position((tick.sim_time / tick.t_end * 1000.0) as u64);
                bar.set_message(format!("t = {:.1} / {}", tick.sim_time, tick.t_end));
            }
        }
        drop(running);
        self.refresh();
    }

    fn rate(&self) -> f64 {
        self.events.load(Ordering::Relaxed) as f64 / self.started.elapsed().as_secs_f64().max(1e-9)
    }

    fn refresh(&self) {
        match &self.mode {
            Mode::Bars { overall, .. } => {
                overall.set_message(format!("{}  {:.3e} events/s", self.eta(), self.rate()))
            }
            Mode::Plain => self.heartbeat(),
        }
    }

    fn heartbeat(&self) {
        let mut last = self.last_heartbeat.lock().expect("progress lock");
        if last.elapsed() < HEARTBEAT {
            return;
        }
        *last = Instant::now();
        let eta = self.eta();
        let running = self.running.lock().expect("progress lock");
        let jobs: Vec<String> = running
            .values()
            .map(|r| match r.tick {
                Some(t) => format!("{} t={:.1}/{}", r.label, t.sim_time, t.t_end),
                None => r.label.clone(),
            })
            .collect();
        output::line(&format!(
            "[{}/{}] {:.0} s elapsed, {eta}, {:.3e} events/s; running: {}",
            self.done.load(Ordering::Relaxed),
            self.total,
            self.started.elapsed().as_secs_f64(),
            self.rate(),
            jobs.join("; ")
        ));
    }

    fn remove(&self, index: usize, ended: Ended) {
        if let Some(e) = self.ended.lock().expect("progress lock").get_mut(index) {
            *e = Some(ended);
        }
        if let Some(r) = self.running.lock().expect("progress lock").remove(&index) {
            if let Some(bar) = r.bar {
                bar.finish_and_clear();
            }
        }
    }

    /// A job's file is written; `note` (e.g. how the adaptive stop rule ended it) is
    /// appended to the line.
    pub fn job_done(
        &self,
        index: usize,
        label: &str,
        wall_seconds: f64,
        events: u64,
        note: Option<&str>,
    ) {
        let seconds = self
            .running
            .lock()
            .expect("progress lock")
            .get(&index)
            .map_or(wall_seconds, |r| r.started.elapsed().as_secs_f64());
        self.remove(index, Ended::Done { seconds });
        let n = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Mode::Bars { overall, .. } = &self.mode {
            overall.inc(1);
        }
        let note = note.map(|t| format!(", {t}")).unwrap_or_default();
        self.println(&format!(
            "[{n}/{}] done  {label} ({wall_seconds:.1} s, {events} events{note})",
            self.total
        ));
    }

    /// A job failed.
    pub fn job_failed(&self, index: usize, label: &str, reason: &str) {
        self.remove(index, Ended::Failed);
        let n = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Mode::Bars { overall, .. } = &self.mode {
            overall.inc(1);
        }
        self.println(&format!(
            "[{n}/{}] FAILED {label}: {}",
            self.total,
            crate::one_line::flatten(reason)
        ));
    }

    /// Removes the bars.
    pub fn finish(&self) {
        if let Mode::Bars { overall, .. } = &self.mode {
            overall.finish_and_clear();
        }
    }
}
