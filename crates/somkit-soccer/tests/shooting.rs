use somkit_soccer::sim::{shoot, trial_rng, wrap, GOAL_CENTRE};
use somkit_soccer::{
    collect, collect_goals, evaluate, Collection, Encoding, GoalCentre, Outcome, RandomShot,
    RbfSettings, RbfShooter, Shooter, ShotFrame, SimParams, Situation, SoccerError, SomSettings,
    SomShooter, Trial, WidestGap, P2,
};

fn empty_field(ball: P2) -> Trial {
    // Defenders far off to the side, out of every shot's way.
    Trial {
        situation: Situation {
            ball,
            defenders: [P2::new(2.0, 0.85), P2::new(2.0, -0.85)],
        },
        rotation: [0.0, 0.0],
    }
}

#[test]
fn shots_score_only_between_the_posts() {
    let p = SimParams {
        defender_speed: 1e-9,
        ..SimParams::default()
    };
    let t = empty_field(P2::new(1.2, 0.3));
    let (a, b) = t.situation.post_headings(&p);
    let span = wrap(b - a);
    assert!(span > 0.0 && span < 0.5);
    for k in 1..20 {
        let h = wrap(a + span * k as f64 / 20.0);
        assert_eq!(shoot(&p, &t, h, 0).outcome, Outcome::Goal, "inside {k}");
    }
    assert_eq!(shoot(&p, &t, wrap(a - 0.05), 0).outcome, Outcome::Missed);
    assert_eq!(shoot(&p, &t, wrap(b + 0.05), 0).outcome, Outcome::Missed);
    // Away from the goal: off the far end of the field.
    assert_eq!(shoot(&p, &t, 0.0, 0).outcome, Outcome::Missed);
    // A slow ball stops on the field.
    let slow = SimParams {
        ball_speed: 0.3,
        ..p.clone()
    };
    assert_eq!(
        shoot(
            &slow,
            &t,
            GoalCentre.aim(&slow, &t.situation, &mut trial_rng(0, 0, 0)),
            0
        )
        .outcome,
        Outcome::Stopped
    );
}

#[test]
fn a_defender_on_the_line_blocks_and_a_fast_one_intercepts() {
    let p = SimParams::default();
    let ball = P2::new(1.2, 0.0);
    let on_line = Trial {
        situation: Situation {
            ball,
            defenders: [P2::new(0.5, 0.0), P2::new(2.0, 0.85)],
        },
        rotation: [0.0, 0.0],
    };
    assert_eq!(
        shoot(&p, &on_line, std::f64::consts::PI, 0).outcome,
        Outcome::Blocked { defender: 0 }
    );
    // 0.25 m off the line: a static defender misses the ball, a fast one gets there.
    let off = Trial {
        situation: Situation {
            ball,
            defenders: [P2::new(0.4, 0.25), P2::new(2.0, 0.85)],
        },
        rotation: [0.0, 0.0],
    };
    let still = SimParams {
        defender_speed: 1e-9,
        ..p.clone()
    };
    assert_eq!(
        shoot(&still, &off, std::f64::consts::PI, 0).outcome,
        Outcome::Goal
    );
    let fast = SimParams {
        defender_speed: 2.0,
        ..p.clone()
    };
    let shot = shoot(&fast, &off, std::f64::consts::PI, 10);
    assert_eq!(shot.outcome, Outcome::Blocked { defender: 0 });
    assert!(shot.ball_path.len() > 2 && shot.defender_paths[0].len() == shot.ball_path.len());
}

#[test]
fn calibration_gives_the_papers_random_rate() {
    // The calibrated defaults: uniformly random shots within the posts score 59.7 % (the
    // paper's 597 of 1000) within the 95 % interval of 4,000 trials.
    let r = evaluate(&RandomShot, &SimParams::default(), 4000, 11).unwrap();
    assert!(r.low <= 0.597 && 0.597 <= r.high, "{r:?}");
}

#[test]
fn the_inputs_follow_the_papers_geometry() {
    let p = SimParams::default();
    let ball = P2::new(1.0, 0.0);
    let enc = Encoding::default();
    // A defender straight towards the goal has angle 0; one at +y, seen from the ball
    // looking at the goal, is 90° clockwise: −1/2. Sorted by angle it comes first.
    let x = enc.inputs(&p, ball, [P2::new(0.5, 0.0), P2::new(1.0, 0.4)]);
    let want = [0.4 / p.diagonal(), -0.5, 0.5 / p.diagonal(), 0.0];
    assert!(
        x.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-12),
        "{x:?}"
    );
    assert_eq!(
        x,
        enc.inputs(&p, ball, [P2::new(1.0, 0.4), P2::new(0.5, 0.0)])
    );
    let placed = Encoding {
        order: somkit_soccer::DefenderOrder::AsPlaced,
        ..enc
    };
    let x = placed.inputs(&p, ball, [P2::new(0.5, 0.0), P2::new(1.0, 0.4)]);
    assert!((x[1]).abs() < 1e-12 && (x[3] + 0.5).abs() < 1e-12);
    // Frames: the goal centre is θs = 0 in both when the ball is on the x axis.
    let s = Situation {
        ball,
        defenders: [P2::new(0.5, 0.3), P2::new(0.5, -0.3)],
    };
    let h = ball.bearing(GOAL_CENTRE);
    for frame in [ShotFrame::Field, ShotFrame::RelativeToGoal] {
        assert!(frame.angle(&s, h).abs() < 1e-12);
        assert!((frame.heading(&s, frame.angle(&s, h + 0.1)) - wrap(h + 0.1)).abs() < 1e-12);
    }
}

