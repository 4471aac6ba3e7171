//! docs/results.md and the README against the committed summaries: each headline figure
//! the pages quote (flux-law thresholds and exponents, q_sat at named points, the saltation
//! onsets, the thresholds) is read again from `results/NAME/summary.h5` and must print, at
//! the page's own precision, exactly as the page has it. So a rerun that moves a figure, or
//! an edit of a page that mistypes one, fails here instead of drifting apart. The README is
//! also scanned for every `a ± b` figure: one that no quote covers fails, so a new
//! unchecked number cannot slip into the front page.

use std::path::{Path, PathBuf};
use sweep::store::{self, Summary};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Where a quoted figure comes from in a summary: its value and its error.
enum Source {
    /// Parameter `param` of `law` fitted to `ensemble`.
    Fit(&'static str, &'static str, &'static str),
    /// The mean flux of `ensemble` at u*.
    Flux(&'static str, f64),
    /// The hop split's crossing of `ensemble`: `onset`, `all`, `onset_n`, `all_n`.
    Hop(&'static str, &'static str),
    /// A continuation branch's threshold (`thresholds` of summary.h5, e.g. `log;branch=up`):
    /// the mean of the seeds' crossings and its standard error.
    Threshold(&'static str),
    /// Where half the fresh beds of `ensemble` flow (a job's `q_sat` above the level given):
    /// the flowing share per u* from the summary's per-job columns, linear between the two
    /// grid points that bracket one half, with the binomial errors of both shares carried
    /// through (docs/results.md, *The threshold*).
    HalfFlowing(&'static str, f64),
    /// The window of bed age of `ensemble` at u* starting at the age given (`bed_age` of
    /// summary.h5): the mean over the seeds of their window means of q, and its standard
    /// error (docs/results.md, *The aging bed*).
    BedAge(&'static str, f64, f64),
    /// Parameter `param` of the decay form `form` fitted to the windows of `ensemble` at u*
    /// (`bed_age_fits`).
    BedAgeFit(&'static str, f64, &'static str, &'static str),
}

/// One figure of a page: the sweep, where it comes from, and the text quoted: `a ± b`, or
/// `a` alone where the page gives no error (then only the value is checked).
struct Quote {
    sweep: &'static str,
    source: Source,
    text: &'static str,
}

const QUOTES: &[Quote] = &[
    Quote {
        sweep: "log",
        source: Source::Fit("log", "quadratic_shifted", "u_t"),
        text: "1.3268 ± 0.0150",
    },
    Quote {
        sweep: "log",
        source: Source::Fit("log", "power", "n"),
        text: "1.3187 ± 0.0075",
    },
    Quote {
        sweep: "log",
        source: Source::Fit("log", "power", "u_t"),
        text: "1.2483 ± 0.0033",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Fit("parabolic", "cubic", "u_t"),
        text: "0.0940 ± 0.0015",
    },
    Quote {
        sweep: "log",
        source: Source::Flux("log", 3.0),
        text: "33.35 ± 0.26",
    },
    Quote {
        sweep: "log",
        source: Source::Flux("log", 5.0),
        text: "91.545 ± 0.099",
    },
    Quote {
        sweep: "log",
        source: Source::Flux("log", 20.0),
        text: "1042.2 ± 0.5",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "onset"),
        text: "3.372 ± 0.090",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "all"),
        text: "7.996 ± 0.095",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "onset_n"),
        text: "5.16 ± 0.13",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "all_n"),
        text: "14.645 ± 0.021",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "onset"),
        text: "0.3456 ± 0.0063",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "all"),
        text: "0.8681 ± 0.0054",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "onset_n"),
        text: "0.6656 ± 0.0061",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "all_n"),
        text: "1.9056 ± 0.0034",
    },
    Quote {
        sweep: "log",
        source: Source::Fit("log", "quadratic_shifted", "u_t"),
        text: "1.327 ± 0.015",
    },
    Quote {
        sweep: "log",
        source: Source::Flux("log", 1.5),
        text: "2.89 ± 0.23",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "onset"),
        text: "3.37 ± 0.09",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "onset"),
        text: "0.346 ± 0.006",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "onset_n"),
        text: "0.666 ± 0.006",
    },
    Quote {
        sweep: "log-base10",
        source: Source::Flux("log", 5.0),
        text: "45.79 ± 0.11",
    },
    Quote {
        sweep: "log-base10",
        source: Source::Flux("log", 20.0),
        text: "308.55 ± 0.21",
    },
    Quote {
        sweep: "log-base10",
        source: Source::Fit("log", "power", "n"),
        text: "1.052 ± 0.004",
    },
    Quote {
        sweep: "sensitivity-log",
        source: Source::Fit("log;fluid.kappa=0.921", "quadratic_shifted", "u_t"),
        text: "2.927 ± 0.064",
    },
    Quote {
        sweep: "sensitivity-log",
        source: Source::Fit("log;drag.cd_rho=0.65", "quadratic_shifted", "u_t"),
        text: "0.4190 ± 0.0011",
    },
    Quote {
        sweep: "sensitivity-log",
        source: Source::Flux("log;grains.init.layers=12", 5.0),
        text: "341.22 ± 0.41",
    },
    Quote {
        sweep: "sensitivity-log",
        source: Source::Flux("log;drag.cd_rho=0.65", 20.0),
        text: "983.62 ± 0.15",
    },
    Quote {
        sweep: "sensitivity-log",
        source: Source::Hop("log;fluid.y0=0.25", "onset"),
        text: "1.910 ± 0.052",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAge("log", 1.35, 400.0),
        text: "0.0032 ± 0.0032",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAge("log", 2.0, 0.0),
        text: "12.01 ± 0.18",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAge("log", 2.0, 400.0),
        text: "10.60 ± 0.70",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAge("parabolic", 0.15, 0.0),
        text: "7.22 ± 0.28",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAge("parabolic", 0.15, 400.0),
        text: "5.42 ± 0.11",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAge("parabolic", 0.2, 0.0),
        text: "13.42 ± 0.24",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAge("parabolic", 0.2, 400.0),
        text: "11.29 ± 0.74",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAgeFit("log", 1.35, "exponential", "q_inf"),
        text: "-0.44 ± 0.67",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAgeFit("log", 2.0, "exponential", "q_inf"),
        text: "10.56 ± 0.59",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAgeFit("log", 2.0, "exponential", "T"),
        text: "113 ± 112",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAgeFit("parabolic", 0.1, "exponential", "q_inf"),
        text: "-0.095 ± 0.052",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAgeFit("parabolic", 0.15, "exponential", "q_inf"),
        text: "5.32 ± 0.17",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAgeFit("parabolic", 0.2, "exponential", "q_inf"),
        text: "11.23 ± 0.63",
    },
    Quote {
        sweep: "bed-age-500",
        source: Source::BedAgeFit("parabolic", 0.2, "exponential", "T"),
        text: "103 ± 79",
    },
];

