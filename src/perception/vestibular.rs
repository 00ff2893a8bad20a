//! Linear vestibular organ models of the optimal washout ([P] Eqs 19–20, Table 4, with the
//! errata of docs/algorithms.md §4.1 and §9.5 resolved). Reusable blocks: the optimal (LQ)
//! design builds its plant from them, and they can rate any motion.
//!
//! Units: the canal input is an angular velocity about one head axis, rad/s; the otolith
//! input a specific force along one axis, m/s². Both outputs are in *multiples of the
//! perception threshold*: the gains are 1/threshold ([P] Table 4, our decoding in
//! docs/algorithms.md §4.1).

use super::super::filters::{StateSpace, from_transfer_function};

/// Semicircular canal, [P] Eq. 19:
/// `ω̂/ω = G τ_a τ_1 s² (τ_L s + 1) / ((τ_a s + 1)(τ_1 s + 1)(τ_2 s + 1))`.
/// The high-frequency feed-through is `G τ_L/τ_2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Canal {
    /// G_SCC = 1/threshold, per rad/s.
    pub gain: f64,
    /// τ_1, long time constant of the cupula, s.
    pub tau_1: f64,
    /// τ_2, short time constant, s.
    pub tau_2: f64,
    /// τ_a, adaptation time constant, s.
    pub tau_a: f64,
    /// τ_L, lead (rate sensitivity) time constant, s.
    pub tau_lead: f64,
}

impl Canal {
    /// Pitch and roll canals, [P] Table 4: threshold 2 °/s, τ_1 = 5.73 s (the pitch column's
    /// 5.37 is a typo, §9.5), τ_2 = 0.005 s, τ_a = 80 s, τ_L = 0.06 s.
    pub const PITCH_ROLL: Canal = Canal {
        gain: 28.6479,
        tau_1: 5.73,
        tau_2: 0.005,
        tau_a: 80.0,
        tau_lead: 0.06,
    };
    /// Yaw canal, [P] Table 4: threshold 1.6 °/s, τ_2 = 0.005 s (the 0.05 printed is a typo).
    pub const YAW: Canal = Canal {
        gain: 35.8099,
        tau_1: 5.73,
        tau_2: 0.005,
        tau_a: 80.0,
        tau_lead: 0.06,
    };

    /// The state-space realisation (3 states). `None` if a time constant is not positive.
    pub fn state_space(&self) -> Option<StateSpace<3, 1, 1>> {
        let Canal {
            gain,
            tau_1,
            tau_2,
            tau_a,
            tau_lead,
        } = *self;
        if !(tau_1 > 0.0 && tau_2 > 0.0 && tau_a > 0.0 && tau_lead >= 0.0) {
            return None;
        }
        let k = gain * tau_a * tau_1;
        // (τ_a s + 1)(τ_1 s + 1)(τ_2 s + 1) expanded.
        let den = [
            tau_a * tau_1 * tau_2,
            tau_a * tau_1 + tau_a * tau_2 + tau_1 * tau_2,
            tau_a + tau_1 + tau_2,
            1.0,
        ];
        from_transfer_function::<3>(&[k * tau_lead, k, 0.0, 0.0], &den)
    }
}

/// Otolith, [P] Eq. 20 in the Telban–Cardullo form (docs/algorithms.md §4.1):
/// `f̂/f = K (s + A_0) / (s + B_0) · B_1 / (s + B_1)`, i.e. `G_OTO K' (s + A_0)/((s + B_0)(s + B_1))`
/// with `G_OTO K' = K B_1`. K is the mid-band gain, ≈ 0.8/threshold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Otolith {
    /// K = G_OTO·K'/B_1, per m/s².
    pub gain: f64,
    /// A_0, zero, rad/s.
    pub a0: f64,
    /// B_0, slow pole, rad/s.
    pub b0: f64,
    /// B_1, fast pole, rad/s.
    pub b1: f64,
}

impl Otolith {
    /// Surge and sway, [P] Table 4: G_OTO = 4.71·B_1 (threshold 0.17 m/s²), A_0 = 0.1,
    /// B_0 = 0.2, B_1 = 62.5; K'_OTO = 0.0032 is dropped (set to 1), docs/algorithms.md §4.1.
    pub const SURGE_SWAY: Otolith = Otolith {
        gain: 4.71,
        a0: 0.1,
        b0: 0.2,
        b1: 62.5,
    };
    /// Heave, [P] Table 4: G_OTO = 2.8571 = 0.8/0.28 read as the mid-band gain; the table
    /// gives no B_1, so the surge value 62.5 is used (inference).
    pub const HEAVE: Otolith = Otolith {
        gain: 2.8571,
        a0: 0.1,
        b0: 0.2,
        b1: 62.5,
    };

    /// The state-space realisation (2 states). `None` if a pole is not positive.
    pub fn state_space(&self) -> Option<StateSpace<2, 1, 1>> {
        let Otolith { gain, a0, b0, b1 } = *self;
        if !(b0 > 0.0 && b1 > 0.0 && a0 >= 0.0) {
            return None;
        }
        let k = gain * b1;
        from_transfer_function::<2>(&[k, k * a0], &[1.0, b0 + b1, b0 * b1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::filters::tests::freq_response;
    use nalgebra::Complex;

    #[test]
    fn canal_matches_eq_19_at_several_frequencies() {
        let c = Canal::PITCH_ROLL;
        let sys = c.state_space().unwrap();
        for &w in &[0.01, 0.5, 3.0, 100.0] {
            let s = Complex::new(0.0, w);
            let one = Complex::new(1.0, 0.0);
            let h = s * s * (s * c.tau_lead + one) * (c.gain * c.tau_a * c.tau_1)
                / ((s * c.tau_a + one) * (s * c.tau_1 + one) * (s * c.tau_2 + one));
            assert!(
                (freq_response(&sys, w) - h).norm() < 1e-9 * h.norm().max(1.0),
                "w={w}"
            );
        }
        // Feed-through G τ_L / τ_2 = 12 G.
        assert!((sys.d[0] - 12.0 * c.gain).abs() < 1e-9);
    }

    #[test]
    fn canal_mid_band_gain_is_one_over_threshold() {
        // Between 1/τ_1 and 1/τ_L the canal reports rate: |H| ≈ G.
        let g = freq_response(&Canal::PITCH_ROLL.state_space().unwrap(), 2.0).norm();
        assert!((g / 28.6479 - 1.0).abs() < 0.02, "{g}");
    }

    #[test]
    fn otolith_dc_and_mid_band_gains() {
        let o = Otolith::SURGE_SWAY;
        let sys = o.state_space().unwrap();
        // DC: K A_0 / B_0 = K/2; mid band (B_0 ≪ ω ≪ B_1): K.
        assert!((sys.dc_gain().unwrap()[0] - o.gain * o.a0 / o.b0).abs() < 1e-12);
        assert!((freq_response(&sys, 5.0).norm() / o.gain - 1.0).abs() < 0.01);
    }

    #[test]
    fn invalid_time_constants_are_refused() {
        assert!(
            Canal {
                tau_2: 0.0,
                ..Canal::YAW
            }
            .state_space()
            .is_none()
        );
        assert!(
            Otolith {
                b1: -1.0,
                ..Otolith::HEAVE
            }
            .state_space()
            .is_none()
        );
    }
}
