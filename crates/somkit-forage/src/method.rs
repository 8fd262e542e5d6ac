//! The methods an experiment compares, and every option they take.

use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::{ForageError, Result};
use crate::fuzzy::PullRule;
use crate::ga::{GaOutput, PrematureTest};
use crate::grid::Districts;
use crate::policy::{
    Assigner, AssignerKind, AssignerParams, Explorer, Genetic, GeneticParams, Oracle, RandomParams,
    RandomSearch, Sensed, Sweep,
};
use crate::scenario::Scenario;
use crate::world::{Policy, RunOptions};

/// A method of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// The fuzzy-logic chaos GA.
    Fcga,
    /// The pure chaos GA.
    Pcga,
    /// The random-search baseline.
    Random,
    /// The lawn-mower sweep.
    Sweep,
    /// The SOM given the true targets at step 0.
    SomOracle,
    /// Explore, then the SOM assigns the sensed targets.
    SomSensed,
    /// The exact reference given the true targets.
    ExactOracle,
    /// Explore, then the exact reference assigns the sensed targets.
    ExactSensed,
}

impl Method {
    /// Every method, in table order (its index also names its seed stream).
    pub const ALL: [Method; 8] = [
        Method::Fcga,
        Method::Pcga,
        Method::Random,
        Method::Sweep,
        Method::SomOracle,
        Method::SomSensed,
        Method::ExactOracle,
        Method::ExactSensed,
    ];

    /// The three methods of the paper's tables.
    pub const PAPER: [Method; 3] = [Method::Fcga, Method::Pcga, Method::Random];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Method::Fcga => "fcga",
            Method::Pcga => "pcga",
            Method::Random => "random",
            Method::Sweep => "sweep",
            Method::SomOracle => "som-oracle",
            Method::SomSensed => "som-sensed",
            Method::ExactOracle => "exact-oracle",
            Method::ExactSensed => "exact-sensed",
        }
    }

    /// The label in tables.
    pub fn label(self) -> &'static str {
        match self {
            Method::Fcga => "FCGA",
            Method::Pcga => "PCGA",
            Method::Random => "Random",
            Method::Sweep => "Sweep",
            Method::SomOracle => "SOM oracle",
            Method::SomSensed => "SOM sensed",
            Method::ExactOracle => "Exact oracle",
            Method::ExactSensed => "Exact sensed",
        }
    }

    /// Its index in [`Method::ALL`].
    pub fn index(self) -> u64 {
        Method::ALL.iter().position(|&m| m == self).expect("listed") as u64
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Method {
    type Err = ForageError;

    fn from_str(s: &str) -> Result<Self> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| ForageError::UnknownName {
                what: "method",
                name: s.to_string(),
                expected: Method::ALL.map(Method::name).join(", "),
            })
    }
}

/// The field floor of [`MethodConfig::tuned`]: below the weakest density a sensed target
/// gives (A_t / R_t = 5 at the edge of its field), so any sensed target still outweighs it.
pub const TUNED_FIELD_FLOOR: f64 = 2.0;

/// The districts FCGA's u3 counts under [`MethodConfig::tuned`]: 3 rows × 2 columns, six
/// squares of 10 × 10 cells on the paper's 20 × 30 grid (N_d = 6, inside the paper's "from
/// 2 to 9"; its figures draw 2 × 2).
pub const TUNED_DISTRICTS: Districts = Districts { rows: 3, cols: 2 };

/// How explore-then-assign explores.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ExploreKind {
    /// The lawn-mower sweep (default).
    #[default]
    Sweep,
    /// FCGA.
    Fcga,
}

/// Options of explore-then-assign.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SensedParams {
    /// How free robots explore.
    pub explore: ExploreKind,
    /// r_d: a target is known once closer than this to a working robot (default `None`:
    /// R_t, where its field becomes non-zero).
    pub detect_radius: Option<f64>,
}

/// What one method's runs read from a [`MethodConfig`] ([`MethodConfig::inputs`]).
#[derive(Debug, Clone, PartialEq)]
pub struct MethodInputs {
    method: Method,
    part: MethodPart,
    run: RunOptions,
}

/// The options of one method.
#[derive(Debug, Clone, PartialEq)]
enum MethodPart {
    Genetic(GeneticParams),
    Random(RandomParams),
    Sweep,
    Oracle(AssignerParams),
    Sensed {
        assigner: AssignerParams,
        sensed: SensedParams,
        /// FCGA's options when it explores.
        explorer: Option<GeneticParams>,
    },
}

