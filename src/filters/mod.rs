//! Linear time-invariant blocks and their exact (zero-order-hold) discretisation.
//!
//! A continuous block `ẋ = A x + B u`, `y = C x + D u` is turned, for a sample time h, into
//! `x_{k+1} = Φ x_k + Γ u_k` with `Φ = e^{Ah}` and `Γ = ∫₀ʰ e^{As} ds · B`: exact when the
//! input is held constant over the step (ZOH), which is what an FMI master does between
//! communication points. The result is therefore independent of how a constant input is
//! chopped into steps, up to rounding.
//!
//! Design (coefficients) is separate from state, as in idsp: [`StateSpace`] is the
//! continuous description, [`Discrete`] the coefficients for one h, and the state is a plain
//! `SVector` owned by the caller. Everything is statically sized: no step allocates.

use nalgebra::{SMatrix, SVector};

/// A continuous-time LTI block with N states, M inputs and P outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateSpace<const N: usize, const M: usize, const P: usize> {
    pub a: SMatrix<f64, N, N>,
    pub b: SMatrix<f64, N, M>,
    pub c: SMatrix<f64, P, N>,
    pub d: SMatrix<f64, P, M>,
}

/// The ZOH discretisation of a [`StateSpace`] for one sample time `h` (s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Discrete<const N: usize, const M: usize, const P: usize> {
    /// Sample time the coefficients were computed for, s.
    pub h: f64,
    pub phi: SMatrix<f64, N, N>,
    pub gamma: SMatrix<f64, N, M>,
    pub c: SMatrix<f64, P, N>,
    pub d: SMatrix<f64, P, M>,
}

impl<const N: usize, const M: usize, const P: usize> StateSpace<N, M, P> {
    /// The block with every matrix zero (to be filled in).
    pub fn zeros() -> Self {
        StateSpace {
            a: SMatrix::zeros(),
            b: SMatrix::zeros(),
            c: SMatrix::zeros(),
            d: SMatrix::zeros(),
        }
    }

    /// Exact ZOH discretisation for sample time `h > 0`.
    ///
    /// `Φ = e^{Ah}` and `Ψ = ∫₀ʰ e^{As} ds` are computed together by a Taylor series on
    /// `h/2^k` (with `‖A h/2^k‖₁ ≤ 1/2`, where 18 terms reach machine precision) and k
    /// doublings `Ψ(2t) = (I + Φ(t)) Ψ(t)`, `Φ(2t) = Φ(t)²`. This works for singular `A`
    /// (integrators), where `A⁻¹(Φ − I)` would not. Then `Γ = Ψ B`.
    pub fn discretize(&self, h: f64) -> Discrete<N, M, P> {
        let (phi, psi) = exp_and_integral(&self.a, h);
        Discrete {
            h,
            phi,
            gamma: psi * self.b,
            c: self.c,
            d: self.d,
        }
    }

    /// The DC gain `D − C A⁻¹ B`, or `None` when A is singular.
    pub fn dc_gain(&self) -> Option<SMatrix<f64, P, M>> {
        let inv = self.a.try_inverse()?;
        Some(self.d - self.c * inv * self.b)
    }
}

impl<const N: usize, const M: usize, const P: usize> Discrete<N, M, P> {
    /// Advances the state over one sample with the input held at `u`, and returns the output
    /// at the end of the sample, `y = C x_{k+1} + D u`.
    #[inline]
    pub fn step(&self, x: &mut SVector<f64, N>, u: &SVector<f64, M>) -> SVector<f64, P> {
        *x = self.phi * *x + self.gamma * u;
        self.c * *x + self.d * u
    }

    /// The output for state `x` and input `u` without advancing: `y = C x + D u`.
    #[inline]
    pub fn output(&self, x: &SVector<f64, N>, u: &SVector<f64, M>) -> SVector<f64, P> {
        self.c * x + self.d * u
    }
}

/// `(e^{Ah}, ∫₀ʰ e^{As} ds)` by scaled Taylor series and doubling; see [`StateSpace::discretize`].
pub fn exp_and_integral<const N: usize>(
    a: &SMatrix<f64, N, N>,
    h: f64,
) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
    let norm = (a * h).abs().row_sum().max() + f64::MIN_POSITIVE;
    let mut k = 0u32;
    let mut t = h;
    while norm / f64::from(2u32.pow(k.min(31))) > 0.5 && k < 60 {
        k += 1;
    }
    t /= 2f64.powi(k as i32);
    let at = a * t;
    let eye = SMatrix::<f64, N, N>::identity();
    // Φ = Σ (At)^j / j!,   Ψ = t Σ (At)^j / (j+1)!
    let mut term = eye;
    let mut phi = eye;
    let mut psi = eye;
    for j in 1..=18 {
        term = term * at / f64::from(j);
        phi += term;
        psi += term / f64::from(j + 1);
    }
    psi *= t;
    for _ in 0..k {
        psi = (eye + phi) * psi;
        phi = phi * phi;
    }
    (phi, psi)
}

