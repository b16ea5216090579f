//! Pictures of a world: the map, places, objects and a path in yellow (as in
//! the paper's figures), as PNG (raster) or SVG (vector, with labels).

use crate::geometry::Point;
use crate::map::Cell;
use crate::{Error, Result, World};
use std::fmt::Write as _;
use std::path::Path;

/// What to draw on top of the map.
#[derive(Debug, Clone, Default)]
pub struct Overlay<'a> {
    /// A path or trajectory, drawn in yellow.
    pub path: Option<&'a [Point]>,
    /// Label places with their display names.
    pub labels: bool,
    /// PNG only: draw the known (not unknown) part of the map, the places
    /// and the start, with a margin, instead of the whole image.
    pub crop: bool,
}

/// Pixels per map cell in SVG output.
const SCALE: usize = 2;
/// The longer side of a PNG, pixels, at most (a 4000 × 4000 map is drawn at
/// half a pixel per cell, walls kept: a pixel that covers an occupied cell is dark).
const PNG_MAX_SIDE: f64 = 2000.0;
/// Margin around the cropped area, metres.
const CROP_MARGIN_M: f64 = 1.0;
const YELLOW: [u8; 3] = [255, 200, 0];
const PLACE: [u8; 3] = [30, 90, 220];
const OBJECT: [u8; 3] = [230, 100, 30];

/// Writes a picture of `world` to `out`; the format follows the extension (`.png` or `.svg`).
pub fn render(world: &World, overlay: &Overlay<'_>, out: &Path) -> Result<()> {
    let bytes = match out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("png") => png_bytes(world, overlay).map_err(|detail| Error::Render {
            path: out.to_path_buf(),
            detail,
        })?,
        Some("svg") => svg(world, overlay).into_bytes(),
        _ => {
            return Err(Error::Render {
                path: out.to_path_buf(),
                detail: "unknown format: use a .png or .svg file name".into(),
            })
        }
    };
    std::fs::write(out, bytes).map_err(|e| Error::io(out, e))
}

struct Raster {
    w: usize,
    h: usize,
    rgb: Vec<u8>,
}

