//! `--clusters K` and `--cluster-method`: grouping a saved map's units into regions
//! (`somkit::cluster`), so that each sample gets the cluster of its best-matching unit.

use anyhow::{Context, Result};
use clap::Args;
use somkit::{ClusterCount, ClusterMethod, Clustering, Named, Som};

use crate::args::named;

/// Largest k that `--clusters auto` tries.
pub const AUTO_MAX: usize = 10;

/// The clustering flags.
#[derive(Args, Debug, Clone, Default)]
pub struct ClusterArgs {
    /// Cluster the map's units and add each sample's cluster: K clusters, or `auto` for the
    /// k from 2 to 10 of lowest Davies–Bouldin index.
    #[arg(long, value_name = "K", value_parser = parse_count)]
    pub clusters: Option<ClusterCount>,
    /// How `--clusters` groups the units.
    #[arg(long, value_parser = named::<ClusterMethod>(), default_value_t = ClusterMethod::Ward, value_name = "METHOD")]
    pub cluster_method: ClusterMethod,
}

impl ClusterArgs {
    /// The clustering `--clusters` asks for, or `None` without it.
    pub fn fit(&self, som: &Som, seed: u64) -> Result<Option<Clustering>> {
        let Some(count) = self.clusters else {
            return Ok(None);
        };
        self.cluster_method
            .fit(som, count, seed)
            .map(Some)
            .context("cannot cluster the map (--clusters)")
    }

    /// The method's name as the flag spells it.
    pub fn method_name(&self) -> &'static str {
        self.cluster_method.name()
    }
}

/// `--clusters`: a positive number, or `auto`.
fn parse_count(text: &str) -> Result<ClusterCount, String> {
    if text.eq_ignore_ascii_case("auto") {
        return Ok(ClusterCount::DaviesBouldin {
            min: 2,
            max: AUTO_MAX,
        });
    }
    match text.parse::<usize>() {
        Ok(k) if k >= 1 => Ok(ClusterCount::Fixed(k)),
        _ => Err(format!(
            "must be a number of clusters (1 or more) or `auto`, not {text:?}"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use somkit::Grid;

    #[test]
    fn counts_parse() {
        assert_eq!(parse_count("3"), Ok(ClusterCount::Fixed(3)));
        assert_eq!(
            parse_count("AUTO"),
            Ok(ClusterCount::DaviesBouldin { min: 2, max: 10 })
        );
        assert!(parse_count("0").is_err());
        assert!(parse_count("-2").is_err());
        assert!(parse_count("many").is_err());
    }

    #[test]
    fn both_methods_split_two_groups() {
        let som = Som::new(
            Grid::line(6).unwrap(),
            1,
            vec![0.0, 0.1, 0.2, 5.0, 5.1, 5.2],
        )
        .unwrap();
        for method in [ClusterMethod::Ward, ClusterMethod::KMeans] {
            let args = ClusterArgs {
                clusters: Some(ClusterCount::Fixed(2)),
                cluster_method: method,
            };
            let c = args.fit(&som, 1).unwrap().unwrap();
            assert_eq!(c.clusters.of_units(), &[0, 0, 0, 1, 1, 1], "{method:?}");
        }
        let none = ClusterArgs::default();
        assert!(none.fit(&som, 1).unwrap().is_none());
        let too_many = ClusterArgs {
            clusters: Some(ClusterCount::Fixed(7)),
            ..ClusterArgs::default()
        };
        let e = format!("{:#}", too_many.fit(&som, 1).unwrap_err());
        assert!(e.contains("--clusters") && e.contains("6 units"), "{e}");
    }
}
