//! One online step's pull on every unit: sₖ = α·h(d(winner, k), σ).
//!
//! The gaussian factorises along the grid's axes, exp(−d²/2σ²) = g(Δrow)·g(Δcol), on every
//! grid of the library: hexagonal rows only shift the column offsets by a half, and a torus
//! takes each offset the shorter way round on its own axis. A step therefore needs one
//! exponential per row and one per column (two per column on hexagonal grids, for rows of
//! the winner's parity and the others), then one product per unit: O(rows + cols)
//! exponentials instead of one per unit. The mexican hat is the same product times
//! 1 − d²/σ²; the bubble and the triangle need no exponential at all.
//!
//! Steps are rounded as they always were: g in f32, h = g(Δrow)·g(Δcol) and s = α·h in f32
//! (other kernels: h in f64, then s = α·h in f32). A factor below 2⁻⁶³ counts as 0, so that
//! h is 0 or normal, and a unit whose step would be below [`STEP_FLOOR`] is left alone,
//! decided before the product so that no step is ever subnormal. That also bounds the
//! support of the gaussian and the mexican hat without a cut-off, so the units visited are
//! those of a disc, found row by row as one or two runs of consecutive units (the spans); a
//! cut-off only makes the disc smaller.

use crate::grid::{Grid, Topology, Window};
use crate::kernels::{STEP_FLOOR, WEIGHT_FLOOR};
use crate::neighbourhood::{gaussian, Kernel, Neighbourhood};

/// The steps of one update and the runs of units they live in.
#[derive(Debug, Clone)]
pub(super) struct StepWeights {
    /// Per unit: its step, 0 outside the spans (and inside them where too small).
    pub steps: Vec<f32>,
    /// Disjoint runs `first..end` of consecutive units that may have a step (adjacent runs
    /// merged).
    pub spans: Vec<(usize, usize)>,
    /// g(Δrow) by row offset.
    row_factor: Vec<f32>,
    /// g(Δcol) by column, for rows of the winner's parity (0) and the others (1).
    col_factor: [Vec<f32>; 2],
    /// Δcol² by column, likewise.
    col_sq: [Vec<f64>; 2],
    /// g by doubled column offset.
    by_offset: Vec<f32>,
    /// The grid's diameter (on a torus a scan of the units: found once, not per update).
    diameter: f64,
}

impl StepWeights {
    /// Empty steps for the units of `grid`.
    pub(super) fn new(grid: &Grid) -> Self {
        StepWeights {
            steps: vec![0.0; grid.len()],
            spans: Vec::new(),
            row_factor: vec![0.0; grid.rows() + 1],
            col_factor: [vec![0.0; grid.cols()], vec![0.0; grid.cols()]],
            col_sq: [vec![0.0; grid.cols()], vec![0.0; grid.cols()]],
            by_offset: vec![0.0; 2 * grid.cols() + 2],
            diameter: grid.diameter(),
        }
    }

