//! Kinematics (paper eqs. 1-4, 12): rotation R(ν), the angular-velocity map E(ν), its
//! inverse and time derivative, loop closure, cable lengths and directions, and the
//! structure matrix W = −Jᵀ that maps tensions to the platform wrench.
//!
//! Poses are `[x, y, z, φ, θ, ψ]` with roll-pitch-yaw angles and
//! R = Rz(ψ) Ry(θ) Rx(φ). Twists are `[ṗ; ω]` with ω in the world frame.

use nalgebra::{Matrix3, Matrix6xX, Vector3, Vector6};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::robot::Robot;

/// |cos θ| below which the RPY parametrisation is declared singular (θ within about
/// 0.006° of ±π/2): E(ν) is then not invertible to working precision.
pub const GIMBAL_LOCK_COS: f64 = 1e-4;

/// Shortest admissible cable length [m]; below it the cable direction is undefined.
pub const MIN_CABLE_LENGTH: f64 = 1e-9;

/// Errors of the kinematics.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum KinematicsError {
    /// θ too close to ±π/2: the roll-pitch-yaw map E(ν) is singular (Assumption 2).
    #[error("pitch θ = {theta:.6} rad is within the gimbal-lock band of ±π/2 (|cos θ| < {GIMBAL_LOCK_COS:e}): the roll-pitch-yaw parametrisation is singular")]
    GimbalLock {
        /// The offending pitch angle [rad].
        theta: f64,
    },
    /// A cable has (near) zero length, its direction is undefined.
    #[error("cable {cable} has length {length:e} m: its direction is undefined")]
    DegenerateCable {
        /// 1-based cable index.
        cable: usize,
        /// Its length [m].
        length: f64,
    },
    /// A pose or twist component is not finite.
    #[error("non-finite {what}: {value}")]
    NonFinite {
        /// Which quantity.
        what: &'static str,
        /// The value.
        value: f64,
    },
}

/// Skew-symmetric cross-product matrix `[v×]`.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Rotation matrix R = Rz(ψ) Ry(θ) Rx(φ) of roll-pitch-yaw angles (eq. 1).
pub fn rotation(phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
    Trig::new(phi, theta, psi).rotation()
}

/// E(ν) with ω = E(ν) ν̇ (eq. 12). Defined everywhere; singular at θ = ±π/2.
pub fn euler_rate_map(theta: f64, psi: f64) -> Matrix3<f64> {
    Trig::pitch_yaw(theta, psi).euler_rate_map()
}

/// The sines and cosines of a pose's roll-pitch-yaw angles, computed once per state and
/// shared by R(ν), E(ν), E(ν)⁻¹ and Ė (the functions of the angles give the same numbers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trig {
    /// Pitch θ [rad] (for the gimbal-lock check and its message).
    pub theta: f64,
    /// sin φ.
    pub sf: f64,
    /// cos φ.
    pub cf: f64,
    /// sin θ.
    pub st: f64,
    /// cos θ.
    pub ct: f64,
    /// sin ψ.
    pub sp: f64,
    /// cos ψ.
    pub cp: f64,
}

impl Trig {
    /// Of the angles φ, θ, ψ.
    pub fn new(phi: f64, theta: f64, psi: f64) -> Self {
        let (sf, cf) = phi.sin_cos();
        Self {
            sf,
            cf,
            ..Self::pitch_yaw(theta, psi)
        }
    }

    /// Of θ and ψ only (φ = 0), for the maps that do not depend on φ.
    fn pitch_yaw(theta: f64, psi: f64) -> Self {
        let (st, ct) = theta.sin_cos();
        let (sp, cp) = psi.sin_cos();
        Self {
            theta,
            sf: 0.0,
            cf: 1.0,
            st,
            ct,
            sp,
            cp,
        }
    }

    /// Of the angles of `pose` = [x, y, z, φ, θ, ψ].
    pub fn of(pose: &Vector6<f64>) -> Self {
        Self::new(pose[3], pose[4], pose[5])
    }

    /// R(ν) (eq. 1).
    pub fn rotation(&self) -> Matrix3<f64> {
        let Self {
            sf,
            cf,
            st,
            ct,
            sp,
            cp,
            ..
        } = *self;
        Matrix3::new(
            cp * ct,
            cp * st * sf - sp * cf,
            cp * st * cf + sp * sf,
            sp * ct,
            sp * st * sf + cp * cf,
            sp * st * cf - cp * sf,
            -st,
            ct * sf,
            ct * cf,
        )
    }

