//! `latdyn slurm --submit` on a real one-node Slurm cluster on localhost: the job array of shards
//! and its dependent merge job give the rows and fits of a single-machine run.
//!
//! The cluster is started by `tests/slurm/start-local-slurm.sh` (a copy of
//! `shared/tools/local-slurm/`) in a private folder with its own munge key and free ports, and is
//! always stopped (and purged) at the end, by a guard, even when an assertion fails. Without Slurm
//! and without the rights to install it, the test says `skipping: <why>` and passes.

use crate::common::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Where the clusters of this test live (one folder per test process in it, `run-<pid>`):
/// `/tmp/latdyn-slurm-test`, with `-<uid>` added for a user other than root.
fn clusters() -> PathBuf {
    match euid() {
        Some(0) => PathBuf::from("/tmp/latdyn-slurm-test"),
        uid => PathBuf::from(format!("/tmp/latdyn-slurm-test-{}", uid.unwrap_or(u32::MAX))),
    }
}

/// How long the array and the merge may take together (they take a few seconds).
const TIMEOUT: Duration = Duration::from_secs(180);
const PACKAGES: [&str; 4] = ["slurmctld", "slurmd", "slurm-client", "munge"];

fn on_path(prog: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(prog).is_file()))
}

/// What is missing to run a cluster: clients on PATH (latdyn runs `sbatch` from PATH), daemons
/// where the start script looks for them.
fn missing() -> Vec<String> {
    let mut out: Vec<String> =
        ["sbatch", "squeue", "scontrol", "sinfo"].into_iter().filter(|p| !on_path(p)).map(String::from).collect();
    for d in ["/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/sbin/munged"] {
        if !Path::new(d).is_file() {
            out.push(d.to_string());
        }
    }
    out
}

/// The effective user id (from /proc, so that it needs no program on PATH).
fn euid() -> Option<u32> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status.lines().find_map(|l| l.strip_prefix("Uid:"))?.split_whitespace().nth(1)?.parse().ok()
}

fn can_sudo() -> bool {
    on_path("sudo")
        && Command::new("sudo").args(["-n", "true"]).stdin(Stdio::null()).output().is_ok_and(|o| o.status.success())
}

/// Ok when a private cluster can be started: Slurm is there (installed with apt-get if missing)
/// and we are root or have passwordless sudo (the start script runs the daemons as root).
fn slurm_usable() -> Result<(), String> {
    let absent = missing();
    let sudo = if euid() == Some(0) {
        false
    } else if can_sudo() {
        true
    } else if absent.is_empty() {
        return Err("not root and no passwordless sudo: start-local-slurm.sh must run munged, slurmctld and \
                    slurmd as root"
            .into());
    } else {
        return Err(format!("Slurm is not installed (missing {absent:?}) and we are not root, so cannot apt-get it"));
    };
    if absent.is_empty() {
        return Ok(());
    }
    eprintln!("Slurm missing ({absent:?}): apt-get install {}", PACKAGES.join(" "));
    let apt = |args: &[&str]| -> Result<Output, String> {
        let mut c = if sudo { Command::new("sudo") } else { Command::new("apt-get") };
        if sudo {
            c.args(["-n", "-E", "apt-get"]);
        }
        c.args(args)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .stdin(Stdio::null())
            .output()
            .map_err(|e| format!("Slurm is not installed (missing {absent:?}) and apt-get cannot run: {e}"))
    };
    let update = apt(&["update", "-qq"])?;
    let mut install = vec!["install", "-y", "-qq", "--no-install-recommends"];
    install.extend(PACKAGES);
    let o = apt(&install)?;
    if !o.status.success() {
        return Err(format!(
            "Slurm is not installed (missing {absent:?}) and apt-get install failed: {} {}",
            stderr(&update).trim(),
            stderr(&o).trim()
        ));
    }
    let absent = missing();
    if !absent.is_empty() {
        return Err(format!("after apt-get install, still missing {absent:?} (is /usr/bin on PATH?)"));
    }
    Ok(())
}

/// The start time of process `pid` (field 22 of /proc/PID/stat), to tell it from a reused pid.
fn start_time(pid: u32) -> Option<String> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    stat.rsplit_once(')')?.1.split_whitespace().nth(19).map(String::from)
}

/// A free TCP port on 127.0.0.1 (held by the returned listener until it is dropped).
fn free_port() -> (std::net::TcpListener, u16) {
    let l = std::net::TcpListener::bind("127.0.0.1:0").expect("bind 127.0.0.1:0");
    let port = l.local_addr().unwrap().port();
    (l, port)
}