    /// Sets the steps of an update with learning rate `alpha` at radius `sigma` around
    /// `winner` on `grid` (the grid of [`StepWeights::new`]). The previous steps must have
    /// been [`StepWeights::clear`]ed.
    pub(super) fn fill(
        &mut self,
        grid: &Grid,
        neighbourhood: &Neighbourhood,
        winner: usize,
        alpha: f64,
        sigma: f64,
    ) {
        debug_assert!(self.spans.is_empty() && self.steps.len() == grid.len());
        let kernel = neighbourhood.kernel();
        let reach = reach(neighbourhood, alpha, sigma).min(self.diameter);
        let separable = matches!(kernel, Kernel::Gaussian | Kernel::MexicanHat);
        let (rc, cc) = grid.coords(winner);
        // The same slack as `Grid::for_each_within`: the exact edge is the kernel's.
        let r2 = reach * reach * (1.0 + 1e-12) + 1e-12;
        // A chord's doubled column offsets are at most 2·√r2: factors beyond are not read.
        let offsets = (2.0 * r2.sqrt()).floor() as usize + 1;
        let row_reach = (reach / grid.row_height_sq().sqrt())
            .floor()
            .min(grid.rows() as f64);
        let mut known = 0;
        if separable {
            known = (row_reach as usize + 1).min(self.row_factor.len());
            axis_factors(
                grid.row_height_sq(),
                1.0,
                sigma,
                &mut self.row_factor[..known],
            );
        }
        self.columns(grid, (rc, cc), sigma, (separable, known), offsets);
        let shape = Shape {
            kernel,
            alpha: alpha as f32,
            threshold: STEP_FLOOR / alpha,
            threshold32: at_least(STEP_FLOOR / alpha),
            sigma,
            s2: sigma * sigma,
            cut2: neighbourhood.cutoff().map(|c| {
                let r = c * sigma;
                r * r
            }),
        };
        let rows = Window::new(rc, row_reach as usize, grid.rows(), grid.is_toroidal());
        for r in rows.iter() {
            let dr = grid.row_offset(rc, r);
            let row_sq = (dr * dr) as f64 * grid.row_height_sq();
            if row_sq > r2 {
                continue;
            }
            let class = usize::from(grid.column_shift_twice(rc, r) != 0);
            let half_chord = (r2 - row_sq).sqrt();
            for (c0, c1) in chord(grid, cc, grid.column_shift_twice(rc, r), half_chord) {
                let col_sq = &self.col_sq[class];
                // Without wrapping a run's offsets fall towards its middle: trimming the
                // ends beyond the cut-off leaves only units inside it.
                let (mut c0, mut c1, inside) = (c0, c1, !grid.is_toroidal());
                if let (Some(cut2), true) = (shape.cut2, inside) {
                    while c0 < c1 && row_sq + col_sq[c0] > cut2 {
                        c0 += 1;
                    }
                    while c0 < c1 && row_sq + col_sq[c1 - 1] > cut2 {
                        c1 -= 1;
                    }
                    if c0 == c1 {
                        continue;
                    }
                }
                let first = r * grid.cols();
                let row = Row {
                    row_sq,
                    factor: self.row_factor[dr.min(grid.rows())],
                    col_factor: &self.col_factor[class][c0..c1],
                    col_sq: &col_sq[c0..c1],
                    inside,
                };
                row.steps(&shape, &mut self.steps[first + c0..first + c1]);
                // A run that starts where the last one ends extends it (whole rows).
                match self.spans.last_mut() {
                    Some(last) if last.1 == first + c0 => last.1 = first + c1,
                    _ => self.spans.push((first + c0, first + c1)),
                }
            }
        }
    }

    /// Resets the steps of the last update to 0.
    pub(super) fn clear(&mut self) {
        for (a, b) in self.spans.drain(..) {
            self.steps[a..b].fill(0.0);
        }
    }

    /// The per-column offsets (and gaussian factors, for doubled offsets below `offsets`)
    /// from column `cc` of row `rc`; the first `known` row factors are already set.
    fn columns(
        &mut self,
        grid: &Grid,
        (rc, cc): (usize, usize),
        sigma: f64,
        (separable, known): (bool, usize),
        offsets: usize,
    ) {
        let classes = if grid.topology() == Topology::Hexagonal && grid.rows() > 1 {
            2
        } else {
            1
        };
        if separable {
            // Doubled offsets k: (k/2)²; only even ones occur on rectangular grids.
            let stride = if classes == 2 { 1 } else { 2 };
            let n = offsets.min(self.by_offset.len());
            // Rows of height 1: the doubled offset 2k is k, whose factor the rows computed
            // with the same operations (k·k·1 = (2k·½)²·1), so it is copied, not recomputed.
            let mut from = 0;
            if classes == 1 && grid.row_height_sq() == 1.0 {
                from = (2 * known).min(n);
                for k in (0..from).step_by(2) {
                    self.by_offset[k] = self.row_factor[k / 2];
                }
            }
            axis_factors_strided(1.0, 0.5, sigma, (from, stride), &mut self.by_offset[..n]);
        }
        for class in 0..classes {
            // A row of this class: the winner's own, or one next to it.
            let rb = match class {
                0 => rc,
                _ if rc + 1 < grid.rows() => rc + 1,
                _ => rc - 1,
            };
            for c in 0..grid.cols() {
                let twice = grid.column_offset_twice(rc, cc, rb, c);
                let dc = twice as f64 / 2.0;
                self.col_sq[class][c] = dc * dc;
                if separable {
                    self.col_factor[class][c] = self.by_offset[twice];
                }
            }
        }
    }
}

