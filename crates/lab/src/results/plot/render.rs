//! Drawing panels with plotters: the font, the colours, the legend, each
//! panel's bands, lines, limit and axis labels.

use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::figure;
use super::panels::{mean_band, Band, Panel, Series};

use aec_video::font::FONT;
pub use aec_video::font::FONT_CANDIDATES;

/// Registers the font once per process.
pub fn register_font(chosen: Option<&Path>) -> anyhow::Result<()> {
    aec_video::font::register(chosen).map_err(|e| anyhow::anyhow!(e))
}

/// Ten distinguishable colours (matplotlib's tab10).
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Renders `panels` into `out` at `size`, as an SVG or a PNG, with the
/// data hash `data` in the file.
pub fn write(
    out: &Path,
    svg: bool,
    size: (u32, u32),
    panels: &[Vec<Panel>],
    variants: &[String],
    data: &str,
) -> anyhow::Result<()> {
    if svg {
        let mut text = String::new();
        {
            let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
            render(&root, panels, variants)?;
            root.present().map_err(|e| anyhow::anyhow!("{e}"))?;
        }
        let text = figure::with_svg_description(&text, data);
        aec_train::run_dir::write_atomic(out, text.as_bytes())?;
    } else {
        let mut pixels = vec![0u8; size.0 as usize * size.1 as usize * 3];
        {
            let root = BitMapBackend::with_buffer(&mut pixels, size).into_drawing_area();
            render(&root, panels, variants)?;
            root.present().map_err(|e| anyhow::anyhow!("{e}"))?;
        }
        figure::write_png(out, size, &pixels, data)?;
    }
    Ok(())
}

fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[Vec<Panel>],
    variants: &[String],
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("drawing: {err}");
    root.fill(&WHITE).map_err(e)?;
    // The legend: one entry per algorithm, across the top, wrapped to as
    // many lines as the width needs.
    let font = (FONT, 17).into_font();
    let width = root.dim_in_pixel().0 as i32;
    let mut placed = Vec::new();
    let (mut x, mut line) = (16, 0);
    for variant in variants {
        let text_width = root
            .estimate_text_size(variant, &TextStyle::from(font.clone()))
            .map_err(e)?
            .0 as i32;
        let entry = 34 + text_width + 24;
        if x + entry > width && x > 16 {
            (x, line) = (16, line + 1);
        }
        placed.push((x, line));
        x += entry;
    }
    let (legend_area, grid_area) = root.split_vertically(18 + 26 * (line + 1) as u32);
    for (i, (variant, &(x, line))) in variants.iter().zip(&placed).enumerate() {
        let colour = PALETTE[i % PALETTE.len()];
        let y = 20 + 26 * line;
        legend_area
            .draw(&PathElement::new(
                vec![(x, y), (x + 28, y)],
                colour.stroke_width(3),
            ))
            .map_err(e)?;
        legend_area
            .draw(&marker((x + 14, y), i, colour))
            .map_err(e)?;
        legend_area
            .draw(&Text::new(variant.clone(), (x + 34, y - 9), font.clone()))
            .map_err(e)?;
    }
    let columns = panels.len();
    let rows = panels.first().map_or(0, Vec::len);
    let areas = grid_area.split_evenly((rows, columns));
    for (c, column) in panels.iter().enumerate() {
        for (r, panel) in column.iter().enumerate() {
            draw_panel(&areas[r * columns + c], panel, variants, r == 0)?;
        }
    }
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    variants: &[String],
    titled: bool,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("drawing: {err}");
    // Per variant: its colour's index, its band, and its mean line, taken
    // before the band is cut at 0 so that the line stays at the mean.
    let bands: Vec<(usize, Band, Series)> = panel
        .lines
        .iter()
        .map(|(variant, seeds)| {
            let colour = variants.iter().position(|v| v == variant).unwrap_or(0);
            let mut band = mean_band(seeds);
            let means = band
                .iter()
                .map(|&(x, low, high)| (x, (low + high) / 2.0))
                .collect();
            if panel.non_negative {
                // A cost is never below 0, nor is its band.
                for point in &mut band {
                    point.1 = point.1.max(0.0);
                }
            }
            (colour, band, means)
        })
        .collect();
    let mut x_max: f64 = 1.0;
    let mut y_min = f64::INFINITY;
    let mut y_max = f64::NEG_INFINITY;
    for (_, band, _) in &bands {
        for &(x, low, high) in band {
            x_max = x_max.max(x);
            y_min = y_min.min(low);
            y_max = y_max.max(high);
        }
    }
    if let Some(limit) = panel.limit {
        y_min = y_min.min(limit);
        y_max = y_max.max(limit);
    }
    if !y_min.is_finite() {
        (y_min, y_max) = (0.0, 1.0);
    }
    let pad = if y_max - y_min > 1e-9 * y_max.abs().max(1.0) {
        (y_max - y_min) * 0.06
    } else {
        // A flat line (β at 0, say): a range around it, not a sliver.
        0.5 * y_max.abs().max(1.0)
    };
    let y_range = (y_min - pad)..(y_max + pad);
    let y_height = y_range.end - y_range.start;
    // The labels need the digits that tell plotters' six ticks apart.
    let y_tick_step = label_step(y_range.clone(), Y_LABELS);
    let caption = if titled {
        format!("{}: {}", panel.task, panel.label)
    } else {
        panel.label.clone()
    };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, (FONT, 18))
        .margin(10)
        .margin_right(28)
        .x_label_area_size(36)
        .y_label_area_size(62)
        .build_cartesian_2d(0.0..x_max, y_range)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("steps")
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .x_labels(6)
        .y_labels(Y_LABELS)
        .x_label_formatter(&|x| {
            if x_max >= 10_000.0 {
                if *x == 0.0 {
                    "0".to_string()
                } else {
                    format!("{:.0}k", x / 1000.0)
                }
            } else {
                format!("{x:.0}")
            }
        })
        .y_label_formatter(&|y| tick_label(*y, y_tick_step))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(e)?;
    for (index, band, means) in &bands {
        let colour = PALETTE[index % PALETTE.len()];
        if band.len() > 1 {
            let mut outline: Vec<(f64, f64)> = band.iter().map(|&(x, _, high)| (x, high)).collect();
            outline.extend(band.iter().rev().map(|&(x, low, _)| (x, low)));
            chart
                .draw_series(std::iter::once(Polygon::new(
                    outline,
                    colour.mix(0.18).filled(),
                )))
                .map_err(e)?;
        }
        chart
            .draw_series(LineSeries::new(
                means.iter().copied(),
                colour.stroke_width(2),
            ))
            .map_err(e)?;
        // Markers of the variant's shape at points offset by its index, so
        // that lines with identical data stay apart to the eye.
        for at in marker_points(means, *index, variants.len()) {
            chart
                .plotting_area()
                .draw(&marker(at, *index, colour))
                .map_err(e)?;
        }
        if let ([(x, low, high)], [(_, mean)]) = (&band[..], &means[..]) {
            let (x, low, high, mean) = (*x, *low, *high, *mean);
            // One logged point (a run evaluated only at its end): a line of
            // one point draws nothing, so a dot with its ± std as a bar.
            chart
                .draw_series([PathElement::new(
                    vec![(x, low), (x, high)],
                    colour.stroke_width(2),
                )])
                .map_err(e)?;
            chart
                .draw_series([Circle::new((x, mean), 4, colour.filled())])
                .map_err(e)?;
        }
    }
    if let Some(limit) = panel.limit {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, limit), (x_max, limit)],
                8,
                5,
                BLACK.stroke_width(2),
            ))
            .map_err(e)?;
        chart
            .draw_series(std::iter::once(Text::new(
                format!("limit {}", limit_text(limit)),
                (x_max * 0.02, limit + y_height * 0.1),
                (FONT, 14).into_font(),
            )))
            .map_err(e)?;
    }
    Ok(())
}

/// Marker shapes: circle, triangle, square, cross, by the variant's index.
const MARKERS: usize = 4;

/// The marker of variant `index` at `at` (chart or pixel coordinates), in
/// `colour`: one shape for the legend and the lines alike.
fn marker<'a, DB: DrawingBackend + 'a, C: Clone + 'a>(
    at: C,
    index: usize,
    colour: RGBColor,
) -> DynElement<'a, DB, C> {
    let anchor = EmptyElement::at(at);
    match index % MARKERS {
        0 => (anchor + Circle::new((0, 0), 4, colour.filled())).into_dyn(),
        1 => (anchor + TriangleMarker::new((0, 0), 6, colour.filled())).into_dyn(),
        2 => (anchor + Rectangle::new([(-4, -4), (4, 4)], colour.filled())).into_dyn(),
        _ => (anchor + Cross::new((0, 0), 5, colour.stroke_width(2))).into_dyn(),
    }
}

