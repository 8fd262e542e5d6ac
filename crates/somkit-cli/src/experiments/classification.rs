//! Measuring predicted labels against the truth: used by `somkit classify` and by the
//! MNIST experiment.

use std::collections::BTreeMap;

/// Share of equal entries.
pub fn accuracy(predicted: &[String], truth: &[String]) -> f64 {
    let hits = predicted.iter().zip(truth).filter(|(p, t)| p == t).count();
    hits as f64 / predicted.len().max(1) as f64
}

/// Confusion counts: truth → predicted → count.
pub fn confusion(
    predicted: &[String],
    truth: &[String],
) -> BTreeMap<String, BTreeMap<String, u64>> {
    let mut m: BTreeMap<String, BTreeMap<String, u64>> = BTreeMap::new();
    for (p, t) in predicted.iter().zip(truth) {
        *m.entry(t.clone())
            .or_default()
            .entry(p.clone())
            .or_default() += 1;
    }
    m
}
