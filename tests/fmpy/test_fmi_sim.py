"""The FMUs in rust-fmi's fmi-sim 0.7.0 (crates.io; scripts/toolchain --fmi-sim installs it
pinned; a Rust fmusim: one FMU per run, its inputs from a CSV file, its outputs to a CSV
file), each run compared with fmpy running the same FMU with the same inputs and step, call
sequence for call sequence (fmi_sim.py rewrites fmi-sim's input lookup for fmpy):

* FMI 2.0, every FMU: the reference (CS), the plant (CS, fed a tension trace recorded from
  the fmpy closed loop; ME, fmi-sim's explicit Euler at the output step against fmpy's
  ForwardEuler, the same algorithm) and the controller (CS, fed the loop's measured poses
  and reference) give fmpy's numbers bit for bit (fmi-sim prints each double in its
  shortest round-trip form).
* FMI 3.0: fmi-sim 0.7.0 refuses the packed FMUs: its model-description parser
  (fmi-schema 0.8.0) does not know the standard's ``unit`` attribute of a Float64 variable.
  Without the ``unit`` attributes (a test copy of the description) the reference (scalar
  variables only) runs and gives fmpy's FMI 3.0 numbers bit for bit; the plant and the
  controller do not: fmi-sim gets and sets one value per value reference, and their cable
  variables are arrays (fmi3GetFloat64 with nValues = 1 for the 8 elements of ``tension``
  is refused, and fmi-sim stops). Event mode (``--event-mode-used``) therefore meets the
  controller nowhere.

The absence of fmi-sim skips these tests, unless ``$CDPR_FMI_SIM`` (scripts/test sets it)
or ``$CI`` is set: then it fails them."""

import re
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

import fmi_sim
from cdpr_loop import Unit, Unit3, closed_loop

H = 1e-3  # s: the communication / Euler step and output interval
STOP = 0.2  # s
N = int(round(STOP / H))
TIMES = [k * H for k in range(N + 1)]  # fmi-sim's grid: start + k * h


@pytest.fixture(scope="session")
def exe():
    path, required = fmi_sim.binary()
    if not path.is_file():
        message = f"fmi-sim not found at {path} (scripts/toolchain --fmi-sim installs it)"
        if required:
            pytest.fail(message)
        pytest.skip(message)
    proc = subprocess.run([str(path), "--version"], capture_output=True, text=True,
                          env={"RUST_BACKTRACE": "0"})
    assert f"fmi-sim {fmi_sim.VERSION}" in proc.stdout + proc.stderr, proc.stderr
    return path


@pytest.fixture(scope="module")
def loop(plant_fmu, controller_fmu, reference_fmu):
    """The FMI 2.0 closed loop of test_closed_loop.py over STOP: the recorded traces."""
    return closed_loop(plant_fmu, controller_fmu, reference_fmu, duration=STOP, te=H)


def outputs(path):
    """The output variables of an FMU, in the order of its description (fmi-sim's columns)."""
    md = read_model_description(str(path))
    return [v.name for v in md.modelVariables if v.causality == "output"]


def fmpy_cs(unit, names, inputs=None, start=None, fmi3=False):
    """`unit` (cdpr_loop.Unit or Unit3) driven as fmi-sim drives a CS FMU: the start values,
    the inputs at 0, initialization; then at every t_k = k h: read `names`, set the inputs
    of t_k (`inputs(k)`: {name: value}), doStep(t_k, h) (FMI 3.0: doStep(t_k, t_k+1 - t_k)).
    `names` are Real (Float64) or
    Integer (Int32) variables. Returns {name: values} with ``time``."""
    fmu = unit.fmu
    set_real = fmu.setFloat64 if fmi3 else fmu.setReal
    set_int = fmu.setInt32 if fmi3 else fmu.setInteger

    def apply(k):
        values = inputs(k) if inputs else {}
        set_real([unit.vr[n] for n in values], list(values.values()))

    for name, value in (start or {}).items():
        (set_int if isinstance(value, int) else set_real)([unit.vr[name]], [value])
    apply(0)
    if fmi3:
        fmu.enterInitializationMode(startTime=0.0, stopTime=STOP)
    else:
        fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    types = {v.name: v.type for v in unit.md.modelVariables}
    reals = [n for n in names if types[n] in ("Real", "Float64")]
    ints = [n for n in names if n not in reals]
    assert all(types[n] in ("Integer", "Int32") for n in ints), ints
    vrs, ivrs = [unit.vr[n] for n in reals], [unit.vr[n] for n in ints]
    get_int = fmu.getInt32 if fmi3 else fmu.getInteger
    rows = []
    for k, t in enumerate(TIMES):
        values = fmu.getFloat64(vrs, len(vrs)) if fmi3 else fmu.getReal(vrs)
        rows.append(list(values) + list(get_int(ivrs) if ivrs else []))
        apply(k)
        if k == N:
            break
        # fmi-sim's FMI 3.0 step is t_k+1 - t_k (an ulp off h at some k), its FMI 2.0 step h
        fmu.doStep(t, TIMES[k + 1] - t) if fmi3 else unit.step(t, H)
    unit.free()
    out = {n: np.array([r[i] for r in rows]) for i, n in enumerate(reals + ints)}
    out["time"] = np.array(TIMES)
    return out


