//! What the commands share on the terminal: the runner's progress (an indicatif bar on stderr
//! when it is a terminal, the resume note and the summary line unless `--quiet`), the signals
//! that stop a run, and the warnings and summaries printed after one.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use latdyn_analysis::Analysed;
use latdyn_core::{Error, Result};
use latdyn_store::manifest::Manifest;
use latdyn_study::Study;
use latdyn_study::{summary_line, Progress};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// SIGINT and SIGTERM, each with the flag its handler sets.
static SIGNALS: OnceLock<Vec<(i32, Arc<AtomicBool>)>> = OnceLock::new();

/// Makes SIGINT and SIGTERM ask the runner to stop between row groups; a second one ends the
/// process at once (exit 130 / 143).
pub(super) fn catch_signals() {
    SIGNALS.get_or_init(|| {
        [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM]
            .into_iter()
            .map(|sig| {
                let flag = Arc::new(AtomicBool::new(false));
                let _ = signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, flag.clone());
                let _ = signal_hook::flag::register(sig, flag.clone());
                (sig, flag)
            })
            .collect()
    });
}

/// Warns about files latdyn did not write and left in place.
pub(super) fn warn_foreign(out: &Path, files: &[PathBuf]) {
    if let Some(first) = files.first() {
        let more = if files.len() > 1 { format!(" and {} more", files.len() - 1) } else { String::new() };
        eprintln!(
            "warning: {}: left `{}`{more} in place: latdyn did not write it, so it neither removes nor reads it",
            out.display(),
            first.display()
        );
    }
}

pub(super) struct Bar {
    quiet: bool,
    bar: Mutex<Option<ProgressBar>>,
}

impl Bar {
    pub(super) fn new(quiet: bool) -> Self {
        Bar { quiet, bar: Mutex::new(None) }
    }
}

impl Progress for Bar {
    fn resumed(&self, study: &str, kept: usize, parts: usize) {
        if !self.quiet {
            eprintln!("{study}: resuming: {kept} of {parts} parts already complete and intact");
        }
    }

    fn start(&self, _study: &str, runs: u64) {
        if self.quiet || !std::io::stderr().is_terminal() {
            return;
        }
        let bar = ProgressBar::with_draw_target(Some(runs), ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} runs  {per_sec}  ETA {eta}").expect("a valid template"),
        );
        *self.bar.lock().expect("progress lock") = Some(bar);
    }

    fn advance(&self, runs: u64) {
        if let Some(b) = self.bar.lock().expect("progress lock").as_ref() {
            b.inc(runs);
        }
    }

    fn kept_foreign(&self, out: &Path, files: &[PathBuf]) {
        warn_foreign(out, files);
    }

    fn stop_requested(&self) -> Option<i32> {
        SIGNALS.get()?.iter().find(|(_, f)| f.load(Ordering::Relaxed)).map(|(sig, _)| *sig)
    }

    fn finish(&self, manifest: &Manifest, out: &Path) {
        if let Some(b) = self.bar.lock().expect("progress lock").take() {
            b.finish_and_clear();
        }
        if !self.quiet {
            eprintln!("{}", summary_line(manifest, out));
        }
    }
}

/// Warns on stderr about runs that are not `ok`; with `strict` they are an error (exit 1).
pub(super) fn warn_failed(m: &Manifest, strict: bool) -> Result<()> {
    let bad: u64 = m.runs_by_status.iter().filter(|(k, _)| k.as_str() != "ok").map(|(_, v)| v).sum();
    if bad == 0 {
        return Ok(());
    }
    let counts: Vec<String> =
        m.runs_by_status.iter().filter(|(k, _)| k.as_str() != "ok").map(|(k, v)| format!("{v} {k}")).collect();
    let msg = format!(
        "{}: {bad} of {} runs are not `ok` ({}; see the `status` and `status_time_s` columns)",
        m.study,
        m.runs_total,
        counts.join(", ")
    );
    if strict {
        return Err(Error::Failed(msg));
    }
    eprintln!("warning: {msg}");
    Ok(())
}

/// The line after a study's analysis: what was fitted and where its report went.
pub(super) fn print_fitted(study: &Study, analysed: Option<&Analysed>, dir: &Path, quiet: bool) {
    let Some(analysed) = analysed.filter(|_| !quiet) else { return };
    let indices = analysed.indices.rows.len();
    let what = match (analysed.fitted_models(), indices) {
        (m, 0) => format!("{m} models fitted"),
        (0, i) => format!("{i} sensitivity indices"),
        (m, i) => format!("{m} models fitted, {i} sensitivity indices"),
    };
    eprintln!("{}: {what} -> {}", study.name, dir.join("report").display());
}
