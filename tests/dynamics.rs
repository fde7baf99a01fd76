//! Dynamics against independent computations: conservation of energy and momentum in free
//! motion, the regular form against the forward dynamics, inverse against forward dynamics,
//! Newton-Euler about the centre of mass, and static equilibrium of the paper robot.

use cdpr::dynamics::{
    forward, inverse, kinetic_energy, momentum, pose_ddot, regular_form, terms, Inertial,
};
use cdpr::kinematics::{rotation, twist_from_pose_dot, CableState};
use cdpr::plant::{Noise, Plant};
use cdpr::robot::{Robot, RobotParams};
use cdpr::tension::{TensionSolver, TensionStatus};
use nalgebra::{Matrix3, Vector3, Vector6};

mod common;
use common::{Rng, Worst};

/// Inertia about the CoM, platform frame, with off-diagonal terms; the major principal
/// axis is close to platform z. Eigenvalues ≈ 19.6, 25.3, 40.1 (triangle inequality holds).
const INERTIA: [f64; 6] = [20.0, 25.0, 40.0, 1.0, 0.5, 0.8];
const COM: [f64; 3] = [0.05, -0.03, 0.08];

/// The paper geometry with an asymmetric platform, built through the validating
/// constructor.
fn asymmetric_robot(gravity: f64) -> Robot {
    let mut p: RobotParams = Robot::paper(40.0, 40.0).to_params();
    p.name = "asymmetric".into();
    p.mass = 30.0;
    p.com = COM.to_vec();
    p.inertia = INERTIA.to_vec();
    p.gravity = gravity;
    Robot::from_params(&p, "<test>").expect("valid parameters")
}

fn inertia_matrix() -> Matrix3<f64> {
    let v = INERTIA;
    Matrix3::new(v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2])
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Free motion (no gravity, zero tensions, no external wrench): kinetic energy, linear
/// momentum and angular momentum about the world origin stay constant.
#[test]
fn free_motion_conserves_energy_and_momentum() {
    let robot = asymmetric_robot(0.0);
    assert_eq!(robot.inertia, inertia_matrix());
    let inertial = Inertial::of(&robot);
    // The major principal axis of the platform, in the platform frame.
    let eig = robot.inertia.symmetric_eigen();
    let imax = eig.eigenvalues.imax();
    let mut axis: Vector3<f64> = eig.eigenvectors.column(imax).into();
    if axis.z < 0.0 {
        axis = -axis;
    }
    assert!(
        axis.z > 0.99,
        "major axis {axis:?} should be near platform z"
    );
    let pose0 = Vector6::new(0.3, -0.2, 5.5, 0.05, -0.04, 0.1);
    let r0 = rotation(pose0[3], pose0[4], pose0[5]);
    // ω mostly about the major axis (world frame), plus a small wobble.
    let omega0 = r0 * axis * 1.5 + Vector3::new(0.05, -0.04, 0.02);
    let twist0 = Vector6::new(0.1, -0.05, 0.08, omega0.x, omega0.y, omega0.z);
    let pose_dot0 = cdpr::kinematics::rates_from_twist(&pose0, &twist0).unwrap();
    let mut plant = Plant::new(&robot, 0.0, pose0, pose_dot0, Noise::none()).unwrap();

    let invariants = |plant: &Plant| {
        let pose = plant.pose();
        let rot = rotation(pose[3], pose[4], pose[5]);
        let twist = twist_from_pose_dot(pose, plant.pose_dot());
        let p = Vector3::new(pose[0], pose[1], pose[2]);
        let ke = kinetic_energy(&inertial, &rot, &twist);
        let (lin, ang) = momentum(&inertial, &p, &rot, &twist);
        (ke, lin, ang)
    };
    let (ke0, lin0, ang0) = invariants(&plant);
    assert!(ke0 > 1.0, "the test needs real motion, KE = {ke0}");
    let zeros = vec![0.0; robot.cables()];
    let zero_wrench = |_t: f64| Vector6::zeros();
    let (mut d_ke, mut d_lin, mut d_ang): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut max_pitch: f64 = 0.0;
    for _ in 0..10_000 {
        plant.step(1e-3, 1e-3, &zeros, &zero_wrench).unwrap();
        let (ke, lin, ang) = invariants(&plant);
        d_ke = d_ke.max(rel(ke, ke0));
        d_lin = d_lin.max((lin - lin0).norm() / lin0.norm());
        d_ang = d_ang.max((ang - ang0).norm() / ang0.norm());
        max_pitch = max_pitch.max(plant.pose()[4].abs());
    }
    assert!((plant.time() - 10.0).abs() < 1e-9);
    eprintln!(
        "free motion 10 s @ 1 ms: KE drift {d_ke:e}, |ΔP|/|P| {d_lin:e}, |ΔL|/|L| {d_ang:e}, max |θ| {max_pitch:.3}"
    );
    assert!(
        max_pitch < 0.5,
        "θ should stay far from ±π/2, reached {max_pitch}"
    );
    // The yaw must have wound up: the body really rotated (≈ 15 rad).
    assert!(
        plant.pose()[5].abs() > 10.0,
        "ψ(10 s) = {}",
        plant.pose()[5]
    );
    assert!(d_ke < 1e-9, "kinetic energy drift {d_ke:e} (KE0 = {ke0} J)");
    assert!(
        d_lin < 1e-9,
        "linear momentum drift {d_lin:e} (P0 = {lin0:?})"
    );
    assert!(
        d_ang < 1e-9,
        "angular momentum drift {d_ang:e} (L0 = {ang0:?})"
    );
}