def assert_bit_for_bit(run, ref, names):
    """fmi-sim's `run` has the grid's times and `ref`'s values of `names`, exactly."""
    assert run is not None
    np.testing.assert_array_equal(run["time"], ref["time"])
    for n in names:
        np.testing.assert_array_equal(run[n], ref[n], err_msg=n)


def without_units(fmu, out):
    """A copy of the FMI 3.0 `fmu` whose description has no ``unit`` attribute on its
    Float64 variables (what fmi-sim 0.7.0's parser refuses); binaries unchanged."""
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                text = re.sub(r'(<Float64 [^>]*?) unit="[^"]*"', r"\1", text)
                assert ' unit="' not in re.sub(r"<Unit [^>]*>|<Float64Type [^>]*>", "", text)
                data = text.encode()
            dst.writestr(item, data)
    return out


def test_fmi2_reference_in_cs_equals_fmpy(exe, reference_fmu, tmp_path):
    names = outputs(reference_fmu)
    run, log = fmi_sim.run(exe, reference_fmu, tmp_path, stop=STOP, h=H)
    assert run is not None, log
    ref = fmpy_cs(Unit(reference_fmu, "fmisim-reference"), names)
    assert_bit_for_bit(run, ref, names)
    assert len(run["time"]) == N + 1 and len(names) == 24


def test_fmi2_plant_in_cs_from_a_tension_trace_equals_fmpy(exe, plant_fmu, loop, tmp_path):
    """The plant fed the closed loop's tensions: fmi-sim sets a continuous input at t_k to
    the linear interpolation of the file over [t_k-1, t_k] at its end (v_k-1 + (v_k - v_k-1),
    which may be an ulp off v_k); fmpy fed those values gives the same outputs bit for bit
    (noise included: the same seed), and the pose is the closed loop's to 1e-12."""
    m = loop["tension"].shape[1]
    inputs = {"time": TIMES, **{f"tension[{i}]": loop["tension"][:, i - 1] for i in range(1, m + 1)}}
    run, log = fmi_sim.run(exe, plant_fmu, tmp_path, stop=STOP, h=H, inputs=inputs)
    assert run is not None, log

    def at(k):
        return {n: fmi_sim.lookup_continuous(TIMES, v, TIMES[k], after_event=False)
                for n, v in inputs.items() if n != "time"}

    names = outputs(plant_fmu)
    ref = fmpy_cs(Unit(plant_fmu, "fmisim-plant"), names, inputs=at)
    assert_bit_for_bit(run, ref, names)
    pose = np.array([run[f"pose[{j}]"] for j in range(1, 7)]).T
    diff = float(np.abs(pose - loop["pose"]).max())
    print(f"fmi-sim plant (CS, FMI 2.0) vs the fmpy closed loop: max |pose - loop| = {diff:.3g}")
    assert diff <= 1e-12 * float(np.abs(loop["pose"]).max())
    assert float(np.abs(pose[-1] - pose[0]).max()) > 0.1  # it moved: the trace drove it


def test_fmi2_plant_in_me_is_fmpys_forward_euler(exe, plant_fmu, loop, tmp_path):
    """fmi-sim's Model Exchange solver is explicit Euler at the output interval
    (x += dx (t_k+1 - t_k), src/sim/solver/euler.rs), fmpy's ForwardEuler the same: with
    the hover tensions of the loop at t = 0 held constant, every output is equal bit for
    bit."""
    hover = loop["tension"][0]
    names = [f"tension[{i}]" for i in range(1, len(hover) + 1)]
    inputs = {"time": [0.0, STOP], **{n: [t, t] for n, t in zip(names, hover)}}
    run, log = fmi_sim.run(exe, plant_fmu, tmp_path, interface="me", stop=STOP, h=H,
                           inputs=inputs)
    assert run is not None, log
    # fmpy's input of one row: held as it is (fmpy interpolates two rows as w0 v0 + w1 v1,
    # w1 = 1 - w0, which can be an ulp off a constant)
    signal = np.array([(0.0, *hover)], dtype=[("time", float)] + [(n, float) for n in names])
    outs = outputs(plant_fmu)
    ref = simulate_fmu(str(plant_fmu), fmi_type="ModelExchange", solver="Euler", step_size=H,
                       output_interval=H, stop_time=STOP, input=signal, output=outs)
    np.testing.assert_array_equal(run["time"], ref["time"])
    for n in outs:
        np.testing.assert_array_equal(run[n], ref[n], err_msg=n)
    # explicit Euler, not the plant's CS integrator: z differs from fmpy's CVode
    cvode = simulate_fmu(str(plant_fmu), fmi_type="ModelExchange", output_interval=H,
                         stop_time=STOP, input=signal, output=["pose[3]"])
    diff = float(np.abs(run["pose[3]"] - cvode["pose[3]"]).max())
    print(f"fmi-sim plant (ME, FMI 2.0, Euler h = {H}) vs fmpy CVode: max |z| difference {diff:.3g} m")
    assert 0 < diff < 1e-3


