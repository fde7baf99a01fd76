//! Workspace maps (`cdpr workspace`): the static wrench-feasible workspace of a robot on a
//! grid at a fixed orientation, its tension margin ([`crate::workspace`]) at every point,
//! computed in parallel (rayon); a 3-D point set and three plane slices through a point,
//! written as CSV and drawn as PNG heat maps (docs/workspace.md).

use std::io::Write;
use std::path::Path;

use nalgebra::Vector6;
use plotters::prelude::*;
use rayon::prelude::*;
use serde::Serialize;

use crate::plot::PlotError;
use crate::robot::Robot;
use crate::workspace::{linspace, Evaluator, PoseEvaluation};

/// One evaluated grid point.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct MapPoint {
    /// Position [m].
    pub position: [f64; 3],
    /// What the core found there.
    pub eval: PoseEvaluation,
}

/// Evaluate `robot` at every position of `positions`, orientation `orientation`
/// (φ, θ, ψ [rad]), in parallel; the result is in the order of `positions`.
pub fn evaluate_points(
    robot: &Robot,
    orientation: [f64; 3],
    positions: &[[f64; 3]],
) -> Vec<MapPoint> {
    positions
        .par_iter()
        .map_init(
            || Evaluator::new(robot),
            |ev, p| {
                let pose = Vector6::new(
                    p[0],
                    p[1],
                    p[2],
                    orientation[0],
                    orientation[1],
                    orientation[2],
                );
                MapPoint {
                    position: *p,
                    eval: ev.evaluate(&pose),
                }
            },
        )
        .collect()
}

/// The positions of a box grid, `n` points per axis over `bounds` ([lo, hi] per axis), x
/// fastest.
pub fn box_grid(bounds: &[[f64; 2]; 3], n: usize) -> Vec<[f64; 3]> {
    let (xs, ys, zs) = (
        linspace(bounds[0][0], bounds[0][1], n),
        linspace(bounds[1][0], bounds[1][1], n),
        linspace(bounds[2][0], bounds[2][1], n),
    );
    let mut out = Vec::with_capacity(n * n * n);
    for z in &zs {
        for y in &ys {
            for x in &xs {
                out.push([*x, *y, *z]);
            }
        }
    }
    out
}

/// A plane slice through a point: the two axes it spans (0 x, 1 y, 2 z).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plane {
    /// Horizontal plane z = const.
    Xy,
    /// Vertical plane y = const.
    Xz,
    /// Vertical plane x = const.
    Yz,
}

impl Plane {
    /// All three planes.
    pub const ALL: [Plane; 3] = [Plane::Xy, Plane::Xz, Plane::Yz];
    /// The two spanned axes.
    pub fn axes(self) -> (usize, usize) {
        match self {
            Plane::Xy => (0, 1),
            Plane::Xz => (0, 2),
            Plane::Yz => (1, 2),
        }
    }
    /// Short name ("xy", "xz", "yz").
    pub fn name(self) -> &'static str {
        match self {
            Plane::Xy => "xy",
            Plane::Xz => "xz",
            Plane::Yz => "yz",
        }
    }
}

/// The positions of a slice: `n` × `n` points over `bounds` in the plane's axes, the third
/// coordinate that of `at`; first axis fastest.
pub fn slice_grid(bounds: &[[f64; 2]; 3], n: usize, plane: Plane, at: [f64; 3]) -> Vec<[f64; 3]> {
    let (a, b) = plane.axes();
    let us = linspace(bounds[a][0], bounds[a][1], n);
    let vs = linspace(bounds[b][0], bounds[b][1], n);
    let mut out = Vec::with_capacity(n * n);
    for v in &vs {
        for u in &us {
            let mut p = at;
            p[a] = *u;
            p[b] = *v;
            out.push(p);
        }
    }
    out
}

/// Write points as CSV: `plane` (or empty), x, y, z, φ, θ, ψ, feasible (0/1), margin,
/// tension_status (the solver's status name, `kinematics` when the pose is singular).
pub fn write_csv(
    path: &Path,
    orientation: [f64; 3],
    sets: &[(&str, &[MapPoint])],
) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(
        f,
        "plane,x,y,z,phi,theta,psi,feasible,margin,tension_status"
    )?;
    for (plane, pts) in sets {
        for p in pts.iter() {
            writeln!(
                f,
                "{plane},{},{},{},{},{},{},{},{},{}",
                p.position[0],
                p.position[1],
                p.position[2],
                orientation[0],
                orientation[1],
                orientation[2],
                u8::from(p.eval.feasible),
                p.eval.margin,
                p.eval.status.map_or("kinematics", |s| s.name())
            )?;
        }
    }
    f.flush()
}

