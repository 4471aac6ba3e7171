//! The schema is the layout: writers write exactly the declared objects, validation
//! rejects a file missing any required one (naming it), what validates reads, and the
//! tables of docs/layout.md list exactly the schema's names and kinds.

use super::job_file::tests::{bed, meta, output, scratch};
use super::schema::{self, GroupSchema};
use super::summary::FluxSeriesTable;
use super::*;
use hdf5::File;
use std::collections::BTreeSet;
use std::path::Path;

type Entry = (String, String, bool);

/// Every object of a file must be declared (placeholders matching any label).
fn assert_all_declared(path: &Path, layout: &[GroupSchema]) {
    for (group, name, attr) in objects(path).unwrap() {
        let g = schema::find_group(layout, &group)
            .unwrap_or_else(|| panic!("group `{group}` of {name} is not in the schema"));
        let list = if attr { g.attrs } else { g.datasets };
        assert!(
            list.iter().any(|o| o.name == name),
            "`{}` is written but not declared",
            object_path(&group, &name, attr)
        );
    }
}

fn present(path: &Path) -> BTreeSet<Entry> {
    objects(path).unwrap().into_iter().collect()
}

#[test]
fn a_job_file_holds_exactly_the_declared_objects_and_reads_back() {
    let d = scratch("schema-job");
    let mut quiet = output();
    quiet.steady = None;
    quiet.flux = None;
    // With fluid feedback on: the optional `fluid` group, every object of it.
    let mut fed = output();
    fed.fluid = Some(sediment_core::FluidFeedback {
        y: vec![1.0, 2.0],
        u: vec![0.5, 2.0],
        u_stderr: vec![0.1, 0.1],
        u_fixed: vec![1.0, 3.0],
        tau: vec![4.0, 4.0],
        tau_f: vec![1.0, 4.0],
        tau_f_stderr: vec![0.2, 0.0],
        surface_u: 0.7,
        grain_share: 0.75,
        drag_coefficient: f64::NAN,
        definition: "d".into(),
        ..Default::default()
    });
    for (i, out) in [output(), quiet, fed].iter().enumerate() {
        let p = d.join(format!("j{i}.h5"));
        write_job_with_bed(&p, &meta(), out, &bed()).unwrap();
        assert_all_declared(&p, schema::JOB_FILE);
        let have = present(&p);
        for g in schema::JOB_FILE {
            for (o, attr) in g
                .attrs
                .iter()
                .map(|o| (o, true))
                .chain(g.datasets.iter().map(|o| (o, false)))
            {
                let e = (g.path.to_string(), o.name.to_string(), attr);
                assert!(!o.required || have.contains(&e), "{e:?} not written");
            }
        }
        validate_job(&p, "abc").unwrap();
        let back = read_job(&p).unwrap();
        read_job_stop(&p).unwrap();
        let has = |f: &sediment_core::FluidFeedback| format!("{f:?}");
        assert_eq!(back.fluid.as_ref().map(has), out.fluid.as_ref().map(has));
    }
}

#[test]
fn validation_names_every_missing_required_object() {
    // The drift this schema ends: a file that validates must also read.
    let d = scratch("schema-missing");
    let p = d.join("j.h5");
    for g in schema::JOB_FILE {
        for (o, attr) in g
            .attrs
            .iter()
            .map(|o| (o, true))
            .chain(g.datasets.iter().map(|o| (o, false)))
        {
            write_job_with_bed(&p, &meta(), &output(), &bed()).unwrap();
            {
                let f = File::open_rw(&p).unwrap();
                let loc = if g.path.is_empty() {
                    f.as_group().unwrap()
                } else if let Ok(loc) = f.group(g.path) {
                    loc
                } else {
                    // A group the file may lack (all optional, e.g. `grain_stress`
                    // of a run without it).
                    assert!(!o.required, "{} is absent", g.path);
                    continue;
                };
                if attr {
                    loc.delete_attr(o.name).unwrap();
                } else {
                    loc.unlink(o.name).unwrap();
                }
                // As if written without it (not altered after writing), but for the
                // checksum itself, whose absence is a legacy file.
                if o.name != schema::CONTENT_SHA256.name {
                    digest::stamp(&f).unwrap();
                }
            }
            let shown = object_path(g.path, o.name, false);
            match validate_job(&p, "abc") {
                Err(e) => {
                    assert!(o.required, "optional {shown} rejected: {e}");
                    assert!(
                        e.to_string().contains(&format!("`{shown}` is missing")),
                        "{e}"
                    );
                }
                Ok(()) => {
                    assert!(!o.required, "a file without {shown} validates");
                    read_job(&p).unwrap();
                }
            }
            std::fs::remove_file(&p).unwrap();
        }
    }
}