/// Every option of every method, with the paper's values and the proposed reconstructions
/// as defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct MethodConfig {
    /// FCGA.
    pub fcga: GeneticParams,
    /// PCGA.
    pub pcga: GeneticParams,
    /// The random search.
    pub random: RandomParams,
    /// The SOM and the exact reference.
    pub assigner: AssignerParams,
    /// Explore-then-assign.
    pub sensed: SensedParams,
    /// Rules of every run.
    pub run: RunOptions,
}

impl Default for MethodConfig {
    fn default() -> Self {
        MethodConfig {
            fcga: GeneticParams::fcga(),
            pcga: GeneticParams::pcga(),
            random: RandomParams::default(),
            assigner: AssignerParams::default(),
            sensed: SensedParams::default(),
            run: RunOptions::default(),
        }
    }
}

impl MethodConfig {
    /// The paper's parameters with the three repairs this crate's README measures: a target
    /// counts as found from its four orthogonal neighbours too (R1 with `reach_radius = 1`,
    /// for every method, so that a robot cannot circle a target on the plateau of eq. 1
    /// where the other targets' fields outweigh its own cell), u2 on circular direction
    /// differences (F1: the codes' difference pushes teams towards east and south-east),
    /// and a one-sided u1 (F3: the two-sided Gaussian with its tiny self-adapted width
    /// freezes the team's dispersion). Everything else keeps its default.
    ///
    /// ```
    /// use somkit_forage::MethodConfig;
    /// let c = MethodConfig::repaired();
    /// assert_eq!(c.run.reach_radius, 1.0);
    /// assert!(c.fcga.fuzzy.as_ref().is_some_and(|f| f.circular_u2 && f.one_sided_u1));
    /// ```
    pub fn repaired() -> Self {
        let mut c = MethodConfig::default();
        c.run.reach_radius = 1.0;
        if let Some(f) = c.fcga.fuzzy.as_mut() {
            f.circular_u2 = true;
            f.one_sided_u1 = true;
        }
        c
    }

    /// [`MethodConfig::repaired`] with F4 read on the team ([`PullRule::TeamTogether`]):
    /// FCGA's centre pull applies only while the robots' actual cells lie in one district.
    ///
    /// ```
    /// use somkit_forage::{fuzzy::PullRule, MethodConfig};
    /// let c = MethodConfig::calibrated();
    /// assert_eq!(c.fcga.fuzzy.as_ref().map(|f| f.pull), Some(PullRule::TeamTogether));
    /// ```
    pub fn calibrated() -> Self {
        let mut c = MethodConfig::repaired();
        if let Some(f) = c.fcga.fuzzy.as_mut() {
            f.pull = PullRule::TeamTogether;
        }
        c
    }

    /// [`MethodConfig::repaired`] with the fuzzy terms given a say where nothing is sensed
    /// and the GA read as the specification's options allow: FCGA's u1·u2·u3 product scales
    /// a sensed density of at least [`TUNED_FIELD_FLOOR`] (`FuzzyParams::field_floor`;
    /// eq. 18 leaves a team that senses nothing with fitness 0 but for the centre pull, so
    /// the dispersal terms decide nothing there), u3 counts the robots in the six districts
    /// of [`TUNED_DISTRICTS`] (`FuzzyParams::districts`: with four, a robot near a target in
    /// another robot's quarter of the grid does not step in, since that halves u3), and
    /// both GAs (FCGA and PCGA alike) use the magnitude premature test (R4) and output the
    /// best chromosome of the step (R8). The centre pull is eq. (18) as written (on every
    /// chromosome). Chosen on seeds 7 and 8, apart from the reported seed 1 (crate README).
    ///
    /// ```
    /// use somkit_forage::ga::{GaOutput, PrematureTest};
    /// use somkit_forage::{fuzzy::PullRule, MethodConfig};
    /// let c = MethodConfig::tuned();
    /// let f = c.fcga.fuzzy.as_ref().unwrap();
    /// assert_eq!((f.field_floor, f.pull), (2.0, PullRule::Always));
    /// assert_eq!(f.districts.map(|d| d.count()), Some(6));
    /// assert_eq!(c.pcga.ga, c.fcga.ga);
    /// assert_eq!((c.pcga.ga.premature_test, c.pcga.ga.output), (PrematureTest::Magnitude, GaOutput::BestEver));
    /// ```
    pub fn tuned() -> Self {
        let mut c = MethodConfig::repaired();
        if let Some(f) = c.fcga.fuzzy.as_mut() {
            f.field_floor = TUNED_FIELD_FLOOR;
            f.districts = Some(TUNED_DISTRICTS);
        }
        for ga in [&mut c.fcga.ga, &mut c.pcga.ga] {
            ga.premature_test = PrematureTest::Magnitude;
            ga.output = GaOutput::BestEver;
        }
        c
    }

