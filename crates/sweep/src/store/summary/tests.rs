use super::super::job_file::tests::scratch;
use super::super::schema_tests::summary;
use super::*;

fn bursts() -> BurstTables {
    let nan = f64::NAN;
    BurstTables {
        k: 5.0,
        q_floor: 0.02,
        settle: 5.0,
        merge_gap: 1.0,
        waiting_edges: vec![0.1, 1.0, 10.0],
        jobs: BurstJobs {
            threshold: vec![0.02, 0.4],
            noise_median: vec![0.0, 0.1],
            noise_sd: vec![0.0, 0.06],
            count: vec![3, 0],
            rate: vec![0.12, 0.0],
            time: vec![25.0, 12.5],
            mean_duration: vec![2.0, nan],
            burst_flux: vec![0.54, 0.0],
            time_fraction: vec![0.24, 0.0],
            intermittent: vec![1, 1],
            censored: vec![1, 0],
        },
        ensembles: vec![BurstPoints {
            n_intermittent: vec![1, 1],
            count: vec![3, 0],
            time: vec![25.0, 12.5],
            rate_mean: vec![0.12, 0.0],
            rate_sem: vec![nan, nan],
            burst_flux_mean: vec![0.54, 0.0],
            burst_flux_sem: vec![nan, nan],
            burst_flux_n: vec![1, 1],
            duration_mean: vec![2.0, nan],
            waiting_hist: vec![0.0, 2.0, 0.0, 0.0],
        }],
    }
}

#[test]
fn thresholds_read_back_equal_and_are_absent_without_continuation() {
    let d = scratch("summary-thresholds");
    let p = d.join("summary.h5");
    let mut sm = summary();
    write_summary(&p, &sm).unwrap();
    assert!(read_summary(&p).unwrap().thresholds.is_empty());
    sm.thresholds = vec![
        ThresholdRow {
            ensemble: "log;branch=down".into(),
            u_star: 1.25,
            u_star_err: 0.02,
            crossed: 9,
            censored_start: 0,
            censored_end: 1,
            half_step: 0.025,
        },
        ThresholdRow {
            ensemble: "log;branch=up".into(),
            u_star: f64::NAN,
            u_star_err: f64::NAN,
            crossed: 0,
            censored_start: 2,
            censored_end: 8,
            half_step: f64::NAN,
        },
    ];
    write_summary(&p, &sm).unwrap();
    let back = read_summary(&p).unwrap();
    assert_eq!(
        format!("{:?}", back.thresholds),
        format!("{:?}", sm.thresholds)
    );
}

#[test]
fn bursts_read_back_equal_and_a_summary_without_them_reads_as_none() {
    let d = scratch("summary-bursts");
    let p = d.join("summary.h5");
    let mut sm = summary();
    sm.bursts = Some(bursts());
    write_summary(&p, &sm).unwrap();
    let back = read_summary(&p).unwrap();
    // NaN is not equal to itself: compare the printed forms.
    assert_eq!(format!("{:?}", back.bursts), format!("{:?}", sm.bursts));
    let names: Vec<String> = super::super::objects(&p)
        .unwrap()
        .into_iter()
        .map(|(_, n, _)| n)
        .collect();
    assert!(names.iter().any(|n| n == "burst_waiting_hist"), "{names:?}");

    // An older summary: no `burst_*` object at all, and it still reads.
    sm.bursts = None;
    write_summary(&p, &sm).unwrap();
    let names = super::super::objects(&p).unwrap();
    assert!(
        !names.iter().any(|(_, n, _)| n.starts_with("burst")),
        "{names:?}"
    );
    assert_eq!(read_summary(&p).unwrap().bursts, None);
}

#[test]
fn bed_age_tables_read_back_equal_and_a_summary_without_them_reads_as_none() {
    let d = scratch("summary-bed-age");
    let p = d.join("summary.h5");
    let mut sm = summary();
    let tables = sm
        .bed_age
        .clone()
        .expect("the test summary has windows of bed age");
    write_summary(&p, &sm).unwrap();
    let back = read_summary(&p).unwrap().bed_age.unwrap();
    // NaN is not equal to itself: compare through the dump.
    assert_eq!(format!("{back:?}"), format!("{tables:?}"));
    assert!(!back.fits[0].fitted() && back.fits[1].fitted());
    assert_eq!(
        back.fits[1].stderr.len(),
        2,
        "a NaN error is kept, the padding dropped"
    );
    // A definition without `bed_age` (and every summary aggregated before it): no groups.
    sm.bed_age = None;
    write_summary(&p, &sm).unwrap();
    let f = hdf5::File::open(&p).unwrap();
    assert!(f.group("bed_age").is_err() && f.group("bed_age_fits").is_err());
    drop(f);
    assert!(read_summary(&p).unwrap().bed_age.is_none());
}