    /// E(ν) (eq. 12).
    pub fn euler_rate_map(&self) -> Matrix3<f64> {
        let Self { st, ct, sp, cp, .. } = *self;
        Matrix3::new(ct * cp, -sp, 0.0, ct * sp, cp, 0.0, -st, 0.0, 1.0)
    }

    /// E(ν)⁻¹ in closed form; errors near θ = ±π/2 (as [`euler_rate_map_inv`], the band
    /// tested on `ct`: glibc's `sincos` and `cos` give the same cos θ to the bit).
    pub fn euler_rate_map_inv(&self) -> Result<Matrix3<f64>, KinematicsError> {
        check_pitch_cos(self.theta, self.ct)?;
        let Self { st, ct, sp, cp, .. } = *self;
        let k = 1.0 / ct;
        Ok(Matrix3::new(
            cp * k,
            sp * k,
            0.0,
            -sp,
            cp,
            0.0,
            st * cp * k,
            st * sp * k,
            1.0,
        ))
    }

    /// Ė(ν, ν̇) for the rates θ̇, ψ̇ (as [`euler_rate_map_dot`]).
    pub fn euler_rate_map_dot(&self, theta_dot: f64, psi_dot: f64) -> Matrix3<f64> {
        let Self { st, ct, sp, cp, .. } = *self;
        Matrix3::new(
            -st * cp * theta_dot - ct * sp * psi_dot,
            -cp * psi_dot,
            0.0,
            -st * sp * theta_dot + ct * cp * psi_dot,
            -sp * psi_dot,
            0.0,
            -ct * theta_dot,
            0.0,
            0.0,
        )
    }
}

/// Check that θ is outside the gimbal-lock band.
pub fn check_pitch(theta: f64) -> Result<(), KinematicsError> {
    check_pitch_cos(theta, theta.cos())
}

/// [`check_pitch`] of θ with its cosine `cos_theta` already computed.
fn check_pitch_cos(theta: f64, cos_theta: f64) -> Result<(), KinematicsError> {
    if !theta.is_finite() {
        return Err(KinematicsError::NonFinite {
            what: "pitch angle",
            value: theta,
        });
    }
    if cos_theta.abs() < GIMBAL_LOCK_COS {
        return Err(KinematicsError::GimbalLock { theta });
    }
    Ok(())
}

/// E(ν)⁻¹ in closed form, with ν̇ = E⁻¹ ω. Errors near θ = ±π/2.
pub fn euler_rate_map_inv(theta: f64, psi: f64) -> Result<Matrix3<f64>, KinematicsError> {
    Trig::pitch_yaw(theta, psi).euler_rate_map_inv()
}

/// Ė(ν, ν̇), the time derivative of E along the motion.
pub fn euler_rate_map_dot(theta: f64, psi: f64, theta_dot: f64, psi_dot: f64) -> Matrix3<f64> {
    Trig::pitch_yaw(theta, psi).euler_rate_map_dot(theta_dot, psi_dot)
}

/// Wrap an angle to (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut w = a.rem_euclid(two_pi); // [0, 2π)
    if w > std::f64::consts::PI {
        w -= two_pi;
    }
    w
}

/// Tracking error `pose − reference` with the angle components wrapped to (−π, π].
pub fn pose_error(pose: &Vector6<f64>, reference: &Vector6<f64>) -> Vector6<f64> {
    let mut e = pose - reference;
    for k in 3..6 {
        e[k] = wrap_angle(e[k]);
    }
    e
}

/// Scratch data of the cable kinematics at one pose: allocated once for a robot (its cable
/// count), refilled by [`CableState::update`] without allocating.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CableState {
    /// R(ν).
    pub rotation: Matrix3<f64>,
    /// R b_i, the platform anchors in world orientation [m].
    pub rb: Vec<Vector3<f64>>,
    /// Unit cable directions n_i (from platform towards the world anchor).
    pub direction: Vec<Vector3<f64>>,
    /// Cable lengths ρ_i [m].
    pub length: Vec<f64>,
    /// Structure matrix W = −Jᵀ (6 × m): column i = [n_i; (R b_i) × n_i]; the cable wrench
    /// is u = W t.
    pub structure: Matrix6xX<f64>,
}