/// A single-input single-output block from its transfer function
/// `N(s)/D(s)`, coefficients highest power first, `den.len() == N + 1`, `num.len() ≤ N + 1`
/// (proper). Realised in controllable canonical form: `D` monic after division by its
/// leading coefficient, `d = n_N`, `c_i = n_i − d·a_i`. Returns `None` if the leading
/// denominator coefficient is zero or the lengths do not fit.
pub fn from_transfer_function<const N: usize>(
    num: &[f64],
    den: &[f64],
) -> Option<StateSpace<N, 1, 1>> {
    if den.len() != N + 1 || num.len() > N + 1 || den[0] == 0.0 {
        return None;
    }
    // a[i], n[i]: coefficient of s^i, with D monic.
    let lead = den[0];
    let a = |i: usize| den[N - i] / lead;
    let n = |i: usize| {
        let off = N + 1 - num.len();
        if N - i >= off {
            num[N - i - off] / lead
        } else {
            0.0
        }
    };
    let d = n(N);
    let mut sys = StateSpace::<N, 1, 1> {
        a: SMatrix::zeros(),
        b: SMatrix::zeros(),
        c: SMatrix::zeros(),
        d: SMatrix::<f64, 1, 1>::new(d),
    };
    for i in 0..N {
        if i + 1 < N {
            sys.a[(i, i + 1)] = 1.0;
        }
        sys.a[(N - 1, i)] = -a(i);
        sys.c[(0, i)] = n(i) - d * a(i);
    }
    sys.b[(N - 1, 0)] = 1.0;
    Some(sys)
}

/// Second-order high-pass `s²/(s² + 2ζωs + ω²)` with the position-friendly states of
/// docs/algorithms.md §2.3: `q̇₁ = q₂`, `q̇₂ = −ω²q₁ − 2ζωq₂ + u`, `y = u − ω²q₁ − 2ζωq₂`.
/// Because `q₁ = u/(s² + 2ζωs + ω²)` is the double integral of `y`, the states are the
/// position (q₁) and velocity (q₂) that the high-passed acceleration produces.
pub fn high_pass_2(zeta: f64, omega: f64) -> StateSpace<2, 1, 1> {
    StateSpace {
        a: SMatrix::<f64, 2, 2>::new(0.0, 1.0, -omega * omega, -2.0 * zeta * omega),
        b: SMatrix::<f64, 2, 1>::new(0.0, 1.0),
        c: SMatrix::<f64, 1, 2>::new(-omega * omega, -2.0 * zeta * omega),
        d: SMatrix::<f64, 1, 1>::new(1.0),
    }
}

/// Second-order low-pass `ω²/(s² + 2ζωs + ω²)`: `q̇₁ = q₂`, `q̇₂ = −ω²q₁ − 2ζωq₂ + ω²u`,
/// `y = q₁` (docs/algorithms.md §2.3).
pub fn low_pass_2(zeta: f64, omega: f64) -> StateSpace<2, 1, 1> {
    StateSpace {
        a: SMatrix::<f64, 2, 2>::new(0.0, 1.0, -omega * omega, -2.0 * zeta * omega),
        b: SMatrix::<f64, 2, 1>::new(0.0, omega * omega),
        c: SMatrix::<f64, 1, 2>::new(1.0, 0.0),
        d: SMatrix::<f64, 1, 1>::new(0.0),
    }
}

/// First-order high-pass `s/(s + ω)`: `ẋ = −ωx + u`, `y = u − ωx`. Its state is the
/// integral of the output, `x = u/(s + ω)` (docs/algorithms.md §2.3).
pub fn high_pass_1(omega: f64) -> StateSpace<1, 1, 1> {
    StateSpace {
        a: SMatrix::<f64, 1, 1>::new(-omega),
        b: SMatrix::<f64, 1, 1>::new(1.0),
        c: SMatrix::<f64, 1, 1>::new(-omega),
        d: SMatrix::<f64, 1, 1>::new(1.0),
    }
}

