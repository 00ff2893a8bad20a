//! cnsMpc's translation in the cab's yawed frame (docs/algorithms.md §12.9, "Its translation
//! turns with the cab").
//!
//! The driver feels the platform's translational acceleration in the cab's frame, yawed by
//! the platform's yaw ψ: with the base-frame acceleration S̈ = (a_X, a_Y) the felt force is
//! f_x = cos ψ·a_X + sin ψ·a_Y, f_y = −sin ψ·a_X + cos ψ·a_Y (docs/metrics.md, L_ISᵀ(β)). The
//! mpc's surge and sway groups plan the base axes against the vehicle's cab-frame force, so
//! a yawed platform swaying gives a surge cue of sin ψ·a_Y — 0.7 m/s² the wrong way at a quick
//! S-bend's reversal with the platform yawed 22°. With the translation in the cab frame the
//! groups plan the translation p_c (m) along the cab's axes, and each internal step's
//! increments of their plan (Δp_c, Δṗ_c) are turned by the yaw into the base's: ΔP = R(ψ)·Δp_c,
//! ΔṖ = R(ψ)·Δṗ_c, so the base acceleration is R(ψ)·p̈_c and the felt one p̈_c — no swing of the
//! seat on an arc as the yaw changes (a position turned as a whole, P = R(ψ)·p_c, would add
//! ψ̈·J·p_c: 0.6 m/s² at a yaw reversal with the sway 0.75 m out). Before each step the groups'
//! states are the base's turned back, p_c = R(ψ)ᵀ·P, ṗ_c = R(ψ)ᵀ·Ṗ, so that their plans and
//! rows start from where the platform is. R(ψ) the rotation about the vertical. Pure,
//! allocation-free.

use crate::math;

/// ΔP = R(ψ)·Δp_c, ΔṖ = R(ψ)·Δṗ_c: cab-frame increments of position (m) and velocity (m/s)
/// turned into the base at yaw `psi` (rad).
pub(super) fn to_base(psi: f64, dp: [f64; 2], dv: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    (rotate(psi, dp), rotate(psi, dv))
}

/// The inverse of [`to_base`]: p_c = R(ψ)ᵀ·P, ṗ_c = R(ψ)ᵀ·Ṗ.
pub(super) fn to_cab(psi: f64, p: [f64; 2], v: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    (rotate(-psi, p), rotate(-psi, v))
}

/// R(ψ)·x.
fn rotate(psi: f64, x: [f64; 2]) -> [f64; 2] {
    let (s, c) = (math::sin(psi), math::cos(psi));
    [c * x[0] - s * x[1], s * x[0] + c * x[1]]
}

/// The room [lo, hi] (m) of the cab-frame translation along `axis` (0 surge, 1 sway) for the
/// next plan: the base-frame position P = R(ψ)·p_c within ±`room` (m per base axis; the output
/// stage's idle zone (1 − z)·L) with the other cab axis where it is now (`other`, m):
/// |cos ψ·x − sin ψ·y| ≤ room_X and |sin ψ·x + cos ψ·y| ≤ room_Y solved for the own
/// coordinate. A row the own coordinate does not enter (its coefficient below 1e-12) leaves it
/// free; no room at all (the other axis alone beyond a limit): the middle of the two rows'.
pub(super) fn room(psi: f64, axis: usize, other: f64, room: [f64; 2]) -> (f64, f64) {
    let (s, c) = (math::sin(psi), math::cos(psi));
    // (coefficient of the own coordinate, the other's term) in base X and base Y
    let rows = if axis == 0 {
        [(c, -s * other), (s, c * other)]
    } else {
        [(-s, c * other), (c, s * other)]
    };
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for ((a, b), r) in rows.into_iter().zip(room) {
        if a.abs() > 1e-12 {
            let (u, v) = ((-r - b) / a, (r - b) / a);
            lo = lo.max(u.min(v));
            hi = hi.min(u.max(v));
        }
    }
    if lo > hi {
        let m = 0.5 * (lo + hi);
        (m, m)
    } else {
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn to_cab_undoes_to_base() {
        let (pc, vc) = ([0.3, -0.7], [1.1, 0.4]);
        for psi in [-2.0, -0.4, 0.0, 0.39, 1.6] {
            let (p, v) = to_base(psi, pc, vc);
            let (pc2, vc2) = to_cab(psi, p, v);
            for i in 0..2 {
                assert!((pc2[i] - pc[i]).abs() < 1e-15 && (vc2[i] - vc[i]).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn a_cab_frame_sway_at_a_yaw_moves_both_base_axes_as_the_rotation_says() {
        // ψ = 30°: 1 m along the cab's y is (−sin 30°, cos 30°) = (−0.5, 0.866) in the base.
        let (p, v) = to_base(30f64.to_radians(), [0.0, 1.0], [2.0, 0.0]);
        assert!((p[0] + 0.5).abs() < 1e-12 && (p[1] - 0.75f64.sqrt()).abs() < 1e-12);
        assert!((v[0] - 0.75f64.sqrt() * 2.0).abs() < 1e-12 && (v[1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_room_keeps_the_turned_position_inside_the_base_box() {
        // Independent check by sampling: every own coordinate in the room, with the other
        // where it is, turns into the box; just outside it does not.
        let room_xy = [0.8, 0.5];
        for psi in [-2.5, -0.4, 0.0, 0.39, 1.2, std::f64::consts::FRAC_PI_2] {
            for other in [-0.45, -0.2, 0.0, 0.3] {
                for axis in 0..2 {
                    let (lo, hi) = room(psi, axis, other, room_xy);
                    let at = |own: f64| {
                        let pc = if axis == 0 {
                            [own, other]
                        } else {
                            [other, own]
                        };
                        let p = rotate(psi, pc);
                        p[0].abs() <= room_xy[0] + 1e-12 && p[1].abs() <= room_xy[1] + 1e-12
                    };
                    if lo < hi {
                        for i in 0..=50 {
                            assert!(at(lo + (hi - lo) * i as f64 / 50.0), "{psi} {other} {axis}");
                        }
                        assert!(!at(lo - 1e-6) && !at(hi + 1e-6), "{psi} {other} {axis}");
                    }
                }
            }
        }
        // At ψ = 0 the room is the box's own side, whatever the other axis.
        assert_eq!(room(0.0, 0, 0.4, room_xy), (-0.8, 0.8));
        // The default corner: sway 0.75 m in the cab at ψ = 22°, room 0.8 m: the surge may go
        // only to (0.8 − cos 22°·0.75)/sin 22° = 0.28 m towards the side that adds to Y.
        let psi = 22f64.to_radians();
        let (_, hi) = room(psi, 0, 0.75, [0.8, 0.8]);
        assert!(
            (hi - (0.8 - math::cos(psi) * 0.75) / math::sin(psi)).abs() < 1e-12,
            "{hi}"
        );
    }
}
