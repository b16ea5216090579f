//! The occupancy image of a map, in every format `map_server` reads: PGM
//! (P5 binary and P2 ASCII, with any `maxval`, by [`crate::pgm`]), and PNG
//! (grey, grey + alpha, RGB, RGBA; 8 or 16 bits), BMP and PPM (P6, P3) by
//! the `image` crate. The format is told by the file's first bytes, not by
//! its name.

use crate::error::{malformed, Result};
use crate::pgm;

/// The pixels of an occupancy image, row 0 at the top, channels interleaved.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pixels {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Colour channels per pixel: 1 (grey) or 3 (RGB).
    pub colours: usize,
    /// Whether an alpha channel follows the colour channels.
    pub alpha: bool,
    /// The largest value of a channel (255 for 8-bit images, 65535 for 16-bit).
    pub max: u16,
    /// `width × height × (colours + alpha)` channel values.
    pub data: Vec<u16>,
}

/// The largest image accepted, in pixels (a 10 000 × 10 000 map at 5 cm is 500 m across).
pub const MAX_PIXELS: usize = 100_000_000;

impl Pixels {
    /// Channels per pixel, alpha included.
    pub fn channels(&self) -> usize {
        self.colours + usize::from(self.alpha)
    }

    /// The channel values of pixel `(x, y)` (y from the top).
    pub fn pixel(&self, x: usize, y: usize) -> &[u16] {
        let n = self.channels();
        let i = (y * self.width + x) * n;
        &self.data[i..i + n]
    }
}

impl From<pgm::Gray> for Pixels {
    fn from(g: pgm::Gray) -> Self {
        Self {
            width: g.width,
            height: g.height,
            colours: 1,
            alpha: false,
            max: g.maxval,
            data: g.pixels,
        }
    }
}

/// Decodes an occupancy image; errors are [`Error::Malformed`](crate::Error::Malformed), which the
/// caller puts in context (file and field).
pub fn decode(bytes: &[u8]) -> Result<Pixels> {
    if bytes.starts_with(b"P5") || bytes.starts_with(b"P2") {
        return pgm::parse(bytes).map(Pixels::from);
    }
    let format = image::guess_format(bytes).map_err(|_| {
        let shown: String = bytes
            .iter()
            .take(8)
            .map(|&b| if b.is_ascii_graphic() || b == b' ' { b as char } else { '.' })
            .collect();
        malformed(format!(
            "not an image map_server reads (the file starts with {shown:?}; expected PGM, PNG or BMP)"
        ))
    })?;
    if !matches!(
        format,
        image::ImageFormat::Png | image::ImageFormat::Bmp | image::ImageFormat::Pnm
    ) {
        return Err(malformed(format!(
            "{format:?} images are not read; use PGM, PNG or BMP"
        )));
    }
    let mut reader = image::ImageReader::with_format(std::io::Cursor::new(bytes), format);
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(100_000);
    limits.max_image_height = Some(100_000);
    limits.max_alloc = Some(2 * 1024 * 1024 * 1024);
    reader.limits(limits);
    let img = reader
        .decode()
        .map_err(|e| malformed(format!("cannot decode the {format:?} image: {e}")))?;
    let (width, height) = (img.width() as usize, img.height() as usize);
    if width == 0 || height == 0 {
        return Err(malformed(format!("empty image ({width}×{height})")));
    }
    if width.saturating_mul(height) > MAX_PIXELS {
        return Err(malformed(format!(
            "image too large ({width}×{height}, at most {MAX_PIXELS} pixels)"
        )));
    }
    use image::DynamicImage as D;
    let (colours, alpha, max, data): (usize, bool, u16, Vec<u16>) = match img {
        D::ImageLuma8(b) => (1, false, 255, widen(b.into_raw())),
        D::ImageLumaA8(b) => (1, true, 255, widen(b.into_raw())),
        D::ImageRgb8(b) => (3, false, 255, widen(b.into_raw())),
        D::ImageRgba8(b) => (3, true, 255, widen(b.into_raw())),
        D::ImageLuma16(b) => (1, false, 65535, b.into_raw()),
        D::ImageLumaA16(b) => (1, true, 65535, b.into_raw()),
        D::ImageRgb16(b) => (3, false, 65535, b.into_raw()),
        D::ImageRgba16(b) => (3, true, 65535, b.into_raw()),
        other => (3, true, 65535, other.into_rgba16().into_raw()),
    };
    Ok(Pixels {
        width,
        height,
        colours,
        alpha,
        max,
        data,
    })
}

fn widen(bytes: Vec<u8>) -> Vec<u16> {
    bytes.into_iter().map(u16::from).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(color: png::ColorType, depth: png::BitDepth, w: u32, h: u32, data: &[u8]) -> Vec<u8> {
        let mut out = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut out, w, h);
            enc.set_color(color);
            enc.set_depth(depth);
            let mut writer = enc.write_header().unwrap();
            writer.write_image_data(data).unwrap();
        }
        out
    }

    #[test]
    fn png_of_every_colour_type_decodes_to_its_channels() {
        let grey = png(
            png::ColorType::Grayscale,
            png::BitDepth::Eight,
            2,
            1,
            &[0, 254],
        );
        let p = decode(&grey).unwrap();
        assert_eq!(
            (p.colours, p.alpha, p.max, p.data.clone()),
            (1, false, 255, vec![0, 254])
        );
        let rgba = png(
            png::ColorType::Rgba,
            png::BitDepth::Eight,
            1,
            1,
            &[10, 20, 30, 0],
        );
        let p = decode(&rgba).unwrap();
        assert_eq!(
            (p.colours, p.alpha, p.pixel(0, 0)),
            (3, true, &[10, 20, 30, 0][..])
        );
        let grey16 = png(
            png::ColorType::Grayscale,
            png::BitDepth::Sixteen,
            1,
            1,
            &[0xff, 0x00],
        );
        let p = decode(&grey16).unwrap();
        assert_eq!((p.max, p.data.clone()), (65535, vec![0xff00]));
    }

    #[test]
    fn unknown_and_broken_files_are_clear_errors() {
        assert!(decode(b"GIF89a....")
            .unwrap_err()
            .to_string()
            .contains("Gif"));
        assert!(decode(b"hello world")
            .unwrap_err()
            .to_string()
            .contains("\"hello wo\""));
        let mut truncated = png(
            png::ColorType::Grayscale,
            png::BitDepth::Eight,
            4,
            4,
            &[9; 16],
        );
        truncated.truncate(truncated.len() / 2);
        assert!(decode(&truncated)
            .unwrap_err()
            .to_string()
            .contains("cannot decode"));
        assert!(decode(b"").is_err());
    }
}