/// First-order low-pass `ω/(s + ω)`: `ẋ = −ωx + ωu`, `y = x`.
pub fn low_pass_1(omega: f64) -> StateSpace<1, 1, 1> {
    StateSpace {
        a: SMatrix::<f64, 1, 1>::new(-omega),
        b: SMatrix::<f64, 1, 1>::new(omega),
        c: SMatrix::<f64, 1, 1>::new(1.0),
        d: SMatrix::<f64, 1, 1>::new(0.0),
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::math;
    use nalgebra::{SVector, Vector1};

    /// `C (jωI − A)⁻¹ B + D` of a SISO block, for frequency-response checks.
    pub(crate) fn freq_response<const N: usize>(
        sys: &StateSpace<N, 1, 1>,
        w: f64,
    ) -> nalgebra::Complex<f64> {
        use nalgebra::{Complex, DMatrix};
        let c = |v: &f64| Complex::new(*v, 0.0);
        let a = DMatrix::from_iterator(N, N, sys.a.iter().map(c));
        let m = DMatrix::<Complex<f64>>::identity(N, N) * Complex::new(0.0, w) - a;
        let b = DMatrix::from_iterator(N, 1, sys.b.iter().map(c));
        let x = m.lu().solve(&b).unwrap();
        let cm = DMatrix::from_iterator(1, N, sys.c.iter().map(c));
        (cm * x)[(0, 0)] + sys.d[0]
    }

    fn run<const N: usize>(
        sys: &StateSpace<N, 1, 1>,
        h: f64,
        t_end: f64,
        u: f64,
    ) -> (f64, SVector<f64, N>) {
        let d = sys.discretize(h);
        let mut x = SVector::<f64, N>::zeros();
        let mut y = 0.0;
        let n = (t_end / h).round() as usize;
        for _ in 0..n {
            y = d.step(&mut x, &Vector1::new(u))[0];
        }
        (y, x)
    }

    #[test]
    fn first_order_low_pass_step_is_exact() {
        // y(t) = 1 − e^{−ωt}: ZOH is exact for a step input at any h.
        for &h in &[1e-3, 0.01, 0.37] {
            let (y, _) = run(&low_pass_1(2.0), h, 1.11 * h * (1.0 / h).round(), 1.0);
            let t = (1.11 * h * (1.0 / h).round() / h).round() * h;
            assert!((y - (1.0 - math::exp(-2.0 * t))).abs() < 1e-12, "h={h}");
        }
    }

    #[test]
    fn second_order_high_pass_step_matches_analytic() {
        // Step response of s²/(s²+2ζωs+ω²), ζ = 0.75, ω = 1: the states are the double and
        // single integral of y, so q₁(t) is the step response of 1/(s²+2ζωs+ω²):
        // q₁ = 1 − e^{−ζt}(cos(ωd t) + ζ/ωd sin(ωd t)) with ω = 1.
        let (zeta, t) = (0.75f64, 3.0);
        let wd = (1.0 - zeta * zeta).sqrt();
        let q1 = 1.0 - math::exp(-zeta * t) * (math::cos(wd * t) + zeta / wd * math::sin(wd * t));
        let y = math::exp(-zeta * t) * (math::cos(wd * t) - zeta / wd * math::sin(wd * t));
        for &h in &[1e-3, 1e-2] {
            let (yy, x) = run(&high_pass_2(zeta, 1.0), h, t, 1.0);
            assert!((x[0] - q1).abs() < 1e-11, "h={h} q1 {} vs {}", x[0], q1);
            assert!((yy - y).abs() < 1e-11, "h={h} y {yy} vs {y}");
        }
    }

    #[test]
    fn low_pass_2_has_unit_dc_gain_and_high_pass_zero() {
        assert!((low_pass_2(0.75, 1.0).dc_gain().unwrap()[0] - 1.0).abs() < 1e-14);
        assert!(high_pass_2(0.75, 1.0).dc_gain().unwrap()[0].abs() < 1e-14);
        assert!(high_pass_1(1.0).dc_gain().unwrap()[0].abs() < 1e-14);
    }

    #[test]
    fn transfer_function_realisation_matches_frequency_response() {
        // H(s) = (2s³ + s + 5)/(s³ + 4s² + 6s + 4) evaluated at s = jω both ways.
        use nalgebra::Complex;
        let sys =
            from_transfer_function::<3>(&[2.0, 0.0, 1.0, 5.0], &[1.0, 4.0, 6.0, 4.0]).unwrap();
        for &w in &[0.1, 1.0, 7.0] {
            let s = Complex::new(0.0, w);
            let h_tf = (s * s * s * 2.0 + s + 5.0) / (s * s * s + s * s * 4.0 + s * 6.0 + 4.0);
            let h_ss = freq_response(&sys, w);
            assert!((h_tf - h_ss).norm() < 1e-12, "w={w}");
        }
        assert!(from_transfer_function::<2>(&[1.0], &[0.0, 1.0, 1.0]).is_none());
    }

    #[test]
    fn integrator_discretises_exactly() {
        // A singular A: the double integrator ẍ = u gives x = u t²/2 exactly.
        let sys = StateSpace::<2, 1, 1> {
            a: SMatrix::<f64, 2, 2>::new(0.0, 1.0, 0.0, 0.0),
            b: SMatrix::<f64, 2, 1>::new(0.0, 1.0),
            c: SMatrix::<f64, 1, 2>::new(1.0, 0.0),
            d: SMatrix::<f64, 1, 1>::zeros(),
        };
        let (y, _) = run(&sys, 0.1, 2.0, 3.0);
        assert!((y - 6.0).abs() < 1e-12);
    }

    #[test]
    fn step_size_independence_for_held_input() {
        let sys = high_pass_2(0.75, 1.0);
        let (_, a) = run(&sys, 1e-3, 5.0, 4.0);
        let (_, b) = run(&sys, 1e-2, 5.0, 4.0);
        assert!((a - b).norm() < 1e-10);
    }

    #[test]
    fn large_steps_use_doubling_and_stay_accurate() {
        let (y, _) = run(&low_pass_1(50.0), 1.0, 1.0, 1.0);
        assert!((y - (1.0 - math::exp(-50.0f64))).abs() < 1e-12);
    }
}
