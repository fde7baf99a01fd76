//! Tension distribution against independent computations: the closed form's optimality
//! (KKT), the QP's answer against an exhaustive active-set enumeration and random feasible
//! points, infeasible and NaN wrenches.
// Test code: a failing unwrap is a failing test (the workspace denies it elsewhere).
#![allow(clippy::unwrap_used)]

use cdpr::kinematics::CableState;
use cdpr::robot::Robot;
use cdpr::tension::{residual, TensionSolver, TensionStatus};
use nalgebra::{DMatrix, DVector, Matrix6xX, Vector6};

const T_MIN: f64 = 10.0;
const T_MAX: f64 = 10_000.0;
const T_MID: f64 = 0.5 * (T_MIN + T_MAX);

mod common;
use common::Rng;

fn structure_at(robot: &Robot, pose: &Vector6<f64>) -> Matrix6xX<f64> {
    let mut cs = CableState::new(robot);
    cs.update(robot, pose).unwrap();
    cs.structure.clone()
}

fn dyn_w(w: &Matrix6xX<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(6, w.ncols(), |i, j| w[(i, j)])
}

fn wt(w: &Matrix6xX<f64>, t: &[f64]) -> Vector6<f64> {
    let v = dyn_w(w) * DVector::from_column_slice(t);
    Vector6::from_fn(|i, _| v[i])
}

fn objective(t: &[f64]) -> f64 {
    0.5 * t.iter().map(|x| (x - T_MID).powi(2)).sum::<f64>()
}

/// The wrench error relative to the wrench (force and torque mixed, as the solver does).
fn rel_wrench_error(w: &Matrix6xX<f64>, t: &[f64], u: &Vector6<f64>) -> f64 {
    (wt(w, t) - u).norm() / u.norm().max(1.0)
}

/// The largest |a_i − b_i| [N].
fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

/// Whether every tension is in [T_MIN, T_MAX].
fn in_bounds(t: &[f64]) -> bool {
    t.iter().all(|&x| (T_MIN..=T_MAX).contains(&x))
}

/// Asserts that the tensions `t` of case `k` are in bounds and give `u` to within `tol`
/// relative; returns |W t − u|/|u|.
fn assert_gives(w: &Matrix6xX<f64>, t: &[f64], u: &Vector6<f64>, tol: f64, k: usize) -> f64 {
    assert!(in_bounds(t), "case {k}: out of bounds {t:?}");
    let e = rel_wrench_error(w, t, u);
    assert!(e < tol, "case {k}: |W t − u|/|u| = {e:e}");
    e
}

/// Minimiser of ½|t_F − t_m|² s.t. W_F t_F = r (W_F full row rank), in closed form.
fn equality_qp(wf: &DMatrix<f64>, r: &DVector<f64>) -> Option<DVector<f64>> {
    let tm = DVector::from_element(wf.ncols(), T_MID);
    let gram = wf * wf.transpose();
    let chol = gram.cholesky()?;
    let y = chol.solve(&(r - wf * &tm));
    Some(tm + wf.transpose() * y)
}

/// The exact QP optimum by enumerating active sets with at most two bounds active
/// (independent of the solver under test). For a generic wrench the optimum has at most
/// m − 6 = 2 active bounds, since W_F must keep rank 6.
fn enumerate_qp(w: &Matrix6xX<f64>, u: &Vector6<f64>) -> Option<Vec<f64>> {
    let m = w.ncols();
    let wd = dyn_w(w);
    let ud = DVector::from_iterator(6, u.iter().copied());
    // Each cable: 0 = free, 1 = at t_min, 2 = at t_max; at most two fixed.
    let mut best: Option<(f64, Vec<f64>)> = None;
    let mut sets: Vec<Vec<(usize, f64)>> = vec![vec![]];
    for i in 0..m {
        for b in [T_MIN, T_MAX] {
            sets.push(vec![(i, b)]);
            for j in (i + 1)..m {
                for c in [T_MIN, T_MAX] {
                    sets.push(vec![(i, b), (j, c)]);
                }
            }
        }
    }
    for fixed in sets {
        if fixed.len() + 6 > m {
            continue; // W_F would lose rank 6
        }
        let free: Vec<usize> = (0..m)
            .filter(|i| !fixed.iter().any(|f| f.0 == *i))
            .collect();
        let wf = wd.select_columns(&free);
        let mut r = ud.clone();
        for &(i, v) in &fixed {
            r -= wd.column(i) * v;
        }
        let Some(tf) = equality_qp(&wf, &r) else {
            continue;
        };
        let mut t = vec![0.0; m];
        for &(i, v) in &fixed {
            t[i] = v;
        }
        for (k, &i) in free.iter().enumerate() {
            t[i] = tf[k];
        }
        let tol = 1e-9 * T_MAX;
        let exact = rel_wrench_error(w, &t, u) < 1e-9;
        if exact && t.iter().all(|&x| x >= T_MIN - tol && x <= T_MAX + tol) {
            let obj = objective(&t);
            if best.as_ref().is_none_or(|b| obj < b.0) {
                best = Some((obj, t));
            }
        }
    }
    best.map(|b| b.1)
}

