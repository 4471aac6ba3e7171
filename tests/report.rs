//! `sweep report DIR`: the page parses as HTML, holds every figure of `sweep plot` and
//! every fitted law of the summary with its parameters, errors, χ²_red and range, refers
//! to nothing outside itself, and renders in a real headless browser (Debian's Chromium,
//! where it is installed: `scripts/test.sh` installs it and sets `SEDIMENT_REQUIRE_BROWSER`,
//! so there a missing browser fails; elsewhere the browser part skips with a message on
//! stderr). Bad input (no summary, another sweep's summary, a report that
//! cannot be written) gives a one-line error and leaves no half-written page.

#[path = "support.rs"]
mod support;
use scraper::{Html, Selector};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use support::*;
use sweep::report::html::pm;

/// A tiny sweep with enough log points for every law (the cubic needs five) and a fit
/// range on one law, run and aggregated into `dir/out`.
fn aggregated(dir: &Path, name: &str) -> PathBuf {
    let text = tiny_def(name, 2.0, &[1.0, 2.0, 3.0, 4.0, 6.0, 8.0], &[0.5, 1.0], 1).replace(
        r#""log": {"u_star""#,
        r#""log": {"fits": {"power": {"u_star_min": 2}}, "u_star""#,
    );
    let out = run_definition(dir, name, &text, "out");
    ok(sweep().arg("aggregate").arg(&out));
    out
}

/// Standard base64 back to bytes (the page's encoder is checked against RFC 4648 in its
/// own tests; this is the reader's side).
fn decode_base64(text: &str) -> Vec<u8> {
    let value = |c: u8| -> u32 {
        match c {
            b'A'..=b'Z' => (c - b'A') as u32,
            b'a'..=b'z' => (c - b'a' + 26) as u32,
            b'0'..=b'9' => (c - b'0' + 52) as u32,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        }
    };
    let mut out = Vec::new();
    for chunk in text.as_bytes().chunks(4) {
        let pad = chunk.iter().filter(|&&c| c == b'=').count();
        let n = chunk
            .iter()
            .map(|&c| if c == b'=' { 0 } else { value(c) })
            .fold(0u32, |n, v| (n << 6) | v);
        let bytes = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        out.extend_from_slice(&bytes[..3 - pad]);
    }
    out
}

/// Frames of a GIF, decoded.
fn gif_frames(bytes: &[u8]) -> usize {
    let mut d = gif::DecodeOptions::new().read_info(bytes).unwrap();
    let mut n = 0;
    while d.read_next_frame().unwrap().is_some() {
        n += 1;
    }
    n
}

fn sel(s: &str) -> Selector {
    Selector::parse(s).unwrap()
}

fn text_of(e: scraper::ElementRef) -> String {
    e.text().collect::<String>()
}

