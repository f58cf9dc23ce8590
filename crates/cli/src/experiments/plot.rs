//! `aec plot`: learning curves of runs, mean ± std bands over seeds, one
//! line per algorithm, one column of panels per task, one row per metric,
//! and a dashed line at the limit on the cost panel.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::curves::{self, RunRef};

/// What `aec plot` draws.
#[derive(Clone, Debug)]
pub struct PlotRequest {
    pub out: PathBuf,
    /// Columns beyond the return and cost panels (`constraint/beta`, …).
    pub metrics: Vec<String>,
    /// Moving average over this many points of each run (1: none).
    pub smooth: usize,
    /// Pixels (PNG) or SVG units.
    pub size: Option<(u32, u32)>,
    /// Use the stochastic policy's evaluation columns.
    pub stochastic: bool,
    /// A TrueType font instead of the system's DejaVu Sans.
    pub font: Option<PathBuf>,
}

/// Where fonts are looked for, in order: Debian's and Fedora's DejaVu, Arch's,
/// Liberation. `scripts/setup` installs Debian's `fonts-dejavu-core`.
pub const FONT_CANDIDATES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

const FONT: &str = "sans-serif";

/// Registers the font once per process.
fn register_font(chosen: Option<&Path>) -> anyhow::Result<()> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            let path = match chosen {
                Some(path) => path.to_path_buf(),
                None => FONT_CANDIDATES
                    .iter()
                    .map(PathBuf::from)
                    .find(|p| p.is_file())
                    .ok_or_else(|| {
                        format!(
                            "no font found (looked for {}); install one (`apt-get install fonts-dejavu-core`) or give --font FILE.ttf",
                            FONT_CANDIDATES.join(", ")
                        )
                    })?,
            };
            let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            // plotters keeps fonts for the whole process.
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            plotters::style::register_font(FONT, FontStyle::Normal, bytes)
                .map_err(|_| format!("{}: not a TrueType font plotters can read", path.display()))
        })
        .clone()
        .map_err(|e| anyhow::anyhow!(e))
}

/// A logged series: (step, value) points.
type Series = Vec<(f64, f64)>;

/// A band over seeds: (step, mean − std, mean + std) points.
type Band = Vec<(f64, f64, f64)>;

