//! `latdyn run`, `expand`, `validate`, `merge` and `slurm`: a study or a suite of them.

use super::common::{print_fitted, warn_failed, warn_foreign, Bar};
use crate::pipeline::{self, lock_folder};
use clap::Args;
use latdyn_core::Named;
use latdyn_core::{Error, Result};
use latdyn_store::manifest::Manifest;
use latdyn_study::{load, Grid, Study};
use latdyn_study::{RunOptions, DEFAULT_RUNS_PER_FILE};
use std::path::{Path, PathBuf};

#[derive(Debug, Args)]
pub struct RunArgs {
    /// A study file (.yaml), or a folder whose studies are all run.
    pub study: PathBuf,
    /// Output folder (default data/runs/<study name>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Worker threads (default: all cores). Rows do not depend on it.
    #[arg(long, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..))]
    pub threads: Option<usize>,
    /// No progress bar and no summary line.
    #[arg(long)]
    pub quiet: bool,
    /// Continue an interrupted run: keep the parts already complete (checked by checksum).
    #[arg(long)]
    pub resume: bool,
    /// Compute only block K of N of the run_ids (1-based), into runs/shard-K-of-N/.
    #[arg(long, value_name = "K/N", value_parser = parse_shard)]
    pub shard: Option<(u32, u32)>,
    /// Engine path: auto (the widest this CPU has), scalar, portable, avx2 or avx512 (refused on a CPU without it). Rows do not depend on it.
    #[arg(long, default_value = "auto", value_parser = latdyn_model::Engine::from_name)]
    pub engine: latdyn_model::Engine,
    /// Exit non-zero (1) when some run is not `ok`.
    #[arg(long)]
    pub strict: bool,
    /// Runs per Parquet file; a file is the unit that --resume keeps.
    #[arg(long, default_value_t = DEFAULT_RUNS_PER_FILE, value_parser = clap::value_parser!(u64).range(1..))]
    pub runs_per_file: u64,
}

/// Parses `K/N` with 1 ≤ K ≤ N.
fn parse_shard(s: &str) -> std::result::Result<(u32, u32), String> {
    let (k, n) = s.split_once('/').ok_or_else(|| format!("`{s}` is not K/N"))?;
    let k: u32 = k.trim().parse().map_err(|_| format!("`{k}` is not a whole number"))?;
    let n: u32 = n.trim().parse().map_err(|_| format!("`{n}` is not a whole number"))?;
    if k == 0 || n == 0 || k > n {
        return Err(format!("shard {k}/{n}: need 1 <= K <= N"));
    }
    Ok((k, n))
}

#[derive(Debug, Args)]
pub struct ExpandArgs {
    /// The study file.
    pub study: PathBuf,
    /// How many rows to print.
    #[arg(long, default_value_t = 10)]
    pub rows: u64,
}

#[derive(Debug, Args)]
pub struct ValidateArgs {
    /// Study files, or folders of studies (with their suite.yaml).
    #[arg(required = true)]
    pub study: Vec<PathBuf>,
}

/// The default output folder of a study.
fn default_out(study: &Study) -> PathBuf {
    Path::new("data/runs").join(&study.name)
}

pub(super) fn run(args: RunArgs) -> Result<()> {
    if args.study.is_dir() {
        return run_suite(&args);
    }
    let study = load(&args.study)?;
    let out = args.out.clone().unwrap_or_else(|| default_out(&study));
    let opts = options(&args, out)?;
    let manifest = run_one(&args, &study, &opts)?;
    warn_failed(&manifest, args.strict)
}

