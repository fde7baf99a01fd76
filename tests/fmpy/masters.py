"""The closed loop of the three FMUs in other FMI masters: libcosim (PyPI `libcosimpy`, the
Open Simulation Platform's master) and Ecos (PyPI `ecospy`, needs Debian's libtbb12), both
Jacobi masters, and `jacobi_loop`, the same Jacobi schedule stepped by hand with fmpy's
FMU2Slave, call for call (see docs/fmu.md, "Importing the FMUs").

libcosim and Ecos run in a child process (`run_in_child`): a crash of a master then fails
one test instead of ending the test session, and their console logs can be read.

Each loop returns a dict of arrays: `time` (t_1 .. t_n, the communication points after each
step), `pose`, `pose_ref` (6 columns), `tension` (m columns: 8 for the paper's FMUs, the
robot's m for FMUs packed for a robot), all read after the step.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from cdpr_loop import Unit

HERE = Path(__file__).resolve().parent
COMPONENTS = ("plant", "controller", "reference")


def cables(controller_fmu):
    """The number of cables of a controller FMU: its tension[1..m] outputs."""
    from fmpy import read_model_description

    md = read_model_description(str(controller_fmu))
    return sum(1 for v in md.modelVariables if v.name.startswith("tension["))


def recorded(m):
    """The groups each loop records, for a controller of m cables."""
    return {"plant": [("pose", 6)], "reference": [("pose_ref", 6)],
            "controller": [("tension", m)]}


def metrics(run):
    """RMS and max |e_pos| (m) of the run's pose against the reference, tension range (N)."""
    e = np.linalg.norm(run["pose"][:, :3] - run["pose_ref"][:, :3], axis=1)
    return {"rms_e_pos": float(np.sqrt(np.mean(e ** 2))), "max_e_pos": float(e.max()),
            "tension_min": float(run["tension"].min()), "tension_max": float(run["tension"].max())}


def connections(descriptions):
    """Equal names connect: (source, name, target, name) for every Real (FMI 3.0: Float64)
    input with an output of the same name on another component, in the order of the
    target's variables. `descriptions` maps a component's name to its model description
    (fmpy's)."""
    out = []
    for tname, tmd in descriptions.items():
        for v in tmd.modelVariables:
            if v.causality != "input" or v.type not in ("Real", "Float64"):
                continue
            for sname, smd in descriptions.items():
                sv = next((w for w in smd.modelVariables if w.name == v.name), None)
                if sname != tname and sv is not None and sv.causality == "output":
                    out.append((sname, v.name, tname, v.name))
    return out


def jacobi_loop(fmus, duration=10.0, te=1e-3, start=None, iterations=3, inputs_first=False):
    """libcosim's fixed-step schedule by hand with FMU2Slave. `fmus` maps plant, controller,
    reference to their .fmu; `start` maps a component to {variable: value} set before
    initialization. The schedule: setupExperiment + enterInitializationMode, read the outputs;
    `iterations` times (libcosim: the number of components) set every input from the last
    outputs read, read the outputs again; set them, exitInitializationMode, read; then at each
    t_k: set the inputs from the outputs read at t_k, doStep(t_k, te) for all, read the
    outputs. A component's inputs at t_k + te are the others' outputs at t_k + te, so the
    controller → plant path carries one sample of delay."""
    units = {c: Unit(fmus[c], c) for c in COMPONENTS}
    conns = connections({c: u.md for c, u in units.items()})
    outputs = {c: [v.name for v in u.md.modelVariables if v.causality == "output"
                   and v.type == "Real"] for c, u in units.items()}
    last = {}

    def read(c):
        u = units[c]
        values = u.fmu.getReal([u.vr[n] for n in outputs[c]])
        last[c] = dict(zip(outputs[c], values))

    pending = {c: {} for c in COMPONENTS}

    def transfer():
        for s, sv, t, tv in conns:
            pending[t][tv] = last[s][sv]

    def apply(c):
        if pending[c]:
            u = units[c]
            names = list(pending[c])
            u.fmu.setReal([u.vr[n] for n in names], [pending[c][n] for n in names])

    for c, u in units.items():
        for name, value in (start or {}).get(c, {}).items():
            if isinstance(value, int) and not isinstance(value, bool):
                u.fmu.setInteger([u.vr[name]], [value])
            else:
                u.fmu.setReal([u.vr[name]], [float(value)])
        u.fmu.setupExperiment(startTime=0.0)
        u.fmu.enterInitializationMode()
        read(c)
    for _ in range(iterations):
        for c in COMPONENTS:
            apply(c)
            read(c)
        transfer()
    for c in COMPONENTS:
        apply(c)
        units[c].fmu.exitInitializationMode()
        read(c)
    transfer()

    n = int(round(duration / te))
    m = len(units["controller"].vrs("tension"))
    rec = {"time": [], "pose": [], "pose_ref": [], "tension": []}
    for k in range(n):
        t = k * te
        for c in COMPONENTS:
            apply(c)
            units[c].step(t, te)
            read(c)
        transfer()
        rec["time"].append((k + 1) * te)
        rec["pose"].append([last["plant"][f"pose[{j}]"] for j in range(1, 7)])
        rec["pose_ref"].append([last["reference"][f"pose_ref[{j}]"] for j in range(1, 7)])
        rec["tension"].append([last["controller"][f"tension[{i}]"] for i in range(1, m + 1)])
        if inputs_first:
            # a master that reads an output after setting the inputs of the next
            # communication point sees the command computed from those inputs (Ecos)
            apply("controller")
            pending["controller"] = {}
            u = units["controller"]
            rec["tension"][-1] = u.get("tension", m)
    for u in units.values():
        u.free()
    return {k: np.array(v) for k, v in rec.items()}


