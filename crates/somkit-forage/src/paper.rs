//! The numbers Ni & Yang (2012) publish, kept as data so that results can be set beside
//! them.
//!
//! Tables 2–4 give max, min, mean and SD of the search time over the successful runs of
//! 10 repetitions, and the failures. The per-run values were read off the paper's
//! Figs. 7, 9, 11, 15 and 18 by eye (±1 step; `None` is a failed run, plotted at the cap).
//! Two inconsistencies of the paper itself: Table 2's FCGA min and max (28, 45) disagree
//! with its own Fig. 7 (about 25 and 46; the mean 34.7 and SD 7.24 agree), and the
//! text states N_d ≤ n although every experiment uses N_d = 4 with n = 3.

/// One column of Tables 2–4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperRow {
    /// Longest search time.
    pub max: f64,
    /// Shortest.
    pub min: f64,
    /// Mean over successful runs.
    pub mean: f64,
    /// Standard deviation over successful runs.
    pub sd: f64,
    /// Failed runs of 10.
    pub failed: usize,
}

const fn row(max: f64, min: f64, mean: f64, sd: f64, failed: usize) -> PaperRow {
    PaperRow {
        max,
        min,
        mean,
        sd,
        failed,
    }
}

/// A published table: FCGA, PCGA and Random.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperTable {
    /// "Table 2" and so on.
    pub name: &'static str,
    /// The experiment ("4.1").
    pub experiment: &'static str,
    /// FCGA, PCGA, Random.
    pub rows: [PaperRow; 3],
}

/// Table 2 (experiment 4.1, targets at random locations).
pub const TABLE_2: PaperTable = PaperTable {
    name: "Table 2",
    experiment: "4.1",
    rows: [
        row(45.0, 28.0, 34.7, 7.24, 0),
        row(112.0, 19.0, 40.0, 26.40, 0),
        row(138.0, 53.0, 88.5, 32.39, 2),
    ],
};

/// Table 3 (experiment 4.2, targets at locations difficult to find).
pub const TABLE_3: PaperTable = PaperTable {
    name: "Table 3",
    experiment: "4.2",
    rows: [
        row(113.0, 32.0, 52.5, 23.46, 0),
        row(124.0, 44.0, 68.3, 26.53, 2),
        row(153.0, 89.0, 126.0, 27.88, 3),
    ],
};

/// Table 4 (experiment 4.3, robots start from the same location).
pub const TABLE_4: PaperTable = PaperTable {
    name: "Table 4",
    experiment: "4.3",
    rows: [
        row(51.0, 22.0, 38.0, 9.92, 0),
        row(186.0, 28.0, 64.4, 54.60, 0),
        row(196.0, 39.0, 108.1, 49.60, 2),
    ],
};

/// The three tables.
pub const TABLES: [PaperTable; 3] = [TABLE_2, TABLE_3, TABLE_4];

/// §5: FCGA's mean search time for R_t = 5, 7, 10, 13 (10 runs each; failures read off
/// Fig. 15).
pub const RT_MEANS: [(f64, f64, usize); 4] = [
    (5.0, 57.8, 2),
    (7.0, 51.1, 1),
    (10.0, 34.7, 0),
    (13.0, 26.3, 0),
];

/// §5: FCGA's mean search time for (w1, w2), read off Fig. 18 (the paper gives no
/// numbers; none failed).
pub const WEIGHT_MEANS: [(f64, f64, f64); 4] = [
    (300.0, 50.0, 40.1),
    (300.0, 100.0, 34.7),
    (500.0, 100.0, 32.3),
    (800.0, 100.0, 36.9),
];

/// §5: the team sizes (robots, targets) of Fig. 17 (one run each, no numbers).
pub const TEAM_SIZES: [(usize, usize); 4] = [(6, 6), (6, 8), (7, 10), (8, 5)];

const F: Option<u32> = None;

const fn s(v: u32) -> Option<u32> {
    Some(v)
}

