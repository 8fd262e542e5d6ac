//! One run, one outcome: the output folder's lock, its staging folder and its manifest.
//!
//! A run that writes results first [`Stage::begin`]s: it creates the output folder when
//! missing, takes an exclusive lock on it (`flock` on the folder itself, released by the
//! system when the process ends, however it ends), and creates a fresh staging folder
//! `.somkit-stage-XXXXXX` inside it, which also proves the folder writable before any work
//! starts. Every result file goes into the staging folder. Only a run that succeeds
//! [`Stage::commit`]s: it writes a journal into the staging folder (the files to move, the
//! stale files to remove, the new manifest), moves every staged file into place, removes
//! the stale files and writes the manifest `.somkit.json`. A run that fails drops its stage:
//! the staging folder goes, and so does the output folder when this run created it and it is
//! empty, so the folder holds exactly what it held before.
//!
//! The manifest lists, per command, the files its last run wrote. A file listed for the
//! same command that the new run did not write is stale (the SVGs of an earlier run with
//! `--svg`, the pictures of a larger map) and is removed; files of other commands (`map`'s
//! `bmus.csv` beside `train`'s model) and files no somkit run wrote are left alone.
//!
//! A second run into a folder whose lock is held fails at once, before any work. A run
//! killed (SIGKILL) while it commits leaves its journal; the next run into the folder
//! finishes that commit before it starts, and removes the staging folders of runs killed
//! before they committed.

use std::collections::{BTreeMap, BTreeSet};
use std::fs::File;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};

/// The manifest's file name, in the output folder.
pub const MANIFEST: &str = ".somkit.json";
/// The journal's file name, in a staging folder that is being committed.
const JOURNAL: &str = ".journal.json";
/// The prefix of staging folders.
const STAGE_PREFIX: &str = ".somkit-stage-";

/// The manifest: per command, the files (relative to the output folder) its last run wrote.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct Manifest {
    /// Layout version: 1.
    format: u32,
    /// Command name → the files of its last run, sorted.
    runs: BTreeMap<String, Vec<String>>,
}

/// What a commit does, written before it starts so that a killed commit can be finished.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Journal {
    /// Files to move from the staging folder into the output folder.
    moves: Vec<String>,
    /// Files of the command's earlier run that this run did not write.
    stale: Vec<String>,
    /// The manifest after the commit.
    manifest: Manifest,
}

/// A run's hold on its output folder: the lock and the staging folder.
#[derive(Debug)]
pub struct Stage {
    root: PathBuf,
    command: String,
    staging: Option<tempfile::TempDir>,
    /// The lock: the folder itself, opened and locked (none where locking is unsupported).
    _lock: Option<File>,
    /// The folders this run created, outermost first.
    created: Vec<PathBuf>,
}

impl Stage {
    /// Takes hold of the output folder `root` for a run of `command` (see the module's
    /// documentation). Fails, before any work, when the folder cannot be created or written,
    /// or another run holds it.
    pub fn begin(root: &Path, command: &str) -> Result<Stage> {
        let created = create_folders(root)?;
        let mut stage = Stage {
            root: root.to_path_buf(),
            command: command.to_string(),
            staging: None,
            _lock: None,
            created,
        };
        stage._lock = lock(root)?;
        recover(root)?;
        let staging = tempfile::Builder::new()
            .prefix(STAGE_PREFIX)
            .tempdir_in(root)
            .with_context(|| {
                format!(
                    "cannot write into the output folder {}; give --out a folder you can write to",
                    root.display()
                )
            })?;
        for dir in &stage.created {
            crate::interrupt::discard_on_exit(dir, true);
        }
        crate::interrupt::discard_on_exit(staging.path(), false);
        stage.staging = Some(staging);
        Ok(stage)
    }