impl Raster {
    fn put(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as usize) < self.w && (y as usize) < self.h {
            let i = (y as usize * self.w + x as usize) * 3;
            self.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    /// Writes `text` in an 8 × 8 bitmap font with its top-left corner at
    /// `(x, y)`, on a white halo so it reads over walls.
    fn text(&mut self, x: f64, y: f64, text: &str, c: [u8; 3]) {
        use font8x8::UnicodeFonts;
        let (x0, y0) = (x as i64, y as i64);
        for pass in 0..2 {
            for (i, ch) in text.chars().enumerate() {
                let glyph = font8x8::BASIC_FONTS.get(ch).unwrap_or([0; 8]);
                for (gy, bits) in glyph.iter().enumerate() {
                    for gx in 0..8 {
                        if bits & (1 << gx) == 0 {
                            continue;
                        }
                        let (px, py) = (x0 + 8 * i as i64 + gx, y0 + gy as i64);
                        if pass == 0 {
                            for (dx, dy) in [(-1, 0), (1, 0), (0, -1), (0, 1)] {
                                self.put(px + dx, py + dy, [255, 255, 255]);
                            }
                        } else {
                            self.put(px, py, c);
                        }
                    }
                }
            }
        }
    }

    fn disk(&mut self, cx: f64, cy: f64, r: f64, c: [u8; 3]) {
        let ri = r.ceil() as i64;
        for dy in -ri..=ri {
            for dx in -ri..=ri {
                if (dx * dx + dy * dy) as f64 <= r * r {
                    self.put(cx as i64 + dx, cy as i64 + dy, c);
                }
            }
        }
    }
}

/// Pixel coordinates (PNG, y down) of a world point.
fn to_pixel(world: &World, p: Point) -> (f64, f64) {
    let map = world.map();
    let local = map.origin().inverse_transform(p);
    let x = local.x / map.resolution() * SCALE as f64;
    let y = (map.height() as f64 - local.y / map.resolution()) * SCALE as f64;
    (x, y)
}

/// The part of the map a PNG shows, and its scale.
struct View {
    /// Cell columns `col0..col1` and rows `row0..row1` (bottom-up).
    col0: usize,
    col1: usize,
    row0: usize,
    row1: usize,
    /// Pixels per cell.
    scale: f64,
}

impl View {
    fn new(world: &World, crop: bool) -> Self {
        let map = world.map();
        let (w, h) = (map.width(), map.height());
        let (mut col0, mut col1, mut row0, mut row1) = (0, w, 0, h);
        if crop {
            let (mut c0, mut c1, mut r0, mut r1) = (usize::MAX, 0, usize::MAX, 0);
            let mut include = |c: usize, r: usize| {
                c0 = c0.min(c);
                c1 = c1.max(c + 1);
                r0 = r0.min(r);
                r1 = r1.max(r + 1);
            };
            for (i, &v) in map.values().iter().enumerate() {
                if Cell::of_value(v) != Cell::Unknown {
                    include(i % w, i / w);
                }
            }
            let marks = world
                .places()
                .iter()
                .map(|p| p.position)
                .chain(std::iter::once(world.robot().start.point()));
            for p in marks {
                if let Some((c, r)) = map.cell_of(p) {
                    include(c, r);
                }
            }
            if c0 < c1 {
                let m = (CROP_MARGIN_M / map.resolution()).ceil() as usize;
                (col0, col1, row0, row1) = (
                    c0.saturating_sub(m),
                    (c1 + m).min(w),
                    r0.saturating_sub(m),
                    (r1 + m).min(h),
                );
            }
        }
        let longer = (col1 - col0).max(row1 - row0) as f64;
        let scale = (PNG_MAX_SIDE / longer).min(4.0);
        Self {
            col0,
            col1,
            row0,
            row1,
            scale,
        }
    }

    fn size(&self) -> (usize, usize) {
        (
            (((self.col1 - self.col0) as f64 * self.scale).round() as usize).max(1),
            (((self.row1 - self.row0) as f64 * self.scale).round() as usize).max(1),
        )
    }

    /// Pixel coordinates (y down) of a world point.
    fn pixel(&self, world: &World, p: Point) -> (f64, f64) {
        let map = world.map();
        let local = map.origin().inverse_transform(p);
        (
            (local.x / map.resolution() - self.col0 as f64) * self.scale,
            (self.row1 as f64 - local.y / map.resolution()) * self.scale,
        )
    }