/// `*to = from.clone()`, reusing `to`'s buffer when the shapes match.
pub(crate) fn copy_matrix(to: &mut Matrix6xX<f64>, from: &Matrix6xX<f64>) {
    if to.shape() == from.shape() {
        to.copy_from(from);
    } else {
        *to = from.clone();
    }
}

impl CableState {
    /// Hand every `f64` of the state to `f`, as slices, in serialization order (what the
    /// FMI layer's finiteness check walks).
    #[inline]
    pub fn visit_numbers(&self, f: &mut impl FnMut(&[f64])) {
        // every field named: a new one does not compile until it is sorted in here
        let CableState {
            rotation,
            rb,
            direction,
            length,
            structure,
        } = self;
        f(rotation.as_slice());
        for v in rb.iter().chain(direction) {
            f(v.as_slice());
        }
        f(length);
        f(structure.as_slice());
    }

    /// Scratch for `robot` (sized for its cable count).
    pub fn new(robot: &Robot) -> Self {
        let m = robot.cables();
        Self {
            rotation: Matrix3::identity(),
            rb: vec![Vector3::zeros(); m],
            direction: vec![Vector3::zeros(); m],
            length: vec![0.0; m],
            structure: Matrix6xX::zeros(m),
        }
    }

    /// Number of cables.
    pub fn cables(&self) -> usize {
        self.length.len()
    }

    /// Make `self` equal to `other`, reusing the buffers: no allocation when both have the
    /// same number of cables (the rollback copy of the FMUs, docs/fmu.md).
    pub fn copy_from(&mut self, other: &CableState) {
        // every field named: a new one does not compile until it is copied here
        let CableState {
            rotation,
            rb,
            direction,
            length,
            structure,
        } = other;
        self.rotation = *rotation;
        self.rb.clone_from(rb);
        self.direction.clone_from(direction);
        self.length.clone_from(length);
        copy_matrix(&mut self.structure, structure);
    }

    /// Loop closure (eq. 2) at `pose`: l_i = a_i − p − R b_i = ρ_i n_i, and W.
    pub fn update(&mut self, robot: &Robot, pose: &Vector6<f64>) -> Result<(), KinematicsError> {
        for (i, v) in pose.iter().enumerate() {
            if !v.is_finite() {
                return Err(KinematicsError::NonFinite {
                    what: POSE_NAMES[i],
                    value: *v,
                });
            }
        }
        let p = Vector3::new(pose[0], pose[1], pose[2]);
        self.rotation = rotation(pose[3], pose[4], pose[5]);
        for i in 0..robot.cables() {
            let rb = self.rotation * robot.platform_anchors[i];
            let l = robot.world_anchors[i] - p - rb;
            let rho = l.norm();
            if rho < MIN_CABLE_LENGTH {
                return Err(KinematicsError::DegenerateCable {
                    cable: i + 1,
                    length: rho,
                });
            }
            let n = l / rho;
            self.rb[i] = rb;
            self.direction[i] = n;
            self.length[i] = rho;
            let moment = rb.cross(&n);
            let mut col = self.structure.column_mut(i);
            col[0] = n.x;
            col[1] = n.y;
            col[2] = n.z;
            col[3] = moment.x;
            col[4] = moment.y;
            col[5] = moment.z;
        }
        Ok(())
    }

    /// Cable speeds ρ̇ = J ẋ = −Wᵀ ẋ for the twist `[ṗ; ω]`.
    pub fn speeds(&self, twist: &Vector6<f64>, out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate() {
            *o = -self.structure.column(i).dot(twist);
        }
    }

    /// Wrench u = W t of the tensions `t` (length m).
    pub fn wrench(&self, t: &[f64]) -> Vector6<f64> {
        let mut u = Vector6::zeros();
        for (i, ti) in t.iter().enumerate() {
            u += self.structure.column(i) * *ti;
        }
        u
    }
}

/// The cable wrench u = W t = Σ t_i [n_i; (R b_i) × n_i] of the tensions `t` at position
/// `pose[0..3]` and orientation `rot`, without forming W (the plant's right-hand side).
/// Errors as [`CableState::update`] on a degenerate cable; the pose must be finite.
pub fn cable_wrench(
    robot: &Robot,
    pose: &Vector6<f64>,
    rot: &Matrix3<f64>,
    t: &[f64],
) -> Result<Vector6<f64>, KinematicsError> {
    cable_wrench_shortest(robot, pose, rot, t).map(|(u, _)| u)
}

