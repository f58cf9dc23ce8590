//! The one font every picture of the toolkit draws its text with (plots and
//! video captions), found on the system and registered with plotters once
//! per process.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::style::FontStyle;

/// Where fonts are looked for, in order: Debian's and Fedora's DejaVu, Arch's,
/// Liberation. `scripts/setup` installs Debian's `fonts-dejavu-core`.
pub const FONT_CANDIDATES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

/// The family name text is drawn in, once [`register`] succeeded.
pub const FONT: &str = "sans-serif";

/// Registers `chosen`, or the first of [`FONT_CANDIDATES`] that exists, as
/// [`FONT`]. The first call decides for the whole process (plotters keeps
/// fonts globally); later calls return its result.
pub fn register(chosen: Option<&Path>) -> Result<(), String> {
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
                            "no font found (looked for {}); install one (`apt-get install fonts-dejavu-core`) or give a font file (FILE.ttf)",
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
}
