//! The `sweep` binary: parses the command line and maps the one `Result` to an exit code.
//! Every error is one line on stderr (`--verbose` adds the full text of each cause).

use clap::Parser;
use sweep::one_line;

fn main() -> std::process::ExitCode {
    let cli = match sweep::cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_error(e),
    };
    let verbose = cli.verbose;
    match sweep::cli::dispatch(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", one_line::flatten(&format!("{e:#}")));
            if verbose {
                eprintln!("{e:?}");
            }
            std::process::ExitCode::FAILURE
        }
    }
}

/// Help and version print as clap renders them; a usage error is its first line (which
/// names the argument and the value) and a pointer to `--help`.
fn usage_error(e: clap::Error) -> std::process::ExitCode {
    use clap::error::ErrorKind;
    if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion)
        || matches!(
            e.kind(),
            ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
        )
    {
        e.exit();
    }
    let text = e.render().to_string();
    let first = text.lines().next().unwrap_or("invalid arguments");
    let first = first.strip_prefix("error: ").unwrap_or(first);
    eprintln!("error: {first} (`sweep --help` or `sweep <command> --help` lists the arguments)");
    std::process::ExitCode::from(2)
}
