//! Progress bars on standard error, and a training observer that drives one.
//!
//! Bars are drawn only when standard error is a terminal and `--quiet` was not given, and
//! only once the work has taken more than a second, so quick steps stay silent.

use std::io::IsTerminal;
use std::ops::ControlFlow;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use somkit::{EpochReport, Observer};

/// How long work runs before its bar appears.
const SHOW_AFTER: Duration = Duration::from_secs(1);

/// Whether and where to show progress and messages.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    bars: bool,
    messages: bool,
}

impl Progress {
    /// Bars when standard error is a terminal and not `quiet`; messages unless `quiet`.
    pub fn new(quiet: bool) -> Self {
        Progress {
            bars: !quiet && std::io::stderr().is_terminal(),
            messages: !quiet,
        }
    }

    /// Neither bars nor messages.
    pub fn silent() -> Self {
        Progress {
            bars: false,
            messages: false,
        }
    }

    /// Prints a line on standard error unless quiet.
    pub fn note(&self, text: impl AsRef<str>) {
        if self.messages {
            eprintln!("{}", text.as_ref());
        }
    }

    /// A bar for `total` steps of the task `what`.
    pub fn bar(&self, total: u64, what: &str) -> Bar {
        let pb = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        pb.set_style(
            ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} {elapsed} (eta {eta})")
                .expect("valid template")
                .progress_chars("=> "),
        );
        pb.set_message(what.to_string());
        Bar {
            pb,
            what: what.to_string(),
            enabled: self.bars,
            shown: false,
            start: Instant::now(),
        }
    }
}

/// A progress bar that appears once its work has run for a second.
#[derive(Debug)]
pub struct Bar {
    pb: ProgressBar,
    what: String,
    enabled: bool,
    shown: bool,
    start: Instant,
}

impl Bar {
    fn reveal(&mut self) {
        if self.enabled && !self.shown && self.start.elapsed() >= SHOW_AFTER {
            self.pb.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
    }

    /// Sets the position.
    pub fn set(&mut self, done: u64) {
        self.reveal();
        self.pb.set_position(done);
    }

    /// Advances by `n` steps.
    pub fn inc(&mut self, n: u64) {
        self.reveal();
        self.pb.inc(n);
    }

    /// Sets the total.
    pub fn set_total(&mut self, total: u64) {
        self.pb.set_length(total);
    }

    /// Shows the epoch beside the task's name.
    pub fn epoch(&mut self, epoch: usize, epochs: usize) {
        self.pb
            .set_message(format!("{}, epoch {epoch}/{epochs}", self.what));
    }

    /// Removes the bar.
    pub fn finish(self) {
        self.pb.finish_and_clear();
    }
}

impl Drop for Bar {
    fn drop(&mut self) {
        if !self.pb.is_finished() {
            self.pb.finish_and_clear();
        }
    }
}

/// A training observer: moves a bar over all epochs of a run, which may be trained in
/// several calls, and stops the run after an epoch when SIGINT or SIGTERM asked it to
/// ([`crate::interrupt::requested`]).
#[derive(Debug)]
pub struct TrainProgress<'a> {
    bar: &'a mut Bar,
    /// Presentations done before the current call.
    offset: u64,
}

impl<'a> TrainProgress<'a> {
    /// Drives `bar`, whose position already counts `offset` presentations.
    pub fn new(bar: &'a mut Bar, offset: u64) -> Self {
        TrainProgress { bar, offset }
    }
}

impl Observer for TrainProgress<'_> {
    fn on_progress(&mut self, done: u64, _total: u64) {
        self.bar.set(self.offset + done);
    }

    fn on_epoch(&mut self, report: &EpochReport) -> ControlFlow<()> {
        self.bar.epoch(report.epoch, report.epochs);
        if crate::interrupt::requested().is_some() {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}
