//! Saving and loading maps.
//!
//! The file format (all integers little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `SOMKIT\0M` |
//! | 4 | format version (`1`) |
//! | 4 | header length `h` |
//! | h | header: JSON with the grid, dimension, distance and label classes |
//! | 4·units·dim | codebook, f32 |
//! | 8·units·classes | label votes, u64 (only when the header lists classes) |
//! | 4 | CRC-32 of everything before it |
//!
//! Loading checks the magic, the version, every length and the checksum before it trusts
//! anything, so a truncated, corrupted or foreign file is a clear error. Weights are stored
//! bit for bit: a save → load round trip is exact.
//!
//! ```
//! use somkit::{Grid, Som};
//! let som = Som::new(Grid::hexagonal(2, 2).unwrap(), 1, vec![0.1, 0.2, 0.3, 0.4]).unwrap();
//! let bytes = som.to_bytes();
//! assert_eq!(Som::from_bytes(&bytes).unwrap(), som);
//! let mut corrupted = bytes.clone();
//! corrupted[30] ^= 1;
//! assert!(Som::from_bytes(&corrupted).is_err());
//! ```

use std::fs;
use std::io::Write;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::distance::VectorDistance;
use crate::error::{Result, SomError};
use crate::grid::Grid;
use crate::labels::LabelVotes;
use crate::som::Som;

/// The first eight bytes of every model file.
pub const MAGIC: [u8; 8] = *b"SOMKIT\0M";
/// The format version this build writes and reads.
pub const FORMAT_VERSION: u32 = 1;

#[derive(Serialize, Deserialize)]
struct Header {
    grid: Grid,
    dim: usize,
    distance: VectorDistance,
    classes: Option<Vec<String>>,
}

impl Som {
    /// The map in the model file format.
    pub fn to_bytes(&self) -> Vec<u8> {
        let header = Header {
            grid: *self.grid(),
            dim: self.dim(),
            distance: self.distance(),
            classes: self.labels().map(|l| l.classes().to_vec()),
        };
        let json = serde_json::to_vec(&header).expect("the header always serialises");
        let mut out = Vec::with_capacity(20 + json.len() + self.codebook().len() * 4);
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(json.len() as u32).to_le_bytes());
        out.extend_from_slice(&json);
        for w in self.codebook() {
            out.extend_from_slice(&w.to_le_bytes());
        }
        if let Some(labels) = self.labels() {
            for c in labels.counts() {
                out.extend_from_slice(&c.to_le_bytes());
            }
        }
        let crc = crc32fast::hash(&out);
        out.extend_from_slice(&crc.to_le_bytes());
        out
    }

    /// Reads a map from the model file format.
    pub fn from_bytes(bytes: &[u8]) -> Result<Som> {
        let malformed = |what: String| SomError::MalformedModel(what);
        if bytes.len() < MAGIC.len() || bytes[..MAGIC.len()] != MAGIC {
            return Err(malformed("not a somkit model (wrong magic)".into()));
        }
        if bytes.len() < 20 {
            return Err(malformed(format!(
                "truncated: {} bytes, the fixed header alone needs 20",
                bytes.len()
            )));
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if version != FORMAT_VERSION {
            return Err(SomError::UnsupportedVersion {
                found: version,
                supported: FORMAT_VERSION,
            });
        }
        check_length(bytes)?;
        let (body, tail) = bytes.split_at(bytes.len() - 4);
        let stored = u32::from_le_bytes(tail.try_into().expect("4 bytes"));
        let computed = crc32fast::hash(body);
        if stored != computed {
            return Err(SomError::ChecksumMismatch { stored, computed });
        }
        let header_len = u32::from_le_bytes(body[12..16].try_into().expect("4 bytes")) as usize;
        let rest = &body[16..];
        if header_len > rest.len() {
            return Err(malformed(format!(
                "header length {header_len} exceeds the {} bytes that follow",
                rest.len()
            )));
        }
        let header: Header = serde_json::from_slice(&rest[..header_len])
            .map_err(|e| malformed(format!("bad header: {e}")))?;
        let grid = Grid::new(
            header.grid.rows(),
            header.grid.cols(),
            header.grid.topology(),
            header.grid.is_toroidal(),
        )?;
        let payload = &rest[header_len..];
        let values = (grid.len() as u128) * header.dim as u128;
        let classes = header.classes.as_ref().map_or(0, |c| c.len()) as u128;
        let expected = data_bytes(grid.len() as u128, header.dim, classes);
        if expected != Some(payload.len() as u128) {
            return Err(malformed(format!(
                "a {} x {} map of dimension {} with {} label classes needs {} data bytes, found {}",
                grid.rows(),
                grid.cols(),
                header.dim,
                classes,
                size_text(expected),
                payload.len()
            )));
        }
        let (weights, votes) = payload.split_at(values as usize * 4);
        let codebook: Vec<f32> = weights
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes(b.try_into().expect("4 bytes")))
            .collect();
        let mut som = Som::new(grid, header.dim, codebook)?.with_distance(header.distance);
        if let Some(classes) = header.classes {
            let counts: Vec<u64> = votes
                .chunks_exact(8)
                .map(|b| u64::from_le_bytes(b.try_into().expect("8 bytes")))
                .collect();
            let labels = LabelVotes::from_parts(classes, counts)
                .ok_or_else(|| malformed("label votes without classes".into()))?;
            som.set_labels(labels)?;
        }
        Ok(som)
    }

    /// Writes the map to `path` atomically: to a temporary file in the same folder, then
    /// renamed, so an interrupted save never leaves a truncated model.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<()> {
        write_atomically(path.as_ref(), &self.to_bytes())
    }

    /// Reads a map saved by [`Som::save`].
    pub fn load(path: impl AsRef<Path>) -> Result<Som> {
        let path = path.as_ref();
        let bytes = fs::read(path).map_err(|e| SomError::io(path, e))?;
        Som::from_bytes(&bytes)
    }
}

