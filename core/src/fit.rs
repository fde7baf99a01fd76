//! A scenario fitted to a robot that has none: a template scenario (the paper's study) moved
//! into the robot's wrench-feasible workspace and scaled to its weight.
//!
//! What [`fit`] changes in the template, and why (docs/robots.md, "A scenario for your
//! robot"):
//! - **Home.** The point the reference moves about: given, or [`best_home`], the grid point of
//!   the largest static tension margin (docs/workspace.md) in the robot's anchor box at zero
//!   orientation (reaching below the anchors for a suspended robot, [`search_box`]). The translation offsets of the reference become the home. The rotation
//!   offsets become 0.
//! - **Gains.** The template's gains in acceleration units (converted with the template's
//!   nominal inertia when it gives them wrench-sized), kept as they are: both laws map them
//!   to a wrench through the robot's own nominal inertia (docs/choices.md, "gains in
//!   acceleration units"), so no gain is scaled by weight.
//! - **Weight and inertia.** w = the robot's (the plant's) weight over the template's plant
//!   weight. The pulses are scaled to give the template's accelerations: their forces by w
//!   (the `disturbance_scale`), their torques by the ratio of the plant's principal
//!   inertia per axis over the template's (I_kk / I_kk,template, written into each pulse's
//!   torque as that ratio over w). Scaled by the weight alone, the paper's 100 N m pulse
//!   gave the 0.125 kg SEGESTA 200 times the paper's angular acceleration and spun it.
//! - **Size.** L = the robot's [`size`] over the template robot's, at most 1 (the amplitudes
//!   tried are at most the template's, so a larger robot keeps its lengths). The translation parts of
//!   the measurement noise (pose and rate) and of the boundary layer μ (m/s) are scaled by
//!   L: both are lengths of the study, not of the controller's dynamics, and a 1.5 m
//!   robot measured and held to the 10 m paper robot's tenth of a millimetre would be judged
//!   on its sensor, not its control (docs/robots.md).
//! - **Amplitudes and pulses.** The template's sinusoids are kept (periods, phases, and the
//!   amplitudes' proportions), and so are its pulses (times, edges, directions). The
//!   reference's `scale` is multiplied by a factor a of [`AMPLITUDE_SCALES`], and the
//!   `disturbance_scale` by w times a factor d of [`DISTURBANCE_FACTORS`]. The first pair
//!   that passes two tests is taken, in this order: largest a first and for each a the
//!   largest d > 0; only when no pair with pulses passes, d = 0 (no pulses), largest a first.
//!   A template without pulses (or without motion) tries its single value.
//!   1. the loader's workspace check ([`check_workspace`]: the exact inverse dynamics along
//!      the reference, disturbance included, within the tension limits);
//!   2. the closed loop holds ([`holds`]): ASTC+FF and ASTC, whatever the template's `laws`,
//!      run the scenario without the divergence of docs/divergence.md §4 (no infeasible commanded
//!      wrench, no 10 consecutive saturated demands). The check alone is not enough: on
//!      CoGiRo it passed the paper's half amplitudes with 2.3 times its pulses, and the ASTC
//!      then saturated on 6 000 samples in a row and lost the platform by metres;
//!   3. the closed loop tracks ([`tracks`]): the ASTC+FF's RMS |e_pos| is at most
//!      [`TRACKING_LIMIT`] of the motion's largest translation amplitude (for a reference
//!      held still, of the smallest amplitude tried), and its RMS |e_rot| at most
//!      [`ROTATION_TRACKING_LIMIT`] of the template's largest rotation amplitude (rotations
//!      do not scale with the robot's size, nor does their measurement noise). A loop that
//!      holds but tracks at centimetres on a 0.3 m motion, or turns its platform by tenths
//!      of a radian, is not a scenario of the paper's study.
//! - **Everything else** is the template's: duration, sample period, plant step, noise,
//!   laws, the other gains. The run starts on the reference: the template's initial pose and
//!   payload change belong to its own robot, and are dropped.

use nalgebra::{Vector3, Vector6};
use thiserror::Error;

