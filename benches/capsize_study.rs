//! The capsize study as the seed ran it, `workbooks/studies/capsize_risk_frigate_full.xlsx`
//! (three speeds, 13 heading bins, the Bales scattergram, 10/20 realisations of 30 minutes,
//! 200 components at dt = 0.05 s), timed as whole runs: one with one thread, then three with
//! the machine's threads (median). Not criterion: a run takes minutes, and criterion's ten
//! samples minimum would take an hour. Results: docs/PERFORMANCE.md.
//!
//! ```text
//! cargo bench --bench capsize_study
//! ```

use seakeep::api::{run, Input};
use std::time::Instant;

fn timed(threads: usize) -> (f64, f64, f64) {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/workbooks/studies/capsize_risk_frigate_full.xlsx"
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool");
    let start = Instant::now();
    let doc = pool
        .install(|| run(&Input::file(path)))
        .expect("the study runs");
    let seconds = start.elapsed().as_secs_f64();
    let n = doc.result("n_simulations").unwrap_or(f64::NAN);
    let p = doc
        .result("capsize_probability_exposure")
        .unwrap_or(f64::NAN);
    (seconds, n, p)
}

fn main() {
    // `cargo test --benches` runs benches with --bench absent: do nothing then
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let (t1, n, p1) = timed(1);
    println!(
        "capsize study, 1 thread: {t1:.1} s, {n} simulations, {:.1} ms per simulation, P(C_D) {p1:.4e}",
        1e3 * t1 / n
    );
    let mut runs: Vec<f64> = Vec::new();
    for i in 0..3 {
        let (t, n2, p) = timed(cores);
        assert_eq!(n2, n, "the same simulations with any thread count");
        assert_eq!(p, p1, "the same risk with any thread count");
        println!("capsize study, {cores} threads, run {}: {t:.1} s", i + 1);
        runs.push(t);
    }
    runs.sort_by(f64::total_cmp);
    let median = runs[1];
    println!(
        "capsize study, {cores} threads: median {median:.1} s of 3 runs ({:.1} ms per simulation), speed-up {:.2}× over 1 thread",
        1e3 * median / n,
        t1 / median
    );
}
