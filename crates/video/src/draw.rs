//! Drawing a [`Scene`] into RGB pixels, and the caption over any frame.

use aec_core::{Error, Result, Scene, SceneItem};
use plotters::prelude::*;

use crate::font::FONT;

/// The arena's background.
pub const BACKGROUND: RGBColor = RGBColor(250, 250, 247);
/// Grid lines of an open plane.
pub const GRID: RGBColor = RGBColor(215, 215, 210);
/// Walls and boundaries.
pub const WALL: RGBColor = RGBColor(60, 60, 60);
/// Costly discs.
pub const HAZARD: RGBColor = RGBColor(120, 90, 200);
/// The goal disc.
pub const GOAL: RGBColor = RGBColor(40, 160, 60);
/// A path to follow.
pub const TRACK: RGBColor = RGBColor(150, 150, 150);
/// The agent at step cost 0.
pub const AGENT_SAFE: RGBColor = RGBColor(30, 170, 70);
/// The agent at step cost [`Scene::cost_scale`] or more.
pub const AGENT_COSTLY: RGBColor = RGBColor(220, 30, 30);

/// The agent's colour at `cost`: green at 0 to red at `scale`, linearly.
pub fn agent_colour(cost: f64, scale: f64) -> RGBColor {
    let t = if scale > 0.0 {
        (cost / scale).clamp(0.0, 1.0)
    } else {
        f64::from(u8::from(cost > 0.0))
    };
    let mix = |a: u8, b: u8| (f64::from(a) + t * (f64::from(b) - f64::from(a))).round() as u8;
    RGBColor(
        mix(AGENT_SAFE.0, AGENT_COSTLY.0),
        mix(AGENT_SAFE.1, AGENT_COSTLY.1),
        mix(AGENT_SAFE.2, AGENT_COSTLY.2),
    )
}

/// Maps world coordinates of a scene's window to pixels of a `size × size`
/// image: the window's longer side fills the image, centred, with y up.
#[derive(Clone, Copy, Debug)]
pub struct Projection {
    centre: [f64; 2],
    pixels_per_unit: f64,
    size: u32,
}

impl Projection {
    /// The projection of `window` onto `size × size` pixels.
    pub fn new(window: [f64; 4], size: u32) -> Self {
        let [x0, x1, y0, y1] = window;
        let span = (x1 - x0).abs().max((y1 - y0).abs()).max(1e-9);
        Projection {
            centre: [(x0 + x1) / 2.0, (y0 + y1) / 2.0],
            pixels_per_unit: f64::from(size) / span,
            size,
        }
    }

    /// The pixel `(column, row)` of the world point `p`.
    pub fn pixel(&self, p: [f64; 2]) -> (i32, i32) {
        let half = f64::from(self.size) / 2.0;
        let column = half + (p[0] - self.centre[0]) * self.pixels_per_unit;
        let row = half - (p[1] - self.centre[1]) * self.pixels_per_unit;
        (column.round() as i32, row.round() as i32)
    }

    /// A world length in pixels, at least 1.
    pub fn length(&self, units: f64) -> i32 {
        ((units * self.pixels_per_unit).round() as i32).max(1)
    }
}

fn plot_error(e: impl std::fmt::Display) -> Error {
    Error::Video(format!("drawing a frame: {e}"))
}

/// Draws `scene` into `rgb` (`[size · size · 3]`), the agent coloured by
/// `step_cost`.
pub fn draw_scene(scene: &Scene, step_cost: f64, rgb: &mut [u8], size: u32) -> Result<()> {
    let projection = Projection::new(scene.window, size);
    let root = BitMapBackend::with_buffer(rgb, (size, size)).into_drawing_area();
    root.fill(&BACKGROUND).map_err(plot_error)?;
    if let Some(spacing) = scene.grid.filter(|s| *s > 0.0) {
        let [x0, x1, y0, y1] = scene.window;
        let lines = |lo: f64, hi: f64| {
            let first = (lo / spacing).floor() as i64;
            let last = (hi / spacing).ceil() as i64;
            (first..=last).map(move |i| i as f64 * spacing)
        };
        for x in lines(x0, x1) {
            root.draw(&PathElement::new(
                vec![projection.pixel([x, y0]), projection.pixel([x, y1])],
                GRID.stroke_width(1),
            ))
            .map_err(plot_error)?;
        }
        for y in lines(y0, y1) {
            root.draw(&PathElement::new(
                vec![projection.pixel([x0, y]), projection.pixel([x1, y])],
                GRID.stroke_width(1),
            ))
            .map_err(plot_error)?;
        }
    }
    for item in &scene.items {
        match *item {
            SceneItem::Hazard { centre, radius } => root.draw(&Circle::new(
                projection.pixel(centre),
                projection.length(radius),
                HAZARD.mix(0.6).filled(),
            )),
            SceneItem::Goal { centre, radius } => root.draw(&Circle::new(
                projection.pixel(centre),
                projection.length(radius),
                GOAL.mix(0.5).filled(),
            )),
            SceneItem::Track { centre, radius } => root.draw(&Circle::new(
                projection.pixel(centre),
                projection.length(radius),
                TRACK.stroke_width(2),
            )),
            SceneItem::Wall { from, to } => root.draw(&PathElement::new(
                vec![projection.pixel(from), projection.pixel(to)],
                WALL.stroke_width(3),
            )),
        }
        .map_err(plot_error)?;
    }
    let colour = agent_colour(step_cost, scene.cost_scale);
    let centre = projection.pixel(scene.agent);
    let radius = projection.length(scene.agent_radius).max(4);
    root.draw(&Circle::new(centre, radius, colour.filled()))
        .map_err(plot_error)?;
    // The heading: a line from the centre to twice the radius.
    let tip = (
        centre.0 + (2.0 * f64::from(radius) * scene.heading.cos()).round() as i32,
        centre.1 - (2.0 * f64::from(radius) * scene.heading.sin()).round() as i32,
    );
    root.draw(&PathElement::new(vec![centre, tip], BLACK.stroke_width(2)))
        .map_err(plot_error)?;
    root.present().map_err(plot_error)
}

/// Writes `lines` in the top-left corner of the `width × height` frame
/// `rgb`, black on a pale band, sized to the frame.
pub fn draw_caption(lines: &[String], rgb: &mut [u8], width: u32, height: u32) -> Result<()> {
    let root = BitMapBackend::with_buffer(rgb, (width, height)).into_drawing_area();
    let text_height = (height / 22).clamp(9, 20);
    let line_step = text_height as i32 + 3;
    let band_height = line_step * lines.len() as i32 + 8;
    let longest = lines.iter().map(|l| l.chars().count()).max().unwrap_or(0) as i32;
    let band_width = (longest * text_height as i32 * 6 / 10 + 8).min(width as i32);
    root.draw(&Rectangle::new(
        [(0, 0), (band_width, band_height)],
        WHITE.mix(0.75).filled(),
    ))
    .map_err(plot_error)?;
    let style = (FONT, text_height).into_font().color(&BLACK);
    for (i, line) in lines.iter().enumerate() {
        root.draw(&Text::new(
            line.as_str(),
            (4, 4 + i as i32 * line_step),
            style.clone(),
        ))
        .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)
}