/// What a unit's step depends on besides its distance.
struct Shape {
    kernel: Kernel,
    /// α, rounded to f32 as the steps are.
    alpha: f32,
    /// |h| below this gives a step below [`STEP_FLOOR`]: STEP_FLOOR / α.
    threshold: f64,
    /// The smallest f32 not below `threshold`: for an f32 h, h < threshold32 exactly when
    /// h < threshold, so the gaussian's loop can stay in f32 (and vectorise).
    threshold32: f32,
    sigma: f64,
    s2: f64,
    cut2: Option<f64>,
}

/// One run of a row: the row's part of d² and factor, the columns' parts.
struct Row<'a> {
    row_sq: f64,
    factor: f32,
    col_factor: &'a [f32],
    col_sq: &'a [f64],
    /// Every unit of the run is inside the cut-off (if any).
    inside: bool,
}

impl Row<'_> {
    /// Writes the steps of the run's units (loops without branches, one per kernel).
    fn steps(&self, shape: &Shape, out: &mut [f32]) {
        let cut2 = shape.cut2.unwrap_or(f64::INFINITY);
        let rs = self.row_sq;
        let step = |h: f64| {
            if h.abs() < shape.threshold {
                0.0
            } else {
                shape.alpha * h as f32
            }
        };
        let columns = self.col_factor.iter().zip(self.col_sq);
        match shape.kernel {
            // Both factors are 0 or at least 2⁻⁶³: the product is 0 or normal.
            Kernel::Gaussian if shape.cut2.is_none() || self.inside => {
                let (a, t, f) = (shape.alpha, shape.threshold32, self.factor);
                for (o, g) in out.iter_mut().zip(self.col_factor) {
                    let h = f * g;
                    *o = if h < t { 0.0 } else { a * h };
                }
            }
            Kernel::Gaussian => {
                let (a, t, f) = (shape.alpha, shape.threshold32, self.factor);
                for (o, (g, q)) in out.iter_mut().zip(columns) {
                    let h = if rs + q > cut2 { 0.0 } else { f * g };
                    *o = if h < t { 0.0 } else { a * h };
                }
            }
            Kernel::MexicanHat => {
                let a = self.factor as f64;
                for (o, (g, q)) in out.iter_mut().zip(columns) {
                    let d2 = rs + q;
                    let bump = (1.0 - d2 / shape.s2) * (a * *g as f64);
                    *o = step(if d2 > cut2 { 0.0 } else { bump });
                }
            }
            Kernel::Bubble => {
                for (o, q) in out.iter_mut().zip(self.col_sq) {
                    let d2 = rs + q;
                    *o = step(if d2 <= shape.s2 && d2 <= cut2 {
                        1.0
                    } else {
                        0.0
                    });
                }
            }
            Kernel::Triangle => {
                for (o, q) in out.iter_mut().zip(self.col_sq) {
                    let d2 = rs + q;
                    let ramp = (1.0 - d2.sqrt() / shape.sigma).max(0.0);
                    *o = step(if d2 > cut2 { 0.0 } else { ramp });
                }
            }
        }
    }
}

/// The smallest f32 that is not below `t` (+∞ above the largest f32).
fn at_least(t: f64) -> f32 {
    let r = t as f32;
    if (r as f64) < t {
        r.next_up()
    } else {
        r
    }
}

/// `out[k]` = exp(−(k·unit)²·scale / (2σ²)) as f32, as the separable gaussian always
/// computed it; 0 where below 2⁻⁶³, so that a product of two is 0 or normal.
fn axis_factors(scale: f64, unit: f64, sigma: f64, out: &mut [f32]) {
    axis_factors_strided(scale, unit, sigma, (0, 1), out);
}

