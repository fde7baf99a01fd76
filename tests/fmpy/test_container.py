"""The closed loop of the three FMUs as one fmpy container FMU (fmpy 0.3.32,
fmpy.container_fmu), simulated with fmpy.simulate_fmu at 1 ms for 10 s and compared with the
native `cdpr simulate --disturbance-sampling sample` run of scenarios/paper.toml.

What the container does (read in fmpy's container-fmu sources, native/container-fmu, and
checked here):

* One shared library, container_fmu.so, exports both the fmi2* and the fmi3* API; the
  container is FMI 2.0 or 3.0 as its modelDescription.xml says (here 2.0, Co-Simulation,
  modelIdentifier container_fmu). Each component is loaded by its own FMI version (here three
  FMI 2.0 Co-Simulation FMUs, unpacked to resources/<FMU name>/).
* fmi2ExitInitializationMode applies every connection once, then exits initialization of each
  component. fmi2DoStep(t, H) accepts only whole multiples H of fixedStepSize (0.0015 s with a
  1 ms fixed step is an error). It runs H / fixedStepSize fixed steps. Each fixed step calls
  doStep on every component (in list order with parallelDoStep=False; with True they run in
  parallel) and then applies the connections.
* The connections are applied one after the other, in the order of the configuration. Each
  one reads its source and sets its destination straight away, so a connection sees what the
  connections before it have set (Gauss-Seidel inside the list, not Jacobi). A read of a
  container output is passed through to the component when it happens.

So the order of the connections matters for the direct-feedthrough controller:

* The five connections into the controller (reference.pose_ref, pose_dot_ref,
  pose_ddot_ref; plant.pose_meas, pose_dot_meas) come before controller.tension ->
  plant.tension. Then the tension is read after the controller's inputs of t_k are set. That is
  exactly the master of docs/model.md §5, and the container reproduces the native loop to 1e-9
  relative, like the FMU2Slave loop of test_closed_loop.py. Measured: pose within 1.8e-15 m /
  3.3e-16 rad, tensions within 2.0e-10 N (of about 5000 N).
* The tension connection comes first. Then the plant receives the command computed from the
  controller's inputs of the previous sample, with the controller's states already advanced
  (its first command uses the controller's start values). The measurement and reference
  reach the plant one sample (1 ms) late, like the Jacobi SSP master of test_closed_loop.py:
  pose within 0.42 mm / 0.42 mrad of the native loop, tensions up to about 100 N apart.

Pitfalls of fmpy 0.3.32's container_fmu that the builder below works around:

* write_configuration writes a connection's type as the component variable's type ("Real"
  for FMI 2), but the container only knows "Float64". Instantiation then fails with
  'unknown variant `Real`'. The connectors are therefore passed as Float64-typed copies: the
  container uses only their value references and calls fmi2GetReal/fmi2SetReal on FMI 2
  components.
* create_container_fmu numbers the container's variables by their position (0, 1, ...). The
  container answers value reference 0 with its time and maps reference i to the i-th entry of
  variableMappings. So `time` comes first and the mappings follow in the order of
  modelVariables.
* create_container_fmu deletes and recreates its unzipdir, which must already exist. It also
  zips that folder into an archive inside the same folder, so the FMU carries a stray
  Container.zip. This does no harm. The FMU is written outside that folder.
"""

import json
import subprocess
import zipfile
from pathlib import Path

import attrs
import numpy as np
import pytest

from cdpr_loop import max_difference, read_native, scale
from conftest import REPO, _cargo

TE = 1e-3
STOP = 10.0

# container outputs: (component, variable group, size)
OUTPUTS = [("plant", "pose", 6), ("controller", "tension", 8), ("reference", "pose_ref", 6)]
# the inputs of the controller (fed before its tension is read, in the exact ordering)
TO_CONTROLLER = [("reference", g, 6) for g in ("pose_ref", "pose_dot_ref", "pose_ddot_ref")] + \
                [("plant", g, 6) for g in ("pose_meas", "pose_dot_meas")]
TO_PLANT = [("controller", "tension", 8), ("reference", "wrench_ext", 6)]


