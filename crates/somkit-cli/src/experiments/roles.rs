//! Role assignment with heterogeneous robots (Yang et al. 2007, `somkit_assign::roles`):
//! the methods compared on seeded random instances and on the robot-soccer scenario, and
//! the first instance of every set solved by each method and drawn. Shared by
//! `somkit roles` and `somkit reproduce`.
//!
//! Instance s of a set (s = 0, 1, …) has the seed `seed · 2³² + s`, for every size and for
//! the soccer scenario alike, so a seed fixes every table.

use anyhow::{Context, Result};
use serde::Serialize;
use somkit_assign::roles::generate::RoleGenerator;
use somkit_assign::roles::soccer::{self, Phase};
use somkit_assign::roles::{
    compare, Benefit, CompareSettings, RoleComparison, RoleInstance, RoleMethod, Unqualified,
};
use somkit_assign::Point;
use somkit_viz::{draw_field, FieldLine, FieldMark, FieldOptions, FieldScene, LineKind, MarkKind};

use crate::output::OutDir;
use crate::progress::Progress;
use crate::table::{num, Table};

/// Side of the square of the random instances.
const SIDE: f64 = 1.0;

/// What a role-assignment run compares.
#[derive(Debug, Clone, Serialize)]
pub struct RolesPlan {
    /// (robots, tasks) of each random set.
    pub sizes: Vec<(usize, usize)>,
    /// Instances per set.
    pub instances: usize,
    /// The unqualified-pair rules, one table each per set.
    pub rules: Vec<Unqualified>,
    /// Robots that break down in the re-assignment column.
    pub breakdowns: usize,
    /// Whether the soccer scenario is a set too.
    pub soccer: bool,
    /// Seed of every instance.
    pub seed: u64,
}

impl RolesPlan {
    fn instance_seed(&self, s: usize) -> u64 {
        (self.seed << 32).wrapping_add(s as u64)
    }
}

/// One set of instances: its label and how instance s is made.
struct Set {
    label: String,
    soccer: bool,
    generator: Option<RoleGenerator>,
}

impl Set {
    fn instance(&self, seed: u64) -> somkit_assign::Result<(RoleInstance, Option<(Point, Phase)>)> {
        Ok(match &self.generator {
            Some(g) => (g.generate(seed)?, None),
            None => {
                let (inst, ball, phase) = soccer::random_situation(seed)?;
                (inst, Some((ball, phase)))
            }
        })
    }

    fn benefit(&self) -> Benefit<'static> {
        if self.soccer {
            Benefit {
                qualification: soccer::qualification(),
                ..Benefit::default()
            }
        } else {
            Benefit::default()
        }
    }
}

fn sets(plan: &RolesPlan) -> Vec<Set> {
    let mut out: Vec<Set> = plan
        .sizes
        .iter()
        .map(|&(k, m)| Set {
            label: format!("random {k} x {m}"),
            soccer: false,
            generator: Some(RoleGenerator::new(k, m).side(SIDE)),
        })
        .collect();
    if plan.soccer {
        out.push(Set {
            label: "soccer roles".into(),
            soccer: true,
            generator: None,
        });
    }
    out
}

/// One method's answer on an example instance.
#[derive(Debug, Clone, Serialize)]
pub struct ExampleSolution {
    /// The method.
    pub method: RoleMethod,
    /// Its name.
    pub name: &'static str,
    /// (robot, role) pairs.
    pub pairs: Vec<(usize, usize)>,
    /// Total benefit.
    pub benefit: f64,
    /// Unqualified robots on roles.
    pub unqualified: usize,
    /// Roles without a qualified robot.
    pub unserved: usize,
    /// Its picture.
    pub picture: String,
}

/// The first instance of a set, solved by every method.
#[derive(Debug, Clone, Serialize)]
pub struct RoleExample {
    /// The set.
    pub label: String,
    /// The instance's seed.
    pub seed: u64,
    /// The rule the methods ran under.
    pub unqualified: Unqualified,
    /// The instance.
    pub instance: RoleInstance,
    /// The ball and the phase of play (soccer only).
    pub soccer: Option<(Point, Phase)>,
    /// One answer per method.
    pub solutions: Vec<ExampleSolution>,
}

/// Everything a role-assignment run measured.
#[derive(Debug, Clone, Serialize)]
pub struct RolesResult {
    /// What was run.
    pub plan: RolesPlan,
    /// One table per rule and set.
    pub comparisons: Vec<RoleComparison>,
    /// The first instance of every set, under the first rule.
    pub examples: Vec<RoleExample>,
}

/// Runs the comparison and draws the examples into `out`.
pub fn experiment(plan: &RolesPlan, out: &OutDir, progress: &Progress) -> Result<RolesResult> {
    let sets = sets(plan);
    let mut comparisons = Vec::new();
    for &rule in &plan.rules {
        let settings = CompareSettings {
            unqualified: rule,
            breakdowns: plan.breakdowns,
            ..CompareSettings::default()
        };
        for set in &sets {
            progress.note(format!(
                "{}: {} instances, unqualified pairs {rule:?}",
                set.label, plan.instances
            ));
            let instances = (0..plan.instances).map(|s| {
                let seed = plan.instance_seed(s);
                Ok((seed, set.instance(seed)?.0))
            });
            let c = compare(&set.label, instances, &set.benefit(), &settings)
                .with_context(|| format!("comparing on {}", set.label))?;
            comparisons.push(c);
        }
    }
    let rule = plan.rules.first().copied().unwrap_or_default();
    let examples = sets
        .iter()
        .map(|set| example(plan, set, rule, out))
        .collect::<Result<_>>()?;
    Ok(RolesResult {
        plan: plan.clone(),
        comparisons,
        examples,
    })
}

