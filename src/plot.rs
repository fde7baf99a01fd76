//! PNG figures (plotters, bitmap backend): a figure is a grid of panels, each with line
//! series over time. Long series are reduced to a min/max envelope per pixel column, so
//! chattering stays visible and drawing stays fast.
//!
//! Text needs a TrueType font: DejaVu Sans, looked up in the usual system folders (Debian
//! package `fonts-dejavu-core`) or at the path in the `CDPR_FONT` environment variable.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::prelude::*;
use plotters::style::FontStyle;

/// One line of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// x values (time [s]).
    pub x: Vec<f64>,
    /// y values.
    pub y: Vec<f64>,
}

/// One panel: title, axis labels, lines.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    /// Title above the panel.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label (with units).
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// Fixed y range; None = fit the data.
    pub y_range: Option<(f64, f64)>,
    /// Show the legend.
    pub legend: bool,
}

impl Panel {
    /// A panel with a legend, its y range fitted to the data.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        series: Vec<Series>,
    ) -> Panel {
        Panel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series,
            y_range: None,
            legend: true,
        }
    }
}

/// Errors of figure drawing.
#[derive(Debug, Clone, thiserror::Error)]
pub enum PlotError {
    /// No usable font was found.
    #[error("no TrueType font for the figure text: install the Debian package fonts-dejavu-core or set CDPR_FONT to a .ttf file (looked in: {0})")]
    NoFont(String),
    /// The drawing backend failed.
    #[error("drawing {path}: {message}")]
    Draw {
        /// Output file.
        path: PathBuf,
        /// Backend message.
        message: String,
    },
}

const FONT_CANDIDATES: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/local/share/fonts/DejaVuSans.ttf",
];

static FONT: OnceLock<Result<(), PlotError>> = OnceLock::new();

/// Register the font once per process.
pub(crate) fn ensure_font() -> Result<(), PlotError> {
    FONT.get_or_init(|| {
        let mut tried = Vec::new();
        let env = std::env::var("CDPR_FONT").ok();
        for path in env.iter().map(|s| s.as_str()).chain(FONT_CANDIDATES) {
            tried.push(path.to_string());
            if let Ok(bytes) = std::fs::read(path) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok() {
                    return Ok(());
                }
            }
        }
        Err(PlotError::NoFont(tried.join(", ")))
    })
    .clone()
}

/// Line colours, one per series index (x, y, z, φ, θ, ψ, then cables).
pub fn color(i: usize) -> RGBColor {
    const C: [RGBColor; 10] = [
        RGBColor(0, 114, 189),
        RGBColor(217, 83, 25),
        RGBColor(237, 177, 32),
        RGBColor(126, 47, 142),
        RGBColor(119, 172, 48),
        RGBColor(77, 190, 238),
        RGBColor(162, 20, 47),
        RGBColor(80, 80, 80),
        RGBColor(255, 0, 255),
        RGBColor(0, 160, 120),
    ];
    C[i % C.len()]
}

/// Reduce a series to at most ~2 points per bucket (min and max), `buckets` buckets.
fn envelope(x: &[f64], y: &[f64], buckets: usize) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    if n <= 2 * buckets {
        return x.iter().zip(y).map(|(a, b)| (*a, *b)).collect();
    }
    let mut out = Vec::with_capacity(2 * buckets + 2);
    let per = n as f64 / buckets as f64;
    for b in 0..buckets {
        let lo = (b as f64 * per) as usize;
        let hi = (((b + 1) as f64 * per) as usize).min(n);
        if lo >= hi {
            continue;
        }
        let (mut imin, mut imax) = (lo, lo);
        for i in lo..hi {
            if y[i] < y[imin] {
                imin = i;
            }
            if y[i] > y[imax] {
                imax = i;
            }
        }
        let (a, c) = if imin <= imax {
            (imin, imax)
        } else {
            (imax, imin)
        };
        out.push((x[a], y[a]));
        if c != a {
            out.push((x[c], y[c]));
        }
    }
    out
}

/// Draw `panels` in a grid of `cols` columns into a PNG of `width` × `height` pixels.
pub fn figure(
    path: &Path,
    title: &str,
    panels: &[Panel],
    cols: usize,
    width: u32,
    height: u32,
) -> Result<(), PlotError> {
    ensure_font()?;
    let err = |e: &dyn std::fmt::Display| PlotError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let root = root
        .titled(title, ("sans-serif", 26))
        .map_err(|e| err(&e))?;
    let rows = panels.len().div_ceil(cols.max(1));
    let areas = root.split_evenly((rows, cols.max(1)));
    for (panel, area) in panels.iter().zip(areas.iter()) {
        draw_panel(panel, area, width / cols.max(1) as u32).map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// An error of the bitmap drawing area.
type DrawError = DrawingAreaErrorKind<<BitMapBackend<'static> as DrawingBackend>::ErrorType>;

fn draw_panel(
    panel: &Panel,
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    px: u32,
) -> Result<(), DrawError> {
    let buckets = (px as usize).max(100);
    let data: Vec<Vec<(f64, f64)>> = panel
        .series
        .iter()
        .map(|s| envelope(&s.x, &s.y, buckets))
        .collect();
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for d in &data {
        for (x, y) in d {
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(*x);
                x1 = x1.max(*x);
                y0 = y0.min(*y);
                y1 = y1.max(*y);
            }
        }
    }
    if !x0.is_finite() {
        (x0, x1, y0, y1) = (0.0, 1.0, -1.0, 1.0);
    }
    if let Some((a, b)) = panel.y_range {
        (y0, y1) = (a, b);
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    let pad = if y1 > y0 {
        0.05 * (y1 - y0)
    } else {
        1e-12f64.max(y0.abs() * 0.05) + 1e-12
    };
    let (y0, y1) = (y0 - pad, y1 + pad);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .label_style(("sans-serif", 13))
        .y_label_formatter(&|v| format_tick(*v))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for (i, (s, d)) in panel.series.iter().zip(data).enumerate() {
        let c = color(i);
        let drawn = chart.draw_series(LineSeries::new(d, c.stroke_width(1)))?;
        if panel.legend {
            drawn.label(s.label.as_str()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
            });
        }
    }
    if panel.legend {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(RGBColor(180, 180, 180))
            .label_font(("sans-serif", 12))
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
    }
    Ok(())
}

fn format_tick(v: f64) -> String {
    let a = v.abs();
    if a < 1e-12 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.1e}")
    } else if a < 1.0 {
        format!("{v:.4}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    } else {
        format!("{v:.1}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    }
}
