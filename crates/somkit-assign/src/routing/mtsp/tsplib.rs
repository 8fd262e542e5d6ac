//! TSPLIB problem and tour files, with the mTSP keywords of LKH-3.
//!
//! **Problem** (`.tsp`): `KEY : value` lines, then `NODE_COORD_SECTION` with one line
//! `id x y` per node (ids 1..=DIMENSION in order), optionally `DEPOT_SECTION` (node ids
//! ending with `-1`; only node 1 is supported as the depot, which is also the default),
//! then `EOF`. Read keywords: `NAME`, `TYPE` (`TSP`), `COMMENT`, `DIMENSION`,
//! `EDGE_WEIGHT_TYPE` (`EUC_2D` or `ATT`), `NODE_COORD_TYPE`, `DISPLAY_DATA_TYPE`, and
//! LKH-3's mTSP keywords `SALESMEN` (or `VEHICLES`), `MTSP_MIN_SIZE`, `MTSP_MAX_SIZE` and
//! `MTSP_OBJECTIVE` (`MINMAX` or `MINSUM`); any other keyword is an error naming its line.
//! `EUC_2D` is read as the real-valued distance ([`Metric::Euclidean`]), the convention
//! of the mTSP benchmark tables; [`MtspInstance::with_metric`] switches to TSPLIB's
//! rounding.
//!
//! **Tour** (`.tour`, as LKH-3 writes mTSP solutions): `TOUR_SECTION` lists one cycle
//! over DIMENSION = n + m − 1 node ids ending with `-1`; ids above n are copies of the
//! depot, so the cycle cut at every depot gives the m routes.
//!
//! ```
//! use somkit_assign::routing::mtsp::tsplib;
//! let text = "NAME : tiny\nTYPE : TSP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : EUC_2D\n\
//!             SALESMEN : 2\nNODE_COORD_SECTION\n1 0 0\n2 3 4\n3 -3 4\nEOF\n";
//! let inst = tsplib::parse_problem(text)?.into_instance(None)?;
//! let routes = tsplib::parse_tour("TOUR_SECTION\n1\n2\n4\n3\n-1\nEOF\n", 3)?;
//! assert_eq!(routes, vec![vec![1], vec![2]]);
//! assert_eq!(inst.check(&routes)?.max, 10.0);
//! # Ok::<(), somkit_assign::routing::mtsp::MtspError>(())
//! ```

use std::path::Path;

use super::error::{parse_error, MtspError, Result};
use super::instance::{read_text, Metric, MtspInstance};
use crate::point::Point;
use crate::routing::Objective;

const PROBLEM: &str = "TSPLIB problem";
const TOUR: &str = "TSPLIB tour";

/// A TSPLIB problem with what its mTSP keywords say.
#[derive(Debug, Clone, PartialEq)]
pub struct TsplibProblem {
    /// `NAME`.
    pub name: String,
    /// Node coordinates, node 1 (the depot) first.
    pub points: Vec<Point>,
    /// The distance convention of `EDGE_WEIGHT_TYPE`.
    pub metric: Metric,
    /// `SALESMEN` or `VEHICLES`, when given.
    pub salesmen: Option<usize>,
    /// `MTSP_MIN_SIZE`, when given.
    pub min_size: Option<usize>,
    /// `MTSP_MAX_SIZE`, when given.
    pub max_size: Option<usize>,
    /// `MTSP_OBJECTIVE`, when given.
    pub objective: Option<Objective>,
}

impl TsplibProblem {
    /// The instance, with `salesmen` when given, else the file's `SALESMEN` (an error when
    /// neither says), and the file's route-size bounds.
    pub fn into_instance(self, salesmen: Option<usize>) -> Result<MtspInstance> {
        let m = salesmen
            .or(self.salesmen)
            .ok_or_else(|| MtspError::InvalidInstance {
                reason: format!(
                    "{}: the file has no SALESMEN and no number of salesmen was given",
                    self.name
                ),
            })?;
        let n = self.points.len().saturating_sub(1);
        let inst = MtspInstance::new(self.name, self.points, self.metric, m)?;
        match (self.min_size, self.max_size) {
            (None, None) => Ok(inst),
            (lo, hi) => inst.with_route_sizes(lo.unwrap_or(1), hi.unwrap_or(n)),
        }
    }
}

