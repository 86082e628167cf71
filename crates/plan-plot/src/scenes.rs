//! Episodes as pictures: a task's [`Scene`]s (ene-env) as an animated GIF,
//! or as a filmstrip of frames in one PNG.

use std::path::Path;

use ene_env::{Rgb, Scene, Shape};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::{Output, PlotError, fonts, plot_err};

/// Writes `frames` as an animated GIF, `width` pixels wide (the height
/// keeps the first scene's proportions), `frame_ms` per frame.
pub fn scene_gif(
    frames: &[Scene],
    path: &Path,
    width: u32,
    frame_ms: u32,
) -> Result<(), PlotError> {
    let size = frame_size(frames, width, path)?;
    let out = Output::with_suffix(path, ".gif")?;
    {
        let root = BitMapBackend::gif(out.tmp(), size, frame_ms)
            .map_err(|e| plot_err(path, e))?
            .into_drawing_area();
        for scene in frames {
            draw(&root, scene, size, path)?;
            root.present().map_err(|e| plot_err(path, e))?;
        }
    }
    out.commit()
}

/// Writes `frames` side by side in rows of `columns`, each `width` pixels
/// wide and captioned with its label, as one PNG.
pub fn scene_strip(
    frames: &[(String, Scene)],
    path: &Path,
    columns: usize,
    width: u32,
) -> Result<(), PlotError> {
    fonts();
    let scenes: Vec<Scene> = frames.iter().map(|(_, s)| s.clone()).collect();
    let (w, h) = frame_size(&scenes, width, path)?;
    let columns = columns.clamp(1, frames.len());
    let rows = frames.len().div_ceil(columns);
    let caption = 24;
    let size = (w * columns as u32, (h + caption) * rows as u32);
    let out = Output::new(path)?;
    {
        let root = BitMapBackend::new(out.tmp(), size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
        for (i, (label, scene)) in frames.iter().enumerate() {
            let (r, c) = (i / columns, i % columns);
            let x = (c as u32 * w) as i32;
            let y = (r as u32 * (h + caption)) as i32;
            let cell = root.clone().shrink((x, y + caption as i32), (w, h));
            draw(&cell, scene, (w, h), path)?;
            let style = ("sans-serif", 16).into_font().color(&BLACK);
            root.draw(&Text::new(label.clone(), (x + 6, y + 4), style))
                .map_err(|e| plot_err(path, e))?;
        }
        root.present().map_err(|e| plot_err(path, e))?;
    }
    out.commit()
}

/// The pixel size of a frame `width` wide in the first scene's proportions.
fn frame_size(frames: &[Scene], width: u32, path: &Path) -> Result<(u32, u32), PlotError> {
    let first = frames
        .first()
        .ok_or_else(|| plot_err(path, "no frames to draw"))?;
    let (dx, dy) = (first.x.1 - first.x.0, first.y.1 - first.y.0);
    if !(dx > 0.0 && dy > 0.0 && dx.is_finite() && dy.is_finite()) {
        return Err(plot_err(
            path,
            format!("the scene's region {:?} × {:?} is empty", first.x, first.y),
        ));
    }
    let height = (f64::from(width) * dy / dx).round().clamp(1.0, 4096.0) as u32;
    Ok((width.max(1), height))
}

fn colour(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

/// Draws `scene` over all of `area`, `size` pixels.
fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    scene: &Scene,
    (w, h): (u32, u32),
    path: &Path,
) -> Result<(), PlotError> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| plot_err(path, e);
    area.fill(&colour(scene.background)).map_err(err)?;
    let (x0, x1, y0, y1) = (scene.x.0, scene.x.1, scene.y.0, scene.y.1);
    let sx = f64::from(w) / (x1 - x0);
    let sy = f64::from(h) / (y1 - y0);
    let px = |(x, y): (f64, f64)| (((x - x0) * sx) as i32, ((y1 - y) * sy) as i32);
    for shape in &scene.shapes {
        match shape {
            Shape::Polygon { points, colour: c } => {
                let points: Vec<(i32, i32)> = points.iter().map(|&p| px(p)).collect();
                area.draw(&Polygon::new(points, colour(*c).filled()))
                    .map_err(err)?;
            }
            Shape::Circle {
                centre,
                radius,
                colour: c,
            } => {
                let r = (radius * sx).round().max(1.0) as i32;
                area.draw(&Circle::new(px(*centre), r, colour(*c).filled()))
                    .map_err(err)?;
            }
            Shape::Segment {
                from,
                to,
                width,
                colour: c,
            } => {
                let (dx, dy) = (to.0 - from.0, to.1 - from.1);
                let len = dx.hypot(dy);
                let half = width / 2.0;
                let (nx, ny) = if len > 0.0 {
                    (-dy / len * half, dx / len * half)
                } else {
                    (0.0, 0.0)
                };
                let corners = [
                    (from.0 + nx, from.1 + ny),
                    (to.0 + nx, to.1 + ny),
                    (to.0 - nx, to.1 - ny),
                    (from.0 - nx, from.1 - ny),
                ];
                let style = colour(*c).filled();
                area.draw(&Polygon::new(corners.map(px).to_vec(), style))
                    .map_err(err)?;
                let r = (half * sx).round() as i32;
                if r >= 1 {
                    for end in [from, to] {
                        area.draw(&Circle::new(px(*end), r, style)).map_err(err)?;
                    }
                }
            }
        }
    }
    Ok(())
}
