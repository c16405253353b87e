#!/usr/bin/env python3
"""Lists Rust functions by length (lines from the `fn` line to its closing brace).

Usage: python3 tools/fn_lengths.py [DIR] [--over N]

Skips test code: files under a `tests/` folder and `#[cfg(test)]` modules. Braces inside
strings, chars and comments are ignored. Prints `lines  file:line  name`, longest first,
then the counts over 80 and over 120 lines.
"""
import re
import sys
from pathlib import Path

FN = re.compile(r"^\s*(?:pub(?:\([^)]*\))?\s+)?(?:const\s+)?(?:unsafe\s+)?fn\s+(\w+)")


def strip(line, state):
    """The line without strings, chars and comments; state carries block comments/strings."""
    out = []
    i = 0
    while i < len(line):
        c = line[i]
        if state["block"]:
            if line.startswith("*/", i):
                state["block"] = False
                i += 2
                continue
            i += 1
            continue
        if state["str"]:
            if c == "\\":
                i += 2
                continue
            if c == '"':
                state["str"] = False
            i += 1
            continue
        if line.startswith("//", i):
            break
        if line.startswith("/*", i):
            state["block"] = True
            i += 2
            continue
        if c == '"':
            state["str"] = True
            i += 1
            continue
        if c == "'":
            m = re.match(r"'(\\.|[^\\'])'", line[i:])
            if m:
                i += len(m.group(0))
                continue
        out.append(c)
        i += 1
    return "".join(out)


def functions(path):
    lines = path.read_text(encoding="utf-8").splitlines()
    state = {"block": False, "str": False}
    clean = [strip(l, state) for l in lines]
    skip_until = -1
    found = []
    i = 0
    while i < len(clean):
        if i <= skip_until:
            i += 1
            continue
        if clean[i].strip().startswith("#[cfg(test)]"):
            # skip the item that follows (a test module)
            j, depth, opened = i + 1, 0, False
            while j < len(clean):
                depth += clean[j].count("{") - clean[j].count("}")
                if "{" in clean[j]:
                    opened = True
                if clean[j].rstrip().endswith(";") and not opened:
                    break
                if opened and depth <= 0:
                    break
                j += 1
            skip_until = j
            i += 1
            continue
        m = FN.match(clean[i])
        if m:
            depth, opened, j = 0, False, i
            while j < len(clean):
                depth += clean[j].count("{") - clean[j].count("}")
                if "{" in clean[j]:
                    opened = True
                if not opened and clean[j].rstrip().endswith(";"):
                    break  # a declaration without body
                if opened and depth <= 0:
                    found.append((j - i + 1, i + 1, m.group(1)))
                    break
                j += 1
        i += 1
    return found


def main():
    args = sys.argv[1:]
    over = 0
    if "--over" in args:
        k = args.index("--over")
        over = int(args[k + 1])
        del args[k : k + 2]
    root = Path(args[0] if args else "src")
    rows = []
    for f in sorted(root.rglob("*.rs")):
        if "tests" in f.relative_to(root).parts:
            continue
        rows += [(n, f"{f}:{line}", name) for n, line, name in functions(f)]
    rows.sort(reverse=True)
    for n, where, name in rows:
        if n > over:
            print(f"{n:5}  {where}  {name}")
    print(f"functions: {len(rows)}; over 80 lines: {sum(n > 80 for n, _, _ in rows)}; "
          f"over 120 lines: {sum(n > 120 for n, _, _ in rows)}")


if __name__ == "__main__":
    main()