#[test]
fn an_object_of_the_wrong_kind_is_rejected() {
    let d = scratch("schema-kind");
    let p = d.join("j.h5");
    write_job(&p, &meta(), &output()).unwrap();
    {
        let f = File::open_rw(&p).unwrap();
        f.delete_attr("events").unwrap();
        f.new_attr::<f64>()
            .create("events")
            .unwrap()
            .write_scalar(&1.0)
            .unwrap();
    }
    let e = validate_job(&p, "abc").unwrap_err().to_string();
    assert!(
        e.contains("`events` is f64 where the layout has u64"),
        "{e}"
    );
}

pub(crate) fn summary() -> Summary {
    let nan = f64::NAN;
    Summary {
        sweep_name: "t".into(),
        fingerprint: "ff".into(),
        jobs_total: 3,
        jobs: SummaryJobs {
            job_id: vec!["a".into(), "b".into()],
            profile: vec!["log".into(); 2],
            ensemble: vec!["log;box.width=16".into(); 2],
            u_star: vec![1.0, 2.0],
            seed: vec![5, 6],
            seed_index: vec![0, 0],
            q_sat: vec![0.5, 1.5],
            q_sat_stderr: vec![0.1, 0.2],
            transient_length: vec![1.0, 2.0],
            t_stop: vec![4.0, 4.0],
            stop_reason: vec!["max_time".into(); 2],
            wall_seconds: vec![1.0, 1.0],
            engine_version: vec!["0.1.0".into(); 2],
            git_commit: vec!["abc".into(); 2],
        },
        ensembles: vec![EnsembleTable {
            label: "log;box.width=16".into(),
            u_star: vec![1.0, 2.0],
            q_mean: vec![0.5, 1.5],
            q_sem: vec![0.1, 0.2],
            n_seeds: vec![1, 1],
            transient_mean: vec![1.0, 2.0],
            t_stop_mean: vec![4.0, 4.0],
            n_converged: vec![0, 0],
            n_runs: vec![1, 1],
            pdf_edges: vec![0.0, 1.0, 2.0],
            pdf: vec![0.5, 0.5, 0.25, 0.75],
            pdf_outside: vec![0.0, 0.125],
            flux: FluxSeriesTable {
                cols: 3,
                first_seed: vec![0, 0],
                t: vec![0.0, 1.0, 2.0, 0.0, 1.0, nan],
                q_first: vec![0.1, 0.2, 0.3, 0.4, 0.5, nan],
                n_first: vec![3, 2],
                q_mean: vec![0.1, 0.2, 0.3, 0.4, 0.5, nan],
                n_mean: vec![3, 2],
            },
            regimes: RegimesTable {
                splits: [
                    SplitTable {
                        q_creep_mean: vec![0.3, 0.2],
                        q_creep_sem: vec![0.01, 0.02],
                        q_saltation_mean: vec![0.2, 1.3],
                        q_saltation_sem: vec![0.02, 0.05],
                        saltation_fraction: vec![0.4, 1.3 / 1.5],
                        saltation_onset_u_star: 1.2,
                        saltation_onset_u_star_err: 0.05,
                        all_saltating_u_star: 2.1,
                        all_saltating_u_star_err: 0.3,
                        ..SplitTable::default()
                    },
                    SplitTable {
                        q_creep_mean: vec![0.4, 0.5],
                        q_creep_sem: vec![0.01, 0.02],
                        q_saltation_mean: vec![0.1, 1.0],
                        q_saltation_sem: vec![0.01, 0.03],
                        saltation_fraction: vec![0.2, 2.0 / 3.0],
                        saltation_onset_u_star: 1.6,
                        saltation_onset_u_star_err: 0.1,
                        all_saltating_u_star: 2.5,
                        all_saltating_u_star_err: 0.2,
                        share_mean: vec![0.05, 0.3],
                        share_sem: vec![0.01, 0.02],
                        onset_by_number_u_star: nan,
                        onset_by_number_u_star_err: nan,
                        all_by_number_u_star: nan,
                        all_by_number_u_star_err: nan,
                    },
                    SplitTable {
                        q_creep_mean: vec![0.5, 0.1],
                        q_creep_sem: vec![0.01, 0.02],
                        q_saltation_mean: vec![0.0, 1.4],
                        q_saltation_sem: vec![nan, 0.05],
                        saltation_fraction: vec![0.0, 1.4 / 1.5],
                        saltation_onset_u_star: 1.1,
                        saltation_onset_u_star_err: nan,
                        all_saltating_u_star: 1.9,
                        all_saltating_u_star_err: 0.1,
                        share_mean: vec![0.0, 0.8],
                        share_sem: vec![nan, 0.05],
                        onset_by_number_u_star: 1.6,
                        onset_by_number_u_star_err: 0.2,
                        all_by_number_u_star: nan,
                        all_by_number_u_star_err: nan,
                    },
                ],
                lead_criterion: "hop".into(),
                density_y_edges: vec![0.0, 1.0, 2.0],
                hop_density: [
                    vec![1.0, 0.0, 0.5, 0.0],
                    vec![0.2, 0.1, 0.3, 0.2],
                    vec![0.0, 0.01, 0.05, 0.1],
                ],
                pdf_height_edges: vec![0.0, 8.0, 16.0],
                pdf_by_height: vec![0.4, 0.5, 0.1, 0.0, 0.2, 0.7, 0.05, 0.05],
                grain_stress_y_edges: vec![0.0, 1.0, 2.0],
                grain_stress_tau: vec![1.0, 0.2, 60.0, 9.0],
                grain_stress_tau_sem: vec![0.1, 0.02, 1.0, 0.5],
                segregation_mean: vec![0.3, 0.9],
                segregation_sem: vec![0.05, 0.07],
                top_hits_mean: vec![0.0, 0.25],
                bed_surface_mean: vec![3.1, 3.3],
                bed_surface_sem: vec![0.01, 0.02],
            },
            fluid: FluidTable {
                y: vec![1.0, 2.0],
                u: vec![0.5, 2.0, 0.2, 1.0],
                u_sem: vec![0.1, 0.1, 0.05, 0.1],
                u_fixed: vec![1.0, 3.0, 2.0, 6.0],
                tau: vec![1.0, 1.0, 4.0, 4.0],
                tau_f: vec![0.5, 1.0, 1.0, 3.0],
                tau_f_sem: vec![0.1, 0.0, 0.2, 0.3],
                surface_height: vec![3.0, 2.9],
                surface_height_sem: vec![0.01, 0.02],
                surface_u: vec![0.8, 0.7],
                surface_u_sem: vec![0.05, nan],
                surface_u_fixed: vec![1.6, 3.1],
                grain_share: vec![0.4, 0.8],
                grain_share_sem: vec![0.02, 0.03],
                density_ratio: 0.168,
                drag_coefficient: 0.397,
                response_time: 1.0,
                resolution: 0.05,
            },
        }],
        fits: vec![FitRecord {
            ensemble: "log;box.width=16".into(),
            law: "power".into(),
            formula: "q = a u*^b".into(),
            params: vec!["a".into(), "b".into()],
            values: vec![1.0, 2.0],
            stderr: vec![0.1, 0.2],
            chi2_red: 1.1,
            dof: 0,
            n_points: 2,
            u_star_min: 1.0,
            u_star_max: 2.0,
            requested_u_star_min: f64::NEG_INFINITY,
            requested_u_star_max: 1.5,
            flag: Some("2 points above u_t for 2 parameters".into()),
        }],
        headline: vec![HeadlineRow {
            ensemble: "log;box.width=16".into(),
            values: std::array::from_fn(|k| if k == 3 { nan } else { k as f64 * 0.5 }),
        }],
        bursts: None,
        stationarity: None,
        thresholds: Vec::new(),
        bed_age: Some(bed_age()),
        stress_budget: vec![Some(summary::StressBudgetPoints {
            density_ratio: 0.168,
            tau_g_bed: vec![1.5, 9.0],
            tau_g_bed_sem: vec![0.1, 0.4],
            ratio_needed: vec![0.37, 0.11],
            share: vec![2.2, 0.65],
            y_spent: vec![3.5, f64::NAN],
        })],
    }
}

