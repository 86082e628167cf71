//! Decision boundaries of classifiers on 2-D data sets.

use std::path::Path;

use plan_core::{Classifier, Dataset, Matrix};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::{PlotError, fonts, plot_err};

/// One panel: a model, the 2-D data it was trained on, a title.
pub struct Panel<'a> {
    /// Title, e.g. `moons · tanh`.
    pub title: String,
    /// The model (any classifier of two features).
    pub model: &'a dyn Classifier,
    /// The data drawn as points over the regions.
    pub data: &'a Dataset,
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// A grid of panels, `columns` per row: each shows the class every point
/// of the plane is predicted as (pale colours) and the data (dots).
pub fn decision_boundaries(
    panels: &[Panel<'_>],
    columns: usize,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    fonts();
    let columns = columns.max(1);
    let rows = panels.len().div_ceil(columns);
    let (size, head) = (220i32, 26i32);
    let (w, h) = (
        columns as i32 * (size + 10) + 10,
        rows as i32 * (size + head + 10) + 40,
    );
    let out = crate::Output::new(path)?;
    let tmp = out.tmp().to_owned();
    let root = BitMapBackend::new(&tmp, (w as u32, h as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
    let style = ("sans-serif", 13)
        .into_text_style(&root)
        .pos(Pos::new(HPos::Center, VPos::Top));
    root.draw_text(title, &("sans-serif", 17).into_text_style(&root), (10, 8))
        .map_err(|e| plot_err(path, e))?;
    const GRID: usize = 90;
    for (k, panel) in panels.iter().enumerate() {
        let (x0, y0) = (
            10 + (k % columns) as i32 * (size + 10),
            40 + (k / columns) as i32 * (size + head + 10),
        );
        root.draw_text(&panel.title, &style, (x0 + size / 2, y0))
            .map_err(|e| plot_err(path, e))?;
        let top = y0 + head;
        let x = panel.data.x();
        let (mut lo, mut hi) = ([f32::INFINITY; 2], [f32::NEG_INFINITY; 2]);
        for row in x.iter_rows() {
            for d in 0..2 {
                lo[d] = lo[d].min(row[d]);
                hi[d] = hi[d].max(row[d]);
            }
        }
        let margin = [(hi[0] - lo[0]) * 0.08, (hi[1] - lo[1]) * 0.08];
        let (lo, hi) = (
            [lo[0] - margin[0], lo[1] - margin[1]],
            [hi[0] + margin[0], hi[1] + margin[1]],
        );
        let mut grid = Vec::with_capacity(GRID * GRID * 2);
        for gy in 0..GRID {
            for gx in 0..GRID {
                grid.push(lo[0] + (gx as f32 + 0.5) / GRID as f32 * (hi[0] - lo[0]));
                grid.push(hi[1] - (gy as f32 + 0.5) / GRID as f32 * (hi[1] - lo[1]));
            }
        }
        let grid = Matrix::new(GRID * GRID, 2, grid).map_err(|e| plot_err(path, e))?;
        let predicted = panel
            .model
            .predict_indices(&grid)
            .map_err(|e| plot_err(path, e))?;
        let cell = size as f32 / GRID as f32;
        for (i, &c) in predicted.iter().enumerate() {
            let (gx, gy) = ((i % GRID) as f32, (i / GRID) as f32);
            let (px, py) = (x0 + (gx * cell) as i32, top + (gy * cell) as i32);
            let colour = PALETTE[c % PALETTE.len()].mix(0.25);
            root.draw(&Rectangle::new(
                [(px, py), (px + cell.ceil() as i32, py + cell.ceil() as i32)],
                colour.filled(),
            ))
            .map_err(|e| plot_err(path, e))?;
        }
        for (row, &t) in x.iter_rows().zip(panel.data.targets()) {
            let px = x0 + ((row[0] - lo[0]) / (hi[0] - lo[0]) * size as f32) as i32;
            let py = top + ((hi[1] - row[1]) / (hi[1] - lo[1]) * size as f32) as i32;
            root.draw(&Circle::new(
                (px, py),
                2,
                PALETTE[t % PALETTE.len()].filled(),
            ))
            .map_err(|e| plot_err(path, e))?;
        }
        root.draw(&Rectangle::new(
            [(x0, top), (x0 + size, top + size)],
            BLACK.stroke_width(1),
        ))
        .map_err(|e| plot_err(path, e))?;
    }
    root.present().map_err(|e| plot_err(path, e))?;
    drop(root);
    out.commit()
}
