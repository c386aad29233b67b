//! `toposafe`: the command-line front end. It wires the library crates together and owns argument
//! parsing, progress bars, file output and exit codes (0 success, 1 internal error, 2 bad input).

use clap::{CommandFactory, Parser, Subcommand};
use toposafe::{cmd, exit};

/// `--version`: the crate version and the git commit it was built from (build.rs).
const VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (",
    env!("TOPOSAFE_GIT_COMMIT"),
    ")"
);

/// Topological features and explainable safety regions for multi-robot navigation.
#[derive(Parser)]
#[command(name = "toposafe", version = VERSION, about, long_about = None)]
struct Cli {
    /// Warnings and errors only: no progress, no result lines.
    #[arg(short, long, global = true, conflicts_with = "verbose")]
    quiet: bool,
    /// Also each stage's start and time.
    #[arg(short, long, global = true)]
    verbose: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Persistent entropy (H0 Vietoris-Rips) of point clouds given as `cloud,x,y` CSV.
    Entropy(cmd::entropy::Args),
    /// Per-step entropy series and per-run statistics of a recorded positions file.
    Features(cmd::features::Args),
    /// Run a navground experiment (Cross scenario, HL behaviour) and write the runs table.
    Simulate(cmd::simulate::Args),
    /// Import another tool's recorded runs as a runs table: `toposafe import navground data.h5`.
    Import(cmd::import::Args),
    /// Write runs in another tool's format: `toposafe export navground RUN_DIR --out data.h5`.
    Export(cmd::export::Args),
    /// Merge sharded `simulate` outputs into one dataset.
    Merge(cmd::merge::Args),
    /// Fit the adjustable SVM and calibrate safety regions (probabilistic scaling, conformal).
    Regions(cmd::regions::Args),
    /// Global (SkopeRules) and local (Anchors) rules explaining safety regions.
    Rules(cmd::rules::Args),
    /// Online safety monitor: fit an early-warning model with a calibrated miss rate, evaluate it.
    Monitor(cmd::monitor::Args),
    /// Choose behaviour parameters before deployment: a box with a verified target rate.
    Design(cmd::design::Args),
    /// The whole paper end to end, with a report.
    Reproduce(cmd::reproduce::Args),
    /// Shell completions on stdout: `toposafe completions bash > ~/.local/share/bash-completion/completions/toposafe`.
    Completions {
        /// bash, zsh, fish, elvish or powershell.
        shell: clap_complete::Shell,
    },
    /// The man page (roff) on stdout: `toposafe man > toposafe.1; man ./toposafe.1`.
    Man,
}

fn main() {
    exit::install_panic_hook();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(err) if !err.use_stderr() => err.exit(), // --help, --version
        Err(err) => {
            // One line, like every other error: clap's first line plus a pointer to --help.
            // A list under the first line (the missing required arguments) is kept, joined.
            let text = err.to_string();
            let mut lines = text.lines();
            let first = lines.next().unwrap_or("invalid arguments");
            let first = first.strip_prefix("error: ").unwrap_or(first);
            let listed: Vec<&str> = lines
                .take_while(|l| l.starts_with("  "))
                .map(str::trim)
                .collect();
            if listed.is_empty() {
                eprintln!("error: {first} (see --help)");
            } else {
                eprintln!("error: {first} {} (see --help)", listed.join(", "));
            }
            std::process::exit(2);
        }
    };
    toposafe::progress::set_verbosity(match (cli.quiet, cli.verbose) {
        (true, _) => toposafe::progress::Verbosity::Quiet,
        (_, true) => toposafe::progress::Verbosity::Verbose,
        _ => toposafe::progress::Verbosity::Normal,
    });
    let result = match cli.command {
        Command::Entropy(a) => cmd::entropy::run(a),
        Command::Features(a) => cmd::features::run(a),
        Command::Simulate(a) => cmd::simulate::run(a),
        Command::Import(a) => cmd::import::run(a),
        Command::Export(a) => cmd::export::run(a),
        Command::Merge(a) => cmd::merge::run(a),
        Command::Regions(a) => cmd::regions::run(a),
        Command::Rules(a) => cmd::rules::run(a),
        Command::Monitor(a) => cmd::monitor::run(a),
        Command::Design(a) => cmd::design::run(a),
        Command::Reproduce(a) => cmd::reproduce::run(a),
        Command::Completions { shell } => {
            clap_complete::generate(
                shell,
                &mut Cli::command(),
                "toposafe",
                &mut std::io::stdout(),
            );
            Ok(())
        }
        Command::Man => clap_mangen::Man::new(Cli::command())
            .render(&mut std::io::stdout())
            .map_err(anyhow::Error::from),
    };
    if let Err(err) = result {
        std::process::exit(exit::report(&err));
    }
}
