//! The command-line grammar: one subcommand per job.

use anyhow::Result;
use clap::{Parser, Subcommand};

use crate::commands::{
    assign, classify, colours, digits, enumerate, explore, forage, map, reproduce, roles, route,
    shoot, simulate, train,
};
use crate::distributed;
use crate::training::TrainPlan;

/// Self-organizing maps and SOM-based multi-robot task assignment.
#[derive(Parser, Debug)]
#[command(name = "somkit", version, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Train a map on a data file; write the model, metrics.json and pictures.
    Train(train::TrainArgs),
    /// Best-matching unit and distance of every sample under a saved model.
    Map(map::MapArgs),
    /// Write one self-contained HTML page to explore a saved map with its data.
    Explore(explore::ExploreArgs),
    /// Label samples with a labelled model (majority vote of the best-matching unit).
    Classify(classify::ClassifyArgs),
    /// The report's colour experiments: 5 greys, 16 colours, learning rate against convergence.
    #[command(name = "colors", alias = "colours")]
    Colours(colours::ColoursArgs),
    /// The report's MNIST experiment: feature map, loss per learning-rate schedule, accuracy.
    Digits(digits::DigitsArgs),
    /// Assign robots to targets with the SOM, exactly, or at random, and draw the result.
    Assign(assign::AssignArgs),
    /// Enumerate every arrangement of an instance: count, moments, histogram, normality.
    Enumerate(enumerate::EnumerateArgs),
    /// Simulate a scenario (moving targets, breakdowns) with the K·M-neuron SOM and baselines.
    Simulate(simulate::SimulateArgs),
    /// Foraging in unknown grid worlds: FCGA, its baselines and the SOM planners.
    Forage(forage::ForageArgs),
    /// Solve a depot multiple-TSP benchmark instance (min-max or min-sum) and draw the routes.
    Route(route::RouteArgs),
    /// Role assignment with heterogeneous robots: exact, greedy and SOM on random and soccer
    /// instances, with tables, JSON and pictures.
    Roles(roles::RolesArgs),
    /// The shooting experiment: collect random shots, train the RBF and supervised-SOM
    /// decisions, evaluate them and the baselines, and draw the shots.
    Shoot(shoot::ShootArgs),
    /// Run every experiment of the report and write REPORT.md beside the pictures.
    Reproduce(reproduce::ReproduceArgs),
}

impl Command {
    /// Runs the subcommand.
    pub fn run(self) -> Result<()> {
        match self {
            Command::Train(a) if a.distributed => distributed::run(|| TrainPlan::from_args(a)),
            Command::Train(a) => train::run(a),
            Command::Map(a) => map::run(a),
            Command::Explore(a) => explore::run(a),
            Command::Classify(a) => classify::run(a),
            Command::Colours(a) => colours::run(a),
            Command::Digits(a) => digits::run(a),
            Command::Assign(a) => assign::run(a),
            Command::Enumerate(a) => enumerate::run(a),
            Command::Simulate(a) => simulate::run(a),
            Command::Forage(a) => forage::run(a),
            Command::Reproduce(a) => reproduce::run(a),
            Command::Route(a) => route::run(a),
            Command::Roles(a) => roles::run(a),
            Command::Shoot(a) => shoot::run(a),
        }
    }
}

#[cfg(all(test, not(feature = "mpi")))]
mod tests {
    use super::*;

    #[test]
    fn without_the_mpi_feature_distributed_says_how_to_get_it() {
        let cli = Cli::try_parse_from([
            "somkit",
            "train",
            "--input",
            "data.npy",
            "--rows",
            "2",
            "--cols",
            "2",
            "--mode",
            "batch",
            "--distributed",
        ])
        .unwrap();
        let e = cli.command.run().unwrap_err().to_string();
        assert!(e.contains("--features mpi"), "{e}");
    }
}
