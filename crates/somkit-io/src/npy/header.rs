//! The NPY header: magic string, version, and the Python dictionary literal that gives the
//! dtype, the memory order and the shape.
//!
//! The dictionary is parsed by a small recursive-descent parser for the literals numpy
//! writes (strings, integers, booleans, tuples, lists, dictionaries), with a nesting limit.

use std::io::Read;

use crate::element::{read_up_to, Element};
use crate::error::{shape_text, LoadErrorKind};

/// The six bytes every NPY file starts with.
pub(crate) const MAGIC: &[u8; 6] = b"\x93NUMPY";

/// The longest header accepted, in bytes (numpy itself refuses more than 10,000 by default).
pub(crate) const MAX_HEADER_LEN: u64 = 1 << 20;

/// How deep literals may nest inside the header dictionary.
const MAX_DEPTH: usize = 16;

/// The element type of an NPY array this crate reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NpyDtype {
    /// 32-bit float (`f4`).
    F32,
    /// 64-bit float (`f8`).
    F64,
}

/// The parsed header of an NPY file: enough to size a row range before loading it.
///
/// ```
/// use somkit_io::npy;
///
/// let mut bytes = Vec::new();
/// let data = somkit_io::Dataset::new(vec![1.0; 6], 3, 2)?;
/// npy::write_to(&mut bytes, &data)?;
/// let header = npy::read_header_from(bytes.as_slice())?;
/// assert_eq!((header.rows(), header.dim()), (3, 2));
/// assert_eq!(header.dtype, npy::NpyDtype::F32);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NpyHeader {
    /// Element type.
    pub dtype: NpyDtype,
    /// Whether elements are stored big-endian.
    pub big_endian: bool,
    /// Whether a 2-D array is stored column by column (Fortran order).
    pub fortran_order: bool,
    /// The array's shape: one or two dimensions.
    pub shape: Vec<usize>,
    /// Offset of the first data byte from the start of the file.
    pub data_offset: u64,
}

impl NpyHeader {
    /// Number of rows: the first dimension.
    pub fn rows(&self) -> usize {
        self.shape.first().copied().unwrap_or(0)
    }

    /// Number of columns: the second dimension, or 1 for a 1-D array.
    pub fn dim(&self) -> usize {
        self.shape.get(1).copied().unwrap_or(1)
    }

    /// The element type with its byte order.
    pub(crate) fn element(&self) -> Element {
        match (self.dtype, self.big_endian) {
            (NpyDtype::F32, false) => Element::F32Le,
            (NpyDtype::F32, true) => Element::F32Be,
            (NpyDtype::F64, false) => Element::F64Le,
            (NpyDtype::F64, true) => Element::F64Be,
        }
    }
}

/// Reads and checks the header from the start of `reader`, leaving it at the first data
/// byte. `available` is the stream's length, if known, to refuse a header longer than the
/// file before reading it.
pub(crate) fn read<R: Read>(
    reader: &mut R,
    available: Option<u64>,
) -> Result<NpyHeader, LoadErrorKind> {
    let mut prefix = [0u8; 8];
    let got = read_up_to(reader, &mut prefix).map_err(LoadErrorKind::Io)?;
    if got == 0 {
        return Err(LoadErrorKind::EmptyFile);
    }
    if got < MAGIC.len() || &prefix[..6] != MAGIC {
        if got < MAGIC.len() && prefix[..got] == MAGIC[..got] {
            return Err(truncated_header(10, got as u64));
        }
        return Err(LoadErrorKind::NpyBadMagic);
    }
    if got < 8 {
        return Err(truncated_header(10, got as u64));
    }
    let (major, minor) = (prefix[6], prefix[7]);
    let len_bytes = match (major, minor) {
        (1, 0) => 2,
        (2, 0) | (3, 0) => 4,
        _ => return Err(LoadErrorKind::NpyUnsupportedVersion { major, minor }),
    };
    let mut len_buf = [0u8; 4];
    let got = read_up_to(reader, &mut len_buf[..len_bytes]).map_err(LoadErrorKind::Io)?;
    let prefix_len = 8 + len_bytes as u64;
    if got < len_bytes {
        return Err(truncated_header(prefix_len, 8 + got as u64));
    }
    let header_len = u64::from(u32::from_le_bytes(len_buf));
    if header_len > MAX_HEADER_LEN {
        return Err(LoadErrorKind::NpyHeaderTooLong {
            len: header_len,
            max: MAX_HEADER_LEN,
        });
    }
    let data_offset = prefix_len + header_len;
    if let Some(available) = available {
        if available < data_offset {
            return Err(truncated_header(data_offset, available));
        }
    }
    let mut text = vec![0u8; header_len as usize];
    let got = read_up_to(reader, &mut text).map_err(LoadErrorKind::Io)?;
    if got < text.len() {
        return Err(truncated_header(data_offset, prefix_len + got as u64));
    }
    parse_dict(&text, data_offset)
}

