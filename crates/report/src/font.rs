//! The embedded font (DejaVu Sans, Bitstream Vera licence, `assets/DejaVuSans-LICENSE.txt`),
//! registered once with plotters' ab_glyph backend so text renders without system fonts.

use plotters::style::{FontStyle, register_font};
use std::sync::OnceLock;

static DEJAVU_SANS: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// The family name every text style in this crate uses.
pub(crate) const FAMILY: &str = "sans-serif";

/// Registers the embedded font under the generic family names plotters asks for. Idempotent.
pub(crate) fn ensure_registered() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        for family in ["sans-serif", "serif", "monospace"] {
            register_font(family, FontStyle::Normal, DEJAVU_SANS)
                .map_err(|_| "the embedded DejaVu Sans font could not be parsed".to_string())?;
        }
        Ok(())
    })
    .clone()
}
