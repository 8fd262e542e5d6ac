//! Fixed-size binary elements (the numeric types of NPY and IDX files) and reading them
//! into `f32` in bounded chunks.

use std::io::{self, Read};

/// One numeric element type with its byte order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Element {
    /// Unsigned byte.
    U8,
    /// Signed byte.
    I8,
    /// Big-endian 16-bit integer.
    I16Be,
    /// Big-endian 32-bit integer.
    I32Be,
    /// Little-endian 32-bit float.
    F32Le,
    /// Big-endian 32-bit float.
    F32Be,
    /// Little-endian 64-bit float.
    F64Le,
    /// Big-endian 64-bit float.
    F64Be,
}

/// Bytes read per chunk: bounds the scratch buffer whatever a header claims.
const CHUNK_BYTES: usize = 1 << 16;

/// Values reserved ahead of the data when the stream length is unknown.
pub(crate) const MAX_RESERVE: usize = 1 << 20;

/// Why reading elements stopped early.
#[derive(Debug)]
pub(crate) enum ReadFailure {
    /// The stream ended after `read` bytes of those asked for.
    Eof {
        /// Bytes read before the end.
        read: u64,
    },
    /// An element is infinite, or a float64 beyond the range of `f32`.
    NotFinite {
        /// Index of the element among those read by this call.
        index: u64,
        /// Its value.
        value: f64,
    },
    /// The stream failed after `read` bytes.
    Io {
        /// Bytes read before the failure, at least.
        read: u64,
        /// The failure.
        error: io::Error,
    },
}

impl Element {
    /// Size in bytes.
    pub(crate) fn size(self) -> usize {
        match self {
            Element::U8 | Element::I8 => 1,
            Element::I16Be => 2,
            Element::I32Be | Element::F32Le | Element::F32Be => 4,
            Element::F64Le | Element::F64Be => 8,
        }
    }

    /// Whether the type is an integer type.
    pub(crate) fn is_integer(self) -> bool {
        matches!(
            self,
            Element::U8 | Element::I8 | Element::I16Be | Element::I32Be
        )
    }

    /// The type's name, as a person says it.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Element::U8 => "u8",
            Element::I8 => "i8",
            Element::I16Be => "i16",
            Element::I32Be => "i32",
            Element::F32Le | Element::F32Be => "f32",
            Element::F64Le | Element::F64Be => "f64",
        }
    }

    /// Decodes one element from exactly `size()` bytes.
    fn decode(self, b: &[u8]) -> f64 {
        match self {
            Element::U8 => f64::from(b[0]),
            Element::I8 => f64::from(b[0] as i8),
            Element::I16Be => f64::from(i16::from_be_bytes([b[0], b[1]])),
            Element::I32Be => f64::from(i32::from_be_bytes([b[0], b[1], b[2], b[3]])),
            Element::F32Le => f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            Element::F32Be => f64::from(f32::from_be_bytes([b[0], b[1], b[2], b[3]])),
            Element::F64Le => f64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]),
            Element::F64Be => f64::from_be_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]),
        }
    }
}

/// Reads `count` elements of type `element` from `reader` and appends them to `out` as
/// `f32`, each divided by `divisor` if given.
///
/// NaN is kept (a missing value); an infinite value, or a float64 beyond the range of
/// `f32`, stops the read. The scratch buffer is bounded, and `out` grows only as data
/// arrives, so a header's claim cannot cause a large allocation by itself.
pub(crate) fn read_elements<R: Read + ?Sized>(
    reader: &mut R,
    element: Element,
    count: u64,
    out: &mut Vec<f32>,
    divisor: Option<f32>,
) -> Result<(), ReadFailure> {
    visit_elements(reader, element, count, |index, value| {
        let single = value as f32;
        if single.is_infinite() {
            return Err(ReadFailure::NotFinite { index, value });
        }
        out.push(match divisor {
            Some(d) => single / d,
            None => single,
        });
        Ok(())
    })
}

/// Reads `count` elements of type `element` from `reader`, handing each with its index
/// (among those read by this call) to `visit`, in bounded chunks.
pub(crate) fn visit_elements<R: Read + ?Sized>(
    reader: &mut R,
    element: Element,
    count: u64,
    mut visit: impl FnMut(u64, f64) -> Result<(), ReadFailure>,
) -> Result<(), ReadFailure> {
    let size = element.size();
    let total = count.saturating_mul(size as u64);
    let mut buffer = vec![0u8; CHUNK_BYTES.min(usize::try_from(total).unwrap_or(CHUNK_BYTES))];
    let mut read: u64 = 0;
    while read < total {
        let want = usize::try_from((total - read).min(buffer.len() as u64)).unwrap_or(buffer.len());
        let chunk = &mut buffer[..want];
        fill(reader, chunk).map_err(|e| match e {
            Fill::Eof(n) => ReadFailure::Eof {
                read: read + n as u64,
            },
            Fill::Io(n, error) => ReadFailure::Io {
                read: read + n as u64,
                error,
            },
        })?;
        let first = read / size as u64;
        for (i, bytes) in chunk.chunks_exact(size).enumerate() {
            visit(first + i as u64, element.decode(bytes))?;
        }
        read += want as u64;
    }
    Ok(())
}

/// Why [`fill`] stopped.
enum Fill {
    /// The stream ended after this many bytes.
    Eof(usize),
    /// The stream failed after this many bytes.
    Io(usize, io::Error),
}

/// Fills `buf` completely, or says how far it got.
fn fill<R: Read + ?Sized>(reader: &mut R, buf: &mut [u8]) -> Result<(), Fill> {
    let mut done = 0;
    while done < buf.len() {
        match reader.read(&mut buf[done..]) {
            Ok(0) => return Err(Fill::Eof(done)),
            Ok(n) => done += n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => return Err(Fill::Io(done, e)),
        }
    }
    Ok(())
}

/// Reads exactly `buf.len()` bytes; `Ok(n)` with `n < buf.len()` if the stream ended first.
pub(crate) fn read_up_to<R: Read + ?Sized>(reader: &mut R, buf: &mut [u8]) -> io::Result<usize> {
    match fill(reader, buf) {
        Ok(()) => Ok(buf.len()),
        Err(Fill::Eof(n)) => Ok(n),
        Err(Fill::Io(_, e)) => Err(e),
    }
}

/// Reads and drops `count` bytes; returns how many there were before the stream ended, or
/// the failure with the number of bytes dropped before it.
pub(crate) fn skip<R: Read + ?Sized>(reader: &mut R, count: u64) -> Result<u64, (u64, io::Error)> {
    let mut buffer = [0u8; 8192];
    let mut done: u64 = 0;
    while done < count {
        let want = usize::try_from((count - done).min(buffer.len() as u64)).unwrap_or(buffer.len());
        match reader.read(&mut buffer[..want]) {
            Ok(0) => break,
            Ok(n) => done += n as u64,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => return Err((done, e)),
        }
    }
    Ok(done)
}
