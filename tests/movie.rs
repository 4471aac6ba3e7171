//! `sweep movie` end to end: the replay reproduces the stored q(t) bit for bit, the GIF
//! decodes with the frames and size it claims, the XYZ parses back to the simulated
//! positions, and bad input is a one-line error naming the option with nothing left behind.

#[path = "support.rs"]
mod support;
use std::path::{Path, PathBuf};
use support::*;
use sweep::movie::render::FrameData;
use sweep::movie::replay;

/// A tiny job (6 × 8 box, two layers, 3 t0, samples every 0.1): a second or so.
fn tiny_job(d: &Path, name: &str, extra: &[&str]) -> PathBuf {
    let out = d.join(name);
    ok(sweep()
        .args(["single", "--profile", "log", "--u-star", "6", "--seed", "3"])
        .args([
            "--t-end",
            "3",
            "--set",
            "box.width=6",
            "--set",
            "box.height=8",
        ])
        .args([
            "--set",
            "grains.init.layers=2",
            "--set",
            "collision.t_c=1e-4",
        ])
        .args(extra)
        .arg("--out")
        .arg(&out));
    out
}

/// Decodes a GIF: (frames, width, height) from the file itself.
fn decode_gif(path: &Path) -> (usize, u16, u16) {
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::Indexed);
    let mut dec = opts
        .read_info(std::fs::File::open(path).unwrap())
        .expect("a GIF header");
    let (w, h) = (dec.width(), dec.height());
    let mut n = 0;
    while let Some(f) = dec.read_next_frame().expect("a decodable frame") {
        assert_eq!((f.width, f.height), (w, h), "every frame is full size");
        assert_eq!(f.buffer.len(), w as usize * h as usize);
        n += 1;
    }
    (n, w, h)
}

/// The frames the library's replay produces for the same request.
fn replayed_frames(job: &Path, from: f64, to: f64, every: f64) -> (Vec<FrameData>, Vec<f64>) {
    let stored = replay::load(job).unwrap();
    let sched = replay::schedule(&stored, Some(from), Some(to), Some(every)).unwrap();
    let mut frames = Vec::new();
    let check = replay::run(&stored, sched, |f| {
        frames.push(f.clone());
        Ok(())
    })
    .unwrap();
    (frames, check.q_replayed)
}

#[test]
fn replayed_q_at_the_frame_instants_equals_the_stored_q_bit_for_bit() {
    let d = scratch("movie-q");
    let job = tiny_job(&d, "job.h5", &[]);
    let (frames, q) = replayed_frames(&job, 0.5, 2.5, 0.2);
    assert_eq!(frames.len(), 11);
    let stored = sweep::store::read_job(&job).unwrap();
    for (k, f) in frames.iter().enumerate() {
        let i = 5 + 2 * k;
        assert_eq!(
            f.t.to_bits(),
            stored.flux.t[i].to_bits(),
            "frame {k} instant"
        );
        assert_eq!(
            q[k].to_bits(),
            stored.flux.q[i].to_bits(),
            "frame {k} (t = {}): replayed q {} against stored {}",
            f.t,
            q[k],
            stored.flux.q[i]
        );
    }
    // Grains move: the check is not of a bed at rest, whose q would match trivially.
    assert!(stored.flux.q[25].abs() > 1e-3, "q = {}", stored.flux.q[25]);
    // The regimes observer is on by default: every frame has classes and a bed surface.
    assert!(frames
        .iter()
        .all(|f| f.bed_surface.is_some() && f.grains.iter().all(|g| g.class.is_some())));
    // And the command reports the same check.
    let text = ok(sweep()
        .arg("movie")
        .arg(&job)
        .args(["--from", "0.5", "--to", "2.5", "--every", "0.2", "--out"])
        .arg(d.join("m.gif")));
    assert!(text.contains("bit-identical at 11/11"), "{text}");
    assert!(text.contains("max |Δq| = 0e0"), "{text}");
    assert!(
        !text.contains("note:"),
        "same build, no provenance note: {text}"
    );
}

#[test]
fn gif_decodes_with_the_stated_frames_and_size_and_xyz_parses_back() {
    let d = scratch("movie-files");
    let job = tiny_job(&d, "job.h5", &[]);
    let (gif, xyz) = (d.join("m.gif"), d.join("m.xyz"));
    let text = ok(sweep()
        .arg("movie")
        .arg(&job)
        .args([
            "--from", "1", "--to", "2", "--fps", "20", "--color", "regime",
        ])
        .arg("--out")
        .arg(&gif)
        .arg("--xyz")
        .arg(&xyz));
    // "11 frames, t = 1 … 2 t0, W×H px → …"
    let head = text.lines().next().unwrap();
    let n: usize = head.split_whitespace().next().unwrap().parse().unwrap();
    let size = head
        .split(", ")
        .nth(2)
        .unwrap()
        .trim_end_matches(" px")
        .to_string();
    let size = size.split(" px").next().unwrap();
    let (w, h) = size.split_once('×').unwrap();
    let (w, h): (u16, u16) = (w.parse().unwrap(), h.parse().unwrap());
    assert_eq!(n, 11, "{head}");
    assert_eq!(decode_gif(&gif), (n, w, h), "{head}");

    let (frames, _) = replayed_frames(&job, 1.0, 2.0, 0.1);
    let text = std::fs::read_to_string(&xyz).unwrap();
    let mut lines = text.lines();
    for f in &frames {
        let count: usize = lines.next().unwrap().parse().unwrap();
        assert_eq!(count, f.grains.len());
        let header = lines.next().unwrap();
        assert!(
            header.starts_with("Lattice=\"6 0 0 0 8 0 0 0 1\" "),
            "{header}"
        );
        assert!(
            header.contains("Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3:class:S:1"),
            "{header}"
        );
        assert!(header.contains(&format!("Time={}", f.t)), "{header}");
        for g in &f.grains {
            let cols: Vec<&str> = lines.next().unwrap().split_whitespace().collect();
            assert_eq!(cols.len(), 9, "species, pos ×3, radius, velo ×3, class");
            let num = |i: usize| cols[i].parse::<f64>().unwrap();
            assert_eq!(num(1).to_bits(), g.x.to_bits());
            assert_eq!(num(2).to_bits(), g.y.to_bits());
            assert_eq!(num(3), 0.0);
            assert_eq!(num(4).to_bits(), g.radius.to_bits());
            assert_eq!(num(5).to_bits(), g.vx.to_bits());
            assert_eq!(num(6).to_bits(), g.vy.to_bits());
            assert_eq!(cols[8], g.class.unwrap().name());
        }
    }
    assert!(lines.next().is_none(), "nothing after the last frame");
    assert_eq!(files(&d), ["job.h5", "m.gif", "m.xyz"]);
}

