use super::*;
use crate::store::schema::job as s;
use crate::store::{digest, dump, put_f64s};
use hdf5::File;
use sediment_core::StopReason;
use sediment_core::{BedGrain, BedState, FluxSplit, RunOutput};
use sediment_core::{Counters, FluxSeries, SteadyState, StopRecord, VelocityPdf};
use std::path::{Path, PathBuf};

pub(crate) fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sweep-store-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

pub(crate) fn meta() -> JobMeta {
    JobMeta {
        job_id: "0123456789abcdef".into(),
        profile: "log".into(),
        u_star: 2.5,
        seed: u64::MAX - 3,
        seed_index: 1,
        scenario_json: "{}".into(),
        params_hash: "abc".into(),
        engine_version: "0.1.0".into(),
        git_commit: "deadbeef".into(),
        wall_seconds: 1.25,
        events: 1234,
        n_grains: 60,
        ensemble: "log".into(),
        after_job: Some("fedcba9876543210".into()),
    }
}

pub(crate) fn output() -> RunOutput {
    RunOutput {
        n_grains: 60,
        t_end: 1.0,
        flux: Some(FluxSeries {
            t: vec![0.0, 0.5, 1.0],
            q: vec![0.1, 0.2, 0.3],
        }),
        energy: None,
        pdf: Some(VelocityPdf {
            v_edges: vec![0.0, 1.0, 2.0],
            height_edges: vec![0.0, 1.0, 2.0],
            density: vec![0.25, 0.25, 0.125, 0.375],
            underflow: 0,
            overflow: 1,
            samples: 3,
        }),
        profiles: None,
        regimes: None,
        segregation: None,
        grain_stress: None,
        fluid: None,
        frames: Some(sediment_core::MovieFrames {
            t: vec![0.5, 1.0],
            sample: vec![1, 2],
            width: 4.0,
            radius: vec![0.25, 0.5],
            x: vec![0.5, 1.5, 0.6, 1.4],
            y: vec![1.0, 2.0, 1.1, 2.2],
            u: vec![0.4, 0.4, 0.6, 0.6],
            class: vec![1, 3, 1, 2],
            bed_surface: vec![1.5, 1.5],
            criterion: "hop".into(),
        }),
        steady: Some(SteadyState {
            q_sat: 0.25,
            q_sat_stderr: 0.01,
            transient_length: 0.5,
            first_steady_sample: 1,
            method: "test".into(),
        }),
        stationarity: Some(sediment_core::Stationarity {
            mean_first: 0.2,
            mean_last: 0.3,
            difference: 0.1,
            difference_err: 0.025,
            z: 4.0,
            p_value: 6.3e-5,
            z_threshold: 3.0,
            steady: false,
            tau_int: 0.3,
            window: 1.2,
            window_found: true,
            q_sat_err_iat: 0.02,
            first_steady_sample: 1,
            method: "test".into(),
        }),
        stop: StopRecord {
            reason: StopReason::RelErr,
            t_stop: 1.0,
            t_max: 4.0,
            adaptive: true,
            rule: "test rule".into(),
        },
        counters: Counters::default(),
    }
}

/// A final bed of two grains whose values need every bit of an f64.
pub(crate) fn bed() -> BedState {
    BedState {
        width: 4.0,
        height: 8.0,
        t: 1.0,
        grains: vec![
            BedGrain {
                x: 0.1 + 0.2,
                y: 1.0 / 3.0,
                vx: -1e-300,
                vy: std::f64::consts::PI,
                radius: 0.25,
            },
            BedGrain {
                x: 3.999_999_999_999_999,
                y: 7.0,
                vx: 5e-324,
                vy: -0.0,
                radius: 0.3,
            },
        ],
    }
}

#[test]
fn the_final_bed_is_written_and_read_back_bit_for_bit() {
    let d = scratch("bed");
    let p = d.join("j.h5");
    write_job_with_bed(&p, &meta(), &output(), &bed()).unwrap();
    validate_job(&p, "abc").unwrap();
    read_job(&p).unwrap();
    let back = read_job_bed(&p).unwrap();
    let bits = |b: &BedState| -> Vec<u64> {
        let mut v = vec![b.width.to_bits(), b.height.to_bits(), b.t.to_bits()];
        for g in &b.grains {
            v.extend([g.x, g.y, g.vx, g.vy, g.radius].map(f64::to_bits));
        }
        v
    };
    assert_eq!(bits(&back), bits(&bed()));
}

