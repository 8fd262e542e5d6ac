//! Per-unit label votes: which classes each unit wins.

use serde::{Deserialize, Serialize};

use crate::bmu::Bmu;

/// How many samples of each class every unit won.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct LabelVotes {
    classes: Vec<String>,
    /// `units × classes` counts, row-major.
    counts: Vec<u64>,
}

impl LabelVotes {
    /// Votes from raw parts: `counts` holds `units × classes.len()` values.
    pub fn from_parts(classes: Vec<String>, counts: Vec<u64>) -> Option<Self> {
        if classes.is_empty() || !counts.len().is_multiple_of(classes.len()) {
            return None;
        }
        Some(LabelVotes { classes, counts })
    }

    pub(crate) fn count<L: AsRef<str>>(units: usize, bmus: &[Bmu], labels: &[L]) -> Self {
        let mut classes: Vec<String> = labels.iter().map(|l| l.as_ref().to_owned()).collect();
        classes.sort();
        classes.dedup();
        let mut counts = vec![0u64; units * classes.len().max(1)];
        let c = classes.len().max(1);
        for (b, l) in bmus.iter().zip(labels) {
            let class = classes
                .binary_search_by(|x| x.as_str().cmp(l.as_ref()))
                .expect("class list holds every label");
            counts[b.unit * c + class] += 1;
        }
        if classes.is_empty() {
            classes.push(String::new());
        }
        LabelVotes { classes, counts }
    }

    /// The class names, sorted.
    pub fn classes(&self) -> &[String] {
        &self.classes
    }

    /// Number of units.
    pub fn units(&self) -> usize {
        self.counts.len() / self.classes.len()
    }

    /// The votes of one unit, one count per class.
    pub fn votes(&self, unit: usize) -> &[u64] {
        let c = self.classes.len();
        &self.counts[unit * c..(unit + 1) * c]
    }

    /// All counts, `units × classes`, row-major.
    pub fn counts(&self) -> &[u64] {
        &self.counts
    }

    /// The class with most votes at `unit` (ties to the first class in sorted order), or
    /// `None` when the unit won no sample.
    pub fn majority(&self, unit: usize) -> Option<usize> {
        let v = self.votes(unit);
        let (best, &n) = v
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(&a.0)))?;
        (n > 0).then_some(best)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn majority_and_ties() {
        let bmus = [0usize, 0, 0, 1, 1]
            .map(|unit| Bmu {
                unit,
                distance: 0.0,
            })
            .to_vec();
        let v = LabelVotes::count(3, &bmus, &["b", "a", "b", "a", "b"]);
        assert_eq!(v.classes(), ["a", "b"]);
        assert_eq!(v.votes(0), &[1, 2]);
        assert_eq!(v.majority(0), Some(1));
        assert_eq!(v.majority(1), Some(0)); // tie 1-1 goes to "a"
        assert_eq!(v.majority(2), None);
    }
}
