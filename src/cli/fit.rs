use crate::error::{Error, Result};
use crate::report::tables::block_tables;
use crate::store::atomic::write_bytes;
use crate::store::manifest::{Manifest, MANIFEST, SHARD_MANIFEST};
use crate::store::runs::META_YAML;
use crate::study::Study;
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Debug, Args)]
pub struct FitArgs {
    /// An output folder written by `latdyn run`.
    pub dir: PathBuf,
    /// No summary line.
    #[arg(long)]
    pub quiet: bool,
}

/// Fits the study's analysis blocks on the runs in `dir`; writes `fits/` and `report/`.
pub fn fit_folder(study: &Study, dir: &Path, quiet: bool) -> Result<()> {
    if study.analysis.is_empty() {
        return Ok(());
    }
    let models = crate::analysis::fit_study(study, dir)?;
    crate::store::fits::write_fits(&dir.join("fits"), &models)?;
    let report = dir.join("report");
    std::fs::create_dir_all(&report).map_err(|e| Error::io(&report, e))?;
    for spec in &study.analysis {
        let mine: Vec<_> = models.iter().filter(|m| m.analysis == spec.name).collect();
        let (md, csv) = block_tables(spec, &mine);
        write_bytes(&report.join(format!("{}.md", spec.name)), md.as_bytes())?;
        write_bytes(&report.join(format!("{}.csv", spec.name)), csv.as_bytes())?;
    }
    if !quiet {
        eprintln!("{}: {} models fitted -> {}", study.name, models.len(), report.display());
    }
    Ok(())
}

/// The study a runs file was written for, from its `latdyn.study_yaml` metadata.
pub fn study_of_runs_file(path: &Path) -> Result<Study> {
    let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
    let reader = parquet::file::serialized_reader::SerializedFileReader::new(file).map_err(|e| Error::data(path, e))?;
    use parquet::file::reader::FileReader;
    let yaml = reader
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .and_then(|kv| kv.iter().find(|k| k.key == META_YAML).and_then(|k| k.value.clone()))
        .ok_or_else(|| Error::data(path, format!("no `{META_YAML}` metadata: not written by latdyn")))?;
    crate::study::parse(path, &yaml)
}

/// The study an output folder was run with, from its runs files' metadata, checked against
/// the manifest (the folder's, or a shard's before merging).
pub fn study_of(dir: &Path) -> Result<Study> {
    let mut manifests = vec![dir.join(MANIFEST)];
    if let Ok(rd) = std::fs::read_dir(dir.join("runs")) {
        let mut shards: Vec<PathBuf> =
            rd.flatten().map(|e| e.path().join(SHARD_MANIFEST)).filter(|p| p.exists()).collect();
        shards.sort();
        manifests.extend(shards);
    }
    let path = manifests.iter().find(|p| p.exists()).ok_or_else(|| {
        Error::Usage(format!(
            "{}: no manifest.json and no finished runs/shard-K-of-N/: not a latdyn output folder, or nothing in it has finished",
            dir.display()
        ))
    })?;
    let manifest = Manifest::read(path)?;
    let first = manifest.files.first().ok_or_else(|| Error::data(path, "lists no runs files"))?;
    let study = study_of_runs_file(&dir.join(&first.path))?;
    if study.sha256() != manifest.study_sha256 {
        return Err(Error::data(
            dir.join(&first.path),
            "the study in the runs file does not match the manifest's study_sha256",
        ));
    }
    Ok(study)
}

pub fn run(args: FitArgs) -> Result<()> {
    let study = study_of(&args.dir)?;
    if study.analysis.is_empty() {
        return Err(Error::Usage(format!(
            "{}: the study `{}` has no `analysis:` blocks",
            args.dir.display(),
            study.name
        )));
    }
    fit_folder(&study, &args.dir, args.quiet)
}
