//! The FMU icon, drawn pixel by pixel and encoded with the `png` crate.

/// Encodes `rgb` (row-major, 3 bytes a pixel) of `w × h` pixels as an 8-bit RGB PNG.
pub fn encode(w: u32, h: u32, rgb: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    let mut e = png::Encoder::new(&mut out, w, h);
    e.set_color(png::ColorType::Rgb);
    e.set_depth(png::BitDepth::Eight);
    let mut writer = e
        .write_header()
        .expect("a PNG header of a valid size, written to memory");
    writer
        .write_image_data(rgb)
        .expect("w × h × 3 bytes of image data, written to memory");
    writer.finish().expect("written to memory");
    out
}

/// The FMU icon: a driver's seat on a tilted motion platform with its actuators, on a
/// light background.
pub fn icon() -> Vec<u8> {
    let (w, h) = (128u32, 128u32);
    let mut px = vec![0xf4u8; (w * h * 3) as usize];
    let mut set = |x: i32, y: i32, c: [u8; 3]| {
        if (0..w as i32).contains(&x) && (0..h as i32).contains(&y) {
            let i = ((y as u32 * w + x as u32) * 3) as usize;
            px[i..i + 3].copy_from_slice(&c);
        }
    };
    let blue = [0x1f, 0x5f, 0xa8];
    let grey = [0x50, 0x50, 0x58];
    let orange = [0xe0, 0x7a, 0x1f];
    // base
    for x in 14..114 {
        for y in 108..116 {
            set(x, y, grey);
        }
    }
    // platform top, tilted by ~10°
    let tilt = 0.17f64;
    let (cx, cy) = (64.0, 62.0);
    for u in -46..=46 {
        for v in -4..=4 {
            let (uf, vf) = (f64::from(u), f64::from(v));
            let x = cx + uf * tilt.cos() - vf * tilt.sin();
            let y = cy + uf * tilt.sin() + vf * tilt.cos();
            set(x.round() as i32, y.round() as i32, blue);
        }
    }
    // actuators: lines from the base to the platform corners
    for (bx, px_) in [(24.0, -40.0), (52.0, -14.0), (76.0, 14.0), (104.0, 40.0)] {
        let tx = cx + px_ * tilt.cos();
        let ty = cy + px_ * tilt.sin() + 4.0;
        for k in 0..=200 {
            let t = f64::from(k) / 200.0;
            let x = bx + (tx - bx) * t;
            let y = 108.0 + (ty - 108.0) * t;
            for d in -2..=2 {
                set(x.round() as i32 + d, y.round() as i32, grey);
            }
        }
    }
    // seat on the platform
    for u in -18..=10 {
        for v in -30..=-6 {
            let inside = (u < -8) || (v > -14);
            if inside {
                let (uf, vf) = (f64::from(u), f64::from(v));
                let x = cx + uf * tilt.cos() - vf * tilt.sin();
                let y = cy + uf * tilt.sin() + vf * tilt.cos();
                set(x.round() as i32, y.round() as i32, orange);
            }
        }
    }
    encode(w, h, &px)
}

#[cfg(test)]
mod tests {
    #[test]
    fn icon_decodes_to_its_pixels() {
        let p = super::icon();
        assert_eq!(&p[..8], b"\x89PNG\r\n\x1a\n");
        let mut r = png::Decoder::new(std::io::Cursor::new(&p))
            .read_info()
            .unwrap();
        let mut buf = vec![0; r.output_buffer_size().unwrap()];
        let info = r.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (128, 128));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(&buf[..3], &[0xf4, 0xf4, 0xf4], "the background");
        // A pixel of the base bar (grey, x 14..114, y 108..116).
        let i = (110 * 128 + 64) * 3;
        assert_eq!(&buf[i..i + 3], &[0x50, 0x50, 0x58]);
    }
}