/// One panel's lines: per variant, its seeds' (step, value) series.
struct Panel {
    task: String,
    label: String,
    lines: Vec<(String, Vec<Series>)>,
    limit: Option<f64>,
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

/// Draws `runs` into `request.out` (`.png` or `.svg`); returns the hash of
/// the data drawn, which the image carries too ([`read_figure`]).
pub fn draw(runs: &[RunRef], request: &PlotRequest) -> anyhow::Result<String> {
    register_font(request.font.as_deref())?;
    let mut metrics_by_run: Vec<BTreeMap<String, Vec<(f64, f64)>>> = Vec::new();
    for run in runs {
        metrics_by_run.push(curves::read_metrics(&run.dir)?);
    }
    // A grid's runs that have not logged yet draw nothing, and a task none
    // of whose runs has logged gets no column.
    let logged = |i: &usize| !metrics_by_run[*i].is_empty();
    let tasks = curves::ordered(
        (0..runs.len())
            .filter(logged)
            .map(|i| runs[i].task.as_str()),
    );
    if tasks.is_empty() {
        anyhow::bail!("none of the {} runs has logged a step yet", runs.len());
    }
    let variants = curves::ordered(runs.iter().map(|r| r.variant.as_str()));
    let prefix = if request.stochastic {
        "eval/stochastic_"
    } else {
        "eval/"
    };
    let mut panels: Vec<Vec<Panel>> = Vec::new();
    for task in &tasks {
        let members: Vec<usize> = (0..runs.len()).filter(|&i| &runs[i].task == task).collect();
        let limit = curves::shared_limit(members.iter().map(|&i| &runs[i]));
        let discounted = curves::bounds_discounted_cost(limit.as_ref());
        let cost = if discounted {
            "discounted_cost"
        } else {
            "cost"
        };
        let mut column = vec![
            (format!("{prefix}return"), "eval return".to_string(), None),
            (
                format!("{prefix}{cost}"),
                if discounted {
                    "eval discounted cost"
                } else {
                    "eval cost"
                }
                .to_string(),
                limit.map(|l| l.limit),
            ),
        ];
        for metric in &request.metrics {
            column.push((metric.clone(), metric.clone(), None));
        }
        let mut task_panels = Vec::new();
        for (metric, label, limit) in column {
            let mut lines = Vec::new();
            for variant in &variants {
                let seeds: Vec<Vec<(f64, f64)>> = members
                    .iter()
                    .filter(|&&i| &runs[i].variant == variant)
                    .filter_map(|&i| metrics_by_run[i].get(&metric).cloned())
                    .filter(|s| !s.is_empty())
                    .map(|s| smooth(&s, request.smooth))
                    .collect();
                if !seeds.is_empty() {
                    lines.push((variant.clone(), seeds));
                }
            }
            let known = metrics_by_run
                .iter()
                .enumerate()
                .any(|(i, m)| runs[i].task == *task && m.contains_key(&metric));
            if !known {
                let some: Vec<&String> = metrics_by_run
                    .iter()
                    .find(|m| !m.is_empty())
                    .map(|m| m.keys().collect())
                    .unwrap_or_default();
                anyhow::bail!(
                    "--metrics: no run of task {task} logs `{metric}`; its columns are {}",
                    some.iter()
                        .map(|s| s.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
            task_panels.push(Panel {
                task: task.clone(),
                label,
                lines,
                limit,
            });
        }
        panels.push(task_panels);
    }
    let rows = panels.first().map_or(0, Vec::len);
    let size = request
        .size
        .unwrap_or((460 * tasks.len() as u32 + 40, 300 * rows as u32 + 80));
    let svg = match request.out.extension().and_then(|e| e.to_str()) {
        Some("svg") => true,
        Some("png") => false,
        other => anyhow::bail!(
            "--out {}: the extension {} is not png or svg",
            request.out.display(),
            other.map_or("(none)".to_string(), |e| format!("`{e}`"))
        ),
    };
    if let Some(parent) = request.out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)?;
    }
    let data = data_hash(&panels);
    if svg {
        let mut text = String::new();
        {
            let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
            render(&root, &panels, &variants)?;
            root.present().map_err(|e| anyhow::anyhow!("{e}"))?;
        }
        let text = with_svg_description(&text, &data);
        std::fs::write(&request.out, text)
            .map_err(|e| anyhow::anyhow!("{}: {e}", request.out.display()))?;
    } else {
        let mut pixels = vec![0u8; size.0 as usize * size.1 as usize * 3];
        {
            let root = BitMapBackend::with_buffer(&mut pixels, size).into_drawing_area();
            render(&root, &panels, &variants)?;
            root.present().map_err(|e| anyhow::anyhow!("{e}"))?;
        }
        write_png(&request.out, size, &pixels, &data)?;
    }
    Ok(data)
}

/// The key under which a figure carries [`data_hash`]: a PNG text chunk's
/// keyword, or the start of an SVG's `<desc>`.
pub const DATA_KEY: &str = "aec-plot-data";

/// A hash of what a figure shows: every panel's task, label and limit, and
/// every seed's points as drawn (after smoothing). Two figures with the
/// same hash draw the same numbers, whatever the font or the renderer
/// did with them, which is what the book's test of its figures checks.
fn data_hash(panels: &[Vec<Panel>]) -> String {
    let mut text = String::new();
    for panel in panels.iter().flatten() {
        text.push_str(&format!(
            "{}|{}|{:?}\n",
            panel.task, panel.label, panel.limit
        ));
        for (variant, seeds) in &panel.lines {
            text.push_str(variant);
            text.push('\n');
            for seed in seeds {
                for (step, value) in seed {
                    text.push_str(&format!("{step:e} {value:e};"));
                }
                text.push('\n');
            }
        }
    }
    format!("crc32c:{:08x}", crc32c::crc32c(text.as_bytes()))
}

/// The SVG with `<desc>aec-plot-data HASH</desc>` as the root's first child.
fn with_svg_description(svg: &str, data: &str) -> String {
    let description = format!("<desc>{DATA_KEY} {data}</desc>");
    match svg
        .find("<svg")
        .and_then(|at| svg[at..].find('>').map(|end| at + end + 1))
    {
        Some(end) => format!("{}\n{description}{}", &svg[..end], &svg[end..]),
        None => svg.to_string(),
    }
}

/// An RGB PNG with the data hash in a `tEXt` chunk.
fn write_png(out: &Path, size: (u32, u32), pixels: &[u8], data: &str) -> anyhow::Result<()> {
    let fail = |e: &dyn std::fmt::Display| anyhow::anyhow!("{}: {e}", out.display());
    let file = std::fs::File::create(out).map_err(|e| fail(&e))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), size.0, size.1);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Best);
    encoder
        .add_text_chunk(DATA_KEY.to_string(), data.to_string())
        .map_err(|e| fail(&e))?;
    let mut writer = encoder.write_header().map_err(|e| fail(&e))?;
    writer.write_image_data(pixels).map_err(|e| fail(&e))?;
    writer.finish().map_err(|e| fail(&e))?;
    Ok(())
}

