//! The map corpus (`testdata/maps/`): a real floor plan in every format and
//! mode map_server reads, each reading checked cell by cell against values
//! this test computes from map_server's rules; a plan between far places
//! whose every waypoint the footprint fits; a render; the SIL authors'
//! `sil_config.yaml` loading unchanged; and a live `OccupancyGrid`.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_world::map::OccupancyGrid;
use sil_world::render::{render, Overlay};
use sil_world::{plan, Cell, Point, Pose, World};
use std::path::{Path, PathBuf};

fn corpus() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../testdata/maps")
}

/// The grey values of `cave.png`, row 0 at the top.
fn cave_pixels() -> (usize, usize, Vec<u8>) {
    let bytes = std::fs::read(corpus().join("stage-cave/cave.png")).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Grayscale);
    buf.truncate(info.buffer_size());
    (info.width as usize, info.height as usize, buf)
}

/// map_server's value for one pixel, written out independently of the
/// loader: `shade` in 0..1, `opaque` for the alpha channel.
fn expected_value(shade: f64, opaque: bool, negate: bool, mode: &str) -> i8 {
    let (occ_t, free_t) = (0.65, 0.196);
    match mode {
        "raw" => {
            let v = (shade * 255.0).round();
            if v <= 100.0 {
                v as i8
            } else {
                -1
            }
        }
        _ if mode == "scale" && !opaque => -1,
        _ => {
            let occ = if negate { shade } else { 1.0 - shade };
            if occ > occ_t {
                100
            } else if occ < free_t {
                0
            } else if mode == "trinary" {
                -1
            } else {
                (100.0 * (occ - free_t) / (occ_t - free_t)).round() as i8
            }
        }
    }
}

/// A copy of the cave world with another image and map.yaml.
fn cave_variant(image_name: &str, image: &[u8], map_yaml: &str) -> (tempfile::TempDir, World) {
    let dir = tempfile::tempdir().unwrap();
    for f in ["places.yaml", "robot.yaml"] {
        std::fs::copy(corpus().join("stage-cave").join(f), dir.path().join(f)).unwrap();
    }
    std::fs::write(dir.path().join(image_name), image).unwrap();
    std::fs::write(dir.path().join("map.yaml"), map_yaml).unwrap();
    let w = World::load(dir.path()).unwrap_or_else(|e| panic!("{image_name}: {e}"));
    (dir, w)
}

fn png_bytes(
    color: png::ColorType,
    depth: png::BitDepth,
    w: usize,
    h: usize,
    data: &[u8],
) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w as u32, h as u32);
        enc.set_color(color);
        enc.set_depth(depth);
        enc.write_header().unwrap().write_image_data(data).unwrap();
    }
    out
}

/// Plans between the two places farthest apart and checks every waypoint
/// and the segments between them keep the footprint in free space.
fn check_far_plan(w: &World) {
    let places = w.places();
    let mut best = (0.0, 0, 0);
    for (i, a) in places.iter().enumerate() {
        for (j, b) in places.iter().enumerate() {
            let d = a.position.distance(b.position);
            if d > best.0 {
                best = (d, i, j);
            }
        }
    }
    let (a, b) = (&places[best.1], &places[best.2]);
    let (from, to) = (w.goal_of(a).unwrap(), w.goal_of(b).unwrap());
    let path = plan(w.map(), from, to, w.robot().radius)
        .unwrap_or_else(|e| panic!("{} → {}: {e}", a.key, b.key));
    assert!(path.length_m >= from.distance(to) - 1e-9);
    for seg in path.waypoints.windows(2) {
        let n = (seg[0].distance(seg[1]) / (w.map().resolution() / 2.0)).ceil() as usize;
        for k in 0..=n.max(1) {
            let t = k as f64 / n.max(1) as f64;
            let p = Point::new(
                seg[0].x + t * (seg[1].x - seg[0].x),
                seg[0].y + t * (seg[1].y - seg[0].y),
            );
            assert_eq!(w.map().cell_at(p), Some(Cell::Free), "{p:?}");
            assert!(
                w.map().clearance_at(p) >= w.robot().radius,
                "{p:?} is {} m from an obstacle",
                w.map().clearance_at(p)
            );
        }
    }
}

