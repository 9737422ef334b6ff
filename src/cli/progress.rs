//! The runner's progress on the terminal: an indicatif bar on stderr when it is a terminal,
//! the resume note and the summary line unless `--quiet`.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use latdyn_store::manifest::Manifest;
use latdyn_study::runner::{summary_line, Progress};
use std::io::IsTerminal;
use std::path::Path;
use std::sync::Mutex;

pub struct Bar {
    quiet: bool,
    bar: Mutex<Option<ProgressBar>>,
}

impl Bar {
    pub fn new(quiet: bool) -> Self {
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

    fn finish(&self, manifest: &Manifest, out: &Path) {
        if let Some(b) = self.bar.lock().expect("progress lock").take() {
            b.finish_and_clear();
        }
        if !self.quiet {
            eprintln!("{}", summary_line(manifest, out));
        }
    }
}
