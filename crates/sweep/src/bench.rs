//! `sweep bench`: engine benchmarks (stub; owned by the lead).

/// Arguments of `sweep bench`.
#[derive(clap::Args, Debug)]
pub struct BenchArgs {
    /// Print machine-readable JSON.
    #[arg(long)]
    pub json: bool,
    /// Short runs only.
    #[arg(long)]
    pub quick: bool,
}

/// Runs the benchmarks.
pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    let _ = args;
    anyhow::bail!("sweep bench is not built yet")
}
