//! Planners that assign targets with the toolkit's assignment solvers, and follow the plan
//! on the grid with A* around the obstacles the team knows of.
//!
//! - [`Oracle`] is given the true target cells at step 0: what knowing the targets is
//!   worth. It plans once, and again only when a robot breaks down.
//! - [`Sensed`] (explore-then-assign) knows a target once it lies closer than the detection
//!   radius r_d to a working robot (by default R_t: once its field can be sensed). Robots
//!   with nothing assigned explore (by the sweep or by FCGA); every time a target becomes
//!   known or is found, or a robot breaks down, the known open targets are assigned again
//!   from the robots' current cells.
//!
//! Either planner uses an [`Assigner`]: the SOM ([`AssignerKind::Som`]) or, as a reference,
//! the exact optimum ([`AssignerKind::Exact`]). Plans are made in the plane (Euclidean
//! distances between cell centres) and followed on the grid. With [`SomModel::Auto`] the
//! SOM is the K-neuron model of Zhu & Yang (2006) when there are at least as many robots as
//! targets (it gives each robot one target; where it sends two robots to one target, the
//! nearer keeps it and the other is free), and the K·M-neuron model, whose robots may serve
//! several targets in turn, otherwise. The exact reference is the bottleneck assignment
//! when each robot takes at most one target, and the min-max routing optimum by enumeration
//! otherwise, with the routing heuristic once the enumeration would pass
//! [`AssignerParams::exact_limit`] (counted in [`Diagnostics::heuristic_plans`]).

use std::collections::VecDeque;

use somkit_assign::instance::Instance;
use somkit_assign::plan::{Problem, Regime};
use somkit_assign::routing::{self, Objective};
use somkit_assign::simulate::{BaselinePlanner, Planner, SomPlanner};
use somkit_assign::som::{KNeuronParams, KNeuronSom, KmNeuronParams};
use somkit_assign::{AssignError, Point};

use super::{Genetic, Sweep};
use crate::error::{ForageError, Result};
use crate::grid::{Cell, Dir8};
use crate::path::first_move;
use crate::world::{Diagnostics, Observation, Policy};

/// Which SOM assigns the targets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum SomModel {
    /// The K-neuron SOM when robots ≥ targets, the K·M-neuron SOM otherwise (default).
    #[default]
    Auto,
    /// The K-neuron SOM (an error when there are fewer robots than targets).
    KNeuron,
    /// The K·M-neuron SOM with workload balance.
    KmNeuron,
}

/// The SOM or the exact reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AssignerKind {
    /// A self-organizing map.
    Som,
    /// The exact optimum (the routing heuristic past the enumeration limit).
    Exact,
}

/// Parameters of an [`Assigner`].
#[derive(Debug, Clone, PartialEq)]
pub struct AssignerParams {
    /// Which SOM (default automatic).
    pub model: SomModel,
    /// The K-neuron SOM's parameters (the toolkit's defaults).
    pub kneuron: KNeuronParams,
    /// The K·M-neuron SOM's parameters (the toolkit's defaults).
    pub kmneuron: KmNeuronParams,
    /// What the exact reference minimises (default the longest route: the search time).
    pub objective: Objective,
    /// The most plans the exact routing enumeration may look at (default 10^6).
    pub exact_limit: u128,
}

impl Default for AssignerParams {
    fn default() -> Self {
        AssignerParams {
            model: SomModel::Auto,
            kneuron: KNeuronParams::default(),
            kmneuron: KmNeuronParams::default(),
            objective: Objective::MinMax,
            exact_limit: 1_000_000,
        }
    }
}

impl AssignerParams {
    /// Checks the SOMs' parameters.
    pub fn check(&self) -> Result<()> {
        self.kneuron.check()?;
        self.kmneuron.check()?;
        Ok(())
    }
}

/// Assigns known targets to working robots.
#[derive(Debug)]
pub struct Assigner {
    kind: AssignerKind,
    params: AssignerParams,
    seed: u64,
    calls: u64,
    kmneuron: SomPlanner,
}

fn point(c: Cell) -> Point {
    Point::new(f64::from(c.x), f64::from(c.y))
}

impl Assigner {
    /// An assigner; `seed` fixes the SOMs' presentation orders (plan c uses seed + c).
    pub fn new(kind: AssignerKind, params: AssignerParams, seed: u64) -> Result<Self> {
        params.check()?;
        let kmneuron = SomPlanner::new(params.kmneuron.clone().with_seed(seed))?;
        Ok(Assigner {
            kind,
            params,
            seed,
            calls: 0,
            kmneuron,
        })
    }

