//! The harness, `sweep bench` (the module `bench`) and `sweep diagnose` (`diagnose`):
//! compiled only with the `harness` cargo feature, which also compiles the engine's
//! benchmark and stress scenes (`sediment-core/harness`). The binary a user installs
//! carries neither; a developer runs them with
//! `cargo run --release -p sweep --features harness -- bench …`.
//!
//! Owns what the command line sees of the harness: with the feature, the two commands'
//! arguments and runs; without it, both commands still parse (any arguments) and fail with
//! one line that gives the command to run instead.

#[cfg(feature = "harness")]
pub use crate::bench::{run as bench, BenchArgs};
#[cfg(feature = "harness")]
pub use crate::diagnose::{run as diagnose, DiagnoseArgs};

#[cfg(not(feature = "harness"))]
pub use absent::{bench, diagnose, Absent as BenchArgs, Absent as DiagnoseArgs};

#[cfg(not(feature = "harness"))]
mod absent {
    /// Whatever follows `sweep bench` or `sweep diagnose` in a build without the harness.
    #[derive(clap::Args, Debug)]
    pub struct Absent {
        /// The arguments, passed on to the command to run instead.
        #[arg(trailing_var_arg = true, allow_hyphen_values = true, hide = true)]
        pub args: Vec<String>,
    }

    /// `sweep bench …` without the harness.
    pub fn bench(a: &Absent) -> anyhow::Result<()> {
        Err(super::missing("bench", &a.args))
    }

    /// `sweep diagnose …` without the harness.
    pub fn diagnose(a: &Absent) -> anyhow::Result<()> {
        Err(super::missing("diagnose", &a.args))
    }
}

/// What a build without the harness answers `sweep <command> ARGS` with: the command that
/// runs it from the source tree.
pub fn missing(command: &str, args: &[String]) -> anyhow::Error {
    let mut line = format!("cargo run --release -p sweep --features harness -- {command}");
    for a in args {
        line.push(' ');
        line.push_str(&shell_word(a));
    }
    anyhow::anyhow!(
        "this sweep was built without the harness (`sweep {command}`); from the source tree run `{line}`"
    )
}

/// `s` as one shell word: as it is when it holds nothing a shell reads, else quoted.
fn shell_word(s: &str) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c);
    if !s.is_empty() && s.chars().all(plain) {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_build_without_the_harness_names_the_command_to_run_instead() {
        let args = ["accuracy", "--out", "/tmp/a b", "it's"].map(String::from);
        let e = missing("bench", &args).to_string();
        assert!(
            e.ends_with(
                r"`cargo run --release -p sweep --features harness -- bench accuracy --out '/tmp/a b' 'it'\''s'`"
            ),
            "{e}"
        );
    }
}
