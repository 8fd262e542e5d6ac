//! The depot routing module on the published benchmark files: loaders, the checker against
//! the published certificates and tours, and the baseline on a small instance.

use somkit_assign::routing::mtsp::{mils, search, tsplib, Defect, Metric, MtspError, Objective};

use crate::mtsp_data::{
    data_dir, instance_of_certificate, lkh3_instance, mils_certificates, mils_instance,
    mils_instances, minmax_rows, necula_rows,
};

/// Every MILS certificate is valid except u2152_20, which leaves city 1866 unvisited; the
/// recomputed objective matches the printed one to its 6 significant digits and the
/// table's full-precision recomputation to its 3 decimals.
#[test]
fn checker_accepts_the_certificates_but_u2152_20() {
    let Some(dir) = data_dir() else { return };
    let instances = mils_instances(&dir);
    let rows = minmax_rows(&dir);
    let certs = mils_certificates(&dir);
    assert_eq!(certs.len(), 72);
    let mut valid = 0;
    for (file, text) in &certs {
        let cert = mils::parse_certificate(text).unwrap();
        let inst = mils::parse_instance(&instances[&instance_of_certificate(file)]).unwrap();
        match inst.check(&cert.routes) {
            Ok(eval) => {
                valid += 1;
                let digit = 10f64.powf(eval.max.log10().floor() - 5.0);
                assert!(
                    (eval.max - cert.objective).abs() <= 0.5 * digit + 1e-9,
                    "{file}: printed {} recomputed {}",
                    cert.objective,
                    eval.max
                );
                let key = instance_of_certificate(file);
                let row = rows
                    .iter()
                    .find(|r| format!("{}_{}.txt", r.instance.to_lowercase(), r.m) == key)
                    .unwrap_or_else(|| panic!("{file} has a table row"));
                if let Some(v) = row.certificate {
                    assert!(
                        (eval.max - v).abs() <= 5e-4 + 1e-9,
                        "{file}: {} vs table {v}",
                        eval.max
                    );
                }
            }
            Err(MtspError::InvalidSolution(d)) => {
                assert!(file.starts_with("u2152_20_"), "{file}: {d}");
                assert_eq!(
                    d,
                    Defect::Unvisited {
                        cities: vec![1866],
                        count: 1
                    }
                );
            }
            Err(e) => panic!("{file}: {e}"),
        }
    }
    assert_eq!(valid, 71);
}

/// The lower bound 2·max d(depot, i) of every instance matches the table's (2 decimals),
/// which checks both distance conventions on all 77 files.
#[test]
fn lower_bounds_match_the_table() {
    let Some(dir) = data_dir() else { return };
    let instances = mils_instances(&dir);
    let rows = minmax_rows(&dir);
    assert_eq!(rows.len(), 77);
    for r in &rows {
        let inst = mils_instance(&instances, &r.instance, r.m);
        assert_eq!(inst.num_nodes(), r.nodes, "{} nodes", r.instance);
        let lb = inst.minmax_lower_bound();
        assert!(
            (lb - r.lower_bound).abs() <= 0.005 + 1e-9,
            "{} {lb} vs {}",
            r.instance,
            r.lower_bound
        );
        if inst.metric() == Metric::Att {
            assert_eq!(lb, lb.round(), "ATT distances are integers");
        }
    }
}