fn value(s: &Summary, source: &Source) -> (f64, f64) {
    let ensemble = |label: &str| {
        s.ensembles
            .iter()
            .find(|e| e.label == label)
            .unwrap_or_else(|| panic!("{}: no ensemble {label}", s.sweep_name))
    };
    match *source {
        Source::Fit(label, law, param) => {
            let f = s
                .fits
                .iter()
                .find(|f| f.ensemble == label && f.law == law)
                .unwrap_or_else(|| panic!("{}: no {law} fit of {label}", s.sweep_name));
            let k = f.params.iter().position(|p| p == param).unwrap();
            (f.values[k], f.stderr[k])
        }
        Source::Flux(label, u) => {
            let e = ensemble(label);
            let i = e.u_star.iter().position(|&x| x == u).unwrap();
            (e.q_mean[i], e.q_sem[i])
        }
        Source::Hop(label, which) => {
            let h = ensemble(label)
                .regimes
                .split(sediment_core::SplitCriterion::Hop);
            match which {
                "onset" => (h.saltation_onset_u_star, h.saltation_onset_u_star_err),
                "all" => (h.all_saltating_u_star, h.all_saltating_u_star_err),
                "onset_n" => (h.onset_by_number_u_star, h.onset_by_number_u_star_err),
                "all_n" => (h.all_by_number_u_star, h.all_by_number_u_star_err),
                other => panic!("unknown crossing {other}"),
            }
        }
        Source::Threshold(label) => {
            let t = s
                .thresholds
                .iter()
                .find(|t| t.ensemble == label)
                .unwrap_or_else(|| panic!("{}: no threshold row {label}", s.sweep_name));
            (t.u_star, t.u_star_err)
        }
        Source::HalfFlowing(label, level) => half_flowing(s, label, level),
        Source::BedAge(label, u, lo) => {
            let w = s
                .bed_age
                .iter()
                .flat_map(|t| &t.windows)
                .find(|w| w.ensemble == label && w.u_star == u && w.age_lo == lo)
                .unwrap_or_else(|| panic!("{}: no window from {lo} of {label} {u}", s.sweep_name));
            (w.q_mean, w.q_sem)
        }
        Source::BedAgeFit(label, u, form, param) => {
            let f = s
                .bed_age
                .iter()
                .flat_map(|t| &t.fits)
                .find(|f| f.ensemble == label && f.u_star == u && f.form == form)
                .unwrap_or_else(|| panic!("{}: no {form} fit of {label} {u}", s.sweep_name));
            let names = sweep::decay::DecayForm::from_name(form)
                .unwrap()
                .param_names();
            let k = names.iter().position(|p| *p == param).unwrap();
            (f.values[k], f.stderr[k])
        }
    }
}