/// Runs every study of a folder into `<out>/<study>/`, then the suite's report.
fn run_suite(args: &RunArgs) -> Result<()> {
    let suite = pipeline::load_suite(&args.study)?;
    let root = args.out.clone().unwrap_or_else(|| Path::new("data/runs").join(suite.name()));
    let mut manifests = Vec::new();
    for (_, study) in &suite.studies {
        let opts = options(args, root.join(&study.name))?;
        manifests.push(run_one(args, study, &opts)?);
    }
    if args.shard.is_none() {
        if let Some(written) = pipeline::build_report(&suite, &root)? {
            if !args.quiet {
                eprintln!("{}: report -> {}", suite.name(), written.display());
            }
        }
    }
    for m in &manifests {
        warn_failed(m, args.strict)?;
    }
    Ok(())
}

/// Runs one study and fits it (see [`pipeline::run_study`]); a signal's error says how to resume.
fn run_one(args: &RunArgs, study: &Study, opts: &RunOptions) -> Result<Manifest> {
    let done = pipeline::run_study(study, opts, &Bar::new(args.quiet)).map_err(|e| match e {
        Error::Interrupted { signal, message } => Error::Interrupted {
            signal,
            message: format!(
                "{message}; resume with `latdyn run {} --out {} --resume`",
                args.study.display(),
                args.out.as_deref().unwrap_or(&opts.out).display()
            ),
        },
        e => e,
    })?;
    print_fitted(study, done.analysed.as_ref(), &opts.out, args.quiet);
    Ok(done.manifest)
}

/// Run options from the command line; a Slurm array task picks its shard from the environment.
fn options(args: &RunArgs, out: PathBuf) -> Result<RunOptions> {
    let mut opts = RunOptions::new(out);
    opts.threads = args.threads;
    opts.resume = args.resume;
    opts.shard = match args.shard {
        Some(s) => Some(s),
        None => latdyn_study::shard_from_env(|k| std::env::var(k).ok())?,
    };
    opts.runs_per_file = args.runs_per_file;
    opts.engine = engine(args.engine, latdyn_model::Engine::available)?;
    Ok(opts)
}

/// The engine `--engine` names, refused (exit 2) when this CPU lacks it (`available` says which
/// it has): a path asked for by name runs or says why not, never silently another. `auto` takes
/// the widest available.
pub(super) fn engine(
    asked: latdyn_model::Engine,
    available: impl Fn(latdyn_model::Engine) -> bool,
) -> Result<latdyn_model::Engine> {
    use latdyn_model::Engine;
    if asked == Engine::Auto || available(asked) {
        return Ok(asked);
    }
    let has: Vec<&str> = [Engine::Avx512, Engine::Avx2, Engine::Portable, Engine::Scalar]
        .into_iter()
        .filter(|e| available(*e))
        .map(|e| e.name())
        .collect();
    let needs = match asked {
        Engine::Avx512 => "AVX-512 (avx512f, avx512dq) with FMA",
        _ => "AVX2",
    };
    Err(Error::Usage(format!(
        "--engine {}: this CPU has no {needs}; it runs {} (`--engine auto` takes the widest, {})",
        asked.name(),
        has.join(", "),
        has.first().copied().unwrap_or("scalar")
    )))
}

/// A run's place in a sampled design: `3 AB(mass_kg)`, `trajectory 2 step 1`, or the point number.
fn sample_label(tag: &latdyn_study::SampleTag) -> String {
    match (tag.block, tag.factor, tag.trajectory) {
        (Some(b), Some(f), _) => format!("{} {}({})", tag.index, b.name(), f.name()),
        (Some(b), None, _) => format!("{} {}", tag.index, b.name()),
        (_, _, Some((t, k))) => format!("trajectory {t} step {k}"),
        _ => format!("point {}", tag.index),
    }
}

