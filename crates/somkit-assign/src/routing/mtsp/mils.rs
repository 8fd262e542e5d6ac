//! The text formats of He, Hao & Xia's min-max mTSP benchmark (the MILS instances and their
//! solution certificates).
//!
//! **Instance** (`NAME_m.txt`): line 1 is `name DIST [n] m`, with DIST `EUC_2D` (read as
//! the real-valued Euclidean distance, [`Metric::Euclidean`]) or `ATT` (TSPLIB's integer
//! pseudo-Euclidean distance); n is optional and counts either every node or the cities
//! only (both occur in the published files). Then one line `id x y` per node, ids 1, 2, …
//! in order, node 1 the depot. Blank lines, tabs, CRLF line ends and a closing `EOF` are
//! accepted.
//!
//! **Certificate**: free-text lines `The objective is:` and `The running time is:` each
//! followed by a line with the number, and one line `Route k: 0-c1-…-0` per salesman with
//! zero-based node ids (0 = the depot).
//!
//! ```
//! use somkit_assign::routing::mtsp::mils;
//! let inst = mils::parse_instance("tiny EUC_2D 3 2\n1 0 0\n2 3 4\n3 -3 4\n")?;
//! assert_eq!((inst.num_cities(), inst.salesmen()), (2, 2));
//! let err = mils::parse_instance("tiny EUC_2D 3 2\n1 0 0\n2 3 x\n").unwrap_err();
//! assert_eq!(err.to_string(), "cannot parse the MILS instance file at line 3: bad y coordinate \"x\"");
//! # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
//! ```

use std::path::Path;

use super::error::{parse_error, Result};
use super::instance::{read_text, Metric, MtspInstance};
use crate::point::Point;

const INSTANCE: &str = "MILS instance";
const CERTIFICATE: &str = "MILS certificate";

/// Reads an instance file.
pub fn read_instance(path: impl AsRef<Path>) -> Result<MtspInstance> {
    parse_instance(&read_text(path.as_ref())?)
}

/// Parses an instance from its text.
pub fn parse_instance(text: &str) -> Result<MtspInstance> {
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim()));
    let (hline, header) = lines
        .by_ref()
        .find(|(_, l)| !l.is_empty())
        .ok_or_else(|| parse_error(INSTANCE, 0, "the file is empty"))?;
    let (name, metric, declared, salesmen) = parse_header(hline, header)?;
    let mut points = Vec::new();
    for (line, l) in lines {
        if l.is_empty() {
            continue;
        }
        if l == "EOF" {
            break;
        }
        points.push(parse_node(line, l, points.len() + 1)?);
    }
    if let Some(n) = declared {
        if n != points.len() && n + 1 != points.len() {
            return Err(parse_error(
                INSTANCE,
                hline,
                format!(
                    "the header declares {n} nodes, the file lists {}",
                    points.len()
                ),
            ));
        }
    }
    MtspInstance::new(name, points, metric, salesmen)
}

/// `name DIST [n] m`.
fn parse_header(line: usize, l: &str) -> Result<(String, Metric, Option<usize>, usize)> {
    let fields: Vec<&str> = l.split_whitespace().collect();
    if !(3..=4).contains(&fields.len()) {
        return Err(parse_error(
            INSTANCE,
            line,
            format!(
                "the header has {} fields; `name DIST [n] m` is expected",
                fields.len()
            ),
        ));
    }
    let metric = match fields[1] {
        "EUC_2D" => Metric::Euclidean,
        "ATT" => Metric::Att,
        other => {
            return Err(parse_error(
                INSTANCE,
                line,
                format!("unknown distance type {other:?} (EUC_2D or ATT)"),
            ))
        }
    };
    let count = |s: &str, what: &str| {
        s.parse::<usize>()
            .map_err(|_| parse_error(INSTANCE, line, format!("bad {what} {s:?}")))
    };
    let salesmen = count(fields[fields.len() - 1], "number of salesmen")?;
    let declared = match fields.len() {
        4 => Some(count(fields[2], "number of nodes")?),
        _ => None,
    };
    Ok((fields[0].to_string(), metric, declared, salesmen))
}

