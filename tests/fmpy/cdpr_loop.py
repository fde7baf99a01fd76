"""Drive the cdpr FMUs step by step with fmpy's FMU2Slave: a small wrapper per unit and the
closed loop of docs/model.md §5 (read reference and plant, set the controller's inputs, read the
tensions, set the plant's inputs, then step all three)."""

import csv
from ctypes import byref
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi3 import FMU3Slave


def callbacks(logger):
    """fmi2CallbackFunctions with fmpy's calloc/free and `logger` (called as
    ``logger(env, instance, status, category, message)``) behind fmpy's logger proxy. Keep the
    result alive while the FMU uses it (ctypes frees the callbacks with it)."""
    from fmpy import calloc, free
    from fmpy.logging import addLoggerProxy

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(cb))
    return cb


# fmpy's logger proxy (fmpy.logging.addLoggerProxy) keeps one Python callback for the whole
# process, the last one registered: every FMU's messages reach it. The callback below hands
# each message to the Unit of the instance name that logged it.
_UNITS = {}


def _log(env, instance, status, category, message):
    unit = _UNITS.get(instance.decode(errors="replace") if instance else "")
    if unit is not None:
        unit.messages.append(message.decode(errors="replace"))


class Unit:
    """One FMU instance (Co-Simulation, or Model Exchange when `model_exchange`) with its
    value references and a message log (the messages logged under its instance name; give
    the live Units different names)."""

    def __init__(self, path, name, logging_on=False, model_exchange=False):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []
        self._groups = {}
        _UNITS[name] = self
        cb = callbacks(_log)
        self._cb = cb
        kind, interface = (FMU2Model, self.md.modelExchange) if model_exchange else \
            (FMU2Slave, self.md.coSimulation)
        self.fmu = kind(guid=self.md.guid, unzipDirectory=self.dir,
                        modelIdentifier=interface.modelIdentifier, instanceName=name)
        self.fmu.instantiate(callbacks=cb, loggingOn=logging_on)

    def vrs(self, group, n=None):
        key = (group, n)
        if key not in self._groups:
            if n is None:
                n = sum(1 for v in self.vr if v.startswith(group + "["))
            self._groups[key] = [self.vr[f"{group}[{i}]"] for i in range(1, n + 1)]
        return self._groups[key]

    def init(self, start=None, t0=0.0):
        self.fmu.setupExperiment(startTime=t0)
        _set_starts(start, self.vr, self.fmu.setInteger, self.fmu.setReal)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def get(self, group, n=None):
        return self.fmu.getReal(self.vrs(group, n))

    def set(self, group, values):
        self.fmu.setReal(self.vrs(group, len(values)), [float(v) for v in values])

    def step(self, t, h):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def free(self):
        """Terminate (when the state allows it: not after an error) and free."""
        from fmpy.fmi1 import FMICallException

        try:
            self.fmu.terminate()
        except FMICallException:
            pass
        self.fmu.freeInstance()


def _set_starts(start, vr, set_int, set_float):
    """Each value of the dict `start` (variable name: value) through set_int when it is an
    int (not a bool), through set_float otherwise."""
    for name, value in (start or {}).items():
        if isinstance(value, int) and not isinstance(value, bool):
            set_int([vr[name]], [value])
        else:
            set_float([vr[name]], [float(value)])


