"""Fixtures of the fmpy test harness.

* ``fmu_dir``: the folder of the packed FMUs, ``$CDPR_FMU_DIR`` or ``<repo>/dist``
  (``scripts/pack dist`` writes them there);
* ``fmu_path(name)``: the path of ``<fmu_dir>/<name>`` (``.fmu`` added when missing), failing
  with a hint when it has not been packed; ``fmi3_path(name)`` the same for the FMI 3.0
  ``<fmu_dir>/fmi3/<name>.fmu``; ``plant_fmu``, ``controller_fmu``,
  ``reference_fmu`` and ``closed_loop_ssp`` for the project's FMUs; ``robot_dir(robot)`` for
  the folder of the FMUs packed for scenarios/<robot>.toml;
* ``example_fmu``: the fmi2-export example (a damped oscillator), built with cargo and packed
  with cdpr-pack into a temporary folder, once per session (``$CDPR_EXAMPLE_FMU`` may point
  to an already packed one).
"""

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _cargo():
    return os.environ.get("CARGO") or shutil.which("cargo") or "cargo"


def _run(args):
    """Run a command in the repository, failing the test with its output on error."""
    proc = subprocess.run(args, cwd=REPO, capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.fail(f"{' '.join(map(str, args))} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    return proc.stdout


def target_dir():
    """cargo's target directory (honours CARGO_TARGET_DIR)."""
    meta = json.loads(_run([_cargo(), "metadata", "--format-version", "1", "--no-deps"]))
    return Path(meta["target_directory"])


def build_and_pack_example(out_dir, ssp=None):
    """Build the fmi2-export example libraries and cdpr-pack (release: after scripts/pack this
    is almost a no-op) and pack them into ``out_dir``; returns the path of Oscillator.fmu."""
    _run([_cargo(), "build", "-q", "--release", "-p", "cdpr-pack"])
    _run([_cargo(), "build", "-q", "--release", "-p", "fmi2-export",
          "--example", "oscillator", "--example", "force_source"])
    release = target_dir() / "release"
    libs = [release / "examples" / "liboscillator.so", release / "examples" / "libforce_source.so"]
    args = [str(release / "cdpr-pack"), "--out", str(out_dir)]
    args += ["--ssp", ssp] if ssp else ["--no-ssp"]
    _run(args + [str(lib) for lib in libs])
    return Path(out_dir) / "Oscillator.fmu"


@pytest.fixture(scope="session")
def fmu_dir():
    return Path(os.environ.get("CDPR_FMU_DIR", REPO / "dist"))


@pytest.fixture(scope="session")
def fmu_path(fmu_dir):
    def find(name):
        path = fmu_dir / (name if "." in name else f"{name}.fmu")
        if not path.is_file():
            pytest.fail(f"{path} not found: pack the FMUs first (scripts/pack {fmu_dir})")
        return path

    return find


@pytest.fixture(scope="session")
def fmi3_path(fmu_path):
    return lambda name: fmu_path(f"fmi3/{name}.fmu")


@pytest.fixture(scope="session")
def robot_dir(fmu_dir):
    """``robot_dir(robot)``: ``<fmu_dir>/<robot>``, where scripts/pack writes the FMUs packed
    for scenarios/<robot>.toml (``cdpr pack --scenario``)."""
    def find(robot):
        d = fmu_dir / robot
        if not (d / "CdprPlant.fmu").is_file():
            pytest.fail(f"{d}/CdprPlant.fmu not found: pack the FMUs first (scripts/pack)")
        return d

    return find


def _packed(name):
    """A session fixture: the path of the packed file `name` (``fmu_path(name)``)."""

    @pytest.fixture(scope="session")
    def fixture(fmu_path):
        return fmu_path(name)

    return fixture


plant_fmu = _packed("CdprPlant")
controller_fmu = _packed("CdprController")
reference_fmu = _packed("CdprReference")
closed_loop_ssp = _packed("CdprClosedLoop.ssp")


@pytest.fixture(scope="session")
def example_dir(tmp_path_factory):
    """Folder with the packed example FMUs (Oscillator.fmu, ForceSource.fmu) and
    Example.ssp connecting them by equal names."""
    given = os.environ.get("CDPR_EXAMPLE_FMU")
    if given:
        return Path(given).parent
    out = tmp_path_factory.mktemp("example")
    build_and_pack_example(out, ssp="Example.ssp")
    return out


@pytest.fixture(scope="session")
def example_fmu(example_dir):
    return example_dir / "Oscillator.fmu"
