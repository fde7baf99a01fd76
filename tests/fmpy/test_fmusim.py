"""The FMUs in the Reference-FMUs' fmusim (the C fmusim of github modelica/Reference-FMUs,
tag v0.0.39): the FMI 3.0 FMU and the FMI 2.0 FMU of each model run in the same master
with the same input file and settings, and give the same outputs.

fmusim simulates one FMU per run: an input file (CSV: ``time`` and one column per input
variable by name, an array's elements space-separated in its one column) drives the inputs,
the recorder writes every output (Float64 printed with 16 significant digits). The runs:

* CdprReference, Co-Simulation;
* CdprPlant, Co-Simulation and Model Exchange (fmusim's explicit Euler and its CVODE), fed a
  tension trace recorded from the fmpy closed loop;
* CdprController, Co-Simulation fed the loop's measured poses and reference; and the FMI 3.0
  controller with ``--event-mode-used``: its samples become fmusim's time events (the
  ``nextEventTime`` of fmi3UpdateDiscreteStates), and the record after each event is the
  output of the sample at that time.

fmusim is not on a registry this project's scripts reach (its sources are on GitHub only),
so no script here installs it: these tests run where ``$CDPR_FMUSIM`` names an fmusim
binary and are skipped otherwise. docs/fmu.md ("FMI 3.0") says how it was built and what
these tests measured."""

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cdpr_loop import Unit3, closed_loop

H = 1e-3  # s: the communication step, Euler step and output interval
STOP = 0.2  # s
TIMES = [k * H for k in range(int(round(STOP / H)) + 1)]


@pytest.fixture(scope="session")
def exe():
    given = os.environ.get("CDPR_FMUSIM")
    if not given:
        pytest.skip("$CDPR_FMUSIM is not set (the Reference-FMUs' fmusim v0.0.39, built by "
                    "hand: docs/fmu.md, FMI 3.0)")
    path = Path(given)
    version = subprocess.run([str(path), "--version"], capture_output=True, text=True)
    assert "fmusim 0.0.39" in version.stdout, version.stdout + version.stderr
    return path


@pytest.fixture(scope="module")
def loop(plant_fmu, controller_fmu, reference_fmu):
    """The FMI 2.0 closed loop of test_closed_loop.py over STOP: the recorded traces."""
    return closed_loop(plant_fmu, controller_fmu, reference_fmu, duration=STOP, te=H)


def write_inputs(path, columns, arrays):
    """`columns` ({family: 2-D array, one row per time of TIMES}) as fmusim's input file:
    the families named in `arrays` as one column (their elements space-separated: an FMI 3.0
    array), the others as one column per element ``family[i]`` (FMI 2.0 scalars, and FMI
    3.0's mixed-unit 6-vectors); numbers in their shortest round-trip form."""
    header, cells = ["time"], [[repr(t)] for t in TIMES]
    for family, values in columns.items():
        values = np.asarray(values, dtype=float)
        if family in arrays:
            header.append(family)
            for row, v in zip(cells, values):
                row.append(" ".join(repr(float(x)) for x in v))
        else:
            header += [f"{family}[{i}]" for i in range(1, values.shape[1] + 1)]
            for row, v in zip(cells, values):
                row += [repr(float(x)) for x in v]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(cells)


def read_outputs(path):
    """fmusim's result as (times, {name: values}), an array's elements as ``name[i]`` (the
    FMI 2.0 names), so that the FMI 3.0 and FMI 2.0 runs compare column by column."""
    with open(path) as f:
        rows = list(csv.reader(f))
    out = {}
    for j, name in enumerate(rows[0][1:], start=1):
        cells = np.array([[float(x) for x in r[j].split()] for r in rows[1:]])
        if cells.shape[1] > 1:  # an FMI 3.0 array
            out.update({f"{name}[{i + 1}]": cells[:, i] for i in range(cells.shape[1])})
        else:
            out[name] = cells[:, 0]
    times = np.array([float(r[0]) for r in rows[1:]])
    return times, out