    /// A name for tables.
    pub fn name(&self) -> &'static str {
        match self.kind {
            AssignerKind::Som => "SOM",
            AssignerKind::Exact => "Exact",
        }
    }

    /// Routes (target ids in visiting order), one per robot given.
    pub fn plan(
        &mut self,
        robots: &[(usize, Cell)],
        targets: &[(usize, Cell)],
        diagnostics: &mut Diagnostics,
    ) -> Result<Vec<Vec<usize>>> {
        if targets.is_empty() || robots.is_empty() {
            return Ok(vec![Vec::new(); robots.len()]);
        }
        diagnostics.plans += 1;
        let (k, m) = (robots.len(), targets.len());
        let problem = Problem::new(
            robots.iter().map(|r| point(r.1)).collect(),
            targets.iter().map(|t| point(t.1)).collect(),
            vec![1; m],
            Regime::for_counts(k, m as u128),
        )?
        .with_ids(
            robots.iter().map(|r| r.0).collect(),
            targets.iter().map(|t| t.0).collect(),
        )?;
        let local = match (self.kind, self.resolve(k, m)?) {
            (AssignerKind::Som, SomModel::KNeuron) => self.kneuron(&problem)?,
            (AssignerKind::Som, _) => self.kmneuron.plan(&problem)?.into_routes(),
            (AssignerKind::Exact, _) => self.exact(&problem, diagnostics)?,
        };
        self.calls += 1;
        Ok(local
            .into_iter()
            .map(|route| route.into_iter().map(|j| targets[j].0).collect())
            .collect())
    }

    fn resolve(&self, k: usize, m: usize) -> Result<SomModel> {
        match self.params.model {
            SomModel::Auto if k >= m => Ok(SomModel::KNeuron),
            SomModel::Auto => Ok(SomModel::KmNeuron),
            SomModel::KNeuron if k < m && self.kind == AssignerKind::Som => {
                Err(ForageError::KNeuronCannotCover {
                    robots: k,
                    targets: m,
                })
            }
            model => Ok(model),
        }
    }

    /// The K-neuron SOM; a target given to several robots stays with the nearest.
    fn kneuron(&self, p: &Problem) -> Result<Vec<Vec<usize>>> {
        let inst = Instance::new(p.robots().to_vec(), p.targets().to_vec())?;
        let seed = self.seed.wrapping_add(self.calls);
        let som = KNeuronSom::new(self.params.kneuron.clone().with_seed(seed))?;
        let assignment = som.solve(&inst)?.assignment;
        let mut keeper: Vec<Option<usize>> = vec![None; p.num_targets()];
        for i in 0..p.num_robots() {
            let j = assignment.target_of(i);
            let nearer = keeper[j].is_none_or(|o| p.robot_distance(i, j) < p.robot_distance(o, j));
            if nearer {
                keeper[j] = Some(i);
            }
        }
        let mut routes = vec![Vec::new(); p.num_robots()];
        for (j, i) in keeper.iter().enumerate() {
            if let Some(i) = i {
                routes[*i].push(j);
            }
        }
        Ok(routes)
    }

    fn exact(&self, p: &Problem, diagnostics: &mut Diagnostics) -> Result<Vec<Vec<usize>>> {
        let objective = self.params.objective;
        if p.regime() == Regime::Assignment {
            return Ok(BaselinePlanner::new(objective).plan(p)?.into_routes());
        }
        match routing::exact::solve(p, objective, self.params.exact_limit) {
            Ok(best) => Ok(best.plan.into_routes()),
            Err(AssignError::TooLargeForEnumeration { .. }) => {
                diagnostics.heuristic_plans += 1;
                Ok(routing::solve(p, objective)?.plan.into_routes())
            }
            Err(e) => Err(e.into()),
        }
    }
}

/// Routes for the robots, followed on the grid.
#[derive(Debug, Clone, Default)]
struct Routes {
    routes: Vec<VecDeque<usize>>,
}

impl Routes {
    fn set(&mut self, robots: usize, planned: &[usize], routes: Vec<Vec<usize>>) {
        self.routes = vec![VecDeque::new(); robots];
        for (&i, r) in planned.iter().zip(routes) {
            self.routes[i] = r.into();
        }
    }

    /// Robot i's move towards its next open target, or `None` when it has none.
    fn move_of(&mut self, obs: &Observation<'_>, targets: &[Cell], i: usize) -> Option<Dir8> {
        let route = self.routes.get_mut(i)?;
        let blocked = |c: Cell| obs.blocked(c);
        while let Some(&j) = route.front() {
            if obs.is_found(j) {
                route.pop_front();
                continue;
            }
            match first_move(&obs.workspace(), &blocked, obs.robots()[i], targets[j]) {
                Some(d) => return Some(d),
                None => {
                    route.pop_front();
                }
            }
        }
        None
    }

    fn is_idle(&self, i: usize) -> bool {
        self.routes.get(i).is_none_or(VecDeque::is_empty)
    }
}

/// The oracle: the true targets assigned at step 0.
#[derive(Debug)]
pub struct Oracle {
    assigner: Assigner,
    targets: Vec<Cell>,
    routes: Routes,
    planned_for: Option<Vec<usize>>,
    diagnostics: Diagnostics,
}

impl Oracle {
    /// An oracle given the true target cells.
    pub fn new(assigner: Assigner, targets: &[Cell]) -> Self {
        Oracle {
            assigner,
            targets: targets.to_vec(),
            routes: Routes::default(),
            planned_for: None,
            diagnostics: Diagnostics::default(),
        }
    }
}

