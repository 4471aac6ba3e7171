//! # sweep: the batch runner of sediment-core
//!
//! Sweep definitions, parallel jobs, HDF5 job files, resume, ensembles and flux-law fits.
//! The binary (`main.rs`) only maps one `Result` to an exit code; everything is here.
//! See docs/sweep.md for the user-facing description and the README's code map.
//!
//! The modules follow the data flow:
//! - [`define`]: the sweep definition, its expansion into jobs, job identity, canonical JSON;
//! - [`execute`]: running one job or many (checkpoints, thread pool, writer thread, progress);
//! - [`results`]: the results directory (paths, `sweep.json`, job states, one run at a time);
//! - [`store`]: the only module that touches HDF5 — the one schema of job files and
//!   `summary.h5`, and their writing, validation and reading;
//! - [`analyze`]: statistics, ensembles over seeds (`sweep aggregate`), flux-law fits;
//! - [`figures`]: `sweep plot`, drawn from `summary.h5` alone;
//! - [`movie`]: `sweep movie`, a job replayed from its scenario and drawn as a GIF / XYZ;
//! - [`report`]: `sweep report`, one self-contained HTML page of the summary and figures;
//! - [`slurm`], [`cli`]: the Slurm glue, the command line ([`scene_args`]: the flags that
//!   build one scene, for `single` and `diagnose`);
//! - [`harness`]: the developers' commands, behind the `harness` cargo feature: `bench`
//!   (`sweep bench`, the engine benchmarks) and `diagnose` (`sweep diagnose`, diagnostics
//!   of single runs: events by height, sleeping); without it, one line saying how to get them;
//! - [`output`]: the one stdout sink of every command (text or JSON; quiet on a closed pipe).
//! - [`atomic`]: how every file is created (temporary name, fsync, rename).
//!
//! Stable entry points for other front ends (the Slurm glue): [`results::sweep_dir::prepare`],
//! [`results::sweep_dir::load`], [`results::status::scan`], and `sweep run-job DIR --index I`.

pub mod analyze;
pub mod atomic;
#[cfg(feature = "harness")]
pub mod bench;
pub mod cli;
pub mod decay;
pub mod define;
#[cfg(feature = "harness")]
pub mod diagnose;
pub mod execute;
pub mod figures;
pub mod harness;
pub mod laws;
pub mod movie;
pub mod one_line;
pub mod output;
pub mod quote;
pub mod report;
pub mod results;
pub mod scene_args;
pub mod slurm;
pub mod store;

#[cfg(test)]
mod tests {
    /// The top-level `tests/*.rs` are wired into this crate by path in Cargo.toml (Cargo
    /// would not find them); a file without its `[[test]]` entry would never run.
    #[test]
    fn every_top_level_test_file_is_wired() {
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
        let manifest = include_str!("../Cargo.toml");
        let wired: std::collections::BTreeSet<String> = manifest
            .lines()
            .filter_map(|l| l.trim().strip_prefix("path = \"../../tests/"))
            .map(|l| l.trim_end_matches('"').to_string())
            .collect();
        let files: std::collections::BTreeSet<String> = std::fs::read_dir(format!("{root}/tests"))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".rs") && n != "support.rs")
            .collect();
        assert_eq!(
            wired, files,
            "tests/*.rs and the [[test]] entries of Cargo.toml differ"
        );
    }
}
