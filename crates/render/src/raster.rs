//! SVG to PNG with `resvg` (usvg to parse, tiny-skia to paint).

use std::sync::{Arc, OnceLock};

use resvg::tiny_skia::{Pixmap, Transform};
use resvg::usvg::{self, fontdb};

use crate::error::RenderError;

/// The largest width or height, in pixels, [`svg_to_png`] renders.
pub(crate) const MAX_SIDE: u32 = 16_384;

/// The system fonts, loaded once per process.
fn fonts() -> Arc<fontdb::Database> {
    static FONTS: OnceLock<Arc<fontdb::Database>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let mut db = fontdb::Database::new();
            db.load_system_fonts();
            Arc::new(db)
        })
        .clone()
}

/// Parses `svg` and paints it into a pixmap of the document's own size (rounded up).
pub(crate) fn render_pixmap(svg: &str) -> Result<Pixmap, RenderError> {
    let options = usvg::Options {
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| RenderError::InvalidSvg {
        message: e.to_string(),
    })?;
    let size = tree.size();
    let side = |v: f32| -> u32 {
        if v.is_finite() && v > 0.0 {
            // Saturating float-to-int conversion; the bound check follows.
            v.ceil().min(u32::MAX as f32) as u32
        } else {
            0
        }
    };
    let (width, height) = (side(size.width()), side(size.height()));
    if width == 0 || height == 0 {
        return Err(RenderError::ZeroSize { width, height });
    }
    if width > MAX_SIDE || height > MAX_SIDE {
        return Err(RenderError::TooLarge {
            width,
            height,
            max: MAX_SIDE,
        });
    }
    let mut pixmap = Pixmap::new(width, height).ok_or(RenderError::ZeroSize { width, height })?;
    resvg::render(&tree, Transform::identity(), &mut pixmap.as_mut());
    Ok(pixmap)
}

/// Rasterises the SVG document `svg` at its own size (its `width` × `height`, in pixels,
/// rounded up) and encodes it as PNG.
///
/// Text is set with the system's fonts, loaded once per process. Transparent where the
/// document paints nothing (the documents of this crate paint a white background).
///
/// # Errors
///
/// [`RenderError::InvalidSvg`] if `svg` does not parse, [`RenderError::ZeroSize`] or
/// [`RenderError::TooLarge`] if its size is not between 1 and 16 384 pixels a side,
/// [`RenderError::Encode`] if PNG encoding fails.
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>, RenderError> {
    let pixmap = render_pixmap(svg)?;
    pixmap.encode_png().map_err(|e| RenderError::Encode {
        message: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_are_typed() {
        assert!(matches!(
            svg_to_png("not svg"),
            Err(RenderError::InvalidSvg { .. })
        ));
        assert!(matches!(
            svg_to_png(r#"<svg xmlns="http://www.w3.org/2000/svg" width="0.2" height="0"/>"#),
            Err(RenderError::InvalidSvg { .. } | RenderError::ZeroSize { .. })
        ));
        assert!(matches!(
            svg_to_png(r#"<svg xmlns="http://www.w3.org/2000/svg" width="100000" height="10"/>"#),
            Err(RenderError::TooLarge { .. })
        ));
    }

    #[test]
    fn png_has_the_documents_size() {
        let png = svg_to_png(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="30.5" height="20"><rect width="5" height="5"/></svg>"#,
        )
        .expect("renders");
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let be = |i: usize| u32::from_be_bytes([png[i], png[i + 1], png[i + 2], png[i + 3]]);
        assert_eq!((be(16), be(20)), (31, 20));
    }
}
