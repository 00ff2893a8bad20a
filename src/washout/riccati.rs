//! The continuous-time algebraic Riccati equation (CARE) with a cross term, for the
//! linear-quadratic design of the optimal washout (docs/algorithms.md §4.2, [P] Eqs 30–33).
//!
//! Solves, for the stabilising symmetric P,
//!
//! ```text
//!     AᵀP + PA − (PB + N) R⁻¹ (BᵀP + Nᵀ) + Q = 0,        K = R⁻¹ (BᵀP + Nᵀ),
//! ```
//!
//! the equation of `scipy.linalg.solve_continuous_are(A, B, Q, R, s=N)`. The control
//! `u = −K x` minimises `∫ (xᵀQx + 2xᵀNu + uᵀRu) dt`.
//!
//! Method (design time only, so dynamic-size matrices and allocation are fine here):
//! 1. the cross term is removed by `Ã = A − B R⁻¹Nᵀ`, `Q̃ = Q − N R⁻¹Nᵀ` (R by Cholesky, so
//!    a non-positive-definite R is refused first);
//! 2. the matrix sign function of the Hamiltonian `H = [[Ã, −BR⁻¹Bᵀ], [−Q̃, −Ãᵀ]]` by the
//!    Newton iteration `Z ← (Z/c + cZ⁻¹)/2` with determinant scaling `c = |det Z|^{1/2n}`
//!    (Byers 1987; Higham, *Functions of Matrices*, 2008, §5.5). H has no eigenvalue on the
//!    imaginary axis exactly when a stabilising solution can exist (stabilisable and
//!    detectable problem); otherwise Z becomes singular or the iteration does not converge,
//!    and the problem is refused;
//! 3. with `W = sign(H)`, the stable invariant subspace is `ker(W + I) = range [I; P]`, so P
//!    is the least-squares solution of `[W₁₂; W₂₂ + I] P = −[W₁₁ + I; W₂₁]` (QR);
//! 4. Newton–Kleinman refinement (Kleinman 1968): `(A − BK)ᵀΔ + Δ(A − BK) = −Res(P)`,
//!    `P ← P + Δ`, a Lyapunov equation solved by the sign-function iteration of Roberts, until
//!    the residual stops falling. This takes the sign-function result to machine precision.
//!
//! The solution is then checked: relative residual, symmetry of the unsymmetrised
//! sign-function result, and closed-loop stability (every eigenvalue of A − BK with negative
//! real part). Uncontrollable but stable modes (the input-noise states of the washout
//! problem) are allowed: they are the stabilisable case.

use crate::math;
use nalgebra::{DMatrix, Schur};

/// Why a CARE could not be solved, or its solution was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum CareError {
    /// The matrices do not have matching sizes, or contain non-finite numbers.
    BadInput(String),
    /// R (the control weight, R̄ of the washout problem) is not symmetric positive definite.
    RNotPositiveDefinite,
    /// The Hamiltonian has eigenvalues on or near the imaginary axis: some mode on the axis
    /// is not stabilisable by B or not detectable in Q (e.g. an unweighted integrator).
    NoStabilisingSolution(String),
    /// The relative residual of the solution exceeds the tolerance.
    ResidualTooLarge(f64),
    /// The sign-function solution was far from symmetric (ill-conditioned problem).
    NotSymmetric(f64),
    /// A − BK has an eigenvalue with a non-negative real part (the largest is given).
    NotStabilising(f64),
}

impl std::fmt::Display for CareError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CareError::BadInput(s) => write!(f, "Riccati problem malformed: {s}"),
            CareError::RNotPositiveDefinite => {
                write!(
                    f,
                    "the control weight R + D_V^T Q D_V is not positive definite"
                )
            }
            CareError::NoStabilisingSolution(s) => write!(
                f,
                "the Riccati equation has no stabilising solution ({s}): a mode on the imaginary axis \
                 is unweighted (not detectable) or cannot be controlled"
            ),
            CareError::ResidualTooLarge(r) => write!(
                f,
                "the Riccati solution is inaccurate: relative residual {r:.3e}"
            ),
            CareError::NotSymmetric(s) => {
                write!(
                    f,
                    "the Riccati solution is not symmetric (relative asymmetry {s:.3e}): ill-conditioned weights"
                )
            }
            CareError::NotStabilising(re) => {
                write!(
                    f,
                    "the Riccati gain does not stabilise the plant: closed-loop eigenvalue with real part {re:.3e}"
                )
            }
        }
    }
}