#[test]
fn the_report_holds_every_figure_and_fit_and_nothing_from_outside() {
    let d = scratch("report");
    let out = aggregated(&d, "tiny");
    let printed = ok(sweep().arg("report").arg(&out));
    let path = out.join("report.html");
    assert!(printed.contains(&path.display().to_string()), "{printed}");
    let page = std::fs::read_to_string(&path).unwrap();
    let doc = Html::parse_document(&page);
    assert!(doc.errors.is_empty(), "HTML parse errors: {:?}", doc.errors);

    // The Regimes section names the saltation height its onsets were read at: the jobs'
    // own `observe.regimes.saltation_height` (the tiny sweep spells 1, not the default 2).
    assert!(
        page.contains("<code>observe.regimes.saltation_height</code> = 1."),
        "the Regimes section does not name the saltation height"
    );

    // Every figure `sweep plot` writes is inlined as SVG, each in its own <figure>.
    let svgs: Vec<String> = files(&out.join("plots"))
        .into_iter()
        .filter_map(|f| f.strip_suffix(".svg").map(str::to_string))
        .collect();
    assert!(svgs.len() >= 10, "{svgs:?}");
    for stem in &svgs {
        let fig = doc
            .select(&sel(&format!("figure[id=\"fig-{stem}\"]")))
            .next()
            .unwrap_or_else(|| panic!("figure {stem} missing"));
        assert_eq!(fig.select(&sel("svg")).count(), 1, "{stem}");
        assert!(
            fig.select(&sel("svg text")).count() > 3,
            "{stem} has no labels"
        );
    }
    assert_eq!(doc.select(&sel("figure svg")).count(), svgs.len());

    // Every fitted law of the summary, with each parameter ± error, χ²_red and range.
    let summary = sweep::store::read_summary(&out.join("summary.h5")).unwrap();
    assert!(summary.fits.len() >= 6, "{:?}", summary.fits);
    // One fits table per ensemble, in the summary's order.
    let tables: Vec<Vec<Vec<String>>> = doc
        .select(&sel("table.fits"))
        .map(|t| {
            t.select(&sel("tbody tr"))
                .map(|tr| tr.select(&sel("td")).map(text_of).collect())
                .collect()
        })
        .collect();
    assert_eq!(tables.len(), summary.ensembles.len());
    assert_eq!(
        tables.iter().map(Vec::len).sum::<usize>(),
        summary.fits.len()
    );
    for f in &summary.fits {
        let k = summary
            .ensembles
            .iter()
            .position(|e| e.label == f.ensemble)
            .unwrap();
        let row = tables[k]
            .iter()
            .find(|r| r[0] == f.law && r[1] == f.formula)
            .unwrap_or_else(|| panic!("fit {} {} missing", f.ensemble, f.law));
        for (p, (v, e)) in f.params.iter().zip(f.values.iter().zip(&f.stderr)) {
            let want = format!("{p} = {}", pm(*v, *e));
            assert!(row[2].contains(&want), "{want} not in {row:?}");
        }
        assert_eq!(row[3], sweep::report::html::num(f.chi2_red));
        // The last column says why a fit is no result, empty where it is one.
        assert_eq!(Some(row[7].as_str()), f.flag.as_deref(), "{row:?}");
        assert!(
            row[6].starts_with(&format!("{} (u* ", f.n_points)),
            "{row:?}"
        );
    }
    let rows = &tables[0];
    // The definition's range is recorded and shown: power fitted over u* >= 2 only.
    let power = summary
        .fits
        .iter()
        .find(|f| f.ensemble == "log" && f.law == "power")
        .unwrap();
    assert_eq!(
        (power.requested_u_star_min, power.n_points, power.u_star_min),
        (2.0, 5, 2.0)
    );
    assert!(power.requested_u_star_max.is_infinite());
    assert!(rows.iter().any(|r| r[0] == "power" && r[5] == "u* >= 2"));
    assert!(rows.iter().any(|r| r[0] == "quadratic" && r[5] == "all u*"));
    // The figures name the range in the legend, and the log-log one has the symmetric-log
    // q axis that draws the zero and negative sub-threshold means (u* = 1, 2 here).
    let loglog = doc
        .select(&sel("figure[id=\"fig-flux_law_log_loglog\"]"))
        .next()
        .unwrap();
    let labels: Vec<String> = loglog
        .select(&sel("text"))
        .map(|t| text_of(t).trim().to_string())
        .collect();
    assert!(labels.iter().any(|t| t == "power (u* >= 2)"), "{labels:?}");
    assert!(
        labels.iter().any(|t| t.contains("linear below")),
        "{labels:?}"
    );
    let log = &summary.ensembles[0];
    if log.q_mean.iter().any(|&q| q <= 0.0) {
        // A log axis could not show this point; the symmetric-log axis reaches below zero.
        assert!(labels.iter().any(|t| t == "0"), "{labels:?}");
        assert!(labels.iter().any(|t| t.starts_with('-')), "{labels:?}");
    }

    // The ensemble table has a column per per-u* dataset of the summary, a row per u*.
    let headers: Vec<String> = doc
        .select(&sel("table.ensemble thead th"))
        .map(text_of)
        .collect();
    for h in [
        "u*",
        "q_mean ± sem",
        "n_seeds",
        "transient_mean",
        "t_stop_mean",
        "n_runs",
    ] {
        assert!(
            headers.iter().any(|x| x == h),
            "column {h} missing: {headers:?}"
        );
    }
    assert_eq!(doc.select(&sel("table.ensemble tbody tr")).count(), 8);
    // The job table: every job, its state and wall time; provenance and fingerprint.
    let jobs: Vec<String> = doc
        .select(&sel("table.jobs tbody tr"))
        .map(text_of)
        .collect();
    assert_eq!(jobs.len(), 8);
    assert!(jobs.iter().all(|j| j.contains("done")), "{jobs:?}");
    assert!(page.contains(&summary.fingerprint));
    assert!(page.contains(&summary.jobs.git_commit[0]));
    assert!(page.contains(&format!(">{}<", summary.jobs.engine_version[0])));

    // The first screen names each profile's reading of docs/model.md's open choices.
    let facts = doc.select(&sel("dl.facts")).next().map(text_of).unwrap();
    assert!(facts.contains("κ = 0.4 (the natural log)"), "{facts}");
    assert!(
        facts.contains("quadratic drag, C_D ρ_f/ρ_p = 0.0667"),
        "{facts}"
    );
    assert!(facts.contains("parabolic profile"), "{facts}");

    // Every clip of movies.h5 is on the page as a looping GIF of its frames.
    let clips = sweep::store::movies::read_movies(&out.join("movies.h5")).unwrap();
    assert!(!clips.is_empty(), "the tiny sweep's jobs keep frames");
    let imgs: Vec<_> = doc.select(&sel("figure.movie img")).collect();
    assert_eq!(imgs.len(), clips.len());
    for (img, clip) in imgs.iter().zip(&clips) {
        let src = img.value().attr("src").unwrap();
        let data = src
            .strip_prefix("data:image/gif;base64,")
            .unwrap_or_else(|| panic!("not an inline GIF: {:.40}", src));
        let gif = decode_base64(data);
        assert!(gif.starts_with(b"GIF89a"), "{:?}", &gif[..6]);
        assert_eq!(gif_frames(&gif), clip.frames.len(), "{}", clip.group());
    }
    let ids: Vec<&str> = doc
        .select(&sel("figure.movie"))
        .filter_map(|f| f.value().attr("id"))
        .collect();
    assert_eq!(ids.len(), clips.len(), "{ids:?}");

    // Nothing outside the page: no URL, no src but the GIFs' data URIs, no stylesheet
    // link, no script.
    assert!(!page.contains("http://") && !page.contains("https://"));
    assert_eq!(
        doc.select(&sel("script, link, iframe, object, embed"))
            .count(),
        0
    );
    for e in doc.select(&sel("[src]")) {
        let src = e.value().attr("src").unwrap();
        assert!(
            src.starts_with("data:image/gif;base64,"),
            "outside src {:.60}",
            src
        );
    }
    for a in doc.select(&sel("[href]")) {
        let href = a.value().attr("href").unwrap();
        assert!(href.starts_with('#'), "outside link {href}");
        let target = format!("[id=\"{}\"]", &href[1..]);
        assert_eq!(doc.select(&sel(&target)).count(), 1, "dangling {href}");
    }
    assert!(
        !files(&out).iter().any(|f| f.contains(".tmp-")),
        "a temporary is left"
    );

    // Runs of 2 t0 end before the burst rule's default settle time of 5 t0: no job has a
    // sample to look for bursts in, so no burst figure, and the page says why.
    let bursts = doc.select(&sel("h2#bursts + p.note")).next().map(text_of);
    assert!(
        bursts
            .as_deref()
            .is_some_and(|t| t.starts_with("No burst figure: no job is intermittent")),
        "{bursts:?}"
    );
    assert!(!out.join("plots/bursts.svg").exists());

    // A definition without `bed_age`: no Bed age section, link or figure.
    assert_eq!(
        doc.select(&sel("#bed-age, a[href=\"#bed-age\"]")).count(),
        0
    );
    assert!(!svgs.iter().any(|s| s.starts_with("bed_age_")), "{svgs:?}");
    assert!(summary.bed_age.is_none());

    browser_renders(&path, &d);
}