def build_container(out_dir, fmus, controller_inputs_first=True):
    """Pack the three FMUs (``fmus``: component name -> .fmu path) into
    ``out_dir/CdprContainer.fmu``, an FMI 2.0 container with a fixed step of TE whose
    connections join equal names. With ``controller_inputs_first`` the connections into the
    controller come before those into the plant; otherwise after them."""
    from fmpy import read_model_description
    from fmpy.container_fmu.cli import create_container_fmu
    from fmpy.container_fmu.config import Component, Configuration, Connection
    from fmpy.model_description import (CoSimulation, DefaultExperiment, ModelDescription,
                                        ModelVariable, Unknown)

    comps, variables = {}, {}
    for name, path in fmus.items():
        md = read_model_description(str(path))
        comps[name] = Component(name=name, filename=Path(path), modelDescription=md)
        variables[name] = {v.name: v for v in md.modelVariables}

    def names(group, n):
        return [f"{group}[{i}]" for i in range(1, n + 1)]

    def float64(v):
        # see the module docstring: the connection type must be the container's Float64
        return attrs.evolve(v, type="Float64")

    def connect(src, group, n, dst):
        return Connection(comps[src], [float64(variables[src][x]) for x in names(group, n)],
                          comps[dst], [float64(variables[dst][x]) for x in names(group, n)])

    to_controller = [connect(src, g, n, "controller") for src, g, n in TO_CONTROLLER]
    to_plant = [connect(src, g, n, "plant") for src, g, n in TO_PLANT]
    connections = to_controller + to_plant if controller_inputs_first else to_plant + to_controller

    model_variables = [ModelVariable(type="Real", variability="continuous",
                                     causality="independent", name="time")]
    mappings = {}
    for comp, group, n in OUTPUTS:
        for x in names(group, n):
            v = ModelVariable(type="Real", variability="continuous", causality="output",
                              initial="calculated", name=f"{comp}.{x}")
            model_variables.append(v)
            mappings[v] = [(comps[comp], variables[comp][x])]
    outputs = model_variables[1:]
    md = ModelDescription(
        fmiVersion="2.0", modelName="CdprContainer", instantiationToken="{cdpr-container}",
        description="CdprReference, CdprController and CdprPlant connected by equal names",
        defaultExperiment=DefaultExperiment(startTime="0", stopTime=str(STOP), stepSize=str(TE)),
        coSimulation=CoSimulation(modelIdentifier="container_fmu", fixedInternalStepSize=TE),
        modelVariables=model_variables,
        outputs=[Unknown(variable=v) for v in outputs],
        initialUnknowns=[Unknown(variable=v) for v in outputs])
    config = Configuration(parallelDoStep=False, modelDescription=md,
                           components=[comps[n] for n in ("reference", "controller", "plant")],
                           connections=connections, variableMappings=mappings)
    out_dir = Path(out_dir)
    (out_dir / "unzip").mkdir(parents=True, exist_ok=True)
    fmu = out_dir / "CdprContainer.fmu"
    create_container_fmu(config, out_dir / "unzip", fmu)
    return fmu


def simulate_container(fmu, step=TE):
    """simulate_fmu with communication step ``step`` for STOP seconds; a dict of (n, k) arrays
    per output group."""
    from fmpy import simulate_fmu

    r = simulate_fmu(str(fmu), stop_time=STOP, step_size=step, output_interval=step)
    out = {"time": r["time"]}
    for comp, group, n in OUTPUTS:
        out[group] = np.array([r[f"{comp}.{group}[{i}]"] for i in range(1, n + 1)]).T
    return out


@pytest.fixture(scope="session")
def native(tmp_path_factory):
    """The native run, with the external wrench sampled at the control instants (as in
    test_closed_loop.py)."""
    out = tmp_path_factory.mktemp("native")
    subprocess.run([_cargo(), "build", "-q", "--release", "--locked", "--bin", "cdpr"],
                   cwd=REPO, check=True)
    exe = Path(json.loads(subprocess.run(
        [_cargo(), "metadata", "--format-version", "1", "--no-deps"], cwd=REPO,
        capture_output=True, text=True, check=True).stdout)["target_directory"]) / "release" / "cdpr"
    subprocess.run([str(exe), "simulate", "--scenario", str(REPO / "scenarios" / "paper.toml"),
                    "--law", "astc-ff", "--disturbance-sampling", "sample", "--out", str(out)],
                   cwd=REPO, check=True, capture_output=True)
    return read_native(out / "timeseries.csv")


@pytest.fixture(scope="session")
def components(plant_fmu, controller_fmu, reference_fmu):
    return {"reference": reference_fmu, "controller": controller_fmu, "plant": plant_fmu}


@pytest.fixture(scope="session")
def exact_container(tmp_path_factory, components):
    return build_container(tmp_path_factory.mktemp("container_exact"), components,
                           controller_inputs_first=True)


@pytest.fixture(scope="session")
def delayed_container(tmp_path_factory, components):
    return build_container(tmp_path_factory.mktemp("container_delayed"), components,
                           controller_inputs_first=False)


