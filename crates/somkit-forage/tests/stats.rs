use somkit_forage::paper::{DIGITISED, RT_MEANS, TABLES, WEIGHT_MEANS};
use somkit_forage::stats::Summary;

fn times(series: &[Option<u32>; 10]) -> Vec<Option<usize>> {
    series.iter().map(|t| t.map(|v| v as usize)).collect()
}

#[test]
fn statistics_over_successes_reproduce_the_papers_tables_from_its_figures() {
    // R16: the paper's tables are over successful runs, with the sample SD. The figures are
    // read by eye (±1 step), so the means agree within 1.1 steps (Table 4's Random), the
    // SDs within 0.6 and the R_t means within 1.6 (R_t = 7).
    for (k, table) in TABLES.iter().enumerate() {
        for (m, row) in table.rows.iter().enumerate() {
            let (_, _, runs) = DIGITISED[3 * k + m];
            let s = Summary::of(&times(&runs), 217);
            assert_eq!(s.failed, row.failed, "{} column {m}", table.name);
            assert!(
                (s.mean.unwrap() - row.mean).abs() < 1.2,
                "{} column {m}: {:?}",
                table.name,
                s.mean
            );
            assert!(
                (s.sd.unwrap() - row.sd).abs() < 0.6,
                "{} column {m}: {:?}",
                table.name,
                s.sd
            );
        }
    }
    for (k, (_, mean, failed)) in RT_MEANS.iter().enumerate() {
        let s = Summary::of(&times(&DIGITISED[9 + k].2), 217);
        assert_eq!(s.failed, *failed);
        assert!(
            (s.mean.unwrap() - mean).abs() < 1.7,
            "R_t run {k}: {:?}",
            s.mean
        );
    }
    for (k, (_, _, mean)) in WEIGHT_MEANS.iter().enumerate() {
        let s = Summary::of(&times(&DIGITISED[13 + k].2), 217);
        assert!((s.mean.unwrap() - mean).abs() < 0.06);
    }
}

#[test]
fn table_2s_fcga_min_and_max_disagree_with_its_figure() {
    let s = Summary::of(&times(&DIGITISED[0].2), 217);
    assert_eq!((s.min, s.max), (Some(25.0), Some(46.0)));
    assert_eq!((TABLES[0].rows[0].min, TABLES[0].rows[0].max), (28.0, 45.0));
}

#[test]
fn failed_runs_are_never_averaged_in() {
    let s = Summary::of(&[None, None, Some(30)], 217);
    assert_eq!((s.mean, s.sd, s.median), (Some(30.0), None, None));
    assert_eq!(s.mean_capped, Some((30.0 + 434.0) / 3.0));
    let none = Summary::of(&[None], 217);
    assert_eq!((none.mean, none.max, none.completed), (None, None, 0));
}
