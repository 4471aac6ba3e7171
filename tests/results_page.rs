//! docs/results.md against the committed summaries: each headline figure the page quotes
//! (flux-law thresholds and exponents, q_sat at named points, the saltation onsets) is
//! read again from `results/NAME/summary.h5` and must print, at the page's own precision,
//! exactly as the page has it. So a rerun that moves a figure, or an edit of the page
//! that mistypes one, fails here instead of drifting apart.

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
}

/// One figure of the page: the sweep, where it comes from, and the text quoted (`a ± b`).
struct Quote {
    sweep: &'static str,
    source: Source,
    text: &'static str,
}

const QUOTES: &[Quote] = &[
    Quote {
        sweep: "log",
        source: Source::Fit("log", "quadratic_shifted", "u_t"),
        text: "1.2684 ± 0.0137",
    },
    Quote {
        sweep: "log",
        source: Source::Fit("log", "power", "n"),
        text: "1.329 ± 0.008",
    },
    Quote {
        sweep: "log",
        source: Source::Fit("log", "power", "u_t"),
        text: "1.246 ± 0.003",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Fit("parabolic", "cubic", "u_t"),
        text: "0.0872 ± 0.0018",
    },
    Quote {
        sweep: "log",
        source: Source::Flux("log", 3.0),
        text: "33.11 ± 0.39",
    },
    Quote {
        sweep: "log",
        source: Source::Flux("log", 5.0),
        text: "91.74 ± 0.11",
    },
    Quote {
        sweep: "log",
        source: Source::Flux("log", 20.0),
        text: "1041.8 ± 0.7",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "onset"),
        text: "2.599 ± 0.011",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "all"),
        text: "5.93 ± 0.04",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "onset_n"),
        text: "4.22 ± 0.09",
    },
    Quote {
        sweep: "log",
        source: Source::Hop("log", "all_n"),
        text: "13.24 ± 0.02",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "onset"),
        text: "0.279 ± 0.002",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "all"),
        text: "0.767 ± 0.005",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "onset_n"),
        text: "0.556 ± 0.009",
    },
    Quote {
        sweep: "parabolic",
        source: Source::Hop("parabolic", "all_n"),
        text: "1.777 ± 0.004",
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
            let h = &ensemble(label).regimes.hop;
            match which {
                "onset" => (h.saltation_onset_u_star, h.saltation_onset_u_star_err),
                "all" => (h.all_saltating_u_star, h.all_saltating_u_star_err),
                "onset_n" => (h.onset_by_number_u_star, h.onset_by_number_u_star_err),
                "all_n" => (h.all_by_number_u_star, h.all_by_number_u_star_err),
                other => panic!("unknown crossing {other}"),
            }
        }
    }
}

/// `v` printed with as many decimals as `like` has.
fn as_quoted(v: f64, like: &str) -> String {
    let decimals = like.split_once('.').map_or(0, |(_, d)| d.len());
    format!("{v:.decimals$}")
}

#[test]
fn every_quoted_figure_is_on_the_page_and_in_its_summary() {
    let page = std::fs::read_to_string(root().join("docs/results.md")).unwrap();
    let mut wrong = Vec::new();
    for q in QUOTES {
        assert!(
            page.contains(q.text),
            "docs/results.md does not quote {}",
            q.text
        );
        let path = root().join("results").join(q.sweep).join("summary.h5");
        let s = store::read_summary(&path).unwrap();
        let (v, e) = value(&s, &q.source);
        let (qv, qe) = q.text.split_once(" ± ").unwrap();
        let got = format!("{} ± {}", as_quoted(v, qv), as_quoted(e, qe));
        if got != q.text {
            wrong.push(format!(
                "{}: the page says {}, the summary {got}",
                q.sweep, q.text
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
