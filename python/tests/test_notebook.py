"""A study as an engineer writes it in a notebook, cell by cell: a template run, a sweep of one
key into a DataFrame of results with their units, a mistake caught as ``InputError``, and a
long simulation watched and then interrupted with Ctrl-C.

Run by the Rust test ``tests/python.rs`` (``cargo test``) with the package installed.
"""

import os
import signal
import threading
import time

import pytest

import seakeep


def test_a_notebook_study():
    pd = pytest.importorskip("pandas")

    # [1] the example input of a kind, run as it is
    ship = seakeep.template("short-term")
    base = seakeep.run(ship)
    assert base["ok"] and base["kind"] == "short-term"

    # [2] a sweep of the metacentric height: one document per value
    main = next(name for name, sheet in ship["sheets"].items() if "gm_m" in sheet)
    docs = []
    for gm in (0.8, 1.2, 1.6, 2.0):
        ship["sheets"][main]["gm_m"] = gm
        docs.append(seakeep.run(ship))

    # [3] the results as a DataFrame, one row per value, with their units
    df = seakeep.to_pandas(docs)
    df.insert(0, "gm_m", [0.8, 1.2, 1.6, 2.0])
    assert df.shape[0] == 4
    assert df.attrs["units"]["roll_rms_deg"] == "deg"
    assert df.attrs["units"]["roll_period_s"] == "s"
    # a stiffer ship rolls faster: the natural period falls as GM grows
    assert df["roll_period_s"].is_monotonic_decreasing
    assert df["roll_period_s"].iloc[0] > df["roll_period_s"].iloc[-1]

    # [4] a table of one of them, with its column units
    rao = seakeep.to_pandas(docs[0], "rao")
    assert rao.attrs["units"]["omega_rad_s"] == "rad/s"
    assert "heave" in rao.attrs["descriptions"]["heave_amp_m_m"]

    # [5] a typo in a value is an InputError that names the key and where it is
    ship["sheets"][main]["gm_m"] = "about two"
    with pytest.raises(seakeep.InputError) as e:
        seakeep.run(ship)
    assert any("gm_m" in p["location"] + p["message"] for p in e.value.problems)
    assert any(p["location"].startswith("/sheets/") for p in e.value.problems)


def test_a_long_simulation_reports_progress_and_stops_on_ctrl_c():
    # [6] a roll simulation far longer than anyone waits for: thousands of realisations of 3 h
    sim = seakeep.template("roll-simulation")
    sim["sheets"]["Roll simulation"]["duration_s"] = 10800.0
    for row in sim["sheets"]["Conditions"]["rows"]:
        row["realisations"] = 2000.0
    seen = []

    def interrupted_after(seconds, **options):
        """Runs the simulation, presses Ctrl-C after `seconds`; the time until it stopped."""
        pressed = {}

        def ctrl_c():
            pressed["at"] = time.monotonic()
            os.kill(os.getpid(), signal.SIGINT)

        # Python's own Ctrl-C handler, as in a terminal or a notebook: a process started in
        # the background (as CI may start the tests) inherits SIGINT ignored, and Python then
        # leaves it so
        previous = signal.signal(signal.SIGINT, signal.default_int_handler)
        timer = threading.Timer(seconds, ctrl_c)
        timer.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                seakeep.run(sim, **options)
            stopped = time.monotonic()
        finally:
            timer.cancel()
            signal.signal(signal.SIGINT, previous)
        assert "at" in pressed, "the run ended before Ctrl-C"
        return stopped - pressed["at"]

    # without a progress callback (the engine's wait looks for the signal) and with one
    took = interrupted_after(1.0, progress=None)
    assert took < 1.0, f"stopped {took:.2f} s after Ctrl-C"
    took = interrupted_after(2.0, progress=seen.append)
    assert took < 1.0, f"stopped {took:.2f} s after Ctrl-C"
    # the progress callback saw the realisations going by
    assert seen, "no progress reported"
    last = seen[-1]
    assert last["unit"] == "realisations" and last["total"] >= 4000
    assert 0 < last["runs"] < last["total"]

    # [7] the session goes on: a short run afterwards works
    assert seakeep.run(seakeep.template("short-term"))["ok"]