use crate::control::{GainUnits, Law, INFEASIBLE_RUN_WARNING};
use crate::dynamics::Inertial;
use crate::metrics::MetricsAccumulator;
use crate::reference::Trajectory;
use crate::robot::Robot;
use crate::scenario::Scenario;
use crate::sim::{check_workspace, simulate_into, RunOptions, WorkspaceViolation};
use crate::workspace::{anchor_box, linspace, Evaluator};

/// The factors tried, largest first, on the template's reference amplitudes.
pub const AMPLITUDE_SCALES: [f64; 8] = [1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.0];

/// The factors tried, largest first, on the weight-scaled disturbance pulses (0, no pulses,
/// only once no factor with pulses fits at any amplitude).
pub const DISTURBANCE_FACTORS: [f64; 5] = [1.0, 0.5, 0.2, 0.1, 0.0];

/// The largest ASTC+FF RMS |e_pos| a fit accepts, as a fraction of the motion's largest
/// translation amplitude: 1.5e-3, about 8.6 times the paper robot's 1.74e-4 (0.261 mm over
/// 1.5 m), under the 10 times (1.74e-3) the cross-scale check asks over 64 noise seeds
/// (docs/robots.md).
pub const TRACKING_LIMIT: f64 = 1.5e-3;

/// The largest ASTC+FF RMS |e_rot| a fit accepts, as a fraction of the template's largest
/// rotation amplitude: 1.5e-2, about 5 times the paper robot's 2.8e-3 (0.225 mrad over
/// 0.08 rad).
pub const ROTATION_TRACKING_LIMIT: f64 = 1.5e-2;

/// The largest rotation amplitude of a reference [rad]: over roll, pitch, yaw, the sum of the
/// absolute amplitudes of its sinusoids, times the reference's scale.
pub fn rotation_amplitude(r: &Trajectory) -> f64 {
    r.axes[3..]
        .iter()
        .map(|a| a.terms.iter().map(|t| t.amplitude.abs()).sum::<f64>())
        .fold(0.0, f64::max)
        * r.scale.abs()
}

/// The largest translation amplitude of a reference [m]: over x, y, z, the sum of the
/// absolute amplitudes of its sinusoids, times the reference's scale.
pub fn translation_amplitude(r: &Trajectory) -> f64 {
    r.axes[..3]
        .iter()
        .map(|a| a.terms.iter().map(|t| t.amplitude.abs()).sum::<f64>())
        .fold(0.0, f64::max)
        * r.scale.abs()
}

/// Grid points per axis of [`best_home`]'s search, inside the anchor box (its faces
/// excluded).
pub const HOME_GRID: usize = 11;

/// A fitted scenario and the numbers that made it.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// The scenario; it passes [`check_workspace`].
    pub scenario: Scenario,
    /// The home [m].
    pub home: Vector3<f64>,
    /// The static tension margin at the home (docs/workspace.md; 1 = every cable at mid
    /// range).
    pub home_margin: f64,
    /// Whether the home was searched ([`best_home`]) rather than given.
    pub home_searched: bool,
    /// The factor on the template's reference amplitudes (one of [`AMPLITUDE_SCALES`]).
    pub amplitude_scale: f64,
    /// The factor on the weight-scaled pulses (one of [`DISTURBANCE_FACTORS`]): the
    /// scenario's `disturbance_scale` is the template's times `weight_ratio` times this.
    pub disturbance_factor: f64,
    /// The weight ratio w (module text).
    pub weight_ratio: f64,
    /// The size ratio L, at most 1 (module text).
    pub size_ratio: f64,
    /// ASTC+FF's RMS |e_pos| on the fitted scenario [m].
    pub rms_e_pos: f64,
    /// ASTC+FF's RMS |e_rot| on the fitted scenario [rad].
    pub rms_e_rot: f64,
    /// The plant's principal inertia over the template's, per axis: the pulses' torques
    /// are scaled by it (module text).
    pub inertia_ratio: [f64; 3],
    /// The length the tracking is judged against [m] (module text, test 3; infinite for a
    /// template without translation, whose tracking is not judged).
    pub amplitude: f64,
}

impl Fit {
    /// RMS |e_pos| over [`Fit::amplitude`].
    pub fn relative_error(&self) -> f64 {
        self.rms_e_pos / self.amplitude
    }
}