    /// Where a file of the run (relative to the output folder) is written until the commit;
    /// its folder is created.
    pub fn staged(&self, rel: &Path) -> Result<PathBuf> {
        let path = self.staging_dir().join(rel);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).with_context(|| {
                format!("cannot create a folder in {}", self.staging_dir().display())
            })?;
        }
        Ok(path)
    }

    /// Withdraws the folders registered to go when a signal ends the process at once: the
    /// stage ends by itself now.
    fn release(&self, staging: &Path) {
        let mut dirs = self.created.clone();
        dirs.push(staging.to_path_buf());
        crate::interrupt::keep_on_exit(&dirs);
    }

    fn staging_dir(&self) -> &Path {
        self.staging
            .as_ref()
            .expect("a stage holds its staging folder until it ends")
            .path()
    }

    /// Moves the run's files into place, removes the stale files of the command's earlier
    /// run and writes the manifest. Returns the files moved.
    pub fn commit(mut self) -> Result<Vec<String>> {
        let _writing = crate::interrupt::writing();
        let staging = self.staging.take().expect("a stage commits once");
        self.release(staging.path());
        let moves = staged_files(staging.path())?;
        let mut manifest = read_manifest(&self.root);
        let earlier = manifest.runs.remove(&self.command).unwrap_or_default();
        let new: BTreeSet<&String> = moves.iter().collect();
        let stale = earlier.into_iter().filter(|f| !new.contains(f)).collect();
        for files in manifest.runs.values_mut() {
            files.retain(|f| !new.contains(f));
        }
        manifest.runs.retain(|_, files| !files.is_empty());
        manifest.runs.insert(self.command.clone(), moves.clone());
        manifest.format = 1;
        check_destinations(&self.root, &moves)?;
        let journal = Journal {
            moves: moves.clone(),
            stale,
            manifest,
        };
        super::write_atomic(
            &staging.path().join(JOURNAL),
            super::json_text(&journal).as_bytes(),
        )?;
        // From here on the commit is recorded: a failure keeps the staging folder, and the
        // next run into the folder finishes the commit.
        let staging = staging.keep();
        apply(&self.root, &staging, &journal).with_context(|| {
            format!(
                "cannot finish writing the results into {} (the next somkit run into it finishes the move)",
                self.root.display()
            )
        })?;
        self.created.clear();
        Ok(moves)
    }
}

impl Drop for Stage {
    /// A stage dropped without its commit: the staging folder goes, and the folders this
    /// run created when they are empty.
    fn drop(&mut self) {
        if let Some(staging) = self.staging.take() {
            let _writing = crate::interrupt::writing();
            self.release(staging.path());
            drop(staging);
            for dir in self.created.iter().rev() {
                let _ = std::fs::remove_dir(dir);
            }
        }
    }
}

/// Creates `root` and its missing parents; returns those it created, outermost first.
fn create_folders(root: &Path) -> Result<Vec<PathBuf>> {
    let mut missing = Vec::new();
    let mut at = Some(root);
    while let Some(p) = at.filter(|p| !p.as_os_str().is_empty()) {
        match std::fs::metadata(p) {
            Ok(m) if m.is_dir() => break,
            Ok(_) => bail!(
                "cannot use {} as the output folder: it is a file, not a folder; give --out a folder",
                p.display()
            ),
            Err(_) => missing.push(p.to_path_buf()),
        }
        at = p.parent();
    }
    missing.reverse();
    for (i, p) in missing.iter().enumerate() {
        if let Err(e) = std::fs::create_dir(p) {
            if e.kind() != std::io::ErrorKind::AlreadyExists {
                for q in missing[..i].iter().rev() {
                    let _ = std::fs::remove_dir(q);
                }
                return Err(e).with_context(|| {
                    format!(
                        "cannot create the output folder {}; give --out a folder you can write to",
                        root.display()
                    )
                });
            }
        }
    }
    Ok(missing)
}

/// Locks the folder for this process; fails when another process holds it.
#[cfg(unix)]
fn lock(root: &Path) -> Result<Option<File>> {
    let Ok(dir) = File::open(root) else {
        return Ok(None);
    };
    match dir.try_lock() {
        Ok(()) => Ok(Some(dir)),
        Err(std::fs::TryLockError::WouldBlock) => bail!(
            "another somkit run is writing into {}; wait for it to finish, or give another --out",
            root.display()
        ),
        // A file system without locks: go on unlocked.
        Err(std::fs::TryLockError::Error(_)) => Ok(None),
    }
}

