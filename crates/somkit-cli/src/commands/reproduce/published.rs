//! The course report's published numbers, as it printed them: what `REPORT.md` sets
//! beside ours. The tests below check each against its own definition, so the errors
//! `REPORT.md` corrects are shown here, on the report's own numbers.

/// One row of the report's Table 1.1: M = 2 targets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CountRow {
    pub robots: usize,
    /// Its brute force's time, in seconds.
    pub seconds: f64,
    /// Its count of arrangements χ.
    pub count: u128,
    /// Its entropy H.
    pub entropy: f64,
}

/// Table 1.1.
pub const TABLE_1_1: [CountRow; 5] = [
    CountRow {
        robots: 2,
        seconds: 0.0005,
        count: 2,
        entropy: 1.000,
    },
    CountRow {
        robots: 4,
        seconds: 0.0005,
        count: 14,
        entropy: 3.807,
    },
    CountRow {
        robots: 8,
        seconds: 0.001488,
        count: 254,
        entropy: 7.988,
    },
    CountRow {
        robots: 16,
        seconds: 0.65571,
        count: 65534,
        entropy: 15.999,
    },
    CountRow {
        robots: 20,
        seconds: 13.02,
        count: 1048574,
        entropy: 20.000,
    },
];

/// Section 3.1's worked example: black presented to a map of mid-grey units.
pub mod worked_example {
    /// The distance of black to every unit.
    pub const FIRST_DISTANCE: f64 = 0.866;
    /// The winner's weight after the first update.
    pub const WINNER: f64 = 0.35;
    /// A direct neighbour's weight after the first update (the report evaluates the
    /// neighbourhood at distance 0).
    pub const NEIGHBOUR: f64 = 0.35;
}

/// Figures 4.3 and 4.4: the epoch at which the topographic error first reaches zero, for
/// the learning rates the report names.
pub const EPOCHS_TO_ZERO: [(f64, usize); 3] = [(0.1, 16), (0.3, 7), (0.9, 1)];

/// Figure 4.6: the exponential schedule's loss "decreases 8551.37 after 100 iterations".
pub const EXPONENTIAL_LOSS_DECREASE: f64 = 8551.37;

/// The report's figure numbers of one assignment case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CaseFigureNumbers {
    /// The assignment pictures (optimum, SOM).
    pub assignment: &'static str,
    /// The histogram of all arrangements.
    pub histogram: &'static str,
    /// The normal QQ plot.
    pub qq: &'static str,
}

/// The 3 robots, 3 targets case (Figures 4.7 and 4.8, Table 4.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case3 {
    pub figures: CaseFigureNumbers,
    /// The optimum by brute force.
    pub optimum: f64,
    /// The SOM's cost.
    pub som: f64,
    /// The mean over all arrangements (Eq. 4.1).
    pub mean: f64,
    /// The mean of Eq. 4.1's terms as it rounds them.
    pub mean_of_rounded_terms: f64,
    /// Its ratio of the mean to the SOM's cost.
    pub mean_over_som: f64,
}

/// Figures 4.7 and 4.8.
pub const CASE3: Case3 = Case3 {
    figures: CaseFigureNumbers {
        assignment: "4.7",
        histogram: "4.8",
        qq: "4.8",
    },
    optimum: 6.52,
    som: 6.53,
    mean: 10.27,
    mean_of_rounded_terms: 10.23,
    mean_over_som: 1.53,
};

/// The 7 robots, 7 targets case (Figures 4.9 to 4.11).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case7 {
    pub figures: CaseFigureNumbers,
    pub arrangements: u64,
    pub optimum: f64,
    /// The SOM's cost.
    pub som: f64,
    /// The mean μ over all arrangements.
    pub mean: f64,
    /// The standard deviation σ.
    pub std: f64,
    /// Its z-score of the SOM, `som / -std_rounded`.
    pub z_score: f64,
    /// σ as rounded in its z-score.
    pub std_rounded: f64,
    /// Its share of arrangements cheaper than the SOM, in percent, from its z-score.
    pub share_cheaper: f64,
    /// Its share of arrangements the SOM beats, in percent.
    pub better_than: f64,
}

/// Figures 4.9 to 4.11.
pub const CASE7: Case7 = Case7 {
    figures: CaseFigureNumbers {
        assignment: "4.9",
        histogram: "4.10",
        qq: "4.11",
    },
    arrangements: 5040,
    optimum: 11.66,
    som: 14.58,
    mean: 26.84,
    std: 5.172,
    z_score: -2.82,
    std_rounded: 5.17,
    share_cheaper: 0.24,
    better_than: 99.76,
};

/// K!/(K − M)!·M^(K − M), the report's formula (1.4) for the number of arrangements
/// (saturating).
pub fn formula_1_4(k: usize, m: usize) -> u128 {
    let mut v: u128 = 1;
    for i in (k - m + 1)..=k {
        v = v.saturating_mul(i as u128);
    }
    for _ in 0..(k - m) {
        v = v.saturating_mul(m as u128);
    }
    v
}

#[cfg(test)]
mod tests {
    use somkit_assign::enumerate::arrangement_count;
    use somkit_assign::stats;

    use super::*;

    #[test]
    fn the_report_formula_overcounts_its_own_table() {
        let formula: Vec<u128> = [2, 4, 8, 16, 20]
            .iter()
            .map(|&k| formula_1_4(k, 2))
            .collect();
        assert_eq!(formula, [2, 48, 3584, 3_932_160, 99_614_720]);
        for row in TABLE_1_1 {
            assert_eq!(arrangement_count(row.robots, 2), Some(row.count));
            assert!((row.entropy - (row.count as f64).log2()).abs() < 1e-3);
        }
    }

    #[test]
    fn the_worked_example_is_the_update_at_distance_zero() {
        assert!((worked_example::FIRST_DISTANCE - (3.0f64 * 0.25).sqrt()).abs() < 1e-3);
        assert_eq!(worked_example::WINNER, 0.5 + 0.3 * (0.0 - 0.5));
        assert_eq!(worked_example::NEIGHBOUR, worked_example::WINNER);
    }

    #[test]
    fn the_3x3_ratio_is_not_its_own_quotient() {
        let ratio = CASE3.mean / CASE3.som;
        assert!((ratio - 1.57).abs() < 5e-3, "{ratio}");
        assert!((ratio - CASE3.mean_over_som).abs() > 0.03);
    }

    #[test]
    fn the_7x7_z_score_forgets_the_mean() {
        assert_eq!(CASE7.arrangements, (1..=7).product::<u64>());
        let reported = CASE7.som / -CASE7.std_rounded;
        assert!((reported - CASE7.z_score).abs() < 5e-3, "{reported}");
        let share = 100.0 * stats::normal_cdf(CASE7.z_score);
        assert!((share - CASE7.share_cheaper).abs() < 5e-3, "{share}");
        assert!((100.0 - CASE7.share_cheaper - CASE7.better_than).abs() < 1e-9);
        let corrected = stats::z_score(CASE7.som, CASE7.mean, CASE7.std);
        assert!((corrected - -2.37).abs() < 5e-3, "{corrected}");
    }
}