/// A basis of the null space of W (m × (m − 6)), from the SVD.
fn null_space(w: &Matrix6xX<f64>) -> DMatrix<f64> {
    let m = w.ncols();
    let wd = dyn_w(w);
    // Null space of W = eigenvectors of WᵀW with zero eigenvalue.
    let eig = (wd.transpose() * &wd).symmetric_eigen();
    let mut idx: Vec<usize> = (0..m).collect();
    idx.sort_by(|&a, &b| eig.eigenvalues[a].partial_cmp(&eig.eigenvalues[b]).unwrap());
    let cols: Vec<DVector<f64>> = idx[..m - 6]
        .iter()
        .map(|&i| eig.eigenvectors.column(i).into_owned())
        .collect();
    DMatrix::from_columns(&cols)
}

/// KKT of min ½|t − t_m|² s.t. W t = u, t_min ≤ t ≤ t_max:
/// t − t_m = Wᵀ λ + ν with ν ≥ 0 at t_min, ν ≤ 0 at t_max, ν = 0 for free cables.
/// Returns the largest violation relative to the tension scale.
fn kkt_violation(w: &Matrix6xX<f64>, t: &[f64]) -> f64 {
    let m = w.ncols();
    let wd = dyn_w(w);
    let band = 1e-6 * T_MAX;
    let free: Vec<usize> = (0..m)
        .filter(|&i| t[i] > T_MIN + band && t[i] < T_MAX - band)
        .collect();
    let g = DVector::from_iterator(m, t.iter().map(|x| x - T_MID));
    // λ from the free cables: W_Fᵀ λ = g_F (least squares; exact when KKT holds).
    let wf = wd.select_columns(&free);
    let gf = DVector::from_iterator(free.len(), free.iter().map(|&i| g[i]));
    let svd = wf.transpose().svd(true, true);
    let lambda = svd.solve(&gf, 1e-12).unwrap();
    let nu = &g - wd.transpose() * &lambda;
    let mut worst: f64 = 0.0;
    for i in 0..m {
        let v = if free.contains(&i) {
            nu[i].abs()
        } else if t[i] <= T_MIN + band {
            (-nu[i]).max(0.0) // needs ν ≥ 0
        } else {
            nu[i].max(0.0) // at t_max, needs ν ≤ 0
        };
        worst = worst.max(v / T_MAX);
    }
    worst
}

fn home() -> Vector6<f64> {
    Vector6::new(0.0, 0.0, 5.5, 0.0, 0.0, 0.0)
}

/// A pose on the paper reference (docs/model.md §4) at time `t`.
fn reference_pose(t: f64) -> Vector6<f64> {
    let w = std::f64::consts::TAU / 10.0;
    Vector6::new(
        1.5 * (w * t).sin(),
        (2.0 * w * t).sin(),
        5.5 - (w * t).sin(),
        0.05 * (w * t).sin(),
        0.04 * (2.0 * w * t).sin(),
        0.08 * (w * t).sin(),
    )
}