impl Policy for Oracle {
    fn name(&self) -> String {
        format!("{} (oracle)", self.assigner.name())
    }

    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        let working = obs.working();
        if self.planned_for.as_ref() != Some(&working) {
            let robots: Vec<(usize, Cell)> =
                working.iter().map(|&i| (i, obs.robots()[i])).collect();
            let open: Vec<(usize, Cell)> = (0..self.targets.len())
                .filter(|&j| !obs.is_found(j))
                .map(|j| (j, self.targets[j]))
                .collect();
            let routes = self.assigner.plan(&robots, &open, &mut self.diagnostics)?;
            self.routes.set(obs.num_robots(), &working, routes);
            self.planned_for = Some(working.clone());
        }
        let mut moves = vec![None; obs.num_robots()];
        for &i in &working {
            moves[i] = self.routes.move_of(obs, &self.targets, i);
        }
        Ok(moves)
    }

    fn diagnostics(&self) -> Diagnostics {
        self.diagnostics.clone()
    }
}

/// How robots with nothing assigned explore.
#[derive(Debug, Clone)]
pub enum Explorer {
    /// The lawn-mower sweep.
    Sweep(Sweep),
    /// FCGA (or PCGA) over every working robot; only the free robots' genes are used.
    Genetic(Box<Genetic>),
}

/// Explore-then-assign: targets assigned as they are sensed.
#[derive(Debug)]
pub struct Sensed {
    assigner: Assigner,
    explorer: Explorer,
    detect_radius: f64,
    known: Vec<Cell>,
    is_known: Vec<bool>,
    routes: Routes,
    planned: Option<(Vec<usize>, Vec<usize>)>,
    diagnostics: Diagnostics,
}

impl Sensed {
    /// A planner for `targets` targets that detects them closer than `detect_radius`.
    pub fn new(
        assigner: Assigner,
        explorer: Explorer,
        targets: usize,
        detect_radius: f64,
    ) -> Result<Self> {
        if !(detect_radius.is_finite() && detect_radius > 0.0) {
            return Err(ForageError::InvalidParameter {
                name: "detect_radius",
                value: detect_radius.to_string(),
                reason: "must be finite and positive",
            });
        }
        Ok(Sensed {
            assigner,
            explorer,
            detect_radius,
            known: vec![Cell::new(0, 0); targets],
            is_known: vec![false; targets],
            routes: Routes::default(),
            planned: None,
            diagnostics: Diagnostics::default(),
        })
    }

    fn replan(
        &mut self,
        obs: &Observation<'_>,
        working: Vec<usize>,
        open: Vec<usize>,
    ) -> Result<()> {
        let robots: Vec<(usize, Cell)> = working.iter().map(|&i| (i, obs.robots()[i])).collect();
        let targets: Vec<(usize, Cell)> = open.iter().map(|&j| (j, self.known[j])).collect();
        let routes = self
            .assigner
            .plan(&robots, &targets, &mut self.diagnostics)?;
        self.routes.set(obs.num_robots(), &working, routes);
        self.planned = Some((working, open));
        Ok(())
    }

    fn explore(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        match &mut self.explorer {
            Explorer::Sweep(s) => {
                s.observe(obs);
                let mut moves = vec![None; obs.num_robots()];
                for i in obs.working() {
                    if self.routes.is_idle(i) {
                        moves[i] = s.move_of(obs, i);
                    }
                }
                Ok(moves)
            }
            Explorer::Genetic(g) => g.moves(obs),
        }
    }
}

impl Policy for Sensed {
    fn name(&self) -> String {
        let how = match self.explorer {
            Explorer::Sweep(_) => "sweep",
            Explorer::Genetic(_) => "FCGA",
        };
        format!("{} (sensed, {how})", self.assigner.name())
    }

    fn moves(&mut self, obs: &Observation<'_>) -> Result<Vec<Option<Dir8>>> {
        for (j, c) in obs.detect(self.detect_radius) {
            self.known[j] = c;
            self.is_known[j] = true;
        }
        let working = obs.working();
        let open: Vec<usize> = (0..self.known.len())
            .filter(|&j| self.is_known[j] && !obs.is_found(j))
            .collect();
        if self.planned.as_ref() != Some(&(working.clone(), open.clone())) {
            self.replan(obs, working.clone(), open)?;
        }
        let mut moves = self.explore(obs)?;
        let (routes, known) = (&mut self.routes, &self.known);
        for &i in &working {
            if !routes.is_idle(i) {
                moves[i] = routes.move_of(obs, known, i).or(moves[i]);
            }
        }
        Ok(moves)
    }

    fn diagnostics(&self) -> Diagnostics {
        let mut d = self.diagnostics.clone();
        if let Explorer::Genetic(g) = &self.explorer {
            let e = g.diagnostics();
            d.chaos_events += e.chaos_events;
            d.ga_runs += e.ga_runs;
        }
        d
    }
}
