//! Panels of line charts: training histories, returns against seconds.

use std::path::Path;

use plotters::prelude::*;

use crate::{PlotError, fonts, plot_err};

/// Colours of [`Series::colour`], by index.
const PALETTE: [RGBColor; 6] = [RED, BLUE, GREEN, MAGENTA, CYAN, BLACK];

/// One line of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    /// The legend text; lines that share a name share one legend entry.
    pub name: String,
    /// The (x, y) points, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Index into a fixed palette (red, blue, green, magenta, cyan, black).
    pub colour: usize,
}

/// One chart of [`line_panels`].
#[derive(Debug, Clone, Default)]
pub struct LinePanel {
    /// The chart's caption.
    pub caption: String,
    /// The x axis' description.
    pub x_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// A horizontal reference line (a threshold), with its legend text.
    pub reference: Option<(String, f64)>,
    /// Shaded bands (an interquartile range, say), drawn under the lines.
    pub bands: Vec<Band>,
}

/// A shaded band of a [`LinePanel`]: between `lo` and `hi` at each `x`,
/// in a light shade of a palette colour (match it to its line's).
#[derive(Debug, Clone, Default)]
pub struct Band {
    /// Index into the palette, as [`Series::colour`].
    pub colour: usize,
    /// (x, lo, hi), in x order.
    pub points: Vec<(f64, f64, f64)>,
}

/// Draws `panels` in a grid of `columns` columns under `title` into the
/// PNG file `path`, each chart scaled to its own data.
pub fn line_panels(
    title: &str,
    panels: &[LinePanel],
    columns: usize,
    path: &Path,
) -> Result<(), PlotError> {
    fonts();
    let columns = columns.clamp(1, panels.len().max(1));
    let rows = panels.len().div_ceil(columns).max(1);
    let size = (500 * columns as u32, 420 * rows as u32 + 30);
    let out = crate::Output::new(path)?;
    let tmp = out.tmp().to_owned();
    let root = BitMapBackend::new(&tmp, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
    let root = root
        .titled(title, ("sans-serif", 18))
        .map_err(|e| plot_err(path, e))?;
    for (panel, area) in panels.iter().zip(root.split_evenly((rows, columns))) {
        draw_panel(panel, &area, path)?;
    }
    root.present().map_err(|e| plot_err(path, e))?;
    drop(root);
    out.commit()
}

/// An axis label that reads at a glance: `2M`, `1.5M`, `250k`, `500`
/// (whole numbers without `.0`), `0.85`. `span` is the axis's range: a
/// fraction gets the places its neighbours need to differ (an axis of a
/// few milliseconds reads `0.0015`, `0.002`, not `0.002`, `0.002`).
fn tick(v: f64, span: f64) -> String {
    let trim = |s: String| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s
        }
    };
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if a >= 1e6 {
        format!("{}M", trim(format!("{:.2}", v / 1e6)))
    } else if a >= 1e4 {
        format!("{}k", trim(format!("{:.1}", v / 1e3)))
    } else if v == v.round() {
        format!("{v:.0}")
    } else {
        // plotters puts at most about 10 labels on an axis, at a step of
        // 1, 2 or 5 times a power of ten: a twentieth of the span is
        // finer than any step it picks.
        let finest = (span.abs() / 20.0).max(f64::MIN_POSITIVE);
        let places = (-finest.log10().floor()).clamp(3.0, 12.0) as usize;
        trim(format!("{v:.places$}"))
    }
}

