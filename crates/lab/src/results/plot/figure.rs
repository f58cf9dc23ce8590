//! The figure file: a PNG or SVG that carries the hash of the data it
//! draws (a PNG `tEXt` chunk, an SVG `<desc>`), so that a test can tell
//! whether two figures show the same numbers whatever the renderer did.

use std::path::Path;

use super::panels::Panel;

/// The key under which a figure carries [`data_hash`]: a PNG text chunk's
/// keyword, or the start of an SVG's `<desc>`.
pub const DATA_KEY: &str = "aec-plot-data";

/// A hash of what a figure shows: every panel's task, label and limit, and
/// every seed's points as drawn (after smoothing). Two figures with the
/// same hash draw the same numbers, whatever the font or the renderer
/// did with them, which is what the book's test of its figures checks.
pub fn data_hash(panels: &[Vec<Panel>]) -> String {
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
pub fn with_svg_description(svg: &str, data: &str) -> String {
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
pub fn write_png(out: &Path, size: (u32, u32), pixels: &[u8], data: &str) -> anyhow::Result<()> {
    let fail = |e: &dyn std::fmt::Display| anyhow::anyhow!("{}: {e}", out.display());
    // Written beside it, then renamed over it: a reader never sees half a
    // figure.
    let partial = out.with_extension("png.partial");
    let file = std::fs::File::create(&partial).map_err(|e| fail(&e))?;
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
    std::fs::rename(&partial, out).map_err(|e| fail(&e))?;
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