def test_container_is_an_fmi2_cs_fmu_with_the_connections_in_order(exact_container):
    """The packed container: FMI 2.0 Co-Simulation, sequential doStep, a 1 ms fixed step,
    and in container.json every connection into the controller comes before the one that
    carries the tension to the plant."""
    from fmpy import read_model_description

    md = read_model_description(str(exact_container))
    assert md.fmiVersion == "2.0" and md.coSimulation.modelIdentifier == "container_fmu"
    assert [v.name for v in md.modelVariables][:2] == ["time", "plant.pose[1]"]
    with zipfile.ZipFile(exact_container) as z:
        conf = json.loads(z.read("resources/container.json"))
    assert conf["parallelDoStep"] is False and conf["fixedStepSize"] == TE
    names = [c["name"] for c in conf["components"]]
    assert names == ["reference", "controller", "plant"]
    assert {c["fmiMajorVersion"] for c in conf["components"]} == {"2"}
    dst = [names[c["dstComponent"]] for c in conf["connections"]]
    assert {c["variableType"] for c in conf["connections"]} == {"Float64"}
    assert dst == ["controller"] * 5 + ["plant"] * 2
    assert [c["size"] for c in conf["connections"]] == [6] * 5 + [8, 6]


def test_container_with_controller_inputs_first_equals_the_native_loop(exact_container, native):
    """Connections into the controller first: the tension is read after the controller's
    inputs of t_k are set (docs/model.md §5), so the container reproduces the native loop to 1e-9
    relative (measured: pose 1.8e-15, tension 2.0e-10 N)."""
    r = simulate_container(exact_container)
    assert len(r["time"]) == len(native["time"]) == 10001
    assert np.abs(r["time"] - native["time"]).max() < 1e-12
    diff = max_difference({"pose": r["pose"], "tension": r["tension"], "ref": r["pose_ref"]},
                          native)
    size = scale(native)
    print("\ncontainer (controller inputs first) vs native, max |difference|:",
          {k: f"{d:.3g}" for k, d in diff.items()})
    for k, d in diff.items():
        assert d <= 1e-9 * size[k], f"{k}: {d} (size {size[k]})"
    # the loop really tracks (not two identical failures) and the tensions stay feasible
    e = r["pose"][:, :3] - r["pose_ref"][:, :3]
    assert np.sqrt(np.mean(np.sum(e ** 2, axis=1))) < 1e-3
    assert r["tension"].min() >= 10.0 - 1e-9 and r["tension"].max() <= 10000.0 + 1e-9


def test_container_with_tension_connection_first_lags_one_sample(delayed_container, native):
    """Tension connection first: the plant gets the command computed from the controller's
    inputs of the previous sample (one-sample delay of measurement and reference, as with the
    Jacobi SSP master). Measured: pose within 0.42 mm / 0.42 mrad of the native loop. The
    order of the connections really matters: the difference is far above round-off."""
    r = simulate_container(delayed_container)
    assert len(r["time"]) == len(native["time"]) == 10001
    diff = np.abs(r["pose"] - native["pose"]).max(axis=0)
    dt = np.abs(r["tension"] - native["tension"]).max()
    print("\ncontainer (tension connection first) vs native, max |pose difference| per axis:",
          [f"{d:.3g}" for d in diff], f"max |tension difference|: {dt:.3g} N")
    assert diff.max() > 1e-4, "no delay: the connection order no longer matters"
    assert diff[:3].max() < 0.5e-3 and diff[3:].max() < 0.5e-3
    assert r["tension"].min() >= 10.0 - 1e-9 and r["tension"].max() <= 10000.0 + 1e-9


def test_container_steps_its_fixed_step_inside_a_longer_communication_step(exact_container,
                                                                           native):
    """Driven at 10 ms, the container runs ten 1 ms steps per fmi2DoStep and applies the
    connections after each: every tenth native sample, still to 1e-9 relative. A step that is
    not a whole multiple of the fixed step is refused."""
    from fmpy.fmi1 import FMICallException

    r = simulate_container(exact_container, step=10 * TE)
    assert len(r["time"]) == 1001
    k = np.round(r["time"] / TE).astype(int)
    assert np.array_equal(k, np.arange(0, 10001, 10))
    size = scale(native)
    diff = {g: float(np.abs(r[g] - native[g][k]).max()) for g in ("pose", "tension")}
    print("\ncontainer at 10 ms vs native, max |difference|:",
          {g: f"{d:.3g}" for g, d in diff.items()})
    for g, d in diff.items():
        assert d <= 1e-9 * size[g], f"{g}: {d} (size {size[g]})"
    with pytest.raises(FMICallException):
        simulate_container(exact_container, step=1.5 * TE)