/// Two windows of one u* and its three forms: fitted, fitted with an undetermined error,
/// not fitted.
fn bed_age() -> BedAgeTables {
    let window = |lo: f64, hi: f64, q: f64| BedAgeWindow {
        ensemble: "log;box.width=16".into(),
        u_star: 2.0,
        age_lo: lo,
        age_hi: hi,
        age_mean: 0.5 * (lo + hi),
        n_seeds: 5,
        n_moving: 4,
        q_mean: q,
        q_sem: 0.1,
        segregation_mean: 0.7,
        segregation_sem: f64::NAN,
        phi_mean: 0.83,
        phi_sem: 0.002,
    };
    let fit = |form: &str, values: Vec<f64>, stderr: Vec<f64>, note: &str| BedAgeFit {
        ensemble: "log;box.width=16".into(),
        u_star: 2.0,
        form: form.into(),
        chi2: if values.is_empty() { f64::NAN } else { 0.4 },
        values,
        stderr,
        dof: 3,
        n_points: 6,
        preferred: form == "power",
        note: note.into(),
    };
    BedAgeTables {
        moving_q: 0.01,
        windows: vec![window(0.0, 40.0, 12.0), window(40.0, 100.0, 11.6)],
        fits: vec![
            fit("exponential", Vec::new(), Vec::new(), "bed at rest"),
            fit("power", vec![6.7, 0.15], vec![0.1, f64::NAN], ""),
            fit("logarithmic", vec![5.8, 0.5], vec![0.3, 0.07], "a caveat"),
        ],
    }
}