fn tail(path: &Path, lines: usize) -> String {
    match std::fs::read_to_string(path) {
        Ok(s) => {
            let v: Vec<&str> = s.lines().collect();
            v[v.len().saturating_sub(lines)..].join("\n")
        }
        Err(e) => format!("({e})"),
    }
}

/// A private cluster under `base`; dropping it stops its daemons and purges its folder.
struct Cluster {
    base: PathBuf,
    ports: (u16, u16),
}

impl Cluster {
    fn conf(&self) -> PathBuf {
        self.base.join("etc/slurm.conf")
    }

    fn script(&self, name: &str, args: &[&str]) -> Output {
        let mut c = Command::new(repo(&format!("tests/slurm/{name}")));
        c.args(args)
            .env("SLURM_LOCAL_BASE", &self.base)
            .env("SLURM_LOCAL_CTLD_PORT", self.ports.0.to_string())
            .env("SLURM_LOCAL_SLURMD_PORT", self.ports.1.to_string())
            .env("SLURM_CONF", self.conf())
            .stdin(Stdio::null());
        // The daemons it starts may keep inherited pipes open: write to a file, not a pipe.
        let log = self.base.join(format!("{name}.log"));
        let f = std::fs::File::create(&log).expect("script log");
        c.stdout(f.try_clone().unwrap()).stderr(f);
        let status = c.status().unwrap_or_else(|e| panic!("cannot run {name}: {e}"));
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        Output { status, stdout: text.into_bytes(), stderr: Vec::new() }
    }

    /// A Slurm client command against this cluster; returns its stdout (and stderr, if any).
    fn client(&self, prog: &str, args: &[&str]) -> String {
        match Command::new(prog).args(args).env("SLURM_CONF", self.conf()).stdin(Stdio::null()).output() {
            Ok(o) => format!("{}{}", stdout(&o), stderr(&o)),
            Err(e) => format!("cannot run {prog}: {e}"),
        }
    }

    /// The logs of the cluster and of the jobs writing to `job_logs`, for a failure message.
    fn diagnostics(&self, job_logs: &Path) -> String {
        let mut s = String::new();
        s += &format!("--- squeue\n{}\n", self.client("squeue", &["-o", "%i %j %T %r"]));
        s += &format!("--- scontrol show job\n{}\n", self.client("scontrol", &["show", "job", "-o"]));
        s += &format!("--- sinfo\n{}\n", self.client("sinfo", &[]));
        for log in ["log/slurmctld.log", "log/slurmd.log", "munge/munged.log", "start-local-slurm.sh.log"] {
            s +=
                &format!("--- {} (last 60 lines)\n{}\n", self.base.join(log).display(), tail(&self.base.join(log), 60));
        }
        let mut outs: Vec<PathBuf> =
            walk(job_logs).into_iter().filter(|p| p.extension().is_some_and(|e| e == "out")).collect();
        outs.sort();
        if outs.is_empty() {
            s += &format!("--- no job output files in {}\n", job_logs.display());
        }
        for o in outs {
            s += &format!("--- {}\n{}\n", o.display(), tail(&o, 60));
        }
        s
    }

    /// Stops and purges the clusters of earlier test processes that died without doing so.
    fn reap_stale() {
        let Ok(rd) = std::fs::read_dir(clusters()) else { return };
        for e in rd.flatten() {
            let dir = e.path();
            let owner = std::fs::read_to_string(dir.join("owner")).unwrap_or_default();
            let mut it = owner.split_whitespace();
            let (pid, started) = (it.next().and_then(|p| p.parse::<u32>().ok()), it.next().map(String::from));
            if pid.is_some_and(|p| p != std::process::id() && start_time(p).is_some() && start_time(p) == started) {
                continue; // a live test process owns it
            }
            eprintln!("reaping a stale cluster in {}", dir.display());
            let stale = Cluster { base: dir.clone(), ports: (0, 0) };
            let o = stale.script("stop-local-slurm.sh", &["--purge"]);
            eprint!("{}", stdout(&o));
            let _ = std::fs::remove_dir_all(&dir);
        }
    }

