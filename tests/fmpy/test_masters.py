"""CdprClosedLoop.ssp in two industrial FMI masters, libcosim and Ecos (both Jacobi: every
component is stepped, then the outputs are copied to the inputs), against `jacobi_loop`, the
same schedule stepped by hand with fmpy's FMU2Slave; every law selected through the Integer
parameter `law`; invalid parameters reported where docs/fmu.md says; and the largest
communication step at which the loop tracks, in an exact master (the order of docs/fmu.md,
fmpy) and a Jacobi one (libcosim). See docs/fmu.md, "Importing the FMUs"."""

import numpy as np
import pytest

from cdpr_loop import Unit, closed_loop
from masters import jacobi_loop, libcosim_loop, the_one_long_step_warning, metrics, run_in_child

DURATION = 10.0
TE = 1e-3
LAWS = {1: "astc_ff", 2: "astc", 3: "atsmc"}
TENSION_MIN, TENSION_MAX = 10.0, 10000.0


@pytest.fixture(scope="session")
def fmus(plant_fmu, controller_fmu, reference_fmu):
    return {"plant": str(plant_fmu), "controller": str(controller_fmu),
            "reference": str(reference_fmu)}


@pytest.fixture(scope="session")
def jacobi(fmus):
    """The fmpy Jacobi loop per law (and per moment the controller's output is read, see
    jacobi_loop), computed once."""
    cache = {}

    def get(law, inputs_first=False):
        key = (law, inputs_first)
        if key not in cache:
            cache[key] = jacobi_loop(fmus, DURATION, TE, start={"controller": {"law": law}},
                                     inputs_first=inputs_first)
        return cache[key]

    return get


def assert_equal_runs(run, ref, what):
    assert len(run["time"]) == len(ref["time"]) == int(round(DURATION / TE)), what
    # Ecos accumulates its time (t + h): 1e-12 s off after 8 s
    np.testing.assert_allclose(run["time"], ref["time"], rtol=0, atol=1e-9)
    for k in ["pose", "pose_ref", "tension"]:
        size = max(1.0, float(np.abs(ref[k]).max()))
        d = float(np.abs(run[k] - ref[k]).max())
        print(f"{what}: max |{k} - fmpy Jacobi| = {d:.3g} (size {size:.4g})")
        assert d <= 1e-9 * size, f"{what}: {k} differs from the fmpy Jacobi loop by {d}"


def assert_tracks(m, law, what):
    assert TENSION_MIN - 1e-9 <= m["tension_min"] and m["tension_max"] <= TENSION_MAX + 1e-9, (what, m)
    if law != 3:
        assert m["rms_e_pos"] < 1e-3, (what, m)


def print_metrics(what, m):
    print(f"{what}: RMS |e_pos| {m['rms_e_pos'] * 1e3:.3f} mm, max {m['max_e_pos'] * 1e3:.3f} mm, "
          f"tensions {m['tension_min']:.1f} .. {m['tension_max']:.1f} N")


@pytest.mark.parametrize("law", [1, 2, 3])
def test_libcosim_runs_the_ssp_with_its_own_step_and_equals_the_fmpy_jacobi_loop(
        closed_loop_ssp, fmus, jacobi, tmp_path, law):
    """from_ssp_file with no step: the SSP's DefaultExperiment / OSP annotation gives 1 ms."""
    run, log = run_in_child("libcosim_loop", tmp_path, ssp=str(closed_loop_ssp),
                            duration=DURATION, start={"controller": {"law": law}}, fmus=fmus)
    assert run is not None, log
    assert bool(run["ok"]), log
    assert "Enumeration" not in log, log
    m = metrics(run)
    print_metrics(f"libcosim, {LAWS[law]}", m)
    assert_tracks(m, law, "libcosim")
    assert_equal_runs(run, jacobi(law), f"libcosim, {LAWS[law]}")


