//! `somkit reproduce --quick`: every figure of the report, and REPORT.md linking them; the
//! parts run at the same time with the same results as one after the other.

use crate::common::*;

/// `reproduce.json` without what depends on the clock (any `…seconds` and the threads).
fn without_times(v: &serde_json::Value) -> serde_json::Value {
    match v {
        serde_json::Value::Object(map) => map
            .iter()
            .filter(|(k, _)| !k.ends_with("seconds") && *k != "threads")
            .map(|(k, v)| (k.clone(), without_times(v)))
            .collect(),
        serde_json::Value::Array(items) => items.iter().map(without_times).collect(),
        other => other.clone(),
    }
}

fn reproduce_json(out: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("reproduce.json")).unwrap()).unwrap()
}

#[test]
fn parallel_reproduction_equals_a_sequential_one() {
    let dir = tempfile::tempdir().unwrap();
    let mut results = Vec::new();
    for threads in ["1", "3"] {
        let out = dir.path().join(format!("report-{threads}"));
        run_json(
            somkit()
                .env("RAYON_NUM_THREADS", threads)
                .args(["reproduce", "--quick"])
                .arg("--out")
                .arg(&out),
        );
        let r = reproduce_json(&out);
        assert_eq!(r["threads"], threads.parse::<u64>().unwrap());
        results.push(without_times(&r));
    }
    assert!(results[0]["digits"]["runs"].as_array().unwrap().len() == 4);
    assert_eq!(results[0], results[1]);
}

#[test]
fn quick_reproduction_writes_the_report_with_every_picture() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    let v = run_json(
        somkit()
            .args(["reproduce", "--quick"])
            .arg("--out")
            .arg(&out),
    );
    has_keys(&v, &["report", "seconds", "parts"]);
    let md = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    for needle in [
        "Table 1.1",
        "Figure 3.2",
        "Figures 4.1 and 4.2",
        "Figures 4.3 and 4.4",
        "Figures 4.5 and 4.6",
        "Figures 4.7 and 4.8",
        "Figures 4.9 to 4.11",
        "1048574",
        "99614720",
        "-2.37 = (14.58 − 26.84)/5.172",
    ] {
        assert!(md.contains(needle), "REPORT.md lacks {needle:?}");
    }
    // Every picture it links exists, and there are pictures for every figure.
    let mut links = 0;
    for part in md.split("](").skip(1).chain(md.split("src=\"").skip(1)) {
        let end = part.find([')', '"']).unwrap();
        let link = &part[..end];
        assert!(
            !link.is_empty() && !link.starts_with('/'),
            "relative link: {link}"
        );
        assert!(out.join(link).is_file(), "missing {link}");
        links += 1;
    }
    assert!(links >= 20, "{links} pictures");
    let r = reproduce_json(&out);
    let rows = r["table_1_1"].as_array().unwrap();
    let counts: Vec<u64> = rows
        .iter()
        .take(5)
        .map(|x| x["count"].as_u64().unwrap())
        .collect();
    assert_eq!(counts, [2, 14, 254, 65534, 1048574]);
    assert!(rows.iter().all(|x| x["optimum_agrees"] == true));
    assert_eq!(r["case7"]["enumeration"]["count"], 5040);
    assert_eq!(r["case3"]["arrangements"].as_array().unwrap().len(), 6);
    no_temporaries(&out);
}
