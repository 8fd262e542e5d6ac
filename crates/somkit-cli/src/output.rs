//! Writing results: atomic files, JSON, and the output folder.
//!
//! Every file is first written to a temporary file in its own folder and then renamed
//! into place, so a reader (or a crash) never sees a half-written file. A SIGINT or SIGTERM
//! that arrives during a write waits for it to finish ([`crate::interrupt::writing`]), so an
//! interrupted run leaves neither a truncated file nor a temporary one.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde::Serialize;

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
    tmp.persist(path)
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

/// A folder results are written to; created when the first file is written, so a run that
/// fails early leaves nothing behind.
#[derive(Debug, Clone)]
pub struct OutDir {
    root: PathBuf,
    svg: bool,
}

impl OutDir {
    /// A folder at `root`; `svg` asks for an SVG copy of every picture.
    pub fn new(root: impl Into<PathBuf>, svg: bool) -> Self {
        OutDir {
            root: root.into(),
            svg,
        }
    }

    pub fn root(&self) -> &Path {
        &self.root
    }

    /// A sub-folder with the same settings.
    pub fn sub(&self, name: &str) -> OutDir {
        OutDir {
            root: self.root.join(name),
            svg: self.svg,
        }
    }

    /// The path of a file in the folder.
    pub fn path(&self, name: &str) -> PathBuf {
        self.root.join(name)
    }

    /// Creates the folder (and its parents).
    pub fn ensure(&self) -> Result<()> {
        std::fs::create_dir_all(&self.root)
            .with_context(|| format!("cannot create the output folder {}", self.root.display()))
    }

    /// Writes a file atomically and returns its path.
    pub fn write(&self, name: &str, bytes: &[u8]) -> Result<PathBuf> {
        self.ensure()?;
        let path = self.path(name);
        write_atomic(&path, bytes)?;
        Ok(path)
    }

    /// Writes a value as pretty JSON.
    pub fn write_json<T: Serialize + ?Sized>(&self, name: &str, value: &T) -> Result<PathBuf> {
        self.write(name, json_text(value).as_bytes())
    }

    /// Draws a picture as `stem.png` (and `stem.svg` when asked for) with `draw`, which
    /// writes the file it is given (the picture library writes atomically). Returns the
    /// PNG's file name.
    pub fn picture(
        &self,
        stem: &str,
        mut draw: impl FnMut(&Path) -> somkit_viz::Result<()>,
    ) -> Result<String> {
        self.ensure()?;
        // The picture library writes atomically too; hold off an interrupt meanwhile.
        let _writing = crate::interrupt::writing();
        let png = format!("{stem}.png");
        draw(&self.path(&png)).with_context(|| format!("cannot draw {png}"))?;
        if self.svg {
            let svg = format!("{stem}.svg");
            draw(&self.path(&svg)).with_context(|| format!("cannot draw {svg}"))?;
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
    fn out_dir_is_created_lazily() {
        let dir = tempfile::tempdir().unwrap();
        let out = OutDir::new(dir.path().join("x/y"), false);
        assert!(!out.root().exists());
        out.write_json("v.json", &[1, 2]).unwrap();
        assert!(out.path("v.json").is_file());
    }
}