class Unit3:
    """One FMI 3.0 Co-Simulation instance with the interface of cdpr_loop.Unit: `vr` holds
    the FMI 3.0 names and, for an array, the FMI 2.0 names of its elements too (so that the
    loop finds ``motor_torque[1]``); `get(group, n)` reads an array variable at once or the
    scalars ``group[1..n]``. With `event_mode` the instance is instantiated with
    eventModeUsed: an event ends in Event Mode, where the next loop iteration sets the
    inputs and reads the outputs, then fmi3UpdateDiscreteStates and fmi3EnterStepMode come
    before the next fmi3DoStep."""

    def __init__(self, path, name, event_mode=False, early_return=False):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        for v in self.md.modelVariables:
            for i in range(1, self.size(v.name) + 1 if v.dimensions else 0):
                self.vr[f"{v.name}[{i}]"] = v.valueReference
        self.messages = []
        self.event_mode = event_mode
        self.in_event_mode = False
        self.events = 0
        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate(eventModeUsed=event_mode, earlyReturnAllowed=early_return,
                             logMessage=self._log)

    def _log(self, env, status, category, message):
        self.messages.append(message.decode(errors="replace"))

    def size(self, name):
        """The number of elements of an array variable (1 for a scalar)."""
        n = 1
        for d in self.vars[name].dimensions:
            n *= int(d.start) if d.start is not None else int(d.variable.start)
        return n

    def init(self, start=None, t0=0.0):
        self.fmu.enterInitializationMode(startTime=t0)
        _set_starts(start, self.vr, self.fmu.setInt32, self.fmu.setFloat64)
        self.fmu.exitInitializationMode()
        self.in_event_mode = self.event_mode

    def _refs(self, group, n):
        if group in self.vars:
            return [self.vr[group]], self.size(group)
        n = n if n is not None else sum(1 for v in self.vr if v.startswith(group + "["))
        return [self.vr[f"{group}[{i}]"] for i in range(1, n + 1)], n

    def get(self, group, n=None):
        vrs, n = self._refs(group, n)
        return self.fmu.getFloat64(vrs, n)

    def set(self, group, values):
        vrs, n = self._refs(group, len(values))
        self.fmu.setFloat64(vrs, [float(v) for v in values])

    def step(self, t, h):
        if self.in_event_mode:
            self.fmu.updateDiscreteStates()
            self.fmu.enterStepMode()
            self.in_event_mode = False
        event, terminate, early, last = self.fmu.doStep(t, h)
        assert not terminate and not early and last == t + h, (terminate, early, last, t + h)
        if event:
            assert self.event_mode
            self.fmu.enterEventMode()
            self.in_event_mode = True
            self.events += 1

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def closed_loop(plant_fmu, controller_fmu, reference_fmu, duration=10.0, te=1e-3,
                law=1, progress=None, sample_period=None, controller_start=None, extra=(),
                integers=(), cables=False, plant_start=None, unit=None):
    """The three FMUs connected by equal names, stepped at te; returns a dict of arrays
    with the columns of `cdpr simulate`'s timeseries.csv (time, pose_*, pose_dot_*,
    pose_meas_*, tension_i, ...). The controller samples at `sample_period` (default te),
    with the parameters `controller_start` ({name: value}) set too; `extra` and `integers`
    name scalar Real and Integer outputs of the controller recorded as well (key = the
    name). With `cables` only plant.cable_length_meas → controller.cable_length_meas and
    plant.cable_speed_meas → controller.cable_speed_meas are wired (no pose; set the
    controller's `measurement` = 2 in `controller_start`); `plant_start` sets the plant's
    parameters. A plant with drives (motor_torque inputs) is also wired winch_speed to the
    controller and motor_torque to the plant. `unit(path, name)` makes the instances
    (default: ``Unit``, FMI 2.0 Co-Simulation)."""
    unit = unit or Unit
    plant = unit(plant_fmu, "plant")
    ctrl = unit(controller_fmu, "controller")
    ref = unit(reference_fmu, "reference")
    plant.init(plant_start)
    ctrl.init({"law": law, "sample_period": sample_period or te, **(controller_start or {})})
    ref.init()
    # a plant with drives: its winch speeds to the controller, the controller's motor
    # torques (actuation = 2, the default of FMUs packed for such a robot) to the plant
    drives = "motor_torque[1]" in plant.vr
    n = int(round(duration / te))
    cols = {k: [] for k in ["time", "pose", "pose_dot", "pose_meas", "pose_dot_meas",
                            "ref", "wrench", "sigma", "alpha", "tension", "wrench_ext",
                            *extra, *integers]}
    for k in range(n + 1):
        t = k * te
        r = {g: ref.get(g, 6) for g in ["pose_ref", "pose_dot_ref", "pose_ddot_ref", "wrench_ext"]}
        meas = plant.get("pose_meas", 6), plant.get("pose_dot_meas", 6)
        if cables:
            ctrl.set("cable_length_meas", plant.get("cable_length_meas"))
            ctrl.set("cable_speed_meas", plant.get("cable_speed_meas"))
        else:
            ctrl.set("pose_meas", meas[0])
            ctrl.set("pose_dot_meas", meas[1])
        for g in ["pose_ref", "pose_dot_ref", "pose_ddot_ref"]:
            ctrl.set(g, r[g])
        if drives:
            ctrl.set("winch_speed", plant.get("winch_speed"))
        tension = ctrl.get("tension")
        torque = ctrl.get("motor_torque") if drives else None
        cols["time"].append(t)
        cols["pose"].append(plant.get("pose", 6))
        cols["pose_dot"].append(plant.get("pose_dot", 6))
        cols["pose_meas"].append(meas[0])
        cols["pose_dot_meas"].append(meas[1])
        cols["ref"].append(r["pose_ref"])
        cols["wrench"].append(ctrl.get("wrench", 6))
        cols["sigma"].append(ctrl.get("sigma", 6))
        cols["alpha"].append(ctrl.get("alpha", 6))
        cols["tension"].append(tension)
        cols["wrench_ext"].append(r["wrench_ext"])
        for name in extra:
            cols[name].append(ctrl.fmu.getReal([ctrl.vr[name]])[0])
        for name in integers:
            cols[name].append(ctrl.fmu.getInteger([ctrl.vr[name]])[0])
        if k == n:
            break
        plant.set("tension", tension)
        if drives:
            plant.set("motor_torque", torque)
        plant.set("wrench_ext", r["wrench_ext"])
        for u in (ref, ctrl, plant):
            u.step(t, te)
        if progress and k % 1000 == 0:
            progress(k, n)
    for u in (plant, ctrl, ref):
        u.free()
    return {k: np.array(v) for k, v in cols.items()}


AXES = ["x", "y", "z", "phi", "theta", "psi"]


def read_native(path):
    """`cdpr simulate`'s timeseries.csv as the same dict of arrays as closed_loop()."""
    with open(path) as f:
        rows = list(csv.DictReader(f))

    def group(prefix, names):
        return np.array([[float(r[f"{prefix}_{a}"]) for a in names] for r in rows])

    out = {"time": np.array([float(r["time"]) for r in rows])}
    for key, prefix in [("pose", "pose"), ("pose_dot", "pose_dot"), ("pose_meas", "pose_meas"),
                        ("pose_dot_meas", "pose_dot_meas"), ("ref", "ref"), ("wrench", "wrench"),
                        ("sigma", "sigma"), ("alpha", "alpha"), ("wrench_ext", "wrench_ext")]:
        out[key] = group(prefix, AXES)
    m = sum(1 for k in rows[0] if k.startswith("tension_") and k[8:].isdigit())
    out["tension"] = np.array([[float(r[f"tension_{i}"]) for i in range(1, m + 1)] for r in rows])
    return out


def max_difference(a, b):
    """Largest absolute difference per signal group."""
    return {k: float(np.max(np.abs(np.asarray(a[k]) - np.asarray(b[k])))) for k in a if k in b}


def scale(a):
    """Largest magnitude per signal group (at least 1), for relative tolerances."""
    return {k: max(1.0, float(np.max(np.abs(np.asarray(v))))) for k, v in a.items()}