/// [`axis_factors`] for `k` = `from`, `from + stride`, … only (the others are left as they
/// are).
fn axis_factors_strided(
    scale: f64,
    unit: f64,
    sigma: f64,
    (from, stride): (usize, usize),
    out: &mut [f32],
) {
    for (k, slot) in out.iter_mut().enumerate().skip(from).step_by(stride) {
        let d = k as f64 * unit;
        let g = gaussian(d * d * scale / (2.0 * sigma * sigma)) as f32;
        *slot = if g < WEIGHT_FLOOR { 0.0 } else { g };
    }
}

/// The runs of columns of a row within `half_chord` of column `cc` (the row shifted by
/// `shift`/2 relative to the winner's), as one or two ranges `c0..c1`.
fn chord(
    grid: &Grid,
    cc: usize,
    shift: isize,
    half_chord: f64,
) -> impl Iterator<Item = (usize, usize)> {
    let cols = grid.cols() as isize;
    // |2(c − cc) + shift| ≤ 2·half_chord.
    let lo = ((-2.0 * half_chord - shift as f64) / 2.0).ceil() as isize;
    let hi = ((2.0 * half_chord - shift as f64) / 2.0).floor() as isize;
    let (lo, hi) = (cc as isize + lo.max(-cols), cc as isize + hi.min(cols));
    let mut runs = [(0usize, 0usize); 2];
    if grid.is_toroidal() {
        if hi - lo + 1 >= cols {
            runs[0] = (0, cols as usize);
        } else if lo < 0 {
            runs = [
                (0, (hi + 1) as usize),
                ((lo + cols) as usize, cols as usize),
            ];
        } else if hi >= cols {
            runs = [(0, (hi + 1 - cols) as usize), (lo as usize, cols as usize)];
        } else {
            runs[0] = (lo as usize, (hi + 1) as usize);
        }
    } else {
        let (lo, hi) = (lo.max(0), hi.min(cols - 1));
        if lo <= hi {
            runs[0] = (lo as usize, (hi + 1) as usize);
        }
    }
    runs.into_iter().filter(|(a, b)| a < b)
}