/// [`cable_wrench`] and the shortest cable length min_i |a_i − p − R b_i| [m] it measured
/// on the way (what the plant's domain bound starts from): the cables in groups of
/// [`LANE_CABLES`] ([`AnchorLanes`]), summed in cable order.
pub(crate) fn cable_wrench_shortest(
    robot: &Robot,
    pose: &Vector6<f64>,
    rot: &Matrix3<f64>,
    t: &[f64],
) -> Result<(Vector6<f64>, f64), KinematicsError> {
    let m = robot.cables();
    let mut sum = WrenchSum::new();
    for start in (0..m).step_by(LANE_CABLES) {
        let lanes = AnchorLanes::of_cables(robot, start..m.min(start + LANE_CABLES));
        lanes.add_to(&mut sum, (pose, rot), &t[start..], start)?;
    }
    Ok(sum.finish())
}

/// The running sums of a cable wrench: force, moment, the shortest cable so far.
struct WrenchSum {
    f: [f64; 3],
    moment: [f64; 3],
    shortest: f64,
}

impl WrenchSum {
    fn new() -> Self {
        Self {
            f: [0.0; 3],
            moment: [0.0; 3],
            shortest: f64::INFINITY,
        }
    }

    /// (u = [f; moment], the shortest cable length).
    fn finish(self) -> (Vector6<f64>, f64) {
        let (f, m) = (self.f, self.moment);
        (
            Vector6::new(f[0], f[1], f[2], m[0], m[1], m[2]),
            self.shortest,
        )
    }
}

/// The position `pose[0..3]` and the rows of `rot`, as plain numbers.
fn position_rows(pose: &Vector6<f64>, rot: &Matrix3<f64>) -> ([f64; 3], [[f64; 3]; 3]) {
    let row = |i: usize| [rot[(i, 0)], rot[(i, 1)], rot[(i, 2)]];
    ([pose[0], pose[1], pose[2]], [row(0), row(1), row(2)])
}

/// The most cables one [`AnchorLanes`] holds (a robot with more is taken in groups of this
/// many, [`cable_wrench_shortest`]).
pub(crate) const LANE_CABLES: usize = 16;

/// Cables per block of [`AnchorLanes::wrench_shortest`].
const LANES: usize = 8;

/// A robot's anchors coordinate by coordinate (x, y and z arrays, so that the per-cable
/// numbers of a block of cables vectorize), for at most [`LANE_CABLES`] cables; the
/// places past the last cable hold a unit cable (a = (1, 0, 0), b = 0) that is never summed.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AnchorLanes {
    m: usize,
    /// World anchors a_i [m]: x, y, z.
    a: [[f64; LANE_CABLES]; 3],
    /// Platform anchors b_i [m]: x, y, z.
    b: [[f64; LANE_CABLES]; 3],
}

impl AnchorLanes {
    /// Of `robot`; `None` past [`LANE_CABLES`] cables.
    pub(crate) fn of(robot: &Robot) -> Option<Self> {
        let m = robot.cables();
        (m <= LANE_CABLES).then(|| Self::of_cables(robot, 0..m))
    }

    /// Of the cables `range` of `robot` (at most [`LANE_CABLES`] of them).
    fn of_cables(robot: &Robot, range: std::ops::Range<usize>) -> Self {
        let mut lanes = Self {
            m: range.len(),
            a: [[0.0; LANE_CABLES]; 3],
            b: [[0.0; LANE_CABLES]; 3],
        };
        lanes.a[0] = [1.0; LANE_CABLES];
        let a = &robot.world_anchors[range.clone()];
        let cables = a.iter().zip(&robot.platform_anchors[range]);
        for (i, (a, b)) in cables.enumerate() {
            for k in 0..3 {
                lanes.a[k][i] = a[k];
                lanes.b[k][i] = b[k];
            }
        }
        lanes
    }

    /// [`cable_wrench_shortest`] of these anchors, to the bit.
    pub(crate) fn wrench_shortest(
        &self,
        pose: &Vector6<f64>,
        rot: &Matrix3<f64>,
        t: &[f64],
    ) -> Result<(Vector6<f64>, f64), KinematicsError> {
        let mut sum = WrenchSum::new();
        self.add_to(&mut sum, (pose, rot), t, 0)?;
        Ok(sum.finish())
    }