#[test]
fn a_job_file_without_a_final_bed_validates_reads_and_says_it_cannot_be_continued() {
    // What `write_job` writes is what job files were before the final state.
    let d = scratch("nobed");
    let p = d.join("j.h5");
    write_job(&p, &meta(), &output()).unwrap();
    validate_job(&p, "abc").unwrap();
    read_job(&p).unwrap();
    let e = read_job_bed(&p).unwrap_err().to_string();
    assert!(
        e.contains("holds no final bed state (group `final_state`)"),
        "{e}"
    );
    assert!(e.starts_with(&p.display().to_string()), "{e}");
    // Arrays of different lengths are refused, not truncated.
    write_job_with_bed(&p, &meta(), &output(), &bed()).unwrap();
    {
        let f = File::open_rw(&p).unwrap();
        let g = f.group("final_state").unwrap();
        g.unlink("vy").unwrap();
        put_f64s(&g, &s::FINAL_STATE_VY, &[1.0]).unwrap();
        digest::stamp(&f).unwrap();
    }
    let e = read_job_bed(&p).unwrap_err().to_string();
    assert!(e.contains("differ in length"), "{e}");
}

#[test]
fn movie_frames_are_written_and_read_back_and_absent_ones_read_as_none() {
    let d = scratch("frames");
    let path = d.join("job.h5");
    let out = output();
    write_job(&path, &meta(), &out).unwrap();
    assert_eq!(read_job_frames(&path).unwrap(), out.frames);
    let m = out.frames.as_ref().unwrap();
    assert!(
        (m.q(1) - 0.3).abs() < 1e-7,
        "the frame's q is the job's q at sample 2"
    );
    let mut off = output();
    off.frames = None;
    write_job(&path, &meta(), &off).unwrap();
    assert_eq!(read_job_frames(&path).unwrap(), None);
    validate_job(&path, "abc").unwrap();
}

#[test]
fn regimes_and_segregation_are_written_and_read_back() {
    let d = scratch("regimes");
    let p = d.join("j.h5");
    let mut out = output();
    let split = FluxSplit {
        q_creep: vec![0.1, 0.15, 0.2],
        q_saltation: vec![0.0, 0.05, 0.1],
        frac_rest: vec![1.0, 0.5, 0.5],
        frac_creep: vec![0.0, 0.4, 0.3],
        frac_saltation: vec![0.0, 0.1, 0.2],
        q_creep_sat: 0.175,
        q_creep_sat_stderr: 0.01,
        q_saltation_sat: 0.075,
        q_saltation_sat_stderr: 0.02,
        flights_creep: 3,
        ..FluxSplit::none("test")
    };
    out.regimes = Some(sediment_core::RegimeSeries {
        t: vec![0.0, 0.5, 1.0],
        bed_surface: vec![3.0, 3.1, 3.2],
        top_hits: vec![0.0, 2.0, 0.0],
        top_hits_per_t0: 1.0,
        lead_criterion: "hop".into(),
        hop: FluxSplit {
            q_creep_sat: 0.2,
            ..split.clone()
        },
        free_flight: split.clone(),
        pdf: FluxSplit::none("pdf"),
    });
    out.segregation = Some(sediment_core::SegregationSeries {
        t: vec![0.0, 0.5, 1.0],
        mean_height_large: vec![1.0, 1.2, 1.4],
        mean_height_small: vec![1.0, 1.0, 1.0],
        index: vec![0.0, 0.4, 0.8],
        index_sat: 0.6,
        index_sat_stderr: 0.1,
        index_transient_length: 0.5,
        definition: "test".into(),
    });
    write_job(&p, &meta(), &out).unwrap();
    validate_job(&p, "abc").unwrap();
    let r = read_job(&p).unwrap();
    let free = &r.regimes.free_flight;
    assert_eq!(
        (
            free.q_creep_sat,
            free.q_saltation_sat,
            free.q_saltation_sat_stderr
        ),
        (0.175, 0.075, 0.02)
    );
    assert_eq!((r.regimes.hop.q_creep_sat, free.flights_creep), (0.2, 3));
    assert!(
        free.q_creep.is_empty(),
        "aggregation keeps steady values only"
    );
    let series = read_job_split_series(&p, sediment_core::SplitCriterion::FreeFlight).unwrap();
    assert_eq!(series.q_creep, split.q_creep);
    assert_eq!(
        (r.regimes.top_hits_per_t0, r.segregation_index_sat),
        (1.0, 0.6)
    );
    // Off: NaN values, and the layout is still complete.
    write_job(&p, &meta(), &output()).unwrap();
    validate_job(&p, "abc").unwrap();
    let r = read_job(&p).unwrap();
    assert!(r.regimes.hop.q_creep_sat.is_nan() && r.segregation_index_sat.is_nan());
}

#[test]
fn job_file_round_trips_and_validates() {
    let d = scratch("roundtrip");
    let p = d.join("j.h5");
    write_job(&p, &meta(), &output()).unwrap();
    validate_job(&p, "abc").unwrap();
    let r = read_job(&p).unwrap();
    assert_eq!(r.meta, meta());
    assert_eq!(r.flux.q, vec![0.1, 0.2, 0.3]);
    assert_eq!(r.q_sat, 0.25);
    assert_eq!(r.pdf, vec![0.375, 0.625]);
    // One overflow in 3 samples of 60 grains.
    assert_eq!(r.pdf_outside, 1.0 / 180.0);
    assert_eq!(r.stop, output().stop);
    assert!(r.stop.converged());
    assert_eq!(read_job_stop(&p).unwrap(), output().stop);
    assert_eq!(r.stationarity, output().stationarity);
    assert_eq!(
        std::fs::read_dir(&d).unwrap().count(),
        1,
        "no temporary left"
    );
}

