//! Classification with an RBF network: one output per class, trained on one-hot targets;
//! a sample gets the class of its largest output (ties to the class first in order).

use serde::{Deserialize, Serialize};

use crate::data::Rows;
use crate::error::{RbfError, Result};
use crate::network::{RbfNetwork, RbfParams};

/// An RBF network with one output per class.
///
/// ```
/// use somkit_rbf::{Centres, RbfClassifier, RbfParams, Rows, Width};
/// let x = [0.0, 0.1, 0.2, 1.0, 1.1, 1.2];
/// let labels = ["a", "a", "a", "b", "b", "b"];
/// let params = RbfParams::new(Centres::Samples).width(Width::Fixed(0.3));
/// let clf = RbfClassifier::fit(&params, &Rows::new(&x, 1, "input")?, &labels)?;
/// assert_eq!(clf.classify(&Rows::new(&[0.05, 1.15], 1, "input")?)?, ["a", "b"]);
/// # Ok::<(), somkit_rbf::RbfError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RbfClassifier {
    network: RbfNetwork,
    classes: Vec<String>,
}

impl RbfClassifier {
    /// Fits on inputs and one label per row; the classes are the distinct labels, sorted.
    pub fn fit<L: AsRef<str>>(params: &RbfParams, x: &Rows, labels: &[L]) -> Result<Self> {
        if labels.len() != x.len() {
            return Err(RbfError::LabelMismatch {
                labels: labels.len(),
                samples: x.len(),
            });
        }
        let mut classes: Vec<String> = labels.iter().map(|l| l.as_ref().to_string()).collect();
        classes.sort();
        classes.dedup();
        let c = classes.len();
        let mut targets = vec![0.0; x.len() * c];
        for (i, l) in labels.iter().enumerate() {
            let k = classes
                .binary_search_by(|s| s.as_str().cmp(l.as_ref()))
                .expect("every label is a class");
            targets[i * c + k] = 1.0;
        }
        let network = params.fit(x, &Rows::new(&targets, c, "target")?)?;
        Ok(RbfClassifier { network, classes })
    }

    /// The classes, in output order.
    pub fn classes(&self) -> &[String] {
        &self.classes
    }

    /// The network.
    pub fn network(&self) -> &RbfNetwork {
        &self.network
    }

    /// The class index of every row.
    pub fn predict(&self, x: &Rows) -> Result<Vec<usize>> {
        let out = self.network.predict(x)?;
        let c = self.classes.len();
        Ok(out
            .chunks_exact(c)
            .map(|row| {
                let mut best = 0;
                for (k, v) in row.iter().enumerate() {
                    if *v > row[best] {
                        best = k;
                    }
                }
                best
            })
            .collect())
    }

    /// The class label of every row.
    pub fn classify(&self, x: &Rows) -> Result<Vec<String>> {
        Ok(self
            .predict(x)?
            .into_iter()
            .map(|k| self.classes[k].clone())
            .collect())
    }
}
