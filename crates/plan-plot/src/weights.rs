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

/// What a heatmap cell shows besides its colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Cells {
    /// The colour alone.
    #[default]
    Plain,
    /// The weight's value, to two decimals, written in the cell.
    Values,
}

/// Splits `text` into lines no wider than `width` pixels as `measure`
/// says, breaking after a `+` or a space (a potentiation such as
/// `tanh+sine×18+relu` breaks between its terms); a single term wider than
/// a line gets a line of its own rather than being cut.
pub(crate) fn wrap(text: &str, width: u32, measure: impl Fn(&str) -> u32) -> Vec<String> {
    let mut pieces: Vec<&str> = Vec::new();
    let mut start = 0;
    for (i, c) in text.char_indices() {
        if c == '+' || c == ' ' {
            pieces.push(&text[start..i + c.len_utf8()]);
            start = i + c.len_utf8();
        }
    }
    pieces.push(&text[start..]);
    let mut lines: Vec<String> = Vec::new();
    for piece in pieces.into_iter().filter(|p| !p.is_empty()) {
        match lines.last_mut() {
            Some(line) if measure(&format!("{line}{piece}")) <= width => line.push_str(piece),
            _ => lines.push(piece.to_owned()),
        }
    }
    for line in &mut lines {
        line.truncate(line.trim_end().len());
    }
    lines
}

