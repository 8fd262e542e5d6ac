//! `somkit route`.

use somkit_assign::routing::mtsp::mils;

use crate::common::*;

/// A MILS instance: the depot and 12 cities on two rings.
const MILS: &str = "twelve EUC_2D 13 3\n1 0 0\n2 10 0\n3 0 10\n4 -10 0\n5 0 -10\n6 7 7\n\
                    7 -7 7\n8 -7 -7\n9 7 -7\n10 20 1\n11 1 20\n12 -20 1\n13 1 -20\nEOF\n";

/// The same points as TSPLIB, two salesmen visiting 5 to 7 cities each.
const TSPLIB: &str = "NAME : twelve\nTYPE : TSP\nDIMENSION : 13\nEDGE_WEIGHT_TYPE : EUC_2D\n\
                      SALESMEN : 2\nMTSP_MIN_SIZE : 5\nMTSP_MAX_SIZE : 7\nMTSP_OBJECTIVE : MINSUM\n\
                      NODE_COORD_SECTION\n1 0 0\n2 10 0\n3 0 10\n4 -10 0\n5 0 -10\n6 7 7\n\
                      7 -7 7\n8 -7 -7\n9 7 -7\n10 20 1\n11 1 20\n12 -20 1\n13 1 -20\nEOF\n";

#[test]
fn baseline_writes_a_certificate_the_loader_reads_back() {
    let dir = tempfile::tempdir().unwrap();
    let inst = write(dir.path(), "twelve_3.txt", MILS);
    let out = dir.path().join("o");
    let v = run_json(
        somkit()
            .args(["route", "--iterations", "300", "--seed", "2"])
            .arg("--instance")
            .arg(&inst)
            .arg("--out")
            .arg(&out),
    );
    has_keys(
        &v,
        &[
            "instance",
            "cities",
            "salesmen",
            "objective",
            "lower_bound",
            "methods",
            "files",
        ],
    );
    assert_eq!(
        (v["cities"].as_u64(), v["salesmen"].as_u64()),
        (Some(12), Some(3))
    );
    assert_eq!(v["objective"], "minmax");
    let b = &v["methods"]["baseline"];
    has_keys(
        b,
        &[
            "value",
            "max",
            "total",
            "lengths",
            "routes",
            "iterations",
            "seconds",
        ],
    );
    assert_eq!(b["iterations"].as_u64(), Some(300));
    assert_eq!(b["value"], b["max"]);
    assert!(b["max"].as_f64().unwrap() >= v["lower_bound"].as_f64().unwrap() - 1e-9);
    assert_eq!(
        files(&out),
        [
            ".somkit.json",
            "result.json",
            "routes_baseline.png",
            "routes_baseline.txt"
        ]
    );
    no_temporaries(&out);
    let instance = mils::parse_instance(MILS).unwrap();
    let text = std::fs::read_to_string(out.join("routes_baseline.txt")).unwrap();
    let cert = mils::parse_certificate(&text).unwrap();
    let eval = instance.check(&cert.routes).unwrap();
    assert!((eval.max - b["max"].as_f64().unwrap()).abs() < 1e-9);
    assert!((cert.objective - eval.max).abs() < 1e-9);
}

#[test]
fn every_method_respects_the_tsplib_bounds_and_objective() {
    let dir = tempfile::tempdir().unwrap();
    let inst = write(dir.path(), "twelve.tsp", TSPLIB);
    let v = run_json(
        somkit()
            .args(["route", "--method", "all", "--iterations", "100"])
            .arg("--instance")
            .arg(&inst)
            .arg("--out")
            .arg(dir.path().join("o")),
    );
    assert_eq!(v["objective"], "minsum");
    assert_eq!(
        (v["min_size"].as_u64(), v["max_size"].as_u64()),
        (Some(5), Some(7))
    );
    let methods = v["methods"].as_object().unwrap();
    assert_eq!(methods.len(), 8);
    for (name, m) in methods {
        assert_eq!(m["value"], m["total"], "{name}");
        let routes = m["routes"].as_array().unwrap();
        assert_eq!(routes.len(), 2, "{name}");
        let mut seen = Vec::new();
        for r in routes {
            let r: Vec<u64> = r
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_u64().unwrap())
                .collect();
            assert_eq!((r[0], r[r.len() - 1]), (0, 0), "{name}: depot at both ends");
            assert!(
                (5..=7).contains(&(r.len() - 2)),
                "{name}: size {}",
                r.len() - 2
            );
            seen.extend_from_slice(&r[1..r.len() - 1]);
        }
        seen.sort_unstable();
        assert_eq!(
            seen,
            (1..=12).collect::<Vec<u64>>(),
            "{name}: every city once"
        );
    }
}

#[test]
fn a_seed_fixes_the_routes() {
    let dir = tempfile::tempdir().unwrap();
    let inst = write(dir.path(), "twelve_3.txt", MILS);
    let routes = |out: &str| {
        let v = run_json(
            somkit()
                .args([
                    "route",
                    "--method",
                    "all",
                    "--iterations",
                    "200",
                    "--seed",
                    "7",
                ])
                .args(["--salesmen", "4", "--objective", "minsum"])
                .arg("--instance")
                .arg(&inst)
                .arg("--out")
                .arg(dir.path().join(out)),
        );
        assert_eq!(v["salesmen"].as_u64(), Some(4));
        v["methods"]
            .as_object()
            .unwrap()
            .iter()
            .map(|(k, m)| (k.clone(), m["routes"].clone()))
            .collect::<Vec<_>>()
    };
    assert_eq!(routes("a"), routes("b"));
}

#[test]
fn bad_input_gets_one_error_line() {
    let dir = tempfile::tempdir().unwrap();
    let bad = write(
        dir.path(),
        "bad_3.txt",
        "bad EUC_2D 3 1\n1 0 0\n2 1 x\n3 2 2\n",
    );
    let e = run_error(somkit().arg("route").arg("--instance").arg(&bad));
    assert!(
        e.contains("cannot parse the MILS instance file at line 3: bad y coordinate \"x\""),
        "{e}"
    );
    let inst = write(dir.path(), "twelve_3.txt", MILS);
    let e = run_error(
        somkit()
            .args(["route", "--time", "0"])
            .arg("--instance")
            .arg(&inst),
    );
    assert!(e.contains("--time 0"), "{e}");
    let e = run_error(
        somkit()
            .args(["route", "--salesmen", "13"])
            .arg("--instance")
            .arg(&inst),
    );
    assert!(e.contains("13 salesmen"), "{e}");
    let e = run_error(
        somkit()
            .args(["route", "--min-size", "5"])
            .arg("--instance")
            .arg(&inst),
    );
    assert!(e.contains("route-size bounds"), "{e}");
    let e = run_error(
        somkit()
            .arg("route")
            .arg("--instance")
            .arg(dir.path().join("none.txt")),
    );
    assert!(e.contains("none.txt"), "{e}");
    somkit()
        .args(["route", "--method", "tabu"])
        .arg("--instance")
        .arg(&inst)
        .assert()
        .code(2);
}
