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

/// The factor k ≤ 1 on both planned travels ℓL_x, ℓL_y (m) that keeps the turned box
/// k·[±ℓL_x] × k·[±ℓL_y] within `room` (m per base axis; the output stage's idle zone) at the
/// yaw `psi` (rad): k(|cos ψ|·ℓL_x + |sin ψ|·ℓL_y) ≤ room_X and k(|sin ψ|·ℓL_x + |cos ψ|·ℓL_y)
/// ≤ room_Y. Both travels shrink alike, each independent of where the other axis is (a room
/// taken from the other axis's present position let a surge parked at its end block the sway:
/// docs/algorithms.md §12.9).
pub(super) fn travel_factor(travel: [f64; 2], psi: f64, room: [f64; 2]) -> f64 {
    let (s, c) = (math::sin(psi).abs(), math::cos(psi).abs());
    let [lx, ly] = travel;
    let mut k = 1.0_f64;
    for (reach, room) in [(c * lx + s * ly, room[0]), (s * lx + c * ly, room[1])] {
        if reach > room {
            k = k.min(room / reach);
        }
    }
    k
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
    fn the_travel_factor_keeps_the_turned_box_inside_the_room() {
        // The default 6-DOF at ψ = 22.5°: travels 0.75 m, room 0.8 m; the corner reaches
        // 0.75·(cos + sin) = 0.980 m, so k = 0.8/0.980.
        let psi = 22.5f64.to_radians();
        let k = travel_factor([0.75, 0.75], psi, [0.8, 0.8]);
        assert!(
            (k - 0.8 / (0.75 * (math::cos(psi) + math::sin(psi)))).abs() < 1e-12,
            "{k}"
        );
        assert_eq!(travel_factor([0.75, 0.75], 0.0, [0.8, 0.8]), 1.0);
        assert_eq!(travel_factor([0.75, 0.75], psi, [1.0, 1.0]), 1.0);
        // Independent check by sampling: every point of the scaled box, turned, is inside the
        // room, a corner on its edge; at either sign of ψ and past 90°.
        for psi in [-2.5, -0.4, 0.3, 1.2, 2.0] {
            let (travel, room) = ([0.6, 0.2], [0.5, 0.3]);
            let k = travel_factor(travel, psi, room);
            let mut worst = 0.0_f64;
            for i in 0..=20 {
                for j in 0..=20 {
                    let pc = [
                        k * travel[0] * (2.0 * i as f64 / 20.0 - 1.0),
                        k * travel[1] * (2.0 * j as f64 / 20.0 - 1.0),
                    ];
                    let p = rotate(psi, pc);
                    worst = worst.max(p[0].abs() / room[0]).max(p[1].abs() / room[1]);
                }
            }
            assert!(
                worst <= 1.0 + 1e-12 && (k == 1.0 || worst > 1.0 - 1e-9),
                "{psi}: {worst}"
            );
        }
    }
}