/// [`Source::HalfFlowing`]: (u* where the flowing share first reaches one half, its error).
fn half_flowing(s: &Summary, label: &str, level: f64) -> (f64, f64) {
    let mut grid: Vec<(f64, usize, usize)> = Vec::new(); // (u*, flowing, jobs)
    for k in 0..s.jobs.job_id.len() {
        if s.jobs.ensemble[k] != label {
            continue;
        }
        let u = s.jobs.u_star[k];
        let flows = usize::from(s.jobs.q_sat[k] > level);
        match grid.iter_mut().find(|g| g.0 == u) {
            Some(g) => {
                g.1 += flows;
                g.2 += 1;
            }
            None => grid.push((u, flows, 1)),
        }
    }
    grid.sort_by(|a, b| a.0.total_cmp(&b.0));
    let share = |g: &(f64, usize, usize)| g.1 as f64 / g.2 as f64;
    let sd = |g: &(f64, usize, usize)| (share(g) * (1.0 - share(g)) / g.2 as f64).sqrt();
    let k = grid
        .windows(2)
        .position(|w| share(&w[0]) < 0.5 && share(&w[1]) >= 0.5)
        .unwrap_or_else(|| panic!("{}: no half-flowing crossing in {label}", s.sweep_name));
    let (a, b) = (&grid[k], &grid[k + 1]);
    let (pa, pb) = (share(a), share(b));
    let du = b.0 - a.0;
    let u = a.0 + (0.5 - pa) / (pb - pa) * du;
    // ∂u/∂pa and ∂u/∂pb of the linear interpolation.
    let (da, db) = (
        -du * (pb - 0.5) / (pb - pa).powi(2),
        -du * (0.5 - pa) / (pb - pa).powi(2),
    );
    (u, ((da * sd(a)).powi(2) + (db * sd(b)).powi(2)).sqrt())
}

/// `v` printed with as many decimals as `like` has.
fn as_quoted(v: f64, like: &str) -> String {
    let decimals = like.split_once('.').map_or(0, |(_, d)| d.len());
    format!("{v:.decimals$}")
}

/// What the summary prints for a quote, in the quote's own form and precision.
fn printed(q: &Quote) -> String {
    let path = root().join("results").join(q.sweep).join("summary.h5");
    let s = store::read_summary(&path).unwrap();
    let (v, e) = value(&s, &q.source);
    match q.text.split_once(" ± ") {
        Some((qv, qe)) => format!("{} ± {}", as_quoted(v, qv), as_quoted(e, qe)),
        None => as_quoted(v, q.text),
    }
}