fn example(plan: &RolesPlan, set: &Set, rule: Unqualified, out: &OutDir) -> Result<RoleExample> {
    let seed = plan.instance_seed(0);
    let (inst, soccer) = set.instance(seed)?;
    let b = set.benefit().matrix(&inst)?;
    let som = CompareSettings::default().som;
    let stem = set.label.replace(' ', "_");
    let mut solutions = Vec::new();
    for method in RoleMethod::ALL {
        let a = method.assign(&inst, &b, rule, &som, seed)?;
        let pairs: Vec<(usize, usize)> = a.pairs().collect();
        let qualified: Vec<bool> = pairs.iter().map(|&(i, j)| b.qualified(i, j)).collect();
        let title = format!(
            "{}: {} (benefit {}, {} unqualified)",
            set.label,
            method.name(),
            num(a.total_benefit(&b), 2),
            a.unqualified(&b)
        );
        let picture = draw_roles(
            out,
            &format!("{stem}_{}", method_stem(method)),
            &inst,
            soccer,
            &pairs,
            &qualified,
            title,
        )?;
        solutions.push(ExampleSolution {
            method,
            name: method.name(),
            benefit: a.total_benefit(&b),
            unqualified: a.unqualified(&b),
            unserved: a.tasks_without_qualified(&b),
            pairs,
            picture,
        });
    }
    Ok(RoleExample {
        label: set.label.clone(),
        seed,
        unqualified: rule,
        instance: inst,
        soccer,
        solutions,
    })
}

/// A method's part of a file name.
fn method_stem(m: RoleMethod) -> &'static str {
    match m {
        RoleMethod::Exact => "exact",
        RoleMethod::Greedy => "greedy",
        RoleMethod::SomMasked => "som_masked",
        RoleMethod::Som => "som",
        RoleMethod::MinDistance => "min_distance",
    }
}

/// The robots, the roles' poses and who took which role; the soccer field with its goals
/// and the ball when `soccer` is given.
fn draw_roles(
    out: &OutDir,
    stem: &str,
    inst: &RoleInstance,
    soccer: Option<(Point, Phase)>,
    pairs: &[(usize, usize)],
    qualified: &[bool],
    title: String,
) -> Result<String> {
    let xy = |p: Point| (p.x, p.y);
    let lines: Vec<FieldLine> = pairs
        .iter()
        .zip(qualified)
        .map(|(&(i, j), &q)| FieldLine {
            points: vec![xy(inst.robots()[i].position), xy(inst.tasks()[j].position)],
            kind: if q {
                LineKind::Qualified
            } else {
                LineKind::Unqualified
            },
        })
        .collect();
    let busy = |i: usize| pairs.iter().any(|&(r, _)| r == i);
    let mut marks: Vec<FieldMark> = inst
        .tasks()
        .iter()
        .map(|t| FieldMark {
            at: xy(t.position),
            kind: MarkKind::Role,
            label: t.name.clone(),
        })
        .collect();
    marks.extend(inst.robots().iter().enumerate().map(|(i, r)| FieldMark {
        at: xy(r.position),
        kind: if busy(i) {
            MarkKind::Robot
        } else {
            MarkKind::Idle
        },
        label: format!("R{i}"),
    }));
    let (x, y, goals) = match soccer {
        Some((ball, phase)) => {
            marks.push(FieldMark {
                at: xy(ball),
                kind: MarkKind::Ball,
                label: format!("{phase:?}").to_lowercase(),
            });
            let (w, g) = (soccer::FIELD_WIDTH, soccer::GOAL_HALF_WIDTH);
            let l = soccer::FIELD_LENGTH;
            let mouth = |x: f64| ((x, w / 2.0 - g), (x, w / 2.0 + g));
            ((0.0, l), (0.0, w), vec![mouth(0.0), mouth(l)])
        }
        None => ((0.0, SIDE), (0.0, SIDE), Vec::new()),
    };
    let scene = FieldScene {
        x,
        y,
        goals: &goals,
        lines: &lines,
        marks: &marks,
    };
    let options = FieldOptions {
        title,
        ..FieldOptions::default()
    };
    out.picture(stem, |path| draw_field(path, &scene, &options))
}

/// One comparison as a table, one row per method.
pub fn comparison_table(c: &RoleComparison) -> Table {
    let mut t = Table::new([
        "method",
        "benefit / opt",
        "worst",
        "unqualified",
        "unserved",
        "more unserved than opt",
        "distance",
        "makespan",
        "µs/solve",
        "kept after breakdown",
    ]);
    for r in &c.rows {
        t.row([
            r.name.to_string(),
            num(r.benefit_ratio, 3),
            num(r.worst_ratio, 3),
            num(r.unqualified, 2),
            num(r.unserved, 2),
            format!("{} %", num(100.0 * r.excess_unserved_share, 1)),
            num(r.distance, 3),
            num(r.makespan, 3),
            num(r.micros, 1),
            r.kept_after_breakdown.map_or("–".into(), |k| num(k, 3)),
        ]);
    }
    t
}

/// The title of a comparison.
pub fn comparison_title(c: &RoleComparison) -> String {
    format!(
        "{} ({} robots, {} roles, {} instances, unqualified pairs {}, {} breakdown(s))",
        c.label,
        c.robots,
        c.tasks,
        c.instances,
        match c.unqualified {
            Unqualified::Zero => "at zero benefit",
            Unqualified::Forbidden => "forbidden",
        },
        c.breakdowns
    )
}
