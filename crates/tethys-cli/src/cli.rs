//! The command-line grammar (clap derive): every subcommand, its flags and its help text.

use crate::gains::GainsArgs;
use crate::overrides::{Override, parse_set};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

const MAIN_EXAMPLES: &str = "\
Examples:
  tethys scenario init --out my-arm.toml      write a commented scenario to edit
  tethys check my-arm.toml                    validate it (no simulation)
  tethys run scenarios/paper.toml --controller cnft-asta
  tethys compare scenarios/paper.toml --set timing.T=5
  tethys sweep scenarios/sweeps/sweep-mass.toml --threads 2
  tethys gains --k1 15 --k2 0.1 --json

Exit status: 0 success; 1 bad input (scenario or sweep file, an override, an output folder
that cannot be written, a failed run); 2 a malformed command line.
Scenario files: docs/scenarios.md. Examples: scenarios/*.toml.";

const RUN_EXAMPLES: &str = "\
Examples:
  tethys run scenarios/paper.toml
      runs the first controller (smc) of the paper scenario for T = 20 s
  tethys run scenarios/paper.toml --controller cnft-asta --out results/proposed
  tethys run my-arm.toml --set timing.T=2 --set nominal.mass_factor=0.8

Writes into the output folder (default tethys-out/<scenario>/<controller>/):
  trace.csv        one line per controller sample (t, q, dq, qd, e, u, s, dhat, dtrue, al, be)
  metrics.json     every metric per joint, the outcome (stop reason), timing, scenario name
  scenario.toml    the scenario exactly as run (overrides applied, defaults written out)
  tracking.svg, control.svg, errors.svg, disturbance.svg, gains.svg (where they exist)
The files appear only when the run and every file succeeded, and then replace the earlier
output of tethys in that folder as a whole (a folder with other files is refused;
docs/scenarios.md, \"Output folders\"). A run that diverges is not an error: the summary and
metrics.json say when and why it stopped. A controller named `compare` runs into compare_/.";

const COMPARE_EXAMPLES: &str = "\
Examples:
  tethys compare scenarios/paper.toml
      the four controllers of Table 2 under the same plant, reference and disturbance
  tethys compare scenarios/mass-mismatch.toml --controller nftsm --controller cnft-asta
  tethys compare my-arm.toml --set timing.T=5 --out results/compare

Writes into the output folder (default tethys-out/<scenario>/compare/):
  compare.md       Table 2 (IAE, RMSE, ECI per controller and link) and the other indices
  compare.csv      one row per controller with every metric
  compare.json     every run's outcome and metrics
  trace_<name>.csv one trace per controller
  scenario.toml    the scenario exactly as run
  tracking.svg, control.svg, errors.svg, disturbance.svg, gains.svg: all controllers overlaid
They replace the earlier output of tethys in that folder as a whole, as for `tethys run`.";

const SWEEP_EXAMPLES: &str = "\
Examples:
  tethys sweep scenarios/sweeps/sweep-mass.toml
  tethys sweep scenarios/sweeps/sweep-mass.toml --threads 2 --set timing.T=2
  tethys sweep my-sweep.toml --shard 3/10 --out results     (shard 3 of 10)
  tethys sweep my-sweep.toml --shard auto/10 --out results  (in a job array: the index from
                                                              $SLURM_ARRAY_TASK_ID)
  tethys sweep merge results --out results/runs.csv
  tethys sweep plan my-sweep.toml --shards 10 --emit slurm --out results
  tethys sweep status results

The sweep file names a scenario and the keys to vary ([grid] lists, [monte_carlo]
distributions); see the \"Sweeps\" section of docs/scenarios.md. Writes runs.csv (one row per
run and controller: run index, parameter values, status, metrics), summary.md and summary.csv
(mean, sd, min, p5, p50, p95, max of every metric per controller, over completed runs), and
runs.manifest.json (where the rows come from: hashes of the sweep file, of the scenario with
every override and of the files it reads, the seed, the counts, the tool version).
The same seed gives the same rows, whatever --threads and --shard.

Sharding: --shard I/N (0-based: I = 0 … N-1) runs only the runs whose index ≡ I (mod N) and
writes runs.shard-I-of-N.csv and its manifest; `tethys sweep merge` joins the shards of one
sweep, and refuses shards of different sweeps, missing, duplicate or incomplete shards.
--shard auto/N takes I from $SLURM_ARRAY_TASK_ID (Slurm), $HQ_TASK_ID (HyperQueue) or
$PBS_ARRAY_INDEX (PBS).

Resuming: rows are appended to runs.partial.csv (runs.shard-I-of-N.partial.csv) as runs
finish, one whole line at a time. SIGTERM (how Slurm stops a job), SIGINT or a kill leaves
them there; the same command run again keeps the finished runs, runs the others, and writes
the same file as an uninterrupted run.";

const PLAN_EXAMPLES: &str = "\
Examples:
  tethys sweep plan my-sweep.toml --shards 40 --emit slurm --out results --time 02:00:00
  bash results/slurm/submit.sh               submits the 40 shards and the merge job
  bash results/slurm/submit.sh 3,17          resubmits shards 3 and 17, and the merge job
  tethys sweep plan my-sweep.toml --shards 16 --emit parallel --out results
  bash results/parallel/run.sh               GNU parallel in one allocation, then the merge

Writes OUT/slurm/ (shards.sbatch: a job array of `tethys sweep --shard auto/N`, one log per
task in OUT/slurm/logs/; merge.sbatch: `tethys sweep merge OUT` once every task has ended,
which fails with the missing or incomplete shards and the command that resubmits them;
submit.sh; README.md; plan.json), or OUT/parallel/ (run.sh, shard.sh, README.md, plan.json).
Prints the number of runs, the CPU time estimated from a short timed probe (3 runs on one
thread; --no-probe skips it) and the shard count that keeps each shard within --target-wall
(default: half of --time).";

const STATUS_EXAMPLES: &str = "\
Examples:
  tethys sweep status results

Lists the complete, incomplete (killed, or still running) and missing shards of a sweep's
output folder, from their manifests and the plan, and prints the command that resubmits the
shards that are not complete. Exit status 0 when every shard is complete, 1 otherwise.";

const MERGE_EXAMPLES: &str = "\
Examples:
  tethys sweep merge results                 every shard in the folder, into results/runs.csv
  tethys sweep merge out/runs.shard-0-of-2.csv out/runs.shard-1-of-2.csv --out out/runs.csv

Every file must be a complete shard written by `tethys sweep` (its manifest beside it, its rows
as the manifest records them), all of one sweep (the same sweep file, scenario with its
overrides, referenced files, seed, run count, controllers and tool version), every shard
exactly once. Sorts the rows by run index and writes FILE plus summary.md and summary.csv
beside it. The merged file equals the unsharded runs.csv byte for byte.";

const GAINS_EXAMPLES: &str = "\
Examples:
  tethys gains                                  Table 1's gains (k1 = 15, k2 = 0.1)
  tethys gains --k1 1 --k2 100 --alpha 1 --beta 25 --lambda-m 1 --lambda-M 1.5 --delta 0.2
  tethys gains --edot-min 0.05 --edot-max 0.5 --json

`cargo xtask gains` runs this command. The exit status is 0 whether or not the gains pass,
2 for bad input.";

const INIT_EXAMPLES: &str = "\
Examples:
  tethys scenario init                        writes scenario.toml (every key, commented)
  tethys scenario init --paper --out paper.toml
  tethys scenario init --out -                prints the template";

const CHECK_EXAMPLES: &str = "\
Examples:
  tethys check my-arm.toml
  tethys check scenarios/*.toml
  tethys check my-arm.toml --set 'controllers[0].k=30'

Validates scenario files and sweep files (a sweep file has a top-level `scenario` key; every
run of a sweep is checked) without simulating. Exit status 1 if any file is invalid.";

const INSPECT_EXAMPLES: &str = "\
Examples:
  tethys inspect scenarios/paper.toml --q 0.15,0.15 --dq 0.1,-0.2
  tethys inspect scenarios/alpha5-tracking.toml --q=1,0.5,1.5,1 --json
  tethys inspect scenarios/alpha5-tracking.toml --q 1,0.5,1.5,1 --nominal

Prints, at the state (q, q̇), the terms of (M + M_A) q̈ + C q̇ + G + τ_B + τ_D = τ: the mass
matrix (added mass included), C and C q̇, the rigid gravity G, the buoyancy τ_B, the drag τ_D,
their sum, the bias h and the forward dynamics q̈ at τ = 0 (without τ_edis). --json gives the
fields n, joint_names, mass_matrix, coriolis_matrix, coriolis_torque, gravity, buoyancy, drag,
hydrodynamics, bias and qdd (matrices as lists of rows).";

/// Run, compare and sweep the paper's underwater-manipulator controllers on your own scenarios.
///
/// The controllers are the proposed CNFT-ASTA with its HOSTDO disturbance observer and the
/// three sliding-mode baselines (SMC, NSM, NFTSM). The arm, the gains, the reference, the
/// disturbance, the sensor and the timing come from a TOML scenario file.
#[derive(Debug, Parser)]
#[command(name = "tethys", version, after_help = MAIN_EXAMPLES)]
pub(crate) struct Cli {
    /// Print no notes and no progress bar (errors still go to stderr).
    #[arg(long, short, global = true)]
    pub(crate) quiet: bool,

    /// What to do.
    #[command(subcommand)]
    pub(crate) command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub(crate) enum Command {
    /// Run one controller of a scenario: trace, metrics, figures and a summary table.
    #[command(after_help = RUN_EXAMPLES)]
    Run(RunArgs),
    /// Run every controller of a scenario under the same conditions and compare them (Table 2).
    #[command(after_help = COMPARE_EXAMPLES)]
    Compare(CompareArgs),
    /// Run a grid or Monte Carlo sweep over scenario parameters, in parallel; or merge shards.
    #[command(after_help = SWEEP_EXAMPLES)]
    Sweep(SweepCommand),
    /// Check the gain conditions (10)-(11) of Theorem 1 (the checker of `cargo xtask gains`).
    #[command(after_help = GAINS_EXAMPLES)]
    Gains(GainsArgs),
    /// Scenario files: write a commented template or the paper's scenario.
    #[command(subcommand)]
    Scenario(ScenarioCommand),
    /// Validate scenario or sweep files without running them.
    #[command(after_help = CHECK_EXAMPLES)]
    Check(CheckArgs),
    /// Print the plant's (or the nominal model's) terms of eq. (1) at one state: M, C, C q̇,
    /// G, buoyancy, drag, the bias and q̈ at τ = 0.
    #[command(after_help = INSPECT_EXAMPLES)]
    Inspect(InspectArgs),
}

/// `tethys inspect`.
#[derive(Debug, Args)]
pub(crate) struct InspectArgs {
    /// The scenario file (TOML, see docs/scenarios.md).
    #[arg(value_name = "SCENARIO.toml")]
    pub(crate) scenario: PathBuf,

    /// The joint positions q, one per joint, comma-separated (rad or m) [default: 0 on every
    /// joint]. Negative values work as `--q -1.2,0.3` and `--q=-1.2,0.3`.
    #[arg(long, value_name = "Q1,Q2,…", allow_hyphen_values = true)]
    pub(crate) q: Option<String>,

    /// The joint velocities q̇, one per joint, comma-separated [default: 0 on every joint].
    #[arg(long, value_name = "DQ1,DQ2,…", allow_hyphen_values = true)]
    pub(crate) dq: Option<String>,

    /// The nominal model's terms (what the controllers believe) instead of the true plant's.
    #[arg(long)]
    pub(crate) nominal: bool,

    /// Print JSON instead of tables.
    #[arg(long)]
    pub(crate) json: bool,

    /// Overrides.
    #[command(flatten)]
    pub(crate) set: SetArgs,
}

/// `--set KEY=VALUE`, shared by the commands that read a scenario.
#[derive(Clone, Debug, Default, Args)]
pub(crate) struct SetArgs {
    /// Override a numeric scenario key: `--set timing.T=0.5` (T is `timing.t_end`, Ts is
    /// `timing.ts`), `--set nominal.mass_factor=0.8`, `--set 'controllers[3].k1=10'`,
    /// `--set 'initial.q0[0]=0.3'` (quote keys with [ ] for the shell). Repeatable; applied in
    /// order after the file is read.
    #[arg(long = "set", value_name = "KEY=VALUE", value_parser = parse_set)]
    pub(crate) set: Vec<Override>,
}

/// `tethys run`.
#[derive(Debug, Args)]
pub(crate) struct RunArgs {
    /// The scenario file (TOML, see docs/scenarios.md).
    #[arg(value_name = "SCENARIO.toml")]
    pub(crate) scenario: PathBuf,

    /// The output folder [default: tethys-out/<scenario>/<controller>/].
    #[arg(long, short, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,

    /// The controller to run, by name [default: the first of the scenario].
    #[arg(long, short, value_name = "NAME")]
    pub(crate) controller: Option<String>,

    /// Overrides.
    #[command(flatten)]
    pub(crate) set: SetArgs,

    /// Do not draw the SVG figures.
    #[arg(long)]
    pub(crate) no_plots: bool,
}

/// `tethys compare`.
#[derive(Debug, Args)]
pub(crate) struct CompareArgs {
    /// The scenario file (TOML, see docs/scenarios.md).
    #[arg(value_name = "SCENARIO.toml")]
    pub(crate) scenario: PathBuf,

    /// The output folder [default: tethys-out/<scenario>/compare/].
    #[arg(long, short, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,

    /// Compare only these controllers, by name (repeatable) [default: all, in file order].
    #[arg(long = "controller", short, value_name = "NAME")]
    pub(crate) controllers: Vec<String>,

    /// Overrides.
    #[command(flatten)]
    pub(crate) set: SetArgs,

    /// Do not draw the SVG figures.
    #[arg(long)]
    pub(crate) no_plots: bool,
}

/// `tethys sweep`: run a sweep file, or `tethys sweep merge`.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub(crate) struct SweepCommand {
    /// `merge`.
    #[command(subcommand)]
    pub(crate) action: Option<SweepAction>,

    /// Running a sweep file.
    #[command(flatten)]
    pub(crate) run: SweepArgs,
}

/// The subcommands of `tethys sweep`.
#[derive(Debug, Subcommand)]
pub(crate) enum SweepAction {
    /// Merge the shards of one sweep (`runs.shard-I-of-N.csv`, or their folder) into one runs
    /// file and its summary.
    #[command(after_help = MERGE_EXAMPLES)]
    Merge(MergeArgs),
    /// Write a ready-to-submit cluster job (Slurm array or GNU parallel) for a sharded sweep,
    /// with a cost estimate.
    #[command(after_help = PLAN_EXAMPLES)]
    Plan(Box<PlanArgs>),
    /// List the complete, incomplete and missing shards of a sweep's output folder.
    #[command(after_help = STATUS_EXAMPLES)]
    Status(StatusArgs),
}

/// Running a sweep file.
#[derive(Debug, Args)]
pub(crate) struct SweepArgs {
    /// The sweep file (TOML, see the "Sweeps" section of docs/scenarios.md).
    #[arg(value_name = "SWEEP.toml", required = true)]
    pub(crate) sweep: Option<PathBuf>,

    /// The output folder [default: tethys-out/<sweep>/].
    #[arg(long, short, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,

    /// Run only shard I of N (0-based, I = 0 … N-1): the runs whose index ≡ I (mod N).
    /// `auto/N` takes I from the scheduler: $SLURM_ARRAY_TASK_ID, $HQ_TASK_ID or
    /// $PBS_ARRAY_INDEX.
    #[arg(long, value_name = "I/N", value_parser = parse_shard_arg)]
    pub(crate) shard: Option<ShardArg>,

    /// Worker threads [default: one per core].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    pub(crate) threads: Option<u16>,

    /// The seed, invalid runs and overrides.
    #[command(flatten)]
    pub(crate) options: SweepOptions,
}

/// What `tethys sweep` and `tethys sweep plan` (which passes them on to every shard) take
/// besides the sweep file.
#[derive(Debug, Args)]
pub(crate) struct SweepOptions {
    /// Replace the sweep file's `seed`.
    #[arg(long, value_name = "SEED")]
    pub(crate) seed: Option<u64>,

    /// Record runs whose parameters make an invalid scenario as `invalid` rows instead of
    /// stopping before any simulation.
    #[arg(long)]
    pub(crate) skip_invalid: bool,

    /// Overrides of the swept scenario, applied after the sweep file's [set] table.
    #[command(flatten)]
    pub(crate) set: SetArgs,
}

/// `tethys sweep merge`.
#[derive(Debug, Args)]
pub(crate) struct MergeArgs {
    /// The shard files to merge, or one output folder (every shard in it).
    #[arg(value_name = "FILES|DIR", required = true)]
    pub(crate) files: Vec<PathBuf>,

    /// The merged runs file (summary.md and summary.csv are written beside it) [default, for
    /// a folder: DIR/runs.csv].
    #[arg(long, short, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,

    /// The number of runs the sweep has (checks that none is missing at the end).
    #[arg(long, value_name = "N")]
    pub(crate) runs: Option<u64>,

    /// Do not write summary.md and summary.csv.
    #[arg(long)]
    pub(crate) no_summary: bool,
}

/// What `tethys sweep plan` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Emit {
    /// A Slurm job array (sbatch), its merge job and submit.sh.
    Slurm,
    /// A GNU parallel script for one big allocation, with --joblog and --resume.
    Parallel,
}

/// `tethys sweep plan`.
#[derive(Debug, Args)]
pub(crate) struct PlanArgs {
    /// The sweep file.
    #[arg(value_name = "SWEEP.toml")]
    pub(crate) sweep: PathBuf,

    /// The number of shards (array tasks).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub(crate) shards: u64,

    /// What to write.
    #[arg(long, value_enum, value_name = "KIND")]
    pub(crate) emit: Emit,

    /// The sweep's output folder; the scripts go in OUT/slurm/ or OUT/parallel/ [default:
    /// tethys-out/<sweep>/].
    #[arg(long, short, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,

    /// The seed, invalid runs and overrides, passed on to every shard.
    #[command(flatten)]
    pub(crate) options: SweepOptions,

    /// Slurm: at most K array tasks at a time (`--array=0-(N-1)%K`).
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u64).range(1..))]
    pub(crate) max_concurrent: Option<u64>,

    /// Slurm: CPUs per task (also each shard's --threads).
    #[arg(long, value_name = "C", default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..))]
    pub(crate) cpus_per_task: u16,

    /// Slurm: memory per task, as sbatch takes it (`500M`, `2G`).
    #[arg(long, value_name = "MEM", default_value = "2G")]
    pub(crate) mem: String,

    /// Slurm: time limit per task, as sbatch takes it (`MM`, `HH:MM:SS`, `D-HH:MM`, …).
    #[arg(long, value_name = "TIME", default_value = "01:00:00")]
    pub(crate) time: String,

    /// Slurm: the partition (queue).
    #[arg(long, value_name = "NAME")]
    pub(crate) partition: Option<String>,

    /// Slurm: the account to charge.
    #[arg(long, value_name = "NAME")]
    pub(crate) account: Option<String>,

    /// The wall time a shard should stay within, for the suggested shard count [default: half
    /// of --time].
    #[arg(long, value_name = "TIME")]
    pub(crate) target_wall: Option<String>,

    /// Slurm's MaxArraySize on your cluster (more shards than this are refused).
    #[arg(long, value_name = "N", default_value_t = 1001)]
    pub(crate) max_array_size: u64,

    /// Skip the timed probe runs (no CPU time estimate).
    #[arg(long)]
    pub(crate) no_probe: bool,

    /// The tethys executable the scripts call [default: this one].
    #[arg(long, value_name = "PATH")]
    pub(crate) tethys: Option<PathBuf>,
}

/// `tethys sweep status`.
#[derive(Debug, Args)]
pub(crate) struct StatusArgs {
    /// The sweep's output folder.
    #[arg(value_name = "DIR")]
    pub(crate) dir: PathBuf,
}

/// `--shard`: a shard, or `auto/N` (the index from the scheduler's environment).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ShardArg {
    /// `I/N`.
    Index(Shard),
    /// `auto/N`.
    Auto {
        /// N.
        count: u64,
    },
}

/// The environment variables that hold an array task's index, in the order they are read.
pub(crate) const TASK_INDEX_VARIABLES: [(&str, &str); 3] = [
    ("SLURM_ARRAY_TASK_ID", "Slurm"),
    ("HQ_TASK_ID", "HyperQueue"),
    ("PBS_ARRAY_INDEX", "PBS"),
];

impl ShardArg {
    /// The shard, with `auto/N`'s index read from the first of [`TASK_INDEX_VARIABLES`] set.
    ///
    /// # Errors
    /// A usage error (exit status 2) outside a job array, or for an index that is not one of
    /// the N shards.
    pub(crate) fn resolve(self) -> Result<Shard, crate::error::CliError> {
        self.resolve_with(|k| std::env::var(k).ok())
    }

    /// As [`resolve`](Self::resolve), with `env` for the environment.
    pub(crate) fn resolve_with(
        self,
        env: impl Fn(&str) -> Option<String>,
    ) -> Result<Shard, crate::error::CliError> {
        use crate::error::CliError;
        let count = match self {
            Self::Index(s) => return Ok(s),
            Self::Auto { count } => count,
        };
        let Some((var, scheduler, text)) = TASK_INDEX_VARIABLES
            .iter()
            .find_map(|(v, s)| env(v).map(|t| (*v, *s, t)))
        else {
            return Err(CliError::usage(format!(
                "--shard auto/{count} takes the shard index from a job array task's environment \
                 ($SLURM_ARRAY_TASK_ID, $HQ_TASK_ID or $PBS_ARRAY_INDEX), and none is set: this \
                 is not running under a scheduler; give the index yourself, as --shard 0/{count}"
            )));
        };
        let index: u64 = text.trim().parse().map_err(|_| {
            CliError::usage(format!(
                "--shard auto/{count}: ${var} ({scheduler}) is `{text}`, not a shard index"
            ))
        })?;
        if index >= count {
            return Err(CliError::usage(format!(
                "--shard auto/{count}: ${var} ({scheduler}) is {index}, and shards are numbered \
                 from 0 to {}: submit the array as --array=0-{} (tethys sweep plan writes it)",
                count - 1,
                count - 1
            )));
        }
        Ok(Shard { index, count })
    }
}

/// Parses `I/N` or `auto/N`.
pub(crate) fn parse_shard_arg(text: &str) -> Result<ShardArg, String> {
    match text.split_once('/') {
        Some((i, n)) if i.trim().eq_ignore_ascii_case("auto") => {
            let count: u64 = n
                .trim()
                .parse()
                .map_err(|_| format!("`{}` is not a shard count (1, 2, …)", n.trim()))?;
            if count == 0 {
                return Err("the shard count must be at least 1".to_owned());
            }
            Ok(ShardArg::Auto { count })
        }
        _ => parse_shard(text).map(ShardArg::Index),
    }
}

pub(crate) use tethys_scenario::sweep::Shard;

/// Parses `I/N` with 0 ≤ I < N.
pub(crate) fn parse_shard(text: &str) -> Result<Shard, String> {
    let (i, n) = text
        .split_once('/')
        .ok_or_else(|| format!("expected I/N, for example 0/4 (got `{text}`)"))?;
    let index: u64 = i
        .trim()
        .parse()
        .map_err(|_| format!("`{}` is not a shard index (0, 1, 2, …)", i.trim()))?;
    let count: u64 = n
        .trim()
        .parse()
        .map_err(|_| format!("`{}` is not a shard count (1, 2, …)", n.trim()))?;
    if count == 0 {
        return Err("the shard count must be at least 1".to_owned());
    }
    if index >= count {
        return Err(format!(
            "shard {index} of {count} does not exist: shards are numbered from 0 to {} \
             (0-based, like $SLURM_ARRAY_TASK_ID)",
            count - 1
        ));
    }
    Ok(Shard { index, count })
}

/// `tethys scenario …`.
#[derive(Debug, Subcommand)]
pub(crate) enum ScenarioCommand {
    /// Write a commented example scenario (every key with its default), or the paper's.
    #[command(after_help = INIT_EXAMPLES)]
    Init(InitArgs),
}

/// `tethys scenario init`.
#[derive(Debug, Args)]
pub(crate) struct InitArgs {
    /// Write the paper's reproduction scenario (scenarios/paper.toml) instead of the template.
    #[arg(long)]
    pub(crate) paper: bool,

    /// The file to write (`-` for standard output) [default: scenario.toml, or paper.toml with
    /// --paper].
    #[arg(long, short, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,

    /// Overwrite the file if it exists.
    #[arg(long)]
    pub(crate) force: bool,
}

/// `tethys check`.
#[derive(Debug, Args)]
pub(crate) struct CheckArgs {
    /// Scenario or sweep files.
    #[arg(value_name = "FILE", required = true)]
    pub(crate) files: Vec<PathBuf>,

    /// Overrides, applied to every scenario.
    #[command(flatten)]
    pub(crate) set: SetArgs,
}

#[cfg(test)]
mod tests;