    /// Starts a fresh cluster in `clusters()/run-<pid>` on free ports (retrying if a port was taken).
    fn start() -> Cluster {
        Cluster::reap_stale();
        let base = clusters().join(format!("run-{}", std::process::id()));
        for attempt in 1..=3 {
            let _ = std::fs::remove_dir_all(&base);
            std::fs::create_dir_all(&base).expect("cluster folder");
            let me = std::process::id();
            std::fs::write(base.join("owner"), format!("{me} {}\n", start_time(me).unwrap_or_default())).unwrap();
            let ((l1, p1), (l2, p2)) = (free_port(), free_port());
            drop((l1, l2));
            let cluster = Cluster { base: base.clone(), ports: (p1, p2) };
            let t = Instant::now();
            let o = cluster.script("start-local-slurm.sh", &[]);
            if o.status.success() {
                eprintln!(
                    "local Slurm up in {:.1} s (ports {p1}/{p2}, SLURM_CONF={})",
                    t.elapsed().as_secs_f64(),
                    cluster.conf().display()
                );
                return cluster;
            }
            let logs = format!(
                "{}\n{}\n{}",
                stdout(&o),
                tail(&base.join("log/slurmctld.log"), 40),
                tail(&base.join("log/slurmd.log"), 40)
            );
            if attempt < 3 && logs.contains("Address already in use") {
                eprintln!("port {p1} or {p2} was taken; retrying on others");
                continue; // the guard of `cluster` stops and purges it
            }
            let diag = cluster.diagnostics(&base);
            panic!("start-local-slurm.sh failed ({}):\n{diag}", o.status);
        }
        unreachable!()
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        if self.ports == (0, 0) {
            return; // a stale cluster, stopped by reap_stale
        }
        let o = self.script("stop-local-slurm.sh", &["--purge"]);
        eprint!("{}", stdout(&o).lines().map(|l| format!("stop-local-slurm: {l}\n")).collect::<String>());
        let _ = std::fs::remove_dir_all(&self.base);
    }
}

/// The `exec ...` line of an sbatch script, and the paths on it and in its `#SBATCH --output=`.
fn script_paths(script: &str) -> (String, Vec<String>) {
    let exec = script.lines().find(|l| l.starts_with("exec ")).unwrap_or_else(|| panic!("no exec line:\n{script}"));
    let mut paths: Vec<String> = Vec::new();
    // Paths are single-quoted only when they need it; these test paths have no spaces.
    let words: Vec<&str> = exec.split_whitespace().map(|w| w.trim_matches('\'')).collect();
    paths.push(words[1].to_string());
    // every word after the subcommand that is neither a flag nor the value of `--threads`
    let after_threads = |i: usize| i > 0 && words[i - 1] == "--threads";
    paths.extend(
        (3..words.len()).filter(|&i| !words[i].starts_with("--") && !after_threads(i)).map(|i| words[i].to_string()),
    );
    for l in script.lines() {
        if let Some(p) = l.strip_prefix("#SBATCH --output=") {
            paths.push(p.trim_matches('"').to_string());
        }
    }
    (exec.to_string(), paths)
}

