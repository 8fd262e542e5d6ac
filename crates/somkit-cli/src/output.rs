//! Writing results: atomic files, JSON, and the output folder ([`OutDir`]: one run, one
//! outcome).
//!
//! Every file is first written to a temporary file in its own folder and then renamed
//! into place, so a reader (or a crash) never sees a half-written file. A SIGINT or SIGTERM
//! that arrives during a write waits for it to finish ([`crate::interrupt::writing`]), so an
//! interrupted run leaves neither a truncated file nor a temporary one.

mod stage;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use anyhow::{bail, Context, Result};
use serde::Serialize;

use stage::Stage;

/// Writes `bytes` to `path` atomically: a temporary sibling, synced, then renamed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let _writing = crate::interrupt::writing();
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut builder = tempfile::Builder::new();
    builder.prefix(".somkit-").suffix(".tmp");
    // A result file is an ordinary file: read and write for all, less the umask (a
    // temporary file alone would be private to its owner).
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
    let mut tmp = builder
        .tempfile_in(dir)
        .with_context(|| format!("cannot create a temporary file in {}", dir.display()))?;
    tmp.write_all(bytes)
        .and_then(|_| tmp.as_file().sync_all())
        .with_context(|| format!("cannot write {}", path.display()))?;
    // The persist error's message repeats its cause: keep only the cause.
    tmp.persist(path)
        .map_err(|e| e.error)
        .with_context(|| format!("cannot move the finished file to {}", path.display()))?;
    Ok(())
}

/// Pretty JSON text of a value, with a final newline.
pub fn json_text<T: Serialize + ?Sized>(value: &T) -> String {
    let mut s = serde_json::to_string_pretty(value).expect("results always serialise");
    s.push('\n');
    s
}

/// Prints a value as one JSON object on standard output.
pub fn print_json<T: Serialize + ?Sized>(value: &T) {
    print!("{}", json_text(value));
}

