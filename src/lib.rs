//! # cdpr: robust control of cable-driven parallel robots
//!
//! A library for redundant cable robots (6 DoF, m >= 6 cables) described in a TOML file:
//! kinematics, rigid-body dynamics, tension distribution, the adaptive super-twisting
//! controller with feedforward (ASTC+FF) of Schenk, Bülthoff and Masone (ICSTCC 2015) and
//! its baseline, the adaptive terminal sliding-mode controller (ATSMC), a native closed-loop
//! simulator and the metrics and report of the paper's study.
//!
//! The physics and control know nothing of FMI: the FMUs under `fmu/` wrap these types.
//!
//! Modules, bottom to top: [`robot`] (description), [`kinematics`], [`dynamics`],
//! [`tension`], [`control`], [`reference`], [`plant`], [`scenario`], [`sim`], [`metrics`],
//! [`report`], [`plot`], [`study`].

#![warn(missing_docs)]
// Parallel arrays indexed by axis or cable read clearer with an index.
#![allow(clippy::needless_range_loop)]

/// The linear-algebra crate of the public API (re-exported so that users share its version).
pub use nalgebra;

pub mod claims;
pub mod control;
pub mod dynamics;
pub mod kinematics;
pub mod metrics;
pub mod plant;
pub mod plot;
pub mod reference;
pub mod report;
pub mod robot;
pub mod scenario;
pub mod sim;
pub mod study;
pub mod tension;
