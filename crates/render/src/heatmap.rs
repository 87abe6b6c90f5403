//! Heat maps: a value for every cell of a grid (an atlas of designs), coloured by the viridis
//! colour map, with axes, a colour bar and the best cell marked.
//!
//! The cells are not drawn one SVG element each: they are an image. In the SVG document that
//! image is embedded as a PNG (`data:` URL) at the plot's resolution (520 × 520 px: each cell a
//! block of pixels, or pixels box-averaged over the cells they cover when there are more cells
//! than pixels), drawn with `image-rendering: pixelated` so that zooming in keeps sharp cells —
//! a 1000 × 1000 grid gives a document of about a hundred kilobytes. The PNG picture
//! ([`heatmap_png`]) paints the cells straight into the pixmap at the plot's resolution and the
//! rest of the document over them, so it does not depend on the rasteriser decoding images.
//!
//! The plot's frame, `<rect class="plot-area">`, carries the grid in `data-` attributes
//! (`data-columns`, `data-rows`, `data-x-range`, `data-y-range`: the first and last centres,
//! at full precision), so that a program showing the SVG (the web page) can map a point of the
//! plot to its cell without a second drawing of the cells.

use resvg::tiny_skia::{Color, Pixmap, PixmapPaint, Transform};

use crate::axes::{self, Axes};
use crate::error::RenderError;
use crate::page::{self, INK, Rect};
use crate::raster::render_pixmap;
use crate::svg_writer::{SvgOptions, SvgWriter, n};
use crate::text::{number, truncate};

/// Document width, pixels.
const WIDTH: f64 = 820.0;
/// Document height, pixels.
const HEIGHT: f64 = 680.0;
/// Left edge of the square plot area (a whole pixel: the PNG paints cells there).
const PLOT_LEFT: u32 = 84;
/// Top edge of the plot area (a whole pixel).
const PLOT_TOP: u32 = 72;
/// Side of the plot area, pixels.
const PLOT_SIZE: u32 = 520;
/// Left edge of the colour bar.
const BAR_LEFT: f64 = 646.0;
/// Width of the colour bar.
const BAR_WIDTH: f64 = 22.0;
/// Width of the white halo behind the best cell's label, pixels.
const HALO: f64 = 3.5;

/// Cells whose value is exactly zero, when the map gives zero a meaning of its own.
const ZERO_COLOUR: [u8; 3] = [0xdc, 0xdc, 0xdc];
/// Cells without a finite value.
const MISSING_COLOUR: [u8; 3] = [0xff, 0xff, 0xff];

/// Viridis (the perceptually uniform colour map of matplotlib, by van der Walt and Smith),
/// sampled at eleven evenly spaced stops; colours between stops are interpolated linearly.
const VIRIDIS: [[u8; 3]; 11] = [
    [0x44, 0x01, 0x54],
    [0x48, 0x24, 0x75],
    [0x41, 0x44, 0x87],
    [0x35, 0x5f, 0x8d],
    [0x2a, 0x78, 0x8e],
    [0x21, 0x91, 0x8c],
    [0x22, 0xa8, 0x84],
    [0x44, 0xbf, 0x70],
    [0x7a, 0xd1, 0x51],
    [0xbd, 0xdf, 0x26],
    [0xfd, 0xe7, 0x25],
];

/// The viridis colour of `t` in `[0, 1]` (clamped; a non-finite `t` is 0), as RGB.
pub fn viridis(t: f64) -> [u8; 3] {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let mix = |k: usize| (f64::from(a[k]) + f * (f64::from(b[k]) - f64::from(a[k]))).round() as u8;
    [mix(0), mix(1), mix(2)]
}

