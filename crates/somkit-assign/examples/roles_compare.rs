//! The role-assignment comparison: exact, greedy and the two SOMs on seeded random
//! heterogeneous instances (K ∈ {3, 5, 7}, M = K and M = 2K) and on the robot-soccer
//! scenario, with zero-benefit and forbidden unqualified pairs.
//!
//! `cargo run --release -p somkit-assign --example roles_compare [instances]`
use somkit_assign::roles::generate::RoleGenerator;
use somkit_assign::roles::{
    compare, soccer, Benefit, CompareSettings, RoleComparison, TaskValue, TravelCost, Unqualified,
};

fn print(c: &RoleComparison) {
    println!(
        "\n{} ({} robots, {} tasks, {} instances, unqualified pairs {:?}, {} breakdown(s))\n",
        c.label, c.robots, c.tasks, c.instances, c.unqualified, c.breakdowns
    );
    println!("| method | benefit / opt | worst | unqualified | unserved | more unserved than opt | distance | makespan | µs/solve | kept after breakdown |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for r in &c.rows {
        println!(
            "| {} | {:.3} | {:.3} | {:.2} | {:.2} | {:.1} % | {:.3} | {:.3} | {:.1} | {} |",
            r.name,
            r.benefit_ratio,
            r.worst_ratio,
            r.unqualified,
            r.unserved,
            100.0 * r.excess_unserved_share,
            r.distance,
            r.makespan,
            r.micros,
            r.kept_after_breakdown
                .map_or("-".into(), |k| format!("{k:.3}"))
        );
    }
}

fn main() -> Result<(), somkit_assign::AssignError> {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    for unqualified in [Unqualified::Zero, Unqualified::Forbidden] {
        let settings = CompareSettings {
            unqualified,
            ..CompareSettings::default()
        };
        for k in [3, 5, 7] {
            for m in [k, 2 * k] {
                let g = RoleGenerator::new(k, m);
                let inst = (0..n).map(|s| g.generate(s).map(|i| (s, i)));
                print(&compare(
                    &format!("random {k} x {m}"),
                    inst,
                    &Benefit::default(),
                    &settings,
                )?);
            }
        }
        let benefit = Benefit {
            qualification: soccer::qualification(),
            reward: &TaskValue,
            cost: &TravelCost::default(),
        };
        let inst = (0..n).map(|s| soccer::random_situation(s).map(|(i, _, _)| (s, i)));
        print(&compare("soccer roles", inst, &benefit, &settings)?);
    }
    Ok(())
}