    /// The colour of pixel `(x, y)`: dark if it covers an occupied cell, else
    /// white if it covers a free one, else grey (unexplored).
    fn colour(&self, map: &crate::OccupancyMap, x: usize, y: usize) -> [u8; 3] {
        let span = |p: usize, lo: usize, hi: usize| {
            let a = lo + (p as f64 / self.scale) as usize;
            let b = (lo + ((p + 1) as f64 / self.scale).ceil() as usize).clamp(a + 1, hi);
            (a.min(hi - 1), b)
        };
        let (c0, c1) = span(x, self.col0, self.col1);
        let (top0, top1) = span(y, 0, self.row1 - self.row0);
        let mut free = false;
        for t in top0..top1 {
            let row = self.row1 - 1 - t;
            for col in c0..c1 {
                match map.cell(col, row) {
                    Cell::Occupied => return [30, 30, 30],
                    Cell::Free => free = true,
                    Cell::Unknown => {}
                }
            }
        }
        if free {
            [255, 255, 255]
        } else {
            [200, 200, 200]
        }
    }
}

fn png_bytes(world: &World, overlay: &Overlay<'_>) -> std::result::Result<Vec<u8>, String> {
    let map = world.map();
    let view = View::new(world, overlay.crop);
    let (w, h) = view.size();
    let mut r = Raster {
        w,
        h,
        rgb: vec![0; w * h * 3],
    };
    for y in 0..h {
        for x in 0..w {
            r.put(x as i64, y as i64, view.colour(map, x, y));
        }
    }
    let mark = (view.scale * 2.0).clamp(2.0, 5.0);
    for o in world.objects() {
        let (x, y) = view.pixel(world, Point::new(o.x, o.y));
        r.disk(x, y, mark * 0.5, OBJECT);
    }
    if let Some(path) = overlay.path {
        for seg in path.windows(2) {
            let (a, b) = (view.pixel(world, seg[0]), view.pixel(world, seg[1]));
            let n = ((b.0 - a.0).hypot(b.1 - a.1)).ceil().max(1.0) as usize;
            for i in 0..=n {
                let t = i as f64 / n as f64;
                r.disk(
                    a.0 + t * (b.0 - a.0),
                    a.1 + t * (b.1 - a.1),
                    mark * 0.4,
                    YELLOW,
                );
            }
        }
    }
    for p in world.places() {
        let (x, y) = view.pixel(world, p.position);
        r.disk(x, y, mark, PLACE);
        if overlay.labels {
            // To the right of the mark, or to its left where the picture ends.
            let width = 8.0 * p.display_name.chars().count() as f64;
            let left = x + mark + 2.0 + width > w as f64;
            let tx = if left {
                x - mark - 2.0 - width
            } else {
                x + mark + 2.0
            };
            r.text(tx, y - 4.0, &p.display_name, PLACE);
        }
    }
    let (sx, sy) = view.pixel(world, world.robot().start.point());
    r.disk(sx, sy, mark, [20, 160, 60]);
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w as u32, h as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(&r.rgb).map_err(|e| e.to_string())?;
    }
    Ok(out)
}

fn svg(world: &World, overlay: &Overlay<'_>) -> String {
    let map = world.map();
    let (w, h) = (map.width() * SCALE, map.height() * SCALE);
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n\
         <rect width=\"{w}\" height=\"{h}\" fill=\"#c8c8c8\"/>\n"
    );
    // Runs of equal cells per row keep the file small.
    for row in 0..map.height() {
        let y = (map.height() - 1 - row) * SCALE;
        let mut col = 0;
        while col < map.width() {
            let cell = map.cell(col, row);
            let start = col;
            while col < map.width() && map.cell(col, row) == cell {
                col += 1;
            }
            let fill = match cell {
                Cell::Free => "#ffffff",
                Cell::Occupied => "#1e1e1e",
                Cell::Unknown => continue,
            };
            let _ = writeln!(
                s,
                "<rect x=\"{}\" y=\"{y}\" width=\"{}\" height=\"{SCALE}\" fill=\"{fill}\"/>",
                start * SCALE,
                (col - start) * SCALE
            );
        }
    }
    for o in world.objects() {
        let (x, y) = to_pixel(world, Point::new(o.x, o.y));
        let _ = writeln!(s, "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3\" fill=\"#e6641e\"><title>{}</title></circle>", o.class);
    }
    if let Some(path) = overlay.path {
        let pts: Vec<String> = path
            .iter()
            .map(|p| {
                let (x, y) = to_pixel(world, *p);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"#ffc800\" stroke-width=\"4\"/>",
            pts.join(" ")
        );
    }
    for p in world.places() {
        let (x, y) = to_pixel(world, p.position);
        let _ = writeln!(s, "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"5\" fill=\"#1e5adc\"><title>{}</title></circle>", p.key);
        if overlay.labels {
            let _ = writeln!(
                s,
                "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"14\" fill=\"#1e5adc\">{}</text>",
                x + 8.0,
                y + 5.0,
                xml_escape(&p.display_name)
            );
        }
    }
    let (sx, sy) = to_pixel(world, world.robot().start.point());
    let _ = writeln!(s, "<circle cx=\"{sx:.1}\" cy=\"{sy:.1}\" r=\"5\" fill=\"#14a03c\"><title>start</title></circle>");
    s.push_str("</svg>\n");
    s
}

fn xml_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