/// A heat map: a value for every cell of a `columns` × `rows` grid over two ranges.
#[derive(Debug, Clone, Copy)]
pub struct HeatMap<'a> {
    /// The values, row-major: `values[row * columns + column]`, rows in ascending y, columns
    /// in ascending x. Missing or non-finite values are drawn white.
    pub values: &'a [f64],
    /// Cells along x.
    pub columns: usize,
    /// Cells along y.
    pub rows: usize,
    /// The x of the first and last column's centre (with one column, only the first counts).
    pub x_range: [f64; 2],
    /// The y of the first and last row's centre.
    pub y_range: [f64; 2],
    /// Name of the x axis.
    pub x_label: &'a str,
    /// Name of the y axis.
    pub y_label: &'a str,
    /// What the values are: the colour bar's name.
    pub metric_label: &'a str,
    /// If set, cells of exactly zero are drawn light grey and listed under the colour bar with
    /// this meaning (e.g. `empty workspace`).
    pub zero_label: Option<&'a str>,
    /// The best cell, `[x, y, value]`: marked with a ring and labelled.
    pub best: Option<[f64; 3]>,
    /// A line under the caption that names the best cell, e.g. that other cells tie with it
    /// (may be empty).
    pub best_note: &'a str,
    /// The title, at the top.
    pub title: &'a str,
    /// A line under the title (may be empty).
    pub subtitle: &'a str,
}

/// Which parts of the document to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Layer {
    /// Everything: white background, the cells as an embedded PNG, the rest over them.
    Whole,
    /// Everything but the background and the cells (they are painted under it).
    Overlay,
}

/// The SVG document of the heat map: the title, the cells, axes with ticks and names, the
/// colour bar with its ticks, the best cell marked, and a caption naming the best cell.
///
/// Never panics: a grid with fewer values than cells leaves the rest white, a degenerate range
/// (one column, or equal ends) is widened to show its cells, non-finite numbers are left out.
pub fn heatmap_svg(map: &HeatMap) -> String {
    heatmap_svg_with(map, &SvgOptions::default())
}

/// [`heatmap_svg`] with `options`: its ids prefixed by [`SvgOptions::id_prefix`], for a page
/// that holds several pictures.
pub fn heatmap_svg_with(map: &HeatMap, options: &SvgOptions) -> String {
    document(map, Layer::Whole, options)
}

/// The heat map as PNG: the document of [`heatmap_svg`] rasterised at its own size
/// (820 × 680 px), with the cells painted at the plot's resolution (box-averaged when there
/// are more cells than pixels, each cell a block of pixels when there are fewer).
///
/// # Errors
///
/// [`RenderError`] if the document does not rasterise or the PNG encoder fails.
pub fn heatmap_png(map: &HeatMap) -> Result<Vec<u8>, RenderError> {
    let overlay = render_pixmap(&document(map, Layer::Overlay, &SvgOptions::default()))?;
    let mut canvas =
        Pixmap::new(overlay.width(), overlay.height()).ok_or(RenderError::ZeroSize {
            width: overlay.width(),
            height: overlay.height(),
        })?;
    canvas.fill(Color::WHITE);
    if let Some(cells) = cell_pixmap(map, PLOT_SIZE, PLOT_SIZE) {
        canvas.draw_pixmap(
            PLOT_LEFT as i32,
            PLOT_TOP as i32,
            cells.as_ref(),
            &PixmapPaint::default(),
            Transform::identity(),
            None,
        );
    }
    canvas.draw_pixmap(
        0,
        0,
        overlay.as_ref(),
        &PixmapPaint::default(),
        Transform::identity(),
        None,
    );
    canvas.encode_png().map_err(|e| RenderError::Encode {
        message: e.to_string(),
    })
}

/// The colour scale: the finite values' least and greatest, widened if they agree.
fn scale(values: &[f64]) -> (f64, f64) {
    let (lo, hi) = values
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        // No finite value at all.
        return (0.0, 1.0);
    }
    if hi - lo > 0.0 && (hi - lo).is_finite() {
        (lo, hi)
    } else {
        let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.5 };
        (lo - pad, hi + pad)
    }
}

/// The cells of `map` covered by pixel `p` of `size` along an axis of `n` cells: the cell under
/// the pixel's centre when cells are at least a pixel wide, else the cells whose span begins in
/// the pixel.
fn covered(p: u32, n: usize, size: u32) -> (usize, usize) {
    let (p, size) = (p as usize, size as usize);
    if n <= size {
        let c = ((2 * p + 1) * n / (2 * size)).min(n - 1);
        (c, c + 1)
    } else {
        let start = p * n / size;
        (start, ((p + 1) * n / size).max(start + 1).min(n))
    }
}