def run(exe, fmu, tmp_path, tag, interface="cs", inputs=None, arrays=(), args=()):
    """`fmu` in fmusim from 0 to STOP at the output interval H; returns (times, outputs)."""
    out = tmp_path / f"{tag}-out.csv"
    cmd = [str(exe), "--interface-type", interface, "--stop-time", repr(STOP),
           "--output-interval", repr(H), "--log-level", "warning", "--output-file", str(out)]
    if inputs is not None:
        path = tmp_path / f"{tag}-in.csv"
        write_inputs(path, inputs, arrays)
        cmd += ["--input-file", str(path)]
    cmd += [*args, str(fmu)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0 and out.is_file(), f"{' '.join(cmd)}:\n{proc.stdout}{proc.stderr}"
    return read_outputs(out)


def assert_same(fmi3, fmi2, at_least):
    """The FMI 3.0 run has the FMI 2.0 run's times and values, every column, exactly."""
    t3, out3 = fmi3
    t2, out2 = fmi2
    np.testing.assert_array_equal(t3, t2)
    assert sorted(out3) == sorted(out2)
    for name in out2:
        np.testing.assert_array_equal(out3[name], out2[name], err_msg=name)
    assert len(out2) >= at_least, sorted(out2)


def test_reference_fmi3_equals_fmi2(exe, reference_fmu, fmi3_path, tmp_path):
    fmi2 = run(exe, reference_fmu, tmp_path, "ref2")
    fmi3 = run(exe, fmi3_path("CdprReference"), tmp_path, "ref3")
    assert_same(fmi3, fmi2, at_least=24)
    assert np.ptp(fmi2[1]["pose_ref[1]"]) > 0  # the reference moves


@pytest.mark.parametrize("interface, solver", [("cs", None), ("me", "euler"), ("me", "cvode")])
def test_plant_fmi3_equals_fmi2_from_a_tension_trace(exe, plant_fmu, fmi3_path, loop, tmp_path,
                                                     interface, solver):
    """Fed the closed loop's tensions, the FMI 3.0 plant gives the FMI 2.0 plant's outputs
    in CS, and in ME under fmusim's explicit Euler and its CVODE; in CS the pose is the
    closed loop's (to the 16 printed digits)."""
    inputs = {"tension": loop["tension"]}
    args = ("--solver", solver) if solver else ()
    tag = f"plant-{interface}-{solver}"
    fmi2 = run(exe, plant_fmu, tmp_path, tag + "-2", interface, inputs, (), args)
    fmi3 = run(exe, fmi3_path("CdprPlant"), tmp_path, tag + "-3", interface, inputs,
               ("tension",), args)
    assert_same(fmi3, fmi2, at_least=50)
    pose = np.array([fmi3[1][f"pose[{j}]"] for j in range(1, 7)]).T
    assert float(np.abs(pose[-1] - pose[0]).max()) > 0.1  # the trace drove it
    if interface == "cs":
        diff = float(np.abs(pose - loop["pose"]).max())
        print(f"fmusim plant (CS) vs the fmpy closed loop: max |pose - loop| = {diff:.3g}")
        assert diff <= 1e-14 * float(np.abs(loop["pose"]).max())


def controller_inputs(loop):
    """The loop's measured poses and reference pose (6-vectors: scalars in both versions)."""
    return {"pose_meas": loop["pose_meas"], "pose_dot_meas": loop["pose_dot_meas"],
            "pose_ref": loop["ref"]}


def test_controller_fmi3_equals_fmi2_from_measured_poses(exe, controller_fmu, fmi3_path, loop,
                                                         tmp_path):
    inputs = controller_inputs(loop)
    fmi2 = run(exe, controller_fmu, tmp_path, "ctl2", inputs=inputs)
    fmi3 = run(exe, fmi3_path("CdprController"), tmp_path, "ctl3", inputs=inputs)
    assert_same(fmi3, fmi2, at_least=40)
    tension = np.array([fmi3[1][f"tension[{i}]"] for i in range(1, 9)]).T
    assert 0 < tension.min() < tension.max() <= 10000  # N: within the paper's bounds
    assert np.ptp(tension[:, 0]) > 1  # the tensions follow the poses


def printed(values):
    """`values` as fmusim prints a Float64 (16 significant digits) and reads back."""
    return np.array([float("%.16g" % v) for v in values])


def test_controller_fmi3_in_event_mode(exe, fmi3_path, loop, tmp_path):
    """With ``--event-mode-used`` the controller's samples are fmusim's time events: each
    fmi3DoStep ends on a sample with ``eventHandlingNeeded``, fmusim records, enters Event
    Mode, sets the inputs of the file's row at that time (discrete inputs: an input event
    per row), updates the discrete states and records again. The records before the events
    are the records of the run without event mode; those after them follow the new row (the
    sample is taken again on the inputs set in Event Mode). fmpy, making the same calls on
    the same FMU, gives every record (to fmusim's 16 printed digits)."""
    fmu = fmi3_path("CdprController")
    inputs = controller_inputs(loop)
    plain_t, plain = run(exe, fmu, tmp_path, "ctl3", inputs=inputs)
    event_t, event = run(exe, fmu, tmp_path, "ctl3-events", inputs=inputs,
                         args=("--event-mode-used",))
    # the initial record, then two per sample time (before and after the event)
    assert len(event_t) == 1 + 2 * (len(plain_t) - 1)
    np.testing.assert_array_equal(event_t[1::2], plain_t[1:])
    np.testing.assert_array_equal(event_t[2::2], plain_t[1:])
    names = [f"tension[{i}]" for i in range(1, 9)]
    for name in names + ["sample_count"]:
        np.testing.assert_array_equal(event[name][1::2], plain[name][1:], err_msg=name)
    # one sample per event, taken again (not counted again) on the inputs of the event
    np.testing.assert_array_equal(event["sample_count"][2::2], event["sample_count"][1::2])
    assert np.abs(event["tension[1]"][2::2] - event["tension[1]"][1::2]).max() > 1

    rows = [{f"{g}[{j}]": float(v[k, j - 1]) for g, v in inputs.items() for j in range(1, 7)}
            for k in range(len(TIMES))]
    unit = Unit3(fmu, "fmusim-events", event_mode=True)
    unit.init({"law": 1, "sample_period": H, **rows[0]})
    records = [unit.get("tension")]
    for k in range(len(TIMES) - 1):
        unit.step(TIMES[k], H)
        records.append(unit.get("tension"))  # after fmi3DoStep, before the event
        for name, value in rows[k + 1].items():
            unit.fmu.setFloat64([unit.vr[name]], [value])
        records.append(unit.get("tension"))  # in Event Mode, the new row set
    assert unit.events == len(TIMES) - 1
    unit.free()
    records = np.array(records)
    for i, name in enumerate(names):
        np.testing.assert_array_equal(event[name], printed(records[:, i]), err_msg=name)
