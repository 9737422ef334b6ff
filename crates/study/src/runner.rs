//! Runs a study: run_ids in blocks (files) of row groups, each row group simulated on a rayon
//! pool and written in run_id order, so memory stays flat and the rows never depend on threads.

use super::grid::{Grid, RunPoint};
use super::spec::Study;
use crate::{outputs, runs_table};
use latdyn_core::{Error, Result};
use latdyn_model::{simulate_many, Workspace};
use latdyn_model::{Engine, Named, Params, RunOutcome, RunStatus};
use latdyn_store::manifest::{sha256_file, FileEntry, Manifest, ShardInfo, MANIFEST, PROGRESS, SHARD_MANIFEST};
use latdyn_store::table::TableWriter;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Runs per Parquet file by default (a file is also the unit `--resume` skips).
pub const DEFAULT_RUNS_PER_FILE: u64 = 262_144;
/// Rows per Parquet row group (the unit simulated, then written, at a time).
pub const DEFAULT_ROW_GROUP_ROWS: usize = 16_384;

/// How a study is run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    pub out: PathBuf,
    /// Worker threads (default: all cores).
    pub threads: Option<usize>,
    /// Keep the parts a previous, interrupted run completed.
    pub resume: bool,
    /// Compute block K of N (1-based) of the run_ids only.
    pub shard: Option<(u32, u32)>,
    pub runs_per_file: u64,
    pub row_group_rows: usize,
    /// The engine path (rows do not depend on it).
    pub engine: Engine,
}

impl RunOptions {
    pub fn new(out: PathBuf) -> Self {
        RunOptions {
            out,
            threads: None,
            resume: false,
            shard: None,
            runs_per_file: DEFAULT_RUNS_PER_FILE,
            row_group_rows: DEFAULT_ROW_GROUP_ROWS,
            engine: Engine::Auto,
        }
    }

    /// The folder the runs files go to: `runs/` or `runs/shard-K-of-N/`.
    pub fn runs_dir(&self) -> PathBuf {
        match self.shard {
            Some((k, n)) => self.out.join("runs").join(format!("shard-{k}-of-{n}")),
            None => self.out.join("runs"),
        }
    }

    /// Where this process's manifest goes (the shard's own folder when sharded).
    pub fn manifest_path(&self) -> PathBuf {
        match self.shard {
            Some(_) => self.runs_dir().join(SHARD_MANIFEST),
            None => self.out.join(MANIFEST),
        }
    }
}

/// The block of run_ids shard K of N computes: `[total·(K−1)/N, total·K/N)`.
pub(crate) fn shard_range(total: u64, shard: Option<(u32, u32)>) -> (u64, u64) {
    match shard {
        None => (0, total),
        Some((k, n)) => {
            let at = |i: u64| ((total as u128 * i as u128) / n as u128) as u64;
            (at(k as u64 - 1), at(k as u64))
        }
    }
}

/// Runs per task handed to a worker: whole lock-step batches, enough to amortize scheduling.
const TASK_RUNS: usize = 64;

/// Simulates `points` on the current rayon pool, in order.
pub(crate) fn simulate_points(study: &Study, points: &[RunPoint], engine: Engine) -> Vec<RunOutcome> {
    let params: Vec<Params> = points.iter().map(|p| p.params).collect();
    params
        .par_chunks(TASK_RUNS)
        .map_init(Workspace::default, |ws, chunk| simulate_many(chunk, &study.model, engine, ws))
        .flatten_iter()
        .collect()
}

/// Simulates `points` through the study's maneuver on the current rayon pool, in order.
pub(crate) fn simulate_points_maneuver(
    study: &Study,
    points: &[RunPoint],
    engine: Engine,
) -> Vec<latdyn_model::ManeuverOutcome> {
    let params: Vec<Params> = points.iter().map(|p| p.params).collect();
    params
        .par_chunks(TASK_RUNS)
        .map(|chunk| latdyn_model::simulate_many_maneuvers(chunk, &study.model, &study.maneuver, engine))
        .flatten_iter()
        .collect()
}

fn count_statuses(outcomes: &[RunOutcome], into: &mut BTreeMap<String, u64>) {
    for o in outcomes {
        *into.entry(o.status.name().to_string()).or_insert(0) += 1;
    }
}

/// The analysis blocks whose report tables may be in `out`: this study's and the one it holds.
pub fn analyses_of(study: &Study, out: &Path) -> Vec<String> {
    let mut names: Vec<String> = study.analysis.iter().map(|a| a.name.clone()).collect();
    if let Ok(earlier) = crate::folder::study_of(out) {
        names.extend(earlier.analysis.into_iter().map(|a| a.name));
    }
    names
}

/// Removes what an earlier run wrote in `out` (latdyn's own files only) and returns the foreign
/// files left in place; refuses (exit 2) a non-empty folder that is not latdyn's.
pub fn clear_folder(study: &Study, out: &Path) -> Result<Vec<PathBuf>> {
    let analyses = analyses_of(study, out);
    outputs::check_owned(out, &analyses)?;
    outputs::clear(out, out, &analyses)
}