/// The cells as a `width` × `height` pixmap, top row first, or `None` for an empty grid.
fn cell_pixmap(map: &HeatMap, width: u32, height: u32) -> Option<Pixmap> {
    let (cols, rows) = (map.columns, map.rows);
    if cols == 0 || rows == 0 || width == 0 || height == 0 {
        return None;
    }
    let mut pixmap = Pixmap::new(width, height)?;
    let (lo, hi) = scale(map.values);
    let value = |r: usize, c: usize| {
        r.checked_mul(cols)
            .and_then(|i| i.checked_add(c))
            .and_then(|i| map.values.get(i))
            .copied()
            .unwrap_or(f64::NAN)
    };
    // Column spans are the same for every row of pixels: work them out once.
    let spans: Vec<(usize, usize)> = (0..width).map(|px| covered(px, cols, width)).collect();
    let data = pixmap.data_mut();
    for py in 0..height {
        // Pixel rows go down, grid rows go up.
        let (r0, r1) = covered(height - 1 - py, rows, height);
        for (px, &(c0, c1)) in spans.iter().enumerate() {
            let (mut sum, mut count, mut nonzero) = (0.0, 0usize, false);
            for r in r0..r1 {
                for c in c0..c1 {
                    let v = value(r, c);
                    if v.is_finite() {
                        sum += v;
                        count += 1;
                        nonzero |= v != 0.0;
                    }
                }
            }
            let rgb = if count == 0 {
                MISSING_COLOUR
            } else if map.zero_label.is_some() && !nonzero {
                ZERO_COLOUR
            } else {
                viridis((sum / count as f64 - lo) / (hi - lo))
            };
            let at = 4 * (py as usize * width as usize + px);
            data[at..at + 4].copy_from_slice(&[rgb[0], rgb[1], rgb[2], 255]);
        }
    }
    Some(pixmap)
}