def test_the_laws_give_their_own_numbers(jacobi):
    """Selecting the law through the Integer parameter reaches the controller."""
    rms = {law: metrics(jacobi(law))["rms_e_pos"] for law in LAWS}
    print("fmpy Jacobi loop, RMS |e_pos| per law (mm):", {LAWS[k]: v * 1e3 for k, v in rms.items()})
    assert len({round(v, 12) for v in rms.values()}) == 3
    assert rms[3] > 2 * rms[1]  # ATSMC tracks worse than ASTC+FF (paper: 4.15 against 0.26 mm)


@pytest.mark.parametrize("law", [1, 2, 3])
def test_ecos_runs_the_ssp_and_equals_the_fmpy_jacobi_loop(closed_loop_ssp, jacobi, tmp_path, law):
    run, log = run_in_child("ecos_loop", tmp_path, ssp=str(closed_loop_ssp), duration=DURATION,
                            step=TE, start={"controller": {"law": law}})
    if run is None and "libtbb" in log:
        pytest.fail("Ecos needs Debian's libtbb12 (scripts/deps test installs it): " + log[-500:])
    assert run is not None, log
    m = metrics(run)
    print_metrics(f"Ecos, {LAWS[law]}", m)
    assert_tracks(m, law, "Ecos")
    # Ecos reads an output when asked, after it has set the inputs of the next communication
    # point: the tension it shows is the command for those inputs (what the plant got is the
    # libcosim one: the poses are equal)
    assert_equal_runs(run, jacobi(law, inputs_first=True), f"Ecos, {LAWS[law]}")


# Off-grid steps in libcosim and Ecos: both are fixed-step masters (docs/fmu.md, "Importing the
# FMUs"): the base steps of 0.5 ms and 2.5 ms run, a stop time off the grid cannot be reached
# (libcosim stops at the next grid point after it, Ecos at the last one before it); irregular
# or event-split steps cannot be expressed through their APIs.
BASE_STEPS_DURATION = 2.0


def assert_samples_on_the_grid(run, what):
    """After each step the controller's outputs come from the last grid point at or before
    the time: sample_time = k * 1 ms exactly, sample_count = k + 1."""
    k = np.floor(run["time"] / TE + 1e-6).astype(np.int64)
    bad = np.flatnonzero((run["sample_time"] != k * TE) | (run["sample_count"] != k + 1))
    assert bad.size == 0, (what, run["time"][bad[:5]], run["sample_time"][bad[:5]],
                           run["sample_count"][bad[:5]])


@pytest.mark.parametrize("step", [0.5e-3, 2.5e-3])
def test_libcosim_and_ecos_with_base_steps_off_the_controller_period(closed_loop_ssp, fmus,
                                                                    tmp_path, step):
    """The SSP run at a base step of 0.5 ms and 2.5 ms (sample_period stays 1 ms): libcosim
    equals the fmpy Jacobi loop at that step, Ecos too (read as Ecos reads); the samples
    are at exactly the grid instants; the loop tracks at 0.5 ms and stays bounded at 2.5 ms
    (above the 2 ms Jacobi limit of docs/fmu.md)."""
    ref = jacobi_loop(fmus, BASE_STEPS_DURATION, step)
    ref_ecos = jacobi_loop(fmus, BASE_STEPS_DURATION, step, inputs_first=True)
    n = int(round(BASE_STEPS_DURATION / step))
    for master, run, log, want in [
        ("libcosim", *run_in_child("libcosim_loop", tmp_path, ssp=str(closed_loop_ssp),
                                   duration=BASE_STEPS_DURATION, step=step, fmus=fmus), ref),
        ("Ecos", *run_in_child("ecos_loop", tmp_path, ssp=str(closed_loop_ssp),
                               duration=BASE_STEPS_DURATION, step=step), ref_ecos),
    ]:
        assert run is not None, log
        assert bool(run["ok"]), log
        what = f"{master}, base step {step * 1e3} ms"
        m = metrics(run)
        print_metrics(what, m)
        assert len(run["time"]) == n, what
        np.testing.assert_allclose(run["time"], (np.arange(n) + 1) * step, rtol=0, atol=1e-9)
        assert_samples_on_the_grid(run, what)
        for key in ["pose", "tension"]:
            size = max(1.0, float(np.abs(want[key]).max()))
            d = float(np.abs(run[key] - want[key]).max())
            print(f"{what}: max |{key} - fmpy Jacobi| = {d:.3g}")
            assert d <= 1e-9 * size, (what, key, d)
        assert np.all(np.isfinite(run["tension"]))
        assert TENSION_MIN - 1e-9 <= m["tension_min"] and m["tension_max"] <= TENSION_MAX + 1e-9
        assert m["rms_e_pos"] < (1e-3 if step < TE else 5e-3), (what, m)


