//! A long run stops soon after its `Progress` handle is asked to (the Python package's
//! Ctrl-C): between realisations and every `STOP_CHECK_STEPS` time steps, in the roll
//! simulation and in the capsize study that simulates.

use seakeep::api::{self, Input, Problems};
use seakeep::kinds::{Detail, Progress};
use std::time::{Duration, Instant};

/// Starts `doc` on a thread, waits until it has run a few realisations, asks it to stop and
/// returns the outcome with the time from the stop to the return.
fn stop_while_running(doc: serde_json::Value) -> (Result<(), Problems>, Duration) {
    let progress = Progress::new();
    let p = progress.clone();
    let worker = std::thread::spawn(move || {
        api::run_watched(&Input::json(doc), Detail::Results, &p).map(|_| ())
    });
    let started = Instant::now();
    while progress.status().is_none_or(|s| s.runs < 2) {
        assert!(
            !worker.is_finished(),
            "the run ended before it could be stopped"
        );
        assert!(started.elapsed() < Duration::from_secs(120), "no progress");
        std::thread::sleep(Duration::from_millis(20));
    }
    let at = Instant::now();
    progress.stop();
    let out = worker.join().expect("the run's thread");
    (out, at.elapsed())
}

#[test]
fn a_long_roll_simulation_stops_within_a_second() {
    let mut doc = api::template("roll-simulation").expect("template");
    // far more work than the test waits for: 4 000 realisations of 3 h
    doc["sheets"]["Roll simulation"]["duration_s"] = 10_800.0.into();
    for row in doc["sheets"]["Conditions"]["rows"]
        .as_array_mut()
        .expect("rows")
    {
        row["realisations"] = 2000.0.into();
    }
    let (out, took) = stop_while_running(doc);
    assert!(matches!(out, Err(Problems::Interrupted)), "{out:?}");
    assert!(took < Duration::from_secs(1), "stopped after {took:?}");
}

#[test]
fn a_simulated_capsize_study_stops_within_a_second() {
    let mut doc = api::template("capsize-risk").expect("template");
    let main = &mut doc["sheets"]["Capsize risk"];
    main["samples_source"] = "simulate".into();
    main["simulation_duration_h"] = 0.5.into();
    main["realisations"] = 20.0.into();
    main["realisations_high"] = 40.0.into();
    let (out, took) = stop_while_running(doc);
    assert!(matches!(out, Err(Problems::Interrupted)), "{out:?}");
    assert!(took < Duration::from_secs(1), "stopped after {took:?}");
}

#[test]
fn a_run_whose_handle_is_not_stopped_is_not_interrupted() {
    let doc = api::template("roll-simulation").expect("template");
    let progress = Progress::new();
    let r = api::run_watched(&Input::json(doc), Detail::Results, &progress);
    assert!(r.is_ok(), "{:?}", r.err());
    assert!(!progress.stopped());
}