/// Why no scenario could be fitted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FitError {
    /// The nominal model's geometry differs from the plant's.
    #[error("the nominal model must have the plant's geometry (the kinematics are known exactly; only the dynamic parameters are uncertain)")]
    Geometry,
    /// No grid point of the anchor box holds the platform at rest.
    #[error("no point of the search box ({HOME_GRID}³ grid, zero orientation; the anchor box, reaching below the anchors for a suspended robot) holds the platform at rest with tensions within [{tension_min}, {tension_max}] N: check the tension limits and the mass (`cdpr workspace` maps it)")]
    NoStaticPose {
        /// The robot's lowest tension [N].
        tension_min: f64,
        /// The robot's highest tension [N].
        tension_max: f64,
    },
    /// The given home does not hold the platform at rest.
    #[error("the home ({:.3}, {:.3}, {:.3}) m does not hold the platform at rest with tensions within the limits; choose a point inside the workspace (`cdpr workspace` maps it) or leave the home out to search it", home[0], home[1], home[2])]
    HomeInfeasible {
        /// The home given [m].
        home: Vector3<f64>,
    },
    /// Not even the reference held still at home, without pulses, passes the workspace
    /// check.
    #[error("even with the reference held at home and no pulses the workspace check fails: {0}")]
    NoReference(Box<WorkspaceViolation>),
    /// Every candidate that passed the workspace check lost the closed loop or tracked
    /// worse than [`TRACKING_LIMIT`].
    #[error("no reference and pulses about the home both pass the workspace check and keep the closed loop from diverging with ASTC+FF tracking within {TRACKING_LIMIT} of the amplitude in position and {ROTATION_TRACKING_LIMIT} of the template's rotation amplitude in orientation; the last one that passed the check: amplitudes x {amplitude_scale}, pulses x {disturbance_factor} of the weight-scaled: {why}")]
    DoesNotHold {
        /// The factor on the template's amplitudes of that candidate.
        amplitude_scale: f64,
        /// The factor on its weight-scaled pulses.
        disturbance_factor: f64,
        /// Why the closed loop did not hold or track on it.
        why: HoldError,
    },
}

/// Why the closed loop does not hold ([`holds`]) or track ([`tracks`]) on a scenario.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HoldError {
    /// The run of `law` failed.
    #[error("{law}: {message}")]
    Failed {
        /// The law.
        law: Law,
        /// The run's error.
        message: String,
    },
    /// `law` commanded infeasible wrenches.
    #[error("{law} commanded {count} infeasible wrenches")]
    Infeasible {
        /// The law.
        law: Law,
        /// How many samples.
        count: usize,
    },
    /// `law` had its demanded wrench saturated on too many consecutive samples.
    #[error("{law} saturated its demanded wrench on {run} consecutive samples (RMS |e_pos| {:.3} mm)", .rms_e_pos * 1e3)]
    Saturated {
        /// The law.
        law: Law,
        /// The longest run of saturated samples.
        run: usize,
        /// Its RMS |e_pos| [m].
        rms_e_pos: f64,
    },
    /// ASTC+FF's RMS error in `what` is NaN or above `limit` times the amplitude.
    #[error("ASTC+FF tracks at {:.3} m{unit} RMS |{error}|, {:.2e} of the {about} {amplitude:.3} {unit} (at most {limit:e})", .rms * 1e3, .rms / .amplitude, unit = .what.unit(), error = .what.error(), about = .what.about())]
    Tracking {
        /// Position or orientation.
        what: Tracked,
        /// The RMS error [m or rad].
        rms: f64,
        /// The limit, relative to the amplitude.
        limit: f64,
        /// The amplitude [m or rad].
        amplitude: f64,
    },
}

/// What [`tracks`] judges: the position or the orientation error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tracked {
    /// |e_pos| [m] against the largest translation amplitude.
    Position,
    /// |e_rot| [rad] against the template's rotation amplitude.
    Rotation,
}

impl Tracked {
    /// The error's name.
    pub fn error(self) -> &'static str {
        match self {
            Tracked::Position => "e_pos",
            Tracked::Rotation => "e_rot",
        }
    }

    /// Its unit.
    pub fn unit(self) -> &'static str {
        match self {
            Tracked::Position => "m",
            Tracked::Rotation => "rad",
        }
    }

    /// The amplitude it is judged against.
    pub fn about(self) -> &'static str {
        match self {
            Tracked::Position => "amplitude",
            Tracked::Rotation => "template's rotation amplitude",
        }
    }
}