/// `id x y`, with id the next expected one.
fn parse_node(line: usize, l: &str, expected: usize) -> Result<Point> {
    let fields: Vec<&str> = l.split_whitespace().collect();
    if fields.len() != 3 {
        return Err(parse_error(
            INSTANCE,
            line,
            format!("{} fields; `id x y` is expected", fields.len()),
        ));
    }
    match fields[0].parse::<usize>() {
        Ok(id) if id == expected => {}
        _ => {
            return Err(parse_error(
                INSTANCE,
                line,
                format!("node id {:?} where {expected} is expected", fields[0]),
            ))
        }
    }
    let coord = |s: &str, axis: &str| match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(parse_error(
            INSTANCE,
            line,
            format!("bad {axis} coordinate {s:?}"),
        )),
    };
    Ok(Point::new(coord(fields[1], "x")?, coord(fields[2], "y")?))
}

/// A published solution: the routes and what the certificate says of them.
#[derive(Debug, Clone, PartialEq)]
pub struct Certificate {
    /// The objective as printed (6 significant digits).
    pub objective: f64,
    /// The running time as printed, in seconds.
    pub seconds: Option<f64>,
    /// One list of cities per salesman (node indices, depot = 0, left out).
    pub routes: Vec<Vec<usize>>,
}

/// Reads a certificate file.
pub fn read_certificate(path: impl AsRef<Path>) -> Result<Certificate> {
    parse_certificate(&read_text(path.as_ref())?)
}

/// Parses a certificate from its text.
pub fn parse_certificate(text: &str) -> Result<Certificate> {
    let lines: Vec<(usize, &str)> = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .collect();
    let number_after = |label: &str| -> Result<Option<f64>> {
        let Some(at) = lines.iter().position(|(_, l)| l.starts_with(label)) else {
            return Ok(None);
        };
        let (line, value) = lines
            .get(at + 1)
            .copied()
            .ok_or_else(|| parse_error(CERTIFICATE, lines[at].0, "no value follows"))?;
        match value.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Some(v)),
            _ => Err(parse_error(
                CERTIFICATE,
                line,
                format!("bad number {value:?}"),
            )),
        }
    };
    let objective = number_after("The objective is")?
        .ok_or_else(|| parse_error(CERTIFICATE, 0, "no line `The objective is:`"))?;
    let seconds = number_after("The running time is")?;
    let mut routes = Vec::new();
    for &(line, l) in &lines {
        if let Some(rest) = l.strip_prefix("Route") {
            let (_, body) = rest
                .split_once(':')
                .ok_or_else(|| parse_error(CERTIFICATE, line, "a route line has no `:`"))?;
            routes.push(parse_route(line, body.trim())?);
        }
    }
    if routes.is_empty() {
        return Err(parse_error(CERTIFICATE, 0, "no `Route k:` line"));
    }
    Ok(Certificate {
        objective,
        seconds,
        routes,
    })
}

/// `0-c1-…-ck-0` into `[c1, …, ck]`.
fn parse_route(line: usize, body: &str) -> Result<Vec<usize>> {
    let nodes = body
        .split('-')
        .map(|s| {
            s.trim()
                .parse::<usize>()
                .map_err(|_| parse_error(CERTIFICATE, line, format!("bad node id {s:?}")))
        })
        .collect::<Result<Vec<usize>>>()?;
    if nodes.len() < 2 || nodes[0] != 0 || nodes[nodes.len() - 1] != 0 {
        return Err(parse_error(
            CERTIFICATE,
            line,
            "a route must start and end at the depot 0",
        ));
    }
    Ok(nodes[1..nodes.len() - 1].to_vec())
}
