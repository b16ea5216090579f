//! Occupancy maps in ROS `map_server` format (`map.yaml` + an image), or
//! from a live `nav_msgs/OccupancyGrid`.
//!
//! A map keeps, for every cell, the value `map_server` would publish in its
//! `OccupancyGrid` (−1 unknown, 0 free … 100 occupied), computed from the
//! image as `nav2_map_server` does (ROS 1's `map_server` agrees in trinary
//! mode; its scale mode writes `1 + 98·r` where Nav2 writes `100·r`, and its
//! raw mode keeps bytes above 100 where Nav2 makes them unknown):
//!
//! - the colour channels of a pixel are averaged (in trinary mode the alpha
//!   channel is averaged in too) to a shade `s` in 0..1;
//! - `occ = 1 − s`, or `s` with `negate`;
//! - **trinary**: `occ > occupied_thresh` → 100, `occ < free_thresh` → 0,
//!   else −1;
//! - **scale**: a pixel that is not opaque → −1; then as trinary, but a value
//!   between the thresholds is `round(100 · (occ − free) / (occupied − free))`;
//! - **raw**: `round(255 · s)` is the value when it lies in 0..=100, else −1.
//!
//! For planning and sight a value ≥ [`OCCUPIED_VALUE`] is an obstacle, −1 is
//! unknown (never planned through, and called unexplored), anything else is
//! free. Image row 0 is the top of the map; `origin` is the pose of the
//! lower-left pixel's corner in the world frame.

use crate::error::{malformed, Result};
use crate::geometry::{Point, Pose};
use crate::map_image::Pixels;
use serde::Deserialize;

/// The state of one cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cell {
    /// Known free space.
    Free,
    /// An obstacle.
    Occupied,
    /// Neither known free nor occupied (never seen by the robot that made the map).
    Unknown,
}

/// Cell values from this one up are obstacles: the occupancy `map_saver`
/// saves as occupied with its default `occupied_thresh` of 0.65.
pub const OCCUPIED_VALUE: i8 = 65;

/// The cell value of an unknown cell.
pub const UNKNOWN_VALUE: i8 = -1;

impl Cell {
    /// The state a cell value stands for.
    pub fn of_value(v: i8) -> Cell {
        if !(0..=100).contains(&v) {
            Cell::Unknown
        } else if v >= OCCUPIED_VALUE {
            Cell::Occupied
        } else {
            Cell::Free
        }
    }

    /// The value `map_server` gives a cell in this state (trinary).
    pub fn value(self) -> i8 {
        match self {
            Cell::Free => 0,
            Cell::Occupied => 100,
            Cell::Unknown => UNKNOWN_VALUE,
        }
    }
}

/// How pixels become cell values (`mode` in `map.yaml`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MapMode {
    /// Free, occupied or unknown (the default).
    #[default]
    Trinary,
    /// Between the thresholds, occupancy scaled to 0..100; transparent pixels unknown.
    Scale,
    /// The pixel value is the cell value.
    Raw,
}

/// `negate` as map_server reads it: 0 or 1, or a YAML boolean.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Negate(pub bool);

impl<'de> Deserialize<'de> for Negate {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Bool(bool),
            Int(i64),
        }
        match Raw::deserialize(d)? {
            Raw::Bool(b) => Ok(Negate(b)),
            Raw::Int(0) => Ok(Negate(false)),
            Raw::Int(1) => Ok(Negate(true)),
            Raw::Int(n) => Err(serde::de::Error::custom(format!(
                "negate must be 0 or 1, got {n}"
            ))),
        }
    }
}

/// The fields of `map.yaml` (exactly map_server's; any other key is an error).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapYaml {
    /// Image path, relative to the YAML file's folder unless absolute.
    pub image: String,
    /// Metres per cell.
    pub resolution: f64,
    /// `[x, y, yaw]` of the lower-left pixel.
    pub origin: [f64; 3],
    /// Inverts the colour convention.
    #[serde(default)]
    pub negate: Negate,
    /// Occupancy probability above which a cell is occupied.
    #[serde(default = "default_occupied")]
    pub occupied_thresh: f64,
    /// Occupancy probability below which a cell is free.
    #[serde(default = "default_free")]
    pub free_thresh: f64,
    /// How pixels become cell values.
    #[serde(default)]
    pub mode: MapMode,
}