/// Closed form within bounds: status Exact, W t = u, and the KKT conditions of the
/// equality-constrained problem (t − t_m ∈ range Wᵀ, i.e. ⟂ null W).
#[test]
fn closed_form_is_exact_and_optimal() {
    let robot = Robot::paper(40.0, 40.0);
    let mut solver = TensionSolver::new(&robot);
    let mut rng = Rng::new(1);
    let mut t = vec![0.0; 8];
    let mut worst_w: f64 = 0.0;
    let mut worst_kkt: f64 = 0.0;
    for k in 0..40 {
        let pose = reference_pose(rng.uniform(0.0, 10.0));
        let w = structure_at(&robot, &pose);
        let u = Vector6::new(
            rng.uniform(-300.0, 300.0),
            rng.uniform(-300.0, 300.0),
            400.0 + rng.uniform(-200.0, 200.0),
            rng.uniform(-50.0, 50.0),
            rng.uniform(-50.0, 50.0),
            rng.uniform(-50.0, 50.0),
        );
        let out = solver.solve(&w, &u, &mut t);
        assert_eq!(
            out.status,
            TensionStatus::Exact,
            "case {k}: {out:?}, t = {t:?}"
        );
        worst_w = worst_w.max(assert_gives(&w, &t, &u, 1e-9, k));
        assert!(
            (out.wrench_error - (wt(&w, &t) - u).norm()).abs() < 1e-9 * u.norm(),
            "reported wrench_error {} disagrees with |W t − u|",
            out.wrench_error
        );
        let ns = null_space(&w);
        let g = DVector::from_iterator(8, t.iter().map(|x| x - T_MID));
        let proj = ns.transpose() * g;
        let kkt = proj.norm() / T_MAX;
        worst_kkt = worst_kkt.max(kkt);
        assert!(kkt < 1e-9, "case {k}: t − t_m has a null-space part {proj}");
        // It is also the enumerated QP optimum.
        let t_ref = enumerate_qp(&w, &u).expect("feasible");
        let d = max_diff(&t, &t_ref);
        assert!(
            d < 1e-6 * T_MAX,
            "case {k}: closed form {t:?} vs enumeration {t_ref:?}"
        );
    }
    eprintln!("closed form: worst |Wt − u|/|u| {worst_w:e}, worst null-space part {worst_kkt:e}");
}