/// Kinetic energy and momentum formulas against a direct sum over the CoM motion.
#[test]
fn energy_and_momentum_formulas() {
    let inertial = Inertial::of(&asymmetric_robot(9.81));
    let mut rng = Rng::new(3);
    for _ in 0..20 {
        let [phi, theta, psi] = rng.array([-1.0, -1.0, -3.0], [1.0, 1.0, 3.0]);
        let rot = rotation(phi, theta, psi);
        let twist = rng.vec6(2.0);
        let p = Vector3::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), 5.0);
        let w = Vector3::new(twist[3], twist[4], twist[5]);
        let c = rot * inertial.com;
        let vc = Vector3::new(twist[0], twist[1], twist[2]) + w.cross(&c);
        let ic = rot * inertial.inertia * rot.transpose();
        let ke = 0.5 * inertial.mass * vc.norm_squared() + 0.5 * w.dot(&(ic * w));
        let got = kinetic_energy(&inertial, &rot, &twist);
        assert!(rel(got, ke) < 1e-12, "KE {got} vs {ke}");
        let (lin, ang) = momentum(&inertial, &p, &rot, &twist);
        let lin_want = inertial.mass * vc;
        let ang_want = (p + c).cross(&lin_want) + ic * w;
        assert!((lin - lin_want).norm() < 1e-12 * lin_want.norm());
        assert!((ang - ang_want).norm() < 1e-12 * ang_want.norm());
    }
}

/// Forward dynamics against Newton-Euler written about the centre of mass:
/// m a_c = F + m g,  I_c ω̇ + ω × I_c ω = τ_O − c × F,  p̈ = a_c − ω̇ × c − ω × (ω × c).
#[test]
fn forward_dynamics_matches_newton_euler_about_com() {
    let inertial = Inertial::of(&asymmetric_robot(9.81));
    let mut rng = Rng::new(4);
    let mut worst = Worst::new("forward vs Newton-Euler about CoM", 1e-12);
    for k in 0..25 {
        let rot = rng.rotation([-1.0, -1.0, -3.0], [1.0, 1.0, 3.0]);
        let w = rng.within([-2.0, -2.0, -2.0], [2.0, 2.0, 2.0]);
        let u = rng.vec6(300.0);
        let f = Vector3::new(u[0], u[1], u[2]);
        let tau_o = Vector3::new(u[3], u[4], u[5]);
        let m = inertial.mass;
        let c = rot * inertial.com;
        let ic = rot * inertial.inertia * rot.transpose();
        let a_c = f / m - Vector3::new(0.0, 0.0, inertial.gravity);
        let wd = ic.try_inverse().unwrap() * (tau_o - c.cross(&f) - w.cross(&(ic * w)));
        let pdd = a_c - wd.cross(&c) - w.cross(&w.cross(&c));
        let want = Vector6::new(pdd.x, pdd.y, pdd.z, wd.x, wd.y, wd.z);
        let got = forward(&inertial, &rot, &w, &u).unwrap();
        worst.check((got - want).norm() / want.norm(), || {
            format!("case {k}: forward {got:?}, Newton-Euler {want:?}")
        });
        // And B is symmetric positive definite.
        let b = terms(&inertial, &rot, &w).mass_matrix;
        assert!(
            (b - b.transpose()).norm() < 1e-12 * b.norm(),
            "B not symmetric"
        );
        assert!(b.cholesky().is_some(), "B not positive definite");
    }
    worst.report();
}

fn random_state(rng: &mut Rng) -> (Vector6<f64>, Vector6<f64>) {
    let pose = rng.within(
        [-1.5, -1.5, 4.0, -0.8, -1.2, -3.0],
        [1.5, 1.5, 7.0, 0.8, 1.2, 3.0],
    );
    (pose, rng.vec6(1.5))
}

