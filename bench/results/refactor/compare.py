"""Compares two runs of run.sh: every result file must be identical but
for wall-clock times (`seconds` in results.json and lang.json, "N s" in
the reports). Prints each difference; exits 1 if there is one.

    python3 bench/results/refactor/compare.py BEFORE AFTER
"""
import json
import pathlib
import re
import sys


def untimed(value):
    if isinstance(value, dict):
        return {k: untimed(v) for k, v in value.items() if k != "seconds"}
    if isinstance(value, list):
        return [untimed(v) for v in value]
    return value


def report(text):
    return re.sub(r"\b\d+(\.\d+)? s\b", "N s", text)


def main(before, after):
    before, after = pathlib.Path(before), pathlib.Path(after)
    differ = 0
    for a in sorted(before.glob("*/*")):
        if a.suffix not in (".json", ".md"):
            continue
        b = after / a.relative_to(before)
        if not b.exists():
            print(f"missing: {b}")
            differ += 1
            continue
        if a.suffix == ".json":
            same = untimed(json.loads(a.read_text())) == untimed(json.loads(b.read_text()))
        else:
            same = report(a.read_text()) == report(b.read_text())
        if not same:
            print(f"differs: {a.relative_to(before)}")
            differ += 1
    print(f"{differ} of the result files differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