/// Wrenches whose closed form leaves the bounds but that are feasible: the QP answers
/// (status Qp), within bounds, W t = u, KKT, equal to the enumerated optimum, and no worse
/// than random feasible points built by null-space moves.
#[test]
fn qp_path_matches_enumeration_and_beats_feasible_points() {
    let robot = Robot::paper(40.0, 40.0);
    let mut solver = TensionSolver::new(&robot);
    let mut rng = Rng::new(2);
    let mut t = vec![0.0; 8];
    let mut cf = vec![0.0; 8];
    let mut qp_cases = 0;
    let mut worst_d: f64 = 0.0;
    let mut worst_w: f64 = 0.0;
    let mut worst_kkt: f64 = 0.0;
    for k in 0..400 {
        if qp_cases >= 25 {
            break;
        }
        let pose = reference_pose(rng.uniform(0.0, 10.0));
        let w = structure_at(&robot, &pose);
        // Large wrenches: many of them push the closed form out of [t_min, t_max].
        let u = rng.within(
            [-8000.0, -8000.0, -4000.0, -1500.0, -1500.0, -3000.0],
            [8000.0, 8000.0, 12000.0, 1500.0, 1500.0, 3000.0],
        );
        // The closed form, computed independently.
        let wd = dyn_w(&w);
        let ud = DVector::from_iterator(6, u.iter().copied());
        let c = equality_qp(&wd, &ud).unwrap();
        cf.iter_mut().zip(c.iter()).for_each(|(a, b)| *a = *b);
        let inside = in_bounds(&cf);
        let Some(t_ref) = enumerate_qp(&w, &u) else {
            continue;
        };
        if inside {
            continue;
        }
        let out = solver.solve(&w, &u, &mut t);
        assert_eq!(
            out.status,
            TensionStatus::Qp,
            "case {k}: closed form {cf:?} is out of bounds, enumeration found {t_ref:?}; got {out:?}"
        );
        qp_cases += 1;
        worst_w = worst_w.max(assert_gives(&w, &t, &u, 1e-6, k));
        let d = max_diff(&t, &t_ref);
        worst_d = worst_d.max(d);
        assert!(
            d < 5e-6 * T_MAX,
            "case {k}: QP {t:?} vs enumerated optimum {t_ref:?}: max diff {d} N"
        );
        let kkt = kkt_violation(&w, &t);
        worst_kkt = worst_kkt.max(kkt);
        assert!(kkt < 1e-5, "case {k}: KKT violated by {kkt:e} (t = {t:?})");
        // Random feasible points: t + N z, scaled back into the box.
        let ns = null_space(&w);
        let obj = objective(&t);
        let mut tried = 0;
        // The feasible directions at an optimum with bounds active exactly form a cone:
        // draw until 200 moves land in it (at most 4000 draws).
        for _ in 0..4000 {
            if tried >= 200 {
                break;
            }
            let z = DVector::from_fn(ns.ncols(), |_, _| rng.uniform(-1.0, 1.0));
            // Largest step s with t + s dir inside the box; the optimum has bounds active
            // exactly, so a direction that leaves the box at once is tried reversed.
            let step = |dir: &DVector<f64>| {
                let mut s_max = f64::INFINITY;
                for i in 0..8 {
                    if dir[i] > 0.0 {
                        s_max = s_max.min((T_MAX - t[i]) / dir[i]);
                    } else if dir[i] < 0.0 {
                        s_max = s_max.min((T_MIN - t[i]) / dir[i]);
                    }
                }
                s_max
            };
            let mut dir = &ns * z;
            let mut s_max = step(&dir);
            if s_max <= 1e-9 {
                dir = -dir;
                s_max = step(&dir);
            }
            if s_max <= 1e-9 {
                continue;
            }
            let s = rng.uniform(0.0, 1.0) * s_max;
            let p: Vec<f64> = (0..8).map(|i| t[i] + s * dir[i]).collect();
            assert!(rel_wrench_error(&w, &p, &u) < 1e-6);
            tried += 1;
            assert!(
                obj <= objective(&p) + 1e-6 * obj,
                "case {k}: a feasible point {p:?} has objective {} < QP's {obj}",
                objective(&p)
            );
        }
        assert!(tried > 50, "case {k}: only {tried} feasible moves");
    }
    assert!(qp_cases >= 10, "only {qp_cases} QP cases were generated");
    eprintln!(
        "QP ({qp_cases} cases): worst |t − t_enum| {worst_d:e} N, worst |Wt − u|/|u| {worst_w:e}, worst KKT {worst_kkt:e}"
    );
}

#[test]
fn infeasible_wrenches_give_nearest_feasible_tensions() {
    let robot = Robot::paper(40.0, 40.0);
    let mut solver = TensionSolver::new(&robot);
    let w = structure_at(&robot, &home());
    let mut rng = Rng::new(3);
    let cases = [
        ("1e6 N force", Vector6::new(1e6, 0.0, 0.0, 0.0, 0.0, 0.0)),
        ("1e6 N lift", Vector6::new(0.0, 0.0, 1e6, 0.0, 0.0, 0.0)),
        (
            "huge roll torque",
            Vector6::new(0.0, 0.0, 392.4, 1e5, 0.0, 0.0),
        ),
        ("pushing down", Vector6::new(0.0, 0.0, -1e5, 0.0, 0.0, 0.0)),
    ];
    let mut t = vec![0.0; 8];
    for (name, u) in cases {
        let out = solver.solve(&w, &u, &mut t);
        assert_eq!(out.status, TensionStatus::Infeasible, "{name}: {out:?}");
        assert!(
            t.iter()
                .all(|x| x.is_finite() && (T_MIN..=T_MAX).contains(x)),
            "{name}: tensions {t:?}"
        );
        let err = (wt(&w, &t) - u).norm();
        assert!(out.wrench_error > 0.0, "{name}: wrench_error must be > 0");
        assert!(
            (out.wrench_error - err).abs() <= 1e-9 * u.norm(),
            "{name}: wrench_error {} but |W t − u| = {err}",
            out.wrench_error
        );
        assert!((residual(&w, &t, &u) - err).abs() <= 1e-9 * u.norm());
        // Nearest: no random point of the box, nor the box corners of the clamped closed
        // form, misses the wrench by less.
        let cf = equality_qp(&dyn_w(&w), &DVector::from_iterator(6, u.iter().copied())).unwrap();
        let clamped: Vec<f64> = cf.iter().map(|x| x.clamp(T_MIN, T_MAX)).collect();
        let e_cl = (wt(&w, &clamped) - u).norm();
        assert!(
            err <= e_cl * (1.0 + 1e-6),
            "{name}: {err} worse than clamped closed form {e_cl}"
        );
        for _ in 0..500 {
            let p: Vec<f64> = (0..8)
                .map(|_| {
                    // Bias to the bounds, where the nearest point usually is.
                    match rng.next_u64() % 3 {
                        0 => T_MIN,
                        1 => T_MAX,
                        _ => rng.uniform(T_MIN, T_MAX),
                    }
                })
                .collect();
            let e_p = (wt(&w, &p) - u).norm();
            assert!(
                err <= e_p * (1.0 + 1e-6),
                "{name}: random box point {p:?} misses u by {e_p} < {err}"
            );
        }
        eprintln!("{name}: wrench_error {err:.3}, tensions {t:?}");
    }
}