/// Tells a truncated file from a corrupted one before the checksum is compared: the header
/// length, and the header itself when it can be read, say how long the file must be.
/// Nothing read here is trusted further; the checksum and the checks after it decide.
fn check_length(bytes: &[u8]) -> Result<()> {
    let truncated = |needed: Option<u128>| {
        SomError::MalformedModel(format!(
            "truncated (or its header is corrupted): the file has {} bytes, its header describes {}",
            bytes.len(),
            size_text(needed)
        ))
    };
    let header_len = u32::from_le_bytes(bytes[12..16].try_into().expect("4 bytes")) as u128;
    let after_header = 16 + header_len;
    if after_header + 4 > bytes.len() as u128 {
        return Err(truncated(Some(after_header + 4)));
    }
    let text = &bytes[16..after_header as usize];
    if let Ok(header) = serde_json::from_slice::<Header>(text) {
        let units = header.grid.rows() as u128 * header.grid.cols() as u128;
        let classes = header.classes.as_ref().map_or(0, |c| c.len()) as u128;
        let needed =
            data_bytes(units, header.dim, classes).and_then(|n| n.checked_add(after_header + 4));
        if needed.is_none_or(|n| n > bytes.len() as u128) {
            return Err(truncated(needed));
        }
    }
    Ok(())
}

/// Bytes of codebook and label votes for `units` units of dimension `dim` with `classes`
/// label classes, or `None` when that overflows (a header's numbers are up to 2^64 each).
fn data_bytes(units: u128, dim: usize, classes: u128) -> Option<u128> {
    let weights = units.checked_mul(dim as u128)?.checked_mul(4)?;
    let votes = units.checked_mul(classes)?.checked_mul(8)?;
    weights.checked_add(votes)
}

/// A byte count for a message; `None` stands for one beyond `u128`.
fn size_text(bytes: Option<u128>) -> String {
    bytes.map_or_else(|| "more than 2^128".into(), |n| n.to_string())
}