pub(super) fn expand(args: ExpandArgs) -> Result<()> {
    let study = load(&args.study)?;
    let grid = Grid::new(&study);
    println!(
        "{}: {} runs ({} design, {} vehicle(s))",
        study.name,
        grid.len(),
        study.design.kind(),
        study.vehicles.len()
    );
    let shown = study.design.varied();
    let sampled = study.design.sampled().is_some();
    let mut header = vec!["run_id".to_string(), "vehicle".into()];
    if sampled {
        header.push("sample".into());
    } else {
        header.extend(["varied_parameter".into(), "variation_pct".into()]);
    }
    header.extend(shown.iter().map(|p| p.name().to_string()));
    let mut rows = vec![header];
    for point in grid.points(0..args.rows.min(grid.len())) {
        let mut row = vec![point.run_id.to_string(), study.vehicles[point.vehicle].name.clone()];
        match &point.sample {
            Some(tag) => row.push(sample_label(tag)),
            None => row.extend([
                point.varied.map_or("-".into(), |p| p.name().to_string()),
                point.variation_pct.map_or("-".into(), |v| format!("{v}")),
            ]),
        }
        row.extend(shown.iter().map(|p| format!("{}", point.params.get(*p))));
        rows.push(row);
    }
    print!("{}", latdyn_report::aligned(&rows));
    Ok(())
}

/// Checks every study file and folder given: one line on stdout for each valid one, one error
/// line on stderr for each bad study, and exit 2 when any is bad.
pub(super) fn validate(args: ValidateArgs) -> Result<()> {
    let mut bad = Vec::new();
    for path in &args.study {
        if let Err(e) = validate_one(path) {
            bad.push(e);
        }
    }
    // the last error goes to `main`, which prints it as it prints any other
    let last = bad.pop();
    for e in bad {
        eprintln!("error: {e}");
    }
    last.map_or(Ok(()), |e| Err(Error::Usage(e)))
}

/// Validates a study file, or every study of a folder and then the folder as a suite; the
/// messages of its bad studies, each as `main` prints an error, in order.
fn validate_one(path: &Path) -> std::result::Result<(), String> {
    let shown = |e: Error| format!("{:#}", anyhow::Error::from(e));
    if !path.is_dir() {
        let study = load(path).map_err(shown)?;
        println!("{}: ok ({} runs)", path.display(), Grid::new(&study).len());
        return Ok(());
    }
    let files = latdyn_study::Suite::study_files(path).map_err(shown)?;
    let errors: Vec<String> = files.iter().filter_map(|f| load(f).err()).map(shown).collect();
    if !errors.is_empty() {
        return Err(errors.join("\nerror: "));
    }
    let suite = pipeline::load_suite(path).map_err(shown)?;
    let runs: u64 = suite.studies.iter().map(|(_, s)| Grid::new(s).len()).sum();
    println!("{}: ok ({} studies, {runs} runs)", path.display(), suite.studies.len());
    Ok(())
}

#[derive(Debug, Args)]
pub struct MergeArgs {
    /// An output folder whose runs/shard-K-of-N/ folders hold every shard.
    pub dir: PathBuf,
    /// No summary line.
    #[arg(long)]
    pub quiet: bool,
    /// Exit non-zero (1) when some run is not `ok`.
    #[arg(long)]
    pub strict: bool,
}

pub(super) fn merge(args: MergeArgs) -> Result<()> {
    let study = latdyn_study::study_of(&args.dir)?;
    let _lock = lock_folder(&study, &args.dir, None)?;
    let manifest = latdyn_study::merge_shards(&args.dir, &study)?;
    if !args.quiet {
        eprintln!(
            "{}: merged {} runs from {} files -> {}",
            study.name,
            manifest.runs_total,
            manifest.files.len(),
            args.dir.display()
        );
    }
    let analysed = pipeline::fit_and_report(&study, &args.dir)?;
    print_fitted(&study, analysed.as_ref(), &args.dir, args.quiet);
    warn_failed(&manifest, args.strict)
}

#[derive(Debug, Args)]
pub struct SlurmArgs {
    /// The study file.
    pub study: PathBuf,
    /// Number of array tasks (shards).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub array: u32,
    /// Output folder (default data/runs/<study name>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Also submit (after clearing the folder's earlier outputs): the array, then the merge with
    /// --dependency=afterok on it.
    #[arg(long)]
    pub submit: bool,
    /// An sbatch option for both jobs, e.g. `--sbatch-option=--partition=short` (repeatable).
    #[arg(long = "sbatch-option", value_name = "OPTION", allow_hyphen_values = true)]
    pub sbatch_options: Vec<String>,
}