#[test]
fn nan_and_infinite_wrenches_give_finite_tensions() {
    let robot = Robot::paper(40.0, 40.0);
    let mut solver = TensionSolver::new(&robot);
    let w = structure_at(&robot, &home());
    let mut t = vec![0.0; 8];
    for u in [
        Vector6::new(f64::NAN, 0.0, 392.4, 0.0, 0.0, 0.0),
        Vector6::new(0.0, 0.0, 392.4, 0.0, f64::INFINITY, 0.0),
        Vector6::from_element(f64::NAN),
    ] {
        let out = solver.solve(&w, &u, &mut t);
        assert!(
            t.iter()
                .all(|x| x.is_finite() && (T_MIN..=T_MAX).contains(x)),
            "u = {u:?}: tensions {t:?}"
        );
        assert_ne!(out.status, TensionStatus::Exact, "u = {u:?}: {out:?}");
        assert_ne!(out.status, TensionStatus::Qp, "u = {u:?}: {out:?}");
        assert!(
            !out.wrench_error.is_nan() && out.wrench_error > 0.0,
            "{out:?}"
        );
    }
    // The solver is not poisoned: a normal wrench afterwards is exact.
    let u = Vector6::new(0.0, 0.0, 392.4, 0.0, 0.0, 0.0);
    let out = solver.solve(&w, &u, &mut t);
    assert_eq!(out.status, TensionStatus::Exact);
    assert!(rel_wrench_error(&w, &t, &u) < 1e-9);
}

/// Not hard-coded to 8 cables: a 7-cable robot (the paper robot without cable 8).
#[test]
fn seven_cable_robot() {
    let mut p = Robot::paper(40.0, 40.0).to_params();
    p.world_anchors.pop();
    p.platform_anchors.pop();
    let robot = Robot::from_params(&p, "<seven>").unwrap();
    let w = structure_at(&robot, &home());
    assert_eq!(w.ncols(), 7);
    let mut solver = TensionSolver::new(&robot);
    let mut t = vec![0.0; 7];
    let mut rng = Rng::new(4);
    let mut checked = 0;
    for _ in 0..200 {
        let u = rng.within(
            [-2000.0, -2000.0, 0.0, -500.0, -500.0, -500.0],
            [2000.0, 2000.0, 6000.0, 500.0, 500.0, 500.0],
        );
        let Some(t_ref) = enumerate_qp(&w, &u) else {
            continue;
        };
        let out = solver.solve(&w, &u, &mut t);
        assert!(
            matches!(out.status, TensionStatus::Exact | TensionStatus::Qp),
            "{out:?}"
        );
        let d = max_diff(&t, &t_ref);
        assert!(d < 5e-6 * T_MAX, "7 cables: {t:?} vs enumerated {t_ref:?}");
        checked += 1;
    }
    assert!(checked >= 20, "only {checked} feasible wrenches");
}