    /// Add the wrench of these cables, numbered from `first` (0-based), under the tensions
    /// `t` at (`pose`, `rot`) to `sum`: the per-cable numbers of a block of [`LANES`] cables
    /// in a loop without branches (elementwise IEEE operations and square roots give the
    /// same bits in SIMD), then checked and summed in cable order. Each number is the same
    /// expression, in the same order, as the vector form (R b, a − p − R b, |l|, l t/|l|,
    /// R b × f). Errors on a degenerate cable (NaN length included).
    #[inline]
    fn add_to(
        &self,
        sum: &mut WrenchSum,
        (pose, rot): (&Vector6<f64>, &Matrix3<f64>),
        t: &[f64],
        first: usize,
    ) -> Result<(), KinematicsError> {
        let ([px, py, pz], [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]) =
            position_rows(pose, rot);
        let (mut f, mut moment, mut shortest) = (sum.f, sum.moment, sum.shortest);
        let t = &t[..self.m];
        let block = |v: &[f64; LANE_CABLES], start: usize| -> [f64; LANES] {
            let mut out = [0.0; LANES];
            out.copy_from_slice(&v[start..start + LANES]);
            out
        };
        let mut start = 0;
        while start < self.m {
            let n = (self.m - start).min(LANES);
            let (ax, ay, az) = (
                block(&self.a[0], start),
                block(&self.a[1], start),
                block(&self.a[2], start),
            );
            let (bx, by, bz) = (
                block(&self.b[0], start),
                block(&self.b[1], start),
                block(&self.b[2], start),
            );
            let mut tt = [0.0f64; LANES];
            tt[..n].copy_from_slice(&t[start..start + n]);
            let mut len = [0.0f64; LANES];
            let (mut fx, mut fy, mut fz) = ([0.0f64; LANES], [0.0f64; LANES], [0.0f64; LANES]);
            let (mut mx, mut my, mut mz) = ([0.0f64; LANES], [0.0f64; LANES], [0.0f64; LANES]);
            for j in 0..LANES {
                let x = r00 * bx[j] + r01 * by[j] + r02 * bz[j];
                let y = r10 * bx[j] + r11 * by[j] + r12 * bz[j];
                let z = r20 * bx[j] + r21 * by[j] + r22 * bz[j];
                let (lx, ly, lz) = (ax[j] - px - x, ay[j] - py - y, az[j] - pz - z);
                len[j] = (lx * lx + ly * ly + lz * lz).sqrt();
                let s = tt[j] / len[j];
                (fx[j], fy[j], fz[j]) = (lx * s, ly * s, lz * s);
                // (R b) × f, as nalgebra's cross product
                mx[j] = y * fz[j] - z * fy[j];
                my[j] = z * fx[j] - x * fz[j];
                mz[j] = x * fy[j] - y * fx[j];
            }
            for j in 0..n {
                // a NaN length is degenerate too (one comparison: NaN >= x is false)
                let long_enough = len[j] >= MIN_CABLE_LENGTH;
                if !long_enough {
                    return Err(KinematicsError::DegenerateCable {
                        cable: first + start + j + 1,
                        length: len[j],
                    });
                }
                if len[j] < shortest {
                    shortest = len[j];
                }
                f[0] += fx[j];
                f[1] += fy[j];
                f[2] += fz[j];
                moment[0] += mx[j];
                moment[1] += my[j];
                moment[2] += mz[j];
            }
            start += LANES;
        }
        *sum = WrenchSum {
            f,
            moment,
            shortest,
        };
        Ok(())
    }
}

/// The first non-finite component of `pose` as an error.
pub fn check_finite_pose(pose: &Vector6<f64>) -> Result<(), KinematicsError> {
    for (i, v) in pose.iter().enumerate() {
        if !v.is_finite() {
            return Err(KinematicsError::NonFinite {
                what: POSE_NAMES[i],
                value: *v,
            });
        }
    }
    Ok(())
}

/// Names of the pose components, for messages.
pub const POSE_NAMES: [&str; 6] = ["x", "y", "z", "roll φ", "pitch θ", "yaw ψ"];

/// Twist `[ṗ; ω]` of the regular-form velocity z2 = `[ṗ; ν̇]` at `pose` (ω = E ν̇).
pub fn twist_from_pose_dot(pose: &Vector6<f64>, z2: &Vector6<f64>) -> Vector6<f64> {
    let e = euler_rate_map(pose[4], pose[5]);
    let w = e * Vector3::new(z2[3], z2[4], z2[5]);
    Vector6::new(z2[0], z2[1], z2[2], w.x, w.y, w.z)
}