#[test]
fn the_cave_loads_without_warnings_and_renders_at_a_sensible_size() {
    let w = World::load(&corpus().join("stage-cave")).unwrap();
    assert!(w.warnings().is_empty(), "{:?}", w.warnings());
    assert_eq!((w.map().width(), w.map().height()), (500, 500));
    let out = tempfile::tempdir().unwrap();
    let file = out.path().join("cave.png");
    render(
        &w,
        &Overlay {
            path: None,
            labels: true,
            crop: true,
        },
        &file,
    )
    .unwrap();
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&file).unwrap()));
    let info = decoder.read_info().unwrap().info().clone();
    assert!(info.width >= 500 && info.width <= 2000, "{}", info.width);
}

/// An occupancy image read by this test alone (PGM by hand, PNG by the
/// `png` crate): channels per pixel, alpha present, max value, values.
fn read_image_independently(bytes: &[u8]) -> Option<(usize, usize, usize, bool, f64, Vec<f64>)> {
    if bytes.starts_with(b"P5") || bytes.starts_with(b"P2") {
        // Header: magic, width, height, maxval, with `#` comments.
        let mut fields = Vec::new();
        let mut i = 0;
        while fields.len() < 4 {
            while bytes[i].is_ascii_whitespace() {
                i += 1;
            }
            if bytes[i] == b'#' {
                while bytes[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            let start = i;
            while !bytes[i].is_ascii_whitespace() {
                i += 1;
            }
            fields.push(String::from_utf8_lossy(&bytes[start..i]).to_string());
        }
        let (w, h, max): (usize, usize, f64) = (
            fields[1].parse().ok()?,
            fields[2].parse().ok()?,
            fields[3].parse().ok()?,
        );
        let values: Vec<f64> = if fields[0] == "P5" {
            let raster = &bytes[i + 1..];
            if max > 255.0 {
                raster
                    .chunks_exact(2)
                    .take(w * h)
                    .map(|c| f64::from(u16::from_be_bytes([c[0], c[1]])))
                    .collect()
            } else {
                raster[..w * h].iter().map(|&b| f64::from(b)).collect()
            }
        } else {
            String::from_utf8_lossy(&bytes[i..])
                .split_whitespace()
                .take(w * h)
                .map(|t| t.parse().unwrap())
                .collect()
        };
        return Some((w, h, 1, false, max, values));
    }
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info().ok()?;
    let mut buf = vec![0; reader.output_buffer_size()?];
    let info = reader.next_frame(&mut buf).ok()?;
    buf.truncate(info.buffer_size());
    let (channels, alpha) = match info.color_type {
        png::ColorType::Grayscale => (1, false),
        png::ColorType::GrayscaleAlpha => (2, true),
        png::ColorType::Rgb => (3, false),
        png::ColorType::Rgba => (4, true),
        png::ColorType::Indexed => return None,
    };
    let (max, values) = if info.bit_depth == png::BitDepth::Sixteen {
        (
            65535.0,
            buf.chunks_exact(2)
                .map(|c| f64::from(u16::from_be_bytes([c[0], c[1]])))
                .collect(),
        )
    } else {
        (255.0, buf.iter().map(|&b| f64::from(b)).collect())
    };
    Some((
        info.width as usize,
        info.height as usize,
        channels,
        alpha,
        max,
        values,
    ))
}

/// Every map folder of the corpus (a folder with a `map.yaml`; a map added
/// later is tested the same way): it loads; where this test can read its
/// image itself, every cell is the value map_server's rules give; a plan
/// between its two farthest places keeps the footprint free; it renders.
#[test]
fn every_map_of_the_corpus_loads_reads_right_plans_and_renders() {
    let mut tested = 0;
    for entry in std::fs::read_dir(corpus()).unwrap() {
        let dir = entry.unwrap().path();
        if !dir.join("map.yaml").is_file() {
            continue;
        }
        let w = World::load(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        let meta: std::collections::BTreeMap<String, serde_yaml_ng::Value> =
            serde_yaml_ng::from_str(&std::fs::read_to_string(dir.join("map.yaml")).unwrap())
                .unwrap();
        let image = dir.join(meta["image"].as_str().unwrap());
        let number = |k: &str, d: f64| {
            meta.get(k)
                .and_then(serde_yaml_ng::Value::as_f64)
                .unwrap_or(d)
        };
        let negate = number("negate", 0.0) != 0.0;
        let mode = meta
            .get("mode")
            .and_then(|m| m.as_str())
            .unwrap_or("trinary")
            .to_string();
        assert_eq!(
            (
                number("occupied_thresh", 0.65),
                number("free_thresh", 0.196)
            ),
            (0.65, 0.196)
        );
        if let Some((width, height, channels, alpha, max, px)) =
            read_image_independently(&std::fs::read(&image).unwrap())
        {
            let colours = channels - usize::from(alpha);
            let averaged = colours + usize::from(alpha && mode == "trinary");
            for row_top in 0..height {
                for col in 0..width {
                    let p = &px[(row_top * width + col) * channels..][..channels];
                    let shade = p[..averaged].iter().sum::<f64>() / averaged as f64 / max;
                    let opaque = !alpha || p[channels - 1] == max;
                    let row = height - 1 - row_top;
                    assert_eq!(
                        w.map().values()[row * width + col],
                        expected_value(shade, opaque, negate, &mode),
                        "{} ({col}, {row})",
                        dir.display()
                    );
                }
            }
        }
        check_far_plan(&w);
        let out = tempfile::tempdir().unwrap();
        render(
            &w,
            &Overlay {
                path: None,
                labels: true,
                crop: true,
            },
            &out.path().join("map.png"),
        )
        .unwrap();
        tested += 1;
    }
    // Stage's cave and MRPT's Málaga campus at least.
    assert!(tested >= 2, "{tested} maps");
}

#[test]
fn every_format_and_mode_reads_as_map_server_reads_it() {
    let (width, height, px) = cave_pixels();
    let map_yaml = |image: &str, extra: &str| {
        format!("image: {image}\nresolution: 0.032\norigin: [-8.0, -8.0, 0.0]\n{extra}")
    };
    // Each variant: file name, bytes, map.yaml extras, and the expected value of a pixel index.
    let mut p2 = format!("P2\n# the cave\n{width} {height}\n255\n");
    for row in px.chunks(width) {
        let line: Vec<String> = row.iter().map(u8::to_string).collect();
        p2.push_str(&line.join(" "));
        p2.push('\n');
    }
    let mut p5 = format!("P5\n{width} {height}\n255\n").into_bytes();
    p5.extend_from_slice(&px);
    let grey16: Vec<u8> = px
        .iter()
        .flat_map(|&v| (u16::from(v) * 257).to_be_bytes())
        .collect();
    // RGB for `negate: 1`: walls white, free space black, and two rows in
    // fifty tinted (averaging to 60: unknown).
    let rgb: Vec<u8> = px
        .iter()
        .enumerate()
        .flat_map(|(i, &v)| {
            if v > 128 && (i / width) % 50 < 2 {
                [10, 60, 110]
            } else {
                [255 - v, 255 - v, 255 - v]
            }
        })
        .collect();
    let rgb_shade = |i: usize| {
        let c = &rgb[3 * i..3 * i + 3];
        (f64::from(c[0]) + f64::from(c[1]) + f64::from(c[2])) / 3.0 / 255.0
    };
    // RGBA: light grey ramps in the free space (scaled values 0..4), two
    // transparent rows in fifty.
    let rgba: Vec<u8> = px
        .iter()
        .enumerate()
        .flat_map(|(i, &v)| {
            let grey = if v > 128 { 200 + (i % 55) as u8 } else { v };
            let alpha = if (i / width) % 50 < 2 { 0 } else { 255 };
            [grey, grey, grey, alpha]
        })
        .collect();
    let rgba_px = |i: usize| (f64::from(rgba[4 * i]) / 255.0, rgba[4 * i + 3] == 255);
    let mut bmp = Vec::new();
    // Raw mode: the value is the pixel; free space 0, walls 100.
    let raw: Vec<u8> = px.iter().map(|&v| if v > 128 { 0 } else { 100 }).collect();
    image::GrayImage::from_raw(width as u32, height as u32, raw.clone())
        .unwrap()
        .write_to(&mut std::io::Cursor::new(&mut bmp), image::ImageFormat::Bmp)
        .unwrap();
    type Expect<'a> = Box<dyn Fn(usize) -> i8 + 'a>;
    let grey = |i: usize| f64::from(px[i]) / 255.0;
    let variants: Vec<(&str, Vec<u8>, &str, Expect)> = vec![
        (
            "map.pgm",
            p5,
            "",
            Box::new(|i| expected_value(grey(i), true, false, "trinary")),
        ),
        (
            "map_p2.pgm",
            p2.into_bytes(),
            "",
            Box::new(|i| expected_value(grey(i), true, false, "trinary")),
        ),
        (
            "grey16.png",
            png_bytes(
                png::ColorType::Grayscale,
                png::BitDepth::Sixteen,
                width,
                height,
                &grey16,
            ),
            "",
            Box::new(|i| expected_value(grey(i), true, false, "trinary")),
        ),
        (
            "rgb.png",
            png_bytes(
                png::ColorType::Rgb,
                png::BitDepth::Eight,
                width,
                height,
                &rgb,
            ),
            "negate: 1\n",
            Box::new(|i| expected_value(rgb_shade(i), true, true, "trinary")),
        ),
        (
            "rgba.png",
            png_bytes(
                png::ColorType::Rgba,
                png::BitDepth::Eight,
                width,
                height,
                &rgba,
            ),
            "mode: scale\n",
            Box::new(|i| {
                let (s, opaque) = rgba_px(i);
                expected_value(s, opaque, false, "scale")
            }),
        ),
        (
            "raw.bmp",
            bmp,
            "mode: raw\n",
            Box::new(|i| expected_value(f64::from(raw[i]) / 255.0, true, false, "raw")),
        ),
    ];
    for (name, bytes, extra, expect) in variants {
        let (_dir, w) = cave_variant(name, &bytes, &map_yaml(name, extra));
        let values = w.map().values();
        for row_top in 0..height {
            for col in 0..width {
                let i = row_top * width + col;
                let row = height - 1 - row_top;
                assert_eq!(
                    values[row * width + col],
                    expect(i),
                    "{name} ({col}, {row})"
                );
            }
        }
        if name != "rgb.png" && name != "rgba.png" {
            check_far_plan(&w);
        }
    }
}

#[test]
fn a_coarse_map_and_a_rotated_origin() {
    let (width, height, px) = cave_pixels();
    let mut p5 = format!("P5\n{width} {height}\n255\n").into_bytes();
    p5.extend_from_slice(&px);
    // 0.1 m per cell: the cave is 50 m across; the places scale with it.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("map.pgm"), &p5).unwrap();
    std::fs::write(
        dir.path().join("map.yaml"),
        "image: map.pgm\nresolution: 0.1\norigin: [-25.0, -25.0, 0.0]\n",
    )
    .unwrap();
    let scale = 0.1 / 0.032;
    let places = "destinations:\n  a:\n    coords: {x: -22.9, y: -21.1}\n  b:\n    coords: {x: 21.1, y: 22.9}\n";
    std::fs::write(dir.path().join("places.yaml"), places).unwrap();
    std::fs::write(
        dir.path().join("robot.yaml"),
        format!(
            "radius: 0.3\nstart: {{x: {}, y: {}, yaw: 0.0}}\n",
            -7.34 * scale,
            -6.74 * scale
        ),
    )
    .unwrap();
    let w = World::load(dir.path()).unwrap();
    assert!(w.warnings().is_empty(), "{:?}", w.warnings());
    check_far_plan(&w);
    // The same map turned by 90° about its lower-left corner at (10, 5):
    // pixel (col, row) lies at (10 − (row + ½)·r, 5 + (col + ½)·r).
    std::fs::write(
        dir.path().join("map.yaml"),
        format!(
            "image: map.pgm\nresolution: 0.1\norigin: [10.0, 5.0, {}]\n",
            std::f64::consts::FRAC_PI_2
        ),
    )
    .unwrap();
    let turn = |x: f64, y: f64| (10.0 - (y + 25.0), 5.0 + (x + 25.0));
    let (ax, ay) = turn(-22.9, -21.1);
    let (bx, by) = turn(21.1, 22.9);
    let (sx, sy) = turn(-7.34 * scale, -6.74 * scale);
    std::fs::write(
        dir.path().join("places.yaml"),
        format!("destinations:\n  a:\n    coords: {{x: {ax}, y: {ay}}}\n  b:\n    coords: {{x: {bx}, y: {by}}}\n"),
    )
    .unwrap();
    std::fs::write(
        dir.path().join("robot.yaml"),
        format!("radius: 0.3\nstart: {{x: {sx}, y: {sy}, yaw: 0.0}}\n"),
    )
    .unwrap();
    let turned = World::load(dir.path()).unwrap();
    assert!(turned.warnings().is_empty(), "{:?}", turned.warnings());
    let (lo, hi) = turned.map().bounds();
    assert!(
        (lo.x - -40.0).abs() < 1e-9 && (hi.x - 10.0).abs() < 1e-9,
        "{lo:?} {hi:?}"
    );
    assert!(
        (lo.y - 5.0).abs() < 1e-9 && (hi.y - 55.0).abs() < 1e-9,
        "{lo:?} {hi:?}"
    );
    for (col, row) in [(0, 0), (120, 40), (499, 250), (260, 499)] {
        let p = Point::new(
            10.0 - (row as f64 + 0.5) * 0.1,
            5.0 + (col as f64 + 0.5) * 0.1,
        );
        assert_eq!(
            turned.map().cell_at(p),
            Some(w.map().cell(col, row)),
            "({col}, {row})"
        );
    }
    check_far_plan(&turned);
}

/// A map that holds every place of the authors' configuration: open floor
/// from −20 to 16 m in x and −15 to 7 m in y, walled around.
fn authors_floor(dir: &Path) {
    let (w, h) = (720usize, 440usize);
    let mut px = vec![254u8; w * h];
    for y in 0..h {
        for x in 0..w {
            if x < 4 || y < 4 || x >= w - 4 || y >= h - 4 {
                px[y * w + x] = 0;
            }
        }
    }
    let mut p5 = format!("P5\n{w} {h}\n255\n").into_bytes();
    p5.extend_from_slice(&px);
    std::fs::write(dir.join("floor.pgm"), p5).unwrap();
    std::fs::write(
        dir.join("map.yaml"),
        "image: floor.pgm\nresolution: 0.05\norigin: [-20.0, -15.0, 0.0]\n",
    )
    .unwrap();
}

#[test]
fn the_authors_sil_config_loads_unchanged_as_the_places_file() {
    let dir = tempfile::tempdir().unwrap();
    authors_floor(dir.path());
    let config = std::fs::read(corpus().join("sil-authors/sil_config.yaml")).unwrap();
    std::fs::write(dir.path().join("sil_config.yaml"), &config).unwrap();
    let w = World::load(dir.path()).unwrap();
    assert_eq!(w.places().len(), 18);
    assert_eq!(
        w.sil_config(),
        Some(dir.path().join("sil_config.yaml").as_path())
    );
    assert_eq!(w.find_places("the server room", 0.5)[0].key, "server_room");
    assert_eq!(
        w.find_places("doctoral researchers office", 0.5)[0].key,
        "phd_office"
    );
    // The same file named places.yaml reads the same.
    std::fs::rename(
        dir.path().join("sil_config.yaml"),
        dir.path().join("places.yaml"),
    )
    .unwrap();
    let again = World::load(dir.path()).unwrap();
    assert_eq!(again.places(), w.places());
    assert!(again.sil_config().is_some());
    // One misspelt section is refused, with the nearest section named.
    let text = String::from_utf8(config)
        .unwrap()
        .replace("\ntopics:\n", "\ntopic:\n");
    std::fs::write(dir.path().join("places.yaml"), text).unwrap();
    let err = World::load(dir.path()).unwrap_err().to_string();
    assert!(
        err.contains("`topic`: unknown key") && err.contains("did you mean `topics`?"),
        "{err}"
    );
}

#[test]
fn a_live_occupancy_grid_matches_the_file_it_was_built_from() {
    let (width, height, px) = cave_pixels();
    // The grid a map_server would publish for cave.png, computed here.
    let mut data = vec![0i8; width * height];
    for row_top in 0..height {
        for col in 0..width {
            let shade = f64::from(px[row_top * width + col]) / 255.0;
            data[(height - 1 - row_top) * width + col] =
                expected_value(shade, true, false, "trinary");
        }
    }
    let grid = OccupancyGrid {
        width,
        height,
        resolution: 0.032,
        origin: Pose {
            x: -8.0,
            y: -8.0,
            yaw: 0.0,
        },
        data,
    };
    let from_file = World::load(&corpus().join("stage-cave")).unwrap();
    let live = World::from_grid("cave-live", grid.clone(), &corpus().join("stage-cave")).unwrap();
    assert_eq!(live.map().values(), from_file.map().values());
    for row in 0..height {
        for col in 0..width {
            assert_eq!(live.map().cell(col, row), from_file.map().cell(col, row));
            assert_eq!(
                live.map().clearance(col, row),
                from_file.map().clearance(col, row)
            );
        }
    }
    assert_eq!(live.map().to_grid(), grid);
    assert_eq!(live.places(), from_file.places());
    check_far_plan(&live);
}
