//! The stationarity test end to end (#37): every job file of a tiny sweep carries its
//! steady part's drift test, equal to the engine's function on the file's own `flux/q`;
//! summary.h5 carries it per job and per u*, `sweep aggregate` prints it; and a job file
//! written before the test (its group emptied) aggregates to the same numbers; the report
//! marks a drifting point and job.

#[path = "support.rs"]
mod support;
use support::*;

fn attr_f64(g: &hdf5::Group, name: &str) -> f64 {
    g.attr(name).unwrap().read_scalar::<f64>().unwrap()
}

fn attr_str(g: &hdf5::Group, name: &str) -> String {
    g.attr(name)
        .unwrap()
        .read_scalar::<hdf5::types::VarLenUnicode>()
        .unwrap()
        .as_str()
        .to_string()
}

fn f64s(f: &hdf5::File, name: &str) -> Vec<f64> {
    f.dataset(name).unwrap().read_raw::<f64>().unwrap()
}

#[test]
fn the_drift_test_reaches_job_files_and_the_summary() {
    let d = scratch("stationarity");
    let out = run_definition(&d, "st", &tiny_def("st", 8.0, &[6.0], &[], 3), "out");
    let jobs = job_files(&out);
    assert_eq!(jobs.len(), 3);
    let mut z_by_id = Vec::new();
    for path in &jobs {
        let f = open_h5_copy(path);
        let g = f.group("stationarity").unwrap();
        let z = attr_f64(&g, "z");
        let verdict = attr_str(&g, "verdict");
        assert_eq!(attr_f64(&g, "z_threshold"), 3.0);
        assert_eq!(verdict, if z.abs() <= 3.0 { "steady" } else { "drifting" });
        // The engine's function on the file's own series and scenario gives the same.
        let q = f64s(&f, "flux/q");
        let s: sediment_core::Scenario = serde_json::from_str(
            &f.attr("scenario_json")
                .unwrap()
                .read_scalar::<hdf5::types::VarLenUnicode>()
                .unwrap(),
        )
        .unwrap();
        let again =
            sediment_core::stationarity::analyze(&q, s.run.sample_interval, &s.steady).unwrap();
        assert_eq!(again.z.to_bits(), z.to_bits());
        assert_eq!(again.q_sat_err_iat, attr_f64(&g, "q_sat_err_iat"));
        assert!(again.q_sat_err_iat > 0.0 && again.tau_int > 0.0);
        let id = f
            .attr("job_id")
            .unwrap()
            .read_scalar::<hdf5::types::VarLenUnicode>()
            .unwrap()
            .to_string();
        z_by_id.push((id, z, again.q_sat_err_iat));
    }

    let printed = ok(sweep().arg("aggregate").arg(&out));
    assert!(printed.contains("steady"), "{printed}");
    assert!(printed.contains("/3 "), "{printed}");
    let summary = |out: &std::path::Path| {
        let f = open_h5_copy(&out.join("summary.h5"));
        let ids: Vec<String> = f
            .dataset("jobs/job_id")
            .unwrap()
            .read_raw::<hdf5::types::VarLenUnicode>()
            .unwrap()
            .iter()
            .map(|s| s.to_string())
            .collect();
        (
            ids,
            f64s(&f, "jobs/stationarity_z"),
            f64s(&f, "jobs/q_sat_err_iat"),
            f64s(&f, "ensemble/log/stationarity_z_combined"),
            f.dataset("ensemble/log/n_steady")
                .unwrap()
                .read_raw::<u64>()
                .unwrap(),
            attr_f64(&f.as_group().unwrap(), "stationarity_z_threshold"),
        )
    };
    let (ids, z, err, zc, n_steady, threshold) = summary(&out);
    assert_eq!(threshold, 3.0);
    for (id, zj, ej) in &z_by_id {
        let i = ids.iter().position(|x| x == id).unwrap();
        assert_eq!(z[i].to_bits(), zj.to_bits());
        assert_eq!(err[i], *ej);
    }
    let stouffer = z.iter().sum::<f64>() / 3f64.sqrt();
    assert!((zc[0] - stouffer).abs() < 1e-12, "{zc:?} vs {stouffer}");
    let passing = z.iter().filter(|v| v.abs() <= 3.0).count() as u64;
    assert_eq!(n_steady, vec![passing]);

    // A job file of before the test: aggregation tests its series itself, to the same z.
    edit_h5(&jobs[0], |f| {
        let g = f.group("stationarity").unwrap();
        for name in g.attr_names().unwrap() {
            g.delete_attr(&name).unwrap();
        }
    });
    ok(sweep().arg("aggregate").arg(&out));
    let (_, z_after, err_after, zc_after, n_after, _) = summary(&out);
    assert_eq!(
        z_after.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        z.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    assert_eq!(err_after, err);
    assert_eq!(zc_after, zc);
    assert_eq!(n_after, n_steady);

    // The report: the per-u* columns appear, and a point made drifting (its Z set above the
    // threshold, one job's verdict to drifting) is marked in the tables and its q(t) caption.
    ok(sweep().arg("report").arg(&out));
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(page.contains("n_steady") && page.contains("stationarity_z_combined"));
    let marks = |page: &str| page.matches("class=\"drifting\"").count();
    let before = marks(&page);
    edit_h5(&out.join("summary.h5"), |f| {
        f.dataset("ensemble/log/stationarity_z_combined")
            .unwrap()
            .write_raw(&[9.0])
            .unwrap();
        let d = f.dataset("jobs/stationarity_steady").unwrap();
        let mut v = d.read_raw::<u64>().unwrap();
        v[0] = 0;
        d.write_raw(&v).unwrap();
    });
    ok(sweep().arg("report").arg(&out));
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    // One in the ensemble table, one on the q(t) thumbnail, one on the job (if it was not
    // already drifting).
    assert!(
        marks(&page) >= before + 2,
        "{} marks, {before} before",
        marks(&page)
    );
    assert!(page.contains("</span> drifting</figcaption>"));
}