/// The parts of an earlier run that are complete and intact: those its journal lists (an
/// interrupted run), or its manifest (a finished one, whose journal is gone).
fn completed_parts(opts: &RunOptions, study: &Study) -> Result<Vec<FileEntry>> {
    let Some(record) = [opts.runs_dir().join(PROGRESS), opts.manifest_path()].into_iter().find(|p| p.exists()) else {
        return Ok(Vec::new());
    };
    let journal = Manifest::read(&record)?;
    if journal.study_sha256 != study.sha256() {
        return Err(Error::Usage(format!(
            "--resume: {} holds runs of a different study (sha256 {} vs {}); run without --resume to start over",
            opts.out.display(),
            journal.study_sha256,
            study.sha256()
        )));
    }
    let mut ok = Vec::new();
    for f in journal.files {
        let path = opts.out.join(&f.path);
        if path.exists() && sha256_file(&path)? == f.sha256 {
            ok.push(f);
        }
    }
    Ok(ok)
}

/// What the runner reports while it works; the CLI draws it, a library caller may ignore it.
pub trait Progress: Sync {
    /// A resumed run keeps `kept` of its `parts` parts from the earlier run.
    fn resumed(&self, _study: &str, _kept: usize, _parts: usize) {}
    /// `runs` runs are about to be simulated.
    fn start(&self, _study: &str, _runs: u64) {}
    /// `runs` more runs are simulated and written.
    fn advance(&self, _runs: u64) {}
    /// The run is complete and its manifest written.
    fn finish(&self, _manifest: &Manifest, _out: &Path) {}
    /// Files in the output folder that latdyn did not write, left in place (relative to it).
    fn kept_foreign(&self, _out: &Path, _files: &[PathBuf]) {}
    /// A signal (its number) asking the run to stop; checked between row groups.
    fn stop_requested(&self) -> Option<i32> {
        None
    }
}

/// Reports nothing.
pub struct NoProgress;

impl Progress for NoProgress {}

/// Runs `study` as `opts` says and returns the manifest it wrote.
///
/// ```
/// use latdyn_study::{run, NoProgress, RunOptions};
/// let yaml = "name: doc\nvehicle: medium\ndesign:\n  one_at_a_time:\n    m: {span_pct: 10, steps: 3}\n";
/// let study = latdyn_study::parse(std::path::Path::new("doc.yaml"), yaml).unwrap();
/// let out = std::env::temp_dir().join(format!("latdyn-run-doc-{}", std::process::id()));
/// let manifest = run(&study, &RunOptions::new(out.clone()), &NoProgress).unwrap();
/// assert_eq!(manifest.runs_total, 3);
/// # std::fs::remove_dir_all(&out).unwrap();
/// ```
pub fn run(study: &Study, opts: &RunOptions, progress: &dyn Progress) -> Result<Manifest> {
    let started = Instant::now();
    let grid = Grid::new(study);
    let (first, end) = shard_range(grid.len(), opts.shard);
    let runs_dir = opts.runs_dir();
    let analyses = analyses_of(study, &opts.out);
    outputs::check_owned(&opts.out, &analyses)?;
    let mut done = if opts.resume { completed_parts(opts, study)? } else { Vec::new() };
    if !opts.resume {
        let scope = if opts.shard.is_some() { &runs_dir } else { &opts.out };
        let foreign = outputs::clear(&opts.out, scope, &analyses)?;
        if !foreign.is_empty() {
            progress.kept_foreign(&opts.out, &foreign);
        }
    }
    if opts.shard.is_some() {
        // the merged manifest no longer describes the folder
        outputs::remove_file(&opts.out.join(MANIFEST))?;
    }
    std::fs::create_dir_all(&runs_dir).map_err(|e| Error::io(&runs_dir, e))?;
    let threads = opts.threads.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::Failed(format!("cannot start {threads} worker threads: {e}")))?;
    let rel = |p: &Path| p.strip_prefix(&opts.out).unwrap_or(p).to_string_lossy().into_owned();
    let parts: Vec<(u64, u64)> =
        (first..end).step_by(opts.runs_per_file as usize).map(|a| (a, (a + opts.runs_per_file).min(end))).collect();
    // a journalled part is kept only where it is this plan's part (the same --runs-per-file)
    let part_of = |f: &FileEntry| (f.first_run_id.wrapping_sub(first) / opts.runs_per_file) as usize;
    done.retain(|f| {
        let i = part_of(f);
        parts
            .get(i)
            .is_some_and(|&(a, b)| f.first_run_id == a && f.runs == b - a && f.path == rel(&part_path(&runs_dir, i)))
    });
    let mut kept = vec![false; parts.len()];
    done.iter().for_each(|f| kept[part_of(f)] = true);
    if opts.resume {
        remove_parts_beyond(&runs_dir, parts.len())?;
        progress.resumed(&study.name, kept.iter().filter(|k| **k).count(), parts.len());
    }
    let todo: u64 = parts.iter().zip(&kept).filter(|(_, k)| !**k).map(|((a, b), _)| b - a).sum();
    if todo > 0 && opts.manifest_path().exists() {
        // a finished folder being completed again: the journal says what is kept, and no
        // manifest says the folder is complete while it is not
        journal(study, opts, threads, first, end, &done, started)?.write(&runs_dir.join(PROGRESS))?;
        outputs::remove_file(&opts.manifest_path())?;
    }
    progress.start(&study.name, todo);
    for (i, (&(a, b), &kept)) in parts.iter().zip(&kept).enumerate() {
        if kept {
            continue;
        }
        let path = part_path(&runs_dir, i);
        let mut writer = TableWriter::create(&path, &runs_table::write_options(study, opts.row_group_rows))?;
        let mut by_status = BTreeMap::new();
        let mut at = a;
        while at < b {
            if let Some(signal) = progress.stop_requested() {
                writer.abandon();
                let complete = done.len();
                return Err(Error::Interrupted {
                    signal,
                    message: format!(
                        "{}: stopped by signal {signal} with {complete} of {} parts complete and kept (no partial file left)",
                        opts.out.display(),
                        parts.len()
                    ),
                });
            }
            let stop = (at + opts.row_group_rows as u64).min(b);
            let points: Vec<RunPoint> = grid.points(at..stop).collect();
            let (outcomes, metrics) = if study.extended {
                let done = pool.install(|| simulate_points_maneuver(study, &points, opts.engine));
                done.into_iter().map(|m| (m.outcome, m.metrics)).unzip()
            } else {
                (pool.install(|| simulate_points(study, &points, opts.engine)), Vec::new())
            };
            count_statuses(&outcomes, &mut by_status);
            let rows: Vec<(RunPoint, RunOutcome)> = points.into_iter().zip(outcomes).collect();
            if let Err(e) = writer.write(runs_table::columns_with_metrics(study, &rows, &metrics)) {
                writer.abandon();
                return Err(e);
            }
            progress.advance(stop - at);
            at = stop;
        }
        writer.finish()?;
        let bytes = std::fs::metadata(&path).map_err(|e| Error::io(&path, e))?.len();
        done.push(FileEntry {
            path: rel(&path),
            first_run_id: a,
            runs: b - a,
            bytes,
            sha256: sha256_file(&path)?,
            runs_by_status: by_status,
        });
        done.sort_by_key(|f| f.first_run_id);
        journal(study, opts, threads, first, end, &done, started)?.write(&runs_dir.join(PROGRESS))?;
    }
    let manifest = journal(study, opts, threads, first, end, &done, started)?;
    manifest.write(&opts.manifest_path())?;
    // the manifest is the record now (and what a later --resume reads)
    outputs::remove_file(&runs_dir.join(PROGRESS))?;
    progress.finish(&manifest, &opts.out);
    Ok(manifest)
}