fn default_occupied() -> f64 {
    0.65
}

fn default_free() -> f64 {
    0.196
}

/// A map as a robot publishes it on `/map` (`nav_msgs/OccupancyGrid`): row-major
/// values from the lower-left cell, −1 unknown, 0..100 occupancy.
#[derive(Debug, Clone, PartialEq)]
pub struct OccupancyGrid {
    /// `info.width`.
    pub width: usize,
    /// `info.height`.
    pub height: usize,
    /// `info.resolution`, metres per cell.
    pub resolution: f64,
    /// `info.origin` as a planar pose (the yaw of its quaternion).
    pub origin: Pose,
    /// `data`.
    pub data: Vec<i8>,
}

/// An occupancy grid: `width × height` cells of `resolution` metres, cell
/// `(col, row)` with row 0 at the bottom (the map frame's y grows upwards).
#[derive(Debug, Clone)]
pub struct OccupancyMap {
    width: usize,
    height: usize,
    resolution: f64,
    origin: Pose,
    values: Vec<i8>,
    /// Distance in metres from each cell's centre to the nearest non-free cell's centre.
    clearance: Vec<f32>,
}

impl OccupancyMap {
    /// A map from cells given bottom row first.
    pub fn from_cells(
        width: usize,
        height: usize,
        resolution: f64,
        origin: Pose,
        cells: Vec<Cell>,
    ) -> Self {
        Self::from_values(
            width,
            height,
            resolution,
            origin,
            cells.into_iter().map(Cell::value).collect(),
        )
    }

    fn from_values(
        width: usize,
        height: usize,
        resolution: f64,
        origin: Pose,
        values: Vec<i8>,
    ) -> Self {
        let clearance = clearance_map(width, height, resolution, &values);
        Self {
            width,
            height,
            resolution,
            origin,
            values,
            clearance,
        }
    }

    /// A map from a robot's `OccupancyGrid`; errors say which field is wrong.
    pub fn from_grid(grid: OccupancyGrid) -> Result<Self> {
        if grid.width == 0 || grid.height == 0 {
            return Err(malformed(format!(
                "info.width × info.height is {} × {}: an empty map",
                grid.width, grid.height
            )));
        }
        if grid.width.checked_mul(grid.height) != Some(grid.data.len()) {
            return Err(malformed(format!(
                "data holds {} cells, info.width × info.height is {} × {}",
                grid.data.len(),
                grid.width,
                grid.height
            )));
        }
        if !(grid.resolution.is_finite() && grid.resolution > 0.0) {
            return Err(malformed(format!(
                "info.resolution must be a positive number, got {}",
                grid.resolution
            )));
        }
        if !grid.origin.is_finite() {
            return Err(malformed("info.origin must be finite"));
        }
        Ok(Self::from_values(
            grid.width,
            grid.height,
            grid.resolution,
            grid.origin,
            grid.data,
        ))
    }

    /// Interprets an image as `map_server` does (see the module's documentation).
    pub fn from_image(img: &Pixels, meta: &MapYaml) -> Self {
        let max = f64::from(img.max);
        let mut values = vec![UNKNOWN_VALUE; img.width * img.height];
        if img.channels() == 1 {
            // One grey channel (most maps): a value per grey level.
            let lut: Vec<i8> = (0..=img.max)
                .map(|v| pixel_value(f64::from(v) / max, true, meta))
                .collect();
            for (row_top, line) in img.data.chunks_exact(img.width).enumerate() {
                let row = img.height - 1 - row_top;
                let out = &mut values[row * img.width..(row + 1) * img.width];
                for (o, &v) in out.iter_mut().zip(line) {
                    *o = lut[usize::from(v)];
                }
            }
        } else {
            let averaged = img.colours + usize::from(img.alpha && meta.mode == MapMode::Trinary);
            for row_top in 0..img.height {
                let row = img.height - 1 - row_top;
                for col in 0..img.width {
                    let px = img.pixel(col, row_top);
                    let sum: f64 = px[..averaged].iter().map(|&v| f64::from(v)).sum();
                    let shade = sum / averaged as f64 / max;
                    let opaque = !img.alpha || px[img.colours] == img.max;
                    values[row * img.width + col] = pixel_value(shade, opaque, meta);
                }
            }
        }
        let [x, y, yaw] = meta.origin;
        Self::from_values(
            img.width,
            img.height,
            meta.resolution,
            Pose { x, y, yaw },
            values,
        )
    }

