//! SIGINT and SIGTERM: stop cleanly, never in the middle of writing a file.
//!
//! [`install`] starts a thread that waits for the two signals. What a signal does depends
//! on what the program is doing when it arrives:
//!
//! * inside a [`Cooperation`] (a training loop that calls [`requested`] after every epoch),
//!   the first signal only raises a flag: the loop stops at the end of the epoch, may save
//!   a checkpoint, and the command returns [`Interrupted`], which `main` reports as one
//!   error line with exit code 128 + the signal's number (130 for SIGINT, 143 for SIGTERM);
//! * anywhere else, or at a second signal, the process exits at once with the same code,
//!   but never while a file is being written: the exit waits until every
//!   [`WriteGuard`] is dropped and hands out no new one. Every output goes through a
//!   temporary file that is renamed when complete ([`crate::output::write_atomic`]), so each
//!   file is either complete under its final name or absent, and no temporary file is left.
//!
//! Once the run has printed how it ended ([`ended`]), a signal exits with that run's code
//! and prints nothing: under mpirun the other ranks' exit brings a SIGTERM that would
//! otherwise add a second error line.
//!
//! An exit at once also removes the folders registered with [`discard_on_exit`]: the
//! staging folder of a run that has not committed its results
//! ([`crate::output::OutDir::begin`]), so the output folder is left as it was.
//!
//! Without [`install`] (the library used from a test, say) signals keep their default
//! action and [`requested`] is always `None`.

use std::cell::Cell;
use std::fmt;
use std::io::IsTerminal;
use std::marker::PhantomData;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicI32, AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex, MutexGuard, Once, PoisonError};

use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::iterator::Signals;

/// The first signal received (0: none).
static REQUESTED: AtomicI32 = AtomicI32::new(0);
/// Open [`Cooperation`]s: code that checks [`requested`] and stops by itself.
static COOPERATING: AtomicUsize = AtomicUsize::new(0);
/// Files being written, and whether the process is about to exit.
static WRITES: Mutex<Writes> = Mutex::new(Writes {
    active: 0,
    exiting: false,
});
/// Folders to remove when a signal ends the process at once: (folder, only when empty).
static DISCARD: Mutex<Vec<(PathBuf, bool)>> = Mutex::new(Vec::new());
/// The exit code of a run that has already reported how it ended (-1: not yet).
static ENDED: AtomicI32 = AtomicI32::new(-1);
/// Signalled whenever a write finishes.
static WRITE_DONE: Condvar = Condvar::new();

thread_local! {
    /// Nesting depth of this thread's write guards (only the outermost one counts).
    static DEPTH: Cell<usize> = const { Cell::new(0) };
}

struct Writes {
    active: usize,
    exiting: bool,
}

fn writes() -> MutexGuard<'static, Writes> {
    WRITES.lock().unwrap_or_else(PoisonError::into_inner)
}

/// A signal that stops a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Signal(i32);

impl Signal {
    /// SIGINT (Ctrl-C).
    pub const INT: Signal = Signal(SIGINT);
    /// SIGTERM.
    pub const TERM: Signal = Signal(SIGTERM);

    /// The signal's number.
    pub fn number(self) -> i32 {
        self.0
    }

    /// The process exit code that reports it: 128 + its number.
    pub fn exit_code(self) -> u8 {
        (128 + self.0).clamp(0, 255) as u8
    }
}

impl fmt::Display for Signal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            SIGINT => f.write_str("SIGINT"),
            SIGTERM => f.write_str("SIGTERM"),
            n => write!(f, "signal {n}"),
        }
    }
}

/// The error a command returns when a signal stopped it; `main` exits with
/// [`Signal::exit_code`].
#[derive(Debug, Clone, PartialEq)]
pub struct Interrupted {
    /// The signal.
    pub signal: Signal,
    /// What was done and what remains, for example `after epoch 3 of 10; ...`.
    pub detail: String,
}

impl fmt::Display for Interrupted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "interrupted by {}", self.signal)?;
        if !self.detail.is_empty() {
            write!(f, " {}", self.detail)?;
        }
        Ok(())
    }
}

impl std::error::Error for Interrupted {}

/// Starts the signal thread (once; later calls do nothing). Fails only when the signals
/// cannot be watched.
pub fn install() -> std::io::Result<()> {
    static ONCE: Once = Once::new();
    let mut result = Ok(());
    ONCE.call_once(|| {
        result = Signals::new([SIGINT, SIGTERM]).and_then(|mut signals| {
            std::thread::Builder::new()
                .name("somkit-signals".into())
                .spawn(move || {
                    for number in signals.forever() {
                        on_signal(Signal(number));
                    }
                })
                .map(drop)
        });
    });
    result
}

