#!/usr/bin/env python3
"""Writes a golden file (tests/golden/<stem>.json) from a result document.

    cargo run --release -- run workbooks/X.xlsx -o out/ --json out/X.json
    python3 tools/golden.py out/X.json tests/golden/X.json

The golden keeps what tests/golden.rs compares: seakeep, kind, input, ok, results, the tables'
columns and rows, log, warnings and errors (not the input echo, which tests/inputs_echo.rs and
tests/json_input.rs test). A table of more than FULL_ROWS_AT_MOST rows is pinned instead by

- `n_rows`;
- `rows_sha256`: the SHA-256 of its rows with every number at 6 significant digits
  (`canonical` below; tests/golden.rs computes the same);
- `column_sums` and `column_abs_sums`: per column the sum of its numbers and of their
  magnitudes (`null` for a column without numbers), compared to 1e-9 of the magnitudes;
- `sample_rows`: SAMPLES rows evenly spaced, first and last included, as `[index, row]`,
  compared cell by cell as the full tables are;

so that no golden is over 1 MB and a regenerated golden shows what changed in a few lines.
"""

import hashlib
import json
import sys

FULL_ROWS_AT_MOST = 1000
SAMPLES = 40
KEYS = ["seakeep", "kind", "input", "ok", "results", "tables", "log", "warnings", "errors"]


def canonical(v):
    """A cell as the digest reads it: a number at 6 significant digits with its exponent as
    a plain integer (`1.23457e2`), a string as it is, true/false/null as in JSON."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if v is None:
        return "null"
    if isinstance(v, (int, float)):
        m, e = f"{float(v):.5e}".split("e")
        return f"{m}e{int(e)}"
    return str(v)


def digest(rows):
    text = "\n".join(",".join(canonical(c) for c in r) for r in rows)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def sums(rows, n_cols):
    total, magnitude = [], []
    for j in range(n_cols):
        xs = [
            float(r[j])
            for r in rows
            if j < len(r) and isinstance(r[j], (int, float)) and not isinstance(r[j], bool)
        ]
        total.append(sum(xs) if xs else None)
        magnitude.append(sum(abs(x) for x in xs) if xs else None)
    return total, magnitude


def samples(n):
    if n <= SAMPLES:
        return list(range(n))
    return sorted({k * (n - 1) // (SAMPLES - 1) for k in range(SAMPLES)})


def pinned(table):
    rows = table["rows"]
    if len(rows) <= FULL_ROWS_AT_MOST:
        return {"columns": table["columns"], "rows": rows}
    total, magnitude = sums(rows, len(table["columns"]))
    return {
        "columns": table["columns"],
        "n_rows": len(rows),
        "rows_sha256": digest(rows),
        "column_sums": total,
        "column_abs_sums": magnitude,
        "sample_rows": [[i, rows[i]] for i in samples(len(rows))],
    }


def main():
    src, dst = sys.argv[1], sys.argv[2]
    with open(src, encoding="utf-8") as f:
        doc = json.load(f)
    golden = {k: doc[k] for k in KEYS if k in doc}
    golden["tables"] = {name: pinned(t) for name, t in doc.get("tables", {}).items()}
    with open(dst, "w", encoding="utf-8") as f:
        json.dump(golden, f, indent=2, ensure_ascii=False)
        f.write("\n")


if __name__ == "__main__":
    main()