    /// The cell values, row-major from the lower-left cell (as in `OccupancyGrid.data`).
    pub fn values(&self) -> &[i8] {
        &self.values
    }

    /// The map as a robot would publish it.
    pub fn to_grid(&self) -> OccupancyGrid {
        OccupancyGrid {
            width: self.width,
            height: self.height,
            resolution: self.resolution,
            origin: self.origin,
            data: self.values.clone(),
        }
    }

    /// Cells per row.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Metres per cell.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// Pose of the lower-left corner.
    pub fn origin(&self) -> Pose {
        self.origin
    }

    /// The cell containing `p`, or `None` outside the map.
    pub fn cell_of(&self, p: Point) -> Option<(usize, usize)> {
        if !p.is_finite() {
            return None;
        }
        let local = self.origin.inverse_transform(p);
        let col = (local.x / self.resolution).floor();
        let row = (local.y / self.resolution).floor();
        (col >= 0.0 && row >= 0.0 && col < self.width as f64 && row < self.height as f64)
            .then_some((col as usize, row as usize))
    }

    /// Centre of cell `(col, row)` in the world frame.
    pub fn cell_center(&self, col: usize, row: usize) -> Point {
        self.origin.transform(Point::new(
            (col as f64 + 0.5) * self.resolution,
            (row as f64 + 0.5) * self.resolution,
        ))
    }

    /// Index of cell `(col, row)` into row-major storage.
    pub fn index(&self, col: usize, row: usize) -> usize {
        row * self.width + col
    }

    /// The state of cell `(col, row)` (`Occupied` outside the map).
    pub fn cell(&self, col: usize, row: usize) -> Cell {
        if col < self.width && row < self.height {
            Cell::of_value(self.values[self.index(col, row)])
        } else {
            Cell::Occupied
        }
    }

    /// The state of the cell containing `p` (`None` outside the map).
    pub fn cell_at(&self, p: Point) -> Option<Cell> {
        self.cell_of(p).map(|(c, r)| self.cell(c, r))
    }

    /// Whether `p` lies inside the map.
    pub fn contains(&self, p: Point) -> bool {
        self.cell_of(p).is_some()
    }

    /// Distance (m) from the cell containing `p` to the nearest cell that is
    /// not free; 0 for a non-free cell or outside the map.
    pub fn clearance_at(&self, p: Point) -> f64 {
        self.cell_of(p)
            .map_or(0.0, |(c, r)| f64::from(self.clearance[self.index(c, r)]))
    }

    /// Clearance of cell `(col, row)` in metres.
    pub fn clearance(&self, col: usize, row: usize) -> f64 {
        f64::from(self.clearance[self.index(col, row)])
    }

    /// Whether a disk of `radius` metres centred on cell `(col, row)` stays in free space.
    pub fn is_free_for(&self, col: usize, row: usize, radius: f64) -> bool {
        col < self.width && row < self.height && self.clearance(col, row) > radius
    }

