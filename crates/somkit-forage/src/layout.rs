//! Seeded scenario generation (reconstruction R14) and the seed streams of an experiment.
//!
//! Fixed items take their cells first. Then targets, obstacles and robots are drawn in that
//! order, uniformly from the cells still free: no two items share a cell and no robot
//! starts on a target. Robots placed together ([`Placement::AllAt`]) share their cell, as
//! in the paper's experiment 4.3. Breakdowns pick distinct robots uniformly.
//!
//! Every random decision of repetition r of an experiment with seed s comes from a stream
//! derived from (s, r, purpose): the layout from one, each method from its own, so every
//! method sees the same layout in repetition r and a method's draws do not depend on which
//! other methods run, nor on the thread that runs it.

use rand::seq::index::sample;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::{ForageError, Result};
use crate::field::FieldParams;
use crate::grid::{Cell, Districts, Workspace};
use crate::scenario::{sweep_cap, Breakdown, Scenario, ScenarioSpec};

/// Where a kind of item goes.
#[derive(Debug, Clone, PartialEq)]
pub enum Placement {
    /// This many, drawn uniformly from the free cells.
    Random(usize),
    /// These cells.
    Fixed(Vec<Cell>),
    /// This many robots sharing one cell.
    AllAt(Cell, usize),
}

impl Placement {
    fn count(&self) -> usize {
        match self {
            Placement::Random(n) | Placement::AllAt(_, n) => *n,
            Placement::Fixed(c) => c.len(),
        }
    }
}

/// The step cap of generated scenarios.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CapRule {
    /// ⌈cells / robots⌉, the team's exhaustive-sweep time (217 for 651 cells and 3 robots).
    Sweep,
    /// A fixed cap (the paper keeps 217 in experiment 4.4 with 6 robots).
    Fixed(usize),
}

/// A recipe for random scenarios.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// A label.
    pub name: String,
    /// The workspace.
    pub workspace: Workspace,
    /// Robot starts.
    pub robots: Placement,
    /// Targets.
    pub targets: Placement,
    /// Obstacles.
    pub obstacles: Placement,
    /// Breakdown steps: one distinct, uniformly chosen robot breaks down after each.
    pub breakdowns_after: Vec<usize>,
    /// The cap.
    pub cap: CapRule,
    /// The districts.
    pub districts: Districts,
    /// The field.
    pub field: FieldParams,
}

impl Layout {
    /// The scenario of repetition `rep` under experiment seed `seed`.
    pub fn generate(&self, seed: u64, rep: u64) -> Result<Scenario> {
        let mut rng = ChaCha8Rng::seed_from_u64(stream_seed(seed, rep, Stream::Layout));
        let ws = self.workspace;
        let mut free = vec![true; ws.cells()];
        let fixed = |p: &Placement, free: &mut Vec<bool>| -> Vec<Cell> {
            match p {
                Placement::Fixed(cells) => {
                    for &c in cells {
                        free[ws.index(c)] = false;
                    }
                    cells.clone()
                }
                Placement::AllAt(c, n) => {
                    free[ws.index(*c)] = false;
                    vec![*c; *n]
                }
                Placement::Random(_) => Vec::new(),
            }
        };
        let mut targets = fixed(&self.targets, &mut free);
        let mut obstacles = fixed(&self.obstacles, &mut free);
        let mut robots = fixed(&self.robots, &mut free);
        let wanted = [&self.targets, &self.obstacles, &self.robots]
            .iter()
            .map(|p| p.count())
            .sum::<usize>();
        if wanted > ws.cells() {
            return Err(ForageError::LayoutTooDense {
                cells: ws.cells(),
                items: wanted,
            });
        }
        for (p, out) in [
            (&self.targets, &mut targets),
            (&self.obstacles, &mut obstacles),
            (&self.robots, &mut robots),
        ] {
            if let Placement::Random(n) = p {
                out.extend(draw(&ws, &mut free, *n, &mut rng)?);
            }
        }
        let n = robots.len();
        let chosen = sample(&mut rng, n, self.breakdowns_after.len().min(n));
        let breakdowns = chosen
            .iter()
            .zip(&self.breakdowns_after)
            .map(|(robot, &after)| Breakdown { robot, after })
            .collect();
        let raw = |v: &[Cell]| v.iter().map(|c| [i64::from(c.x), i64::from(c.y)]).collect();
        Scenario::new(ScenarioSpec {
            name: Some(format!("{} #{rep}", self.name)),
            width: i64::from(ws.width()),
            height: i64::from(ws.height()),
            robots: raw(&robots),
            targets: raw(&targets),
            obstacles: raw(&obstacles),
            breakdowns,
            max_steps: Some(match self.cap {
                CapRule::Sweep => sweep_cap(&ws, n),
                CapRule::Fixed(c) => c,
            }),
            districts: self.districts,
            field: self.field,
        })
    }
}

fn draw(ws: &Workspace, free: &mut [bool], n: usize, rng: &mut ChaCha8Rng) -> Result<Vec<Cell>> {
    let open: Vec<usize> = (0..free.len()).filter(|&i| free[i]).collect();
    if n > open.len() {
        return Err(ForageError::LayoutTooDense {
            cells: ws.cells(),
            items: n + (free.len() - open.len()),
        });
    }
    Ok(sample(rng, open.len(), n)
        .iter()
        .map(|k| {
            free[open[k]] = false;
            ws.cell(open[k])
        })
        .collect())
}

/// What a seed stream is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stream {
    /// The layout of a repetition.
    Layout,
    /// A method's own decisions (by its index in [`crate::Method::ALL`]).
    Method(u64),
}

/// The seed of one stream: SplitMix64 over (seed, repetition, purpose).
pub fn stream_seed(seed: u64, rep: u64, stream: Stream) -> u64 {
    let purpose = match stream {
        Stream::Layout => 0,
        Stream::Method(m) => 1 + m,
    };
    let mut z = seed;
    for v in [rep, purpose] {
        z = splitmix(z ^ splitmix(v.wrapping_add(0x9E37_79B9_7F4A_7C15)));
    }
    z
}

fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