#[test]
fn a_job_file_without_the_stationarity_test_validates_and_reads_none() {
    let d = scratch("no-stationarity");
    let p = d.join("j.h5");
    let mut out = output();
    out.stationarity = None;
    write_job(&p, &meta(), &out).unwrap();
    validate_job(&p, "abc").unwrap();
    let f = File::open(&p).unwrap();
    assert!(f
        .group(s::STATIONARITY.path)
        .unwrap()
        .attr_names()
        .unwrap()
        .is_empty());
    assert_eq!(read_job(&p).unwrap().stationarity, None);
}

#[test]
fn stale_hash_and_truncation_are_rejected() {
    let d = scratch("invalid");
    let p = d.join("j.h5");
    write_job(&p, &meta(), &output()).unwrap();
    let e = validate_job(&p, "other").unwrap_err().to_string();
    assert!(e.contains("params_hash"), "{e}");
    let bytes = std::fs::read(&p).unwrap();
    std::fs::write(&p, &bytes[..bytes.len() / 2]).unwrap();
    assert!(validate_job(&p, "abc").is_err());
    std::fs::write(&p, b"").unwrap();
    assert!(validate_job(&p, "abc").is_err());
}

#[test]
fn a_job_file_without_its_stop_record_is_rejected() {
    // What a file written before the stop record existed looks like.
    let d = scratch("nostop");
    let p = d.join("j.h5");
    write_job(&p, &meta(), &output()).unwrap();
    File::open_rw(&p).unwrap().unlink("stop").unwrap();
    let e = validate_job(&p, "abc").unwrap_err().to_string();
    assert!(e.contains("group `stop` is missing"), "{e}");
}

#[test]
fn rewriting_gives_an_identical_dump() {
    let d = scratch("dump");
    let (a, b) = (d.join("a.h5"), d.join("b.h5"));
    write_job(&a, &meta(), &output()).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1100));
    let mut m = meta();
    m.wall_seconds = 99.0;
    write_job(&b, &m, &output()).unwrap();
    assert_ne!(dump(&a, &[]).unwrap(), dump(&b, &[]).unwrap());
    assert_eq!(
        dump(&a, &["wall_seconds"]).unwrap(),
        dump(&b, &["wall_seconds"]).unwrap()
    );
    assert!(dump(&a, &[])
        .unwrap()
        .iter()
        .any(|l| l.starts_with("/pdf/density [2, 2]")));
}

/// A job file the binary of commit f22bf12 wrote (`sweep single --u-star 8 --t-end 4 --set
/// box.width=8 --set grains.init.layers=3 --set observe.frames=null --set
/// observe.pdf.bins=20`), in the layout before the splits had groups.
fn legacy_fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/legacy-job-f22bf12.h5")
}

#[test]
fn a_job_file_of_the_old_layout_validates_and_reads_as_todays_run_of_it() {
    let path = legacy_fixture();
    let old = read_job(&path).unwrap();
    validate_job(&path, &old.meta.params_hash).unwrap();
    // The same scenario run now: the engine's physics did not change, so every value the
    // old layout kept comes back bit for bit, and what it did not keep reads as absent.
    let scenario: sediment_core::Scenario = serde_json::from_str(&old.meta.scenario_json).unwrap();
    let mut sim = sediment_core::Simulation::new(&scenario).unwrap();
    sim.run_to_end().unwrap();
    let now = sim.finish().regimes.unwrap();
    let then = read_job_regimes(&path).unwrap();
    assert_eq!((&then.t, &then.bed_surface), (&now.t, &now.bed_surface));
    let (a, b) = (&then.free_flight, &now.free_flight);
    assert_eq!(
        (&a.q_creep, &a.q_saltation, &a.frac_rest),
        (&b.q_creep, &b.q_saltation, &b.frac_rest)
    );
    assert_eq!(a.q_saltation_sat.to_bits(), b.q_saltation_sat.to_bits());
    assert_eq!((a.flights_creep, a.definition == b.definition), (0, true));
    let (a, b) = (&then.hop, &now.hop);
    assert_eq!(
        (&a.q_creep, &a.density_creep),
        (&b.q_creep, &b.density_creep)
    );
    assert_eq!(
        (a.flights_saltation, a.saltating_share.to_bits()),
        (b.flights_saltation, b.saltating_share.to_bits())
    );
    for (x, y) in a.frac_creep.iter().zip(&b.frac_creep) {
        assert!((x - y).abs() <= 2e-16, "in-bed + low hops {x} vs {y}");
    }
    let (a, b) = (&then.pdf, &now.pdf);
    assert_eq!(a.q_saltation_sat.to_bits(), b.q_saltation_sat.to_bits());
    assert_eq!(a.split_velocity.to_bits(), b.split_velocity.to_bits());
    assert!(old.grain_stress.is_none(), "the old layout had no tau_g");
}