    /// The world-frame corners of the map's bounding box: (min, max).
    pub fn bounds(&self) -> (Point, Point) {
        let (w, h) = (
            self.width as f64 * self.resolution,
            self.height as f64 * self.resolution,
        );
        let corners = [(0.0, 0.0), (w, 0.0), (0.0, h), (w, h)]
            .map(|(x, y)| self.origin.transform(Point::new(x, y)));
        let min = Point::new(
            corners.iter().map(|p| p.x).fold(f64::INFINITY, f64::min),
            corners.iter().map(|p| p.y).fold(f64::INFINITY, f64::min),
        );
        let max = Point::new(
            corners
                .iter()
                .map(|p| p.x)
                .fold(f64::NEG_INFINITY, f64::max),
            corners
                .iter()
                .map(|p| p.y)
                .fold(f64::NEG_INFINITY, f64::max),
        );
        (min, max)
    }

    /// Cells of the straight segment `a → b`, in order (every cell the segment
    /// passes through, a supercover walk).
    pub fn cells_on_segment(&self, a: Point, b: Point) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        self.walk_segment(a, b, |c, r| {
            out.push((c, r));
            true
        });
        out
    }

    /// Visits the cells of the segment `a → b` in order while `visit` returns
    /// true; returns whether every cell was visited (no early stop). Cells off
    /// the map are skipped.
    pub fn walk_segment(
        &self,
        a: Point,
        b: Point,
        mut visit: impl FnMut(usize, usize) -> bool,
    ) -> bool {
        let la = self.origin.inverse_transform(a);
        let lb = self.origin.inverse_transform(b);
        let (x0, y0) = (la.x / self.resolution, la.y / self.resolution);
        let (x1, y1) = (lb.x / self.resolution, lb.y / self.resolution);
        if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite()) {
            return false;
        }
        let (mut cx, mut cy) = (x0.floor() as i64, y0.floor() as i64);
        let (ex, ey) = (x1.floor() as i64, y1.floor() as i64);
        let (dx, dy) = (x1 - x0, y1 - y0);
        let step_x: i64 = if dx > 0.0 { 1 } else { -1 };
        let step_y: i64 = if dy > 0.0 { 1 } else { -1 };
        let t_dx = if dx != 0.0 {
            (1.0 / dx).abs()
        } else {
            f64::INFINITY
        };
        let t_dy = if dy != 0.0 {
            (1.0 / dy).abs()
        } else {
            f64::INFINITY
        };
        let mut t_x = if dx > 0.0 {
            ((cx as f64 + 1.0) - x0) * t_dx
        } else if dx < 0.0 {
            (x0 - cx as f64) * t_dx
        } else {
            f64::INFINITY
        };
        let mut t_y = if dy > 0.0 {
            ((cy as f64 + 1.0) - y0) * t_dy
        } else if dy < 0.0 {
            (y0 - cy as f64) * t_dy
        } else {
            f64::INFINITY
        };
        let max_steps = (ex - cx).unsigned_abs() + (ey - cy).unsigned_abs() + 2;
        for _ in 0..=max_steps {
            if cx >= 0
                && cy >= 0
                && (cx as usize) < self.width
                && (cy as usize) < self.height
                && !visit(cx as usize, cy as usize)
            {
                return false;
            }
            if cx == ex && cy == ey {
                break;
            }
            if t_x < t_y {
                t_x += t_dx;
                cx += step_x;
            } else {
                t_y += t_dy;
                cy += step_y;
            }
        }
        true
    }
}