    /// Checks every option.
    pub fn check(&self) -> Result<()> {
        self.fcga.check()?;
        self.pcga.check()?;
        self.random.check()?;
        self.assigner.check()?;
        self.run.check()?;
        if let Some(r) = self.sensed.detect_radius {
            if !(r.is_finite() && r > 0.0) {
                return Err(ForageError::InvalidParameter {
                    name: "detect_radius",
                    value: r.to_string(),
                    reason: "must be finite and positive",
                });
            }
        }
        Ok(())
    }

    /// Everything the runs of `method` read from this configuration: two configurations
    /// with equal inputs for a method give it the same runs on the same scenarios and seeds
    /// ([`MethodConfig::policy`] and the run rules read nothing else).
    ///
    /// ```
    /// use somkit_forage::{Method, MethodConfig};
    /// let (repaired, tuned) = (MethodConfig::repaired(), MethodConfig::tuned());
    /// assert_eq!(repaired.inputs(Method::Random), tuned.inputs(Method::Random));
    /// assert_ne!(repaired.inputs(Method::Fcga), tuned.inputs(Method::Fcga));
    /// assert_ne!(MethodConfig::default().inputs(Method::Random), repaired.inputs(Method::Random));
    /// ```
    pub fn inputs(&self, method: Method) -> MethodInputs {
        let part = match method {
            Method::Fcga => MethodPart::Genetic(self.fcga.clone()),
            Method::Pcga => MethodPart::Genetic(self.pcga.clone()),
            Method::Random => MethodPart::Random(self.random.clone()),
            Method::Sweep => MethodPart::Sweep,
            Method::SomOracle | Method::ExactOracle => MethodPart::Oracle(self.assigner.clone()),
            Method::SomSensed | Method::ExactSensed => MethodPart::Sensed {
                assigner: self.assigner.clone(),
                sensed: self.sensed,
                explorer: (self.sensed.explore == ExploreKind::Fcga).then(|| self.fcga.clone()),
            },
        };
        MethodInputs {
            method,
            part,
            run: self.run.clone(),
        }
    }

    /// A fresh policy of `method` for `scenario`, its random streams fixed by `seed`.
    pub fn policy(
        &self,
        method: Method,
        scenario: &Scenario,
        seed: u64,
    ) -> Result<Box<dyn Policy>> {
        let assigner = |kind| Assigner::new(kind, self.assigner.clone(), seed);
        Ok(match method {
            Method::Fcga => Box::new(Genetic::new(self.fcga.clone(), seed)?),
            Method::Pcga => Box::new(Genetic::new(self.pcga.clone(), seed)?),
            Method::Random => Box::new(RandomSearch::new(self.random.clone(), seed)?),
            Method::Sweep => Box::new(Sweep::new(scenario)),
            Method::SomOracle => Box::new(Oracle::new(
                assigner(AssignerKind::Som)?,
                scenario.targets(),
            )),
            Method::ExactOracle => Box::new(Oracle::new(
                assigner(AssignerKind::Exact)?,
                scenario.targets(),
            )),
            Method::SomSensed => {
                Box::new(self.sensed(assigner(AssignerKind::Som)?, scenario, seed)?)
            }
            Method::ExactSensed => {
                Box::new(self.sensed(assigner(AssignerKind::Exact)?, scenario, seed)?)
            }
        })
    }

    fn sensed(&self, assigner: Assigner, scenario: &Scenario, seed: u64) -> Result<Sensed> {
        let explorer = match self.sensed.explore {
            ExploreKind::Sweep => Explorer::Sweep(Sweep::new(scenario)),
            ExploreKind::Fcga => Explorer::Genetic(Box::new(Genetic::new(
                self.fcga.clone(),
                seed.wrapping_add(1),
            )?)),
        };
        let radius = self.sensed.detect_radius.unwrap_or(scenario.field().radius);
        Sensed::new(assigner, explorer, scenario.targets().len(), radius)
    }
}