#[test]
fn a_summary_holds_exactly_the_declared_objects_and_reads_back_equal() {
    let d = scratch("schema-summary");
    let p = d.join("summary.h5");
    let s = summary();
    write_summary(&p, &s).unwrap();
    assert_all_declared(&p, schema::SUMMARY_FILE);
    let back = read_summary(&p).unwrap();
    // NaN padding is not equal to itself: compare bit patterns through the dump.
    assert_eq!(format!("{back:?}"), format!("{s:?}"));
    assert_eq!(
        back.ensembles[0].flux.row(1),
        (&[0.0, 1.0][..], &[0.4, 0.5][..], &[0.4, 0.5][..])
    );
    let f = File::open_rw(&p).unwrap();
    f.group("ensemble/log;box.width=16")
        .unwrap()
        .unlink("flux_t")
        .unwrap();
    // A file of an older layout (written so, not altered after).
    f.as_group().unwrap().delete_attr("content_sha256").unwrap();
    drop(f);
    let e = read_summary(&p).unwrap_err().to_string();
    assert!(
        e.contains("`ensemble/log;box.width=16/flux_t` is missing"),
        "{e}"
    );
}

/// A table row's cells, split at the `|` that are not escaped as `\|`.
fn cells(line: &str) -> Vec<String> {
    let mut cells = vec![String::new()];
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' if chars.peek() == Some(&'|') => {
                chars.next();
                cells.last_mut().unwrap().push('|');
            }
            '|' => cells.push(String::new()),
            _ => cells.last_mut().unwrap().push(c),
        }
    }
    cells.into_iter().map(|c| c.trim().to_string()).collect()
}