def _vr(md_path, names):
    from fmpy import read_model_description

    md = read_model_description(str(md_path))
    by_name = {v.name: v for v in md.modelVariables}
    return [by_name[n].valueReference for n in names]


def libcosim_loop(ssp, duration=10.0, step=None, start=None, fmus=None):
    """Run `ssp` in libcosim (in this process: call it through `run_in_child`). `step` None:
    the SSP's own step (its DefaultExperiment / OSP annotation). `start`: {component:
    {variable: value}} as libcosim initial values; `fmus`: {component: .fmu} to look up value
    references (default: the FMUs next to the SSP)."""
    from libcosimpy.CosimEnums import CosimExecutionState
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ex = (CosimExecution.from_ssp_file(str(ssp)) if step is None
          else CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step * 1e9))))
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    fmus = fmus or {c: Path(ssp).parent / f"Cdpr{c.capitalize()}.fmu" for c in COMPONENTS}
    for c, values in (start or {}).items():
        for name, value in values.items():
            (vr,) = _vr(fmus[c], [name])
            if isinstance(value, int) and not isinstance(value, bool):
                ex.integer_initial_value(index[c], vr, value)
            else:
                ex.real_initial_value(index[c], vr, float(value))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    groups = recorded(cables(fmus["controller"]))
    refs = {c: {g: _vr(fmus[c], [f"{g}[{i}]" for i in range(1, n + 1)])
                for g, n in groups[c]} for c in COMPONENTS}
    vr_time, vr_count = _vr(fmus["controller"], ["sample_time", "sample_count"])
    rec = {"time": [], "pose": [], "pose_ref": [], "tension": [], "sample_time": [],
           "sample_count": []}
    h = None
    ok = True
    while True:
        if not ex.step():
            ok = False
            break
        t = ex.status().current_time * 1e-9
        h = h or t
        rec["time"].append(t)
        rec["pose"].append(obs.last_real_values(index["plant"], refs["plant"]["pose"]))
        rec["pose_ref"].append(obs.last_real_values(index["reference"], refs["reference"]["pose_ref"]))
        rec["tension"].append(obs.last_real_values(index["controller"], refs["controller"]["tension"]))
        rec["sample_time"].append(obs.last_real_values(index["controller"], [vr_time])[0])
        rec["sample_count"].append(obs.last_integer_values(index["controller"], [vr_count])[0])
        if t >= duration - 0.5 * h:
            break
    state = ex.status().state
    out = {k: np.array(v) for k, v in rec.items()}
    out["ok"] = np.array(ok and state != CosimExecutionState.ERROR.value)
    return out


def ecos_loop(ssp, duration=10.0, step=1e-3, start=None, log_level=None):
    """Run `ssp` in Ecos at `step` (Ecos takes the step from its caller); `start`:
    {component: {variable: value}} set before initialization; `log_level` e.g. "debug"
    (Ecos logs the FMUs' messages at that level only)."""
    from ecospy import EcosLib, EcosSimulation

    if log_level:
        EcosLib.set_log_level(log_level)

    m = cables(Path(ssp).parent / "CdprController.fmu")
    sim = EcosSimulation(ssp_path=str(ssp), step_size=step)
    for c, values in (start or {}).items():
        for name, value in values.items():
            if isinstance(value, int) and not isinstance(value, bool):
                sim.set_integer(f"{c}::{name}", value)  # raises when refused
            else:
                sim.set_real(f"{c}::{name}", float(value))
    sim.init()
    rec = {"time": [], "pose": [], "pose_ref": [], "tension": [], "sample_time": [],
           "sample_count": []}
    n = int(round(duration / step))
    for _ in range(n):
        sim.step()
        rec["time"].append(sim.get_time())
        rec["sample_time"].append(sim.get_real("controller::sample_time"))
        rec["sample_count"].append(sim.get_integer("controller::sample_count"))
        rec["pose"].append([sim.get_real(f"plant::pose[{j}]") for j in range(1, 7)])
        rec["pose_ref"].append([sim.get_real(f"reference::pose_ref[{j}]") for j in range(1, 7)])
        rec["tension"].append([sim.get_real(f"controller::tension[{i}]") for i in range(1, m + 1)])
    sim.terminate()
    sim.free()
    out = {k: np.array(v) for k, v in rec.items()}
    out["ok"] = np.array(True)
    return out