fn truncated_header(expected: u64, found: u64) -> LoadErrorKind {
    LoadErrorKind::TruncatedHeader { expected, found }
}

fn bad(message: impl Into<String>) -> LoadErrorKind {
    LoadErrorKind::NpyBadHeader(message.into())
}

/// Interprets the header dictionary.
fn parse_dict(text: &[u8], data_offset: u64) -> Result<NpyHeader, LoadErrorKind> {
    let text = std::str::from_utf8(text).map_err(|_| bad("the header is not valid UTF-8"))?;
    let mut parser = Parser {
        text: text.as_bytes(),
        pos: 0,
    };
    let literal = parser.literal(0)?;
    parser.skip_space();
    if parser.pos != parser.text.len() {
        return Err(bad(format!(
            "unexpected text after the dictionary at byte {}",
            parser.pos
        )));
    }
    let Literal::Dict(entries) = literal else {
        return Err(bad("the header is not a dictionary"));
    };
    let mut descr = None;
    let mut fortran = None;
    let mut shape = None;
    for (key, value) in entries {
        let Literal::Str(key) = key else {
            return Err(bad("a dictionary key is not a string"));
        };
        let slot = match key.as_str() {
            "descr" => &mut descr,
            "fortran_order" => &mut fortran,
            "shape" => &mut shape,
            other => return Err(bad(format!("unexpected key {other:?}"))),
        };
        if slot.replace(value).is_some() {
            return Err(bad(format!("the key {key:?} appears twice")));
        }
    }
    let descr = descr.ok_or_else(|| bad("the key 'descr' is missing"))?;
    let fortran = fortran.ok_or_else(|| bad("the key 'fortran_order' is missing"))?;
    let shape = shape.ok_or_else(|| bad("the key 'shape' is missing"))?;

    let (dtype, big_endian) = match &descr {
        Literal::Str(s) => match s.as_str() {
            "<f4" => (NpyDtype::F32, false),
            ">f4" => (NpyDtype::F32, true),
            "<f8" => (NpyDtype::F64, false),
            ">f8" => (NpyDtype::F64, true),
            other => {
                return Err(LoadErrorKind::NpyUnsupportedDtype {
                    found: format!("'{other}'"),
                })
            }
        },
        Literal::List | Literal::Tuple(_) => {
            return Err(LoadErrorKind::NpyUnsupportedDtype {
                found: "a structured dtype".into(),
            })
        }
        _ => return Err(bad("'descr' is not a string")),
    };
    let Literal::Bool(fortran_order) = fortran else {
        return Err(bad("'fortran_order' is not True or False"));
    };
    let Literal::Tuple(dims) = shape else {
        return Err(bad("'shape' is not a tuple"));
    };
    let mut raw = Vec::with_capacity(dims.len());
    for dim in dims {
        let Literal::Int(n) = dim else {
            return Err(bad("'shape' holds something other than integers"));
        };
        raw.push(n);
    }
    if raw.is_empty() || raw.len() > 2 {
        return Err(LoadErrorKind::NpyWrongDimensionality {
            ndim: raw.len(),
            shape: shape_text(&raw),
        });
    }
    let overflow = || LoadErrorKind::SizeOverflow {
        shape: shape_text(&raw),
    };
    let mut shape = Vec::with_capacity(raw.len());
    for &n in &raw {
        shape.push(usize::try_from(n).map_err(|_| overflow())?);
    }
    Ok(NpyHeader {
        dtype,
        big_endian,
        fortran_order,
        shape,
        data_offset,
    })
}

