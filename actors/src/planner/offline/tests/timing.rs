//! Planning time per command. Printed, never asserted (wall clock varies by machine); run
//! `cargo test --release timing -- --nocapture` for figures that mean something.

use std::time::Instant;

use super::paraphrases::ONE_PEN;
use super::*;

#[test]
fn timing_figures() {
    let planner = one_pen();
    let rounds = if cfg!(debug_assertions) { 3 } else { 50 };
    let mut times = Vec::with_capacity(ONE_PEN.len() * rounds);
    for _ in 0..rounds {
        for (command, _) in ONE_PEN {
            let t0 = Instant::now();
            let result = planner.plan(command);
            times.push(t0.elapsed().as_secs_f64() * 1e6);
            std::hint::black_box(result).ok();
        }
    }
    times.sort_by(f64::total_cmp);
    let at = |q: f64| times[((times.len() - 1) as f64 * q) as usize];
    println!(
        "planning time over {} plans ({}): p50 {:.1} us, p99 {:.1} us, max {:.1} us",
        times.len(),
        if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        },
        at(0.5),
        at(0.99),
        at(1.0)
    );
}