pub(super) fn slurm(args: SlurmArgs) -> Result<()> {
    let study = load(&args.study)?;
    let abs = |p: &Path| std::path::absolute(p).map_err(|e| latdyn_core::Error::io(p, e));
    let out = abs(&args.out.clone().unwrap_or_else(|| default_out(&study)))?;
    let exe = std::env::current_exe().map_err(|e| latdyn_core::Error::io("latdyn", e))?;
    let (array, merge) =
        latdyn_study::sbatch_scripts(&exe, &abs(&args.study)?, &out, &study.name, args.array, &args.sbatch_options);
    let _lock = lock_folder(&study, &out, None)?;
    let dir = out.join("slurm");
    std::fs::create_dir_all(&dir).map_err(|e| latdyn_core::Error::io(&dir, e))?;
    let (a, m) = (dir.join(format!("{}-array.sbatch", study.name)), dir.join(format!("{}-merge.sbatch", study.name)));
    latdyn_store::atomic::write_bytes(&a, array.as_bytes())?;
    latdyn_store::atomic::write_bytes(&m, merge.as_bytes())?;
    println!("{}\n{}", a.display(), m.display());
    if args.submit {
        // the tasks resume: outputs of an earlier run here must not be mistaken for theirs
        let foreign = latdyn_study::clear_folder(&study, &out)?;
        warn_foreign(&out, &foreign);
        let array_id = sbatch(&[a.to_str().unwrap_or_default()])?;
        let dep = format!("--dependency=afterok:{array_id}");
        let merge_id = sbatch(&[&dep, m.to_str().unwrap_or_default()]).map_err(|e| {
            latdyn_core::Error::Failed(format!(
                "{e}; the array job {array_id} was submitted: `scancel {array_id}` to cancel it"
            ))
        })?;
        println!("submitted array job {array_id} and merge job {merge_id}");
    }
    Ok(())
}

/// Runs `sbatch --parsable ARGS` and returns the job id.
fn sbatch(args: &[&str]) -> Result<String> {
    let out = std::process::Command::new("sbatch")
        .arg("--parsable")
        .args(args)
        .output()
        .map_err(|e| latdyn_core::Error::Failed(format!("cannot run sbatch: {e}")))?;
    if !out.status.success() {
        return Err(latdyn_core::Error::Failed(format!(
            "sbatch failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    let id = String::from_utf8_lossy(&out.stdout).trim().split(';').next().unwrap_or("").to_string();
    Ok(id)
}

#[cfg(test)]
mod tests {
    use super::*;
    use latdyn_model::Engine;

    #[test]
    fn an_engine_the_cpu_lacks_is_refused_naming_what_it_has_and_auto_is_always_taken() {
        let no_avx512 = |e: Engine| e != Engine::Avx512;
        let e = engine(Engine::Avx512, no_avx512).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert_eq!(
            e.to_string(),
            "--engine avx512: this CPU has no AVX-512 (avx512f, avx512dq) with FMA; it runs avx2, portable, scalar (`--engine auto` takes the widest, avx2)"
        );
        let only_baseline = |e: Engine| matches!(e, Engine::Portable | Engine::Scalar);
        assert!(engine(Engine::Avx2, only_baseline)
            .unwrap_err()
            .to_string()
            .contains("has no AVX2; it runs portable, scalar"));
        assert_eq!(engine(Engine::Auto, only_baseline).unwrap(), Engine::Auto);
        assert_eq!(engine(Engine::Avx2, no_avx512).unwrap(), Engine::Avx2);
        assert_eq!(engine(Engine::Portable, only_baseline).unwrap(), Engine::Portable);
    }
}
