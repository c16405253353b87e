#!/usr/bin/env python3
"""Whole CLI runs side by side: `check --json` and `run` of the worked examples and of a
generated availability case of 17 x 18 scatter cells x 8 headings x 20 locations without
variants, for one or two builds, interleaved (A B A B ...) so that both see the same machine
noise. Prints the median and the range of the wall times and the peak resident memory
(from wait4's rusage) per case and build. Not part of .ci/run; figures go to
docs/PERFORMANCE.md.

    python3 tools/bench_cli.py target/release/seakeep [OLD_BUILD] [--runs 15]

The generated case is written to a temporary folder from `seakeep template availability
--json` (its 17 x 18 IACS scatter and 8 headings) with 20 locations in place of the
template's 4.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

EXAMPLES = ["availability_fast_ferry", "operability_frigate", "long_term_vbm_s175",
            "short_term_fast_ferry"]


def hidden_size_case(exe, folder):
    """The availability template with 20 locations (alternating horizontal and vertical,
    spread along the ship, on and off the centreline) and no variants."""
    path = os.path.join(folder, "template.json")
    subprocess.run([exe, "template", "availability", "--json", "-o", path, "--force"],
                   check=True, capture_output=True)
    with open(path) as f:
        doc = json.load(f)
    doc["sheets"]["Locations"]["rows"] = [
        {"name": f"location {i + 1}", "kind": "vertical" if i % 2 else "horizontal",
         "x_m": 10.0 + 4.0 * i, "y_m": (-1) ** i * 2.0 * (i % 5), "z_m": 3.0 + 0.3 * i}
        for i in range(20)]
    doc["sheets"].pop("Variants", None)
    out = os.path.join(folder, "availability_17x18x8x20.json")
    with open(out, "w") as f:
        json.dump(doc, f)
    return out


def timed(args):
    """Wall time (s) and peak resident memory (KiB) of one process."""
    start = time.perf_counter()
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"failed: {' '.join(args)}")
    return wall, usage.ru_maxrss


def main():
    argv = sys.argv[1:]
    runs = 15
    if "--runs" in argv:
        i = argv.index("--runs")
        runs = int(argv[i + 1])
        del argv[i:i + 2]
    builds = argv
    if not builds:
        raise SystemExit(__doc__)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    with tempfile.TemporaryDirectory() as tmp:
        inputs = [os.path.join(root, "workbooks", f"{e}.xlsx") for e in EXAMPLES]
        inputs.append(hidden_size_case(builds[0], tmp))
        print(f"{runs} runs per case and build, interleaved; median [min, max] ms, peak RSS MiB")
        for inp in inputs:
            name = os.path.splitext(os.path.basename(inp))[0]
            for cmd in ["check", "run"]:
                times = {b: [] for b in builds}
                rss = {b: 0 for b in builds}
                for _ in range(runs):
                    for b in builds:
                        out = os.path.join(tmp, "out", os.path.basename(b))
                        os.makedirs(out, exist_ok=True)
                        json_out = os.path.join(out, "doc.json")
                        args = ([b, "check", inp, "--json", json_out, "--quiet"] if cmd == "check"
                                else [b, "run", inp, "-o", out + "/", "--json", json_out,
                                      "--quiet"])
                        wall, peak = timed(args)
                        times[b].append(wall * 1000.0)
                        rss[b] = max(rss[b], peak)
                cells = []
                for b in builds:
                    t = times[b]
                    cells.append(f"{statistics.median(t):.1f} [{min(t):.1f}, {max(t):.1f}] "
                                 f"{rss[b] / 1024:.0f} MiB")
                ratio = ""
                if len(builds) == 2:
                    ratio = (f"  {statistics.median(times[builds[1]]) / statistics.median(times[builds[0]]):.2f}x")
                print(f"{name:32} {cmd:5} " + " | ".join(cells) + ratio)


if __name__ == "__main__":
    main()
