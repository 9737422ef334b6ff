//! What latdyn promises about its output folders: it removes only what it wrote, one writer per
//! folder, and a full disk or a signal leaves a folder that resumes to the same bytes.

use crate::common::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const SMALL: &str = "name: small\nvehicle: medium\nmodel: {formulation: thesis, integrator: thesis}\nmaneuver: {duration_s: 1}\ndesign:\n  one_at_a_time:\n    m: {span_pct: 10, steps: 3}\nanalysis:\n  - kind: simple\n";

/// 2,401 classic-RK4 runs: a few seconds, long enough to overlap with or interrupt.
const SLOW: &str = "studies/grau2002/exp-variant-rk4-factorial.yaml";

fn write_user_files(out: &Path) -> Vec<PathBuf> {
    let files = vec![out.join("report/thesis-draft.md"), out.join("runs/notes.txt")];
    for f in &files {
        std::fs::create_dir_all(f.parent().unwrap()).unwrap();
        std::fs::write(f, "precious\n").unwrap();
    }
    files
}

fn survive(files: &[PathBuf]) {
    for f in files {
        assert_eq!(std::fs::read_to_string(f).unwrap(), "precious\n", "{} was touched", f.display());
    }
}

/// Every file under `dir` whose name ends in `.partial`.
fn partials(dir: &Path) -> Vec<PathBuf> {
    walk(dir).into_iter().filter(|p| p.to_string_lossy().ends_with(".partial")).collect()
}

/// The runs parts of an output folder, by name.
fn parts(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir.join("runs"))
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().ends_with(".parquet"))
        .map(|e| (e.file_name().to_string_lossy().into_owned(), std::fs::read(e.path()).unwrap()))
        .collect();
    v.sort();
    v
}

#[test]
fn a_folder_latdyn_did_not_write_is_refused_by_every_writing_command_and_left_untouched() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("small.yaml");
    std::fs::write(&study, SMALL).unwrap();
    let o = tmp.path().join("o");
    let files = write_user_files(&o);
    let (s, out) = (study.to_str().unwrap(), o.to_str().unwrap());
    for args in [
        vec!["run", s, "--out", out],
        vec!["run", s, "--out", out, "--resume"],
        vec!["run", s, "--out", out, "--shard", "1/2"],
        vec!["slurm", s, "--out", out, "--array", "2", "--submit"],
        vec!["fit", out],
        vec!["merge", out],
    ] {
        let r = latdyn(&args);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {}", stderr(&r));
        survive(&files);
    }
    let r = latdyn(&["run", s, "--out", out]);
    let err = stderr(&r);
    assert!(
        err.contains(&format!("{out}: not a latdyn output folder")) && err.contains("`report/thesis-draft.md`"),
        "{err}"
    );
    assert!(!o.join(".latdyn.lock").exists() && !o.join("manifest.json").exists(), "nothing written into it");
}

