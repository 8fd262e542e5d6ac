//! Writing a dataset as a 2-D little-endian float32 NPY file (format version 1.0).

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::Path;

use super::header::MAGIC;
use crate::dataset::Dataset;
use crate::error::WriteError;

/// Writes `data` to `path` as an NPY file of shape `(rows, dim)` and dtype `'<f4'`.
///
/// ```no_run
/// let data = somkit_io::Dataset::new(vec![0.5; 6], 2, 3)?;
/// somkit_io::npy::write("grey.npy", &data)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write(path: impl AsRef<Path>, data: &Dataset) -> Result<(), WriteError> {
    let path = path.as_ref();
    let attribute = |io| WriteError {
        file: path.to_path_buf(),
        io,
    };
    let mut out = BufWriter::new(File::create(path).map_err(attribute)?);
    write_to(&mut out, data).map_err(attribute)?;
    out.flush().map_err(attribute)
}

/// Writes `data` to `writer` as NPY data of shape `(rows, dim)` and dtype `'<f4'`.
///
/// ```
/// let data = somkit_io::Dataset::new(vec![0.5; 6], 2, 3)?;
/// let mut bytes = Vec::new();
/// somkit_io::npy::write_to(&mut bytes, &data)?;
/// assert_eq!(bytes.len(), 128 + 6 * 4);
/// assert!(bytes.starts_with(b"\x93NUMPY\x01\x00"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_to<W: Write>(mut writer: W, data: &Dataset) -> io::Result<()> {
    let mut dict = format!(
        "{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, {}), }}",
        data.rows(),
        data.dim()
    );
    // Pad with spaces and end with a newline so the data starts on a 64-byte boundary.
    let unpadded = MAGIC.len() + 2 + 2 + dict.len() + 1;
    dict.push_str(&" ".repeat((64 - unpadded % 64) % 64));
    dict.push('\n');
    let len = u16::try_from(dict.len()).map_err(|_| io::Error::other("NPY header too long"))?;
    writer.write_all(MAGIC)?;
    writer.write_all(&[1, 0])?;
    writer.write_all(&len.to_le_bytes())?;
    writer.write_all(dict.as_bytes())?;
    let mut buffer = Vec::with_capacity(1 << 16);
    for chunk in data.values().chunks(1 << 14) {
        buffer.clear();
        for value in chunk {
            buffer.extend_from_slice(&value.to_le_bytes());
        }
        writer.write_all(&buffer)?;
    }
    Ok(())
}
