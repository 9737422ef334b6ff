//! Sharded runs: which block a Slurm array task computes, and merging the blocks back into one
//! output folder after checking that every run_id is there exactly once.

use super::grid::Grid;
use super::runner::shard_range;
use super::spec::Study;
use latdyn_core::{Error, Result};
use latdyn_store::manifest::{sha256_file, Manifest, MANIFEST, SHARD_MANIFEST};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The shard a Slurm array task runs, from `SLURM_ARRAY_TASK_ID`, `SLURM_ARRAY_TASK_COUNT`
/// and `SLURM_ARRAY_TASK_MIN` (0 when unset): shard ID − MIN + 1 of COUNT.
pub fn shard_from_env(get: impl Fn(&str) -> Option<String>) -> Result<Option<(u32, u32)>> {
    let (Some(id), Some(count)) = (get("SLURM_ARRAY_TASK_ID"), get("SLURM_ARRAY_TASK_COUNT")) else { return Ok(None) };
    let num = |name: &str, v: &str| -> Result<u32> {
        v.trim().parse().map_err(|_| Error::Usage(format!("{name} = `{v}` is not a whole number")))
    };
    let (id, count) = (num("SLURM_ARRAY_TASK_ID", &id)?, num("SLURM_ARRAY_TASK_COUNT", &count)?);
    let min = match get("SLURM_ARRAY_TASK_MIN") {
        Some(m) => num("SLURM_ARRAY_TASK_MIN", &m)?,
        None => 0,
    };
    let k = id.checked_sub(min).map(|k| k + 1).filter(|k| (1..=count).contains(k));
    let k =
        k.ok_or_else(|| Error::Usage(format!("Slurm array task {id} (min {min}) is outside 1..={count} shards")))?;
    Ok(Some((k, count)))
}

/// The shard folders `runs/shard-K-of-N/` of an output folder, by K.
fn shard_dirs(dir: &Path) -> Result<(u32, BTreeMap<u32, PathBuf>)> {
    let runs = dir.join("runs");
    let mut found: BTreeMap<u32, PathBuf> = BTreeMap::new();
    let mut count: Option<u32> = None;
    for e in std::fs::read_dir(&runs).map_err(|e| Error::io(&runs, e))?.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let Some(rest) = name.strip_prefix("shard-") else { continue };
        let Some((k, n)) = rest.split_once("-of-") else { continue };
        let (Ok(k), Ok(n)) = (k.parse::<u32>(), n.parse::<u32>()) else { continue };
        if count.is_some_and(|c| c != n) {
            return Err(Error::data(
                &runs,
                format!("shards of different counts ({} and {n}) in one folder", count.unwrap_or(0)),
            ));
        }
        count = Some(n);
        found.insert(k, e.path());
    }
    let n = count.ok_or_else(|| Error::data(&runs, "no runs/shard-K-of-N/ folders to merge"))?;
    Ok((n, found))
}