/// A Python literal as it appears in an NPY header.
#[derive(Debug)]
enum Literal {
    Str(String),
    Int(u64),
    Bool(bool),
    NoneValue,
    Tuple(Vec<Literal>),
    List,
    Dict(Vec<(Literal, Literal)>),
}

struct Parser<'a> {
    text: &'a [u8],
    pos: usize,
}

impl Parser<'_> {
    fn skip_space(&mut self) {
        while self.pos < self.text.len() && self.text[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip_space();
        self.text.get(self.pos).copied()
    }

    fn error(&self, what: &str) -> LoadErrorKind {
        bad(format!("{what} at byte {}", self.pos))
    }

    fn literal(&mut self, depth: usize) -> Result<Literal, LoadErrorKind> {
        if depth > MAX_DEPTH {
            return Err(self.error("literals nested too deeply"));
        }
        match self.peek() {
            None => Err(self.error("unexpected end of the header")),
            Some(b'\'') | Some(b'"') => self.string().map(Literal::Str),
            Some(b'{') => self.dict(depth),
            Some(b'(') => self.sequence(b')', depth).map(Literal::Tuple),
            Some(b'[') => self.sequence(b']', depth).map(|_| Literal::List),
            Some(c) if c.is_ascii_digit() => self.integer(),
            Some(c) if c.is_ascii_alphabetic() => self.word(),
            Some(_) => Err(self.error("unexpected character")),
        }
    }

    fn string(&mut self) -> Result<String, LoadErrorKind> {
        let quote = self.text[self.pos];
        self.pos += 1;
        let mut out = Vec::new();
        loop {
            match self.text.get(self.pos).copied() {
                None => return Err(self.error("unterminated string")),
                Some(c) if c == quote => {
                    self.pos += 1;
                    break;
                }
                Some(b'\\') => {
                    let escaped = self
                        .text
                        .get(self.pos + 1)
                        .copied()
                        .ok_or_else(|| self.error("unterminated string"))?;
                    out.push(escaped);
                    self.pos += 2;
                }
                Some(c) => {
                    out.push(c);
                    self.pos += 1;
                }
            }
        }
        String::from_utf8(out).map_err(|_| self.error("a string is not valid UTF-8"))
    }

    fn integer(&mut self) -> Result<Literal, LoadErrorKind> {
        let mut value: u64 = 0;
        while let Some(c) = self.text.get(self.pos).copied().filter(u8::is_ascii_digit) {
            value = value
                .checked_mul(10)
                .and_then(|v| v.checked_add(u64::from(c - b'0')))
                .ok_or_else(|| self.error("an integer too large"))?;
            self.pos += 1;
        }
        // Python 2 era files write long integers with an `L` suffix.
        if self.text.get(self.pos) == Some(&b'L') {
            self.pos += 1;
        }
        Ok(Literal::Int(value))
    }

    fn word(&mut self) -> Result<Literal, LoadErrorKind> {
        let start = self.pos;
        while self
            .text
            .get(self.pos)
            .is_some_and(|c| c.is_ascii_alphanumeric() || *c == b'_')
        {
            self.pos += 1;
        }
        match &self.text[start..self.pos] {
            b"True" => Ok(Literal::Bool(true)),
            b"False" => Ok(Literal::Bool(false)),
            b"None" => Ok(Literal::NoneValue),
            _ => {
                self.pos = start;
                Err(self.error("unexpected word"))
            }
        }
    }

    /// Items separated by commas up to `close`, a trailing comma allowed.
    fn sequence(&mut self, close: u8, depth: usize) -> Result<Vec<Literal>, LoadErrorKind> {
        self.pos += 1;
        let mut items = Vec::new();
        loop {
            if self.peek() == Some(close) {
                self.pos += 1;
                return Ok(items);
            }
            items.push(self.literal(depth + 1)?);
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(c) if c == close => {}
                _ => return Err(self.error("expected ',' or a closing bracket")),
            }
        }
    }

    fn dict(&mut self, depth: usize) -> Result<Literal, LoadErrorKind> {
        self.pos += 1;
        let mut entries = Vec::new();
        loop {
            if self.peek() == Some(b'}') {
                self.pos += 1;
                return Ok(Literal::Dict(entries));
            }
            let key = self.literal(depth + 1)?;
            if self.peek() != Some(b':') {
                return Err(self.error("expected ':'"));
            }
            self.pos += 1;
            let value = self.literal(depth + 1)?;
            entries.push((key, value));
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(b'}') => {}
                _ => return Err(self.error("expected ',' or '}'")),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<NpyHeader, LoadErrorKind> {
        parse_dict(text.as_bytes(), 128)
    }

    #[test]
    fn reads_the_dictionary_numpy_writes() {
        let h = parse("{'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), }   \n").unwrap();
        assert_eq!(h.dtype, NpyDtype::F64);
        assert!(!h.big_endian && !h.fortran_order);
        assert_eq!(h.shape, [3, 4]);
    }

    #[test]
    fn reads_one_dimension_and_python2_longs() {
        let h = parse("{\"shape\": (7L,), \"descr\": \">f4\", \"fortran_order\": True}").unwrap();
        assert_eq!(h.shape, [7]);
        assert!(h.big_endian && h.fortran_order);
    }

    #[test]
    fn refuses_structured_and_integer_dtypes() {
        let e = parse("{'descr': [('a', '<f4')], 'fortran_order': False, 'shape': (3,)}");
        assert!(matches!(e, Err(LoadErrorKind::NpyUnsupportedDtype { .. })));
        let e = parse("{'descr': '<i8', 'fortran_order': False, 'shape': (3,)}");
        assert!(matches!(e, Err(LoadErrorKind::NpyUnsupportedDtype { .. })));
    }

    #[test]
    fn refuses_deep_nesting_without_overflowing_the_stack() {
        let text = format!("{}{}", "(".repeat(10_000), ")".repeat(10_000));
        assert!(matches!(parse(&text), Err(LoadErrorKind::NpyBadHeader(_))));
    }

    #[test]
    fn refuses_malformed_dictionaries() {
        for text in [
            "",
            "{",
            "{'descr': '<f4'",
            "{'descr': '<f4', 'fortran_order': False}",
            "{'descr': '<f4', 'fortran_order': 0, 'shape': (1,)}",
            "{'descr': '<f4', 'fortran_order': False, 'shape': [1]}",
            "{'descr': '<f4', 'fortran_order': False, 'shape': (1,), 'x': 1}",
            "{'descr': '<f4', 'descr': '<f4', 'fortran_order': False, 'shape': (1,)}",
            "{'descr': '<f4', 'fortran_order': False, 'shape': (99999999999999999999999,)}",
            "{'descr': '<f4, 'fortran_order': False, 'shape': (1,)}",
            "{'descr': '<f4' 'fortran_order': False, 'shape': (1,)} x",
            "[1, 2]",
        ] {
            assert!(parse(text).is_err(), "{text}");
        }
    }
}