def test_a_stop_time_off_the_grid_in_libcosim_and_ecos(closed_loop_ssp, tmp_path):
    """Neither shortens the last step: libcosim's simulate_until(10.5 ms) at 1 ms ends at
    11 ms, Ecos's step_until(10.5 ms) at 10 ms and its step_for(0.5 ms) does nothing."""
    lc, log = run_in_child("libcosim_until", tmp_path, ssp=str(closed_loop_ssp), stop=0.0105)
    assert lc is not None and bool(lc["ok"]), log
    ec, log = run_in_child("ecos_until", tmp_path, ssp=str(closed_loop_ssp), stop=0.0105)
    assert ec is not None, log
    print(f"stop time 10.5 ms: libcosim ends at {float(lc['end']) * 1e3:.6f} ms, Ecos at "
          f"{float(ec['end']) * 1e3:.6f} ms (then step_for(0.5 ms): "
          f"{float(ec['after_half_step']) * 1e3:.6f} ms)")
    assert abs(float(lc["end"]) - 0.011) < 1e-12
    assert abs(float(ec["end"]) - 0.010) < 1e-12
    assert abs(float(ec["after_half_step"]) - 0.010) < 1e-12


def test_invalid_parameters_are_reported_at_the_first_computed_read_in_fmpy(plant_fmu):
    """docs/fmu.md, Errors: the first fmi2GetReal of a computed value in initialization mode
    reports every bad parameter; reading a parameter does not check."""
    from fmpy.fmi1 import FMICallException

    p = Unit(plant_fmu, "plant")
    p.fmu.setupExperiment(startTime=0.0)
    p.fmu.setReal([p.vr["mass"], p.vr["inertia[1]"]], [-1.0, -2.0])
    p.fmu.enterInitializationMode()
    assert p.fmu.getReal([p.vr["mass"]]) == [-1.0]
    assert not any("invalid robot parameters" in m for m in p.messages), p.messages
    with pytest.raises(FMICallException):
        p.fmu.getReal([p.vr["pose_meas[1]"]])
    bad = [m for m in p.messages if "invalid robot parameters" in m]
    assert bad and "mass: must be > 0 kg" in bad[-1] and "inertia" in bad[-1], p.messages
    p.free()
    # without such a read: at fmi2ExitInitializationMode
    # (test_cdpr_fmus.py::test_plant_rejects_invalid_parameters)


def test_invalid_parameters_are_reported_in_libcosim(closed_loop_ssp, fmus, tmp_path):
    """libcosim reads the outputs in initialization mode: the run stops there, and its log
    carries the FMU's message naming the variable."""
    run, log = run_in_child("libcosim_loop", tmp_path, ssp=str(closed_loop_ssp), duration=0.01,
                            start={"plant": {"mass": -1.0}}, fmus=fmus)
    print(log[-2000:])
    assert run is None or not bool(run["ok"]) or len(run["time"]) == 0, "the run went on"
    assert "invalid robot parameters: mass: must be > 0 kg" in log, log