#[test]
fn single_movie_and_a_job_of_a_results_directory_are_drawn() {
    let d = scratch("movie-single");
    let gif = d.join("run.gif");
    let job = tiny_job(&d, "run.h5", &["--movie", gif.to_str().unwrap()]);
    // The whole run, a frame per sample: t = 0, 0.1, …, 3.
    assert_eq!(decode_gif(&gif).0, 31);
    assert!(job.is_file());

    let def = write(&d, "def.json", &tiny_def("m", 1.0, &[6.0], &[], 1));
    let out = d.join("out");
    ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&out)
        .args(["--threads", "1"]));
    let h5 = job_files(&out).pop().unwrap();
    let id = h5.file_stem().unwrap().to_str().unwrap().to_string();
    let dir_gif = d.join("dir.gif");
    ok(sweep()
        .arg("movie")
        .arg(&out)
        .args(["--job", &id, "--every", "0.5", "--out"])
        .arg(&dir_gif));
    assert_eq!(decode_gif(&dir_gif).0, 3, "t = 0, 0.5, 1");
    let msg = fails(
        sweep()
            .arg("movie")
            .arg(&out)
            .arg("--out")
            .arg(d.join("x.gif")),
    );
    assert!(msg.contains("--job"), "{msg}");
}

/// Runs a refused `sweep movie` and checks that the directory holds only `keep` after it.
fn refused(d: &Path, args: &[&str], keep: &[&str]) -> String {
    let msg = fails(
        sweep()
            .arg("movie")
            .args(args)
            .arg("--out")
            .arg(d.join("m.gif"))
            .arg("--xyz")
            .arg(d.join("m.xyz")),
    );
    assert_eq!(files(d), keep, "{msg}");
    msg
}

#[test]
fn bad_input_names_the_option_and_leaves_no_output() {
    let d = scratch("movie-bad");
    let job = tiny_job(&d, "job.h5", &[]);
    let j = job.to_str().unwrap();
    let keep = ["job.h5"];
    let msg = refused(&d, &[j, "--from", "2", "--to", "1"], &keep);
    assert!(msg.contains("--from 2 is after --to 1"), "{msg}");
    let msg = refused(&d, &[j, "--to", "7"], &keep);
    assert!(
        msg.contains("--to 7") && msg.contains("outside the run (0 … 3 t0)"),
        "{msg}"
    );
    let msg = refused(&d, &[j, "--from", "-1"], &keep);
    assert!(
        msg.contains("--from -1") && msg.contains("outside the run"),
        "{msg}"
    );
    let msg = refused(&d, &[j, "--color", "rainbow"], &keep);
    assert!(
        msg.contains("--color") && msg.contains("size, regime, speed"),
        "{msg}"
    );
    let msg = refused(&d, &[j, "--every", "0.15"], &keep);
    assert!(
        msg.contains("--every 0.15") && msg.contains("sample interval 0.1"),
        "{msg}"
    );
    let msg = refused(&d, &[j, "--fps", "0"], &keep);
    assert!(msg.contains("--fps 0"), "{msg}");

    // Regime colours need the regimes observer.
    let plain = tiny_job(&d, "plain.h5", &["--set", "observe.regimes=null"]);
    let msg = refused(
        &d,
        &[plain.to_str().unwrap(), "--color", "regime"],
        &["job.h5", "plain.h5"],
    );
    assert!(
        msg.contains("--color regime") && msg.contains("observe.regimes"),
        "{msg}"
    );

    // A job file of an older layout: one without the `stop` group (added after the first
    // layout) is refused by name before anything is written.
    let old = d.join("old.h5");
    std::fs::copy(&job, &old).unwrap();
    edit_h5(&old, |f| f.unlink("stop").unwrap());
    let msg = refused(
        &d,
        &[old.to_str().unwrap()],
        &["job.h5", "old.h5", "plain.h5"],
    );
    assert!(
        msg.contains("not a job file of this layout") && msg.contains("`stop`"),
        "{msg}"
    );
}

#[test]
fn movie_help_has_examples() {
    let text = ok(sweep().args(["movie", "--help"]));
    assert!(
        text.contains("Examples") && text.contains("--xyz"),
        "{text}"
    );
}
