//! The progress of a long computation (the capsize-risk kind's simulated study), for a front
//! end to show: counters a kind bumps from any thread and the front end reads while it waits.
//! The kinds know no terminal; the CLI turns these counters into its progress line.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

static ACTIVE: AtomicBool = AtomicBool::new(false);
static DONE: AtomicU64 = AtomicU64::new(0);
static TOTAL: AtomicU64 = AtomicU64::new(0);
static RUNS: AtomicU64 = AtomicU64::new(0);
static CAPSIZES: AtomicU64 = AtomicU64::new(0);
static UNIT: std::sync::Mutex<&'static str> = std::sync::Mutex::new("parts");

/// What has been done so far.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Status {
    /// Parts (e.g. wave-height columns of a study) finished.
    pub done: u64,
    /// Parts to do in all.
    pub total: u64,
    /// What a part is, in the plural ("scatter columns", "realisations").
    pub unit: &'static str,
    /// Simulations run.
    pub runs: u64,
    /// Of them, runs that capsized.
    pub capsizes: u64,
}

/// Starts a computation of `total` parts, each a `unit` ("scatter columns"; the counters
/// restart at zero).
pub fn start(total: u64, unit: &'static str) {
    if let Ok(mut u) = UNIT.lock() {
        *u = unit;
    }
    DONE.store(0, Ordering::Relaxed);
    RUNS.store(0, Ordering::Relaxed);
    CAPSIZES.store(0, Ordering::Relaxed);
    TOTAL.store(total, Ordering::Relaxed);
    ACTIVE.store(true, Ordering::Relaxed);
}

/// Counts `runs` simulations of which `capsizes` capsized.
pub fn ran(runs: u64, capsizes: u64) {
    RUNS.fetch_add(runs, Ordering::Relaxed);
    CAPSIZES.fetch_add(capsizes, Ordering::Relaxed);
}

/// Counts one finished part.
pub fn part_done() {
    DONE.fetch_add(1, Ordering::Relaxed);
}

/// Ends the computation.
pub fn finish() {
    ACTIVE.store(false, Ordering::Relaxed);
}

/// The status of the running computation, if any.
pub fn status() -> Option<Status> {
    ACTIVE.load(Ordering::Relaxed).then(|| Status {
        done: DONE.load(Ordering::Relaxed),
        total: TOTAL.load(Ordering::Relaxed),
        unit: UNIT.lock().map_or("parts", |u| *u),
        runs: RUNS.load(Ordering::Relaxed),
        capsizes: CAPSIZES.load(Ordering::Relaxed),
    })
}
