//! The information field the targets emit (the paper's eqs. 1–2).
//!
//! A target at p_t produces at location p, with D = |p_t − p| (Euclidean):
//!
//! ```text
//! I(D) = A_t        if D ≤ 1
//!      = A_t / D    if 1 < D < R_t
//!      = 0          if D ≥ R_t
//! ```
//!
//! A_t is the largest density (50 in the paper) and R_t the radius (10). The paper's cases
//! overlap at D = R_t; [`FieldEdge::Open`] (the default, reconstruction of §1.1) gives 0
//! there, [`FieldEdge::Closed`] gives A_t/R_t. What a robot senses is the *superposed*
//! field Σ_j I(|t_j − p|) of the targets not yet found. [`FieldMap`] keeps that sum for
//! every cell and is recomputed when a target is found (removed).

use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Result};
use crate::grid::{Cell, Workspace};

/// The value of the field at exactly D = R_t.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FieldEdge {
    /// 0 at D = R_t: A_t/D for 1 < D < R_t (default).
    #[default]
    Open,
    /// A_t/R_t at D = R_t: A_t/D for 1 < D ≤ R_t.
    Closed,
}

/// The field of one target: peak A_t, radius R_t and the edge rule.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FieldParams {
    /// A_t, the largest density (default 50, the paper's Table 1).
    pub peak: f64,
    /// R_t, the radius of the information (default 10, the paper's Table 1).
    pub radius: f64,
    /// The value at D = R_t (default [`FieldEdge::Open`]).
    pub edge: FieldEdge,
}

impl Default for FieldParams {
    fn default() -> Self {
        FieldParams {
            peak: 50.0,
            radius: 10.0,
            edge: FieldEdge::Open,
        }
    }
}

impl FieldParams {
    /// Checks that A_t is positive and R_t at least 1, both finite.
    pub fn check(&self) -> Result<()> {
        if !(self.peak.is_finite() && self.peak > 0.0) {
            return Err(ForageError::InvalidParameter {
                name: "field.peak",
                value: self.peak.to_string(),
                reason: "A_t must be finite and positive",
            });
        }
        if !(self.radius.is_finite() && self.radius >= 1.0) {
            return Err(ForageError::InvalidParameter {
                name: "field.radius",
                value: self.radius.to_string(),
                reason: "R_t must be finite and at least 1",
            });
        }
        Ok(())
    }

    /// The density one target produces at distance `d` (eq. 1).
    ///
    /// ```
    /// use somkit_forage::FieldParams;
    /// let f = FieldParams::default();
    /// assert_eq!(f.density(0.0), 50.0);
    /// assert_eq!(f.density(1.0), 50.0);
    /// assert_eq!(f.density(2.0), 25.0);
    /// assert_eq!(f.density(10.0), 0.0);
    /// ```
    pub fn density(&self, d: f64) -> f64 {
        if d <= 1.0 {
            self.peak
        } else if d < self.radius || (self.edge == FieldEdge::Closed && d <= self.radius) {
            self.peak / d
        } else {
            0.0
        }
    }

    /// The superposed field of `targets` at `p` (the slow, obviously correct form).
    pub fn superposed(&self, targets: impl IntoIterator<Item = Cell>, p: Cell) -> f64 {
        targets
            .into_iter()
            .map(|t| self.density(t.distance(p)))
            .sum()
    }
}

/// The superposed field of the targets not yet found, at every cell of the workspace.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldMap {
    ws: Workspace,
    params: FieldParams,
    values: Vec<f64>,
}

impl FieldMap {
    /// The field of `targets` over `ws`.
    pub fn new(ws: Workspace, params: FieldParams, targets: &[Cell]) -> Self {
        let mut map = FieldMap {
            ws,
            params,
            values: vec![0.0; ws.cells()],
        };
        map.recompute(targets);
        map
    }

    /// Recomputes the sum for a new set of targets (after one was found).
    pub fn recompute(&mut self, targets: &[Cell]) {
        self.values.fill(0.0);
        let reach = self.params.radius.ceil() as i32;
        for &t in targets {
            let (x0, x1) = ((t.x - reach).max(0), (t.x + reach).min(self.ws.width()));
            let (y0, y1) = ((t.y - reach).max(0), (t.y + reach).min(self.ws.height()));
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let c = Cell::new(x, y);
                    let i = self.ws.index(c);
                    self.values[i] += self.params.density(t.distance(c));
                }
            }
        }
    }

    /// The field at a cell; 0 outside the workspace (nothing is sensed there).
    pub fn at(&self, c: Cell) -> f64 {
        if self.ws.contains(c) {
            self.values[self.ws.index(c)]
        } else {
            0.0
        }
    }

    /// The parameters.
    pub fn params(&self) -> &FieldParams {
        &self.params
    }
}
