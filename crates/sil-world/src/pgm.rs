//! Reading and writing PGM images (P5 binary and P2 ASCII), as map_server uses.

use crate::error::{malformed, Result};

/// A greyscale image, row 0 at the top (as stored in the file).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Gray {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Largest value a pixel may take (255 for 8-bit images).
    pub maxval: u16,
    /// Row-major pixels.
    pub pixels: Vec<u16>,
}

/// Parses a PGM file; errors are [`Error::Malformed`](crate::Error::Malformed), which the caller
/// puts in context.
pub fn parse(bytes: &[u8]) -> Result<Gray> {
    let mut pos = 0usize;
    let magic = token(bytes, &mut pos).ok_or_else(|| malformed("empty file, not a PGM image"))?;
    let binary = match magic.as_slice() {
        b"P5" => true,
        b"P2" => false,
        other => {
            return Err(malformed(format!(
                "not a PGM image (magic {:?}, expected P5 or P2)",
                String::from_utf8_lossy(other)
            )))
        }
    };
    let mut number = |what: &str| -> Result<usize> {
        let t = token(bytes, &mut pos)
            .ok_or_else(|| malformed(format!("header ends before {what}")))?;
        std::str::from_utf8(&t)
            .ok()
            .and_then(|s| s.parse::<usize>().ok())
            .ok_or_else(|| malformed(format!("bad {what} {:?}", String::from_utf8_lossy(&t))))
    };
    let width = number("width")?;
    let height = number("height")?;
    let maxval = number("maxval")?;
    if width == 0 || height == 0 {
        return Err(malformed(format!("empty image ({width}×{height})")));
    }
    if maxval == 0 || maxval > 65535 {
        return Err(malformed(format!("maxval {maxval} outside 1..=65535")));
    }
    let n = width
        .checked_mul(height)
        .filter(|n| *n <= 100_000_000)
        .ok_or_else(|| malformed("image too large"))?;
    let pixels = if binary {
        // Exactly one whitespace byte separates the header from the raster.
        pos += 1;
        let bytes_per = if maxval > 255 { 2 } else { 1 };
        let raster = bytes.get(pos..).unwrap_or(&[]);
        if raster.len() < n * bytes_per {
            return Err(malformed(format!(
                "raster holds {} bytes, {width}×{height} needs {}",
                raster.len(),
                n * bytes_per
            )));
        }
        if bytes_per == 1 {
            raster[..n].iter().map(|&b| u16::from(b)).collect()
        } else {
            raster[..2 * n]
                .chunks_exact(2)
                .map(|c| u16::from_be_bytes([c[0], c[1]]))
                .collect()
        }
    } else {
        let mut px = Vec::with_capacity(n);
        for i in 0..n {
            let v = number("pixel")
                .map_err(|_| malformed(format!("raster ends at pixel {i} of {n}")))?;
            px.push(v.min(maxval) as u16);
        }
        px
    };
    if pixels.iter().any(|&p| usize::from(p) > maxval) {
        return Err(malformed(format!("a pixel exceeds maxval {maxval}")));
    }
    Ok(Gray {
        width,
        height,
        maxval: maxval as u16,
        pixels,
    })
}

/// Next whitespace-separated header token, skipping `#` comments.
fn token(bytes: &[u8], pos: &mut usize) -> Option<Vec<u8>> {
    loop {
        while *pos < bytes.len() && bytes[*pos].is_ascii_whitespace() {
            *pos += 1;
        }
        if *pos < bytes.len() && bytes[*pos] == b'#' {
            while *pos < bytes.len() && bytes[*pos] != b'\n' {
                *pos += 1;
            }
            continue;
        }
        break;
    }
    let start = *pos;
    while *pos < bytes.len() && !bytes[*pos].is_ascii_whitespace() {
        *pos += 1;
    }
    (*pos > start).then(|| bytes[start..*pos].to_vec())
}

/// Encodes an 8-bit image as binary PGM (P5).
pub fn encode_p5(width: usize, height: usize, pixels: &[u8]) -> Vec<u8> {
    let mut out = format!("P5\n{width} {height}\n255\n").into_bytes();
    out.extend_from_slice(pixels);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn p5_and_p2_parse_to_the_same_image() {
        let p5 = encode_p5(3, 2, &[0, 128, 255, 10, 20, 30]);
        let p2 = b"P2\n# a comment\n3 2\n255\n0 128 255\n10 20 30\n";
        assert_eq!(parse(&p5).unwrap(), parse(p2).unwrap());
        assert_eq!(parse(&p5).unwrap().pixels, vec![0, 128, 255, 10, 20, 30]);
    }

    #[test]
    fn malformed_images_are_errors() {
        assert!(parse(b"").is_err());
        assert!(parse(b"P6\n1 1\n255\n\x00\x00\x00").is_err());
        assert!(parse(b"P5\n4 4\n255\n\x00\x00")
            .unwrap_err()
            .to_string()
            .contains("raster"));
        assert!(parse(b"P2\n2 2\n255\n1 2 3").is_err());
        assert!(parse(b"P5\n0 4\n255\n").is_err());
        assert!(parse(b"P5\nx 4\n255\n").is_err());
    }

    #[test]
    fn sixteen_bit_p5() {
        let mut bytes = b"P5\n2 1\n65535\n".to_vec();
        bytes.extend_from_slice(&[0x01, 0x00, 0xff, 0xff]);
        assert_eq!(parse(&bytes).unwrap().pixels, vec![256, 65535]);
    }
}
