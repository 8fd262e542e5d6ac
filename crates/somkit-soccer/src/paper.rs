//! The numbers Yang et al. (2007, §4) publish for the shooting experiment.

/// Random shots played to collect the training set.
pub const COLLECTION_TRIALS: usize = 1000;

/// Goals among them: the training set (59.7 %).
pub const COLLECTION_GOALS: usize = 597;

/// Trials of the trained RBF network.
pub const RBF_TRIALS: usize = 300;

/// Goals it scored (74.7 %).
pub const RBF_GOALS: usize = 224;