/// The distance beyond which no unit gets a step: the kernel's support, and for the
/// gaussian and the mexican hat where α·|h| falls below [`STEP_FLOOR`].
fn reach(neighbourhood: &Neighbourhood, alpha: f64, sigma: f64) -> f64 {
    let support = neighbourhood.support_radius(sigma);
    let margin = (alpha.abs() / STEP_FLOOR).ln();
    if margin <= 0.0 {
        return 0.0;
    }
    let u = match neighbourhood.kernel() {
        // α·e^(−u/2) < floor beyond u = 2·margin (u = d²/σ²).
        Kernel::Gaussian => 2.0 * margin,
        // |α(1 − u)e^(−u/2)| ≤ α(1 + u)e^(−u/2): its fixed point u = 2(margin + ln(1 + u)).
        Kernel::MexicanHat => {
            let mut u = 2.0 * margin;
            for _ in 0..16 {
                u = 2.0 * (margin + (1.0 + u).ln());
            }
            u
        }
        Kernel::Bubble | Kernel::Triangle => return support,
    };
    support.min(sigma * u.sqrt() * (1.0 + 1e-9))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_f32_threshold_decides_as_the_f64_one() {
        let mut t = 1.0e-30f64;
        while t < 1.0e30 {
            let up = at_least(t);
            let h = t as f32;
            for h in [
                h.next_down(),
                h,
                h.next_up(),
                up.next_down(),
                up,
                up.next_up(),
            ] {
                assert_eq!((h as f64) < t, h < up, "t = {t:e}, h = {h:e}");
            }
            t *= 1.37;
        }
        assert_eq!(at_least(f64::MAX), f32::INFINITY);
        assert_eq!(at_least(0.5), 0.5);
    }

    fn grids() -> Vec<Grid> {
        vec![
            Grid::rectangular(7, 9).unwrap(),
            Grid::rectangular(6, 5).unwrap().into_toroidal().unwrap(),
            Grid::hexagonal(7, 6).unwrap(),
            Grid::hexagonal(6, 7).unwrap().into_toroidal().unwrap(),
            Grid::line(11).unwrap(),
            Grid::rectangular(1, 1).unwrap(),
        ]
    }

    /// Every step against α·h(d) straight from the kernel, for every kernel, with and
    /// without a cut-off, on every kind of grid.
    #[test]
    fn steps_match_the_kernel_definition() {
        for grid in grids() {
            let mut steps = StepWeights::new(&grid);
            for kernel in [
                Kernel::Gaussian,
                Kernel::MexicanHat,
                Kernel::Bubble,
                Kernel::Triangle,
            ] {
                for cutoff in [None, Some(1.5), Some(0.7)] {
                    let mut h = Neighbourhood::new(kernel);
                    if let Some(c) = cutoff {
                        h = h.with_cutoff(c).unwrap();
                    }
                    for (alpha, sigma) in [(0.5, 1.3), (0.05, 0.4), (1.0, 4.0), (0.3, 1e-6)] {
                        for winner in 0..grid.len() {
                            steps.fill(&grid, &h, winner, alpha, sigma);
                            let mut in_span = vec![false; grid.len()];
                            for &(a, b) in &steps.spans {
                                for (k, seen) in in_span.iter_mut().enumerate().take(b).skip(a) {
                                    assert!(!*seen, "unit {k} in two spans");
                                    *seen = true;
                                }
                            }
                            for (k, &in_span) in in_span.iter().enumerate() {
                                let d2 = grid.squared_distance(winner, k);
                                let want = alpha * h.weight_sq(d2, sigma);
                                let got = steps.steps[k] as f64;
                                let what = format!("{grid:?} {kernel:?} {cutoff:?} σ {sigma} winner {winner} unit {k}");
                                if want.abs() >= 2.0 * STEP_FLOOR {
                                    assert!(in_span, "{what}: not visited");
                                    assert!(
                                        (got - want).abs() <= 1e-6 * want.abs(),
                                        "{what}: {got} vs {want}"
                                    );
                                } else {
                                    assert!(
                                        got.abs() <= 2.0 * STEP_FLOOR,
                                        "{what}: {got} vs {want}"
                                    );
                                }
                            }
                            steps.clear();
                            assert!(steps.steps.iter().all(|&s| s == 0.0));
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_cutoff_visits_fewer_units() {
        let grid = Grid::rectangular(40, 40).unwrap();
        let mut steps = StepWeights::new(&grid);
        let count = |steps: &StepWeights| steps.spans.iter().map(|(a, b)| b - a).sum::<usize>();
        let exact = Neighbourhood::new(Kernel::Gaussian);
        steps.fill(&grid, &exact, 820, 0.5, 2.0);
        let all = count(&steps);
        steps.clear();
        steps.fill(&grid, &exact.with_cutoff(3.0).unwrap(), 820, 0.5, 2.0);
        let cut = count(&steps);
        steps.clear();
        // The disc of radius 3σ = 6: about π·36 units.
        assert!(cut < 130 && cut > 100, "{cut}");
        // Without a cut-off the steps stop where α·h < 2⁻⁶²: 9.2σ, about π·18.4² units.
        assert!(all > 1000 && all < 1100, "{all}");
    }

    #[test]
    fn axis_factors_are_the_gaussian_in_f32() {
        let mut out = vec![0f32; 60];
        axis_factors(1.0, 1.0, 2.0, &mut out);
        for (k, g) in out.iter().enumerate() {
            let d = k as f64;
            let want = (-(d * d) / (2.0 * 2.0 * 2.0)).exp() as f32;
            if want < WEIGHT_FLOOR {
                assert_eq!(*g, 0.0, "{k}");
            } else {
                assert_eq!(*g, want, "{k}");
            }
        }
        assert!(out.iter().all(|g| *g == 0.0 || (g * g).is_normal()));
    }
}
