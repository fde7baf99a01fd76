"""The FMUs packed for a robot with drives (`cdpr pack --scenario scenarios/paper-drives.toml`,
scripts/pack writes them to <fmu_dir>/paper-drives/): the plant's declaration (motor torques
in, winch states out, m event indicators), its open-loop response to a torque profile that
makes a cable go slack and taut again against a second implementation written here in
numpy from docs/model.md §2 and §6 (its own RK4 and slack/taut location, not calling the
Rust code), Co-Simulation to 1e-6 and Model Exchange's derivatives and event indicators,
and the controller's `actuation`. The closed loop of the three FMUs against `cdpr simulate`
is tests/fmpy/test_robots.py's (paper-drives is one of its ROBOTS)."""

import tomllib

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from cdpr_loop import Unit
from conftest import REPO

ROBOT = "paper-drives"
M = 8
TE = 1e-3  # communication step [s]
H = 1e-5  # the plant's max_step and the numpy RK4 step [s]
DURATION = 0.12  # s
LOW = 60.0  # N: the start tension of the cable paid out (the least prestress that leaves it that)
# the profile: the paid-out cable's drum speed is servoed (at the samples) to pay out, then wind in
PAY_OUT = (0.005, 0.030, -4.0)  # s, s, rad/s: 0.2 m/s out; the cable goes slack
WIND_IN = (0.030, DURATION, 1.0)  # s, s, rad/s: 0.05 m/s in; it goes taut again
SPEED_GAIN = 200.0  # 1/s, of the speed servo


def drive_data():
    text = (REPO / "robots" / "paper-drives.toml").read_text()
    return tomllib.loads(text)["drive"]


def starts(md):
    return {v.name: v.start for v in md.modelVariables if v.start is not None}