/// Standard base64 with padding.
fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            chunk.get(1).copied().unwrap_or(0),
            chunk.get(2).copied().unwrap_or(0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(char::from(ALPHABET[(n >> (18 - 6 * k)) as usize & 63]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// Data-to-pixel map of one axis: the cells' centres `lo..hi` of `count` cells, each cell a
/// `1/count` of the plot's side.
#[derive(Debug, Clone, Copy)]
struct Axis {
    /// The data value at the plot's start (left or bottom edge).
    start: f64,
    /// The data value at its end.
    end: f64,
}

impl Axis {
    fn new(range: [f64; 2], count: usize) -> Axis {
        let [a, b] = range;
        let (a, b) = if a.is_finite() && b.is_finite() {
            (a.min(b), a.max(b))
        } else {
            (0.0, 1.0)
        };
        // A single cell sits at the first centre.
        let b = if count > 1 { b } else { a };
        let half = if count > 1 && b > a {
            (b - a) / (2.0 * (count - 1) as f64)
        } else {
            0.0
        };
        if half > 0.0 && half.is_finite() {
            Axis {
                start: a - half,
                end: b + half,
            }
        } else {
            // One cell (or equal ends): show it over a span of a tenth of its value.
            let pad = if a == 0.0 { 0.5 } else { a.abs() * 0.05 };
            Axis {
                start: a - pad,
                end: b + pad,
            }
        }
    }

    fn span(&self) -> f64 {
        self.end - self.start
    }

    /// The fraction `0..1` of the way from start to end of `v`.
    fn frac(&self, v: f64) -> f64 {
        (v - self.start) / self.span()
    }
}

fn document(map: &HeatMap, layer: Layer, options: &SvgOptions) -> String {
    let plot = Rect {
        x: f64::from(PLOT_LEFT),
        y: f64::from(PLOT_TOP),
        w: f64::from(PLOT_SIZE),
        h: f64::from(PLOT_SIZE),
    };
    let (left, top, size) = (plot.x, plot.y, plot.w);
    let (right, bottom) = (plot.right(), plot.bottom());
    let xs = Axis::new(map.x_range, map.columns);
    let ys = Axis::new(map.y_range, map.rows);
    let px = |x: f64| left + xs.frac(x) * size;
    let py = |y: f64| bottom - ys.frac(y) * size;
    let (lo, hi) = scale(map.values);

    let title = page::title_line(map.title, WIDTH);
    let mut w = SvgWriter::open(WIDTH, HEIGHT, &title, options, HALO);
    let gradient = format!(
        r#"<linearGradient id="{}" x1="0" y1="1" x2="0" y2="0">{}</linearGradient>"#,
        w.id("colour-bar"),
        VIRIDIS
            .iter()
            .enumerate()
            .map(|(i, c)| format!(
                r#"<stop offset="{}" stop-color="{}"/>"#,
                n(i as f64 / (VIRIDIS.len() - 1) as f64),
                hex(*c)
            ))
            .collect::<String>()
    );
    w.defs(&[gradient]);
    if layer == Layer::Whole {
        w.background();
    }
    page::heading(&mut w, &title, &[map.subtitle]);

    // The cells.
    if layer == Layer::Whole {
        // At the plot's own resolution, so that viewers that smooth scaled images (and ignore
        // `pixelated`) still show sharp cells.
        if let Some(png) = cell_pixmap(map, PLOT_SIZE, PLOT_SIZE).and_then(|p| p.encode_png().ok())
        {
            w.image(
                left,
                top,
                size,
                size,
                r#"preserveAspectRatio="none" image-rendering="optimizeSpeed" style="image-rendering:pixelated""#,
                &format!("data:image/png;base64,{}", base64(&png)),
            );
        }
    }
    if map.columns == 0 || map.rows == 0 {
        let (cx, cy) = plot.centre();
        w.text(
            cx,
            cy,
            r##"text-anchor="middle" font-size="14" fill="#c00000""##,
            "no designs",
        );
    }

    // Axes: ticks and their labels outside the plot, the names under and beside it.
    let axis_ticks = |axis: Axis, pixel: &dyn Fn(f64) -> f64| {
        axes::nice_step(axis.span(), 7.0)
            .map(|step| axes::ticks_along(axis.start, axis.end, step, 40, "", |v| Some(pixel(v))))
            .unwrap_or_default()
    };
    let x_name = truncate(map.x_label, 70);
    let y_name = truncate(map.y_label, 70);
    axes::draw(
        &mut w,
        &Axes {
            plot,
            x: axis_ticks(xs, &px),
            y: axis_ticks(ys, &py),
            grid: false,
            x_name: &x_name,
            y_name: &y_name,
            y_name_x: left - 52.0,
        },
    );
    // The plot's frame, which also tells a program reading the SVG (the web page, to map a
    // click to a cell) where the cells are: the frame is the grid, `columns` × `rows` cells,
    // the first and last column's centres at `x_range`, the first and last row's at `y_range`
    // (rows bottom up). Ranges at full precision, left out when not finite.
    w.rect(
        left,
        top,
        size,
        size,
        &format!(
            r#"class="plot-area" data-columns="{}" data-rows="{}"{}{} fill="none" stroke="{INK}" stroke-width="1""#,
            map.columns,
            map.rows,
            range_attribute("data-x-range", map.x_range),
            range_attribute("data-y-range", map.y_range),
        ),
    );

    // The colour bar, lo at the bottom.
    let ink = format!(r#"stroke="{INK}" stroke-width="1""#);
    w.rect(
        BAR_LEFT,
        top,
        BAR_WIDTH,
        size,
        &format!(r#"fill="{}" {ink}"#, w.url("colour-bar")),
    );
    let mut widest = 0usize;
    if let Some(step) = axes::nice_step(hi - lo, 6.0) {
        let ticks = axes::ticks_along(lo, hi, step, 40, "", |v| {
            Some(bottom - (v - lo) / (hi - lo) * size)
        });
        for t in ticks {
            widest = widest.max(t.label.chars().count());
            w.line(
                (BAR_LEFT + BAR_WIDTH, t.at),
                (BAR_LEFT + BAR_WIDTH + 5.0, t.at),
                &ink,
            );
            w.text(
                BAR_LEFT + BAR_WIDTH + 8.0,
                t.at + 4.0,
                r#"font-size="11""#,
                &t.label,
            );
        }
    }
    let (mx, my) = (
        (BAR_LEFT + BAR_WIDTH + 22.0 + 7.0 * widest as f64).min(WIDTH - 12.0),
        top + size / 2.0,
    );
    w.text(
        mx,
        my,
        &format!(
            r#"transform="rotate(-90 {} {})" text-anchor="middle" font-size="13""#,
            n(mx),
            n(my)
        ),
        &truncate(map.metric_label, 70),
    );
    if let Some(zero) = map.zero_label {
        let y = bottom + 12.0;
        w.rect(
            BAR_LEFT,
            y,
            BAR_WIDTH,
            12.0,
            &format!(r#"fill="{}" {ink}"#, hex(ZERO_COLOUR)),
        );
        w.text(
            BAR_LEFT + BAR_WIDTH + 6.0,
            y + 10.5,
            r#"font-size="11""#,
            &format!("0: {}", truncate(zero, 22)),
        );
    }

    // The best cell: a ring, a short label beside it, and a caption under the plot.
    if let Some([bx, by, bv]) = map.best.filter(|b| b.iter().all(|v| v.is_finite())) {
        let (cx, cy) = (px(bx), py(by));
        if (left - 1.0..=right + 1.0).contains(&cx) && (top - 1.0..=bottom + 1.0).contains(&cy) {
            for (colour, width) in [("#ffffff", 4.5), ("#000000", 2.0)] {
                w.circle(
                    (cx, cy),
                    8.0,
                    &format!(r#"fill="none" stroke="{colour}" stroke-width="{width}""#),
                );
            }
            // The label goes inwards from the ring, so it stays in the plot.
            let (dx, anchor) = if cx > left + size * 0.6 {
                (-13.0, "end")
            } else {
                (13.0, "start")
            };
            let dy = if cy < top + 24.0 { 18.0 } else { -8.0 };
            w.label(
                cx + dx,
                cy + dy,
                &format!(r#"text-anchor="{anchor}" font-size="12" font-weight="bold""#),
                &format!("best: {}", number(bv)),
            );
        }
        let caption = format!(
            "Best design (ringed): {} = {}, {} = {} — {}: {}",
            truncate(map.x_label, 20),
            number(bx),
            truncate(map.y_label, 20),
            number(by),
            truncate(map.metric_label, 60),
            number(bv)
        );
        let note = truncate(map.best_note.trim(), 110);
        for (line, dy) in [(caption, 60.0), (note, 76.0)] {
            if !line.is_empty() {
                w.text(
                    WIDTH / 2.0,
                    bottom + dy,
                    r#"text-anchor="middle" font-size="12""#,
                    &line,
                );
            }
        }
    }
    w.finish()
}

/// ` name="a b"` for a range of two finite numbers, at full precision (Rust's shortest
/// representation that reads back the same); nothing otherwise.
fn range_attribute(name: &str, [a, b]: [f64; 2]) -> String {
    if a.is_finite() && b.is_finite() {
        format!(r#" {name}="{a} {b}""#)
    } else {
        String::new()
    }
}

/// `#rrggbb`.
fn hex(c: [u8; 3]) -> String {
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(values: &[f64], columns: usize, rows: usize) -> HeatMap<'_> {
        HeatMap {
            values,
            columns,
            rows,
            x_range: [0.1, 1.5],
            y_range: [0.2, 1.0],
            x_label: "l1",
            y_label: "l2",
            metric_label: "area",
            zero_label: Some("empty workspace"),
            best: Some([1.5, 1.0, 8.0]),
            best_note: "",
            title: "Atlas <test> & more",
            subtitle: "3 × 2 designs",
        }
    }

    /// The RGBA of pixel `(x, y)` of a PNG.
    fn pixel(png: &[u8], x: u32, y: u32) -> [u8; 4] {
        let p = Pixmap::decode_png(png).expect("decodes");
        let i = 4 * (y * p.width() + x) as usize;
        let d = p.data();
        [d[i], d[i + 1], d[i + 2], d[i + 3]]
    }

    #[test]
    fn viridis_ends_and_middle() {
        assert_eq!(viridis(0.0), VIRIDIS[0]);
        assert_eq!(viridis(1.0), VIRIDIS[10]);
        assert_eq!(viridis(0.5), VIRIDIS[5]);
        assert_eq!(viridis(-3.0), VIRIDIS[0]);
        assert_eq!(viridis(f64::NAN), VIRIDIS[0]);
        assert_eq!(viridis(7.0), VIRIDIS[10]);
    }

    #[test]
    fn base64_matches_the_rfc_examples() {
        for (plain, coded) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(plain.as_bytes()), coded);
        }
    }

    #[test]
    fn pixels_cover_cells() {
        // Fewer cells than pixels: the cell under each pixel's centre.
        assert_eq!(covered(0, 3, 6), (0, 1));
        assert_eq!(covered(5, 3, 6), (2, 3));
        assert_eq!(covered(2, 3, 6), (1, 2));
        // One pixel a cell.
        assert_eq!(covered(4, 5, 5), (4, 5));
        // More cells than pixels: blocks that tile the grid.
        let blocks: Vec<_> = (0..3).map(|p| covered(p, 10, 3)).collect();
        assert_eq!(blocks, vec![(0, 3), (3, 6), (6, 10)]);
    }

    #[test]
    fn the_svg_is_well_formed_small_and_escaped() {
        let values = [0.0, 1.0, 2.0, 3.0, 4.0, 8.0];
        let svg = heatmap_svg(&map(&values, 3, 2));
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains("Atlas &lt;test&gt; &amp; more"));
        assert!(svg.contains("data:image/png;base64,"));
        assert!(svg.contains("best: 8"));
        assert!(svg.contains("0: empty workspace"));
        let png = crate::svg_to_png(&svg).expect("parses and renders");
        assert_eq!(&png[1..4], b"PNG");
        // A large grid stays a small document: the cells are one image of the plot's size.
        let big: Vec<f64> = (0..1_000_000).map(|i| f64::from(i % 997)).collect();
        let svg = heatmap_svg(&map(&big, 1000, 1000));
        assert!(svg.len() < 2_000_000, "{} bytes", svg.len());
    }

    #[test]
    fn the_png_paints_each_cell_in_its_colour() {
        // Row 0 (bottom): 0, 1, 2; row 1 (top): 3, 4, 8. Scale 0..8.
        let values = [0.0, 1.0, 2.0, 3.0, 4.0, 8.0];
        let png = heatmap_png(&map(&values, 3, 2)).expect("renders");
        let cell = |c: u32, r: u32| {
            // The centre of cell (c, r), away from the ring and its label.
            let x = PLOT_LEFT + PLOT_SIZE * (2 * c + 1) / 6;
            let y = PLOT_TOP + PLOT_SIZE - PLOT_SIZE * (2 * r + 1) / 4;
            pixel(&png, x, y)
        };
        let rgba = |c: [u8; 3]| [c[0], c[1], c[2], 255];
        assert_eq!(cell(0, 0), rgba(ZERO_COLOUR), "zero is grey");
        assert_eq!(cell(1, 0), rgba(viridis(1.0 / 8.0)));
        assert_eq!(cell(0, 1), rgba(viridis(3.0 / 8.0)));
        assert_eq!(cell(1, 1), rgba(viridis(0.5)));
        // Outside the plot: the white page.
        assert_eq!(pixel(&png, 10, 300), [255, 255, 255, 255]);
    }

    /// The value of attribute `name` of the first element of `svg` that has it.
    fn attribute<'s>(svg: &'s str, name: &str) -> Option<&'s str> {
        let start = svg.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(&svg[start..start + svg[start..].find('"')?])
    }

    #[test]
    fn the_plot_area_tells_where_each_cell_is() {
        // Row 0 (bottom): 0, 1, 2; row 1 (top): 3, 4, 8. The best (8) is ringed at the top
        // right, so look at the other cells.
        let values = [0.0, 1.0, 2.0, 3.0, 4.0, 8.0];
        let mut m = map(&values, 3, 2);
        // An end as the grid computes it: written at full precision, not as 1.5.
        m.x_range = [0.1, 1.5000000000000002];
        let svg = heatmap_svg(&m);
        let frame = svg
            .lines()
            .find(|l| l.contains(r#"class="plot-area""#))
            .expect("a plot-area rect");
        assert!(frame.starts_with("<rect "), "{frame}");
        let number = |name: &str| -> f64 {
            attribute(frame, name)
                .unwrap_or_else(|| panic!("{name} in {frame}"))
                .parse()
                .expect("a number")
        };
        assert_eq!(attribute(frame, "data-columns"), Some("3"));
        assert_eq!(attribute(frame, "data-rows"), Some("2"));
        assert_eq!(
            attribute(frame, "data-x-range"),
            Some("0.1 1.5000000000000002")
        );
        assert_eq!(attribute(frame, "data-y-range"), Some("0.2 1"));
        // It is still the frame: no fill, the ink's stroke.
        assert!(frame.contains(r#"fill="none""#) && frame.contains(&format!(r#"stroke="{INK}""#)));
        let (x, y, w, h) = (number("x"), number("y"), number("width"), number("height"));
        assert_eq!((x, y, w, h), (84.0, 72.0, 520.0, 520.0));
        // The centre of cell (c, r) by the attributes alone is painted in that cell's colour.
        let png = heatmap_png(&m).expect("renders");
        let rgba = |c: [u8; 3]| [c[0], c[1], c[2], 255];
        for (c, r, colour) in [
            (0, 0, ZERO_COLOUR),
            (1, 0, viridis(1.0 / 8.0)),
            (2, 0, viridis(2.0 / 8.0)),
            (0, 1, viridis(3.0 / 8.0)),
            (1, 1, viridis(0.5)),
        ] {
            let px = x + (f64::from(c) + 0.5) * w / 3.0;
            let py = y + h - (f64::from(r) + 0.5) * h / 2.0;
            assert_eq!(
                pixel(&png, px as u32, py as u32),
                rgba(colour),
                "cell ({c}, {r})"
            );
        }
        // The best design's ring sits at the centre the ranges give its cell (column 2, row 1).
        let ring = svg
            .lines()
            .find(|l| l.starts_with("<circle"))
            .expect("the best design's ring");
        let cx: f64 = attribute(ring, "cx")
            .expect("cx")
            .parse()
            .expect("a number");
        let cy: f64 = attribute(ring, "cy")
            .expect("cy")
            .parse()
            .expect("a number");
        assert!((cx - (x + 2.5 * w / 3.0)).abs() < 0.01, "ring at x {cx}");
        assert!(
            (cy - (y + h - 1.5 * h / 2.0)).abs() < 0.01,
            "ring at y {cy}"
        );
        // Otherwise the document is the picture it was: one frame, no other data attributes.
        assert_eq!(svg.matches("data-columns").count(), 1);
        // Ranges that are not finite are left out, the counts stay.
        m.x_range = [f64::NAN, 1.0];
        let svg = heatmap_svg(&m);
        assert!(!svg.contains("data-x-range"));
        assert!(svg.contains(r#"data-columns="3" data-rows="2" data-y-range="0.2 1""#));
    }

    #[test]
    fn degenerate_maps_do_not_panic() {
        for (values, c, r) in [
            (&[][..], 0, 0),
            (&[1.0][..], 1, 1),
            (&[f64::NAN, f64::INFINITY][..], 2, 1),
            (&[1.0][..], 4, 4),
            (&[0.0, 0.0, 0.0, 0.0][..], 2, 2),
        ] {
            let mut m = map(values, c, r);
            m.x_range = [0.5, 0.5];
            let svg = heatmap_svg(&m);
            assert!(svg.ends_with("</svg>\n"));
            heatmap_png(&m).expect("renders");
            m.best = Some([f64::NAN, 0.0, 1.0]);
            m.x_range = [f64::NAN, 1.0];
            heatmap_png(&m).expect("renders");
        }
    }
}