fn draw_panel<DB: DrawingBackend>(
    panel: &LinePanel,
    area: &DrawingArea<DB, plotters::coord::Shift>,
    path: &Path,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let band_points: Vec<(f64, f64)> = panel
        .bands
        .iter()
        .flat_map(|b| b.points.iter().flat_map(|&(x, lo, hi)| [(x, lo), (x, hi)]))
        .collect();
    let points = || {
        panel
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .chain(band_points.iter())
    };
    let bounds = |f: fn(&(f64, f64)) -> f64, extra: Option<f64>| {
        points()
            .map(f)
            .chain(extra)
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            })
    };
    let (x0, x1) = bounds(|p| p.0, None);
    let (y0, y1) = bounds(|p| p.1, panel.reference.as_ref().map(|r| r.1));
    // No points (bounds still infinite) or a single x: a unit range.
    let (x0, x1) = match (x0 < x1, x0.is_finite()) {
        (true, _) => (x0, x1),
        (false, true) => (x0 - 0.5, x0 + 0.5),
        (false, false) => (0.0, 1.0),
    };
    let (y0, y1) = if y0.is_finite() { (y0, y1) } else { (0.0, 1.0) };
    let pad = ((y1 - y0) * 0.1).max(1e-3);
    let y_axis = (y0 - pad)..(y1 + pad);
    let y_span = y_axis.end - y_axis.start;
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, ("sans-serif", 15))
        .margin(12)
        .x_label_area_size(32)
        .y_label_area_size(56)
        .build_cartesian_2d(x0..x1, y_axis)
        .map_err(|e| plot_err(path, e))?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .x_label_formatter(&|v| tick(*v, x1 - x0))
        .y_label_formatter(&|v| tick(*v, y_span))
        .label_style(("sans-serif", 12))
        .draw()
        .map_err(|e| plot_err(path, e))?;
    for b in &panel.bands {
        let shade = PALETTE[b.colour % PALETTE.len()].mix(0.18);
        let outline: Vec<(f64, f64)> = b
            .points
            .iter()
            .map(|&(x, _, hi)| (x, hi))
            .chain(b.points.iter().rev().map(|&(x, lo, _)| (x, lo)))
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        chart
            .draw_series(std::iter::once(Polygon::new(outline, shade.filled())))
            .map_err(|e| plot_err(path, e))?;
    }
    let mut named = Vec::new();
    for s in &panel.series {
        let colour = PALETTE[s.colour % PALETTE.len()];
        let drawn = chart
            .draw_series(LineSeries::new(
                s.points.iter().copied(),
                colour.stroke_width(2),
            ))
            .map_err(|e| plot_err(path, e))?;
        if !named.contains(&&s.name) {
            named.push(&s.name);
            drawn.label(s.name.as_str()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2))
            });
        }
    }
    if let Some((name, y)) = &panel.reference {
        let grey = RGBColor(120, 120, 120);
        chart
            .draw_series(LineSeries::new([(x0, *y), (x1, *y)], grey.stroke_width(1)))
            .map_err(|e| plot_err(path, e))?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], grey));
    }
    let lines = panel.series.iter().flat_map(|s| s.points.iter().copied());
    let reference = panel
        .reference
        .iter()
        .flat_map(|&(_, y)| [(x0, y), (x1, y)]);
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 12))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(legend_corner(lines.chain(reference), (x0, x1), (y0, y1)))
        .draw()
        .map_err(|e| plot_err(path, e))
}

/// The corner for the legend: the quarter of the chart that the fewest
/// line points fall in, so the legend hides as little as it can (lower
/// right on a tie, where rising curves leave room).
fn legend_corner(
    points: impl Iterator<Item = (f64, f64)>,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> SeriesLabelPosition {
    let (xm, ym) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    // Lower right, upper left, lower left, upper right.
    let mut count = [0usize; 4];
    for (x, y) in points.filter(|p| p.0.is_finite() && p.1.is_finite()) {
        let quarter = match (x >= xm, y >= ym) {
            (true, false) => 0,
            (false, true) => 1,
            (false, false) => 2,
            (true, true) => 3,
        };
        count[quarter] += 1;
    }
    let fewest = (0..4).min_by_key(|&i| count[i]).unwrap_or(0);
    [
        SeriesLabelPosition::LowerRight,
        SeriesLabelPosition::UpperLeft,
        SeriesLabelPosition::LowerLeft,
        SeriesLabelPosition::UpperRight,
    ][fewest]
        .clone()
}

#[cfg(test)]
mod tests {
    use plotters::prelude::SeriesLabelPosition;

    use super::{legend_corner, tick};

    #[test]
    fn the_legend_goes_to_the_emptiest_quarter() {
        let corner =
            |points: &[(f64, f64)]| legend_corner(points.iter().copied(), (0.0, 10.0), (0.0, 10.0));
        // A curve that rises early and stays high leaves the lower right.
        let rising = [(0.0, 0.0), (1.0, 5.0), (2.0, 9.0), (6.0, 9.5), (9.0, 9.8)];
        assert!(matches!(corner(&rising), SeriesLabelPosition::LowerRight));
        // A line along the bottom (a strategy that never moves) and a
        // rising one: the upper right is taken, the upper left is free.
        let mut both = vec![(0.0, 1.0), (3.0, 1.0), (6.0, 1.0), (9.0, 1.0)];
        both.extend([(0.5, 2.0), (2.0, 4.0), (6.0, 8.0), (8.0, 9.0), (9.5, 9.5)]);
        assert!(matches!(corner(&both), SeriesLabelPosition::UpperLeft));
    }

    #[test]
    fn ticks_read_as_millions_thousands_and_whole_numbers() {
        let cases = [
            (5_000_000.0, "5M"),
            (1_500_000.0, "1.5M"),
            (250_000.0, "250k"),
            (12_500.0, "12.5k"),
            (500.0, "500"),
            (-200.0, "-200"),
            (0.85, "0.85"),
            (-0.0, "0"),
        ];
        for (v, want) in cases {
            assert_eq!(tick(v, 1.0), want, "{v}");
        }
    }

    #[test]
    fn neighbouring_ticks_of_a_narrow_axis_differ() {
        // The CartPole panel of reproduce-paper's control figure: seconds
        // from 0.0007 to 0.005, labelled every 0.0005.
        let labels: Vec<String> = (1..=10).map(|k| tick(k as f64 * 5e-4, 0.0043)).collect();
        assert_eq!(labels[..4], ["0.0005", "0.001", "0.0015", "0.002"]);
        let distinct: std::collections::HashSet<_> = labels.iter().collect();
        assert_eq!(distinct.len(), labels.len(), "{labels:?}");
        // A wide axis keeps its short labels.
        assert_eq!(tick(0.85, 1.0), "0.85");
        assert_eq!(tick(2.5, 100.0), "2.5");
    }
}
