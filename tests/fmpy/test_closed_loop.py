"""The closed loop of the three FMUs against the native `cdpr simulate` of
scenarios/paper.toml (same seed): stepped by hand with fmpy's FMU2Slave it must agree to
1e-9 on every signal; through fmpy's SSP simulator (a Jacobi master: one sample of delay on
the direct feedthrough controller → plant, connectors starting at 0) it agrees within
0.42 mm. The fmpy container FMU is in test_container.py. See docs/fmu.md."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cdpr_loop import closed_loop, max_difference, read_native, scale
from conftest import REPO, _cargo

TE = 1e-3


def cdpr_exe():
    """Build (release, a no-op when current) and locate the cdpr binary."""
    subprocess.run([_cargo(), "build", "-q", "--release", "--locked", "--bin", "cdpr"],
                   cwd=REPO, check=True)
    meta = subprocess.run([_cargo(), "metadata", "--format-version", "1", "--no-deps"],
                          cwd=REPO, capture_output=True, text=True, check=True).stdout
    return Path(json.loads(meta)["target_directory"]) / "release" / "cdpr"


def run_native(out, law):
    """The native run, with the external wrench sampled at the control instants (the only
    way an FMI master can deliver it to the plant)."""
    subprocess.run([str(cdpr_exe()), "simulate", "--scenario", str(REPO / "scenarios" / "paper.toml"),
                    "--law", law, "--disturbance-sampling", "sample", "--out", str(out)],
                   cwd=REPO, check=True, capture_output=True)
    return read_native(Path(out) / "timeseries.csv")


@pytest.fixture(scope="session")
def native(tmp_path_factory):
    return run_native(tmp_path_factory.mktemp("native"), "astc_ff")


@pytest.fixture(scope="session")
def fmu_loop(plant_fmu, controller_fmu, reference_fmu):
    return closed_loop(plant_fmu, controller_fmu, reference_fmu, duration=10.0, te=TE)


def assert_equal_loops(fmu_loop, native, what):
    assert len(fmu_loop["time"]) == len(native["time"]) == 10001
    diff = max_difference(fmu_loop, native)
    size = scale(native)
    print(f"FMU2Slave loop vs native ({what}), max |difference| per signal:", diff)
    # 1e-9 relative to the signal's size (tensions and wrenches are thousands of N; the
    # reference FMU's time is accumulated by the master, t_k + h, not k·Te: an ulp of time
    # is all that differs, amplified by the super-twisting term)
    for k, d in diff.items():
        assert d <= 1e-9 * size[k], f"{k}: {d} (size {size[k]})"
    return diff


def test_fmu_loop_equals_the_native_loop(native, fmu_loop):
    assert_equal_loops(fmu_loop, native, "ASTC+FF")
    # and the loop really tracks (not two identical failures)
    e = fmu_loop["pose"][:, :3] - fmu_loop["ref"][:, :3]
    assert np.sqrt(np.mean(np.sum(e ** 2, axis=1))) < 1e-3


def test_atsmc_fmu_loop_equals_the_native_loop(plant_fmu, controller_fmu, reference_fmu,
                                              tmp_path):
    """law = atsmc in CdprController is the library's ATSMC."""
    loop = closed_loop(plant_fmu, controller_fmu, reference_fmu, duration=10.0, te=TE, law=3)
    assert_equal_loops(loop, run_native(tmp_path, "atsmc"), "ATSMC")
    assert np.all(loop["alpha"] == 0.0)


def test_ssp_simulation_tracks_like_the_native_loop(closed_loop_ssp, native):
    """fmpy's SSP master steps every component, then copies outputs to inputs (Jacobi):
    the controller → plant feedthrough gets a one-sample delay, and the connectors start
    at 0 (the first command sees pose_meas = 0). Measured: within 0.42 mm / 0.42 mrad of
    the native loop, tensions within the limits."""
    from fmpy.ssp.simulation import simulate_ssp

    r = simulate_ssp(str(closed_loop_ssp), stop_time=10.0, step_size=TE)
    n = 10000
    # row k holds the outputs after the step from t_k, i.e. the measurement of sample k+1
    pm = np.array([r[f"plant.pose_meas[{j}]"] for j in range(1, 7)]).T[:n]
    diff = np.abs(pm - native["pose_meas"][1:n + 1])
    print("SSP vs native, max |pose_meas difference| per axis:", diff.max(axis=0))
    assert diff[:, :3].max() < 1e-3 and diff[:, 3:].max() < 1e-3
    t = np.array([r[f"plant.tension[{i}]"] for i in range(1, 9)]).T
    assert t.min() >= 10.0 - 1e-9 and t.max() <= 10000.0 + 1e-9