/// Does the closed loop hold on `s`? ASTC+FF and ASTC (whatever `s.laws` lists) run the
/// scenario; it fails when a run fails, commands an infeasible wrench on some sample, or
/// has its demanded wrench saturated to the cables' limits on
/// [`INFEASIBLE_RUN_WARNING`] or more consecutive samples (docs/divergence.md §4). The
/// error says which law and what happened. Returns ASTC+FF's RMS |e_pos| [m] and RMS
/// |e_rot| [rad].
pub fn holds(s: &Scenario) -> Result<(f64, f64), HoldError> {
    let mut rms = (f64::NAN, f64::NAN);
    for law in [Law::AstcFf, Law::Astc] {
        let mut acc = MetricsAccumulator::new(s.plant.cables());
        simulate_into(s, law, RunOptions::default(), &mut acc, &mut |_, _| {}).map_err(|e| {
            HoldError::Failed {
                law,
                message: e.to_string(),
            }
        })?;
        let m = acc.finish();
        if m.infeasible_steps > 0 {
            return Err(HoldError::Infeasible {
                law,
                count: m.infeasible_steps,
            });
        }
        if m.longest_saturated_run >= INFEASIBLE_RUN_WARNING as usize {
            return Err(HoldError::Saturated {
                law,
                run: m.longest_saturated_run,
                rms_e_pos: m.rms_e_pos,
            });
        }
        if law == Law::AstcFf {
            rms = (m.rms_e_pos, m.rms_e_rot);
        }
    }
    Ok(rms)
}

/// Does ASTC+FF track on `s`, holding ([`holds`]) with an RMS |e_pos| of at most
/// [`TRACKING_LIMIT`] times `amplitude` [m] and an RMS |e_rot| of at most
/// [`ROTATION_TRACKING_LIMIT`] times `rotation` [rad]? Returns those RMS errors [m, rad].
pub fn tracks(s: &Scenario, amplitude: f64, rotation: f64) -> Result<(f64, f64), HoldError> {
    let (pos, rot) = holds(s)?;
    tracked(Tracked::Position, pos, TRACKING_LIMIT, amplitude)?;
    tracked(Tracked::Rotation, rot, ROTATION_TRACKING_LIMIT, rotation)?;
    Ok((pos, rot))
}

/// [`HoldError::Tracking`] when the RMS error `rms` of `what` is NaN or above `limit` times
/// the amplitude `amplitude` (the same unit).
fn tracked(what: Tracked, rms: f64, limit: f64, amplitude: f64) -> Result<(), HoldError> {
    if rms.is_nan() || rms > limit * amplitude {
        return Err(HoldError::Tracking {
            what,
            rms,
            limit,
            amplitude,
        });
    }
    Ok(())
}

/// The grid point of the largest static tension margin in `robot`'s [`search_box`] at zero
/// orientation ([`HOME_GRID`] points per axis, the box's faces excluded), with that margin;
/// `None` when no grid point is feasible.
pub fn best_home(robot: &Robot) -> Option<(Vector3<f64>, f64)> {
    let b = search_box(robot);
    let axis = |k: usize| {
        let mut v = linspace(b[k][0], b[k][1], HOME_GRID + 2);
        v.pop();
        v.remove(0);
        v
    };
    let (xs, ys, zs) = (axis(0), axis(1), axis(2));
    let mut ev = Evaluator::new(robot);
    let mut best: Option<(Vector3<f64>, f64)> = None;
    for &z in &zs {
        for &y in &ys {
            for &x in &xs {
                let e = ev.evaluate(&Vector6::new(x, y, z, 0.0, 0.0, 0.0));
                if e.feasible && e.margin.is_finite() && best.is_none_or(|(_, m)| e.margin > m) {
                    best = Some((Vector3::new(x, y, z), e.margin));
                }
            }
        }
    }
    best
}