/// Checks 40 random states z = (pose, pose_dot) and wrenches u (components in [−500, 500)
/// [N, N m]) drawn from `seed`, on the asymmetric robot: `check` gives the relative error of
/// one case and the case in words; each error must stay below `tol`.
fn over_random_states(
    seed: u64,
    what: &'static str,
    tol: f64,
    check: impl Fn(&Inertial, &Vector6<f64>, &Vector6<f64>, &Vector6<f64>) -> (f64, String),
) {
    let inertial = Inertial::of(&asymmetric_robot(9.81));
    let mut rng = Rng::new(seed);
    let mut worst = Worst::new(what, tol);
    for k in 0..40 {
        let (pose, pose_dot) = random_state(&mut rng);
        let u = rng.vec6(500.0);
        let (e, case) = check(&inertial, &pose, &pose_dot, &u);
        worst.check(e, || format!("state {k}: {case}"));
    }
    worst.report();
}

#[test]
fn regular_form_matches_rates_derivative() {
    over_random_states(
        5,
        "regular form vs pose_ddot",
        1e-9,
        |inertial, pose, pose_dot, u| {
            let (f, h) = regular_form(inertial, pose, pose_dot).unwrap();
            let want = pose_ddot(inertial, pose, pose_dot, u).unwrap();
            let got = f + h * u;
            let case = format!("f + h u = {got:?}, ż2 = {want:?}");
            ((got - want).norm() / want.norm(), case)
        },
    );
}

/// ż2 from pose_ddot against central differences of z2 = [ṗ; E⁻¹ ω] along the
/// forward dynamics in twist coordinates: ν̈ = d/dt (E⁻¹(ν) ω).
#[test]
fn rates_derivative_matches_twist_dynamics() {
    let h = 1e-6;
    over_random_states(6, "ż2 vs d/dt z2", 1e-6, |inertial, pose, pose_dot, u| {
        let zd2 = pose_ddot(inertial, pose, pose_dot, u).unwrap();
        // Move along the exact flow for ±h to first order in the state and compare
        // ν̇(t ± h) computed from ω(t ± h) = ω + ω̇ (±h).
        let twist = twist_from_pose_dot(pose, pose_dot);
        let rot = rotation(pose[3], pose[4], pose[5]);
        let w = Vector3::new(twist[3], twist[4], twist[5]);
        let xdd = forward(inertial, &rot, &w, u).unwrap();
        let nu_dot_at = |s: f64| {
            let p2 = pose + pose_dot * s;
            let t2 = twist + xdd * s;
            cdpr::kinematics::rates_from_twist(&p2, &t2).unwrap()
        };
        let fd = (nu_dot_at(h) - nu_dot_at(-h)) / (2.0 * h);
        let case = format!("ż2 {zd2:?}, d/dt z2 {fd:?}");
        ((fd - zd2).norm() / zd2.norm(), case)
    });
}

#[test]
fn inverse_dynamics_inverts_forward() {
    over_random_states(
        7,
        "inverse(forward(u)) vs u",
        1e-9,
        |inertial, pose, pose_dot, u| {
            let acc = pose_ddot(inertial, pose, pose_dot, u).unwrap();
            let back = inverse(inertial, pose, pose_dot, &acc);
            let case = format!("inverse(forward(u)) = {back:?}, u = {u:?}");
            ((back - u).norm() / u.norm(), case)
        },
    );
}

/// The paper robot hangs still at the home pose with the solver's tensions for u = −g.
#[test]
fn static_equilibrium_at_home_pose() {
    let robot = Robot::paper(40.0, 40.0);
    let inertial = Inertial::of(&robot);
    let home = Vector6::new(0.0, 0.0, 5.5, 0.0, 0.0, 0.0);
    let g = terms(&inertial, &Matrix3::identity(), &Vector3::zeros()).gravity;
    assert_eq!(g, Vector6::new(0.0, 0.0, -40.0 * 9.81, 0.0, 0.0, 0.0));
    let mut cs = CableState::new(&robot);
    cs.update(&robot, &home).unwrap();
    let mut solver = TensionSolver::new(&robot);
    let mut t = vec![0.0; robot.cables()];
    let out = solver.solve(&cs.structure, &(-g), &mut t);
    assert_eq!(out.status, TensionStatus::Exact, "{out:?}");
    assert!(
        t.iter().all(|&x| (10.0..=10_000.0).contains(&x)),
        "tensions {t:?}"
    );
    let mut plant = Plant::new(&robot, 0.0, home, Vector6::zeros(), Noise::none()).unwrap();
    let acc = plant
        .derivative(0.0, &home, &Vector6::zeros(), &t, &Vector6::zeros())
        .unwrap();
    eprintln!("static equilibrium: |ẍ| = {:e}, tensions {t:?}", acc.norm());
    assert!(acc.norm() < 1e-9, "|ẍ| = {:e} at home: {acc:?}", acc.norm());
    // Without the cables it falls with g.
    let zeros = vec![0.0; robot.cables()];
    let fall = plant
        .derivative(0.0, &home, &Vector6::zeros(), &zeros, &Vector6::zeros())
        .unwrap();
    assert!((fall - Vector6::new(0.0, 0.0, -9.81, 0.0, 0.0, 0.0)).norm() < 1e-12);
}