#[test]
fn bursts_are_found_stored_and_drawn_under_the_definitions_rule() {
    // k = 1 so that the noise of these 3 t0 runs has bursts; settle 0.5 leaves 25 samples.
    let d = scratch("report-bursts");
    let text = tiny_def("bursty", 3.0, &[1.0, 2.0, 8.0], &[], 2).replacen(
        '{',
        r#"{"bursts": {"k": 1, "settle": 0.5}, "#,
        1,
    );
    let out = run_definition(&d, "bursty", &text, "out");
    let table = ok(sweep().arg("aggregate").arg(&out));
    let line = table
        .lines()
        .find(|l| {
            l.starts_with(
                "bursts (q > max(0.02, median + 1 s) after t = 0.5 t0 from rest, gaps < 1 t0 joined): ",
            )
        })
        .unwrap_or_else(|| panic!("no burst line in:\n{table}"));
    assert!(
        line.contains(" of 6 jobs")
            && line.contains("; rate per t0 and burst flux (l0²/t0) at u* "),
        "{line}"
    );
    // Beside each mean rate, the pooled count and considered time, then the burst flux.
    assert!(line.contains(" t0), flux "), "{line}");

    let s = sweep::store::read_summary(&out.join("summary.h5")).unwrap();
    let b = s.bursts.as_ref().expect("burst tables");
    assert_eq!(
        (b.k, b.q_floor, b.settle, b.merge_gap),
        (1.0, 0.02, 0.5, 1.0)
    );
    assert_eq!(b.waiting_edges.len(), 25);
    let j = &b.jobs;
    assert_eq!(j.count.len(), 6);
    assert!(j.count.iter().any(|&c| c > 0), "no burst at k = 1: {j:?}");
    for k in 0..6 {
        assert!(
            j.threshold[k].is_finite() && j.threshold[k] >= 0.02,
            "{j:?}"
        );
        // Joined runs take their dips with them, so bursts may fill more than half.
        assert!((0.0..=1.0).contains(&j.time_fraction[k]), "{j:?}");
        // The considered samples, counted here from the job file itself: the 25 of 0.1 t0
        // after t = 0.5, from the first at or below the job's threshold on.
        let r = sweep::store::read_job(&out.join("jobs").join(format!("{}.h5", s.jobs.job_id[k])))
            .unwrap();
        let after: Vec<f64> = (0..r.flux.t.len())
            .filter(|&i| r.flux.t[i] > 0.5)
            .map(|i| r.flux.q[i])
            .collect();
        assert_eq!(after.len(), 25);
        let rest = after.iter().position(|&q| q <= j.threshold[k]).unwrap();
        let considered = &after[rest..];
        let time = considered.len() as f64 * 0.1;
        assert!((j.rate[k] * time - j.count[k] as f64).abs() < 1e-9, "{j:?}");
        assert!((j.time[k] - time).abs() < 1e-9, "{j:?}");
        // Intermittent: at rest (q <= q_floor) in at least half the considered samples.
        let moving = considered.iter().filter(|&&q| q > 0.02).count();
        assert_eq!(
            j.intermittent[k],
            u64::from(2 * moving <= considered.len()),
            "job {k}"
        );
        assert_eq!(j.mean_duration[k].is_nan(), j.count[k] == 0, "{j:?}");
        // The burst flux: defined wherever a sample is considered, 0 without bursts, and
        // no more than every positive sample of the job would carry over that time.
        let positive: f64 = considered.iter().map(|q| q.max(0.0) * 0.1).sum::<f64>() / time;
        assert!(
            j.burst_flux[k] >= 0.0 && j.burst_flux[k] <= positive + 1e-12,
            "{j:?}"
        );
        assert_eq!(j.burst_flux[k] == 0.0, j.count[k] == 0, "{j:?}");
    }
    let (e, p) = (&s.ensembles[0], &b.ensembles[0]);
    let bins = b.waiting_edges.len() - 1;
    for i in 0..e.u_star.len() {
        let at: Vec<usize> = (0..6)
            .filter(|&k| s.jobs.u_star[k] == e.u_star[i] && j.intermittent[k] == 1)
            .collect();
        if at.is_empty() {
            assert_eq!(p.n_intermittent[i], 0);
            continue;
        }
        assert_eq!(p.n_intermittent[i], at.len() as u64);
        assert_eq!(p.count[i], at.iter().map(|&k| j.count[k]).sum::<u64>());
        // The pooled time: the intermittent seeds' considered time, summed.
        let time: f64 = at.iter().map(|&k| j.time[k]).sum();
        assert!((p.time[i] - time).abs() < 1e-9, "{p:?}");
        let mean = at.iter().map(|&k| j.rate[k]).sum::<f64>() / at.len() as f64;
        assert!((p.rate_mean[i] - mean).abs() < 1e-12, "{p:?}");
        // The burst flux over the same seeds, every one of them known.
        assert_eq!(p.burst_flux_n[i], at.len() as u64);
        let flux = at.iter().map(|&k| j.burst_flux[k]).sum::<f64>() / at.len() as f64;
        assert!((p.burst_flux_mean[i] - flux).abs() < 1e-12, "{p:?}");
        let waits: u64 = at.iter().map(|&k| j.count[k].saturating_sub(1)).sum();
        let hist = &p.waiting_hist[i * bins..(i + 1) * bins];
        assert_eq!(hist.iter().sum::<f64>(), waits as f64, "{p:?}");
    }

    // The figure, in `sweep plot`'s output and on the page with the rule under it.
    ok(sweep().arg("report").arg(&out));
    assert!(out.join("plots/bursts.svg").exists() && out.join("plots/bursts.png").exists());
    let page = Html::parse_document(&std::fs::read_to_string(out.join("report.html")).unwrap());
    let fig = page
        .select(&sel("h2#bursts + figure#fig-bursts"))
        .next()
        .expect("the burst figure under its heading");
    let labels: Vec<String> = fig.select(&sel("text")).map(text_of).collect();
    assert!(
        labels.iter().any(|t| t.contains("burst rate"))
            && labels.iter().any(|t| t.contains("flux carried by bursts")),
        "{labels:?}"
    );
    // No share of the net flux anywhere: it is undefined where the bed rests.
    assert!(!labels.iter().any(|t| t.contains("share")), "{labels:?}");
    let reading = page
        .select(&sel("figure#fig-bursts + p.note"))
        .next()
        .map(text_of)
        .unwrap();
    assert!(
        reading.contains("k = 1, q_floor = 0.02") && reading.contains("after t = 0.5 t0"),
        "{reading}"
    );
    assert_eq!(page.select(&sel("figure[id=\"fig-bursts\"]")).count(), 1);
}

