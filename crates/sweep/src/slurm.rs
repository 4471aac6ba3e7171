//! `sweep slurm`: submission of a sweep as a Slurm job array (stub; owned by the Slurm engineer).

/// Arguments of `sweep slurm`.
#[derive(clap::Args, Debug)]
pub struct SlurmArgs {
    /// The sweep definition (JSON).
    pub sweep: std::path::PathBuf,
    /// Output directory.
    #[arg(long)]
    pub out: std::path::PathBuf,
}

/// Prepares and submits the job array.
pub fn run(args: &SlurmArgs) -> anyhow::Result<()> {
    let _ = args;
    anyhow::bail!("sweep slurm is not built yet")
}
