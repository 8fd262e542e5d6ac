//! Checkpoints of `somkit train`: the map after an epoch and the state needed to go on.
//!
//! A checkpoint is two files in the output folder:
//!
//! * `checkpoint.som`, the map in the model format (checksummed, bit-exact weights);
//! * `checkpoint.json`, the epochs done, the run's settings and their fingerprint, the
//!   CRC-32 of `checkpoint.som`, the quality records and the training seconds so far.
//!
//! Each file is written atomically, and the pair under one [`crate::interrupt::writing`]
//! guard, so SIGINT or SIGTERM never separates them. Even SIGKILL cannot leave a pair that
//! does not match: the new map is first written complete as `checkpoint.som.next`, then the
//! state that names its CRC-32, and only then is the map renamed to `checkpoint.som`.
//! Killed before the state is renamed, the old pair stands; killed after, resuming finds
//! the map the state names in `checkpoint.som.next`.
//!
//! Every random choice of training is seeded by (seed, epoch), so training the remaining
//! epochs from the checkpoint's map gives a model file byte for byte equal to the one an
//! uninterrupted run writes. A checkpoint made with other settings (or other data, or
//! another version of somkit) is refused, naming what differs. Resuming also removes the
//! temporary files a killed run (SIGKILL) may have left in the folder.

use std::path::Path;

use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use somkit::Som;

use crate::output::OutDir;
use crate::training::{EpochRecord, EpochState, Start};

/// File name of the checkpoint's map.
pub const CHECKPOINT_MODEL: &str = "checkpoint.som";
/// The checkpoint's next map, before its state is written.
pub const CHECKPOINT_NEXT: &str = "checkpoint.som.next";
/// File name of the checkpoint's state.
pub const CHECKPOINT_STATE: &str = "checkpoint.json";
/// Version of the state file's layout.
pub const STATE_FORMAT: u32 = 1;

/// The content of `checkpoint.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CheckpointState {
    /// Layout version ([`STATE_FORMAT`]).
    pub format: u32,
    /// Epochs completed.
    pub epoch: usize,
    /// Epochs of the whole run.
    pub epochs: usize,
    /// FNV-1a 64 hash of the settings' JSON text, in hexadecimal.
    pub config_hash: String,
    /// The settings that shape the result: flags, data fingerprint, somkit version.
    pub settings: Value,
    /// CRC-32 of `checkpoint.som`.
    pub model_crc32: u32,
    /// Training seconds so far.
    pub train_seconds: f64,
    /// Quality records so far.
    pub history: Vec<EpochRecord>,
}

/// FNV-1a, 64 bits: a stable fingerprint of the settings' text.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The fingerprint of a settings object.
pub fn config_hash(settings: &Value) -> String {
    format!("{:016x}", fnv1a64(settings.to_string().as_bytes()))
}

/// A fingerprint of the data: sample count, dimension, CRC-32 of the values' bits and of
/// the labels.
pub fn data_fingerprint(values: &[f32], dim: usize, labels: Option<&[String]>) -> Value {
    let mut crc = crc32fast::Hasher::new();
    for v in values {
        crc.update(&v.to_bits().to_le_bytes());
    }
    let labels_crc = labels.map(|l| {
        let mut h = crc32fast::Hasher::new();
        for s in l {
            h.update(s.as_bytes());
            h.update(&[0]);
        }
        format!("{:08x}", h.finalize())
    });
    serde_json::json!({
        "samples": values.len().checked_div(dim).unwrap_or(0),
        "dim": dim,
        "values_crc32": format!("{:08x}", crc.finalize()),
        "labels_crc32": labels_crc,
    })
}

/// Writes the checkpoint of the run's state into `out`.
pub fn save(out: &OutDir, settings: &Value, state: &EpochState<'_>) -> Result<()> {
    let bytes = state.som.to_bytes();
    let saved = CheckpointState {
        format: STATE_FORMAT,
        epoch: state.epoch,
        epochs: state.epochs,
        config_hash: config_hash(settings),
        settings: settings.clone(),
        model_crc32: crc32fast::hash(&bytes),
        train_seconds: state.train_seconds,
        history: state.history.to_vec(),
    };
    let _both = crate::interrupt::writing();
    // A checkpoint is not part of the run's outcome: it must outlast a run that stops.
    out.write_now(CHECKPOINT_NEXT, &bytes)
        .context("cannot write the checkpoint")?;
    out.write_now(
        CHECKPOINT_STATE,
        crate::output::json_text(&saved).as_bytes(),
    )
    .context("cannot write the checkpoint")?;
    std::fs::rename(out.path(CHECKPOINT_NEXT), out.path(CHECKPOINT_MODEL))
        .context("cannot write the checkpoint")?;
    Ok(())
}