/// Renders the page in headless Chromium: its DOM after load holds the sections and the
/// figures, and a screenshot is a non-blank image. Without Chromium: fails where
/// `SEDIMENT_REQUIRE_BROWSER` is set (`scripts/test.sh`, which installs it), else skips,
/// saying so on stderr (the harness shows a passing test's stderr with `--nocapture` only,
/// but never swallows a failure).
fn browser_renders(page: &Path, scratch: &Path) {
    let Some(chromium) = ["/usr/bin/chromium", "/usr/bin/chromium-browser"]
        .iter()
        .map(PathBuf::from)
        .find(|p| p.is_file())
    else {
        assert!(
            std::env::var_os("SEDIMENT_REQUIRE_BROWSER").is_none(),
            "no /usr/bin/chromium, and SEDIMENT_REQUIRE_BROWSER is set: scripts/test.sh \
             installs it with apt; the browser check may not be skipped here"
        );
        eprintln!(
            "SKIPPED browser check: no /usr/bin/chromium (scripts/test.sh installs it with apt)"
        );
        return;
    };
    let url = format!("file://{}", page.canonicalize().unwrap().display());
    let shot = scratch.join("report.png");
    let profile = scratch.join("chromium-profile");
    let base = |cmd: &mut Command| {
        cmd.args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--hide-scrollbars",
        ])
        .arg(format!("--user-data-dir={}", profile.display()));
    };
    let mut dom = Command::new(&chromium);
    base(&mut dom);
    dom.arg("--dump-dom").arg(&url);
    let dom = String::from_utf8(within(dom, Duration::from_secs(120))).unwrap();
    for needle in ["Fitted laws", "Ensembles", "<svg", "flux_law_log_loglog"] {
        assert!(dom.contains(needle), "rendered DOM lacks {needle}");
    }
    let mut png = Command::new(&chromium);
    base(&mut png);
    png.arg("--window-size=1200,3000")
        .arg(format!("--screenshot={}", shot.display()))
        .arg(&url);
    within(png, Duration::from_secs(120));
    let img = image::open(&shot).expect("chromium wrote a PNG").to_rgb8();
    assert_eq!(img.dimensions(), (1200, 3000));
    let dark = img
        .pixels()
        .filter(|p| p.0.iter().all(|&c| c < 128))
        .count();
    assert!(
        dark > 10_000,
        "the screenshot is nearly blank ({dark} dark pixels)"
    );
}

