//! Shared helpers of the sil-lang tests: the office world as a context.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use sil_lang::{Context, PlaceInfo};

/// The built-in office world's places as an interpreter sees them.
pub fn office_places() -> Vec<PlaceInfo> {
    let world = sil_world::World::builtin("office").unwrap();
    world
        .places()
        .iter()
        .map(|p| PlaceInfo {
            key: p.key.clone(),
            display_name: p.display_name.clone(),
            aliases: p.aliases.clone(),
            room_type: p.room_type.clone(),
        })
        .collect()
}

/// `ctx` with the office world's places.
pub fn in_office(mut ctx: Context) -> Context {
    ctx.places = office_places();
    ctx
}