impl std::error::Error for CareError {}

/// A checked CARE solution.
#[derive(Clone, Debug)]
pub struct CareSolution {
    /// The stabilising solution P (n×n, symmetric).
    pub p: DMatrix<f64>,
    /// The gain K = R⁻¹(BᵀP + Nᵀ) (m×n).
    pub k: DMatrix<f64>,
    /// Relative residual of P, see [`relative_residual`].
    pub residual: f64,
    /// Relative asymmetry ‖P − Pᵀ‖/‖P‖ of the sign-function result before symmetrisation.
    pub asymmetry: f64,
    /// Largest real part of the eigenvalues of A − BK (negative).
    pub max_closed_loop_real: f64,
    /// Newton iterations of the sign function.
    pub sign_iterations: usize,
    /// Newton–Kleinman refinement steps applied.
    pub refinement_steps: usize,
}

/// Largest relative residual accepted.
pub const RESIDUAL_TOLERANCE: f64 = 1e-9;
/// Largest relative asymmetry of the unrefined solution accepted.
pub const ASYMMETRY_TOLERANCE: f64 = 1e-6;
const SIGN_MAX_ITERATIONS: usize = 100;
const REFINE_MAX_STEPS: usize = 6;

/// The residual matrix `AᵀP + PA − (PB + N) R⁻¹ (BᵀP + Nᵀ) + Q` and its relative size
/// `‖Res‖_F / (‖AᵀP‖_F + ‖PA‖_F + ‖(PB+N)R⁻¹(BᵀP+Nᵀ)‖_F + ‖Q‖_F)` (the size of the residual
/// against the terms that cancel in it). Returns `None` if R is not invertible.
pub fn residual(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    n: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> Option<(DMatrix<f64>, f64)> {
    let pbn = p * b + n;
    let k = r.clone().lu().solve(&pbn.transpose())?;
    let atp = a.transpose() * p;
    let pa = p * a;
    let quad = &pbn * k;
    let res = &atp + &pa - &quad + q;
    let scale = atp.norm() + pa.norm() + quad.norm() + q.norm();
    let rel = if scale > 0.0 {
        res.norm() / scale
    } else {
        res.norm()
    };
    Some((res, rel))
}

/// The relative residual of [`residual`], or +∞ if it cannot be evaluated.
pub fn relative_residual(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    n: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> f64 {
    residual(a, b, q, r, n, p).map_or(f64::INFINITY, |(_, rel)| rel)
}

/// Solves the Lyapunov equation `FᵀX + XF + M = 0` for a stable F (every eigenvalue with
/// negative real part) by the sign-function Newton iteration of Roberts (1971): with
/// `E₀ = Fᵀ`, `M₀ = M`, `E ← (E/c + cE⁻¹)/2`, `M ← (M/c + c E⁻¹ M E⁻ᵀ)/2`, E converges to
/// −I and M to 2X. Only n×n inversions, so it is cheap where the Kronecker form (an n²×n²
/// system) is not. `None` if F is singular, not stable, or the iteration does not converge.
pub fn lyapunov(f: &DMatrix<f64>, m: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = f.nrows();
    if n == 0 || f.ncols() != n || m.shape() != (n, n) {
        return None;
    }
    let mut e = f.transpose();
    let mut q = m.clone();
    let mut scaling = true;
    for _ in 0..SIGN_MAX_ITERATIONS {
        let lu = e.clone().lu();
        let log_det: f64 = lu.u().diagonal().iter().map(|d| math::ln(d.abs())).sum();
        let inv = lu.try_inverse()?;
        let c = if scaling {
            math::exp(log_det / n as f64)
        } else {
            1.0
        };
        if !c.is_finite() || c <= 0.0 {
            return None;
        }
        let e_next = (&e / c + &inv * c) * 0.5;
        q = (&q / c + &inv * &q * inv.transpose() * c) * 0.5;
        let change = (&e_next - &e).norm() / e_next.norm();
        e = e_next;
        if change < 1e-3 {
            scaling = false;
        }
        if change < 1e-13 * (n as f64) {
            // A stable F gives sign(Fᵀ) = −I; anything else is not a stable F.
            let eye = DMatrix::<f64>::identity(n, n);
            if (&e + &eye).norm() > 1e-8 * (n as f64) {
                return None;
            }
            let x = q * 0.5;
            return x.iter().all(|v| v.is_finite()).then(|| symmetrise(&x));
        }
    }
    None
}

/// The eigenvalues of a real square matrix, through its real Schur form.
pub fn eigenvalues(m: &DMatrix<f64>) -> Option<Vec<nalgebra::Complex<f64>>> {
    let schur = Schur::try_new(m.clone(), 1e-14, 10_000)?;
    Some(schur.complex_eigenvalues().iter().copied().collect())
}

fn symmetrise(m: &DMatrix<f64>) -> DMatrix<f64> {
    (m + m.transpose()) * 0.5
}

/// The matrix sign function of `h` by the scaled Newton iteration. Returns the sign and the
/// number of iterations, or why it failed.
fn sign_function(h: &DMatrix<f64>) -> Result<(DMatrix<f64>, usize), CareError> {
    let dim = h.nrows();
    let mut z = h.clone();
    let mut scaling = true;
    for it in 1..=SIGN_MAX_ITERATIONS {
        let lu = z.clone().lu();
        // log|det Z| from the diagonal of U: |det| itself over- or underflows easily.
        let u = lu.u();
        let mut log_det = 0.0;
        for i in 0..dim {
            let d = u[(i, i)].abs();
            if !(d > 0.0 && d.is_finite()) {
                return Err(CareError::NoStabilisingSolution(
                    "the sign iteration met a singular matrix: Hamiltonian eigenvalue at 0".into(),
                ));
            }
            log_det += math::ln(d);
        }
        let inv = lu.try_inverse().ok_or_else(|| {
            CareError::NoStabilisingSolution("singular matrix in the sign iteration".into())
        })?;
        let c = if scaling {
            math::exp(log_det / dim as f64)
        } else {
            1.0
        };
        let next = (&z / c + inv * c) * 0.5;
        if !next.iter().all(|v| v.is_finite()) {
            return Err(CareError::NoStabilisingSolution(
                "the sign iteration diverged".into(),
            ));
        }
        let change = (&next - &z).norm() / next.norm();
        z = next;
        if change < 1e-3 {
            // Close to convergence: scaling would only perturb the quadratic phase.
            scaling = false;
        }
        if change < 1e-13 * (dim as f64) {
            return Ok((z, it));
        }
    }
    // Slow or no convergence: eigenvalues on or very close to the imaginary axis.
    Err(CareError::NoStabilisingSolution(format!(
        "the sign iteration did not converge in {SIGN_MAX_ITERATIONS} steps: Hamiltonian eigenvalues on or near the imaginary axis"
    )))
}

/// Newton–Kleinman refinement of an approximate stabilising solution `p`: steps
/// `(A − BK)ᵀΔ + Δ(A − BK) = −Res(P)`, `P ← P + Δ` while the relative residual falls (at
/// most a few steps; Newton converges quadratically near the solution). Returns the best P,
/// its relative residual and the number of steps taken.
pub fn newton_kleinman(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    n: &DMatrix<f64>,
    mut p: DMatrix<f64>,
) -> (DMatrix<f64>, f64, usize) {
    let mut best = relative_residual(a, b, q, r, n, &p);
    let mut steps = 0;
    let r_lu = r.clone().lu();
    if !r_lu.is_invertible() {
        return (p, best, 0);
    }
    for _ in 0..REFINE_MAX_STEPS {
        if best < 1e-15 {
            break;
        }
        let Some((res, _)) = residual(a, b, q, r, n, &p) else {
            break;
        };
        let Some(k) = r_lu.solve(&(b.transpose() * &p + n.transpose())) else {
            break;
        };
        let Some(delta) = lyapunov(&(a - b * k), &symmetrise(&res)) else {
            break;
        };
        let cand = symmetrise(&(&p + delta));
        let rel = relative_residual(a, b, q, r, n, &cand);
        if rel.is_nan() || rel >= best {
            break;
        }
        p = cand;
        best = rel;
        steps += 1;
    }
    (p, best, steps)
}

/// Solves the CARE `AᵀP + PA − (PB + N)R⁻¹(BᵀP + Nᵀ) + Q = 0` for its stabilising solution
/// and checks it (module documentation). A is n×n, B and N n×m, Q n×n, R m×m.
pub fn solve_care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    n: &DMatrix<f64>,
) -> Result<CareSolution, CareError> {
    let nx = a.nrows();
    let nu = b.ncols();
    if nx == 0
        || a.ncols() != nx
        || b.nrows() != nx
        || q.shape() != (nx, nx)
        || r.shape() != (nu, nu)
        || n.shape() != (nx, nu)
    {
        return Err(CareError::BadInput(format!(
            "sizes A {:?}, B {:?}, Q {:?}, R {:?}, N {:?}",
            a.shape(),
            b.shape(),
            q.shape(),
            r.shape(),
            n.shape()
        )));
    }
    if ![a, b, q, r, n]
        .iter()
        .all(|m| m.iter().all(|v| v.is_finite()))
    {
        return Err(CareError::BadInput("non-finite entry".into()));
    }
    let r_sym = symmetrise(r);
    if (r - &r_sym).norm() > 1e-12 * r.norm() {
        return Err(CareError::RNotPositiveDefinite);
    }
    let chol = r_sym
        .clone()
        .cholesky()
        .ok_or(CareError::RNotPositiveDefinite)?;
    // Cholesky succeeds for tiny positive pivots too; refuse an R that is numerically singular.
    let l = chol.l();
    let (dmin, dmax) = (0..nu).fold((f64::INFINITY, 0.0f64), |(lo, hi), i| {
        (lo.min(l[(i, i)]), hi.max(l[(i, i)]))
    });
    if dmin.is_nan() || dmin <= 0.0 || (dmin / dmax).powi(2) < 1e-14 {
        return Err(CareError::RNotPositiveDefinite);
    }

    // 1. Remove the cross term.
    let rinv_nt = chol.solve(&n.transpose());
    let rinv_bt = chol.solve(&b.transpose());
    let a_t = a - b * &rinv_nt;
    let g = symmetrise(&(b * &rinv_bt));
    let q_t = symmetrise(&(q - n * &rinv_nt));

    // 2. Sign of the Hamiltonian.
    let mut h = DMatrix::<f64>::zeros(2 * nx, 2 * nx);
    h.view_mut((0, 0), (nx, nx)).copy_from(&a_t);
    h.view_mut((0, nx), (nx, nx)).copy_from(&(-&g));
    h.view_mut((nx, 0), (nx, nx)).copy_from(&(-&q_t));
    h.view_mut((nx, nx), (nx, nx))
        .copy_from(&(-a_t.transpose()));
    let (w, sign_iterations) = sign_function(&h)?;

    // 3. P from ker(W + I) = range [I; P].
    let eye = DMatrix::<f64>::identity(nx, nx);
    let w11 = w.view((0, 0), (nx, nx)).into_owned();
    let w12 = w.view((0, nx), (nx, nx)).into_owned();
    let w21 = w.view((nx, 0), (nx, nx)).into_owned();
    let w22 = w.view((nx, nx), (nx, nx)).into_owned();
    let mut lhs = DMatrix::<f64>::zeros(2 * nx, nx);
    lhs.view_mut((0, 0), (nx, nx)).copy_from(&w12);
    lhs.view_mut((nx, 0), (nx, nx)).copy_from(&(w22 + &eye));
    let mut rhs = DMatrix::<f64>::zeros(2 * nx, nx);
    rhs.view_mut((0, 0), (nx, nx)).copy_from(&(-(w11 + &eye)));
    rhs.view_mut((nx, 0), (nx, nx)).copy_from(&(-w21));
    let qr = lhs.qr();
    let rr = qr.r();
    let rmax = (0..nx).map(|i| rr[(i, i)].abs()).fold(0.0, f64::max);
    if (0..nx).any(|i| rr[(i, i)].is_nan() || rr[(i, i)].abs() <= 1e-13 * rmax) {
        return Err(CareError::NoStabilisingSolution(
            "the stable invariant subspace is not the graph of a matrix".into(),
        ));
    }
    let qtb = qr.q().transpose() * rhs;
    let p_raw = rr
        .solve_upper_triangular(&qtb)
        .ok_or_else(|| CareError::NoStabilisingSolution("singular triangular factor".into()))?;
    let asymmetry = (&p_raw - p_raw.transpose()).norm() / p_raw.norm().max(f64::MIN_POSITIVE);
    if asymmetry.is_nan() || asymmetry > ASYMMETRY_TOLERANCE {
        return Err(CareError::NotSymmetric(asymmetry));
    }
    let p = symmetrise(&p_raw);

    // 4. Newton–Kleinman refinement, keeping the best iterate.
    let (p, best, refinement_steps) = newton_kleinman(a, b, q, &r_sym, n, p);

    // Checks.
    if best.is_nan() || best > RESIDUAL_TOLERANCE {
        return Err(CareError::ResidualTooLarge(best));
    }
    let k = chol.solve(&(b.transpose() * &p + n.transpose()));
    let ac = a - b * &k;
    let eig = eigenvalues(&ac).ok_or(CareError::NotStabilising(f64::NAN))?;
    let max_re = eig.iter().map(|e| e.re).fold(f64::NEG_INFINITY, f64::max);
    if max_re.is_nan() || max_re >= 0.0 {
        return Err(CareError::NotStabilising(max_re));
    }
    Ok(CareSolution {
        p,
        k,
        residual: best,
        asymmetry,
        max_closed_loop_real: max_re,
        sign_iterations,
        refinement_steps,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    fn m(r: usize, c: usize, v: &[f64]) -> DMatrix<f64> {
        DMatrix::from_row_slice(r, c, v)
    }

    #[test]
    fn scalar_care_matches_closed_form() {
        // 2aP − (P b + n)²/r + q = 0 → P = r(a − bn/r + √((a − bn/r)² + b²(q − n²/r)/r))/b².
        let (a, b, q, r, n): (f64, f64, f64, f64, f64) = (0.7, 2.0, 3.0, 0.5, 0.4);
        let at = a - b * n / r;
        let qt = q - n * n / r;
        let p = r * (at + (at * at + b * b * qt / r).sqrt()) / (b * b);
        let s = solve_care(
            &m(1, 1, &[a]),
            &m(1, 1, &[b]),
            &m(1, 1, &[q]),
            &m(1, 1, &[r]),
            &m(1, 1, &[n]),
        )
        .unwrap();
        assert!(
            (s.p[(0, 0)] - p).abs() < 1e-13 * p,
            "{} vs {p}",
            s.p[(0, 0)]
        );
        assert!((s.k[(0, 0)] - (p * b + n) / r).abs() < 1e-12);
        assert!(s.max_closed_loop_real < 0.0);
    }

    #[test]
    fn double_integrator_matches_closed_form() {
        // ẍ = u, Q = diag(1, 0), R = 1: P = [[√2, 1], [1, √2]], K = [1, √2].
        let a = m(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = m(2, 1, &[0.0, 1.0]);
        let q = m(2, 2, &[1.0, 0.0, 0.0, 0.0]);
        let s = solve_care(&a, &b, &q, &m(1, 1, &[1.0]), &DMatrix::zeros(2, 1)).unwrap();
        let s2 = 2f64.sqrt();
        assert!((&s.p - m(2, 2, &[s2, 1.0, 1.0, s2])).norm() < 1e-13);
        assert!((&s.k - m(1, 2, &[1.0, s2])).norm() < 1e-13);
        assert!(s.residual < 1e-15);
    }

    #[test]
    fn uncontrollable_stable_mode_is_accepted() {
        // A second, uncontrollable but stable state coupled into the first: stabilisable.
        let a = m(2, 2, &[0.0, 1.0, 0.0, -0.3]);
        let b = m(2, 1, &[1.0, 0.0]);
        let q = m(2, 2, &[1.0, 0.0, 0.0, 0.0]);
        let s = solve_care(&a, &b, &q, &m(1, 1, &[1.0]), &DMatrix::zeros(2, 1)).unwrap();
        assert!(s.residual < 1e-12);
        assert!(s.max_closed_loop_real < 0.0);
        assert!(
            (s.max_closed_loop_real + 0.3).abs() < 1e-9,
            "{}",
            s.max_closed_loop_real
        );
    }

    #[test]
    fn undetectable_integrator_is_refused() {
        // An integrator with no weight cannot be stabilised by an optimal (cost-minimising) law.
        let a = m(1, 1, &[0.0]);
        let e = solve_care(
            &a,
            &m(1, 1, &[1.0]),
            &m(1, 1, &[0.0]),
            &m(1, 1, &[1.0]),
            &m(1, 1, &[0.0]),
        )
        .unwrap_err();
        assert!(matches!(e, CareError::NoStabilisingSolution(_)), "{e:?}");
        // An uncontrollable unstable mode neither.
        let e = solve_care(
            &m(1, 1, &[1.0]),
            &m(1, 1, &[0.0]),
            &m(1, 1, &[1.0]),
            &m(1, 1, &[1.0]),
            &m(1, 1, &[0.0]),
        )
        .unwrap_err();
        assert!(matches!(e, CareError::NoStabilisingSolution(_)), "{e:?}");
    }

    #[test]
    fn non_positive_r_is_refused() {
        let a = m(1, 1, &[-1.0]);
        for r in [0.0, -1.0] {
            let e = solve_care(
                &a,
                &m(1, 1, &[1.0]),
                &m(1, 1, &[1.0]),
                &m(1, 1, &[r]),
                &m(1, 1, &[0.0]),
            )
            .unwrap_err();
            assert_eq!(e, CareError::RNotPositiveDefinite, "r={r}");
        }
        let e = solve_care(
            &a,
            &m(1, 1, &[1.0]),
            &m(1, 1, &[f64::NAN]),
            &m(1, 1, &[1.0]),
            &m(1, 1, &[0.0]),
        )
        .unwrap_err();
        assert!(matches!(e, CareError::BadInput(_)));
    }

    #[test]
    fn newton_kleinman_refines_a_perturbed_solution() {
        // ẍ = u, Q = diag(1, 0), R = 1: P = [[√2, 1], [1, √2]]; start 1 % off.
        let a = m(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = m(2, 1, &[0.0, 1.0]);
        let q = m(2, 2, &[1.0, 0.0, 0.0, 0.0]);
        let s2 = 2f64.sqrt();
        let exact = m(2, 2, &[s2, 1.0, 1.0, s2]);
        let p0 = &exact * 1.01;
        let (p, rel, steps) =
            newton_kleinman(&a, &b, &q, &m(1, 1, &[1.0]), &DMatrix::zeros(2, 1), p0);
        assert!(steps >= 2 && rel < 1e-14, "{steps} steps, residual {rel:e}");
        assert!((p - exact).norm() < 1e-13);
    }

    #[test]
    fn lyapunov_solves_its_equation() {
        // Against the Kronecker form (I ⊗ Fᵀ + Fᵀ ⊗ I) vec X = −vec M, for a symmetric M.
        let f = m(3, 3, &[-1.0, 2.0, 0.0, 0.0, -3.0, 1.0, 0.5, 0.0, -2.0]);
        let mm = m(3, 3, &[2.0, 1.0, 0.0, 1.0, 3.0, -1.0, 0.0, -1.0, 1.0]);
        let x = lyapunov(&f, &mm).unwrap();
        assert!((f.transpose() * &x + &x * &f + &mm).norm() < 1e-13);
        let eye = DMatrix::<f64>::identity(3, 3);
        let l = eye.kronecker(&f.transpose()) + f.transpose().kronecker(&eye);
        let vx = l
            .lu()
            .solve(&DVector::from_iterator(9, mm.iter().map(|v| -v)))
            .unwrap();
        assert!((DMatrix::from_column_slice(3, 3, vx.as_slice()) - &x).norm() < 1e-13);
        // An unstable F is refused.
        assert!(lyapunov(&(-&f), &mm).is_none());
    }
}
