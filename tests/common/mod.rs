//! What the integration tests share: a seeded generator of random test points, a synthetic
//! robot and the bookkeeping of a series of relative-error checks.

#![allow(dead_code)]

use nalgebra::{SVector, Vector6};
use rand::{Rng as _, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// A seeded generator (Xoshiro256++): the same seed gives the same test points.
pub struct Rng(Xoshiro256PlusPlus);

impl Rng {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(Xoshiro256PlusPlus::seed_from_u64(seed))
    }
    /// A uniform 64-bit word.
    pub fn next_u64(&mut self) -> u64 {
        self.0.random::<u64>()
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.0.random::<f64>()
    }
    /// A vector with components uniform in [−s, s).
    pub fn vec6(&mut self, s: f64) -> Vector6<f64> {
        Vector6::from_fn(|_, _| self.uniform(-s, s))
    }
    /// A vector with component i uniform in [lo\[i\], hi\[i\]), drawn in the order i = 0, 1, ….
    pub fn within<const N: usize>(&mut self, lo: [f64; N], hi: [f64; N]) -> SVector<f64, N> {
        SVector::from(self.array(lo, hi))
    }
    /// The rotation matrix of roll, pitch, yaw angles [rad] drawn by [`Rng::array`].
    pub fn rotation(&mut self, lo: [f64; 3], hi: [f64; 3]) -> nalgebra::Matrix3<f64> {
        let [phi, theta, psi] = self.array(lo, hi);
        cdpr::kinematics::rotation(phi, theta, psi)
    }
    /// An array with element i uniform in [lo\[i\], hi\[i\]), drawn in the order i = 0, 1, ….
    pub fn array<const N: usize>(&mut self, lo: [f64; N], hi: [f64; N]) -> [f64; N] {
        std::array::from_fn(|i| self.uniform(lo[i], hi[i]))
    }
}

/// The worst of a series of relative errors, each asserted below one tolerance.
pub struct Worst {
    what: &'static str,
    tol: f64,
    worst: f64,
}

impl Worst {
    /// A series named `what` (in the report) whose errors must stay below `tol`.
    pub fn new(what: &'static str, tol: f64) -> Self {
        Self {
            what,
            tol,
            worst: 0.0,
        }
    }
    /// Records the relative error `e` and asserts `e < tol` (a NaN fails); `case` describes
    /// the case in the failure message.
    #[track_caller]
    pub fn check(&mut self, e: f64, case: impl FnOnce() -> String) {
        self.worst = self.worst.max(e);
        assert!(
            e < self.tol,
            "{}: relative error {e:e}, tolerance {:e}",
            case(),
            self.tol
        );
    }
    /// Prints the worst error on stderr.
    pub fn report(&self) {
        eprintln!("{}: worst relative error {:e}", self.what, self.worst);
    }
}

/// The `.toml` files of the folder `dir` of the repository (`robots`, `scenarios`), sorted,
/// hidden ones left out ([`cdpr_fmu_common::toml_files`]); fails on a folder without any.
pub fn toml_files(dir: &str) -> Vec<std::path::PathBuf> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let files = cdpr_fmu_common::toml_files(&dir);
    assert!(!files.is_empty(), "no .toml file in {}", dir.display());
    files
}

/// A synthetic robot with `m` cables (m ≥ 6) around a 14 m × 10 m frame: world anchors on
/// a circle of radius 7 m, alternately at z = 10 m and z = 0 m, platform anchors on a 0.5 m
/// circle, crossed in height; 40 kg, tensions 10 N to 10 kN like the paper robot. Its
/// workspace centre is (0, 0, 5).
pub fn synthetic_robot(m: usize) -> cdpr::robot::Robot {
    use nalgebra::{Matrix3, Vector3};
    let mut world = Vec::with_capacity(m);
    let mut platform = Vec::with_capacity(m);
    for i in 0..m {
        let a = std::f64::consts::TAU * i as f64 / m as f64;
        let up = i % 2 == 0;
        world.push(Vector3::new(
            7.0 * a.cos(),
            5.0 * a.sin(),
            if up { 10.0 } else { 0.0 },
        ));
        let b = a + 0.4;
        platform.push(Vector3::new(
            0.5 * b.cos(),
            0.5 * b.sin(),
            if up { -0.3 } else { 0.3 },
        ));
    }
    cdpr::robot::Robot {
        name: format!("synthetic-{m}"),
        world_anchors: world,
        platform_anchors: platform,
        mass: 40.0,
        com: Vector3::new(0.01, -0.02, 0.03),
        inertia: Matrix3::new(4.0, 0.1, 0.0, 0.1, 5.0, 0.2, 0.0, 0.2, 6.0),
        gravity: 9.81,
        tension_min: 10.0,
        tension_max: 10_000.0,
        drive: None,
    }
}