/// A figure's size and the data hash `aec plot` wrote into it (`None` for
/// an image from elsewhere).
pub fn read_figure(path: &Path) -> anyhow::Result<((u32, u32), Option<String>)> {
    let fail = |e: &dyn std::fmt::Display| anyhow::anyhow!("{}: {e}", path.display());
    let bytes = std::fs::read(path).map_err(|e| fail(&e))?;
    if path.extension().and_then(|e| e.to_str()) == Some("svg") {
        let text = String::from_utf8_lossy(&bytes);
        let attribute = |name: &str| -> Option<u32> {
            let start = text.find(&format!("{name}=\""))? + name.len() + 2;
            text[start..].split('"').next()?.parse().ok()
        };
        let size = attribute("width")
            .zip(attribute("height"))
            .ok_or_else(|| fail(&"no width and height on the <svg> element"))?;
        let key = format!("<desc>{DATA_KEY} ");
        let data = text.find(&key).and_then(|at| {
            let rest = &text[at + key.len()..];
            rest.find("</desc>").map(|end| rest[..end].to_string())
        });
        return Ok((size, data));
    }
    let reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .map_err(|e| fail(&e))?;
    let info = reader.info();
    let data = info
        .uncompressed_latin1_text
        .iter()
        .find(|t| t.keyword == DATA_KEY)
        .map(|t| t.text.clone());
    Ok(((info.width, info.height), data))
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
    let bands: Vec<(usize, Band)> = panel
        .lines
        .iter()
        .map(|(variant, seeds)| {
            let colour = variants.iter().position(|v| v == variant).unwrap_or(0);
            (colour, mean_band(seeds))
        })
        .collect();
    let mut x_max: f64 = 1.0;
    let mut y_min = f64::INFINITY;
    let mut y_max = f64::NEG_INFINITY;
    for (_, band) in &bands {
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
    for (colour, band) in &bands {
        let colour = PALETTE[colour % PALETTE.len()];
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
                band.iter().map(|&(x, low, high)| (x, (low + high) / 2.0)),
                colour.stroke_width(2),
            ))
            .map_err(e)?;
        if let [(x, low, high)] = band[..] {
            // One logged point (a run evaluated only at its end): a line of
            // one point draws nothing, so a dot with its ± std as a bar.
            chart
                .draw_series([PathElement::new(
                    vec![(x, low), (x, high)],
                    colour.stroke_width(2),
                )])
                .map_err(e)?;
            chart
                .draw_series([Circle::new((x, (low + high) / 2.0), 4, colour.filled())])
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

/// At each step some seed logged: the mean ± std over the seeds that
/// logged it, as (step, mean − std, mean + std).
fn mean_band(seeds: &[Series]) -> Band {
    let mut by_step: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
    for seed in seeds {
        for &(step, value) in seed {
            by_step.entry(step as u64).or_default().push(value);
        }
    }
    by_step
        .into_iter()
        .map(|(step, values)| {
            let (mean, std) = super::stats::mean_std(&values);
            (step as f64, mean - std, mean + std)
        })
        .collect()
}

/// A trailing moving average over `window` points.
fn smooth(series: &[(f64, f64)], window: usize) -> Vec<(f64, f64)> {
    if window <= 1 {
        return series.to_vec();
    }
    (0..series.len())
        .map(|i| {
            let from = (i + 1).saturating_sub(window);
            let part = &series[from..=i];
            (
                series[i].0,
                part.iter().map(|p| p.1).sum::<f64>() / part.len() as f64,
            )
        })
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
    fn the_band_is_mean_and_sample_std_over_the_seeds_at_each_step() {
        let seeds = vec![
            vec![(10.0, 1.0), (20.0, 4.0)],
            vec![(10.0, 3.0), (20.0, 4.0)],
        ];
        let band = mean_band(&seeds);
        // Step 10: mean 2, sample std sqrt(2); step 20: 4 ± 0.
        let s = 2f64.sqrt();
        assert_eq!(band.len(), 2);
        assert!((band[0].1 - (2.0 - s)).abs() < 1e-12 && (band[0].2 - (2.0 + s)).abs() < 1e-12);
        assert_eq!((band[1].1, band[1].2), (4.0, 4.0));
    }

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

    #[test]
    fn smoothing_averages_the_trailing_window() {
        let series = [(1.0, 0.0), (2.0, 3.0), (3.0, 6.0)];
        assert_eq!(smooth(&series, 2), vec![(1.0, 0.0), (2.0, 1.5), (3.0, 4.5)]);
        assert_eq!(smooth(&series, 1), series.to_vec());
    }
}