def test_invalid_parameters_in_ecos_are_in_its_debug_log(closed_loop_ssp, tmp_path):
    """Ecos reads the outputs in initialization mode too, but ignores an fmi2Error: the
    FMU's message naming the variable is in its log at level debug (docs/fmu.md, Ecos)."""
    run, log = run_in_child("ecos_loop", tmp_path, ssp=str(closed_loop_ssp), duration=0.002,
                            start={"plant": {"mass": -1.0}}, log_level="debug")
    assert "fmi2GetReal: invalid robot parameters: mass: must be > 0 kg" in log, log[-2000:]


# The largest communication step (sample_period 1 ms, n samples per step with the inputs
# held) at which the paper loop still tracks (RMS |e_pos| < 1 mm over 10 s), measured by
# test_largest_tracking_step and stated in docs/fmu.md; CdprController warns above
# JACOBI_LIMIT_MS.
EXACT_LIMIT_MS = 3
JACOBI_LIMIT_MS = 2
SCAN_MS = range(1, 11)


def _exact_rms(fmus, h):
    try:
        loop = closed_loop(fmus["plant"], fmus["controller"], fmus["reference"],
                           duration=DURATION, te=h, sample_period=TE)
    except Exception as e:  # the loop diverged far enough for a model error
        return float("inf"), f"stopped: {str(e)[:60]}"
    e = np.linalg.norm(loop["pose"][:, :3] - loop["ref"][:, :3], axis=1)
    return float(np.sqrt(np.mean(e ** 2))), ""


def _jacobi_rms(ssp, fmus, tmp_path, h):
    run, log = run_in_child("libcosim_loop", tmp_path, ssp=str(ssp), duration=DURATION, step=h,
                            fmus=fmus)
    if run is None or not bool(run["ok"]) or len(run["time"]) < int(round(DURATION / h)):
        return float("inf"), "stopped"
    return metrics(run)["rms_e_pos"], ""


def _largest(rms_of):
    """Scan SCAN_MS upwards until the loop no longer tracks; (largest tracking step in ms,
    table of (ms, rms, note))."""
    table, largest = [], None
    for ms in SCAN_MS:
        rms, note = rms_of(ms * 1e-3)
        table.append((ms, rms, note))
        if not rms < 1e-3:
            break
        largest = ms
    return largest, table


def test_largest_tracking_step(closed_loop_ssp, fmus, tmp_path):
    exact, t_exact = _largest(lambda h: _exact_rms(fmus, h))
    jacobi, t_jacobi = _largest(lambda h: _jacobi_rms(closed_loop_ssp, fmus, tmp_path, h))
    for what, table in [("exact master (fmpy FMU2Slave, docs/fmu.md order)", t_exact),
                        ("Jacobi master (libcosim)", t_jacobi)]:
        print(f"{what}: communication step -> RMS |e_pos|")
        for ms, rms, note in table:
            print(f"  {ms:3d} ms  {rms * 1e3:12.3f} mm  {note}")
    print(f"largest tracking step: exact {exact} ms, Jacobi {jacobi} ms")
    assert (exact, jacobi) == (EXACT_LIMIT_MS, JACOBI_LIMIT_MS), \
        "the step limits changed: update docs/fmu.md, these constants and the controller's warning"


def test_controller_warns_once_when_the_step_is_too_long_to_track(controller_fmu):
    long_step = the_one_long_step_warning(
        controller_fmu, "controller",
        [JACOBI_LIMIT_MS * 1e-3] * 2 + [(JACOBI_LIMIT_MS + 1) * 1e-3] * 3)
    assert (f"communication step {(JACOBI_LIMIT_MS + 1) * 1e-3} s is longer than "
            f"{JACOBI_LIMIT_MS * 1e-3} s") in long_step
    assert f"({EXACT_LIMIT_MS * 1e-3} s in the exact order" in long_step