#[test]
fn in_latdyns_own_folder_a_users_files_survive_every_command_and_are_reported() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("small.yaml");
    std::fs::write(&study, SMALL).unwrap();
    let o = tmp.path().join("o");
    let (s, out) = (study.to_str().unwrap(), o.to_str().unwrap());
    assert!(latdyn(&["run", s, "--out", out, "--quiet"]).status.success());
    let files = write_user_files(&o);
    for args in [vec!["run", s, "--out", out], vec!["run", s, "--out", out, "--resume"], vec!["fit", out]] {
        let r = latdyn(&args);
        assert!(r.status.success(), "{args:?}: {}", stderr(&r));
        survive(&files);
    }
    let sharded = tmp.path().join("sharded");
    let sh = sharded.to_str().unwrap();
    assert!(latdyn(&["run", s, "--out", sh, "--shard", "1/2", "--quiet"]).status.success());
    let theirs = write_user_files(&sharded);
    for args in [
        vec!["run", s, "--out", sh, "--shard", "2/2"],
        vec!["merge", sh],
        vec!["run", s, "--out", sh, "--shard", "1/2"],
        vec!["run", s, "--out", sh, "--shard", "1/2", "--resume"],
    ] {
        let r = latdyn(&args);
        assert!(r.status.success(), "{args:?}: {}", stderr(&r));
        survive(&theirs);
    }
    let r = latdyn(&["run", s, "--out", out]);
    assert!(stderr(&r).contains("left `report/thesis-draft.md` and 1 more in place"), "{}", stderr(&r));
    assert!(o.join("report/simple-1.md").is_file() && o.join("manifest.json").is_file());
    // a suite runs each study into a folder of its own under the same rule
    let suite = tmp.path().join("suite");
    std::fs::create_dir_all(&suite).unwrap();
    std::fs::write(suite.join("small.yaml"), SMALL).unwrap();
    let root = tmp.path().join("root");
    let mine = write_user_files(&root.join("small"));
    let r = latdyn(&["run", suite.to_str().unwrap(), "--out", root.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    survive(&mine);
}

#[test]
fn of_two_runs_into_one_folder_one_writes_and_the_other_exits_2_naming_the_writer() {
    let tmp = tempfile::tempdir().unwrap();
    let (c, lone) = (tmp.path().join("c"), tmp.path().join("lone"));
    let spawn = |out: &Path| {
        Command::new(LATDYN)
            .args(["run", SLOW, "--out", out.to_str().unwrap(), "--runs-per-file", "600"])
            .current_dir(repo(""))
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    let first = spawn(&c);
    let deadline = Instant::now() + Duration::from_secs(30);
    while !c.join(".latdyn.lock").exists() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(5));
    }
    let second = spawn(&c).wait_with_output().unwrap();
    let first = first.wait_with_output().unwrap();
    // exactly one wins the lock (almost always the first)
    let (won, lost) = if first.status.success() { (first, second) } else { (second, first) };
    assert!(won.status.success(), "{}", String::from_utf8_lossy(&won.stderr));
    assert_eq!(lost.status.code(), Some(2), "{}", String::from_utf8_lossy(&lost.stderr));
    let err = String::from_utf8_lossy(&lost.stderr);
    assert!(err.contains("another latdyn process (pid ") && err.contains("is writing this folder"), "{err}");
    assert!(spawn(&lone).wait_with_output().unwrap().status.success());
    assert_eq!(parts(&c), parts(&lone), "the folder is complete and as a lone run leaves it");
    assert!(partials(&c).is_empty());
}

#[test]
fn sigint_stops_between_row_groups_with_exit_130_and_resume_gives_the_same_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let (o, lone) = (tmp.path().join("o"), tmp.path().join("lone"));
    let args = |out: &Path| ["run", SLOW, "--out", out.to_str().unwrap().to_string().leak(), "--runs-per-file", "300"];
    let child = Command::new(LATDYN).args(args(&o)).current_dir(repo("")).stderr(Stdio::piped()).spawn().unwrap();
    let deadline = Instant::now() + Duration::from_secs(60);
    while !o.join("runs/.progress.json").exists() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(5));
    }
    let kill = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(err.contains("stopped by signal 2") && err.contains("--resume"), "{err}");
    assert!(partials(&o).is_empty(), "{:?}", partials(&o));
    assert!(!o.join("manifest.json").exists(), "an interrupted run is not complete");
    let resumed = latdyn(&[&args(&o)[..], &["--resume"]].concat());
    assert!(resumed.status.success(), "{}", stderr(&resumed));
    assert!(latdyn(&args(&lone)).status.success());
    assert_eq!(parts(&o), parts(&lone));
}