fn part_path(runs_dir: &Path, i: usize) -> PathBuf {
    runs_dir.join(format!("part-{i:05}.parquet"))
}

/// Removes the parts numbered `count` and above, left by an earlier run with smaller files.
fn remove_parts_beyond(runs_dir: &Path, count: usize) -> Result<()> {
    let Ok(entries) = std::fs::read_dir(runs_dir) else { return Ok(()) };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let index = name.strip_prefix("part-").and_then(|r| r.strip_suffix(".parquet")).and_then(|n| n.parse().ok());
        if index.is_some_and(|i: usize| i >= count) {
            outputs::remove_file(&e.path())?;
        }
    }
    Ok(())
}

fn journal(
    study: &Study,
    opts: &RunOptions,
    threads: usize,
    first: u64,
    end: u64,
    files: &[FileEntry],
    started: Instant,
) -> Result<Manifest> {
    let mut by_status: BTreeMap<String, u64> = BTreeMap::new();
    for f in files {
        for (k, v) in &f.runs_by_status {
            *by_status.entry(k.clone()).or_insert(0) += v;
        }
    }
    Ok(Manifest {
        latdyn_version: env!("CARGO_PKG_VERSION").to_string(),
        study: study.name.clone(),
        study_sha256: study.sha256(),
        runs_total: files.iter().map(|f| f.runs).sum(),
        runs_by_status: by_status,
        wall_time_s: started.elapsed().as_secs_f64(),
        threads,
        shard: opts.shard.map(|(k, n)| ShardInfo { index: k, count: n, first_run_id: first, end_run_id: end }),
        files: files.to_vec(),
    })
}

/// "name: N runs (a ok, b wheel_lift) in T s → DIR".
pub fn summary_line(m: &Manifest, out: &Path) -> String {
    let statuses: Vec<String> = RunStatus::ALL
        .iter()
        .filter_map(|s| m.runs_by_status.get(s.name()).map(|n| format!("{n} {}", s.name())))
        .collect();
    format!(
        "{}: {} runs ({}) in {:.2} s -> {}",
        m.study,
        m.runs_total,
        statuses.join(", "),
        m.wall_time_s,
        out.display()
    )
}
