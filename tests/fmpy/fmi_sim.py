"""Run one FMU in rust-fmi's fmi-sim (crates.io ``fmi-sim``, pinned by scripts/toolchain
--fmi-sim into ``.tools/fmi-sim``) and read its result, and the input rows fmi-sim gives an
FMU at a time (its lookup of the input file, rewritten here so that fmpy can be fed the same
values).

fmi-sim simulates one FMU per run (no connections between FMUs): an input file (CSV, a
``time`` column and one column per input variable, by name) drives its inputs, ``-o`` writes
the outputs (CSV, ``time`` and every output variable, by name)."""

import csv
import os
import subprocess
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
VERSION = "0.7.0"


def binary():
    """The fmi-sim to run and whether its absence is a failure: ``$CDPR_FMI_SIM`` (set by
    scripts/test: required) or ``.tools/fmi-sim/bin/fmi-sim`` (required when ``$CI`` is
    set)."""
    given = os.environ.get("CDPR_FMI_SIM")
    path = Path(given) if given else REPO / ".tools" / "fmi-sim" / "bin" / "fmi-sim"
    return path, bool(given or os.environ.get("CI"))


def write_csv(path, columns):
    """`columns` ({name: 1-D array}, ``time`` first) as CSV, each number in Python's
    shortest round-trip form (fmi-sim parses it back to the same double)."""
    names = list(columns)
    rows = zip(*(np.asarray(columns[n], dtype=float) for n in names))
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        w.writerows([repr(float(x)) for x in row] for row in rows)


def read_csv(path):
    """fmi-sim's output CSV as {column: 1-D float array}."""
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {n: np.array([float(r[i]) for r in body]) for i, n in enumerate(header)}


def run(exe, fmu, out_dir, interface="cs", stop=0.2, h=1e-3, inputs=None, init=None,
        event_mode=False):
    """Run `fmu` in fmi-sim from 0 to `stop` [s] at the output interval (CS: communication
    step; ME: explicit Euler step) `h` [s]; `inputs` ({name: values}, with ``time``) as its
    input file, `init` ({name: value}) as ``--init-values``; with `event_mode` CS with
    ``--event-mode-used``. Returns (the outputs or None when fmi-sim failed, its
    stdout + stderr)."""
    out_dir = Path(out_dir)
    out = out_dir / f"{Path(fmu).stem}-{interface}-out.csv"
    args = [str(exe), "--model", str(fmu), "-o", str(out)]
    if inputs is not None:
        path = out_dir / f"{Path(fmu).stem}-{interface}-in.csv"
        write_csv(path, inputs)
        args += ["-i", str(path)]
    args += [interface, "-s", "0", "-f", repr(stop), "--output-interval", repr(h)]
    for name, value in (init or {}).items():
        args += ["--init-values", f"{name}={value}"]
    if event_mode:
        args += ["--event-mode-used"]
    # RUST_LOG=error: fmi-sim prints the FMU's error messages (and its own)
    env = {**os.environ, "RUST_LOG": "error", "RUST_BACKTRACE": "0"}
    proc = subprocess.run(args, capture_output=True, text=True, timeout=600, env=env)
    log = proc.stdout + proc.stderr
    if proc.returncode != 0 or not out.is_file():
        return None, f"{' '.join(args)}: exit code {proc.returncode}\n{log}"
    return read_csv(out), log


def lookup_continuous(times, values, t, after_event):
    """The value fmi-sim 0.7.0 sets for a continuous input at `t` (sim/interpolation.rs:
    find_index_ref, then Linear: ``v[i] + f (v[i+1] - v[i])``, f the fraction of t in
    [t_i, t_i+1]; at a row's own time the interval ending there, f = 1, unless
    `after_event`)."""
    row = 0
    for i in range(1, len(times)):
        if times[i] >= t:
            break
        row = i
    if after_event:
        while row < len(times) - 2 and not times[row + 1] > t:
            row += 1
    if row == len(times) - 1:
        f = 1.0
    else:
        f = (t - times[row]) / (times[row + 1] - times[row])
    i = min(row, len(times) - 2)
    return values[i] + f * (values[i + 1] - values[i])


def lookup_discrete(times, t, after_event):
    """The row fmi-sim 0.7.0 gives a discrete input at `t` (sim/interpolation.rs:
    find_index): the last row before `t` (the row at `t` itself only `after_event`)."""
    row = next((i for i, x in enumerate(times) if x >= t), len(times))
    row = max(row - 1, 0)
    if after_event:
        later = next((i for i, x in enumerate(times[row:]) if x > t), None)
        if later is not None:
            row = max(later + row - 1, 0)
    return row