def test_fmi2_controller_in_cs_from_measured_poses_equals_fmpy(exe, controller_fmu,
                                                               reference_fmu, loop, tmp_path):
    """The controller (ASTC+FF, sampled every step) fed the loop's measured poses and
    reference: its inputs are discrete, and fmi-sim gives a discrete input at t_k the file's
    row before t_k (the left limit; row 0 at t = 0), so it sees each row one step late;
    fmpy fed the same rows gives the same tensions (and every other output) bit for bit."""
    groups = {"pose_meas": loop["pose_meas"], "pose_dot_meas": loop["pose_dot_meas"],
              "pose_ref": loop["ref"]}
    # pose_dot_ref and pose_ddot_ref of the reference FMU over the same grid
    ref_run = fmpy_cs(Unit(reference_fmu, "fmisim-ref-trace"),
                      [f"{g}[{j}]" for g in ("pose_dot_ref", "pose_ddot_ref") for j in range(1, 7)])
    inputs = {"time": TIMES}
    for g, values in groups.items():
        inputs.update({f"{g}[{j}]": values[:, j - 1] for j in range(1, 7)})
    for g in ("pose_dot_ref", "pose_ddot_ref"):
        inputs.update({f"{g}[{j}]": ref_run[f"{g}[{j}]"] for j in range(1, 7)})
    start = {"law": 1, "sample_period": H}
    run, log = fmi_sim.run(exe, controller_fmu, tmp_path, stop=STOP, h=H, inputs=inputs,
                           init=start)
    assert run is not None, log

    def at(k):
        row = fmi_sim.lookup_discrete(TIMES, TIMES[k], after_event=False)
        return {n: float(v[row]) for n, v in inputs.items() if n != "time"}

    names = outputs(controller_fmu)
    ref = fmpy_cs(Unit(controller_fmu, "fmisim-controller"), names, inputs=at, start=start)
    assert_bit_for_bit(run, ref, names)
    tension = np.array([run[f"tension[{i}]"] for i in range(1, 9)]).T
    assert 1000 < tension.min() < tension.max() < 10000



@pytest.mark.parametrize("name", ["CdprPlant", "CdprController", "CdprReference"])
def test_fmi3_fmus_as_packed_are_refused_by_fmi_sim_0_7(exe, fmi3_path, name, tmp_path):
    """fmi-sim 0.7.0 (fmi-schema 0.8.0) knows no ``unit`` attribute on a Float64 variable,
    which the FMI 3.0 standard has (fmpy validates these descriptions against its XSD:
    test_fmi3.py). A newer fmi-sim that loads them fails this test: then compare them here."""
    run, log = fmi_sim.run(exe, fmi3_path(name), tmp_path, stop=STOP, h=H)
    assert run is None
    assert 'unknown field "unit" in element "FmiFloat64"' in log, log


def test_fmi3_reference_without_units_equals_fmpy(exe, fmi3_path, tmp_path):
    """The FMI 3.0 reference, its description without the unit attributes, in fmi-sim CS:
    every output equals fmpy's FMI 3.0 run bit for bit."""
    fmu = without_units(fmi3_path("CdprReference"), tmp_path / "CdprReference.fmu")
    names = outputs(fmu)
    run, log = fmi_sim.run(exe, fmu, tmp_path, stop=STOP, h=H)
    assert run is not None, log
    ref = fmpy_cs(Unit3(fmi3_path("CdprReference"), "fmisim-reference3"), names, fmi3=True)
    assert_bit_for_bit(run, ref, names)
    assert len(names) == 24


@pytest.mark.parametrize("name, interface, event_mode", [
    ("CdprPlant", "cs", False), ("CdprPlant", "me", False),
    ("CdprController", "cs", False), ("CdprController", "cs", True),
])
def test_fmi3_arrays_stop_fmi_sim_0_7(exe, fmi3_path, tmp_path, name, interface, event_mode):
    """fmi-sim 0.7.0 gets each output with one value per value reference; the plant's and
    the controller's cable variables (and omega) are arrays, whose value reference stands for
    all their elements: fmi3GetFloat64 refuses nValues = 1 at the first recording, and
    fmi-sim stops (with or without event mode, CS or ME)."""
    fmu = without_units(fmi3_path(name), tmp_path / f"{name}.fmu")
    run, log = fmi_sim.run(exe, fmu, tmp_path, interface=interface, stop=STOP, h=H,
                           event_mode=event_mode)
    assert run is None
    assert re.search(r"fmi3GetFloat64: nValues = 1, but the value references have \d+ "
                     r"elements", log), log