def ecos_fmi3(fmu_dir, duration=1.0, step=1e-3, loop=False):
    """Ecos on the FMI 3.0 FMUs (in this process: call it through `run_in_child`): the
    reference alone, or with `loop` the three FMUs connected by equal names (every Float64
    input fed by the output of that name, arrays included). Returns pose_ref[1..6] after each
    step or, with `loop`, at the end only, with the plant's pose[3] and what Ecos reads of the
    array controller::tension."""
    from ecospy import EcosSimulation, EcosSimulationStructure
    from fmpy import read_model_description

    d = Path(fmu_dir) / "fmi3"
    comps = ["plant", "controller", "reference"] if loop else ["reference"]
    paths = {c: str(d / f"Cdpr{c.capitalize()}.fmu") for c in comps}
    mds = {c: read_model_description(p) for c, p in paths.items()}
    s = EcosSimulationStructure()
    for c in comps:
        s.add_model(c, paths[c])
    for src, name, t, _ in connections(mds):
        s.make_real_connection(f"{src}::{name}", f"{t}::{name}")
    sim = EcosSimulation(structure=s, step_size=step)
    sim.init()
    rec = {"pose_ref": [], "z": [], "tension": []}
    for _ in range(int(round(duration / step))):
        sim.step()
        if not loop:
            rec["pose_ref"].append([sim.get_real(f"reference::pose_ref[{j}]") for j in range(1, 7)])
    if loop:
        # read once, at the end: read after every step in this loop, Ecos gives 0 for the
        # plant's pose from the second step on
        rec["pose_ref"].append([sim.get_real(f"reference::pose_ref[{j}]") for j in range(1, 7)])
        rec["z"].append(sim.get_real("plant::pose[3]"))
        rec["tension"].append(sim.get_real("controller::tension"))
    sim.terminate()
    sim.free()
    return {k: np.array(v) for k, v in rec.items()}


def assert_close_runs(run, ref, what, tol=1e-9):
    """Each recorded group (pose, pose_ref, tension) of `run` within `tol` times its size
    (max(1, max |value|)) of `ref`'s."""
    for k in ["pose", "pose_ref", "tension"]:
        size = max(1.0, float(np.abs(ref[k]).max()))
        diff = float(np.abs(run[k] - ref[k]).max())
        assert diff <= tol * size, f"{what}: {k} differs by {diff} (size {size})"


def long_step_warnings(controller_fmu, name, steps):
    """The controller (logging on: a warning needs it) with the platform's reference at rest,
    stepped by `steps` (s) from 0: after each step, the long-step warnings ("... is longer
    than ...") logged so far."""
    c = Unit(controller_fmu, name, logging_on=True)
    c.init()
    c.set("pose_ref", [0, 0, 5.5, 0, 0, 0])
    t, seen = 0.0, []
    for h in steps:
        c.step(t, h)
        t += h
        seen.append([m for m in c.messages if "is longer than" in m])
    c.free()
    return seen


def the_one_long_step_warning(controller_fmu, name, steps):
    """long_step_warnings over `steps`: none after the second step, exactly one after the
    last; that warning's text."""
    seen = long_step_warnings(controller_fmu, name, steps)
    assert seen[1] == [], seen
    print(seen[-1])
    assert len(seen[-1]) == 1, seen
    return seen[-1][0]


def run_in_child(function, tmp_path, **kwargs):
    """Run `masters.<function>(**kwargs)` in a child Python (same interpreter) and return
    (its result dict of arrays or None when it failed, the child's stdout + stderr)."""
    out = Path(tmp_path) / f"{function}-{os.getpid()}-{len(list(Path(tmp_path).iterdir()))}.npz"
    code = (
        "import json, sys, numpy as np\n"
        f"sys.path.insert(0, {str(HERE)!r})\n"
        "import masters\n"
        "kw = json.loads(sys.argv[1])\n"
        f"r = masters.{function}(**kw)\n"
        "np.savez(sys.argv[2], **r)\n"
    )
    proc = subprocess.run([sys.executable, "-c", code, json.dumps(kwargs, default=str), str(out)],
                          capture_output=True, text=True, timeout=900)
    log = proc.stdout + proc.stderr
    if proc.returncode != 0 or not out.is_file():
        return None, f"exit code {proc.returncode}\n{log}"
    with np.load(out) as z:
        return {k: z[k] for k in z.files}, log


def libcosim_until(ssp, stop):
    """libcosim's simulate_until(stop) from the SSP's own step: the time it ends at."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(str(ssp))
    ok = ex.simulate_until(int(round(stop * 1e9)))
    return {"ok": np.array(bool(ok)), "end": np.array(ex.status().current_time * 1e-9)}


def ecos_until(ssp, stop, step=1e-3):
    """Ecos's step_until(stop) and then step_for(step / 2) at `step`: the times it ends at."""
    from ecospy import EcosSimulation

    m = cables(Path(ssp).parent / "CdprController.fmu")
    sim = EcosSimulation(ssp_path=str(ssp), step_size=step)
    sim.init()
    sim.step_until(stop)
    end = sim.get_time()
    sim.step_for(0.5 * step)
    after = sim.get_time()
    sim.terminate()
    sim.free()
    return {"end": np.array(end), "after_half_step": np.array(after)}
