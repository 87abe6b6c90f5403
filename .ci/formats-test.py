"""Every CSV the commands print, read as a program would: Python's csv module and pandas,
without cleaning. The command lines are crates/cli/tests/cli/format_cases.txt (the Rust test
crates/cli/tests/cli/formats.rs reads the same file). Run with the release binary built."""

import csv
import io
import pathlib
import subprocess
import sys
import tempfile

import pandas

ROOT = pathlib.Path(__file__).resolve().parent.parent
BINARY = ROOT / "target" / "release" / "handsynth"
CASES = ROOT / "crates" / "cli" / "tests" / "cli" / "format_cases.txt"


def main() -> int:
    failures = 0
    checked = 0
    with tempfile.TemporaryDirectory() as tmp:
        for line in CASES.read_text().splitlines():
            if not line.strip() or line.startswith("#"):
                continue
            args = [w.replace("$TMP", tmp) for w in line.split()]
            out = subprocess.run(
                [str(BINARY), *args, "--format", "csv"], capture_output=True, text=True
            )
            if out.returncode != 0:
                print(f"FAIL {line}: exit {out.returncode}: {out.stderr.strip()}")
                failures += 1
                continue
            rows = list(csv.reader(io.StringIO(out.stdout)))
            widths = {len(r) for r in rows}
            frame = pandas.read_csv(io.StringIO(out.stdout))
            numeric = [
                c
                for c in frame.columns
                if c.endswith("_deg") or c in ("lo", "hi", "cx", "cy", "radius", "area")
            ]
            bad = [c for c in numeric if not pandas.api.types.is_numeric_dtype(frame[c])]
            if len(widths) != 1 or len(frame) == 0 or bad:
                print(f"FAIL {line}: widths {widths}, {len(frame)} rows, not numeric: {bad}")
                failures += 1
            checked += 1
    print(f"{checked - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
