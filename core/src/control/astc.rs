//! Adaptive super-twisting sliding-mode control (paper eqs. 20-26), per axis j = 1..6,
//! sampled at Te with forward Euler:
//!
//! ```text
//! σ = ė + Λ e
//! u_SM,j = −α_j |σ_j|^½ sign(σ_j) + v_j
//! v̇_j    = −u_SM,j           if |u_SM,j| > ū_j,   −β_j sign(σ_j) otherwise,   β_j = k_β α_j
//! α̇_j    = ω_α √(γ/2) sign(|σ_j| − μ_j)
//! ```
//!
//! Two limits keep the sampled law from running away (docs/divergence.md, docs/choices.md):
//! - α ≤ α_max,j, a fraction `alpha_bound_factor` of the discrete-time stability limit
//!   α_crit,j = 2 I_j √μ_j / Te ([`stability_limit`]; I_j the nominal inertia of axis j): at a
//!   larger α the sampled loop settles into a period-2 oscillation of |σ| = (Te α / 2 I)²,
//!   wider than μ, which makes α rise further (the runaway of docs/divergence.md);
//! - α falls when σ_j has changed sign at `backoff_samples` consecutive samples with |σ| > μ
//!   (the period-2 signature), instead of rising.
//!
//! Both apply to the floor law; [`AlphaLaw::Literal`] stays eq. 24 as written.
//!
//! Two choices the paper leaves open are settings here (see docs/choices.md):
//! - the lower branch of the α law: [`AlphaLaw::Floor`] (default), α ← max(α_min, α + Te α̇),
//!   or [`AlphaLaw::Literal`], α̇ = η when α <= α_min (eq. 24b as written), which at
//!   Te = 1 ms and ω_α = 1e5 overshoots below zero (one step moves α by about 70);
//! - the boundary layer μ: [`MuLaw::Constant`] (default, μ = 5e-3) or
//!   [`MuLaw::Proportional`], μ = k_μ α Te (eq. 26, k_μ = 4), which behaves at Te ≈ 1e-5 s but
//!   at Te = 1 ms lets α collapse to α_min and gives errors of centimetres.

use serde::{Deserialize, Serialize};

/// How μ, the width of the boundary layer of the real sliding mode, is set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MuLaw {
    /// μ_j = `mu[j]`, constant.
    Constant,
    /// μ_j = `mu_factor` · α_j · Te (paper eq. 26).
    Proportional,
}

/// The lower branch of the gain adaptation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AlphaLaw {
    /// α ← max(α_min, α + Te ω_α √(γ/2) sign(|σ| − μ)).
    Floor,
    /// Paper eq. 24 as written: α̇ = ω_α √(γ/2) sign(|σ| − μ) if α > α_min, else α̇ = η
    /// (without the bound and the back-off of the floor law).
    Literal,
}

/// The upper bound on α.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AlphaBound {
    /// α_max,j = `alpha_bound_factor` · [`stability_limit`] of axis j at the sample period.
    Stability,
    /// No bound (the paper's law; can run away, see docs/divergence.md).
    None,
}

/// The initial value of the integral term v.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VInit {
    /// v(0) = 0 (the paper).
    Zero,
    /// Bumpless start of the law without feedforward (ASTC): v(0) = the nominal static
    /// wrench −g_n at the first measured pose, the wrench that holds the platform there, so
    /// u(0) is what the cables already carry instead of 0 (which a suspended robot cannot
    /// give with tensions >= t_min). ASTC+FF starts at v(0) = 0 either way: its u_FF
    /// already carries the static wrench.
    Static,
    /// [`VInit::Static`] when the robot cannot hold the zero wrench with every cable taut
    /// (the tensions for u = 0 at the first measured pose are infeasible or touch t_min: a
    /// suspended robot), else [`VInit::Zero`] (a fully constrained robot, such as the
    /// paper's, keeps the paper's start).
    Auto,
}

/// What the controller does when the demanded wrench u = u_FF + u_SM is one no tensions
/// within the limits give.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WrenchSaturation {
    /// Nothing: the tension solver returns the tensions of the nearest feasible wrench
    /// (status infeasible), the integral term and the adaptation carry on.
    None,
    /// Scale the demand back along the line from the wrench W t_{k−1} that the tensions of
    /// the last sample give at the current pose (always feasible) to the last feasible point
    /// towards the demand (the direction of the change is kept), and, on the axes where the
    /// demand was cut, stop v_j integrating further into the cut and α_j rising when its
    /// √σ term pushes into the cut (anti-windup). Counted by the guard.
    Scale,
}