/// Every LKH-3 tour file is valid and its objective is the one in its name: integers with
/// TSPLIB rounding (MINMAX: `max_total`; MINSUM: `total`, or `penalty_total` for runs that
/// broke a size bound), real distances scaled by 1000 and rounded per edge (`*_EXACT`).
/// One exception: MINMAX_EXACT/eil76.3.195720_581954 has the total of its name (581.954)
/// but a longest route of 201.384, not 195.720.
#[test]
fn checker_recomputes_the_lkh3_tours() {
    let Some(dir) = data_dir() else { return };
    let mut checked = 0;
    for folder in ["MINMAX", "MINMAX_EXACT", "MINSUM", "MINSUM_EXACT"] {
        let exact = folder.ends_with("_EXACT");
        let minmax = folder.starts_with("MINMAX");
        for entry in std::fs::read_dir(dir.join("lkh3-mtsp/TOURS").join(folder)).unwrap() {
            let path = entry.unwrap().path();
            let file = path.file_name().unwrap().to_string_lossy().to_string();
            let parts: Vec<&str> = file.trim_end_matches(".tour").splitn(3, '.').collect();
            let m: usize = parts[1].parse().unwrap();
            let values: Vec<f64> = parts[2].split('_').map(|v| v.parse().unwrap()).collect();
            let mut inst = lkh3_instance(&dir, parts[0], m);
            if !exact {
                inst = inst.with_metric(Metric::EuclideanRounded);
            }
            let routes = tsplib::read_tour(&path, inst.num_nodes()).unwrap();
            let eval = inst
                .check(&routes)
                .unwrap_or_else(|e| panic!("{folder}/{file}: {e}"));
            let (scale, tol) = if exact {
                (1000.0, (inst.num_nodes() + m) as f64 * 0.5e-3 + 1e-9)
            } else {
                (1.0, 1e-9)
            };
            let mut named = values.iter().map(|v| v / scale);
            if minmax {
                let max = named.next().unwrap();
                if file == "eil76.3.195720_581954.tour" {
                    // This 2017 file's total matches its tour, its longest route does not.
                    assert!(
                        (eval.max - 201.384).abs() < 1e-3,
                        "{folder}/{file}: {}",
                        eval.max
                    );
                } else {
                    assert!(
                        (eval.max - max).abs() <= tol,
                        "{folder}/{file}: max {}",
                        eval.max
                    );
                }
            }
            let total = named.next_back().unwrap();
            assert!(
                (eval.total - total).abs() <= tol,
                "{folder}/{file}: total {}",
                eval.total
            );
            checked += 1;
        }
    }
    assert!(checked >= 140, "{checked} tours");
}

/// LKH-3's min-sum tours of Necula's variant with 2, 3 and 5 salesmen respect the table's
/// route-size bounds (the 7-salesmen files mix runs under other bounds).
#[test]
fn necula_tours_respect_the_route_size_bounds() {
    let Some(dir) = data_dir() else { return };
    let rows = necula_rows(&dir);
    assert_eq!(rows.len(), 16);
    let tours = dir.join("lkh3-mtsp/TOURS/MINSUM_EXACT");
    for r in rows.iter().filter(|r| r.m != 7) {
        let inst = lkh3_instance(&dir, &r.instance, r.m)
            .with_route_sizes(r.min_size, r.max_size)
            .unwrap();
        let prefix = format!("{}.{}.", r.instance, r.m);
        let file = std::fs::read_dir(&tours)
            .unwrap()
            .map(|e| e.unwrap().path())
            .find(|p| {
                p.file_name()
                    .unwrap()
                    .to_string_lossy()
                    .starts_with(&prefix)
            })
            .unwrap_or_else(|| panic!("a tour for {prefix}"));
        let routes = tsplib::read_tour(&file, inst.num_nodes()).unwrap();
        let eval = inst.check(&routes).unwrap();
        assert!(
            eval.total <= r.best * (1.0 + 1e-5),
            "{prefix}: {} vs {}",
            eval.total,
            r.best
        );
    }
}

/// The baseline reaches the best-known min-max value of mtsp51 with 3 salesmen.
#[test]
fn baseline_reaches_the_best_known_value_of_mtsp51_3() {
    let Some(dir) = data_dir() else { return };
    let rows = minmax_rows(&dir);
    let best = rows
        .iter()
        .find(|r| r.instance == "mtsp51" && r.m == 3)
        .unwrap()
        .best;
    let inst = mils_instance(&mils_instances(&dir), "mtsp51", 3);
    let params = search::SearchParams::new(Objective::MinMax, search::Budget::iterations(3000));
    let out = search::solve(&inst, &params).unwrap();
    assert!(
        out.evaluation.max <= best * (1.0 + 1e-4),
        "{} vs {best}",
        out.evaluation.max
    );
}