/// Reads a problem file.
pub fn read_problem(path: impl AsRef<Path>) -> Result<TsplibProblem> {
    parse_problem(&read_text(path.as_ref())?)
}

/// Parses a problem from its text.
pub fn parse_problem(text: &str) -> Result<TsplibProblem> {
    let mut p = TsplibProblem {
        name: String::new(),
        points: Vec::new(),
        metric: Metric::Euclidean,
        salesmen: None,
        min_size: None,
        max_size: None,
        objective: None,
    };
    let mut dimension = None;
    let mut metric = None;
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim()));
    let mut coords_read = false;
    while let Some((line, l)) = lines.next() {
        if l.is_empty() {
            continue;
        }
        let (key, value) = match l.split_once(':') {
            Some((k, v)) => (k.trim(), v.trim()),
            None => (l, ""),
        };
        match key {
            "EOF" => break,
            "NAME" => p.name = value.to_string(),
            "COMMENT" | "DISPLAY_DATA_TYPE" => {}
            "NODE_COORD_TYPE" if value == "TWOD_COORDS" => {}
            "TYPE" if value == "TSP" => {}
            "TYPE" => {
                return Err(parse_error(
                    PROBLEM,
                    line,
                    format!("TYPE {value:?} is not supported (TSP)"),
                ))
            }
            "DIMENSION" => dimension = Some(number(line, key, value)?),
            "EDGE_WEIGHT_TYPE" => {
                metric = Some(match value {
                    "EUC_2D" => Metric::Euclidean,
                    "ATT" => Metric::Att,
                    _ => {
                        return Err(parse_error(
                            PROBLEM,
                            line,
                            format!("EDGE_WEIGHT_TYPE {value:?} is not supported (EUC_2D or ATT)"),
                        ))
                    }
                })
            }
            "SALESMEN" | "VEHICLES" => p.salesmen = Some(number(line, key, value)?),
            "MTSP_MIN_SIZE" => p.min_size = Some(number(line, key, value)?),
            "MTSP_MAX_SIZE" => p.max_size = Some(number(line, key, value)?),
            "MTSP_OBJECTIVE" => {
                p.objective = Some(match value {
                    "MINMAX" => Objective::MinMax,
                    "MINSUM" => Objective::TotalLength,
                    _ => {
                        return Err(parse_error(
                            PROBLEM,
                            line,
                            format!("MTSP_OBJECTIVE {value:?} is not supported (MINMAX or MINSUM)"),
                        ))
                    }
                })
            }
            "NODE_COORD_SECTION" => {
                let n = dimension.ok_or_else(|| {
                    parse_error(PROBLEM, line, "NODE_COORD_SECTION before DIMENSION")
                })?;
                p.points = coord_section(&mut lines, n, line)?;
                coords_read = true;
            }
            "DEPOT_SECTION" => depot_section(&mut lines, line)?,
            _ => {
                return Err(parse_error(
                    PROBLEM,
                    line,
                    format!("unknown or unsupported keyword {key:?}"),
                ))
            }
        }
    }
    if !coords_read {
        return Err(parse_error(PROBLEM, 0, "no NODE_COORD_SECTION"));
    }
    p.metric =
        metric.ok_or_else(|| parse_error(PROBLEM, 0, "no EDGE_WEIGHT_TYPE (EUC_2D or ATT)"))?;
    Ok(p)
}

fn number(line: usize, key: &str, value: &str) -> Result<usize> {
    value
        .parse()
        .map_err(|_| parse_error(PROBLEM, line, format!("bad {key} {value:?}")))
}