/// The cell value of one pixel of shade `shade` (0 black … 1 white).
fn pixel_value(shade: f64, opaque: bool, meta: &MapYaml) -> i8 {
    if meta.mode == MapMode::Raw {
        let v = (shade * 255.0).round();
        return if (0.0..=100.0).contains(&v) {
            v as i8
        } else {
            UNKNOWN_VALUE
        };
    }
    if meta.mode == MapMode::Scale && !opaque {
        return UNKNOWN_VALUE;
    }
    let occ = if meta.negate.0 { shade } else { 1.0 - shade };
    if occ > meta.occupied_thresh {
        100
    } else if occ < meta.free_thresh {
        0
    } else if meta.mode == MapMode::Trinary {
        UNKNOWN_VALUE
    } else {
        let ratio = (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
        (100.0 * ratio).round().clamp(0.0, 100.0) as i8
    }
}

/// Euclidean distance transform (Felzenszwalb & Huttenlocher): metres from
/// each cell centre to the nearest non-free cell centre.
fn clearance_map(width: usize, height: usize, resolution: f64, values: &[i8]) -> Vec<f32> {
    const INF: f64 = 1e20;
    let mut grid: Vec<f64> = values
        .iter()
        .map(|&v| {
            if Cell::of_value(v) == Cell::Free {
                INF
            } else {
                0.0
            }
        })
        .collect();
    let mut f = vec![0.0; width.max(height)];
    let mut d = vec![0.0; width.max(height)];
    for col in 0..width {
        for row in 0..height {
            f[row] = grid[row * width + col];
        }
        edt_1d(&f[..height], &mut d[..height]);
        for row in 0..height {
            grid[row * width + col] = d[row];
        }
    }
    for row in 0..height {
        f[..width].copy_from_slice(&grid[row * width..(row + 1) * width]);
        edt_1d(&f[..width], &mut d[..width]);
        grid[row * width..(row + 1) * width].copy_from_slice(&d[..width]);
    }
    grid.iter()
        .map(|&d2| (d2.sqrt() * resolution) as f32)
        .collect()
}

/// One-dimensional squared distance transform of sampled function `f`
/// (lower envelope of parabolas; `z[0] = −∞` keeps `k` from underflowing).
fn edt_1d(f: &[f64], d: &mut [f64]) {
    let n = f.len();
    if n == 0 {
        return;
    }
    let mut v = vec![0usize; n];
    let mut z = vec![0.0f64; n + 1];
    let mut k = 0usize;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    let intersect = |q: usize, p: usize| {
        ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q as f64 - p as f64))
    };
    for q in 1..n {
        let mut s = intersect(q, v[k]);
        while s <= z[k] {
            k -= 1;
            s = intersect(q, v[k]);
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    k = 0;
    for (q, out) in d.iter_mut().enumerate() {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let dq = q as f64 - v[k] as f64;
        *out = dq * dq + f[v[k]];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map_from_rows(rows_top_first: &[&str], resolution: f64) -> OccupancyMap {
        let height = rows_top_first.len();
        let width = rows_top_first[0].len();
        let mut cells = vec![Cell::Free; width * height];
        for (rt, line) in rows_top_first.iter().enumerate() {
            for (c, ch) in line.chars().enumerate() {
                let row = height - 1 - rt;
                cells[row * width + c] = match ch {
                    '#' => Cell::Occupied,
                    '?' => Cell::Unknown,
                    _ => Cell::Free,
                };
            }
        }
        OccupancyMap::from_cells(width, height, resolution, Pose::default(), cells)
    }

    #[test]
    fn cells_and_world_coordinates_agree() {
        let map = map_from_rows(&["....", "....", "...#"], 0.5);
        // The lower-right cell is occupied: (col 3, row 0), centre (1.75, 0.25).
        assert_eq!(map.cell(3, 0), Cell::Occupied);
        assert_eq!(map.cell_at(Point::new(1.75, 0.25)), Some(Cell::Occupied));
        assert_eq!(map.cell_of(Point::new(-0.01, 0.0)), None);
        assert_eq!(map.cell_of(Point::new(2.0, 0.0)), None);
        assert_eq!(map.cell_center(0, 2), Point::new(0.25, 1.25));
    }

    #[test]
    fn clearance_is_euclidean_distance_to_obstacles() {
        let map = map_from_rows(&[".....", ".....", "#...."], 1.0);
        assert_eq!(map.clearance(0, 0), 0.0);
        assert!((map.clearance(3, 0) - 3.0).abs() < 1e-6);
        assert!((map.clearance(3, 2) - 13f64.sqrt()).abs() < 1e-6);
        let open = map_from_rows(&["..."], 1.0);
        assert!(open.clearance(1, 0) > 1e6);
    }

    fn grey(pixels: Vec<u16>) -> Pixels {
        Pixels {
            width: pixels.len(),
            height: 1,
            colours: 1,
            alpha: false,
            max: 255,
            data: pixels,
        }
    }

    fn meta(mode: MapMode, negate: bool) -> MapYaml {
        MapYaml {
            image: String::new(),
            resolution: 0.05,
            origin: [0.0, 0.0, 0.0],
            negate: Negate(negate),
            occupied_thresh: 0.65,
            free_thresh: 0.196,
            mode,
        }
    }

    #[test]
    fn map_server_thresholds_and_negate() {
        let img = grey(vec![0, 205, 254]);
        let m = OccupancyMap::from_image(&img, &meta(MapMode::Trinary, false));
        assert_eq!(
            [m.cell(0, 0), m.cell(1, 0), m.cell(2, 0)],
            [Cell::Occupied, Cell::Unknown, Cell::Free]
        );
        assert_eq!(m.values(), &[100, -1, 0]);
        let m = OccupancyMap::from_image(&img, &meta(MapMode::Trinary, true));
        assert_eq!([m.cell(0, 0), m.cell(2, 0)], [Cell::Free, Cell::Occupied]);
    }

    #[test]
    fn scale_and_raw_modes() {
        // occ of 128 = 0.498: between the thresholds, (0.498 - 0.196) / 0.454 = 0.665.
        let img = grey(vec![0, 128, 254, 50]);
        let m = OccupancyMap::from_image(&img, &meta(MapMode::Scale, false));
        assert_eq!(m.values(), &[100, 67, 0, 100]);
        let m = OccupancyMap::from_image(&img, &meta(MapMode::Raw, false));
        assert_eq!(m.values(), &[0, -1, -1, 50]);
        // A transparent pixel is unknown in scale mode; in trinary, alpha is averaged in.
        let rgba = Pixels {
            width: 2,
            height: 1,
            colours: 3,
            alpha: true,
            max: 255,
            data: vec![254, 254, 254, 0, 0, 0, 0, 255],
        };
        let m = OccupancyMap::from_image(&rgba, &meta(MapMode::Scale, false));
        assert_eq!(m.values(), &[-1, 100]);
        let m = OccupancyMap::from_image(&rgba, &meta(MapMode::Trinary, false));
        // (254·3 + 0) / 4 = 190.5 → occ 0.253: unknown; (0·3 + 255) / 4 → occ 0.75: occupied.
        assert_eq!(m.values(), &[-1, 100]);
    }

    #[test]
    fn a_grid_is_checked_and_kept_as_it_is() {
        let grid = OccupancyGrid {
            width: 2,
            height: 2,
            resolution: 0.1,
            origin: Pose::default(),
            data: vec![0, 100, -1, 30],
        };
        let m = OccupancyMap::from_grid(grid.clone()).unwrap();
        assert_eq!(m.to_grid(), grid);
        assert_eq!(m.cell(0, 1), Cell::Unknown);
        assert_eq!(m.cell(1, 1), Cell::Free);
        let short = OccupancyGrid {
            data: vec![0; 3],
            ..grid.clone()
        };
        assert!(OccupancyMap::from_grid(short)
            .unwrap_err()
            .to_string()
            .contains("data holds 3"));
        let flat = OccupancyGrid {
            resolution: 0.0,
            ..grid
        };
        assert!(OccupancyMap::from_grid(flat).is_err());
    }

    #[test]
    fn segment_walk_covers_the_cells_in_order() {
        let map = map_from_rows(&["....", "....", "....", "...."], 1.0);
        let cells = map.cells_on_segment(Point::new(0.5, 0.5), Point::new(3.5, 0.5));
        assert_eq!(cells, vec![(0, 0), (1, 0), (2, 0), (3, 0)]);
        let diag = map.cells_on_segment(Point::new(0.2, 0.5), Point::new(3.5, 3.3));
        assert_eq!(diag.first(), Some(&(0, 0)));
        assert_eq!(diag.last(), Some(&(3, 3)));
        // Consecutive cells are 4-neighbours (supercover).
        assert!(diag
            .windows(2)
            .all(|w| w[0].0.abs_diff(w[1].0) + w[0].1.abs_diff(w[1].1) == 1));
    }
}