/// The size of a robot: the largest extent of its anchor box [m].
pub fn size(robot: &Robot) -> f64 {
    anchor_box(robot)
        .iter()
        .map(|[lo, hi]| hi - lo)
        .fold(0.0, f64::max)
}

/// Where [`best_home`] searches: the anchor box; for a suspended robot, whose anchors lie in
/// a thin layer (less than a quarter of the box's width deep), the box reaches down from its
/// top by half its width, so that the platform can hang below the anchors.
pub fn search_box(robot: &Robot) -> [[f64; 2]; 3] {
    let mut b = anchor_box(robot);
    let width = (b[0][1] - b[0][0]).max(b[1][1] - b[1][0]);
    if b[2][1] - b[2][0] < 0.25 * width {
        b[2][0] = b[2][1] - 0.5 * width;
    }
    b
}

/// The home: `home` when given (it must be feasible), else [`best_home`]; with its margin
/// and whether it was searched.
fn fit_home(
    plant: &Robot,
    home: Option<Vector3<f64>>,
) -> Result<(Vector3<f64>, f64, bool), FitError> {
    Ok(match home {
        Some(h) => {
            let e = Evaluator::new(plant).evaluate(&Vector6::new(h[0], h[1], h[2], 0., 0., 0.));
            if !e.feasible {
                return Err(FitError::HomeInfeasible { home: h });
            }
            (h, e.margin, false)
        }
        None => {
            let (h, m) = best_home(plant).ok_or(FitError::NoStaticPose {
                tension_min: plant.tension_min,
                tension_max: plant.tension_max,
            })?;
            (h, m, true)
        }
    })
}

/// `template` on `plant` and `nominal`, named `name`, about `home`: the pulses' torques
/// scaled by the inertia ratios (relative to the weight ratio), the gains in acceleration
/// units, the noise and the boundary layer of the translations scaled to the robot's size;
/// returns it with the size ratio (at most 1).
fn moved_to(
    template: &Scenario,
    plant: Robot,
    nominal: Robot,
    name: &str,
    home: &Vector3<f64>,
    inertia_ratio: &[f64; 3],
    weight_ratio: f64,
) -> (Scenario, f64) {
    let mut s = template.clone();
    s.name = name.to_string();
    s.source = None;
    s.plant = plant;
    s.nominal = nominal;
    s.initial_pose = None;
    s.initial_pose_dot = None;
    s.payload = None;
    // torques in the template's angular accelerations: disturbance_scale carries w
    for p in &mut s.disturbance.pulses {
        for (k, r) in inertia_ratio.iter().enumerate() {
            let f = r / weight_ratio;
            if f != 1.0 {
                p.wrench[3 + k] *= f;
            }
        }
    }
    for (k, axis) in s.reference.axes.iter_mut().enumerate() {
        axis.offset = if k < 3 { home[k] } else { 0.0 };
    }
    s.gains = template
        .gains
        .in_units(GainUnits::Acceleration, &Inertial::of(&template.nominal));
    // a larger robot keeps the template's lengths: its motion is at most the template's
    let size_ratio = (size(&s.plant) / size(&template.plant)).min(1.0);
    if let Some(n) = &mut s.noise {
        for k in 0..3 {
            n.pose_std[k] *= size_ratio;
            n.pose_dot_std[k] *= size_ratio;
        }
    }
    for k in 0..3 {
        s.gains.astc.mu[k] *= size_ratio;
    }
    (s, size_ratio)
}

/// The (amplitude, disturbance) factors to try, in order (module text); a template without
/// motion or without pulses has one value of a or of d.
fn candidates(template: &Scenario) -> Vec<(f64, f64)> {
    let amplitudes: &[f64] = if template.reference.scale == 0.0 {
        &[1.0]
    } else {
        &AMPLITUDE_SCALES
    };
    let pulses = template.disturbance.scale != 0.0 && !template.disturbance.pulses.is_empty();
    let mut candidates: Vec<(f64, f64)> = Vec::new();
    if pulses {
        for &a in amplitudes {
            for &d in DISTURBANCE_FACTORS.iter().filter(|d| **d > 0.0) {
                candidates.push((a, d));
            }
        }
    }
    candidates.extend(
        amplitudes
            .iter()
            .map(|&a| (a, if pulses { 0.0 } else { 1.0 })),
    );
    candidates
}