/// The discrete-time stability limit of the sampled super-twisting term on an axis of
/// inertia `inertia` (kg or kg m²) at sample period `te`: above this α the period-2
/// oscillation the sampled law settles into, |σ| = (Te α / 2 I)², is wider than the boundary
/// layer μ, so the adaptation raises α further. With μ constant, α_crit = 2 I √μ / Te; with
/// μ = k_μ α Te (eq. 26), α_crit = 4 k_μ I² / Te.
///
/// The result is a wrench-sized gain (N or N m per √(σ unit)); `scale` is the axis's factor
/// from the gains' units to a wrench ([`crate::control::GainScale`]: 1 for wrench-sized
/// gains, the nominal inertia of the axis for gains in acceleration units), which enters
/// through k_μ (μ = k_μ α Te with α in the gains' units). In acceleration units, with
/// `scale` = `inertia`, the limit over `scale` is 2 √μ / Te or 4 k_μ / Te: the same on every
/// robot.
pub fn stability_limit(g: &AstcGains, axis: usize, inertia: f64, scale: f64, te: f64) -> f64 {
    match g.mu_law {
        MuLaw::Constant => 2.0 * inertia * g.mu[axis].sqrt() / te,
        MuLaw::Proportional => 4.0 * (g.mu_factor / scale) * inertia * inertia / te,
    }
}

/// Gains of the adaptive super-twisting controller. Defaults are the working constants at
/// Te = 1 ms (docs/model.md §3), in acceleration units: the paper's Table II values over the
/// paper's nominal inertia of 50 kg, 50 kg m² (docs/choices.md, "gains in acceleration
/// units").
///
/// The sized gains (α_min, α(0), ū, ω_α, η, k_μ) are in the units
/// [`crate::control::Gains::units`] names: accelerations (m/s², rad/s² per the units of σ),
/// mapped to a wrench by the nominal inertia of each axis, or wrenches (N, N m) as in the
/// paper. The others (Λ, γ, k_β, μ, the bound's factor, the back-off) have no mass in them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AstcGains {
    /// Λ, diagonal of the sliding-surface gain [1/s].
    pub lambda: [f64; 6],
    /// ω_α, adaptation rate of α [gain units per s].
    pub omega_alpha: f64,
    /// γ of the adaptation law (paper Table II: 1).
    pub gamma: f64,
    /// α_min, floor of the adaptive gain (paper Table II over the nominal inertia).
    pub alpha_min: [f64; 6],
    /// α(0); `None` = α_min.
    pub alpha_init: Option<[f64; 6]>,
    /// ū, bound on |u_SM| above which v leaks (anti-windup) [m/s², rad/s²; or N, N m].
    pub u_bar: [f64; 6],
    /// k_β in β = k_β α (paper: 2).
    pub beta_factor: f64,
    /// Boundary-layer law.
    pub mu_law: MuLaw,
    /// μ for [`MuLaw::Constant`] [σ units: m/s, rad/s].
    pub mu: [f64; 6],
    /// k_μ for [`MuLaw::Proportional`] (paper: 4 for wrench-sized α, 200 in acceleration
    /// units).
    pub mu_factor: f64,
    /// Lower-branch law.
    pub alpha_law: AlphaLaw,
    /// η, the rate of α below α_min for [`AlphaLaw::Literal`].
    pub eta: f64,
    /// Upper bound on α.
    pub alpha_bound: AlphaBound,
    /// α_max as a fraction of the stability limit (default 0.5: margin for a true inertia
    /// down to half the nominal one).
    pub alpha_bound_factor: f64,
    /// Consecutive sign changes of σ_j with |σ_j| > μ_j after which α_j falls instead of
    /// rising (0 = never).
    pub backoff_samples: u32,
    /// v(0) of the ASTC without feedforward: [`VInit::Auto`] (bumpless on a suspended
    /// robot), [`VInit::Static`] or [`VInit::Zero`] (the paper).
    pub v_init: VInit,
    /// Saturation of an infeasible commanded wrench (ASTC and ASTC+FF).
    pub wrench_saturation: WrenchSaturation,
}