/// Writes `bytes` to a temporary sibling of `path`, syncs it and renames it into place.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let io = |e: std::io::Error| SomError::io(path, e);
    let name = path
        .file_name()
        .ok_or_else(|| io(std::io::Error::other("not a file path")))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp-{}", std::process::id()));
    let tmp = path.with_file_name(tmp_name);
    let result = (|| {
        let mut f = fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.map_err(io)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::Samples;
    use proptest::prelude::*;

    fn labelled_som() -> Som {
        let mut som = Som::new(Grid::line(3).unwrap(), 1, vec![0.0, 5.0, 10.0])
            .unwrap()
            .with_distance(VectorDistance::Manhattan);
        let x = [0.1f32, 9.0, 9.5];
        som.vote_labels(&Samples::new(&x, 1).unwrap(), &["a", "b", "b"])
            .unwrap();
        som
    }

    #[test]
    fn round_trip_keeps_labels_and_distance() {
        let som = labelled_som();
        let back = Som::from_bytes(&som.to_bytes()).unwrap();
        assert_eq!(back, som);
    }

    #[test]
    fn every_corruption_is_detected() {
        let bytes = labelled_som().to_bytes();
        for cut in 0..bytes.len() {
            assert!(
                Som::from_bytes(&bytes[..cut]).is_err(),
                "truncated at {cut}"
            );
        }
        for i in 0..bytes.len() {
            for bit in [0, 3, 7] {
                let mut b = bytes.clone();
                b[i] ^= 1 << bit;
                assert!(Som::from_bytes(&b).is_err(), "flip byte {i} bit {bit}");
            }
        }
    }

    #[test]
    fn a_truncated_file_is_called_truncated() {
        let bytes = labelled_som().to_bytes();
        for cut in [20, 30, bytes.len() / 2, bytes.len() - 1] {
            match Som::from_bytes(&bytes[..cut]).unwrap_err() {
                SomError::MalformedModel(m) => assert!(m.starts_with("truncated"), "{cut}: {m}"),
                e => panic!("{cut}: {e}"),
            }
        }
    }

    /// A header's grid and dimension are each up to 2^64: the truncation check multiplied
    /// them in `u128` unchecked, and a header with all three near 2^64 (or a huge map
    /// with two label classes) overflowed it, a panic with overflow checks on. Seen when
    /// the loader changed, confirmed with the `model` fuzz target (the input is among its
    /// seeds).
    #[test]
    fn regression_model_header_size_overflow() {
        let file = |rows: u64, cols: u64, dim: u64, classes: &str| {
            let json = format!(
                r#"{{"grid":{{"rows":{rows},"cols":{cols},"topology":"Rectangular","toroidal":false}},"dim":{dim},"distance":"Euclidean","classes":{classes}}}"#
            );
            let mut b = MAGIC.to_vec();
            b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
            b.extend_from_slice(&(json.len() as u32).to_le_bytes());
            b.extend_from_slice(json.as_bytes());
            b.extend_from_slice(&[0; 8]);
            let crc = crc32fast::hash(&b);
            b.extend_from_slice(&crc.to_le_bytes());
            b
        };
        for bytes in [
            file(u64::MAX, u64::MAX, u64::MAX, "null"),
            file(1 << 63, 1 << 62, 1, r#"["a","b"]"#),
        ] {
            match Som::from_bytes(&bytes).unwrap_err() {
                SomError::MalformedModel(m) => {
                    assert!(m.starts_with("truncated"), "{m}");
                    assert!(m.ends_with("its header describes more than 2^128"), "{m}");
                }
                e => panic!("{e}"),
            }
        }
    }

    #[test]
    fn wrong_version_is_named() {
        let mut b = labelled_som().to_bytes();
        b[8] = 9;
        let n = b.len();
        let crc = crc32fast::hash(&b[..n - 4]);
        b[n - 4..].copy_from_slice(&crc.to_le_bytes());
        assert_eq!(
            Som::from_bytes(&b).unwrap_err(),
            SomError::UnsupportedVersion {
                found: 9,
                supported: 1
            }
        );
    }

    #[test]
    fn save_and_load_a_file() {
        let dir = std::env::temp_dir().join(format!("somkit-model-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join("map.som");
        let som = labelled_som();
        som.save(&path).unwrap();
        assert_eq!(Som::load(&path).unwrap(), som);
        let leftovers: Vec<_> = fs::read_dir(&dir).unwrap().collect();
        assert_eq!(leftovers.len(), 1, "no temporary file left behind");
        assert!(matches!(
            Som::load(dir.join("missing.som")),
            Err(SomError::Io { .. })
        ));
        fs::remove_dir_all(&dir).unwrap();
    }

    proptest! {
        #[test]
        fn round_trip_is_exact(
            rows in 1usize..5,
            cols in 1usize..5,
            dim in 1usize..4,
            hex in any::<bool>(),
            seed in any::<u32>(),
        ) {
            let grid = if hex { Grid::hexagonal(rows, cols) } else { Grid::rectangular(rows, cols) }.unwrap();
            let codebook: Vec<f32> = (0..grid.len() * dim)
                .map(|i| f32::from_bits((i as u32).wrapping_mul(2654435761) ^ seed) % 1e6)
                .map(|v| if v.is_finite() { v } else { 0.5 })
                .collect();
            let som = Som::new(grid, dim, codebook).unwrap();
            let back = Som::from_bytes(&som.to_bytes()).unwrap();
            prop_assert_eq!(back.codebook().iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                            som.codebook().iter().map(|v| v.to_bits()).collect::<Vec<_>>());
            prop_assert_eq!(back.grid(), som.grid());
        }
    }
}