/// Regular-form velocity z2 = `[ṗ; ν̇]` of a twist `[ṗ; ω]` at `pose`. Errors near gimbal lock.
pub fn rates_from_twist(
    pose: &Vector6<f64>,
    twist: &Vector6<f64>,
) -> Result<Vector6<f64>, KinematicsError> {
    let einv = euler_rate_map_inv(pose[4], pose[5])?;
    let nd = einv * Vector3::new(twist[3], twist[4], twist[5]);
    Ok(Vector6::new(twist[0], twist[1], twist[2], nd.x, nd.y, nd.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_angle_range() {
        use std::f64::consts::PI;
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_angle(0.1) - 0.1).abs() < 1e-15);
    }

    /// [`AnchorLanes::wrench_shortest`] (the plant's) is [`cable_wrench_shortest`] (pinned
    /// to the vector form by tests/kinematics.rs) to the bit, for 1 to [`LANE_CABLES`]
    /// cables (whole and partial blocks), its shortest cable min_i |a_i − p − R b_i|, its
    /// degenerate cable named alike.
    #[test]
    fn the_lanes_give_the_one_pass_wrench_bit_for_bit() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(11);
        let mut v = |s: f64| Vector3::new(1.0, 1.0, 1.0).map(|_| rng.random_range(-s..s));
        for m in 1..=LANE_CABLES {
            let mut robot = Robot::paper(50.0, 40.0);
            robot.world_anchors = (0..m).map(|_| v(5.0)).collect();
            robot.platform_anchors = (0..m).map(|_| v(0.5)).collect();
            for k in 0..50 {
                let pose = Vector6::new(0.1, -0.2, 0.3, 0.02, -0.03, 0.05) * (k as f64 / 7.0);
                let rot = rotation(pose[3], pose[4], pose[5]);
                let t: Vec<f64> = (0..m).map(|i| 10.0 + 97.0 * (i + k) as f64).collect();
                let lanes = AnchorLanes::of(&robot).unwrap();
                let (got, got_short) = lanes.wrench_shortest(&pose, &rot, &t).unwrap();
                let (want, want_short) = cable_wrench_shortest(&robot, &pose, &rot, &t).unwrap();
                let p = Vector3::new(pose[0], pose[1], pose[2]);
                let norms = robot.world_anchors.iter().zip(&robot.platform_anchors);
                let short = norms
                    .map(|(a, b)| (a - p - rot * b).norm())
                    .fold(f64::MAX, f64::min);
                assert_eq!(want_short.to_bits(), short.to_bits(), "m = {m}");
                assert_eq!(got_short.to_bits(), want_short.to_bits(), "m = {m}");
                for j in 0..6 {
                    assert_eq!(got[j].to_bits(), want[j].to_bits(), "m = {m}, [{j}]");
                }
            }
            // the last cable degenerate
            let pose = Vector6::zeros();
            robot.world_anchors[m - 1] = robot.platform_anchors[m - 1];
            let rot = Matrix3::identity();
            let t = vec![1.0; m];
            let lanes = AnchorLanes::of(&robot).unwrap();
            let got = lanes.wrench_shortest(&pose, &rot, &t).unwrap_err();
            assert_eq!(Err(got), cable_wrench_shortest(&robot, &pose, &rot, &t));
            assert!(matches!(got, KinematicsError::DegenerateCable { cable, .. } if cable == m));
        }
        let mut robot = Robot::paper(50.0, 40.0);
        robot.world_anchors = vec![Vector3::x(); LANE_CABLES + 1];
        robot.platform_anchors = vec![Vector3::zeros(); LANE_CABLES + 1];
        assert!(AnchorLanes::of(&robot).is_none());
    }

    #[test]
    fn inverse_is_inverse() {
        let e = euler_rate_map(0.3, -1.1);
        let ei = euler_rate_map_inv(0.3, -1.1).unwrap();
        assert!((e * ei - Matrix3::identity()).norm() < 1e-12);
        assert!(matches!(
            euler_rate_map_inv(std::f64::consts::FRAC_PI_2, 0.0),
            Err(KinematicsError::GimbalLock { .. })
        ));
    }
}
