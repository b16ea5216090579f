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
    /// Label places with their display names (SVG only).
    pub labels: bool,
}

/// Pixels per map cell in PNG output.
const SCALE: usize = 2;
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

fn png_bytes(world: &World, overlay: &Overlay<'_>) -> std::result::Result<Vec<u8>, String> {
    let map = world.map();
    let (w, h) = (map.width() * SCALE, map.height() * SCALE);
    let mut r = Raster {
        w,
        h,
        rgb: vec![0; w * h * 3],
    };
    for y in 0..h {
        for x in 0..w {
            let (col, row) = (x / SCALE, map.height() - 1 - y / SCALE);
            let c = match map.cell(col, row) {
                Cell::Free => [255, 255, 255],
                Cell::Occupied => [30, 30, 30],
                Cell::Unknown => [200, 200, 200],
            };
            r.put(x as i64, y as i64, c);
        }
    }
    for o in world.objects() {
        let (x, y) = to_pixel(world, Point::new(o.x, o.y));
        r.disk(x, y, 2.5, OBJECT);
    }
    if let Some(path) = overlay.path {
        for seg in path.windows(2) {
            let (a, b) = (to_pixel(world, seg[0]), to_pixel(world, seg[1]));
            let n = ((b.0 - a.0).hypot(b.1 - a.1)).ceil().max(1.0) as usize;
            for i in 0..=n {
                let t = i as f64 / n as f64;
                r.disk(a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1), 2.0, YELLOW);
            }
        }
    }
    for p in world.places() {
        let (x, y) = to_pixel(world, p.position);
        r.disk(x, y, 5.0, PLACE);
    }
    let (sx, sy) = to_pixel(world, world.robot().start.point());
    r.disk(sx, sy, 5.0, [20, 160, 60]);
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