/// `(group, name, is attribute, kind as written)` of the table under the heading
/// `## {heading}` of docs/layout.md: one row per object, `| group | name | kind |
/// meaning |`, the kind written `dataset `f64[]`` or `attribute `str?``. A row in
/// another form, without a meaning, or listed twice fails here.
fn layout_table(doc: &str, heading: &str) -> BTreeSet<(String, String, bool, String)> {
    let mut lines = doc.lines();
    lines
        .find(|l| l.trim_end() == format!("## {heading}"))
        .unwrap_or_else(|| panic!("docs/layout.md lacks the heading `## {heading}`"));
    let table: Vec<&str> = lines
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .collect();
    assert!(
        table.len() > 2,
        "docs/layout.md: no table under `## {heading}`"
    );
    assert_eq!(
        cells(table[0])[1..5],
        ["group", "name", "kind", "meaning"],
        "docs/layout.md: the table under `## {heading}` must have the columns group, name, kind, meaning"
    );
    let mut rows = BTreeSet::new();
    for line in &table[2..] {
        let c = cells(line);
        assert!(
            c.len() == 6 && c[0].is_empty() && c[5].is_empty(),
            "docs/layout.md, `## {heading}`: not a four-cell row: {line}"
        );
        let code = |cell: &str| -> String {
            cell.strip_prefix('`')
                .and_then(|x| x.strip_suffix('`'))
                .unwrap_or_else(|| panic!("docs/layout.md: `{cell}` is not in backticks: {line}"))
                .to_string()
        };
        let group = code(&c[1]);
        let group = group.trim_start_matches('/').to_string();
        let name = code(&c[2]);
        let (what, kind) = c[3]
            .split_once(' ')
            .unwrap_or_else(|| panic!("docs/layout.md: kind `{}` in {line}", c[3]));
        let attr = match what {
            "dataset" => false,
            "attribute" => true,
            other => {
                panic!("docs/layout.md: `{other}` is neither dataset nor attribute: {line}")
            }
        };
        assert!(
            !c[4].is_empty(),
            "docs/layout.md: a row without a meaning: {line}"
        );
        assert!(
            rows.insert((group, name, attr, code(kind.trim()))),
            "docs/layout.md, `## {heading}`: listed twice: {line}"
        );
    }
    rows
}

fn schema_table(layout: &[GroupSchema]) -> BTreeSet<(String, String, bool, String)> {
    let mut rows = BTreeSet::new();
    for g in layout {
        for (list, attr) in [(g.datasets, false), (g.attrs, true)] {
            for o in list {
                let opt = if o.required { "" } else { "?" };
                rows.insert((
                    g.path.to_string(),
                    o.name.to_string(),
                    attr,
                    format!("{}{opt}", o.kind.name()),
                ));
            }
        }
    }
    rows
}

/// docs/layout.md, where the layout is documented for users.
const LAYOUT_DOC: &str = include_str!("../../../../docs/layout.md");

#[test]
fn the_layout_tables_list_exactly_the_schema() {
    let mut wrong = Vec::new();
    for (heading, layout) in [
        ("Job files: `jobs/<id>.h5`", schema::JOB_FILE),
        ("`summary.h5`", schema::SUMMARY_FILE),
        ("`movies.h5`", schema::MOVIES_FILE),
    ] {
        let doc = layout_table(LAYOUT_DOC, heading);
        let schema = schema_table(layout);
        let missing: Vec<_> = schema.difference(&doc).collect();
        let extra: Vec<_> = doc.difference(&schema).collect();
        if !(missing.is_empty() && extra.is_empty()) {
            wrong.push(format!(
                "`## {heading}` (group, name, is attribute, kind):\n  in the schema, not in the doc: \
                 {missing:?}\n  in the doc, not in the schema: {extra:?}"
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "docs/layout.md against crates/sweep/src/store/schema/:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn the_layout_parser_reads_rows_and_sees_a_changed_kind() {
    let doc = "## `t.h5`\n\ntext\n\n| group | name | kind | meaning |\n| --- | --- | --- | --- |\n\
               | `/` | `a` | attribute `str?` | a \\| b |\n| `g/<e>` | `d` | dataset `f64[][]` | d |\n\nafter\n| x |\n";
    let rows = layout_table(doc, "`t.h5`");
    let want: BTreeSet<_> = [
        ("".to_string(), "a".to_string(), true, "str?".to_string()),
        (
            "g/<e>".to_string(),
            "d".to_string(),
            false,
            "f64[][]".to_string(),
        ),
    ]
    .into();
    assert_eq!(rows, want);
    let changed = doc.replace("attribute `str?`", "attribute `str`");
    assert_ne!(layout_table(&changed, "`t.h5`"), want);
    let twice = doc.replace(
        "| d |\n",
        "| d |\n| `g/<e>` | `d` | dataset `f64[][]` | again |\n",
    );
    assert!(std::panic::catch_unwind(|| layout_table(&twice, "`t.h5`")).is_err());
    let no_meaning = doc.replace("| d |\n", "|  |\n");
    assert!(std::panic::catch_unwind(|| layout_table(&no_meaning, "`t.h5`")).is_err());
}
