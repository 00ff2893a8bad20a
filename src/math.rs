//! The transcendental functions of the whole model, from the pure-Rust `libm` crate (a port of
//! musl's libm), so that every platform computes the same bits: `f64::sin` and its kin call
//! the platform's C library (glibc on Linux, the mingw/msvcrt runtime on Windows, libSystem on
//! macOS), and those differ in the last bits. `tests/python/test_platforms.py` hashes every
//! output of each algorithm on linux64, aarch64-linux (qemu) and win64 (wine) and requires the
//! hashes to be equal; `tests/libm_only.rs` keeps `f64`'s own transcendental methods out of
//! `src/`. `sqrt`, `abs`, `floor`, `powi` and the arithmetic are IEEE-exact or the same code
//! everywhere and stay `f64`'s.

/// sin x (x in rad).
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x (x in rad).
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// (sin x, cos x).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// tan x (x in rad).
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

/// atan2(y, x) in (−π, π], called like `f64::atan2`: `atan2(y, x)`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// asin x.
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// acos x.
#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// atan x.
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// eˣ.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// Natural logarithm.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// tanh x.
#[inline]
pub fn tanh(x: f64) -> f64 {
    libm::tanh(x)
}

/// xʸ (`f64::powf`).
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// ∛x.
#[inline]
pub fn cbrt(x: f64) -> f64 {
    libm::cbrt(x)
}

/// √(x² + y²) without undue overflow.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_the_platform_to_a_few_ulp_and_exactly_where_exact() {
        let close =
            |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(1e-300);
        for i in -200..=200 {
            let x = 0.037 * f64::from(i) + 1e-3;
            assert!(close(sin(x), x.sin()) && close(cos(x), x.cos()), "{x}");
            assert!(close(tanh(x), x.tanh()) && close(exp(x), x.exp()), "{x}");
            assert!(
                close(atan2(x, 0.7), x.atan2(0.7)) && close(tan(x / 4.0), (x / 4.0).tan()),
                "{x}"
            );
            let (s, c) = sin_cos(x);
            assert!(s == sin(x) && c == cos(x));
        }
        assert_eq!(sin(0.0), 0.0);
        assert_eq!(cos(0.0), 1.0);
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(atan2(0.0, -1.0), std::f64::consts::PI);
        assert_eq!(pow(2.0, 10.0), 1024.0);
        assert_eq!(hypot(3.0, 4.0), 5.0);
        assert_eq!(ln(1.0), 0.0);
        assert_eq!(cbrt(27.0), 3.0);
    }
}