/// Locks the folder for this process (not supported on this platform: no lock).
#[cfg(not(unix))]
fn lock(_root: &Path) -> Result<Option<File>> {
    Ok(None)
}

/// Finishes the commits of killed runs and removes the staging folders of runs that died
/// before they committed. The caller holds the lock, so every staging folder is a dead run's.
fn recover(root: &Path) -> Result<()> {
    let Ok(entries) = std::fs::read_dir(root) else {
        return Ok(());
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        if !name.to_string_lossy().starts_with(STAGE_PREFIX) || !entry.path().is_dir() {
            continue;
        }
        let staging = entry.path();
        let journal = std::fs::read_to_string(staging.join(JOURNAL))
            .ok()
            .and_then(|t| serde_json::from_str::<Journal>(&t).ok());
        match journal {
            Some(j) => apply(root, &staging, &j).with_context(|| {
                format!(
                    "cannot finish the interrupted commit of {} in {}",
                    staging.display(),
                    root.display()
                )
            })?,
            None => {
                let _ = std::fs::remove_dir_all(&staging);
            }
        }
    }
    Ok(())
}

/// Carries out a journal: moves the files still staged, removes the stale ones, writes the
/// manifest and removes the staging folder. Doing it twice does no harm.
fn apply(root: &Path, staging: &Path, j: &Journal) -> Result<()> {
    for rel in &j.moves {
        let from = staging.join(rel);
        if !from.exists() {
            continue;
        }
        let to = root.join(rel);
        if let Some(parent) = to.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("cannot create the folder {}", parent.display()))?;
        }
        std::fs::rename(&from, &to).with_context(|| format!("cannot move {}", to.display()))?;
    }
    for rel in &j.stale {
        let path = root.join(rel);
        if path.is_file() {
            let _ = std::fs::remove_file(&path);
        }
        // Folders the stale files leave empty (the frames of an earlier animation) go too.
        let mut dir = path.parent();
        while let Some(d) = dir.filter(|d| *d != root && d.starts_with(root)) {
            if std::fs::remove_dir(d).is_err() {
                break;
            }
            dir = d.parent();
        }
    }
    super::write_atomic(
        &root.join(MANIFEST),
        super::json_text(&j.manifest).as_bytes(),
    )?;
    let _ = std::fs::remove_dir_all(staging);
    Ok(())
}

/// The manifest of the folder; an empty one when it is missing or unreadable.
fn read_manifest(root: &Path) -> Manifest {
    std::fs::read_to_string(root.join(MANIFEST))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or_default()
}

/// Every file under the staging folder, relative to it, with `/` separators, sorted.
fn staged_files(staging: &Path) -> Result<Vec<String>> {
    let mut files = Vec::new();
    let mut stack = vec![staging.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let entries = std::fs::read_dir(&dir)
            .with_context(|| format!("cannot read the staging folder {}", dir.display()))?;
        for entry in entries {
            let path = entry?.path();
            if path.is_dir() {
                stack.push(path);
            } else if let Ok(rel) = path.strip_prefix(staging) {
                let parts: Vec<_> = rel.iter().map(|c| c.to_string_lossy()).collect();
                files.push(parts.join("/"));
            }
        }
    }
    files.sort();
    Ok(files)
}