/// Checks that the shards of `dir` hold every run of `study` exactly once and writes the
/// folder's manifest over all their files. Returns the merged manifest.
pub fn merge_shards(dir: &Path, study: &Study) -> Result<Manifest> {
    let (n, shards) = shard_dirs(dir)?;
    let missing: Vec<u32> = (1..=n).filter(|k| !shards.contains_key(k)).collect();
    let total = Grid::new(study).len();
    let mut files = Vec::new();
    let mut by_status: BTreeMap<String, u64> = BTreeMap::new();
    let mut incomplete = Vec::new();
    for (k, shard_dir) in &shards {
        let path = shard_dir.join(SHARD_MANIFEST);
        if !path.exists() {
            incomplete.push(*k);
            continue;
        }
        let m = Manifest::read(&path)?;
        if m.study_sha256 != study.sha256() {
            return Err(Error::data(&path, "this shard ran a different study (study_sha256 differs)"));
        }
        let expected = shard_range(total, Some((*k, n)));
        let info = m.shard.ok_or_else(|| Error::data(&path, "not a shard's manifest"))?;
        if (info.first_run_id, info.end_run_id) != expected {
            return Err(Error::data(
                &path,
                format!(
                    "covers run_ids {}..{}, shard {k} of {n} should cover {}..{}",
                    info.first_run_id, info.end_run_id, expected.0, expected.1
                ),
            ));
        }
        for (s, c) in &m.runs_by_status {
            *by_status.entry(s.clone()).or_insert(0) += c;
        }
        files.extend(m.files);
    }
    if !missing.is_empty() || !incomplete.is_empty() {
        return Err(Error::Failed(format!(
            "{}: cannot merge: shards missing {:?}, shards not finished (no manifest) {:?} of {n}",
            dir.display(),
            missing,
            incomplete
        )));
    }
    files.sort_by_key(|f| f.first_run_id);
    for f in &files {
        let path = dir.join(&f.path);
        if !path.exists() || sha256_file(&path)? != f.sha256 {
            return Err(Error::data(
                &path,
                "missing or changed since its shard finished (checksum differs); rerun that shard",
            ));
        }
    }
    let listed: Vec<PathBuf> = files.iter().map(|f| dir.join(&f.path)).collect();
    if let Some(stray) = parquet_files(&dir.join("runs"))?.into_iter().find(|p| !listed.contains(p)) {
        return Err(Error::data(
            &stray,
            "is not part of any shard (left over from an earlier run?); remove it before merging",
        ));
    }
    check_run_ids(dir, &listed, total)?;
    let manifest = Manifest {
        latdyn_version: env!("CARGO_PKG_VERSION").to_string(),
        study: study.name.clone(),
        study_sha256: study.sha256(),
        runs_total: files.iter().map(|f| f.runs).sum(),
        runs_by_status: by_status,
        wall_time_s: 0.0,
        threads: 0,
        shard: None,
        files,
    };
    manifest.write(&dir.join(MANIFEST))?;
    Ok(manifest)
}

/// Every `.parquet` file under `dir`, recursively.
fn parquet_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))?.flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(parquet_files(&p)?);
        } else if p.extension().is_some_and(|x| x == "parquet") {
            out.push(p);
        }
    }
    Ok(out)
}

/// Reads every file's run_id column and checks they are 0..total, each once.
fn check_run_ids(dir: &Path, files: &[PathBuf], total: u64) -> Result<()> {
    let mut seen = vec![false; total as usize];
    for f in files {
        for id in latdyn_store::table::read_i64_column(f, "run_id")? {
            let slot = seen
                .get_mut(id as usize)
                .ok_or_else(|| Error::data(f, format!("run_id {id} is outside the study's {total} runs")))?;
            if *slot {
                return Err(Error::data(f, format!("run_id {id} appears twice")));
            }
            *slot = true;
        }
    }
    match seen.iter().position(|s| !s) {
        Some(id) => Err(Error::data(dir, format!("run_id {id} is missing from the shards"))),
        None => Ok(()),
    }
}