#[test]
fn a_full_disk_exits_1_naming_the_file_leaves_no_partial_and_resumes_to_the_same_bytes() {
    let root = std::process::Command::new("id").arg("-u").output().map(|o| stdout(&o).trim() == "0").unwrap_or(false);
    if !root {
        eprintln!("skipped: mounting a small tmpfs needs root");
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let disk = tmp.path().join("disk");
    std::fs::create_dir_all(&disk).unwrap();
    let mount =
        Command::new("mount").args(["-t", "tmpfs", "-o", "size=300k", "tmpfs", disk.to_str().unwrap()]).status();
    if !mount.is_ok_and(|s| s.success()) {
        eprintln!("skipped: this machine refuses to mount a tmpfs");
        return;
    }
    struct Unmount(PathBuf);
    impl Drop for Unmount {
        fn drop(&mut self) {
            let _ = Command::new("umount").arg(&self.0).status();
        }
    }
    let _guard = Unmount(disk.clone());
    let (o, lone) = (disk.join("o"), tmp.path().join("lone"));
    let study = "studies/grau2002/factorial.yaml";
    let run = |out: &Path, extra: &[&str]| {
        latdyn(
            &[&["run", study, "--out", out.to_str().unwrap(), "--runs-per-file", "300", "--quiet"][..], extra].concat(),
        )
    };
    let full = run(&o, &[]);
    let err = stderr(&full);
    assert_eq!(full.status.code(), Some(1), "{err}");
    assert!(err.contains("No space left on device") && err.contains(o.to_str().unwrap()), "{err}");
    assert!(partials(&o).is_empty(), "{:?}", partials(&o));
    let grown = Command::new("mount").args(["-o", "remount,size=64m", disk.to_str().unwrap()]).status().unwrap();
    assert!(grown.success());
    let resumed = run(&o, &["--resume"]);
    assert!(resumed.status.success(), "{}", stderr(&resumed));
    assert!(run(&lone, &[]).status.success());
    assert_eq!(parts(&o), parts(&lone));
    for f in ["fits/models.parquet", "fits/terms.parquet", "report/table-5.2.md"] {
        assert_eq!(std::fs::read(o.join(f)).unwrap(), std::fs::read(lone.join(f)).unwrap(), "{f}");
    }
}

#[test]
fn a_finished_run_leaves_no_journal_nor_a_stale_pid_and_resumes_as_complete() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("small.yaml");
    std::fs::write(&study, SMALL).unwrap();
    let (o, lone) = (tmp.path().join("o"), tmp.path().join("lone"));
    let args = |out: &Path| {
        ["run", study.to_str().unwrap(), "--out", out.to_str().unwrap().to_string().leak(), "--runs-per-file", "1"]
    };
    let finished = |dir: &Path| {
        assert!(!dir.join("runs/.progress.json").exists(), "the journal of a finished run is gone");
        assert_eq!(std::fs::read(dir.join(".latdyn.lock")).unwrap(), b"", "the lock holds no stale pid");
        assert!(dir.join("manifest.json").is_file());
    };
    let r = latdyn(&args(&o));
    assert!(r.status.success(), "{}", stderr(&r));
    finished(&o);
    let before = parts(&o);
    let r = latdyn(&[&args(&o)[..], &["--resume"]].concat());
    assert!(r.status.success(), "{}", stderr(&r));
    assert!(stderr(&r).contains("resuming: 3 of 3 parts already complete and intact"), "{}", stderr(&r));
    assert_eq!(parts(&o), before, "nothing is recomputed");
    finished(&o);
    // a part lost after the run: the manifest's checksums find it, and it alone is recomputed
    std::fs::remove_file(o.join("runs/part-00001.parquet")).unwrap();
    let r = latdyn(&[&args(&o)[..], &["--resume"]].concat());
    assert!(stderr(&r).contains("resuming: 2 of 3 parts already complete and intact"), "{}", stderr(&r));
    assert_eq!(parts(&o), before);
    finished(&o);
    assert!(latdyn(&["fit", o.to_str().unwrap()]).status.success());
    finished(&o);
    // a shard's folder too
    assert!(latdyn(&[&args(&lone)[..], &["--shard", "1/2", "--quiet"]].concat()).status.success());
    let shard = lone.join("runs/shard-1-of-2");
    assert!(!shard.join(".progress.json").exists() && shard.join(".manifest.json").is_file());
    assert_eq!(std::fs::read(shard.join(".latdyn.lock")).unwrap(), b"");
}
