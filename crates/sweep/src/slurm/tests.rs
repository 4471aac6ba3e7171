use super::client::{ours_in_queue, parse_parsable};
use super::plan::{job_name, slurm_safe_path, valid_time};
use super::scripts::{array_spec, shell_quote};
use super::*;
use std::path::Path;

#[test]
fn array_spec_collapses_runs_and_appends_the_cap() {
    assert_eq!(array_spec(&[0, 1, 2, 3], Some(2)), "0-3%2");
    assert_eq!(array_spec(&[3, 7, 8, 9, 12], None), "3,7-9,12");
    assert_eq!(array_spec(&[5], Some(1)), "5%1");
}

#[test]
fn time_accepts_slurm_hms_and_days_only() {
    for ok in ["00:10:00", "1:00:00", "2-12:00:00", "100:59:59"] {
        assert!(valid_time(ok), "{ok}");
    }
    for bad in ["10", "10:00", "00:60:00", "1-2", "a:00:00", "00:1:00", ""] {
        assert!(!valid_time(bad), "{bad}");
    }
}

#[test]
fn parsable_output_may_carry_a_cluster_name() {
    assert_eq!(parse_parsable("42\n").unwrap(), 42);
    assert_eq!(parse_parsable("42;big\n").unwrap(), 42);
    assert!(parse_parsable("Submitted batch job 42").is_err());
}

#[test]
fn shell_quote_leaves_plain_words_and_quotes_the_rest() {
    assert_eq!(shell_quote("/a/b-c.h5"), "/a/b-c.h5");
    assert_eq!(shell_quote("it's"), r"'it'\''s'");
    assert_eq!(shell_quote(""), "''");
}

fn plan() -> Plan {
    Plan {
        dir: "/scratch/u/run1".into(),
        sweep_bin: "/opt/bin/sweep".into(),
        job_name: "sweep-run1".into(),
        partition: Some("short".into()),
        time: Some("01:00:00".into()),
        cpus_per_task: 1,
        max_parallel: Some(4),
        checkpoint_seconds: Some(30.0),
        sbatch_options: vec!["--account=phys".into()],
        resume: false,
        submit: false,
    }
}

#[test]
fn array_script_runs_the_task_index_by_absolute_paths() {
    let s = plan().array_script();
    assert!(s.starts_with("#!/bin/bash\n"));
    assert!(s.contains("#SBATCH --output=/scratch/u/run1/slurm/logs/array-%A_%a.out\n"));
    assert!(s.contains("#SBATCH --partition=short\n"));
    assert!(s.contains("#SBATCH --time=01:00:00\n"));
    assert!(s.contains("#SBATCH --cpus-per-task=1\n"));
    assert!(s.contains("#SBATCH --account=phys\n"));
    assert!(s.contains(
        "exec /opt/bin/sweep run-job /scratch/u/run1 --checkpoint-seconds 30 --index \"$SLURM_ARRAY_TASK_ID\"\n"
    ));
    assert!(
        !s.contains("#SBATCH --array"),
        "indices belong on the command line"
    );
}

#[test]
fn aggregate_script_aggregates_without_task_limits() {
    let s = plan().aggregate_script();
    assert!(s.contains("#SBATCH --job-name=sweep-run1-aggregate\n"));
    assert!(s.contains("exec /opt/bin/sweep aggregate /scratch/u/run1\n"));
    assert!(!s.contains("--time"));
}

#[test]
fn submit_commands_chain_the_aggregation_with_afterany() {
    let s = plan().submit_commands(&[3, 7, 8]);
    assert_eq!(
        s,
        "array=$(sbatch --parsable --array=3,7-8%4 /scratch/u/run1/slurm/array.sh)\n\
         echo \"array job ${array%%;*}\"\n\
         echo \"aggregate job $(sbatch --parsable --dependency=afterany:\"${array%%;*}\" /scratch/u/run1/slurm/aggregate.sh)\"\n"
    );
    assert_eq!(
        plan().submit_commands(&[]),
        "echo \"aggregate job $(sbatch --parsable /scratch/u/run1/slurm/aggregate.sh)\"\n"
    );
}

#[test]
fn queued_jobs_are_ours_by_their_script_path() {
    let p = plan();
    let scripts = [p.array_script_path(), p.aggregate_script_path()];
    let squeue = "12|/scratch/u/run1/slurm/array.sh\n12|/scratch/u/run1/slurm/array.sh\n\
                  13|/scratch/u/run1/slurm/aggregate.sh\n14|/scratch/u/run10/slurm/array.sh\n\
                  15|(null)\n";
    assert_eq!(ours_in_queue(squeue, &scripts), [12, 13]);
    assert!(ours_in_queue("", &scripts).is_empty());
}

#[test]
fn paths_slurm_cannot_hold_are_refused() {
    assert!(slurm_safe_path(Path::new("/a/b_c-1.d")));
    assert!(!slurm_safe_path(Path::new("/a/b c")));
    assert!(!slurm_safe_path(Path::new("/a/100%")));
    assert_eq!(job_name(Path::new("/x/my run.1")), "sweep-my_run_1");
}

#[derive(clap::Parser)]
struct Wrap {
    #[command(flatten)]
    args: SlurmArgs,
}

fn never_created() -> PathBuf {
    std::env::temp_dir().join(format!("sweep-slurm-never-{}", std::process::id()))
}

fn parse(extra: &[&str]) -> SlurmArgs {
    use clap::Parser as _;
    let out = never_created().display().to_string();
    let base = ["sweep-slurm", "def.json", "--out", out.as_str()];
    Wrap::try_parse_from(base.iter().chain(extra))
        .expect("clap accepts the syntax")
        .args
}

#[test]
fn bad_options_are_refused_before_anything_is_written() {
    for (extra, needle) in [
        (&["--time", "90"][..], "--time"),
        (&["--max-parallel", "0"], "--max-parallel"),
        (&["--cpus-per-task", "0"], "--cpus-per-task"),
        (&["--checkpoint-seconds", "-1"], "--checkpoint-seconds"),
        (&["--partition", "a b"], "--partition"),
        (&["--sbatch-option", "--mem 2G"], "--sbatch-option"),
        (&["--sbatch-option=--array=0-3"], "--sbatch-option"),
    ] {
        let msg = Plan::from_args(&parse(extra)).unwrap_err().to_string();
        assert!(msg.contains(needle), "{extra:?}: {msg}");
    }
    assert!(!never_created().exists());
}
