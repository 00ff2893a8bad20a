//! The continuous prediction models of the groups (docs/algorithms.md §12.1): the platform's
//! double integrators, tilt coordination and the organs of [`crate::perception::vestibular`],
//! driven by the difference between the simulator's and the vehicle's felt signal (internal
//! aerospace axes, SI).

use crate::filters::StateSpace;
use crate::perception::vestibular::{Canal, Otolith};
use nalgebra::SMatrix;

/// The semicircular canal of [P] Eq. 19 without its adaptation term τ_a s/(τ_a s + 1)
/// (τ_a = 80 s, far beyond the horizon): `G τ_1 s (τ_L s + 1)/((τ_1 s + 1)(τ_2 s + 1))`,
/// 2 states. With the adaptation the error states keep the memory of a cue the platform
/// could not give for minutes, and the plan would chase that after-effect instead of
/// returning to neutral; without it the memory fades with τ_1 = 5.73 s.
fn canal_without_adaptation(c: &Canal) -> Option<StateSpace<2, 1, 1>> {
    if !(c.tau_1 > 0.0 && c.tau_2 > 0.0 && c.tau_lead >= 0.0) {
        return None;
    }
    let k = c.gain * c.tau_1;
    crate::filters::from_transfer_function::<2>(
        &[k * c.tau_lead, k, 0.0],
        &[c.tau_1 * c.tau_2, c.tau_1 + c.tau_2, 1.0],
    )
}

/// The continuous model of a tilt group: z = [q, q̇, θ, θ̇, otolith (2), canal (2)],
/// w = [q̈, θ̈, f_ref, ω_ref], y = [ê_f, ê_ω, e_f, e_ω, q, q̇, θ, θ̇] with
/// e_f = q̈ + coupling·θ − f_ref, e_ω = θ̇ − ω_ref.
pub(super) fn tilt_model(
    coupling: f64,
    oto: &Otolith,
    canal: &Canal,
) -> Option<StateSpace<8, 4, 8>> {
    let o = oto.state_space()?;
    let c = canal_without_adaptation(canal)?;
    let mut s = StateSpace::<8, 4, 8> {
        a: SMatrix::zeros(),
        b: SMatrix::zeros(),
        c: SMatrix::zeros(),
        d: SMatrix::zeros(),
    };
    s.a[(0, 1)] = 1.0;
    s.a[(2, 3)] = 1.0;
    s.b[(1, 0)] = 1.0;
    s.b[(3, 1)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            s.a[(4 + i, 4 + j)] = o.a[(i, j)];
        }
        // e_f = w0 + coupling·θ − w2
        s.a[(4 + i, 2)] += o.b[i] * coupling;
        s.b[(4 + i, 0)] += o.b[i];
        s.b[(4 + i, 2)] -= o.b[i];
        s.c[(0, 4 + i)] = o.c[i];
    }
    s.c[(0, 2)] = o.d[0] * coupling;
    s.d[(0, 0)] = o.d[0];
    s.d[(0, 2)] = -o.d[0];
    for i in 0..2 {
        for j in 0..2 {
            s.a[(6 + i, 6 + j)] = c.a[(i, j)];
        }
        // e_ω = θ̇ − w3
        s.a[(6 + i, 3)] += c.b[i];
        s.b[(6 + i, 3)] -= c.b[i];
        s.c[(1, 6 + i)] = c.c[i];
    }
    s.c[(1, 3)] = c.d[0];
    s.d[(1, 3)] = -c.d[0];
    s.c[(2, 2)] = coupling;
    s.d[(2, 0)] = 1.0;
    s.d[(2, 2)] = -1.0;
    s.c[(3, 3)] = 1.0;
    s.d[(3, 3)] = -1.0;
    for i in 0..4 {
        s.c[(4 + i, i)] = 1.0;
    }
    Some(s)
}

/// The continuous model of the heave group: z = [q, q̇, otolith (2)], w = [q̈, f_ref],
/// y = [ê_f, e_f, q, q̇], e_f = q̈ − f_ref.
pub(super) fn heave_model(oto: &Otolith) -> Option<StateSpace<4, 2, 4>> {
    let o = oto.state_space()?;
    let mut s = StateSpace::<4, 2, 4> {
        a: SMatrix::zeros(),
        b: SMatrix::zeros(),
        c: SMatrix::zeros(),
        d: SMatrix::zeros(),
    };
    s.a[(0, 1)] = 1.0;
    s.b[(1, 0)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            s.a[(2 + i, 2 + j)] = o.a[(i, j)];
        }
        s.b[(2 + i, 0)] = o.b[i];
        s.b[(2 + i, 1)] = -o.b[i];
        s.c[(0, 2 + i)] = o.c[i];
    }
    s.d[(0, 0)] = o.d[0];
    s.d[(0, 1)] = -o.d[0];
    s.d[(1, 0)] = 1.0;
    s.d[(1, 1)] = -1.0;
    s.c[(2, 0)] = 1.0;
    s.c[(3, 1)] = 1.0;
    Some(s)
}

/// The continuous model of the yaw group: z = [ψ, ψ̇, canal (2)], w = [ψ̈, ω_ref],
/// y = [ê_ω, e_ω, ψ, ψ̇], e_ω = ψ̇ − ω_ref.
pub(super) fn yaw_model(canal: &Canal) -> Option<StateSpace<4, 2, 4>> {
    let c = canal_without_adaptation(canal)?;
    let mut s = StateSpace::<4, 2, 4> {
        a: SMatrix::zeros(),
        b: SMatrix::zeros(),
        c: SMatrix::zeros(),
        d: SMatrix::zeros(),
    };
    s.a[(0, 1)] = 1.0;
    s.b[(1, 0)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            s.a[(2 + i, 2 + j)] = c.a[(i, j)];
        }
        s.a[(2 + i, 1)] = c.b[i];
        s.b[(2 + i, 1)] = -c.b[i];
        s.c[(0, 2 + i)] = c.c[i];
    }
    s.c[(0, 1)] = c.d[0];
    s.d[(0, 1)] = -c.d[0];
    s.c[(1, 1)] = 1.0;
    s.d[(1, 1)] = -1.0;
    s.c[(2, 0)] = 1.0;
    s.c[(3, 1)] = 1.0;
    Some(s)
}