/// Where variant `index` of `variants` puts its markers on its mean line
/// `means`: six points, each shifted by `index / variants` of the spacing, so
/// that two variants never mark the same point.
fn marker_points(means: &[(f64, f64)], index: usize, variants: usize) -> Vec<(f64, f64)> {
    const PER_LINE: usize = 6;
    if means.len() < 2 {
        return Vec::new();
    }
    let spacing = (means.len() - 1) as f64 / PER_LINE as f64;
    let offset = spacing * (index as f64 + 0.5) / variants.max(1) as f64;
    (0..PER_LINE)
        .map(|k| ((offset + k as f64 * spacing).round() as usize).min(means.len() - 1))
        .map(|i| means[i])
        .collect()
}

/// How many labels the y axis holds at most.
const Y_LABELS: usize = 6;

/// The distance between the y axis's labels over `range`: plotters puts at
/// most `labels` of them at multiples of 1, 2 or 5 × 10^k.
fn label_step(range: std::ops::Range<f64>, labels: usize) -> f64 {
    let width = range.end - range.start;
    match RangedCoordf64::from(range).key_points(labels)[..] {
        [first, second, ..] => second - first,
        _ => width / labels as f64,
    }
}

/// A limit as it was set: `3`, `24.516`, `50` (three decimals at most).
fn limit_text(limit: f64) -> String {
    let text = format!("{limit:.3}");
    text.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// An axis label for `y` on ticks `step` apart: thousands as `k` where the
/// ticks are far apart, else as many decimals as the step needs (a range of
/// 1386 to 1390 reads 1387.0, 1387.5, … rather than 1.4k five times).
fn tick_label(y: f64, step: f64) -> String {
    if y.abs() >= 1000.0 && step >= 100.0 {
        return format!("{:.1}k", y / 1000.0);
    }
    let decimals = if step > 0.0 && step.is_finite() {
        (-step.log10()).ceil().clamp(0.0, 6.0) as usize
    } else {
        2
    };
    let text = format!("{y:.decimals$}");
    // A tick a rounding error below zero reads 0, not -0.0.
    match text.strip_prefix('-') {
        Some(unsigned) if unsigned.parse::<f64>() == Ok(0.0) => unsigned.to_string(),
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_carry_the_digits_their_spacing_needs() {
        assert_eq!(tick_label(1387.3, 0.7), "1387.3");
        assert_eq!(tick_label(2500.0, 500.0), "2.5k");
        assert_eq!(tick_label(800.0, 166.0), "800");
        assert_eq!(tick_label(-6.0, 1.4), "-6");
        assert_eq!(tick_label(0.25, 0.05), "0.25");
        assert_eq!(tick_label(-1e-17, 0.2), "0.0");
        assert_eq!(tick_label(-0.04, 0.2), "0.0");
        assert_eq!(tick_label(-0.2, 0.2), "-0.2");
    }

    #[test]
    fn labels_have_the_digits_of_the_ticks_plotters_draws() {
        // -4.3..0.4: a scale of 1 gives five labels; halving it would give
        // nine (-4.0, -3.5, …, 0.0), over six, so the labels are 1 apart.
        let step = label_step(-4.3..0.4, 6);
        assert!((step - 1.0).abs() < 1e-12, "step {step}");
        assert_eq!(tick_label(-3.0, step), "-3");
        // 0..0.9: a scale of 0.1 gives ten, so 0.2 apart (five labels).
        let step = label_step(0.0..0.9, 6);
        assert!((step - 0.2).abs() < 1e-12, "step {step}");
        assert_eq!(tick_label(0.4, step), "0.4");
    }

    #[test]
    fn a_limit_reads_as_it_was_set() {
        assert_eq!(limit_text(3.0), "3");
        assert_eq!(limit_text(50.0), "50");
        assert_eq!(limit_text(24.516), "24.516");
        assert_eq!(limit_text(82.7481), "82.748");
        assert_eq!(limit_text(0.5), "0.5");
    }
}