/// Each quote must be on `page` and print as the page has it.
fn check_quotes(page_name: &str, page: &str, quotes: &[Quote]) {
    let mut wrong = Vec::new();
    for q in quotes {
        if !page.contains(q.text) {
            wrong.push(format!("{page_name} does not quote {}", q.text));
            continue;
        }
        let got = printed(q);
        if got != q.text {
            wrong.push(format!(
                "{}: {page_name} says {}, the summary {got}",
                q.sweep, q.text
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn every_quoted_figure_is_on_the_page_and_in_its_summary() {
    let page = std::fs::read_to_string(root().join("docs/results.md")).unwrap();
    check_quotes("docs/results.md", &page, QUOTES);
}

/// The README's result figures and where each comes from. A README figure may also be one
/// of [`QUOTES`] (docs/results.md's), at the same precision.
const README_QUOTES: &[Quote] = &[
    Quote {
        sweep: "log",
        source: Source::Fit("log", "quadratic_shifted", "u_t"),
        text: "1.327 ± 0.015",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "onset"),
        text: "3.37 ± 0.09",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Fit("parabolic", "cubic", "u_t"),
        text: "0.0940 ± 0.0015",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "onset"),
        text: "0.346 ± 0.006",
    },
    Quote {
        sweep: "threshold",
        source: Source::HalfFlowing("log", 0.1),
        text: "1.35 ± 0.03",
    },
    Quote {
        sweep: "threshold",
        source: Source::HalfFlowing("parabolic", 0.1),
        text: "0.098",
    },
    Quote {
        sweep: "hysteresis-log",
        source: Source::Threshold("log;branch=up"),
        text: "1.375 ± 0.030",
    },
    Quote {
        sweep: "hysteresis-log",
        source: Source::Threshold("log;branch=down"),
        text: "1.367 ± 0.020",
    },
    Quote {
        sweep: "hysteresis-parabolic",
        source: Source::Threshold("parabolic;branch=up"),
        text: "0.0960 ± 0.0027",
    },
    Quote {
        sweep: "hysteresis-parabolic",
        source: Source::Threshold("parabolic;branch=down"),
        text: "0.0912 ± 0.0018",
    },
    Quote {
        sweep: "log-base10",
        source: Source::Hop("log", "onset"),
        text: "3.79 ± 0.08",
    },
];

/// Every `a ± b` figure of `text` (both numbers written with digits and an optional
/// point and sign), with its line; `Err` for a `±` whose sides are not such numbers.
fn pm_figures(text: &str) -> Vec<(usize, Result<String, String>)> {
    let number = |s: &str, from_end: bool| -> String {
        let ok = |c: char| c.is_ascii_digit() || c == '.';
        if from_end {
            let tail: String = s.chars().rev().take_while(|&c| ok(c)).collect();
            let mut n: String = tail.chars().rev().collect();
            let before = &s[..s.len() - n.len()];
            if !n.is_empty() && (before.ends_with('−') || before.ends_with('-')) {
                n.insert(0, before.chars().last().unwrap());
            }
            n
        } else {
            s.chars().take_while(|&c| ok(c)).collect()
        }
    };
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        for (i, _) in line.match_indices('±') {
            let (before, after) = (&line[..i], &line[i + '±'.len_utf8()..]);
            let a = before.strip_suffix(' ').map(|b| number(b, true));
            let b = after.strip_prefix(' ').map(|a| number(a, false));
            let figure = match (a, b) {
                (Some(a), Some(b))
                    if a.trim_start_matches(['−', '-'])
                        .starts_with(|c: char| c.is_ascii_digit())
                        && b.starts_with(|c: char| c.is_ascii_digit()) =>
                {
                    Ok(format!("{a} ± {b}"))
                }
                _ => Err(line.trim().to_string()),
            };
            out.push((n + 1, figure));
        }
    }
    out
}

#[test]
fn every_figure_the_readme_quotes_is_checked() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    check_quotes("README.md", &readme, README_QUOTES);
    let covered: Vec<&str> = README_QUOTES.iter().chain(QUOTES).map(|q| q.text).collect();
    let unchecked: Vec<String> = pm_figures(&readme)
        .into_iter()
        .filter_map(|(line, f)| match f {
            Ok(f) if covered.contains(&f.as_str()) => None,
            Ok(f) => Some(format!(
                "README.md:{line}: {f} is quoted by no entry of README_QUOTES or QUOTES \
                 (add it with its source in tests/results_page.rs)"
            )),
            Err(l) => Some(format!(
                "README.md:{line}: a ± this test cannot read as `a ± b`: {l}"
            )),
        })
        .collect();
    assert!(unchecked.is_empty(), "{}", unchecked.join("\n"));
}

#[test]
fn the_readme_scan_finds_every_pm_figure() {
    let text = "q = 1.2 ± 0.3 and −0.5 ± 0.01,\nu* = 2 ± 1; bad: ±3, x ± y\n";
    let got: Vec<(usize, Result<String, String>)> = pm_figures(text);
    assert_eq!(got.len(), 5);
    assert_eq!(got[0], (1, Ok("1.2 ± 0.3".to_string())));
    assert_eq!(got[1], (1, Ok("−0.5 ± 0.01".to_string())));
    assert_eq!(got[2], (2, Ok("2 ± 1".to_string())));
    assert!(got[3].1.is_err() && got[4].1.is_err());
}