/// Reads the `n` lines `id x y` of a NODE_COORD_SECTION that starts after line `start`.
fn coord_section<'a>(
    lines: &mut impl Iterator<Item = (usize, &'a str)>,
    n: usize,
    start: usize,
) -> Result<Vec<Point>> {
    let mut points = Vec::with_capacity(n);
    let mut last = start;
    while points.len() < n {
        let Some((line, l)) = lines.next() else {
            return Err(parse_error(
                PROBLEM,
                last,
                format!(
                    "the file ends after {} of the {n} nodes of NODE_COORD_SECTION",
                    points.len()
                ),
            ));
        };
        last = line;
        if l.is_empty() {
            continue;
        }
        let fields: Vec<&str> = l.split_whitespace().collect();
        let expected = points.len() + 1;
        if fields.len() != 3 {
            return Err(parse_error(
                PROBLEM,
                line,
                format!(
                    "{} fields where node {expected} `id x y` is expected",
                    fields.len()
                ),
            ));
        }
        if fields[0].parse::<usize>().ok() != Some(expected) {
            return Err(parse_error(
                PROBLEM,
                line,
                format!("node id {:?} where {expected} is expected", fields[0]),
            ));
        }
        let coord = |s: &str, axis: &str| match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(parse_error(
                PROBLEM,
                line,
                format!("bad {axis} coordinate {s:?}"),
            )),
        };
        points.push(Point::new(coord(fields[1], "x")?, coord(fields[2], "y")?));
    }
    Ok(points)
}

/// Reads a DEPOT_SECTION up to its `-1`; only node 1 is supported.
fn depot_section<'a>(
    lines: &mut impl Iterator<Item = (usize, &'a str)>,
    start: usize,
) -> Result<()> {
    let mut depots = 0;
    for (line, l) in lines {
        for tok in l.split_whitespace() {
            match tok {
                "-1" => {
                    return if depots == 0 {
                        Err(parse_error(PROBLEM, line, "DEPOT_SECTION names no depot"))
                    } else {
                        Ok(())
                    }
                }
                "1" if depots == 0 => depots += 1,
                _ => {
                    return Err(parse_error(
                        PROBLEM,
                        line,
                        format!("depot {tok:?}: only one depot, node 1, is supported"),
                    ))
                }
            }
        }
    }
    Err(parse_error(
        PROBLEM,
        start,
        "DEPOT_SECTION does not end with -1",
    ))
}

/// Reads a tour file of an instance with `nodes` nodes (the depot and the cities).
pub fn read_tour(path: impl AsRef<Path>, nodes: usize) -> Result<Vec<Vec<usize>>> {
    parse_tour(&read_text(path.as_ref())?, nodes)
}

/// Parses a tour of an instance with `nodes` nodes into its routes (node indices, depot
/// = 0, left out), in the order the cycle meets them starting from the first depot.
///
/// Node ids above `nodes` are depot copies. Fails, naming the line, on ids that are not
/// positive integers; the routes themselves are checked by [`MtspInstance::check`].
pub fn parse_tour(text: &str, nodes: usize) -> Result<Vec<Vec<usize>>> {
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim()));
    lines
        .by_ref()
        .find(|(_, l)| *l == "TOUR_SECTION")
        .ok_or_else(|| parse_error(TOUR, 0, "no TOUR_SECTION"))?;
    let mut cycle = Vec::new();
    let mut ended = false;
    'outer: for (line, l) in lines {
        for tok in l.split_whitespace() {
            if tok == "-1" || tok == "EOF" {
                ended = true;
                break 'outer;
            }
            match tok.parse::<usize>() {
                Ok(id) if id >= 1 => cycle.push(if id == 1 || id > nodes { 0 } else { id - 1 }),
                _ => return Err(parse_error(TOUR, line, format!("bad node id {tok:?}"))),
            }
        }
    }
    if !ended {
        return Err(parse_error(TOUR, 0, "TOUR_SECTION does not end with -1"));
    }
    let Some(first) = cycle.iter().position(|&c| c == 0) else {
        return Err(parse_error(TOUR, 0, "the tour never visits the depot"));
    };
    cycle.rotate_left(first);
    let mut routes = Vec::new();
    for c in cycle {
        if c == 0 {
            routes.push(Vec::new());
        } else if let Some(r) = routes.last_mut() {
            r.push(c);
        }
    }
    Ok(routes)
}