#[test]
fn a_slurm_job_array_and_its_merge_job_give_the_rows_of_a_single_machine_run() {
    if let Err(why) = slurm_usable() {
        eprintln!("skipping: {why}");
        return;
    }
    let started = Instant::now();
    let cluster = Cluster::start();
    let conf = cluster.conf();

    // Relative study and output paths, from another folder than the jobs will have: the scripts
    // must hold absolute paths.
    let tmp = tempfile::tempdir().unwrap();
    std::fs::copy(repo("studies/grau2002/factorial.yaml"), tmp.path().join("factorial.yaml")).unwrap();
    let (single, sharded) = (tmp.path().join("single"), tmp.path().join("sharded"));
    let o = Command::new(LATDYN)
        .args(["slurm", "factorial.yaml", "--array", "3", "--submit", "--out", "sharded"])
        .current_dir(tmp.path())
        .env("SLURM_CONF", &conf)
        .output()
        .unwrap();
    assert!(o.status.success(), "latdyn slurm --submit failed: {}\n{}", stderr(&o), cluster.diagnostics(&sharded));
    let printed = stdout(&o);
    eprint!("latdyn slurm printed:\n{printed}");
    let (array_sh, merge_sh) =
        (sharded.join("slurm/factorial-array.sbatch"), sharded.join("slurm/factorial-merge.sbatch"));
    assert!(printed.contains(array_sh.to_str().unwrap()) && printed.contains(merge_sh.to_str().unwrap()), "{printed}");
    let ids = printed
        .lines()
        .find_map(|l| l.strip_prefix("submitted array job "))
        .unwrap_or_else(|| panic!("no `submitted array job` line in {printed}"));
    let (array_id, merge_id) = ids.split_once(" and merge job ").expect("two job ids");
    let (array_id, merge_id) = (array_id.trim().to_string(), merge_id.trim().to_string());
    assert!(array_id.parse::<u64>().is_ok() && merge_id.parse::<u64>().is_ok(), "job ids `{array_id}` `{merge_id}`");

    // The scripts run on the node, from wherever Slurm starts them: absolute paths only.
    let exe = std::fs::canonicalize(LATDYN).unwrap();
    for sh in [&array_sh, &merge_sh] {
        let text = std::fs::read_to_string(sh).unwrap();
        let (exec, paths) = script_paths(&text);
        for p in &paths {
            assert!(
                Path::new(p).is_absolute(),
                "{}: `{p}` is not absolute (in `{exec}`); src/cli/study.rs fn slurm must pass absolute paths",
                sh.display()
            );
        }
        assert_eq!(std::fs::canonicalize(&paths[0]).unwrap(), exe, "{}: runs another latdyn", sh.display());
        assert!(exec.contains(sharded.to_str().unwrap()), "{}: `{exec}` does not write to {sharded:?}", sh.display());
    }
    assert!(std::fs::read_to_string(&array_sh).unwrap().contains("--array=0-2"));

    // Wait until both jobs have left the queue (sacct is unavailable: poll squeue).
    let submitted = Instant::now();
    loop {
        let q = Command::new("squeue").args(["-h", "-o", "%i %T %r"]).env("SLURM_CONF", &conf).output().unwrap();
        assert!(q.status.success(), "squeue failed: {}\n{}", stderr(&q), cluster.diagnostics(&sharded));
        let queue = stdout(&q);
        if queue.trim().is_empty() {
            break;
        }
        assert!(
            !queue.contains("DependencyNeverSatisfied"),
            "an array task failed, so the merge job can never start:\n{queue}\n{}",
            cluster.diagnostics(&sharded)
        );
        assert!(
            submitted.elapsed() < TIMEOUT,
            "the jobs did not finish within {TIMEOUT:?}:\n{queue}\n{}",
            cluster.diagnostics(&sharded)
        );
        std::thread::sleep(Duration::from_millis(250));
    }
    let ran = submitted.elapsed();
    for id in [&array_id, &merge_id] {
        let show = cluster.client("scontrol", &["show", "job", "-o", id]);
        let lines: Vec<&str> = show.lines().filter(|l| !l.trim().is_empty()).collect();
        let want = if id == &array_id { 3 } else { 1 };
        assert_eq!(lines.len(), want, "job {id}: {show}\n{}", cluster.diagnostics(&sharded));
        for l in lines {
            assert!(
                l.contains("JobState=COMPLETED") && l.contains("ExitCode=0:0"),
                "job {id} did not succeed: {l}\n{}",
                cluster.diagnostics(&sharded)
            );
        }
    }
    for k in 1..=3 {
        assert!(sharded.join(format!("runs/shard-{k}-of-3/part-00000.parquet")).exists(), "shard {k}");
    }
    assert!(sharded.join("manifest.json").exists(), "no manifest.json after merge:\n{}", cluster.diagnostics(&sharded));
    let merge_log = sharded.join(format!("slurm/merge-{merge_id}.out"));
    let merge_out = std::fs::read_to_string(&merge_log).unwrap_or_else(|e| panic!("{}: {e}", merge_log.display()));
    assert!(merge_out.contains("factorial: merged 2401 runs"), "{merge_out}");

    // The same study on this machine, in one process.
    let o = Command::new(LATDYN)
        .args(["run", "factorial.yaml", "--out", "single", "--quiet"])
        .current_dir(tmp.path())
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("SLURM_ARRAY_TASK_COUNT")
        .env_remove("SLURM_ARRAY_TASK_MIN")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let (a, b) = (rows_by_run_id(&sharded), rows_by_run_id(&single));
    assert_eq!(b.len(), 2401);
    if a != b {
        let at = a.iter().zip(&b).position(|(x, y)| x != y).unwrap_or(a.len().min(b.len()));
        panic!(
            "the Slurm shards' rows differ from the single run's ({} vs {} rows); first difference at #{at}:\n{:?}\n{:?}",
            a.len(),
            b.len(),
            a.get(at),
            b.get(at)
        );
    }
    for f in ["fits/models.parquet", "fits/terms.parquet", "report/table-5.2.md"] {
        let (x, y) = (std::fs::read(sharded.join(f)), std::fs::read(single.join(f)));
        assert!(x.is_ok() && x.as_ref().ok() == y.as_ref().ok(), "{f} differs (or is missing) after the Slurm merge");
    }
    eprintln!(
        "Slurm array {array_id} (3 tasks) and merge {merge_id}: {:.1} s from submission; test {:.1} s in all",
        ran.as_secs_f64(),
        started.elapsed().as_secs_f64()
    );
    drop(cluster);
}
