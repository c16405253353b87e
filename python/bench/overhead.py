"""The per-call cost of ``seakeep.run`` from Python on the short-term worked example, split
into the native call (Rust run + JSON text, as ``benches/integration.rs`` measures it from
Rust) and the Python side (the dict to and from JSON text). Prints medians and quartiles.

    python python/bench/overhead.py [N]
"""

import json
import pathlib
import statistics
import sys
import time

import seakeep
from seakeep import _seakeep

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = str(ROOT / "workbooks" / "short_term_fast_ferry.xlsx")


def timed(f, n):
    f()  # warm-up
    t = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        t.append((time.perf_counter() - t0) * 1e3)
    q = statistics.quantiles(t, n=4)
    return statistics.median(t), q[0], q[2]


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 50
    text = _seakeep.run(EXAMPLE, True, [])[1]
    rows = [
        ("seakeep.run(path) -> dict", lambda: seakeep.run(EXAMPLE)),
        ("native call: Rust run + JSON text", lambda: _seakeep.run(EXAMPLE, True, [])),
        ("json.loads of the document", lambda: json.loads(text)),
    ]
    print(f"short-term worked example, {n} calls each; document {len(text) / 1024:.0f} KiB")
    for name, f in rows:
        m, lo, hi = timed(f, n)
        print(f"{name:40s} median {m:7.2f} ms  (quartiles {lo:.2f} - {hi:.2f})")


if __name__ == "__main__":
    main()