/// A word quoted for a POSIX shell: as is when plain, else in single quotes.
fn shell_quote(s: &str) -> String {
    if !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || "/._-+=:,@%".contains(c)) {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

/// The array and merge sbatch scripts of a study run as `tasks` shards into `out`; each `extra`
/// (e.g. `--partition=short`) becomes an `#SBATCH` line of both.
pub fn sbatch_scripts(
    latdyn: &Path,
    study_file: &Path,
    out: &Path,
    name: &str,
    tasks: u32,
    extra: &[String],
) -> (String, String) {
    let log = out.join("slurm");
    let q = |p: &Path| shell_quote(&p.to_string_lossy());
    let options: String = extra.iter().map(|o| format!("#SBATCH {o}\n")).collect();
    let array = format!(
        "#!/bin/bash\n\
         # latdyn: {tasks} shards of study `{name}`; each task runs (or, requeued, resumes) the block SLURM_ARRAY_TASK_ID selects.\n\
         #SBATCH --job-name=latdyn-{name}\n\
         #SBATCH --array=0-{last}\n\
         #SBATCH --output=\"{log}/%A_%a.out\"\n\
         {options}\
         exec {latdyn} run {study} --out {out} --quiet --resume --threads \"${{SLURM_CPUS_PER_TASK:-1}}\"\n",
        last = tasks - 1,
        log = log.display(),
        latdyn = q(latdyn),
        study = q(study_file),
        out = q(out)
    );
    let merge = format!(
        "#!/bin/bash\n\
         # latdyn: merge the shards of `{name}` (run after the array succeeds) and fit its analysis.\n\
         #SBATCH --job-name=latdyn-{name}-merge\n\
         #SBATCH --kill-on-invalid-dep=yes\n\
         #SBATCH --output=\"{log}/merge-%j.out\"\n\
         {options}\
         exec {latdyn} merge {out}\n",
        log = log.display(),
        latdyn = q(latdyn),
        out = q(out)
    );
    (array, merge)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env<'a>(pairs: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |k| pairs.iter().find(|(n, _)| *n == k).map(|(_, v)| v.to_string())
    }

    #[test]
    fn slurm_array_variables_select_the_shard() {
        assert_eq!(shard_from_env(env(&[])).unwrap(), None);
        assert_eq!(
            shard_from_env(env(&[("SLURM_ARRAY_TASK_ID", "0"), ("SLURM_ARRAY_TASK_COUNT", "4")])).unwrap(),
            Some((1, 4))
        );
        let one_based = [("SLURM_ARRAY_TASK_ID", "4"), ("SLURM_ARRAY_TASK_COUNT", "4"), ("SLURM_ARRAY_TASK_MIN", "1")];
        assert_eq!(shard_from_env(env(&one_based)).unwrap(), Some((4, 4)));
        assert!(shard_from_env(env(&[("SLURM_ARRAY_TASK_ID", "7"), ("SLURM_ARRAY_TASK_COUNT", "4")])).is_err());
        assert!(shard_from_env(env(&[("SLURM_ARRAY_TASK_ID", "x"), ("SLURM_ARRAY_TASK_COUNT", "4")])).is_err());
    }

    #[test]
    fn shards_partition_the_run_ids() {
        for total in [0u64, 1, 7, 2401, 1_000_003] {
            for n in [1u32, 2, 3, 8] {
                let mut next = 0;
                for k in 1..=n {
                    let (a, b) = shard_range(total, Some((k, n)));
                    assert_eq!(a, next);
                    next = b;
                }
                assert_eq!(next, total);
            }
        }
    }

    #[test]
    fn sbatch_scripts_quote_paths_and_carry_extra_options() {
        let extra = vec!["--partition=short".to_string(), "--time=01:00:00".to_string()];
        let (array, merge) =
            sbatch_scripts(Path::new("/opt/latdyn"), Path::new("/home/a b/s.yaml"), Path::new("/o"), "s", 4, &extra);
        assert!(array.contains("#SBATCH --array=0-3\n#SBATCH --output=\"/o/slurm/%A_%a.out\"\n"), "{array}");
        assert!(array.contains("#SBATCH --partition=short\n#SBATCH --time=01:00:00\n"), "{array}");
        assert!(array.ends_with("exec /opt/latdyn run '/home/a b/s.yaml' --out /o --quiet --resume --threads \"${SLURM_CPUS_PER_TASK:-1}\"\n"), "{array}");
        assert!(
            merge.contains("#SBATCH --partition=short\n") && merge.ends_with("exec /opt/latdyn merge /o\n"),
            "{merge}"
        );
        assert_eq!(shell_quote("it's"), r"'it'\''s'");
    }
}