class Numpy:
    """docs/model.md §2 (rigid platform in regular-form coordinates) and §6 (winch, elastic
    unilateral cable, the drive's PD tension loop), from the plant FMU's start values and the
    robot file's [drive]. State y = [z1 (6), z2 (6), θ (m), θ̇ (m)]."""

    def __init__(self, md, start=None):
        s = starts(md) | (start or {})
        f = lambda n: float(s[n])
        self.a = np.array([[f(f"world_anchor[{i},{k}]") for k in (1, 2, 3)] for i in range(1, M + 1)])
        self.b = np.array([[f(f"platform_anchor[{i},{k}]") for k in (1, 2, 3)] for i in range(1, M + 1)])
        self.mass, self.g0 = f("mass"), f("gravity")
        self.com = np.array([f(f"com[{k}]") for k in (1, 2, 3)])
        ixx, iyy, izz, ixy, ixz, iyz = (f(f"inertia[{k}]") for k in range(1, 7))
        self.inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        d = drive_data()
        self.d = d
        self.J = d["gear_ratio"] ** 2 * d["motor_inertia"] + d["drum_inertia"]
        self.y0 = np.zeros(12 + 2 * M)
        self.y0[:6] = [f(f"pose_start[{j}]") for j in range(1, 7)]
        self.y0[6:12] = [f(f"pose_dot_start[{j}]") for j in range(1, 7)]
        t0 = np.array([f(f"cable_tension_start[{i}]") for i in range(1, M + 1)])
        l, ld = self.lengths(self.y0)
        self.home = d["ea"] * l / (d["ea"] + t0)
        self.y0[12 + M:] = -ld / d["drum_radius"]

    @staticmethod
    def rot(phi, th, psi):
        cf, sf, ct, st, cp, sp = np.cos(phi), np.sin(phi), np.cos(th), np.sin(th), np.cos(psi), np.sin(psi)
        return np.array([[cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
                         [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
                         [-st, ct * sf, ct * cf]])

    @staticmethod
    def e_of(th, psi):
        return np.array([[np.cos(th) * np.cos(psi), -np.sin(psi), 0.0],
                         [np.cos(th) * np.sin(psi), np.cos(psi), 0.0],
                         [-np.sin(th), 0.0, 1.0]])

    def kinematics(self, y):
        z1, z2 = y[:6], y[6:12]
        R = self.rot(*z1[3:])
        omega = self.e_of(z1[4], z1[5]) @ z2[3:]
        rb = self.b @ R.T
        lv = self.a - z1[:3] - rb
        rho = np.linalg.norm(lv, axis=1)
        n = lv / rho[:, None]
        ld = -np.einsum("ij,ij->i", n, z2[:3] + np.cross(omega, rb))
        return R, omega, rb, n, rho, ld

    def lengths(self, y):
        _, _, _, _, rho, ld = self.kinematics(y)
        return rho, ld

    def cables(self, y):
        """Stretch s, tension T and the tension's elastic rate k ṡ (0 slack) per cable."""
        d = self.d
        r = d["drum_radius"]
        _, _, _, _, l, ld = self.kinematics(y)
        l0 = self.home - r * y[12:12 + M]
        s = l - l0
        sdot = ld + r * y[12 + M:]
        k, c = d["ea"] / l0, d["damping"] / l0
        taut = s > 0
        T = np.where(taut, np.maximum(0.0, k * s + c * sdot), 0.0)
        rate = np.where(taut, k * sdot, 0.0)
        return s, T, rate

    def rhs(self, y, torque, set_point):
        d = self.d
        z1, z2 = y[:6], y[6:12]
        R, omega, rb, n, _, _ = self.kinematics(y)
        _, T, rate = self.cables(y)
        # the cable wrench u = −Jᵀ t: Σ t_i [n_i; (R b_i) × n_i]
        u = np.concatenate([T @ n, T @ np.cross(rb, n)])
        m, c = self.mass, R @ self.com
        cx = np.array([[0, -c[2], c[1]], [c[2], 0, -c[0]], [-c[1], c[0], 0]])
        H = R @ self.inertia @ R.T + m * cx @ cx.T
        B = np.block([[m * np.eye(3), m * cx.T], [m * cx, H]])
        wx = np.array([[0, -omega[2], omega[1]], [omega[2], 0, -omega[0]], [-omega[1], omega[0], 0]])
        cxd = np.concatenate([m * wx @ wx @ c, wx @ H @ omega])
        g = np.array([0, 0, -m * self.g0, -m * c[1] * self.g0, m * c[0] * self.g0, 0])
        acc = np.linalg.solve(B, u + g - cxd)  # [p̈; ω̇]
        th, psi = z1[4], z1[5]
        td, pd = z2[4], z2[5]
        edot = np.array([[-np.sin(th) * np.cos(psi) * td - np.cos(th) * np.sin(psi) * pd, -np.cos(psi) * pd, 0],
                         [-np.sin(th) * np.sin(psi) * td + np.cos(th) * np.cos(psi) * pd, -np.sin(psi) * pd, 0],
                         [-np.cos(th) * td, 0, 0]])
        nu_dd = np.linalg.solve(self.e_of(th, psi), acc[3:] - edot @ z2[3:])
        w = y[12 + M:]
        inner = d["drum_radius"] / d["gear_ratio"] * (
            d["tension_kp"] * (set_point - T) - d["tension_kd"] * rate)
        tau = np.clip(torque + inner, -d["torque_max"], d["torque_max"])
        friction = d["viscous"] * w + d["coulomb"] * np.tanh(w / d["coulomb_speed"])
        theta_dd = (d["gear_ratio"] * tau - d["drum_radius"] * T - friction) / self.J
        return np.concatenate([z2, acc[:3], nu_dd, w, theta_dd])

    def rk4(self, y, dt, torque, sp):
        k1 = self.rhs(y, torque, sp)
        k2 = self.rhs(y + 0.5 * dt * k1, torque, sp)
        k3 = self.rhs(y + 0.5 * dt * k2, torque, sp)
        k4 = self.rhs(y + dt * k3, torque, sp)
        return y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    def advance(self, y, h, torque, sp):
        """RK4 steps of H over h; a step across which a cable goes slack or taut is cut at
        the crossing and finished from there (docs/model.md §6: the earliest change of the
        slack/taut pattern of a single RK4 step from the step's start, by bisection to 1e-12
        of the rest of the step). The tolerance matters: the last RK4 stage of the piece
        that ends at a crossing lies on the crossing, and the right-hand side jumps there
        (by c ṡ when a cable snaps taut, by the tension loop's K_d k ṡ when it goes slack),
        so a piece ending 1e-13 s later can change the result by the jump times the piece
        over 6 (docs/fmu.md, "The plant with drives")."""
        crossings = []
        for _ in range(int(round(h / H))):
            rest = H
            while True:
                before = self.cables(y)[0] > 0
                y1 = self.rk4(y, rest, torque, sp)
                if np.array_equal(self.cables(y1)[0] > 0, before):
                    y = y1
                    break
                lo, hi = 0.0, rest
                while hi - lo > 1e-12 * rest:
                    mid = 0.5 * (lo + hi)
                    if np.array_equal(self.cables(self.rk4(y, mid, torque, sp))[0] > 0, before):
                        lo = mid
                    else:
                        hi = mid
                crossings.append(hi)
                if hi >= rest:
                    y = y1
                    break
                y = self.rk4(y, hi, torque, sp)
                rest -= hi
        return y, crossings


def low_start(md):
    """Start values for the open loop: at rest at the scenario's start pose, the least prestress with one cable at LOW
    newtons, the others shifted along the null space of the wrench matrix (numpy's, at the
    start pose) so that the cables' wrench is the default's; the motor torques r T / i that
    hold these tensions."""
    s = starts(md)
    ref = Numpy(md)
    t0 = np.array([float(s[f"cable_tension_start[{i}]"]) for i in range(1, M + 1)])
    _, _, rb, n, _, _ = ref.kinematics(ref.y0)
    w = np.vstack([n.T, np.cross(rb, n).T])
    null = np.linalg.svd(w)[2][6:].T  # 8 x 2
    # less prestress: along the null-space direction that lowers the tensions most, until
    # the least tensioned cable carries LOW; that cable is the one paid out
    best = None
    for phi in np.linspace(0.0, 2 * np.pi, 721):
        v = null @ [np.cos(phi), np.sin(phi)]
        if np.all(v >= 0):
            continue
        gamma = min((t0[i] - LOW) / -v[i] for i in range(M) if v[i] < 0)
        t = t0 + gamma * v
        if best is None or t.sum() < best.sum():
            best = t
    t = best
    slack = int(np.argmin(t))
    assert abs(t[slack] - LOW) < 1e-6 and np.sort(t)[1] > LOW + 1.0, t
    d = drive_data()
    start = {f"pose_dot_start[{j}]": 0.0 for j in range(1, 7)}
    start |= {f"cable_tension_start[{i + 1}]": float(x) for i, x in enumerate(t)}
    hold = d["drum_radius"] * t / d["gear_ratio"]
    return start, hold, t, slack


def servo(t, theta_dot, tension, hold, t_start, slack):
    """The motor torques [N m] and tension set points [N] held over [t, t + TE): every drive
    holds its start tension, but cable `slack`'s drum speed is servoed to PAY_OUT's speed, then
    WIND_IN's (feedforward of r T and the friction, the set point its tension)."""
    d = drive_data()
    torque, sp = np.array(hold, float), np.array(t_start, float)
    for lo, hi, target in (PAY_OUT, WIND_IN):
        if lo - 1e-9 <= t < hi - 1e-9:
            w, J = theta_dot[slack], d["gear_ratio"] ** 2 * d["motor_inertia"] + d["drum_inertia"]
            drum = J * SPEED_GAIN * (target - w) + d["viscous"] * w \
                + d["coulomb"] * np.tanh(w / d["coulomb_speed"]) + d["drum_radius"] * tension[slack]
            torque[slack], sp[slack] = drum / d["gear_ratio"], tension[slack]
    return torque, sp


def open_loop_cs(fmu):
    """The plant FMU in Co-Simulation under the servoed profile (computed at each
    communication point from the FMU's outputs, and recorded), max_step = H, no noise: the
    state [pose, pose_dot, winch_angle, winch_speed] and cable_tension at every
    communication point, the inputs of every step, and the start values set."""
    u = Unit(fmu, "drives_open_loop")
    start, hold, t_start, slack = low_start(u.md)
    zero = {f"noise_std_pose[{j}]": 0.0 for j in range(1, 7)} | \
        {f"noise_std_pose_dot[{j}]": 0.0 for j in range(1, 7)}
    u.init(zero | start | {"max_step": H} | {f"motor_torque[{i + 1}]": x for i, x in enumerate(hold)})
    states, tensions, inputs = [], [], []
    n = int(round(DURATION / TE))
    for k in range(n + 1):
        t = k * TE
        states.append(np.concatenate([u.get("pose", 6), u.get("pose_dot", 6),
                                      u.get("winch_angle"), u.get("winch_speed")]))
        tensions.append(u.get("cable_tension"))
        if k == n:
            break
        torque, sp = servo(t, states[-1][12 + M:], tensions[-1], hold, t_start, slack)
        inputs.append((torque, sp))
        u.set("motor_torque", torque)
        u.set("tension", sp)
        u.step(t, TE)
    u.free()
    return np.array(states), np.array(tensions), inputs, start, slack


@pytest.fixture(scope="module")
def plant(robot_dir):
    return robot_dir(ROBOT) / "CdprPlant.fmu"


@pytest.fixture(scope="module")
def runs(plant):
    """The CS run and the numpy run of the same profile."""
    states, tensions, inputs, start, slack = open_loop_cs(plant)
    ref = Numpy(read_model_description(str(plant)), start)
    y, ys, ts, crossings = ref.y0.copy(), [], [], []
    for k in range(len(inputs) + 1):
        ys.append(y.copy())
        ts.append(ref.cables(y)[1])
        if k == len(inputs):
            break
        y, c = ref.advance(y, TE, *inputs[k])
        crossings += [(k, x) for x in c]
    return {"fmu": (states, tensions), "numpy": (np.array(ys), np.array(ts)),
            "crossings": crossings, "ref": ref, "inputs": inputs, "start": start,
            "slack": slack}


def test_the_drive_plant_declares_its_drives(plant):
    assert validate_fmu(str(plant)) == []
    md = read_model_description(str(plant))
    names = {v.name: v for v in md.modelVariables}
    assert md.numberOfEventIndicators == M
    assert len(md.derivatives) == 12 + 2 * M
    for i in (1, M):
        assert names[f"motor_torque[{i}]"].causality == "input"
        assert names[f"motor_torque[{i}]"].unit == "N.m"
        for out, unit in [("winch_angle", "rad"), ("winch_speed", "rad/s"), ("cable_tension", "N")]:
            assert names[f"{out}[{i}]"].causality == "output" and names[f"{out}[{i}]"].unit == unit
        assert names[f"cable_tension_start[{i}]"].causality == "parameter"
        assert "set point" in names[f"tension[{i}]"].description
    assert f"motor_torque[{M + 1}]" not in names


def test_the_open_loop_response_matches_numpy_to_1e_6(runs):
    """A torque profile pays a cable out until it is slack (its tension exactly 0), then
    winds it in at 0.05 m/s until it is taut again; the plant FMU (Co-Simulation, crossings located
    inside the step) and the numpy implementation agree to 1e-6 of each signal's size on
    the pose, the rates, the winch angles and speeds and the measured tensions."""
    (fs, ft), (ns, nt) = runs["fmu"], runs["numpy"]
    slack = ft[:, runs["slack"]] == 0.0
    assert slack.any() and not slack[0] and not slack[-1], "the cable never went slack and taut again"
    assert np.all(ft >= 0.0)
    first, last = np.argmax(slack), len(slack) - 1 - np.argmax(slack[::-1])
    print(f"cable {runs['slack'] + 1} slack from sample {first} to {last} (ms); numpy located "
          f"{len(runs['crossings'])} crossings: {runs['crossings']}")
    assert len(runs["crossings"]) >= 2
    groups = {"pose": (0, 6), "pose_dot": (6, 12), "winch_angle": (12, 12 + M),
              "winch_speed": (12 + M, 12 + 2 * M)}
    worst = {}
    for name, (a, b) in groups.items():
        size = max(1.0, float(np.abs(ns[:, a:b]).max()))
        worst[name] = (float(np.abs(fs[:, a:b] - ns[:, a:b]).max()), size)
    size = max(1.0, float(np.abs(nt).max()))
    worst["cable_tension"] = (float(np.abs(ft - nt).max()), size)
    print("FMU (CS) vs numpy, max |difference| (size):", worst)
    for name, (diff, size) in worst.items():
        assert diff <= 1e-6 * size, f"{name}: {diff} (size {size})"


def test_model_exchange_derivatives_and_event_indicators(plant, runs):
    """The ME FMU at the states of the CS run: its derivatives are numpy's right-hand side
    (1e-8 relative: |d| / (1 + |x|)) and its event indicators k (l − l0) are positive exactly where the
    cable is taut, changing sign of the paid-out cable between the samples where CS found it go slack
    and taut again."""
    from ctypes import c_double

    from fmpy.fmi2 import fmi2True

    states, tensions = runs["fmu"]
    ref = runs["ref"]
    u = Unit(plant, "drives_me", model_exchange=True)
    u.init(runs["start"])
    u.fmu.enterContinuousTimeMode()
    taut = []
    worst = 0.0
    n = len(states) - 1
    for k in range(0, n + 1, 2):
        t = k * TE
        torque, sp = runs["inputs"][min(k, n - 1)]
        nx = len(states[k])
        u.fmu.setTime(t)
        u.fmu.setContinuousStates((c_double * nx)(*states[k]), nx)
        u.set("motor_torque", torque)
        u.set("tension", sp)
        dx, zs = (c_double * nx)(), (c_double * M)()
        u.fmu.getDerivatives(dx, nx)
        expect = ref.rhs(states[k], torque, sp)
        worst = max(worst, float(np.max(np.abs(np.array(dx) - expect) / (1.0 + np.abs(expect)))))
        u.fmu.getEventIndicators(zs, M)
        z, s = np.array(zs), ref.cables(states[k])[0]
        assert np.array_equal(z > 0, s > 0), (k, z, s)
        taut.append(z[runs["slack"]] > 0)
    u.fmu.completedIntegratorStep(noSetFMUStatePriorToCurrentPoint=fmi2True)
    u.free()
    print("ME derivatives vs numpy, max relative difference:", worst)
    assert worst < 1e-8
    changes = int(np.sum(np.diff(np.array(taut, int)) != 0))
    print("the paid-out cable's event indicator changes sign", changes, "times (sampled every 2 ms)")
    assert changes >= 2 and changes % 2 == 0 and taut[0] and taut[-1], taut
    # where CS measures a tension on that cable, its indicator says taut
    cs_taut = tensions[::2, runs["slack"]] > 0
    assert np.array_equal(np.array(taut)[cs_taut], np.ones(int(cs_taut.sum()), bool))


def test_the_controller_commands_motor_torques(robot_dir, fmu_path):
    """actuation defaults to 2 in the FMU packed for a robot with drives (1 in the paper's),
    and motor_torque is the tension command through the nominal drive: measured at rest with
    the drums still and a reference at rest, τ = r t / i.
    With actuation = 1 it is 0. The paper's controller (no [drive]) refuses actuation = 2 at
    initialization, saying why."""
    d = drive_data()
    ctrl = robot_dir(ROBOT) / "CdprController.fmu"
    md = read_model_description(str(ctrl))
    start = {v.name: v.start for v in md.modelVariables}
    assert start["actuation"] == "2"
    paper = {v.name: v.start for v in read_model_description(str(fmu_path("CdprController"))).modelVariables}
    assert paper["actuation"] == "1"
    c = Unit(ctrl, "drives_controller")
    c.init()
    c.set("winch_speed", [0.0] * M)
    c.set("pose_dot_meas", [0.0] * 6)  # no stretch rate: the torque damping adds nothing
    c.set("pose_dot_ref", [0.0] * 6)
    c.set("pose_ddot_ref", [0.0] * 6)
    tension = np.array(c.get("tension"))
    torque = np.array(c.get("motor_torque"))
    c.free()
    expect = np.clip(d["drum_radius"] * tension / d["gear_ratio"], -d["torque_max"], d["torque_max"])
    print("motor torques at rest:", torque)
    np.testing.assert_allclose(torque, expect, rtol=1e-12, atol=1e-12)
    c = Unit(ctrl, "drives_controller_tensions")
    c.init({"actuation": 1})
    assert c.get("motor_torque") == [0.0] * M
    c.free()
    c = Unit(fmu_path("CdprController"), "paper_controller_torques", logging_on=True)
    with pytest.raises(FMICallException):
        c.init({"actuation": 2})
    assert any("has no [drive]" in m for m in c.messages), c.messages
    c.fmu.freeInstance()


def test_model_exchange_under_cvode_locates_the_slackening(plant):
    """fmpy's own integrator (CVode, Model Exchange) with constant inputs that pay the cable
    of LOW newtons out (its set point 0, −0.5 N m): fmpy finds one state event from the
    event indicators, between the last CS sample where the cable is stretched and the first
    where it is not (its tension 0 from there), and the run agrees with Co-Simulation (max_step 1e-5 s) to 1e-4 of
    each output's size."""
    from fmpy import simulate_fmu

    md = read_model_description(str(plant))
    start, hold, t, slack = low_start(md)
    start |= {f"tension[{i + 1}]": float(x) for i, x in enumerate(t)}
    start |= {f"motor_torque[{i + 1}]": float(x) for i, x in enumerate(hold)}
    start[f"tension[{slack + 1}]"] = 0.0
    start[f"motor_torque[{slack + 1}]"] = -0.5
    start |= {f"noise_std_pose[{j}]": 0.0 for j in range(1, 7)} | \
        {f"noise_std_pose_dot[{j}]": 0.0 for j in range(1, 7)}
    out = [f"pose[{j}]" for j in range(1, 7)] + [f"pose_dot[{j}]" for j in range(1, 7)] + \
        [f"{g}[{i}]" for g in ("cable_tension", "winch_angle", "winch_speed") for i in range(1, M + 1)]
    me = simulate_fmu(str(plant), fmi_type="ModelExchange", start_values=start, stop_time=0.1,
                      output_interval=TE, output=out, solver="CVode", relative_tolerance=1e-10)
    cs = simulate_fmu(str(plant), fmi_type="CoSimulation", start_values=start | {"max_step": H},
                      stop_time=0.1, output_interval=TE, output=out)
    events = me["time"][1:][np.diff(me["time"]) == 0]
    # the stretch of the CS states by numpy (the tension reaches 0 before the stretch does:
    # paid out fast, the damping's c ṡ < 0 clips it)
    ref = Numpy(md, start)
    group = lambda g, n: np.array([cs[f"{g}[{j}]"] for j in range(1, n + 1)]).T
    y = np.hstack([group("pose", 6), group("pose_dot", 6), group("winch_angle", M), group("winch_speed", M)])
    stretched = np.array([ref.cables(row)[0][slack] > 0 for row in y])
    last = int(np.nonzero(stretched)[0].max())
    print("ME state events at", events, "s; CS stretched up to sample", last)
    assert len(events) == 1 and not stretched[last + 1:].any()
    assert cs["time"][last] < events[0] < cs["time"][last + 1]
    assert np.all(cs[f"cable_tension[{slack + 1}]"][last + 1:] == 0.0)
    rows = [np.nonzero(np.abs(me["time"] - x) < 1e-12)[0][-1] for x in cs["time"]]
    worst = {}
    for name in out:
        size = max(1.0, float(np.abs(cs[name]).max()))
        worst[name] = float(np.abs(me[rows][name] - cs[name]).max()) / size
    print("ME (CVode) vs CS, largest max |difference| / size:", max(worst.values()))
    assert max(worst.values()) < 1e-4, worst


# The largest communication step (sample_period 1 ms) at which the loop over the drives
# still tracks (RMS |e_pos| < 1 mm over the 10 s paper-drives scenario): fmu/common's
# LONGEST_DRIVE_EXACT_STEP and LONGEST_DRIVE_TRACKING_STEP, stated in docs/fmu.md; the
# controller warns above the Jacobi one, and the FMUs' DefaultExperiment step is it.
DRIVE_EXACT_LIMIT = 1e-3
DRIVE_JACOBI_LIMIT = 0.5e-3
LOOP_DURATION = 10.0


def _fmus(robot_dir):
    d = robot_dir(ROBOT)
    return {c: str(d / f"Cdpr{c.capitalize()}.fmu") for c in ["plant", "controller", "reference"]}


def test_largest_tracking_step_over_the_drives(robot_dir):
    """The exact order (fmpy FMU2Slave, docs/fmu.md) tracks at 1 ms and not at 2 ms; a Jacobi
    master (masters.jacobi_loop, the schedule libcosim and Ecos run, equal to them below)
    tracks at 0.5 ms and not at 1 ms: its one step of delay on the controller → plant path
    is more than the drum-cable dynamics take at 1 ms."""
    from cdpr_loop import closed_loop
    from masters import jacobi_loop, metrics

    fmus = _fmus(robot_dir)
    rms = {}
    for h in [DRIVE_EXACT_LIMIT, 2 * DRIVE_EXACT_LIMIT]:
        run = closed_loop(fmus["plant"], fmus["controller"], fmus["reference"],
                          duration=LOOP_DURATION, te=h, sample_period=TE)
        e = np.linalg.norm(run["pose"][:, :3] - run["ref"][:, :3], axis=1)
        rms["exact", h] = float(np.sqrt(np.mean(e ** 2)))
    for h in [DRIVE_JACOBI_LIMIT, 2 * DRIVE_JACOBI_LIMIT]:
        rms["Jacobi", h] = metrics(jacobi_loop(fmus, LOOP_DURATION, h))["rms_e_pos"]
    for (what, h), r in rms.items():
        print(f"{what} master, step {h * 1e3:g} ms: RMS |e_pos| {r * 1e3:.3f} mm")
    assert rms["exact", DRIVE_EXACT_LIMIT] < 1e-3 <= rms["exact", 2 * DRIVE_EXACT_LIMIT], rms
    assert rms["Jacobi", DRIVE_JACOBI_LIMIT] < 1e-3 <= rms["Jacobi", 2 * DRIVE_JACOBI_LIMIT], \
        "the step limits changed: update docs/fmu.md, fmu/common's constants and these"


def test_libcosim_and_ecos_run_the_drive_ssp_at_its_default_step(robot_dir, tmp_path):
    """The SSP packed for paper-drives in libcosim (its own step, from the SSP's
    DefaultExperiment) and Ecos (at the FMUs' DefaultExperiment step): 0.5 ms, the longest
    at which a Jacobi master tracks over the drives; both equal the fmpy Jacobi loop to 1e-9
    and track."""
    from masters import assert_close_runs, jacobi_loop, metrics, run_in_child

    fmus = _fmus(robot_dir)
    steps = {float(read_model_description(f).defaultExperiment.stepSize) for f in fmus.values()}
    assert steps == {DRIVE_JACOBI_LIMIT}, steps
    ssp = robot_dir(ROBOT) / "CdprClosedLoop.ssp"
    for master, kwargs, inputs_first in [("libcosim_loop", {}, False),
                                         ("ecos_loop", {"step": DRIVE_JACOBI_LIMIT}, True)]:
        run, log = run_in_child(master, tmp_path, ssp=str(ssp), duration=LOOP_DURATION, **kwargs)
        assert run is not None and bool(run["ok"]), log
        np.testing.assert_allclose(np.diff(run["time"]), DRIVE_JACOBI_LIMIT, rtol=1e-6)
        ref = jacobi_loop(fmus, LOOP_DURATION, DRIVE_JACOBI_LIMIT, inputs_first=inputs_first)
        m = metrics(run)
        print(f"{master}: RMS |e_pos| {m['rms_e_pos'] * 1e3:.3f} mm, max {m['max_e_pos'] * 1e3:.3f} mm")
        assert m["rms_e_pos"] < 1e-3, m
        assert_close_runs(run, ref, master)


def test_the_controller_over_drives_warns_above_the_jacobi_limit(robot_dir):
    """With actuation = 2 the long-step warning comes above 0.5 ms (not 2 ms), once."""
    from masters import the_one_long_step_warning

    warned = the_one_long_step_warning(_fmus(robot_dir)["controller"], "drives_long_step",
                                       [DRIVE_JACOBI_LIMIT] * 2 + [2 * DRIVE_JACOBI_LIMIT] * 2)
    assert (f"communication step {2 * DRIVE_JACOBI_LIMIT} s is longer than {DRIVE_JACOBI_LIMIT} s, "
            f"the longest at which the loop over the drives tracks") in warned
    assert f"({DRIVE_EXACT_LIMIT} s in the exact order" in warned
