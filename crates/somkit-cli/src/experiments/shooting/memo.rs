//! What shooting runs on the same seeds share whatever their frame.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use anyhow::Result;
use somkit_soccer::{collect_goals, evaluate, Goal, Rate, Shooter, SimParams};

/// What shooting runs with the default simulator share whatever their frame: the goals of
/// a collection (by trials and seed) and the rates of the shooters that learn nothing (by
/// shooter, trials and seed). The first run that needs one computes it; the others read
/// the same value back, so every result is the one a run on its own gives.
#[derive(Debug, Default)]
pub struct ShootMemo {
    goals: Mutex<HashMap<GoalKey, Arc<Vec<Goal>>>>,
    rates: Mutex<HashMap<RateKey, Rate>>,
}

/// The trials and the seed of a collection.
type GoalKey = (usize, u64);

/// A baseline's stem, the trials and the seed of a set.
type RateKey = (&'static str, usize, u64);

impl ShootMemo {
    /// The goals of `trials` random shots of `seed`.
    pub(super) fn goals(&self, p: &SimParams, trials: usize, seed: u64) -> Result<Arc<Vec<Goal>>> {
        let key = (trials, seed);
        if let Some(g) = lock(&self.goals).get(&key) {
            return Ok(Arc::clone(g));
        }
        let goals = Arc::new(collect_goals(p, trials, seed)?);
        lock(&self.goals).insert(key, Arc::clone(&goals));
        Ok(goals)
    }

    /// The rate of the baseline `stem` on `trials` trials of `seed`.
    pub(super) fn baseline(
        &self,
        (shooter, stem): (&dyn Shooter, &'static str),
        p: &SimParams,
        trials: usize,
        seed: u64,
    ) -> Result<Rate> {
        let key = (stem, trials, seed);
        if let Some(r) = lock(&self.rates).get(&key) {
            return Ok(r.clone());
        }
        let rate = evaluate(shooter, p, trials, seed)?;
        lock(&self.rates).insert(key, rate.clone());
        Ok(rate)
    }
}

/// The map, also after a panic elsewhere (the values are inserted whole).
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

#[cfg(test)]
mod tests {
    use super::super::{experiment, train_rbf, ShootPlan, ShootResult};
    use super::*;
    use crate::output::OutDir;
    use crate::progress::Progress;
    use somkit_soccer::{Collection, ShotFrame};

    fn plan(frame: ShotFrame) -> ShootPlan {
        ShootPlan {
            collect: 120,
            trials: vec![30, 40],
            frame,
            units: 8,
            som: (3, 3),
            sweep: vec![4, 8],
            pictures: 0,
            seed: 5,
        }
    }

    fn numbers(r: &ShootResult) -> serde_json::Value {
        let mut v = serde_json::to_value(r).unwrap();
        v["phase_seconds"] = serde_json::Value::Null;
        v
    }

    fn run(frame: ShotFrame, memo: &ShootMemo) -> ShootResult {
        let dir = tempfile::tempdir().unwrap();
        let out = OutDir::new(dir.path(), false);
        out.begin("shoot").unwrap();
        experiment(&plan(frame), None, &out, &Progress::new(true), memo).unwrap()
    }

    #[test]
    fn runs_sharing_a_memo_give_the_results_of_runs_on_their_own() {
        let memo = ShootMemo::default();
        for frame in [ShotFrame::Field, ShotFrame::RelativeToGoal] {
            let shared = run(frame, &memo);
            let alone = run(frame, &ShootMemo::default());
            assert_eq!(numbers(&shared), numbers(&alone), "{frame:?}");
        }
        // One collection and three baselines on two sets, for both frames.
        assert_eq!(lock(&memo.goals).len(), 1);
        assert_eq!(lock(&memo.rates).len(), 6);
    }

    #[test]
    fn the_sweep_point_of_the_plans_units_is_that_networks_rate() {
        let memo = ShootMemo::default();
        let r = run(ShotFrame::RelativeToGoal, &memo);
        let p = SimParams::default();
        let plan = plan(ShotFrame::RelativeToGoal);
        let goals = memo.goals(&p, plan.collect, plan.seed).unwrap();
        let data = Collection::from_goals(&p, &goals, plan.collect, &plan.encoding());
        let net = train_rbf(&data, plan.units).unwrap();
        let fresh = evaluate(&net, &p, 40, plan.set_seed(1)).unwrap();
        assert_eq!(r.sweep[1].units, plan.units);
        assert_eq!(r.sweep[1].rate, fresh);
        assert_eq!(r.shooters[0].rates[1], fresh);
    }
}