/// Fit `template` to the robot `plant` with the controller's model `nominal` (module text):
/// about `home` when given, else about [`best_home`]. The scenario is named `name`.
pub fn fit(
    template: &Scenario,
    plant: Robot,
    nominal: Robot,
    home: Option<Vector3<f64>>,
    name: &str,
) -> Result<Fit, FitError> {
    if plant.world_anchors != nominal.world_anchors
        || plant.platform_anchors != nominal.platform_anchors
    {
        return Err(FitError::Geometry);
    }
    let (home, home_margin, home_searched) = fit_home(&plant, home)?;
    let weight = |r: &Robot| r.mass * r.gravity;
    let weight_ratio = weight(&plant) / weight(&template.plant);
    let inertia_ratio: [f64; 3] =
        std::array::from_fn(|k| plant.inertia[(k, k)] / template.plant.inertia[(k, k)]);
    let (mut s, size_ratio) = moved_to(
        template,
        plant,
        nominal,
        name,
        &home,
        &inertia_ratio,
        weight_ratio,
    );
    // a reference held still is judged against the smallest amplitude tried
    let smallest = AMPLITUDE_SCALES
        .iter()
        .copied()
        .filter(|a| *a > 0.0)
        .fold(f64::INFINITY, f64::min);
    let still = Trajectory {
        scale: template.reference.scale * smallest,
        ..template.reference.clone()
    };
    let mut violation = None;
    let mut lost = None;
    for (a, d) in candidates(template) {
        s.reference.scale = template.reference.scale * a;
        s.disturbance.scale = template.disturbance.scale * weight_ratio * d;
        if let Err(v) = check_workspace(&s) {
            violation = Some(v);
            continue;
        }
        let mut amplitude = translation_amplitude(&s.reference);
        if amplitude == 0.0 {
            amplitude = translation_amplitude(&still);
        }
        if amplitude == 0.0 {
            // a template without translation: nothing to judge the tracking against
            amplitude = f64::INFINITY;
        }
        // a template without rotation: its rotation is not judged
        let rotation = match rotation_amplitude(&template.reference) {
            r if r > 0.0 => r,
            _ => f64::INFINITY,
        };
        let (rms_e_pos, rms_e_rot) = match tracks(&s, amplitude, rotation) {
            Ok(r) => r,
            Err(why) => {
                lost = Some(FitError::DoesNotHold {
                    amplitude_scale: a,
                    disturbance_factor: d,
                    why,
                });
                continue;
            }
        };
        s.description = format!(
            "{} fitted to robot '{}': about ({:.3}, {:.3}, {:.3}) m, amplitudes x {a}, disturbance_scale {:.4}",
            template.name, s.plant.name, home[0], home[1], home[2], s.disturbance.scale
        );
        return Ok(Fit {
            scenario: s,
            home,
            home_margin,
            home_searched,
            amplitude_scale: a,
            disturbance_factor: d,
            weight_ratio,
            size_ratio,
            rms_e_pos,
            rms_e_rot,
            inertia_ratio,
            amplitude,
        });
    }
    Err(match lost {
        Some(e) => e,
        None => FitError::NoReference(violation.expect("a candidate was checked")),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn a_loop_that_tracks_too_coarsely_says_by_how_much() {
        assert_eq!(tracked(Tracked::Position, 1e-3, 1.5e-3, 1.0), Ok(()));
        let e = tracked(Tracked::Position, 2e-3, 1.5e-3, 1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "ASTC+FF tracks at 2.000 mm RMS |e_pos|, 2.00e-3 of the amplitude 1.000 m (at most 1.5e-3)"
        );
        let e = tracked(Tracked::Rotation, f64::NAN, 1e-2, 0.1).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("ASTC+FF tracks at NaN mrad RMS |e_rot|, NaN of the template's rotation amplitude 0.100 rad"),
            "{e}"
        );
    }

    fn paper() -> Scenario {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        Scenario::load(&root.join("scenarios/paper.toml")).unwrap()
    }

    #[test]
    fn the_paper_robot_fitted_to_the_paper_scenario_keeps_its_numbers_but_the_home() {
        let t = paper();
        let f = fit(&t, t.plant.clone(), t.nominal.clone(), None, "again").unwrap();
        assert_eq!(f.weight_ratio, 1.0);
        assert_eq!(f.scenario.gains, t.gains);
        assert_eq!(f.scenario.disturbance, t.disturbance);
        assert!(f.home_searched && f.home_margin > 0.0 && f.home_margin <= 1.0);
        assert!(check_workspace(&f.scenario).is_ok());
        // the search lands on the paper's own home, where the paper's study fits as it is
        assert_eq!(f.home, Vector3::new(0.0, 0.0, 5.5));
        assert_eq!((f.amplitude_scale, f.disturbance_factor), (1.0, 1.0));
        assert_eq!(f.scenario.reference, t.reference);
        // a home given: the reference moves about it
        let home = Vector3::new(0.5, -0.5, 5.0);
        let f = fit(&t, t.plant.clone(), t.nominal.clone(), Some(home), "again").unwrap();
        assert!(!f.home_searched);
        let offsets: Vec<f64> = f.scenario.reference.axes.iter().map(|a| a.offset).collect();
        assert_eq!(offsets, [0.5, -0.5, 5.0, 0.0, 0.0, 0.0]);
        assert!(check_workspace(&f.scenario).is_ok());
        assert!(holds(&f.scenario).is_ok());
    }

    #[test]
    fn the_home_is_the_grid_point_of_largest_margin() {
        let t = paper();
        let (home, margin) = best_home(&t.plant).unwrap();
        let mut ev = Evaluator::new(&t.plant);
        let at = |x: f64, y: f64, z: f64| Vector6::new(x, y, z, 0.0, 0.0, 0.0);
        assert_eq!(ev.evaluate(&at(home[0], home[1], home[2])).margin, margin);
        // no grid point does better: every one of them, from the box's own bounds
        let b = search_box(&t.plant);
        let step = |k: usize, i: usize| {
            b[k][0] + (b[k][1] - b[k][0]) * (i + 1) as f64 / (HOME_GRID + 1) as f64
        };
        let mut seen = 0;
        for i in 0..HOME_GRID {
            for j in 0..HOME_GRID {
                for k in 0..HOME_GRID {
                    let e = ev.evaluate(&at(step(0, i), step(1, j), step(2, k)));
                    assert!(!e.feasible || e.margin <= margin, "{e:?} vs {margin}");
                    seen += usize::from(e.feasible);
                }
            }
        }
        assert!(seen > 100, "{seen} feasible grid points");
    }

    #[test]
    fn without_motion_or_pulses_the_template_keeps_its_single_value() {
        let mut t = paper();
        t.disturbance.scale = 0.0;
        let f = fit(&t, t.plant.clone(), t.nominal.clone(), None, "calm").unwrap();
        assert_eq!((f.amplitude_scale, f.disturbance_factor), (1.0, 1.0));
        assert_eq!(f.scenario.disturbance.scale, 0.0);
        t.reference.scale = 0.0;
        let f = fit(&t, t.plant.clone(), t.nominal.clone(), None, "still").unwrap();
        assert_eq!(f.scenario.reference.scale, 0.0);
    }

    #[test]
    fn bad_homes_and_mismatched_models_are_refused() {
        let t = paper();
        let far = Vector3::new(100.0, 0.0, 5.5);
        let e = fit(&t, t.plant.clone(), t.nominal.clone(), Some(far), "x").unwrap_err();
        assert_eq!(e, FitError::HomeInfeasible { home: far });
        assert!(e.to_string().contains("(100.000, 0.000, 5.500) m"), "{e}");
        let mut other = t.nominal.clone();
        other.world_anchors[0][0] += 0.1;
        assert_eq!(
            fit(&t, t.plant.clone(), other, None, "x").unwrap_err(),
            FitError::Geometry
        );
        let mut weak = t.plant.clone();
        weak.tension_max = weak.tension_min + 1.0;
        let nominal = Robot {
            tension_max: weak.tension_max,
            ..t.nominal.clone()
        };
        assert!(matches!(
            fit(&t, weak, nominal, None, "x").unwrap_err(),
            FitError::NoStaticPose { .. }
        ));
    }
}