/// Fails, before anything moves, when a file cannot take its place: a folder (or another
/// non-file) already stands at its path, or a file stands where its folder must be.
fn check_destinations(root: &Path, moves: &[String]) -> Result<()> {
    for rel in moves {
        let to = root.join(rel);
        if let Ok(m) = std::fs::symlink_metadata(&to) {
            if !m.is_file() {
                bail!(
                    "cannot write {}: something other than a file (a folder?) has that name; move it away or give another --out",
                    to.display()
                );
            }
        }
        let mut dir = to.parent();
        while let Some(d) = dir.filter(|d| *d != root && d.starts_with(root)) {
            if d.exists() && !d.is_dir() {
                bail!(
                    "cannot write {}: {} is a file, not a folder; move it away or give another --out",
                    to.display(),
                    d.display()
                );
            }
            dir = d.parent();
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .collect();
        v.sort();
        v
    }

    fn write(stage: &Stage, rel: &str, text: &str) {
        std::fs::write(stage.staged(Path::new(rel)).unwrap(), text).unwrap();
    }

    #[test]
    fn a_dropped_stage_leaves_the_folder_as_it_was() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join("a/b/out");
        let stage = Stage::begin(&root, "train").unwrap();
        write(&stage, "model.som", "x");
        drop(stage);
        assert_eq!(
            names(dir.path()),
            Vec::<String>::new(),
            "a, a/b, a/b/out go"
        );
    }

    #[test]
    fn a_commit_moves_files_removes_stale_ones_and_keeps_other_commands_files() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join("out");
        let first = Stage::begin(&root, "train").unwrap();
        write(&first, "model.som", "1");
        write(&first, "u_matrix.svg", "1");
        write(&first, "frames/f0.png", "1");
        first.commit().unwrap();
        let other = Stage::begin(&root, "map").unwrap();
        write(&other, "bmus.csv", "m");
        other.commit().unwrap();
        std::fs::write(root.join("notes.txt"), "mine").unwrap();
        let second = Stage::begin(&root, "train").unwrap();
        write(&second, "model.som", "2");
        second.commit().unwrap();
        assert_eq!(
            names(&root),
            [MANIFEST, "bmus.csv", "model.som", "notes.txt"]
        );
        assert_eq!(
            std::fs::read_to_string(root.join("model.som")).unwrap(),
            "2"
        );
        let m = read_manifest(&root);
        assert_eq!(m.runs["train"], ["model.som"]);
        assert_eq!(m.runs["map"], ["bmus.csv"]);
    }

    #[test]
    fn a_second_run_into_a_held_folder_fails_at_once() {
        let dir = tempfile::tempdir().unwrap();
        let held = Stage::begin(dir.path(), "train").unwrap();
        let e = Stage::begin(dir.path(), "train").unwrap_err().to_string();
        assert!(e.contains("another somkit run is writing into"), "{e}");
        drop(held);
        Stage::begin(dir.path(), "train").unwrap();
    }

    #[test]
    fn a_killed_commit_is_finished_by_the_next_run() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path();
        let staging = root.join(format!("{STAGE_PREFIX}dead"));
        std::fs::create_dir_all(staging.join("sub")).unwrap();
        std::fs::write(staging.join("sub/b.txt"), "b").unwrap();
        std::fs::write(root.join("a.txt"), "a moved before the kill").unwrap();
        std::fs::write(root.join("old.txt"), "stale").unwrap();
        let journal = Journal {
            moves: vec!["a.txt".into(), "sub/b.txt".into()],
            stale: vec!["old.txt".into()],
            manifest: Manifest {
                format: 1,
                runs: BTreeMap::from([("x".into(), vec!["a.txt".into(), "sub/b.txt".into()])]),
            },
        };
        std::fs::write(staging.join(JOURNAL), super::super::json_text(&journal)).unwrap();
        std::fs::create_dir(root.join(format!("{STAGE_PREFIX}uncommitted"))).unwrap();
        drop(Stage::begin(root, "y").unwrap());
        assert_eq!(names(root), [MANIFEST, "a.txt", "sub"]);
        assert_eq!(
            std::fs::read_to_string(root.join("sub/b.txt")).unwrap(),
            "b"
        );
        assert_eq!(read_manifest(root), journal.manifest);
    }

    #[test]
    fn a_folder_in_a_files_place_stops_the_commit_before_anything_moves() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("metrics.json")).unwrap();
        let stage = Stage::begin(dir.path(), "train").unwrap();
        write(&stage, "model.som", "x");
        write(&stage, "metrics.json", "{}");
        let e = stage.commit().unwrap_err().to_string();
        assert!(
            e.contains("metrics.json: something other than a file"),
            "{e}"
        );
        assert_eq!(names(dir.path()), ["metrics.json"]);
    }

    #[test]
    fn a_file_as_the_output_folder_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("f"), "").unwrap();
        let e = Stage::begin(&dir.path().join("f/out"), "train")
            .unwrap_err()
            .to_string();
        assert!(e.contains("it is a file, not a folder"), "{e}");
    }
}