impl Default for AstcGains {
    fn default() -> Self {
        Self {
            lambda: [10.0; 6],
            omega_alpha: 2000.0,
            gamma: 1.0,
            alpha_min: [0.2, 0.2, 0.2, 0.08, 0.08, 0.08],
            alpha_init: None,
            u_bar: [60.0, 60.0, 60.0, 30.0, 30.0, 30.0],
            beta_factor: 2.0,
            mu_law: MuLaw::Constant,
            mu: [5e-3; 6],
            mu_factor: 200.0,
            alpha_law: AlphaLaw::Floor,
            eta: 2.0,
            alpha_bound: AlphaBound::Stability,
            alpha_bound_factor: 0.5,
            backoff_samples: 3,
            v_init: VInit::Auto,
            wrench_saturation: WrenchSaturation::Scale,
        }
    }
}

impl AstcGains {
    /// The paper's Table II as wrench-sized gains (N, N m), with the other defaults: the
    /// gains of a file with `units = "wrench"` that leaves a sized gain out.
    pub fn paper_wrench() -> Self {
        Self {
            omega_alpha: 1e5,
            alpha_min: [10.0, 10.0, 10.0, 4.0, 4.0, 4.0],
            u_bar: [3000.0, 3000.0, 3000.0, 1500.0, 1500.0, 1500.0],
            mu_factor: 4.0,
            eta: 100.0,
            ..Self::default()
        }
    }

    /// The gains with every sized gain multiplied by the axis's factor `f[j]` (a scalar
    /// gain by `scalar`): from acceleration to wrench units with `f` the nominal inertia, the
    /// other way with its inverse. k_μ (μ = k_μ α Te) goes the other way.
    pub fn rescaled(&self, f: &[f64; 6], scalar: f64) -> Self {
        let mul = |v: &[f64; 6]| -> [f64; 6] { std::array::from_fn(|j| v[j] * f[j]) };
        Self {
            omega_alpha: self.omega_alpha * scalar,
            alpha_min: mul(&self.alpha_min),
            alpha_init: self.alpha_init.as_ref().map(mul),
            u_bar: mul(&self.u_bar),
            mu_factor: self.mu_factor / scalar,
            eta: self.eta * scalar,
            ..self.clone()
        }
    }

    /// Check the gains; returns `(key, message)` for every bad one.
    pub fn problems(&self) -> Vec<(String, String)> {
        let mut p = Vec::new();
        let mut pos6 = |name: &str, v: &[f64; 6]| {
            for (j, x) in v.iter().enumerate() {
                if !(x.is_finite() && *x > 0.0) {
                    p.push((
                        format!("{name}[{}]", j + 1),
                        format!("must be finite and > 0, got {x}"),
                    ));
                }
            }
        };
        pos6("lambda", &self.lambda);
        pos6("alpha_min", &self.alpha_min);
        pos6("u_bar", &self.u_bar);
        pos6("mu", &self.mu);
        if let Some(a) = &self.alpha_init {
            pos6("alpha_init", a);
        }
        for (name, v) in [
            ("omega_alpha", self.omega_alpha),
            ("gamma", self.gamma),
            ("beta_factor", self.beta_factor),
            ("mu_factor", self.mu_factor),
            ("eta", self.eta),
            ("alpha_bound_factor", self.alpha_bound_factor),
        ] {
            if !(v.is_finite() && v > 0.0) {
                p.push((name.to_string(), format!("must be finite and > 0, got {v}")));
            }
        }
        p
    }
}

/// Consecutive sign changes of σ outside the boundary layer that count as a sample-rate
/// oscillation when the back-off is off.
pub const OSCILLATION_SAMPLES: u32 = 3;

/// sign with sign(0) = 0.
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The internal state of the ASTC: the integral term v, the adaptive gain α and what the
/// limits need (α_max, the last σ, the run of sign changes).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AstcState {
    /// v, the integral term [N, N m] (wrench-sized whatever the gains' units).
    pub v: [f64; 6],
    /// α, the adaptive gain, wrench-sized (N or N m per √(σ unit)): the gains' α times the
    /// axis's scale.
    pub alpha: [f64; 6],
    /// α_max, the bound of α per axis (`f64::MAX` = none).
    pub alpha_max: [f64; 6],
    /// σ at the last sample.
    pub sigma_last: [f64; 6],
    /// Consecutive samples at which σ_j changed sign with |σ_j| > μ_j, here and before.
    pub sign_changes: [u32; 6],
}

