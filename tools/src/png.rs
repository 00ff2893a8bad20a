//! A minimal PNG writer (RGB, 8 bit, zlib "stored" blocks): enough for the FMU icon
//! without an image dependency.

fn crc32(data: &[u8]) -> u32 {
    let mut c = 0xffff_ffffu32;
    for &b in data {
        c ^= u32::from(b);
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

fn adler32(data: &[u8]) -> u32 {
    let (mut a, mut b) = (1u32, 0u32);
    for &x in data {
        a = (a + u32::from(x)) % 65_521;
        b = (b + a) % 65_521;
    }
    (b << 16) | a
}

fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let mut c = kind.to_vec();
    c.extend_from_slice(data);
    out.extend_from_slice(&c);
    out.extend_from_slice(&crc32(&c).to_be_bytes());
}

/// Encodes `rgb` (row-major, 3 bytes a pixel) of `w × h` pixels.
pub fn encode(w: u32, h: u32, rgb: &[u8]) -> Vec<u8> {
    let mut raw = Vec::with_capacity((w as usize * 3 + 1) * h as usize);
    for row in rgb.chunks(w as usize * 3) {
        raw.push(0); // filter: none
        raw.extend_from_slice(row);
    }
    let mut z = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = raw.chunks(65_535).collect();
    for (i, b) in blocks.iter().enumerate() {
        z.push(u8::from(i + 1 == blocks.len()));
        z.extend_from_slice(&(b.len() as u16).to_le_bytes());
        z.extend_from_slice(&(!(b.len() as u16)).to_le_bytes());
        z.extend_from_slice(b);
    }
    z.extend_from_slice(&adler32(&raw).to_be_bytes());
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &z);
    chunk(&mut out, b"IEND", &[]);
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
    fn crc_of_iend_is_the_well_known_value() {
        assert_eq!(super::crc32(b"IEND"), 0xae42_6082);
        assert_eq!(super::adler32(b"Wikipedia"), 0x11e6_0398);
    }

    #[test]
    fn icon_is_a_png() {
        let p = super::icon();
        assert_eq!(&p[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(&p[p.len() - 8..p.len() - 4], b"IEND");
    }
}
