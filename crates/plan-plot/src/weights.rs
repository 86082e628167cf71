//! Pictures of a PLAN model's weights: a classes × features heatmap, and
//! each class's weight row drawn as an image (the paper's digits figure).

use std::path::Path;

use plan_core::PlanModel;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::{PlotError, fonts, plot_err};

/// Blue for negative weights, white for 0, red for positive (|w| ≤ 1).
fn diverging(w: f32) -> RGBColor {
    let t = w.clamp(-1.0, 1.0);
    let fade = |c: f32| (255.0 * (1.0 - c)) as u8;
    if t >= 0.0 {
        RGBColor(255, fade(t), fade(t))
    } else {
        RGBColor(fade(-t), fade(-t), 255)
    }
}

/// A heatmap of the weights, one row per class (class 0 on top), one
/// column per feature, each label centred on its row or column.
pub fn heatmap(
    model: &PlanModel,
    labels: &[String],
    features: &[String],
    path: &Path,
) -> Result<(), PlotError> {
    fonts();
    let (c, f) = (model.n_classes(), model.n_features());
    let cell = (800 / f.max(1)).clamp(14, 60) as i32;
    let longest = |v: &[String]| v.iter().map(|s| s.chars().count()).max().unwrap_or(1) as i32;
    let (left, top) = (longest(labels) * 8 + 16, 56);
    let bottom = longest(features) * 7 + 16;
    let width = (left + cell * f as i32 + 20).max(620);
    let height = top + cell * c as i32 + bottom;
    let root = BitMapBackend::new(path, (width as u32, height as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
    let draw = |e: Result<(), DrawingAreaErrorKind<_>>| e.map_err(|e| plot_err(path, e));
    draw(root.draw_text(
        &format!("PLAN weights, potentiation {}", model.potentiation()),
        &("sans-serif", 18).into_text_style(&root),
        (10, 8),
    ))?;
    draw(root.draw_text(
        "red: the feature speaks for the class; blue: against",
        &("sans-serif", 13).into_text_style(&root),
        (10, 32),
    ))?;
    let row_style = ("sans-serif", 13)
        .into_text_style(&root)
        .pos(Pos::new(HPos::Right, VPos::Center));
    let col_style = ("sans-serif", 11)
        .into_font()
        .transform(FontTransform::Rotate90)
        .into_text_style(&root)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (i, row) in model.weights().iter_rows().enumerate() {
        let y = top + cell * i as i32;
        let name = labels.get(i).map_or("", String::as_str);
        draw(root.draw_text(name, &row_style, (left - 8, y + cell / 2)))?;
        for (j, &v) in row.iter().enumerate() {
            let x = left + cell * j as i32;
            draw(root.draw(&Rectangle::new(
                [(x, y), (x + cell, y + cell)],
                diverging(v).filled(),
            )))?;
        }
    }
    let below = top + cell * c as i32 + 6;
    for (j, name) in features.iter().enumerate().take(f) {
        draw(root.draw_text(name, &col_style, (left + cell * j as i32 + cell / 2, below)))?;
    }
    root.present().map_err(|e| plot_err(path, e))
}

/// Each class's weight row as a `w × h` image, side by side: what each
/// class "looks like" to the model.
pub fn class_images(
    model: &PlanModel,
    labels: &[String],
    w: usize,
    h: usize,
    path: &Path,
) -> Result<(), PlotError> {
    fonts();
    let c = model.n_classes();
    let per_row = c.min(5);
    let grid_rows = c.div_ceil(per_row);
    let scale = (160 / w.max(h)).max(4) as u32;
    let (tile_w, tile_h) = (w as u32 * scale, h as u32 * scale);
    let (pad, caption) = (14u32, 24u32);
    let width = per_row as u32 * (tile_w + pad) + pad;
    let height = grid_rows as u32 * (tile_h + pad + caption) + pad + 30;
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
    root.draw_text(
        "What each class looks like (PLAN weights: red positive, blue negative)",
        &("sans-serif", 16).into_text_style(&root),
        (pad as i32, 8),
    )
    .map_err(|e| plot_err(path, e))?;
    for (k, row) in model.weights().iter_rows().enumerate() {
        let (gx, gy) = ((k % per_row) as u32, (k / per_row) as u32);
        let x0 = (pad + gx * (tile_w + pad)) as i32;
        let y0 = (30 + pad + gy * (tile_h + pad + caption)) as i32;
        let name = labels.get(k).cloned().unwrap_or_default();
        root.draw_text(&name, &("sans-serif", 16).into_text_style(&root), (x0, y0))
            .map_err(|e| plot_err(path, e))?;
        let top = y0 + caption as i32 - 4;
        for (p, &v) in row.iter().enumerate() {
            let (px, py) = ((p % w) as i32 * scale as i32, (p / w) as i32 * scale as i32);
            let rect = Rectangle::new(
                [
                    (x0 + px, top + py),
                    (x0 + px + scale as i32, top + py + scale as i32),
                ],
                diverging(v).filled(),
            );
            root.draw(&rect).map_err(|e| plot_err(path, e))?;
        }
    }
    root.present().map_err(|e| plot_err(path, e))
}