/// Per-run search times read off the figures: (figure, series, 10 runs).
pub const DIGITISED: [(&str, &str, [Option<u32>; 10]); 17] = [
    (
        "Fig. 7",
        "FCGA",
        [
            s(28),
            s(29),
            s(38),
            s(25),
            s(45),
            s(31),
            s(36),
            s(39),
            s(46),
            s(30),
        ],
    ),
    (
        "Fig. 7",
        "PCGA",
        [
            s(22),
            s(19),
            s(39),
            s(39),
            s(28),
            s(36),
            s(112),
            s(30),
            s(29),
            s(42),
        ],
    ),
    (
        "Fig. 7",
        "Random",
        [
            s(60),
            s(90),
            F,
            s(130),
            F,
            s(78),
            s(53),
            s(60),
            s(137),
            s(98),
        ],
    ),
    (
        "Fig. 9",
        "FCGA",
        [
            s(32),
            s(71),
            s(40),
            s(41),
            s(114),
            s(41),
            s(47),
            s(47),
            s(50),
            s(41),
        ],
    ),
    (
        "Fig. 9",
        "PCGA",
        [
            s(56),
            F,
            s(75),
            s(50),
            s(86),
            s(44),
            s(60),
            s(50),
            s(124),
            F,
        ],
    ),
    (
        "Fig. 9",
        "Random",
        [
            s(152),
            s(88),
            s(97),
            s(103),
            s(146),
            s(146),
            F,
            F,
            s(146),
            F,
        ],
    ),
    (
        "Fig. 11",
        "FCGA",
        [
            s(39),
            s(30),
            s(51),
            s(36),
            s(51),
            s(28),
            s(47),
            s(32),
            s(40),
            s(22),
        ],
    ),
    (
        "Fig. 11",
        "PCGA",
        [
            s(40),
            s(146),
            s(38),
            s(35),
            s(186),
            s(29),
            s(50),
            s(39),
            s(50),
            s(33),
        ],
    ),
    (
        "Fig. 11",
        "Random",
        [
            s(123),
            s(122),
            s(75),
            s(37),
            s(195),
            F,
            s(67),
            s(92),
            F,
            s(145),
        ],
    ),
    (
        "Fig. 15",
        "Rt=5",
        [
            s(19),
            s(170),
            s(28),
            F,
            s(40),
            s(47),
            s(77),
            s(35),
            F,
            s(45),
        ],
    ),
    (
        "Fig. 15",
        "Rt=7",
        [
            s(26),
            s(38),
            s(48),
            s(80),
            s(47),
            s(84),
            F,
            s(89),
            s(33),
            s(29),
        ],
    ),
    (
        "Fig. 15",
        "Rt=10",
        [
            s(28),
            s(29),
            s(38),
            s(25),
            s(45),
            s(31),
            s(36),
            s(39),
            s(46),
            s(30),
        ],
    ),
    (
        "Fig. 15",
        "Rt=13",
        [
            s(20),
            s(37),
            s(37),
            s(18),
            s(36),
            s(22),
            s(26),
            s(19),
            s(29),
            s(18),
        ],
    ),
    (
        "Fig. 18",
        "w1=300 w2=50",
        [
            s(35),
            s(79),
            s(29),
            s(41),
            s(30),
            s(33),
            s(36),
            s(28),
            s(38),
            s(52),
        ],
    ),
    (
        "Fig. 18",
        "w1=300 w2=100",
        [
            s(28),
            s(29),
            s(38),
            s(25),
            s(45),
            s(31),
            s(36),
            s(39),
            s(46),
            s(30),
        ],
    ),
    (
        "Fig. 18",
        "w1=500 w2=100",
        [
            s(41),
            s(24),
            s(50),
            s(33),
            s(44),
            s(22),
            s(32),
            s(27),
            s(24),
            s(26),
        ],
    ),
    (
        "Fig. 18",
        "w1=800 w2=100",
        [
            s(42),
            s(41),
            s(19),
            s(27),
            s(43),
            s(34),
            s(27),
            s(41),
            s(45),
            s(50),
        ],
    ),
];