impl AstcState {
    /// Hand every `f64` of the state to `f`, as slices, in serialization order (what the
    /// FMI layer's finiteness check walks).
    #[inline]
    pub fn visit_numbers(&self, f: &mut impl FnMut(&[f64])) {
        // every field named: a new one does not compile until it is sorted in here
        let AstcState {
            v,
            alpha,
            alpha_max,
            sigma_last,
            sign_changes: _, // integers
        } = self;
        f(v);
        f(alpha);
        f(alpha_max);
        f(sigma_last);
    }

    /// The initial state without an upper bound on α: v = 0, α = α(0) (times `scale`, the
    /// factor per axis from the gains' units to a wrench).
    pub fn initial(g: &AstcGains, scale: &[f64; 6]) -> Self {
        let a0 = g.alpha_init.unwrap_or(g.alpha_min);
        Self {
            v: [0.0; 6],
            alpha: std::array::from_fn(|j| a0[j] * scale[j]),
            alpha_max: [f64::MAX; 6],
            sigma_last: [0.0; 6],
            sign_changes: [0; 6],
        }
    }

    /// The initial state with α bounded by `alpha_max` (per axis).
    pub fn bounded(g: &AstcGains, scale: &[f64; 6], alpha_max: [f64; 6]) -> Self {
        Self {
            alpha_max,
            ..Self::initial(g, scale)
        }
    }

    /// Axes whose α is at its bound.
    pub fn at_bound(&self) -> [bool; 6] {
        std::array::from_fn(|j| self.alpha[j] >= self.alpha_max[j])
    }

    /// Axes on which σ oscillates at the sample rate: `backoff_samples` consecutive sign
    /// changes outside the boundary layer (the back-off is active), or
    /// [`OSCILLATION_SAMPLES`] when the back-off is off (then only reported).
    pub fn oscillating(&self, g: &AstcGains) -> [bool; 6] {
        let n = if g.backoff_samples > 0 {
            g.backoff_samples
        } else {
            OSCILLATION_SAMPLES
        };
        std::array::from_fn(|j| self.sign_changes[j] >= n)
    }

    /// u_SM for sliding variable `sigma` and the state after one sample period `te`. The
    /// sized gains are taken times `scale[j]`, the factor of axis j from the gains' units to
    /// a wrench (1 for wrench-sized gains): u_SM is the wrench S a_SM of the acceleration
    /// a_SM the law gives in acceleration units.
    pub fn step(
        &self,
        g: &AstcGains,
        scale: &[f64; 6],
        sigma: &[f64; 6],
        te: f64,
    ) -> ([f64; 6], AstcState) {
        let mut u = [0.0; 6];
        let mut next = *self;
        let root = (0.5 * g.gamma).sqrt();
        for j in 0..6 {
            let sc = scale[j];
            let rate = g.omega_alpha * sc * root;
            let s = sigma[j];
            let a = self.alpha[j];
            u[j] = -a * s.abs().sqrt() * sign(s) + self.v[j];
            let vdot = if u[j].abs() > g.u_bar[j] * sc {
                -u[j]
            } else {
                -g.beta_factor * a * sign(s)
            };
            next.v[j] = self.v[j] + te * vdot;
            let mu = match g.mu_law {
                MuLaw::Constant => g.mu[j],
                MuLaw::Proportional => (g.mu_factor / sc) * a * te,
            };
            let prev = self.sigma_last[j];
            let flipped = s * prev < 0.0 && s.abs() > mu && prev.abs() > mu;
            next.sign_changes[j] = if flipped {
                self.sign_changes[j].saturating_add(1)
            } else {
                0
            };
            next.sigma_last[j] = s;
            // the literal law is eq. 24 as written: no back-off, no bound
            let literal = g.alpha_law == AlphaLaw::Literal;
            let backoff =
                !literal && g.backoff_samples > 0 && next.sign_changes[j] >= g.backoff_samples;
            let adot = if backoff {
                -rate
            } else {
                rate * sign(s.abs() - mu)
            };
            let alpha = match g.alpha_law {
                AlphaLaw::Floor => (a + te * adot).max(g.alpha_min[j] * sc),
                AlphaLaw::Literal => {
                    if a > g.alpha_min[j] * sc {
                        a + te * adot
                    } else {
                        a + te * (g.eta * sc)
                    }
                }
            };
            next.alpha[j] = if literal {
                alpha
            } else {
                alpha.min(self.alpha_max[j])
            };
        }
        (u, next)
    }
}