/// A CSV cell, quoted when needed.
pub fn csv_cell(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A folder results are written to, with one outcome per run.
///
/// A command describes its folder with [`OutDir::new`] (no side effect, so a plan may hold
/// it), takes hold of it with [`OutDir::begin`] before any work starts, and publishes its
/// results with [`OutDir::commit`] when it succeeds. Between the two, every file goes into
/// a staging folder inside the output folder, so a run that fails (or is stopped) leaves
/// the folder exactly as it was, a second run into a folder in use is refused at once, and
/// the stale files of the command's earlier run are removed at the commit; see [`stage`]
/// for the lock, the journal and the manifest. Clones and [`OutDir::sub`] folders share
/// the run.
#[derive(Debug, Clone)]
pub struct OutDir {
    /// The output folder of the run (the top of [`OutDir::sub`] folders).
    top: PathBuf,
    /// This folder, relative to `top`.
    rel: PathBuf,
    svg: bool,
    run: Arc<Mutex<Option<Stage>>>,
}

impl OutDir {
    /// A folder at `root`; `svg` asks for an SVG copy of every picture.
    pub fn new(root: impl Into<PathBuf>, svg: bool) -> Self {
        OutDir {
            top: root.into(),
            rel: PathBuf::new(),
            svg,
            run: Arc::new(Mutex::new(None)),
        }
    }

    /// The folder's final path.
    pub fn root(&self) -> PathBuf {
        if self.rel.as_os_str().is_empty() {
            self.top.clone()
        } else {
            self.top.join(&self.rel)
        }
    }

    /// A sub-folder with the same settings, in the same run.
    pub fn sub(&self, name: &str) -> OutDir {
        OutDir {
            top: self.top.clone(),
            rel: self.rel.join(name),
            svg: self.svg,
            run: Arc::clone(&self.run),
        }
    }

    /// The final path of a file in the folder (where it is once the run commits).
    pub fn path(&self, name: &str) -> PathBuf {
        self.root().join(name)
    }

    fn stage(&self) -> MutexGuard<'_, Option<Stage>> {
        self.run.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// Takes hold of the output folder for a run of `command`: creates it when missing,
    /// locks it, and checks it can be written, before any work starts. Doing it again in
    /// the same run does nothing.
    pub fn begin(&self, command: &str) -> Result<()> {
        let mut run = self.stage();
        if run.is_none() {
            *run = Some(Stage::begin(&self.top, command)?);
        }
        Ok(())
    }

    /// Publishes the run's files: moves them into the folder, removes the stale files of
    /// the command's earlier run, writes the manifest and lets the folder go.
    pub fn commit(&self) -> Result<()> {
        match self.stage().take() {
            Some(stage) => stage.commit().map(drop),
            None => bail!("no results to write into {}", self.top.display()),
        }
    }

    /// Where the file `name` of this run is written until the commit (to read it back).
    pub fn staged(&self, name: &str) -> Result<PathBuf> {
        match self.stage().as_ref() {
            Some(stage) => stage.staged(&self.rel.join(name)),
            None => bail!(
                "cannot write {}: the run did not take hold of its output folder",
                self.path(name).display()
            ),
        }
    }

    /// Writes a file of the run atomically and returns its final path.
    pub fn write(&self, name: &str, bytes: &[u8]) -> Result<PathBuf> {
        write_atomic(&self.staged(name)?, bytes)?;
        Ok(self.path(name))
    }

    /// Writes a value as pretty JSON.
    pub fn write_json<T: Serialize + ?Sized>(&self, name: &str, value: &T) -> Result<PathBuf> {
        self.write(name, json_text(value).as_bytes())
    }

    /// Writes a file into the output folder itself, at once, outside the run's outcome: a
    /// checkpoint, which must outlast a run that fails or is stopped.
    pub fn write_now(&self, name: &str, bytes: &[u8]) -> Result<PathBuf> {
        let root = self.root();
        std::fs::create_dir_all(&root)
            .with_context(|| format!("cannot create the output folder {}", root.display()))?;
        let path = self.path(name);
        write_atomic(&path, bytes)?;
        Ok(path)
    }

    /// Draws a picture as `stem.png` (and `stem.svg` when asked for) with `draw`, which
    /// writes the file it is given (the picture library writes atomically). Returns the
    /// PNG's file name.
    pub fn picture(
        &self,
        stem: &str,
        mut draw: impl FnMut(&Path) -> somkit_viz::Result<()>,
    ) -> Result<String> {
        // The picture library writes atomically too; hold off an interrupt meanwhile.
        let _writing = crate::interrupt::writing();
        let png = format!("{stem}.png");
        draw(&self.staged(&png)?).with_context(|| format!("cannot draw {png}"))?;
        if self.svg {
            let svg = format!("{stem}.svg");
            draw(&self.staged(&svg)?).with_context(|| format!("cannot draw {svg}"))?;
        }
        Ok(png)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_and_leaves_no_temporary_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        write_atomic(&path, b"one").unwrap();
        write_atomic(&path, b"two").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"two");
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1);
    }

    #[cfg(unix)]
    #[test]
    fn atomic_files_get_ordinary_permissions() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        write_atomic(&path, b"one").unwrap();
        let plain = dir.path().join("plain.txt");
        std::fs::write(&plain, b"two").unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&path), mode(&plain), "as a file created the usual way");
    }

    #[test]
    fn d20l_a_failed_rename_names_its_cause_once() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("taken")).unwrap();
        let e = write_atomic(&dir.path().join("taken"), b"x").unwrap_err();
        let text = format!("{e:#}");
        assert!(
            text.starts_with("cannot move the finished file to"),
            "{text}"
        );
        assert_eq!(text.matches("os error").count(), 1, "{text}");
    }

    #[test]
    fn out_dir_files_appear_at_the_commit() {
        let dir = tempfile::tempdir().unwrap();
        let out = OutDir::new(dir.path().join("x/y"), false);
        assert!(!out.root().exists());
        assert!(out.write_json("v.json", &[1, 2]).is_err(), "not begun");
        out.begin("test").unwrap();
        let sub = out.sub("s");
        out.write_json("v.json", &[1, 2]).unwrap();
        sub.write("w.txt", b"w").unwrap();
        assert!(!out.path("v.json").exists());
        assert!(sub.staged("w.txt").unwrap().is_file());
        out.commit().unwrap();
        assert!(out.path("v.json").is_file());
        assert!(sub.path("w.txt").is_file());
    }

    #[test]
    fn an_out_dir_dropped_before_its_commit_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let out = OutDir::new(dir.path().join("x"), false);
        out.begin("test").unwrap();
        out.write("a.txt", b"a").unwrap();
        drop(out);
        assert!(!dir.path().join("x").exists());
    }
}
