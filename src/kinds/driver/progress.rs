//! The progress of a long computation (the capsize-risk kind's simulated study, the roll
//! simulation), for a front end to show: a [`Progress`] handle that the front end makes,
//! passes into the run ([`crate::api::run_watched`]) and reads while it waits, and that the
//! kinds bump from any thread. Computations on one handle at once (a base case and its design
//! variants) add up: the counts restart only when none is running. Two runs with two handles
//! (two studies in one process) do not share their counts. The kinds know no terminal; the
//! CLI turns the counts into its progress line.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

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

/// The counts behind a handle.
#[derive(Debug)]
struct Counts {
    active: AtomicU64,
    done: AtomicU64,
    total: AtomicU64,
    runs: AtomicU64,
    capsizes: AtomicU64,
    unit: Mutex<&'static str>,
    /// A stop was asked for (kept until the handle is dropped).
    stop: AtomicBool,
}

/// A handle on the progress of one run: cheap to clone (the clones share the counts), safe to
/// bump from any thread.
///
/// # Examples
/// ```
/// use seakeep::kinds::progress::Progress;
/// let p = Progress::new();
/// assert_eq!(p.status(), None);
/// p.start(3, "realisations");
/// p.part_done();
/// p.ran(1, 0);
/// assert_eq!(p.status().map(|s| (s.done, s.total, s.runs)), Some((1, 3, 1)));
/// p.finish();
/// assert_eq!(p.status(), None);
/// ```
#[derive(Debug, Clone)]
pub struct Progress(Arc<Counts>);

impl Default for Progress {
    fn default() -> Self {
        Self::new()
    }
}

/// Two handles are the same when they share their counts.
impl PartialEq for Progress {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Progress {
    /// A handle with nothing running.
    pub fn new() -> Self {
        Self(Arc::new(Counts {
            active: AtomicU64::new(0),
            done: AtomicU64::new(0),
            total: AtomicU64::new(0),
            runs: AtomicU64::new(0),
            capsizes: AtomicU64::new(0),
            unit: Mutex::new("parts"),
            stop: AtomicBool::new(false),
        }))
    }

    /// Asks the run on this handle to stop: the long kinds look between realisations and
    /// every [`crate::models::roll_sim::STOP_CHECK_STEPS`] time steps, and the run returns
    /// [`crate::api::Problems::Interrupted`]. From any thread; it cannot be undone.
    ///
    /// ```
    /// use seakeep::api::{self, Input, Problems};
    /// use seakeep::kinds::{Detail, Progress};
    /// let progress = Progress::new();
    /// progress.stop();
    /// let input = Input::json(api::template("roll-simulation")?);
    /// let r = api::run_watched(&input, Detail::Results, &progress);
    /// assert!(matches!(r, Err(Problems::Interrupted)));
    /// # Ok::<(), api::Problems>(())
    /// ```
    pub fn stop(&self) {
        self.0.stop.store(true, Ordering::Relaxed);
    }

    /// Whether a stop was asked for.
    pub fn stopped(&self) -> bool {
        self.0.stop.load(Ordering::Relaxed)
    }

    /// The flag [`Progress::stop`] sets, for a model's loop to look at.
    pub fn stop_flag(&self) -> &AtomicBool {
        &self.0.stop
    }

    /// Starts a computation of `total` parts, each a `unit` ("scatter columns"): the counts
    /// restart at zero when no other computation on this handle is running, and `total` is
    /// added to them.
    pub fn start(&self, total: u64, unit: &'static str) {
        let c = &self.0;
        if let Ok(mut u) = c.unit.lock() {
            if c.active.fetch_add(1, Ordering::SeqCst) == 0 {
                c.done.store(0, Ordering::SeqCst);
                c.runs.store(0, Ordering::SeqCst);
                c.capsizes.store(0, Ordering::SeqCst);
                c.total.store(0, Ordering::SeqCst);
            }
            c.total.fetch_add(total, Ordering::SeqCst);
            *u = unit;
        }
    }

    /// Counts `runs` simulations of which `capsizes` capsized.
    pub fn ran(&self, runs: u64, capsizes: u64) {
        self.0.runs.fetch_add(runs, Ordering::Relaxed);
        self.0.capsizes.fetch_add(capsizes, Ordering::Relaxed);
    }

    /// Counts one finished part.
    pub fn part_done(&self) {
        self.0.done.fetch_add(1, Ordering::Relaxed);
    }

    /// Ends one computation started by [`Progress::start`].
    pub fn finish(&self) {
        // never below zero, even for a finish without its start
        let _ = self
            .0
            .active
            .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |n| n.checked_sub(1));
    }

    /// The status of the running computation, if any.
    pub fn status(&self) -> Option<Status> {
        let c = &self.0;
        (c.active.load(Ordering::Relaxed) > 0).then(|| Status {
            done: c.done.load(Ordering::Relaxed),
            total: c.total.load(Ordering::Relaxed),
            unit: c.unit.lock().map_or("parts", |u| *u),
            runs: c.runs.load(Ordering::Relaxed),
            capsizes: c.capsizes.load(Ordering::Relaxed),
        })
    }
}