/// Colour of a feasible point's margin in [0, 1]: dark blue (border) → yellow (deep inside).
pub fn margin_color(margin: f64) -> RGBColor {
    const STOPS: [(f64, [f64; 3]); 4] = [
        (0.0, [68.0, 1.0, 84.0]),
        (0.33, [49.0, 104.0, 142.0]),
        (0.66, [53.0, 183.0, 121.0]),
        (1.0, [253.0, 231.0, 37.0]),
    ];
    let m = if margin.is_finite() {
        margin.clamp(0.0, 1.0)
    } else {
        0.0
    };
    for w in STOPS.windows(2) {
        let ((a, ca), (b, cb)) = (w[0], w[1]);
        if m <= b {
            let s = (m - a) / (b - a);
            let c = |k: usize| (ca[k] + s * (cb[k] - ca[k])).round() as u8;
            return RGBColor(c(0), c(1), c(2));
        }
    }
    RGBColor(253, 231, 37)
}

/// Grey of the infeasible points.
const INFEASIBLE: RGBColor = RGBColor(215, 215, 215);

/// Draw the slices (one panel each, `n` × `n` cells over `bounds`) into a PNG: the colour is
/// the margin of feasible points scaled to the largest margin found, grey is infeasible.
pub fn draw_slices(
    path: &Path,
    title: &str,
    bounds: &[[f64; 2]; 3],
    n: usize,
    slices: &[(Plane, f64, &[MapPoint])],
) -> Result<(), PlotError> {
    crate::plot::ensure_font()?;
    let err = |e: &dyn std::fmt::Display| PlotError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let top = slices
        .iter()
        .flat_map(|s| s.2.iter())
        .filter(|p| p.eval.feasible && p.eval.margin.is_finite())
        .map(|p| p.eval.margin)
        .fold(0.0f64, f64::max);
    let scale = if top > 0.0 { top } else { 1.0 };
    let width = 520 * slices.len().max(1) as u32;
    let root = BitMapBackend::new(path, (width, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let root = root
        .titled(title, ("sans-serif", 22))
        .map_err(|e| err(&e))?;
    let (main, bar) = root.split_vertically(480);
    let areas = main.split_evenly((1, slices.len().max(1)));
    let names = ["x [m]", "y [m]", "z [m]"];
    for ((plane, level, pts), area) in slices.iter().zip(areas.iter()) {
        let (a, b) = plane.axes();
        let c = 3 - a - b;
        let (du, dv) = cell(bounds[a], n, bounds[b]);
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!("{} slice, {} = {level:.3} m", plane.name(), &names[c][..1]),
                ("sans-serif", 16),
            )
            .margin(8)
            .x_label_area_size(34)
            .y_label_area_size(46)
            .build_cartesian_2d(
                bounds[a][0] - du..bounds[a][1] + du,
                bounds[b][0] - dv..bounds[b][1] + dv,
            )
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(names[a])
            .y_desc(names[b])
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(|e| err(&e))?;
        chart
            .draw_series(pts.iter().map(|p| {
                let (u, v) = (p.position[a], p.position[b]);
                let colour = if p.eval.feasible {
                    margin_color(p.eval.margin / scale)
                } else {
                    INFEASIBLE
                };
                Rectangle::new([(u - du, v - dv), (u + du, v + dv)], colour.filled())
            }))
            .map_err(|e| err(&e))?;
    }
    // Colour bar.
    let bar = bar.margin(10, 14, 60, 60);
    let (bw, _) = bar.dim_in_pixel();
    let steps = 100;
    for k in 0..steps {
        let x0 = (k * bw / steps) as i32;
        let x1 = ((k + 1) * bw / steps) as i32;
        bar.draw(&Rectangle::new(
            [(x0, 0), (x1, 18)],
            margin_color(k as f64 / (steps - 1) as f64).filled(),
        ))
        .map_err(|e| err(&e))?;
    }
    let label = format!(
        "tension margin: 0 (workspace border) … {top:.3} (deepest point); grey: infeasible"
    );
    bar.draw(&Text::new(label, (0, 24), ("sans-serif", 14)))
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Half sizes of a cell in the two axes of a slice.
fn cell(a: [f64; 2], n: usize, b: [f64; 2]) -> (f64, f64) {
    let half = |r: [f64; 2]| {
        if n > 1 && r[1] > r[0] {
            0.5 * (r[1] - r[0]) / (n - 1) as f64
        } else {
            0.5
        }
    };
    (half(a), half(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_have_the_asked_size_and_range() {
        let b = [[0.0, 1.0], [-1.0, 1.0], [2.0, 4.0]];
        let g = box_grid(&b, 3);
        assert_eq!(g.len(), 27);
        assert_eq!(g[0], [0.0, -1.0, 2.0]);
        assert_eq!(g[1], [0.5, -1.0, 2.0]);
        assert_eq!(g[26], [1.0, 1.0, 4.0]);
        let s = slice_grid(&b, 2, Plane::Xz, [9.0, 0.25, 9.0]);
        assert_eq!(
            s,
            vec![
                [0.0, 0.25, 2.0],
                [1.0, 0.25, 2.0],
                [0.0, 0.25, 4.0],
                [1.0, 0.25, 4.0]
            ]
        );
    }

    #[test]
    fn the_colour_map_runs_from_border_to_inside() {
        assert_eq!(margin_color(0.0), RGBColor(68, 1, 84));
        assert_eq!(margin_color(1.0), RGBColor(253, 231, 37));
        assert_eq!(margin_color(2.0), margin_color(1.0));
        assert_ne!(margin_color(0.5), margin_color(0.6));
    }
}
