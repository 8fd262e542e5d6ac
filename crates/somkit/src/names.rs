//! The names of the library's choices — topology, kernel, mode, order, time unit,
//! distance, initialisation, cluster method — spelled once, here, for every front end to read and show.
//!
//! Each choice has a name it is shown by ([`Named::name`], also its `Display`) and may have
//! other names it is read from as well ([`Named::names`]). Reading ([`Named::from_name`],
//! also its `FromStr`) ignores case and treats `-`, `_` and spaces alike.
//!
//! ```
//! use somkit::{Kernel, Named, Topology};
//! assert_eq!("hex".parse::<Topology>()?, Topology::Hexagonal);
//! assert_eq!("Mexican_Hat".parse::<Kernel>()?, Kernel::MexicanHat);
//! assert_eq!(Topology::Hexagonal.name(), "hexagonal");
//! assert_eq!(Kernel::MexicanHat.to_string(), "mexican-hat");
//! let e = "square".parse::<Topology>().unwrap_err();
//! assert_eq!(
//!     e.to_string(),
//!     "unknown topology 'square': expected one of 'rectangular', 'hexagonal'"
//! );
//! # Ok::<(), somkit::UnknownName>(())
//! ```

use std::fmt;

use crate::cluster::ClusterMethod;
use crate::distance::VectorDistance;
use crate::grid::Topology;
use crate::init::Init;
use crate::neighbourhood::Kernel;
use crate::train::{Mode, Order, TimeUnit};

/// A choice whose values have names.
pub trait Named: Sized + Copy + PartialEq + 'static {
    /// What the choice is, in messages ("topology").
    const WHAT: &'static str;

    /// Every value with its names, in the order they are listed to a user.
    const VALUES: &'static [Self];

    /// Every name the value is read from; the first is the one it is shown by.
    fn names(self) -> &'static [&'static str];

    /// The name the value is shown by.
    fn name(self) -> &'static str {
        self.names()[0]
    }

    /// The value called `text` (any of its names; case, `-`, `_` and spaces aside).
    fn from_name(text: &str) -> Result<Self, UnknownName> {
        let wanted = fold(text);
        Self::VALUES
            .iter()
            .copied()
            .find(|v| v.names().iter().any(|n| fold(n) == wanted))
            .ok_or_else(|| UnknownName {
                what: Self::WHAT,
                given: text.to_string(),
                expected: Self::VALUES.iter().map(|v| v.name()).collect(),
            })
    }
}

/// Lower case, with `-` and spaces read as `_`.
fn fold(name: &str) -> String {
    name.trim().to_ascii_lowercase().replace(['-', ' '], "_")
}

/// A name that no value of a choice has.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownName {
    /// What the choice is ("topology").
    pub what: &'static str,
    /// The name given.
    pub given: String,
    /// The names of the values, in order.
    pub expected: Vec<&'static str>,
}

impl fmt::Display for UnknownName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown {} '{}': expected one of ",
            self.what, self.given
        )?;
        for (i, name) in self.expected.iter().enumerate() {
            let sep = if i == 0 { "" } else { ", " };
            write!(f, "{sep}'{name}'")?;
        }
        Ok(())
    }
}

impl std::error::Error for UnknownName {}

/// `Named`, `FromStr` and `Display` for a unit-variant enum from its table of names.
macro_rules! named {
    ($ty:ident, $what:literal, { $($variant:ident => [$($name:literal),+]),+ $(,)? }) => {
        impl Named for $ty {
            const WHAT: &'static str = $what;
            const VALUES: &'static [Self] = &[$($ty::$variant),+];

            fn names(self) -> &'static [&'static str] {
                match self {
                    $($ty::$variant => &[$($name),+]),+
                }
            }
        }

        impl std::str::FromStr for $ty {
            type Err = UnknownName;

            fn from_str(text: &str) -> Result<Self, UnknownName> {
                <$ty as Named>::from_name(text)
            }
        }

        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

named!(Topology, "topology", {
    Rectangular => ["rectangular", "rect"],
    Hexagonal => ["hexagonal", "hex"],
});

impl Topology {
    /// The short name, `rect` or `hex` (read as well as the full one).
    pub fn short_name(self) -> &'static str {
        self.names()[1]
    }
}

named!(ClusterMethod, "cluster method", {
    Ward => ["ward"],
    KMeans => ["kmeans", "k-means"],
});

named!(Kernel, "neighbourhood", {
    Gaussian => ["gaussian"],
    Bubble => ["bubble"],
    MexicanHat => ["mexican-hat"],
    Triangle => ["triangle"],
});

named!(Mode, "training mode", {
    Online => ["online"],
    Batch => ["batch"],
});

named!(Order, "presentation order", {
    Shuffled => ["shuffled", "random"],
    Sequential => ["sequential"],
});

named!(TimeUnit, "time unit", {
    Iteration => ["iteration", "iterations"],
    Epoch => ["epoch", "epochs"],
});

named!(VectorDistance, "distance", {
    Euclidean => ["euclidean"],
    Manhattan => ["manhattan"],
    Chebyshev => ["chebyshev"],
    Cosine => ["cosine"],
});

/// The ways to initialise a codebook, by name; [`InitMethod::Constant`] takes its value
/// from elsewhere ([`InitMethod::with_value`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum InitMethod {
    /// Every weight one value ([`Init::Constant`]).
    Constant,
    /// Uniform within the data's bounding box ([`Init::Uniform`]).
    Uniform,
    /// Drawn samples ([`Init::Samples`]).
    Samples,
    /// The plane of the two leading principal components ([`Init::Pca`]).
    Pca,
}

named!(InitMethod, "initialisation", {
    Constant => ["constant"],
    Uniform => ["uniform", "random"],
    Samples => ["samples", "sample"],
    Pca => ["pca", "linear"],
});

impl InitMethod {
    /// The initialisation, with `value` for every weight of [`InitMethod::Constant`].
    pub fn with_value(self, value: f32) -> Init {
        match self {
            InitMethod::Constant => Init::Constant(value),
            InitMethod::Uniform => Init::Uniform,
            InitMethod::Samples => Init::Samples,
            InitMethod::Pca => Init::Pca,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trips<T: Named + fmt::Debug + std::str::FromStr<Err = UnknownName>>() {
        for &v in T::VALUES {
            for name in v.names() {
                assert_eq!(T::from_name(name).unwrap(), v, "{name}");
                assert_eq!(name.to_uppercase().parse::<T>().unwrap(), v, "{name}");
            }
        }
        let names: Vec<&str> = T::VALUES.iter().flat_map(|v| v.names()).copied().collect();
        let mut folded: Vec<String> = names.iter().map(|n| fold(n)).collect();
        folded.sort();
        folded.dedup();
        assert_eq!(folded.len(), names.len(), "{} names clash", T::WHAT);
        assert!(T::from_name("no such name").is_err());
    }

    #[test]
    fn every_name_reads_back_as_its_value_and_no_two_clash() {
        round_trips::<Topology>();
        round_trips::<Kernel>();
        round_trips::<Mode>();
        round_trips::<Order>();
        round_trips::<TimeUnit>();
        round_trips::<VectorDistance>();
        round_trips::<InitMethod>();
    }

    #[test]
    fn an_unknown_name_lists_the_names_to_use() {
        let e = "gauss".parse::<Kernel>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown neighbourhood 'gauss': expected one of 'gaussian', 'bubble', \
             'mexican-hat', 'triangle'"
        );
    }
}