#[test]
fn widest_gap_aims_away_from_the_defenders() {
    let p = SimParams::default();
    let ball = P2::new(1.0, 0.0);
    // One defender covers the centre and the lower half; the gap is towards +y.
    let s = Situation {
        ball,
        defenders: [P2::new(0.5, -0.03), P2::new(2.0, 0.85)],
    };
    let h = WidestGap.aim(&p, &s, &mut trial_rng(0, 0, 0));
    let end = P2::new(0.0, ball.y + (h.tan()) * (0.0 - ball.x));
    assert!(end.y > 0.03 && end.y < 0.2, "{end:?}");
}

#[test]
fn learned_shooters_train_and_are_deterministic_at_any_thread_count() {
    let p = SimParams::default();
    let enc = Encoding {
        frame: ShotFrame::RelativeToGoal,
        ..Encoding::default()
    };
    let data = collect(&p, &enc, 1000, 1).unwrap();
    assert!(data.goals() > 500 && data.goals() < 700, "{}", data.goals());
    let rbf = RbfShooter::train(&data, &RbfSettings::default()).unwrap();
    assert_eq!(rbf.network().units(), 30);
    let som = SomShooter::train(&data, &SomSettings::default()).unwrap();
    let run = || {
        (
            collect(&p, &enc, 300, 5).unwrap(),
            evaluate(&rbf, &p, 300, 2).unwrap(),
            evaluate(&som, &p, 300, 2).unwrap(),
            evaluate(&RandomShot, &p, 300, 2).unwrap(),
        )
    };
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    assert_eq!(one.install(run), run());
    // Relative to the goal the learned shooters do better than shooting at random.
    let random = evaluate(&RandomShot, &p, 2000, 9).unwrap();
    for s in [&rbf as &dyn Shooter, &som] {
        let r = evaluate(s, &p, 2000, 9).unwrap();
        assert!(
            r.rate > random.rate,
            "{}: {} vs {}",
            r.shooter,
            r.rate,
            random.rate
        );
    }
}

#[test]
fn bad_input_gets_clear_errors() {
    let empty = Collection {
        trials: 10,
        inputs: vec![],
        angles: vec![],
        encoding: Encoding::default(),
    };
    assert_eq!(
        RbfShooter::train(&empty, &RbfSettings::default())
            .unwrap_err()
            .to_string(),
        "the training set is empty: none of the 10 collection trials scored"
    );
    assert!(matches!(
        SomShooter::train(&empty, &SomSettings::default()).unwrap_err(),
        SoccerError::EmptyTrainingSet { .. }
    ));
    let bad = SimParams {
        defender_speed: f64::NAN,
        ..SimParams::default()
    };
    assert_eq!(
        evaluate(&GoalCentre, &bad, 10, 0).unwrap_err().to_string(),
        "invalid parameter defender_speed = NaN: must be finite and positive"
    );
    let bad = SimParams {
        defender_fraction: (0.9, 0.1),
        ..SimParams::default()
    };
    assert!(collect(&bad, &Encoding::default(), 10, 0).is_err());
    // More units than distinct goals: the RBF error comes through.
    let p = SimParams::default();
    let tiny = collect(&p, &Encoding::default(), 20, 0).unwrap();
    let err = RbfShooter::train(
        &tiny,
        &RbfSettings {
            units: 500,
            ..RbfSettings::default()
        },
    )
    .unwrap_err();
    assert!(matches!(err, SoccerError::Rbf(_)), "{err}");
}

#[test]
fn one_set_of_goals_serves_every_encoding() {
    let p = SimParams::default();
    let goals = collect_goals(&p, 300, 4).unwrap();
    assert!(goals.iter().all(|g| g.trial.situation.ball.x > 0.0));
    for frame in [ShotFrame::Field, ShotFrame::RelativeToGoal] {
        let enc = Encoding {
            frame,
            ..Encoding::default()
        };
        let c = Collection::from_goals(&p, &goals, 300, &enc);
        assert_eq!(c, collect(&p, &enc, 300, 4).unwrap());
        assert_eq!(c.goals(), goals.len());
    }
}
