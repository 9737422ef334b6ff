//! Crashes and resume, failed runs, sharding: a SIGKILL mid-run and `--resume`, corrupted parts,
//! `--strict`, shards merged back equal to a single-machine run.

use crate::common::*;
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// A 10,000-run factorial, long enough to kill in the middle.
const BIG: &str = "name: big\nvehicle: medium\nmaneuver: {duration_s: 4}\ndesign:\n  full_factorial:\n    m: {span_pct: 50, steps: 10}\n    iz: {span_pct: 50, steps: 10}\n    sf: {span_pct: 50, steps: 10}\n    krs: {span_pct: 50, steps: 10}\n";

fn parts(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> =
        walk(&dir.join("runs")).into_iter().filter(|p| p.extension().is_some_and(|e| e == "parquet")).collect();
    v.sort();
    v
}

#[test]
fn a_sigkilled_run_resumes_to_the_same_rows_and_never_leaves_a_file_that_looks_complete() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("big.yaml");
    std::fs::write(&study, BIG).unwrap();
    let (killed, whole) = (tmp.path().join("killed"), tmp.path().join("whole"));
    let args = |out: &Path| {
        vec![
            "run".to_string(),
            study.to_str().unwrap().into(),
            "--out".into(),
            out.to_str().unwrap().into(),
            "--runs-per-file".into(),
            "500".into(),
        ]
    };
    let mut child = Command::new(LATDYN).args(args(&killed)).stderr(std::process::Stdio::null()).spawn().unwrap();
    let start = Instant::now();
    while parts(&killed).len() < 4 {
        assert!(start.elapsed() < Duration::from_secs(60), "no parts appeared");
        assert!(child.try_wait().unwrap().is_none(), "the run finished before it could be killed");
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    assert!(!killed.join("manifest.json").exists(), "a killed run has no manifest");
    let done = parts(&killed).len();
    assert!((4..20).contains(&done), "{done} parts written before the kill");
    // every file that looks like a part is complete: it reads back in full
    for p in parts(&killed) {
        let f = std::fs::File::open(&p).unwrap();
        let r =
            parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(f).expect("a complete Parquet file");
        assert_eq!(r.metadata().file_metadata().num_rows(), 500, "{}", p.display());
    }
    let mut resume = args(&killed);
    resume.push("--resume".into());
    let o = latdyn(&resume.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{}", stderr(&o));
    // a part renamed into place just before the kill, but not yet journalled, is recomputed
    let kept: usize = stderr(&o)
        .split("resuming: ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|n| n.parse().ok())
        .expect("a resume line");
    assert!(kept == done || kept + 1 == done, "kept {kept} of {done} parts: {}", stderr(&o));
    let o = latdyn(&args(&whole).iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success());
    let (a, b) = (parts(&killed), parts(&whole));
    assert_eq!(a.len(), 20);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(
            std::fs::read(x).unwrap(),
            std::fs::read(y).unwrap(),
            "{} differs from the uninterrupted run",
            x.display()
        );
    }
}

#[test]
fn resume_recomputes_a_corrupted_part_and_refuses_another_study() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("f");
    let run = |extra: &[&str]| {
        let mut a =
            vec!["run", "studies/grau2002/factorial.yaml", "--out", out.to_str().unwrap(), "--runs-per-file", "600"];
        a.extend_from_slice(extra);
        latdyn(&a)
    };
    assert!(run(&["--quiet"]).status.success());
    let part = out.join("runs/part-00001.parquet");
    let good = std::fs::read(&part).unwrap();
    let mut bad = good.clone();
    bad[100] ^= 0xff;
    std::fs::write(&part, &bad).unwrap();
    let o = run(&["--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("resuming: 4 of 5 parts already complete"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&part).unwrap(), good, "the corrupted part is recomputed");
    let other = latdyn(&[
        "run",
        "studies/grau2002/corrected-factorial.yaml",
        "--out",
        out.to_str().unwrap(),
        "--resume",
        "--runs-per-file",
        "600",
    ]);
    assert_eq!(other.status.code(), Some(2), "{}", stderr(&other));
    assert!(stderr(&other).contains("holds runs of a different study"), "{}", stderr(&other));
}

#[test]
fn failed_runs_are_counted_and_kept_and_strict_makes_them_an_error() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("lift.yaml");
    std::fs::write(&study, "name: lift\nvehicle: medium\nmodel: {formulation: thesis, integrator: thesis}\nmaneuver: {duration_s: 2}\ndesign:\n  list:\n    - {delta: 2}\n    - {delta: 45, v: 60}\n    - {delta: 20, v: 60}\n").unwrap();
    let out = tmp.path().join("o");
    let o = latdyn(&["run", study.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "failed runs do not stop a study: {}", stderr(&o));
    assert!(stderr(&o).contains("warning: lift: 2 of 3 runs are not `ok` (2 two_wheel_lift"), "{}", stderr(&o));
    let b = read_runs(&out);
    let status = str_col(&b[0], "status");
    let time = f64_col(&b[0], "status_time_s");
    assert_eq!((status.value(0), status.value(1), status.value(2)), ("ok", "two_wheel_lift", "two_wheel_lift"));
    assert!(arrow::array::Array::is_null(time, 0) && time.value(1) > 0.0 && time.value(1) < 2.0);
    let strict = latdyn(&["run", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "--strict"]);
    assert_eq!(strict.status.code(), Some(1), "{}", stderr(&strict));
    assert!(out.join("manifest.json").exists(), "--strict still keeps every row");
}

#[test]
fn shards_merged_equal_a_single_machine_run_and_a_missing_shard_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let (single, sharded) = (tmp.path().join("single"), tmp.path().join("sharded"));
    let study = "studies/grau2002/factorial.yaml";
    assert!(latdyn(&["run", study, "--out", single.to_str().unwrap(), "--quiet", "--threads", "1"]).status.success());
    for k in 1..=3 {
        let o = Command::new(LATDYN)
            .args(["run", study, "--out", sharded.to_str().unwrap(), "--quiet"])
            .env("SLURM_ARRAY_TASK_ID", (k - 1).to_string())
            .env("SLURM_ARRAY_TASK_COUNT", "3")
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(sharded.join(format!("runs/shard-{k}-of-3/part-00000.parquet")).exists());
    }
    let partial = tmp.path().join("partial");
    let copy = Command::new("cp").args(["-r", sharded.to_str().unwrap(), partial.to_str().unwrap()]).status().unwrap();
    assert!(copy.success());
    std::fs::remove_dir_all(partial.join("runs/shard-2-of-3")).unwrap();
    let o = latdyn(&["merge", partial.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("shards missing [2]"), "{}", stderr(&o));
    // a left-over file from an earlier single run, or a shard file changed after it finished
    std::fs::remove_dir_all(&partial).unwrap();
    assert!(Command::new("cp")
        .args(["-r", sharded.to_str().unwrap(), partial.to_str().unwrap()])
        .status()
        .unwrap()
        .success());
    std::fs::copy(single.join("runs/part-00000.parquet"), partial.join("runs/part-00000.parquet")).unwrap();
    let o = latdyn(&["merge", partial.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("part-00000.parquet: is not part of any shard"), "{}", stderr(&o));
    std::fs::remove_file(partial.join("runs/part-00000.parquet")).unwrap();
    let f = partial.join("runs/shard-3-of-3/part-00000.parquet");
    let mut bytes = std::fs::read(&f).unwrap();
    bytes[64] ^= 1;
    std::fs::write(&f, bytes).unwrap();
    let o = latdyn(&["merge", partial.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("checksum differs"), "{}", stderr(&o));
    assert!(!partial.join("manifest.json").exists(), "a refused merge writes no manifest");
    let o = latdyn(&["merge", sharded.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(rows_by_run_id(&sharded), rows_by_run_id(&single), "sharded rows equal the single run's");
    for f in ["fits/models.parquet", "fits/terms.parquet", "report/table-5.2.md"] {
        assert_eq!(std::fs::read(sharded.join(f)).unwrap(), std::fs::read(single.join(f)).unwrap(), "{f}");
    }
}

#[test]
fn bad_command_lines_exit_2_naming_what_is_wrong() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("o");
    let o = out.to_str().unwrap();
    let f = "studies/grau2002/factorial.yaml";
    let cases: [(&[&str], &str); 12] = [
        (&["run", "no-such-study.yaml", "--out", o], "no-such-study.yaml: cannot read the study"),
        (&["fit", o], ": does not exist: give an output folder that `latdyn run` wrote"),
        (&["merge", o], ": does not exist: give an output folder that `latdyn run` wrote"),
        (&["fit", f], "factorial.yaml: is not a folder"),
        (
            &["simulate", "--table", "tests/steer_tables/ok.csv"],
            "a steer table is the input of `--maneuver steer_table`",
        ),
        (
            &["simulate", "--formulation", "thesis_b_rear_sign_flipped"],
            "`thesis_b_rear_sign_flipped` is not a model to choose",
        ),
        (&["simulate", "--formulation", "thesys"], "`thesys` is not one of thesis, corrected (did you mean `thesis`?)"),
        (&["run", f, "--out", o, "--threads", "0"], "'--threads <THREADS>'"),
        (&["run", f, "--out", o, "--shard", "4/3"], "shard 4/3: need 1 <= K <= N"),
        (&["run", f, "--out", o, "--shard", "two"], "`two` is not K/N"),
        (&["run", f, "--out", o, "--runs-per-file", "0"], "'--runs-per-file <RUNS_PER_FILE>'"),
        (&["slurm", f, "--array", "0", "--out", o], "'--array <ARRAY>'"),
    ];
    for (args, expected) in cases {
        let r = latdyn(args);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {}", stderr(&r));
        assert!(stderr(&r).contains(expected), "{args:?}: expected `{expected}` in {}", stderr(&r));
        assert!(!out.exists(), "{args:?} created the output folder");
    }
    // an existing folder that latdyn did not write still says so
    std::fs::create_dir_all(&out).unwrap();
    let r = latdyn(&["merge", o]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("no manifest.json and no finished runs/shard-K-of-N/"), "{}", stderr(&r));
    // the evidence-only formulation is neither offered nor suggested
    let help = latdyn(&["simulate", "--help"]);
    assert!(help.status.success() && !stdout(&help).contains("flipped"), "{}", stdout(&help));
    assert!(!stderr(&latdyn(&["simulate", "--formulation", "thesys"])).contains("flipped"));
}

#[test]
fn resume_with_another_runs_per_file_recomputes_parts_that_cover_other_run_ids() {
    let tmp = tempfile::tempdir().unwrap();
    let (out, whole) = (tmp.path().join("o"), tmp.path().join("w"));
    let f = "studies/grau2002/factorial.yaml";
    let run = |dir: &Path, per_file: &str, extra: &[&str]| {
        let mut a = vec!["run", f, "--out", dir.to_str().unwrap(), "--runs-per-file", per_file];
        a.extend_from_slice(extra);
        latdyn(&a)
    };
    assert!(run(&out, "500", &["--quiet"]).status.success());
    let o = run(&out, "1000", &["--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("resuming: 0 of 3 parts already complete"), "{}", stderr(&o));
    assert!(run(&whole, "1000", &["--quiet"]).status.success());
    assert_eq!(parts(&out).len(), 3, "the parts of the 500-run layout are gone: {:?}", parts(&out));
    assert_eq!(rows_by_run_id(&out), rows_by_run_id(&whole));
    assert_eq!(
        std::fs::read(out.join("fits/models.parquet")).unwrap(),
        std::fs::read(whole.join("fits/models.parquet")).unwrap()
    );
}
