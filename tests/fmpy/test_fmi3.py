"""The FMUs as FMI 3.0 (fmi3-export's C API over the FMI 2.0 layer's instances), packed by
``scripts/pack`` into ``<fmu_dir>/fmi3`` (``cdpr pack --fmi both``): fmpy validates each
one; the reference, the plant (Co-Simulation and Model Exchange) and the controller
(Co-Simulation with and without event mode) simulate and give the FMI 2.0 FMUs' numbers;
the controller's samples are time events (early return at a sample inside a step); the
three-FMU closed loop of test_closed_loop.py through FMI 3.0 (with and without the
controller's event mode) equals the FMI 2.0 loop bit for bit."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi3 import fmi3Error
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from cdpr_loop import Unit3, closed_loop

NAMES = ["CdprPlant", "CdprController", "CdprReference"]


@pytest.mark.parametrize("name", NAMES)
def test_fmpy_validates_the_fmi3_fmu(fmi3_path, name):
    assert validate_fmu(str(fmi3_path(name))) == []
    md = read_model_description(str(fmi3_path(name)))
    assert md.fmiVersion == "3.0"


def columns(result, names):
    return np.array([result[n] for n in names])


@pytest.mark.parametrize("name, fmi_type, outputs", [
    ("CdprReference", "CoSimulation", [f"pose_ref[{i}]" for i in range(1, 7)]),
    ("CdprPlant", "CoSimulation", [f"pose[{i}]" for i in range(1, 7)]),
    ("CdprPlant", "ModelExchange", [f"pose[{i}]" for i in range(1, 7)]),
])
def test_simulates_as_the_fmi2_fmu(fmi3_path, fmu_path, name, fmi_type, outputs):
    """fmpy's simulate_fmu over 0.2 s: the FMI 3.0 FMU gives the FMI 2.0 FMU's numbers bit
    for bit (the same binary behind both APIs; ME with fmpy's CVode for both)."""
    run = dict(stop_time=0.2, output_interval=0.01, fmi_type=fmi_type, output=outputs)
    r3 = simulate_fmu(str(fmi3_path(name)), **run)
    r2 = simulate_fmu(str(fmu_path(name)), **run)
    assert len(r3) == len(r2) == 21
    np.testing.assert_array_equal(r3["time"], r2["time"])
    np.testing.assert_array_equal(columns(r3, outputs), columns(r2, outputs))
    assert np.all(np.isfinite(columns(r3, outputs)))


@pytest.mark.parametrize("event_mode", [False, True])
def test_the_controller_simulates_with_and_without_event_mode(fmi3_path, fmu_path, event_mode):
    """The controller alone (its start inputs) over 0.05 s sampled every 1 ms: the tension
    array equals the FMI 2.0 FMU's tensions; with event mode fmpy meets a time event at
    every sample (the extra rows of the result)."""
    run = dict(stop_time=0.05, output_interval=0.01)
    r3 = simulate_fmu(str(fmi3_path("CdprController")), use_event_mode=event_mode,
                      early_return_allowed=event_mode, output=["tension", "sample_count"], **run)
    names = [f"tension[{i}]" for i in range(1, 9)]
    r2 = simulate_fmu(str(fmu_path("CdprController")), output=names, **run)
    if event_mode:
        # fmpy records a row before and after each event: keep the output grid's last rows
        assert len(r3) > len(r2)
        grid = [np.flatnonzero(np.isclose(r3["time"], t))[-1] for t in r2["time"]]
        r3 = r3[grid]
    np.testing.assert_array_equal(r3["time"], r2["time"])
    np.testing.assert_array_equal(np.array([list(x) for x in r3["tension"]]),
                                  columns(r2, names).T)


def test_samples_are_time_events_with_early_return(fmi3_path):
    u = Unit3(fmi3_path("CdprController"), "events", event_mode=True, early_return=True)
    u.init({"sample_period": 1e-3})
    assert u.in_event_mode
    # in Event Mode after initialization: the next event is the next sample
    need, term, nominals, values, defined, next_time = u.fmu.updateDiscreteStates()
    assert (need, term, defined, next_time) == (False, False, True, 1e-3)
    with pytest.raises(FMICallException):
        u.fmu.doStep(0.0, 1e-3)
    assert any("fmi3DoStep: the instance is in Event Mode" in m for m in u.messages), u.messages
    u.fmu.enterStepMode()
    # a step over 2.5 samples returns early at the first sample
    event, term, early, last = u.fmu.doStep(0.0, 2.5e-3)
    assert (event, term, early, last) == (True, False, True, 1e-3)
    count = u.vr["sample_count"]
    u.fmu.enterEventMode()
    assert u.fmu.getInt32([count])[0] == 2
    assert u.fmu.updateDiscreteStates()[4:] == (True, 2e-3)
    u.fmu.enterStepMode()
    # a step that ends on a sample: no early return, the event at its end
    assert u.fmu.doStep(1e-3, 1e-3) == (True, False, False, 2e-3)
    u.free()


def test_arrays_cables_and_errors(fmi3_path):
    u = Unit3(fmi3_path("CdprPlant"), "arrays")
    u.init()
    cables = u.vr["cables"]
    assert u.fmu.getUInt64([cables]) == [8]
    # an array stands for its elements: nValues must be their number
    tension = u.vr["tension"]
    with pytest.raises(FMICallException):
        u.fmu.getFloat64([tension], 7)
    assert any("nValues = 7, but the value references have 8 elements" in m
               for m in u.messages), u.messages
    with pytest.raises(FMICallException):
        u.fmu.setUInt64([cables], [6])
    assert any("cables" in m and "cannot be set" in m for m in u.messages), u.messages
    with pytest.raises(FMICallException):
        u.fmu.getFloat32([tension])
    assert any("is the Float64 variable 'tension', not a Float32" in m for m in u.messages)
    # a non-finite input is refused by the shared layer, named by the FMI 3.0 function
    with pytest.raises(FMICallException):
        u.fmu.setFloat64([tension], [float("nan")] * 8)
    assert any(m.startswith("fmi3SetFloat64") for m in u.messages), u.messages
    u.free()


@pytest.fixture(scope="module")
def fmi2_loop(plant_fmu, controller_fmu, reference_fmu):
    return closed_loop(plant_fmu, controller_fmu, reference_fmu, duration=2.0, te=1e-3)


@pytest.mark.parametrize("event_mode", [False, True])
def test_the_fmi3_loop_equals_the_fmi2_loop_bit_for_bit(fmi3_path, fmi2_loop, event_mode):
    """The loop of test_closed_loop.py (the paper scenario, ASTC+FF, Te = 1 ms) over 2 s
    through FMI 3.0: every signal equals the FMI 2.0 loop's exactly. With event mode the
    controller's sample at the end of each step is a time event handled in Event Mode."""
    units = []

    def unit(path, name):
        u = Unit3(path, name, event_mode=event_mode and name == "controller")
        units.append(u)
        return u

    loop = closed_loop(fmi3_path("CdprPlant"), fmi3_path("CdprController"),
                       fmi3_path("CdprReference"), duration=2.0, te=1e-3, unit=unit)
    assert set(loop) == set(fmi2_loop)
    for k in fmi2_loop:
        np.testing.assert_array_equal(loop[k], fmi2_loop[k], err_msg=k)
    events = {u.fmu.instanceName: u.events for u in units}
    assert events["controller"] == (2000 if event_mode else 0), events


@pytest.mark.parametrize("robot, m", [("fast", 6), ("hall12", 12)])
def test_a_robot_of_m_cables_as_fmi3(robot_dir, robot, m):
    """The FMUs packed for a robot of m cables (scripts/pack: ``<fmu_dir>/<robot>/fmi3``):
    `cables` is m, the cable arrays have m elements, and the closed loop over 0.2 s equals
    the FMI 2.0 loop of the same robot's FMUs bit for bit."""
    d = robot_dir(robot)
    fmi3 = d / "fmi3"
    for name in NAMES:
        assert validate_fmu(str(fmi3 / f"{name}.fmu")) == [], name
    u = Unit3(fmi3 / "CdprPlant.fmu", "robot")
    u.init()
    assert u.fmu.getUInt64([u.vr["cables"]]) == [m]
    assert len(u.get("tension")) == u.size("tension") == m
    u.free()
    fmus = [d / f"{n}.fmu" for n in NAMES]
    fmus3 = [fmi3 / f"{n}.fmu" for n in NAMES]
    loop2 = closed_loop(*fmus, duration=0.2, te=1e-3)
    loop3 = closed_loop(*fmus3, duration=0.2, te=1e-3, unit=Unit3)
    for k in loop2:
        np.testing.assert_array_equal(loop3[k], loop2[k], err_msg=k)