/// Runs `cmd` to completion within `limit` and returns its stdout; panics on failure.
fn within(mut cmd: Command, limit: Duration) -> Vec<u8> {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("chromium starts");
    let mut stdout = child.stdout.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut buf = Vec::new();
        std::io::Read::read_to_end(&mut stdout, &mut buf).map(|_| buf)
    });
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            assert!(status.success(), "{cmd:?} failed: {status}");
            return reader.join().unwrap().unwrap();
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("{cmd:?} did not finish in {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

#[test]
fn bad_input_gives_one_line_and_no_half_written_page() {
    let d = scratch("report-bad");
    let a = aggregated(&mkdir(d.join("a")), "alpha");
    let b = aggregated(&mkdir(d.join("b")), "beta");
    let report = a.join("report.html");

    // No summary.
    let summary = a.join("summary.h5");
    let kept = d.join("alpha-summary.h5");
    std::fs::rename(&summary, &kept).unwrap();
    let e = fails(sweep().arg("report").arg(&a));
    assert!(
        e.contains("no summary") && e.contains("sweep aggregate"),
        "{e}"
    );
    assert!(!report.exists());

    // Another sweep's summary.
    std::fs::copy(b.join("summary.h5"), &summary).unwrap();
    let e = fails(sweep().arg("report").arg(&a));
    assert!(e.contains("stale") && e.contains("sweep aggregate"), "{e}");
    assert!(!report.exists());
    std::fs::rename(&kept, &summary).unwrap();

    // A report that cannot be written: something in the way of report.html (as root,
    // which ignores permission bits), and a read-only directory where that is enforced.
    std::fs::create_dir(&report).unwrap();
    let e = fails(sweep().arg("report").arg(&a));
    assert!(e.contains("report.html"), "{e}");
    assert!(report.is_dir());
    assert!(
        !files(&a).iter().any(|f| f.contains(".tmp-")),
        "{:?}",
        files(&a)
    );
    std::fs::remove_dir(&report).unwrap();
    read_only_directory_is_refused(&a);

    ok(sweep().arg("report").arg(&a));
    assert!(report.is_file());
}

fn read_only_directory_is_refused(dir: &Path) {
    use std::os::unix::fs::PermissionsExt;
    let set = |mode| std::fs::set_permissions(dir, std::fs::Permissions::from_mode(mode)).unwrap();
    set(0o555);
    let probe = dir.join("probe");
    if std::fs::write(&probe, b"").is_ok() {
        std::fs::remove_file(&probe).unwrap();
        set(0o755);
        eprintln!("SKIPPED read-only directory case: permission bits are not enforced (root)");
        return;
    }
    let e = fails(sweep().arg("report").arg(dir));
    set(0o755);
    assert!(e.contains("report.html"), "{e}");
    assert!(!dir.join("report.html").exists());
}

fn mkdir(p: PathBuf) -> PathBuf {
    std::fs::create_dir_all(&p).unwrap();
    p
}

#[test]
fn a_directory_without_job_files_is_reported_from_its_summary_alone() {
    // The committed form of a results directory: summary.h5 and sweep.json, no jobs/.
    let d = scratch("report-published");
    let out = aggregated(&d, "published");
    let full = std::fs::read_to_string({
        ok(sweep().arg("report").arg(&out));
        out.join("report.html")
    })
    .unwrap();
    std::fs::rename(out.join("jobs"), d.join("jobs-kept")).unwrap();
    std::fs::remove_file(out.join("report.html")).unwrap();
    ok(sweep().arg("report").arg(&out));
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    let states = |p: &str| {
        Html::parse_document(p)
            .select(&sel("span[class^=state-]"))
            .map(text_of)
            .collect::<Vec<_>>()
    };
    assert_eq!(
        states(&page),
        states(&full),
        "every job done, as with its files"
    );
    assert!(states(&page).iter().all(|s| s == "done"));
    assert_eq!(page.matches("<svg").count(), full.matches("<svg").count());
    let movies = |p: &str| p.matches("data:image/gif;base64,").count();
    assert!(movies(&full) > 0);
    assert_eq!(
        movies(&page),
        movies(&full),
        "the movies come from movies.h5"
    );

    // A summary that lacks a job cannot be trusted there: no files to aggregate again.
    std::fs::rename(d.join("jobs-kept"), out.join("jobs")).unwrap();
    let one = job_files(&out).into_iter().next().unwrap();
    std::fs::remove_file(&one).unwrap();
    ok(sweep().arg("aggregate").arg(&out));
    std::fs::remove_dir_all(out.join("jobs")).unwrap();
    let e = fails(sweep().arg("report").arg(&out));
    assert!(e.contains("no job files"), "{e}");
}

#[test]
fn a_pdf_range_that_misses_samples_is_reported_with_its_share() {
    // Grains dragged at u* = 20 run faster than 0.5 l0/t0; the bed at u* = 0.1, far below
    // the threshold, does not (at u* = 1 and 0.5 a seed's top grains did, 2–4 % of the
    // samples).
    let d = scratch("report-pdf-range");
    let text = tiny_def("narrow", 2.0, &[0.1, 20.0], &[], 1).replace(
        r#""v_min": -2, "v_max": 18"#,
        r#""v_min": -0.5, "v_max": 0.5"#,
    );
    let out = run_definition(&d, "narrow", &text, "out");
    let table = ok(sweep().arg("aggregate").arg(&out));
    let warning = table
        .lines()
        .find(|l| l.starts_with("warning: the PDF range [-0.5, 0.5]"))
        .unwrap_or_else(|| panic!("no PDF range warning in:\n{table}"));
    assert!(warning.contains("u* = 20 ("), "{warning}");
    assert!(!warning.contains("u* = 0.1 ("), "{warning}");
    let summary = sweep::store::read_summary(&out.join("summary.h5")).unwrap();
    let outside = &summary.ensembles[0].pdf_outside;
    assert!(outside[1] > 0.01 && outside[1] <= 1.0, "{outside:?}");
    ok(sweep().arg("report").arg(&out));
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(
        page.contains("misses more than 1 % of the samples"),
        "no warning in the report"
    );
    assert!(page.contains("pdf_outside"), "no column in the report");

    // The tests' usual range (-2 … 18) holds every sample of the bed at rest: no warning.
    let wide = run_definition(&d, "wide", &tiny_def("wide", 2.0, &[1.0], &[], 1), "wide");
    let table = ok(sweep().arg("aggregate").arg(&wide));
    assert!(!table.contains("warning: the PDF range"), "{table}");
}

#[test]
fn a_one_at_a_time_sweep_reports_each_choice_beside_the_base() {
    let d = scratch("report-sensitivity");
    let text = tiny_def("sens", 2.0, &[1.0, 2.0, 3.0, 4.0, 5.0, 20.0], &[], 1).replace(
        r#""profiles": {"log""#,
        r#""vary_mode": "one_at_a_time", "vary": {"drag.cd_rho": [0.0667, 0.2]},
           "profiles": {"log""#,
    );
    let out = run_definition(&d, "sens", &text, "out");
    ok(sweep().arg("aggregate").arg(&out));
    let summary = sweep::store::read_summary(&out.join("summary.h5")).unwrap();
    // 0.0667 is the base's own value: two ensembles, not three.
    let labels: Vec<&str> = summary
        .headline
        .iter()
        .map(|r| r.ensemble.as_str())
        .collect();
    assert_eq!(labels, ["log", "log;drag.cd_rho=0.2"]);
    use sweep::store::headline_col as col;
    for (r, e) in summary.headline.iter().zip(&summary.ensembles) {
        let q = |u: f64| e.q_mean[e.u_star.iter().position(|&x| x == u).unwrap()];
        assert_eq!(r.values[col::Q_LOW + 1], q(5.0), "{}", r.ensemble);
        assert_eq!(r.values[col::Q_HIGH + 1], q(20.0), "{}", r.ensemble);
        assert_eq!(r.values[col::Q_RATIO], q(20.0) / q(5.0), "{}", r.ensemble);
    }
    ok(sweep().arg("report").arg(&out));
    let page = Html::parse_document(&std::fs::read_to_string(out.join("report.html")).unwrap());
    let rows: Vec<String> = page
        .select(&sel("table.headline tbody tr td:first-child"))
        .map(text_of)
        .collect();
    assert_eq!(rows, labels);
    assert_eq!(
        page.select(&sel("#headline ~ figure#fig-sensitivity_log"))
            .count(),
        1
    );
    assert!(out.join("plots/sensitivity_log.svg").exists());
}
