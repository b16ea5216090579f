//! `GET /api/world`: the map's geometry, places and objects as JSON, and the
//! map itself as a PNG with one pixel per cell (row 0 of the image is the
//! map's top row), so that a page can draw poses on it from the geometry.

use serde::Serialize;
use sil_world::{Cell, World};

/// The map's geometry.
#[derive(Debug, Clone, Serialize)]
pub struct MapView {
    /// Cells across (image width, pixels).
    pub width: usize,
    /// Cells down (image height, pixels).
    pub height: usize,
    /// Metres per cell.
    pub resolution: f64,
    /// The map frame pose of the lower-left corner of cell (0, 0).
    pub origin: crate::view::PoseView,
    /// Where the PNG is.
    pub image: &'static str,
}

/// A place of the world.
#[derive(Debug, Clone, Serialize)]
pub struct PlaceView {
    /// Its key.
    pub key: String,
    /// How it is said.
    pub display_name: String,
    /// Other names.
    pub aliases: Vec<String>,
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// How far its area reaches, metres.
    pub radius: f64,
    /// Its room type, if given.
    pub room_type: Option<String>,
}

/// The world as `GET /api/world` returns it.
#[derive(Debug, Clone, Serialize)]
pub struct WorldView {
    /// The world's name.
    pub name: String,
    /// The map's geometry.
    pub map: MapView,
    /// The named places.
    pub places: Vec<PlaceView>,
    /// The objects the world file declares (what the robot has seen of
    /// them is in each session's state).
    pub objects: Vec<sil_world::Object>,
    /// The robot's footprint radius, metres.
    pub robot_radius: f64,
}

/// Where the map's PNG is served.
pub const MAP_PNG: &str = "/api/world/map.png";

impl WorldView {
    /// The view of `world`.
    pub fn of(world: &World) -> Self {
        let map = world.map();
        Self {
            name: world.name().to_string(),
            map: MapView {
                width: map.width(),
                height: map.height(),
                resolution: map.resolution(),
                origin: map.origin().into(),
                image: MAP_PNG,
            },
            places: world
                .places()
                .iter()
                .map(|p| PlaceView {
                    key: p.key.clone(),
                    display_name: p.display_name.clone(),
                    aliases: p.aliases.clone(),
                    x: p.position.x,
                    y: p.position.y,
                    radius: p.radius,
                    room_type: p.room_type.clone(),
                })
                .collect(),
            objects: world.objects().to_vec(),
            robot_radius: world.robot().radius,
        }
    }
}

/// The map of `world` as PNG: free cells white, occupied dark, unknown grey.
pub fn map_png(world: &World) -> Result<Vec<u8>, image::ImageError> {
    let map = world.map();
    let (w, h) = (map.width(), map.height());
    let image = image::GrayImage::from_fn(w as u32, h as u32, |x, y| {
        let row = h - 1 - y as usize;
        image::Luma([match map.cell(x as usize, row) {
            Cell::Free => 255,
            Cell::Occupied => 40,
            Cell::Unknown => 200,
        }])
    });
    let mut png = Vec::new();
    image.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)?;
    Ok(png)
}