/// A heatmap of the weights, one row per class (class 0 on top), one
/// column per feature, each label centred on its row or column, with a
/// colour scale of the values on the right; `cells` says whether each
/// cell also shows its value. A long potentiation in the title wraps onto
/// more lines instead of running off the picture.
pub fn heatmap(
    model: &PlanModel,
    labels: &[String],
    features: &[String],
    cells: Cells,
    path: &Path,
) -> Result<(), PlotError> {
    fonts();
    let (c, f) = (model.n_classes(), model.n_features());
    let cell = match cells {
        Cells::Plain => (800 / f.max(1)).clamp(14, 60),
        Cells::Values => (800 / f.max(1)).clamp(34, 60),
    } as i32;
    let longest = |v: &[String]| v.iter().map(|s| s.chars().count()).max().unwrap_or(1) as i32;
    let left = longest(labels) * 8 + 16;
    let bottom = longest(features) * 7 + 16;
    let scale_width = 90;
    let width = (left + cell * f as i32 + 20 + scale_width).max(620);
    // The weights' range, symmetric about 0 so that white is 0; a
    // cumulative fit's weights span [−1, 1], evolved ones may go beyond.
    let range = model.weights().max_abs().max(f32::MIN_POSITIVE);
    let title = format!("PLAN weights, potentiation {}", model.potentiation());
    let title_size = 18;
    let font = ("sans-serif", title_size).into_font();
    let measure = |t: &str| {
        font.box_size(t)
            .map_or(t.chars().count() as u32 * 10, |(w, _)| w)
    };
    let lines = wrap(&title, width as u32 - 20, measure);
    let title_height = lines.len() as i32 * (title_size + 4);
    let top = title_height + 36;
    let height = (top + cell * c as i32 + bottom).max(top + 180);
    let out = crate::Output::new(path)?;
    let tmp = out.tmp().to_owned();
    let root = BitMapBackend::new(&tmp, (width as u32, height as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
    let draw = |e: Result<(), DrawingAreaErrorKind<_>>| e.map_err(|e| plot_err(path, e));
    for (k, line) in lines.iter().enumerate() {
        draw(root.draw_text(
            line,
            &("sans-serif", title_size).into_text_style(&root),
            (10, 8 + k as i32 * (title_size + 4)),
        ))?;
    }
    draw(root.draw_text(
        "red: the feature speaks for the class; blue: against",
        &("sans-serif", 13).into_text_style(&root),
        (10, title_height + 12),
    ))?;
    let row_style = ("sans-serif", 13)
        .into_text_style(&root)
        .pos(Pos::new(HPos::Right, VPos::Center));
    let col_style = ("sans-serif", 11)
        .into_font()
        .transform(FontTransform::Rotate90)
        .into_text_style(&root)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let value_size = (cell / 3).clamp(9, 14);
    for (i, row) in model.weights().iter_rows().enumerate() {
        let y = top + cell * i as i32;
        let name = labels.get(i).map_or("", String::as_str);
        draw(root.draw_text(name, &row_style, (left - 8, y + cell / 2)))?;
        for (j, &v) in row.iter().enumerate() {
            let x = left + cell * j as i32;
            let colour = diverging(v / range);
            draw(root.draw(&Rectangle::new(
                [(x, y), (x + cell, y + cell)],
                colour.filled(),
            )))?;
            if cells == Cells::Values {
                // White on the darkest cells, black elsewhere.
                let ink = if (v / range).abs() > 0.6 {
                    WHITE
                } else {
                    BLACK
                };
                let style = ("sans-serif", value_size)
                    .into_font()
                    .color(&ink)
                    .pos(Pos::new(HPos::Center, VPos::Center));
                draw(root.draw_text(&format!("{v:.2}"), &style, (x + cell / 2, y + cell / 2)))?;
            }
        }
    }
    let below = top + cell * c as i32 + 6;
    for (j, name) in features.iter().enumerate().take(f) {
        draw(root.draw_text(name, &col_style, (left + cell * j as i32 + cell / 2, below)))?;
    }
    // The colour scale: +range at the top, 0 (white) in the middle.
    // Beside the grid, not at the picture's edge.
    let (bar_x, bar_w) = (left + cell * f as i32 + 24, 16);
    let bar_h = (cell * c as i32).max(160);
    for k in 0..bar_h {
        let t = 1.0 - 2.0 * (k as f32 + 0.5) / bar_h as f32;
        draw(root.draw(&Rectangle::new(
            [(bar_x, top + k), (bar_x + bar_w, top + k + 1)],
            diverging(t).filled(),
        )))?;
    }
    draw(root.draw(&Rectangle::new(
        [(bar_x, top), (bar_x + bar_w, top + bar_h)],
        BLACK.stroke_width(1),
    )))?;
    let tick_style = ("sans-serif", 12)
        .into_text_style(&root)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for step in 0..=4 {
        let t = 1.0 - step as f32 / 2.0;
        let y = top + (bar_h as f32 * step as f32 / 4.0).round() as i32;
        draw(root.draw(&PathElement::new(
            vec![(bar_x + bar_w, y), (bar_x + bar_w + 4, y)],
            BLACK,
        )))?;
        draw(root.draw_text(
            &match step {
                2 => "0".to_owned(),
                _ => format!("{:+.2}", t * range),
            },
            &tick_style,
            (bar_x + bar_w + 7, y),
        ))?;
    }
    root.present().map_err(|e| plot_err(path, e))?;
    drop(root);
    out.commit()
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
    let out = crate::Output::new(path)?;
    let tmp = out.tmp().to_owned();
    let root = BitMapBackend::new(&tmp, (width, height)).into_drawing_area();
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
    root.present().map_err(|e| plot_err(path, e))?;
    drop(root);
    out.commit()
}

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn titles_wrap_between_terms_and_keep_every_character() {
        let measure = |t: &str| t.chars().count() as u32;
        let title = "PLAN weights, potentiation tanh+sine×18+relu+gelu";
        let lines = wrap(title, 20, measure);
        assert!(lines.iter().all(|l| l.chars().count() <= 20), "{lines:?}");
        assert_eq!(lines.concat().replace(' ', ""), title.replace(' ', ""));
        assert_eq!(
            lines,
            ["PLAN weights,", "potentiation tanh+", "sine×18+relu+gelu"]
        );
        // A term longer than a line is not cut.
        assert_eq!(wrap("bent_identity", 4, measure), ["bent_identity"]);
        assert_eq!(wrap("short", 80, measure), ["short"]);
    }
}