/// Reads the checkpoint in `out` and checks it belongs to a run with `settings`; returns
/// the map and where training goes on.
pub fn resume(out: &OutDir, settings: &Value) -> Result<(Som, Start)> {
    let dir = out.root();
    let state_path = out.path(CHECKPOINT_STATE);
    if !state_path.is_file() {
        bail!(
            "cannot resume: no checkpoint in {} ({CHECKPOINT_STATE} is missing; train with --checkpoint-every N to make one)",
            dir.display()
        );
    }
    let state = read_state(&state_path)?;
    remove_stale_temporaries(&dir);
    if state.config_hash != config_hash(settings) {
        bail!(
            "cannot resume: the checkpoint in {} was made with other settings ({}); give the same settings, or train without --resume to start again",
            dir.display(),
            differences(&state.settings, settings)
        );
    }
    let model_path = out.path(CHECKPOINT_MODEL);
    // A run killed between writing the state and renaming its map left the map as `.next`.
    let next = std::fs::read(out.path(CHECKPOINT_NEXT)).ok();
    let bytes = match next {
        Some(b) if crc32fast::hash(&b) == state.model_crc32 => b,
        _ => std::fs::read(&model_path).with_context(|| {
            format!(
                "cannot resume: cannot read {} beside {CHECKPOINT_STATE}",
                model_path.display()
            )
        })?,
    };
    if crc32fast::hash(&bytes) != state.model_crc32 {
        bail!(
            "cannot resume: {} does not match {} (its CRC-32 differs from the one recorded)",
            model_path.display(),
            state_path.display()
        );
    }
    let som = Som::from_bytes(&bytes)
        .with_context(|| format!("cannot resume: cannot load {}", model_path.display()))?;
    Ok((
        som,
        Start {
            epoch: state.epoch,
            history: state.history,
            train_seconds: state.train_seconds,
        },
    ))
}

/// Removes the temporary files (`.somkit-*.tmp`) a killed run may have left in `dir`
/// (SIGKILL cannot be caught; the files it interrupts never reach their final names).
fn remove_stale_temporaries(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        if name.starts_with(".somkit-") && name.ends_with(".tmp") {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

fn read_state(path: &Path) -> Result<CheckpointState> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot resume: cannot read {}", path.display()))?;
    let state: CheckpointState = serde_json::from_str(&text).with_context(|| {
        format!(
            "cannot resume: {} is not a checkpoint state",
            path.display()
        )
    })?;
    if state.format != STATE_FORMAT {
        bail!(
            "cannot resume: {} has layout version {}, this build reads version {STATE_FORMAT}",
            path.display(),
            state.format
        );
    }
    if state.epoch > state.epochs {
        bail!(
            "cannot resume: {} claims epoch {} of {}",
            path.display(),
            state.epoch,
            state.epochs
        );
    }
    Ok(state)
}

/// The settings that differ, as `name: old → new`, joined by commas.
pub fn differences(old: &Value, new: &Value) -> String {
    let mut out = Vec::new();
    diff_into("", old, new, &mut out);
    if out.is_empty() {
        "the fingerprint differs".to_string()
    } else {
        out.join(", ")
    }
}

fn diff_into(prefix: &str, old: &Value, new: &Value, out: &mut Vec<String>) {
    match (old, new) {
        (Value::Object(a), Value::Object(b)) => {
            let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let name = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                let none = Value::Null;
                diff_into(
                    &name,
                    a.get(k).unwrap_or(&none),
                    b.get(k).unwrap_or(&none),
                    out,
                );
            }
        }
        _ if old != new => out.push(format!("{prefix}: {old} in the checkpoint, {new} now")),
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn fnv_matches_its_reference_values() {
        assert_eq!(fnv1a64(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
    }

    #[test]
    fn differences_name_each_changed_setting() {
        let a = json!({"epochs": 4, "lr": 0.5, "data": {"dim": 3, "crc": "aa"}});
        let b = json!({"epochs": 6, "lr": 0.5, "data": {"dim": 3, "crc": "bb"}});
        assert_eq!(
            differences(&a, &b),
            "data.crc: \"aa\" in the checkpoint, \"bb\" now, epochs: 4 in the checkpoint, 6 now"
        );
        assert_ne!(config_hash(&a), config_hash(&b));
        assert_eq!(config_hash(&a), config_hash(&a.clone()));
    }

    #[test]
    fn the_data_fingerprint_sees_every_bit_and_label() {
        let x = [0.0f32, 1.0, 2.0, 3.0];
        let a = data_fingerprint(&x, 2, None);
        assert_eq!(a["samples"], 2);
        let y = [0.0f32, 1.0, 2.0, f32::from_bits(3.0f32.to_bits() + 1)];
        assert_ne!(a, data_fingerprint(&y, 2, None));
        let l = ["a".to_string(), "b".to_string()];
        let m = ["ab".to_string(), String::new()];
        assert_ne!(
            data_fingerprint(&x, 2, Some(&l)),
            data_fingerprint(&x, 2, Some(&m))
        );
    }
}