fn on_signal(signal: Signal) {
    let first = REQUESTED
        .compare_exchange(0, signal.0, Ordering::SeqCst, Ordering::SeqCst)
        .is_ok();
    if first && COOPERATING.load(Ordering::SeqCst) > 0 {
        if std::io::stderr().is_terminal() {
            eprintln!(
                "somkit: {signal}: stopping after this epoch (send it again to stop at once)"
            );
        }
        return;
    }
    exit_now(signal);
}

/// Waits for the files being written, then exits with the signal's code.
fn exit_now(signal: Signal) -> ! {
    let mut w = writes();
    w.exiting = true;
    while w.active > 0 {
        w = WRITE_DONE.wait(w).unwrap_or_else(PoisonError::into_inner);
    }
    let discard = std::mem::take(&mut *DISCARD.lock().unwrap_or_else(PoisonError::into_inner));
    for (dir, only_empty) in discard.iter().rev() {
        let _ = if *only_empty {
            std::fs::remove_dir(dir)
        } else {
            std::fs::remove_dir_all(dir)
        };
    }
    let ended = ENDED.load(Ordering::SeqCst);
    if ended >= 0 {
        // The run's own message has said how it ended: a signal now changes nothing.
        std::process::exit(ended);
    }
    eprintln!(
        "somkit: error: interrupted by {signal}: stopped at once; every file written so far is complete"
    );
    std::process::exit(i32::from(signal.exit_code()));
}

/// Says that the run has ended and reported its outcome, to exit with `code`: a signal
/// from now on ends the process with that code and prints nothing more. Under mpirun this
/// matters: when one rank exits with an error, mpirun sends SIGTERM to the others, which
/// have already printed their own error line.
pub fn ended(code: u8) {
    ENDED.store(i32::from(code), Ordering::SeqCst);
}

/// Registers `dir` to be removed (with its content, or only when `only_empty` and it is
/// empty) if a signal ends the process at once; later registrations are removed first.
pub fn discard_on_exit(dir: &Path, only_empty: bool) {
    DISCARD
        .lock()
        .unwrap_or_else(PoisonError::into_inner)
        .push((dir.to_path_buf(), only_empty));
}

/// Withdraws the registrations of `dirs` ([`discard_on_exit`]).
pub fn keep_on_exit(dirs: &[PathBuf]) {
    DISCARD
        .lock()
        .unwrap_or_else(PoisonError::into_inner)
        .retain(|(d, _)| !dirs.contains(d));
}

/// The signal received, if one asked the run to stop.
pub fn requested() -> Option<Signal> {
    match REQUESTED.load(Ordering::SeqCst) {
        0 => None,
        n => Some(Signal(n)),
    }
}

/// While alive, a first signal only raises the flag that [`requested`] reads, and the code
/// that holds it promises to check the flag soon and stop.
#[derive(Debug)]
pub struct Cooperation(());

/// Opens a [`Cooperation`].
pub fn cooperate() -> Cooperation {
    COOPERATING.fetch_add(1, Ordering::SeqCst);
    Cooperation(())
}

impl Drop for Cooperation {
    fn drop(&mut self) {
        COOPERATING.fetch_sub(1, Ordering::SeqCst);
    }
}

/// While alive, a signal does not end the process: it waits until the guard is dropped.
/// Guards nest within a thread; they are not `Send`.
#[derive(Debug)]
pub struct WriteGuard {
    _not_send: PhantomData<*const ()>,
}

/// Holds off an exit until the file (or group of files) being written is complete. Blocks
/// for good if the process is already exiting.
pub fn writing() -> WriteGuard {
    DEPTH.with(|depth| {
        if depth.get() == 0 {
            let mut w = writes();
            while w.exiting {
                w = WRITE_DONE.wait(w).unwrap_or_else(PoisonError::into_inner);
            }
            w.active += 1;
        }
        depth.set(depth.get() + 1);
    });
    WriteGuard {
        _not_send: PhantomData,
    }
}

impl Drop for WriteGuard {
    fn drop(&mut self) {
        DEPTH.with(|depth| {
            depth.set(depth.get() - 1);
            if depth.get() == 0 {
                writes().active -= 1;
                WRITE_DONE.notify_all();
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signals_name_themselves_and_their_exit_codes() {
        assert_eq!(Signal::INT.to_string(), "SIGINT");
        assert_eq!(Signal::TERM.exit_code(), 143);
        assert_eq!(Signal::INT.exit_code(), 130);
        let e = Interrupted {
            signal: Signal::TERM,
            detail: "after epoch 2 of 9".into(),
        };
        assert_eq!(e.to_string(), "interrupted by SIGTERM after epoch 2 of 9");
    }

    #[test]
    fn write_guards_nest_and_release() {
        let depth = || DEPTH.with(Cell::get);
        {
            let _a = writing();
            let _b = writing();
            assert_eq!(depth(), 2);
        }
        assert_eq!(depth(), 0);
        let other = std::thread::spawn(move || {
            let _g = writing();
            DEPTH.with(Cell::get)
        });
        assert_eq!(other.join().unwrap(), 1);
        assert_eq!(depth(), 0);
    }
}
