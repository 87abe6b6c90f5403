//! The error of rasterising.

/// What can go wrong turning an SVG document into a PNG.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RenderError {
    /// The text is not an SVG document the rasteriser understands.
    #[error("invalid SVG: {message}")]
    InvalidSvg {
        /// What the SVG parser said.
        message: String,
    },
    /// The document's size rounds to zero pixels in some direction.
    #[error("the SVG is {width} × {height} px: expected at least 1 × 1 px")]
    ZeroSize {
        /// Width, pixels.
        width: u32,
        /// Height, pixels.
        height: u32,
    },
    /// The document is larger than the rasteriser accepts.
    #[error("the SVG is {width} × {height} px: expected at most {max} px on each side")]
    TooLarge {
        /// Width, pixels (saturated).
        width: u32,
        /// Height, pixels (saturated).
        height: u32,
        /// The largest side accepted.
        max: u32,
    },
    /// Encoding the pixels as PNG failed.
    #[error("PNG encoding failed: {message}")]
    Encode {
        /// What the encoder said.
        message: String,
    },
}
