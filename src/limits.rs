//! The output stage: keeps every commanded platform axis inside its envelope — position,
//! velocity and acceleration — smoothly, whatever the algorithm asks for.
//!
//! Per axis (surge, sway, heave in m; roll, pitch, yaw in rad), each internal step:
//!
//! 1. **Soft position zone.** The demand p_d is mapped to the target
//!    `p* = soft(p_d)`, the identity for |p_d| ≤ a = (1 − z)·L and
//!    `sign(p_d)·(a + zL·tanh((|p_d| − a)/(zL)))` beyond, so |p*| < L and p* is continuous
//!    with a continuous slope (C¹); its rate is `v* = soft'(p_d)·v_d`. z is
//!    `platform.softZone` (fraction of the limit L).
//! 2. **Tracking.** The commanded state (p, v) follows (p*, v*) with acceleration
//!    `a = (v*_k − v*_{k−1})/dt + ω_t²(p* − p) + 2ω_t(v* − v)` (feed-forward plus a critically
//!    damped correction at ω_t = 2π·`platform.trackingBandwidth`). A demand that the
//!    envelope allows — reachable from the current state with |a| ≤ A, |v| ≤ V and the
//!    braking bound — is passed through exactly instead, so far from the limits the stage is
//!    transparent, and after a limit has acted the tracker converges back to the demand.
//! 3. **Envelope.** `|a| ≤ A`, then `|v| ≤ V`, then the braking bound: moving towards a limit,
//!    `|v| ≤ √(2A(L − |p|))`, the speed from which the platform can still stop at L with the
//!    acceleration A. Position is integrated with the trapezoidal rule and, as a last guard,
//!    clamped to ±L (from inside it can act only by discretisation and rounding amounts,
//!    ≤ A·dt²). The soft zone's own rounding is guarded too: |p*| ≤ L exactly.
//!
//! The result is continuous in position and velocity, bounded in all three, and returns to
//! neutral when the demand does. Rates and accelerations reported are those of the commanded
//! motion itself (`PlatformMotion`), which the simulator-side perception uses.
//!
//! # Limits changed during a run
//!
//! The limits are tunable. Enlarging them is harmless. Reducing them can leave the current
//! state outside the new envelope — a position beyond the new L, a speed above the new V, or
//! a speed towards a limit from which the new A cannot stop in time. The stage never jumps
//! (a jump in the command is exactly what it exists to prevent: a real platform would try to
//! follow it with unbounded acceleration). What "never outside" means then, per axis:
//!
//! - the **acceleration** limit in force holds at every step, without exception;
//! - a **speed** above the new V is shed at the full deceleration A;
//! - a **position** beyond the new L is brought back at the full rates: the stage first
//!   brakes at A (so it may still travel the stopping distance v²/2A outwards, never more),
//!   then drives inwards at A up to V, and enters the new envelope in minimum time for those
//!   bounds (no overshoot through the opposite limit: the braking bound on that side holds);
//! - from the step it is back inside, all three bounds hold again as before, and
//!   `status.limited` is true throughout the recovery.
//!
//! A state that satisfies the envelope in force keeps satisfying it: there is no recovery
//! without a reduction. An axis with all three limits 0 is **locked** at neutral (the FD301's
//! surge, sway and yaw, [`crate::fd301`]); `platform.limit.*` themselves must be positive.

use crate::math;
use crate::motion::{PlatformDemand, PlatformMotion};
use crate::params::{ParamError, ParamSource, positive};
use nalgebra::Vector3;

/// The six axes in the order of [`Envelope`] arrays: surge, sway, heave, roll, pitch, yaw.
pub const AXES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// Limits of one platform, per axis (surge, sway, heave in m; roll, pitch, yaw in rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Envelope {
    /// Position limit L (symmetric), m or rad.
    pub position: [f64; 6],
    /// Velocity limit V, m/s or rad/s.
    pub velocity: [f64; 6],
    /// Acceleration limit A, m/s² or rad/s².
    pub acceleration: [f64; 6],
    /// Soft zone as a fraction of L, in (0, 1).
    pub soft_zone: f64,
    /// Tracking bandwidth, Hz.
    pub bandwidth: f64,
}

impl Envelope {
    /// Reads `platform.limit.<axis>`, `platform.limit.velocity.<axis>`,
    /// `platform.limit.acceleration.<axis>`, `platform.softZone` and
    /// `platform.trackingBandwidth`.
    pub fn from_source(src: &dyn ParamSource) -> Result<Self, ParamError> {
        let mut e = Envelope {
            position: [0.0; 6],
            velocity: [0.0; 6],
            acceleration: [0.0; 6],
            soft_zone: 0.0,
            bandwidth: 0.0,
        };
        for (i, axis) in AXES.iter().enumerate() {
            e.position[i] = positive(src, &format!("platform.limit.{axis}"))?;
            e.velocity[i] = positive(src, &format!("platform.limit.velocity.{axis}"))?;
            e.acceleration[i] = positive(src, &format!("platform.limit.acceleration.{axis}"))?;
        }
        e.soft_zone = positive(src, "platform.softZone")?;
        if e.soft_zone >= 1.0 {
            return Err(ParamError::new(
                "platform.softZone",
                format!("must be < 1, got {}", e.soft_zone),
            ));
        }
        e.bandwidth = positive(src, "platform.trackingBandwidth")?;
        Ok(e)
    }
}

/// The soft zone map of step 1 and its slope: `(soft(x), soft'(x))` for limit `l` and
/// zone fraction `z`.
#[inline]
pub fn soft_clip(x: f64, l: f64, z: f64) -> (f64, f64) {
    let a = (1.0 - z) * l;
    let w = z * l;
    let m = x.abs();
    if m <= a {
        (x, 1.0)
    } else {
        let t = math::tanh((m - a) / w);
        // (1 − z)L + zL can round to one ulp above L: never beyond the limit.
        ((a + w * t).min(l).copysign(x), 1.0 - t * t)
    }
}

/// One axis of the output stage: the commanded position and velocity, and the previous
/// target rate (for the feed-forward acceleration).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Axis {
    p: f64,
    v: f64,
    a: f64,
    target_v: f64,
}

impl Axis {
    /// Advances one step towards demand (pd, vd); returns whether a limit shaped it.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        pd: f64,
        vd: f64,
        l: f64,
        vmax: f64,
        amax: f64,
        z: f64,
        w: f64,
        dt: f64,
    ) -> bool {
        let (target, slope) = soft_clip(pd, l, z);
        let target_v = slope * vd;
        let mut limited = target != pd;
        let bound = |room: f64| {
            0.5 * (-amax * dt + (amax * amax * dt * dt + 8.0 * amax * room.max(0.0)).sqrt())
        };
        let hi = bound(l - self.p - 0.5 * self.v * dt);
        let lo = -bound(l + self.p + 0.5 * self.v * dt);
        // Pass-through: a demand that the envelope allows is reproduced exactly, provided the
        // step from the current state to it is one that an acceleration within A makes.
        let jump = target - (self.p + 0.5 * (self.v + target_v) * dt);
        if jump.abs() <= 0.5 * amax * dt * dt
            && (target_v - self.v).abs() <= amax * dt
            && target_v.abs() <= vmax
            && (lo..=hi).contains(&target_v)
        {
            self.a = (target_v - self.v) / dt;
            self.p = target;
            self.v = target_v;
            self.target_v = target_v;
            return limited;
        }
        let a_ff = (target_v - self.target_v) / dt;
        self.target_v = target_v;
        let outside = self.p.abs() > l;
        let a_des = if outside {
            // Recovery after the limits were reduced below the state (module documentation):
            // head inwards at the full speed; the bounds below shape the approach.
            (-vmax.copysign(self.p) - self.v) / dt
        } else {
            a_ff + w * w * (target - self.p) + 2.0 * w * (target_v - self.v)
        };
        let a = a_des.clamp(-amax, amax);
        limited |= outside || a != a_des;
        let v_track = self.v + a * dt;
        // The speeds the envelope allows at the end of the step, F = [-V, V] ∩ [lo, hi]
        // (never empty: it contains 0), and those an acceleration within A reaches,
        // W = v ± A·dt. Braking bound on both sides (hi, lo above), evaluated at the end of
        // the step: with the trapezoidal position update p' = p + (v + v')dt/2, the largest
        // v' that still allows a stop at ±L with deceleration A solves
        // v'² + A·dt·v' = 2A(L ∓ p − v·dt/2). A state that satisfied the bound keeps
        // satisfying it with |a| ≤ A, so F ∩ W is empty only after a reduction of the
        // limits; then the acceleration bound wins and the stage brakes at A towards F.
        let (f_lo, f_hi) = (lo.max(-vmax), hi.min(vmax));
        let (w_lo, w_hi) = (self.v - amax * dt, self.v + amax * dt);
        let feasible = w_lo <= f_hi && f_lo <= w_hi;
        let v = if feasible {
            v_track.clamp(f_lo, f_hi)
        } else if w_hi < f_lo {
            w_hi
        } else {
            w_lo
        };
        limited |= v != v_track || v.abs() == vmax;
        let mut p = self.p + 0.5 * (self.v + v) * dt;
        if !outside && p.abs() - l <= amax * dt * dt {
            // Last guard: from inside, the braking bound keeps |p| ≤ L up to A·dt²/2 and
            // rounding, which this removes. A larger overshoot can only follow a reduction of
            // A (braking at A then carries the platform beyond L, continuously): that is
            // left to the recovery, not jumped.
            p = p.clamp(-l, l);
        }
        self.a = (v - self.v) / dt;
        self.p = p;
        self.v = v;
        limited
    }
}

/// The 6-DOF output stage; see the module documentation.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputStage {
    envelope: Envelope,
    axes: [Axis; 6],
}

impl OutputStage {
    /// A stage at neutral.
    pub fn new(envelope: Envelope) -> Self {
        OutputStage {
            envelope,
            axes: [Axis::default(); 6],
        }
    }

    /// Changes the limits (a tunable change), keeping the state. The next steps bring the
    /// platform inside the new envelope at the allowed rates.
    pub fn set_envelope(&mut self, envelope: Envelope) {
        self.envelope = envelope;
    }

    /// The limits in force.
    pub fn envelope(&self) -> &Envelope {
        &self.envelope
    }

    /// One internal step of `dt` seconds: the commanded motion for `demand`, and whether
    /// any limit acted.
    pub fn step(&mut self, demand: &PlatformDemand, dt: f64) -> (PlatformMotion, bool) {
        let e = &self.envelope;
        let w = 2.0 * std::f64::consts::PI * e.bandwidth;
        let mut limited = false;
        for i in 0..6 {
            let (pd, vd) = if i < 3 {
                (demand.position[i], demand.velocity[i])
            } else {
                (demand.attitude[i - 3], demand.attitude_rate[i - 3])
            };
            // A non-finite demand is treated as neutral: nothing non-finite reaches the platform.
            let (pd, vd) = if pd.is_finite() && vd.is_finite() {
                (pd, vd)
            } else {
                (0.0, 0.0)
            };
            limited |= self.axes[i].step(
                pd,
                vd,
                e.position[i],
                e.velocity[i],
                e.acceleration[i],
                e.soft_zone,
                w,
                dt,
            );
        }
        (self.motion(), limited)
    }

    /// The commanded motion of the last step.
    pub fn motion(&self) -> PlatformMotion {
        let g = |f: fn(&Axis) -> f64, o: usize| {
            Vector3::new(f(&self.axes[o]), f(&self.axes[o + 1]), f(&self.axes[o + 2]))
        };
        PlatformMotion {
            position: g(|a| a.p, 0),
            velocity: g(|a| a.v, 0),
            acceleration: g(|a| a.a, 0),
            attitude: g(|a| a.p, 3),
            attitude_rate: g(|a| a.v, 3),
            attitude_acceleration: g(|a| a.a, 3),
        }
    }
}

/// FMU-state serialisation: the dynamic state of the block (see `crate::snapshot`).
mod state_visit {
    use super::{Axis, OutputStage};
    use crate::snapshot::{StateVisitor, VisitState};

    /// The dynamic state: position, velocity, acceleration and previous target rate of each axis
    /// (the envelope follows from the parameters).
    impl VisitState for OutputStage {
        fn visit_state(&mut self, v: &mut dyn StateVisitor) {
            let OutputStage { envelope: _, axes } = self;
            for Axis {
                p,
                v: vel,
                a,
                target_v,
            } in axes.iter_mut()
            {
                v.f64(p);
                v.f64(vel);
                v.f64(a);
                v.f64(target_v);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env(l: f64, v: f64, a: f64) -> Envelope {
        Envelope {
            position: [l; 6],
            velocity: [v; 6],
            acceleration: [a; 6],
            soft_zone: 0.2,
            bandwidth: 5.0,
        }
    }

    fn demand_x(p: f64, v: f64) -> PlatformDemand {
        PlatformDemand {
            position: Vector3::new(p, 0.0, 0.0),
            velocity: Vector3::new(v, 0.0, 0.0),
            ..Default::default()
        }
    }

    /// A tiny deterministic PRNG (xorshift64*) for property tests without a dependency.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn soft_clip_is_identity_inside_and_bounded_and_c1() {
        let (l, z) = (1.0, 0.2);
        assert_eq!(soft_clip(0.5, l, z), (0.5, 1.0));
        assert_eq!(soft_clip(-0.8, l, z), (-0.8, 1.0));
        for &x in &[0.81, 1.0, 5.0, 1e9, -3.0] {
            let (y, s) = soft_clip(x, l, z);
            assert!(y.abs() <= l && (0.0..=1.0).contains(&s));
            // slope matches the numerical derivative
            let h = 1e-7;
            let num = (soft_clip(x + h, l, z).0 - soft_clip(x - h, l, z).0) / (2.0 * h);
            assert!((num - s).abs() < 1e-6, "x={x}");
        }
        // continuity of value and slope at the zone edge
        let a = 0.8;
        assert!((soft_clip(a + 1e-12, l, z).0 - a).abs() < 1e-11);
        assert!((soft_clip(a + 1e-9, l, z).1 - 1.0).abs() < 1e-8);
    }

    #[test]
    fn tracks_a_smooth_demand_inside_the_envelope() {
        let mut st = OutputStage::new(env(1.0, 2.0, 20.0));
        let dt = 1e-3;
        let mut worst: f64 = 0.0;
        for k in 1..=5000 {
            let t = k as f64 * dt;
            let w = 2.0;
            let (p, v) = (0.3 * (1.0 - math::cos(w * t)), 0.3 * w * math::sin(w * t));
            let (m, limited) = st.step(&demand_x(p, v), dt);
            assert!(!limited);
            worst = worst.max((m.position.x - p).abs());
        }
        assert!(worst < 1e-12, "tracking error {worst}");
    }

    #[test]
    fn random_violent_demands_never_leave_the_envelope() {
        let e = env(0.5, 0.8, 5.0);
        let mut st = OutputStage::new(e);
        let mut rng = Rng(0x1234_5678);
        let dt = 1e-3;
        let (mut pd, mut vd) = (0.0, 0.0);
        let mut prev = st.motion();
        for _ in 0..200_000 {
            if rng.next() < 0.01 {
                pd = (rng.next() - 0.5) * 200.0;
                vd = (rng.next() - 0.5) * 1000.0;
            }
            let d = PlatformDemand {
                position: Vector3::new(pd, -pd, pd * rng.next()),
                velocity: Vector3::new(vd, vd, -vd),
                attitude: Vector3::new(pd, pd * 0.3, -pd),
                attitude_rate: Vector3::new(-vd, vd, vd),
            };
            let (m, _) = st.step(&d, dt);
            for i in 0..3 {
                for (x, v, a) in [
                    (m.position[i], m.velocity[i], m.acceleration[i]),
                    (
                        m.attitude[i],
                        m.attitude_rate[i],
                        m.attitude_acceleration[i],
                    ),
                ] {
                    assert!(x.abs() <= 0.5 && v.abs() <= 0.8 + 1e-12, "x={x} v={v}");
                    assert!(
                        a.abs() <= 5.0 * (1.0 + 1e-9) || a.abs() <= 5.0 + 1e-9,
                        "a={a}"
                    );
                }
                // continuity: position moves at most V·dt per step
                assert!((m.position[i] - prev.position[i]).abs() <= 0.8 * dt + 1e-12);
            }
            prev = m;
        }
    }

    #[test]
    fn sustained_demand_beyond_the_limit_settles_inside_without_chatter() {
        let mut st = OutputStage::new(env(1.0, 1.0, 10.0));
        let dt = 1e-3;
        let mut last = 0.0;
        for k in 0..20_000 {
            let (m, _) = st.step(&demand_x(3.0, 0.0), dt);
            if k > 15_000 {
                // no chatter: the command is still
                assert!((m.position.x - last).abs() < 1e-9);
            }
            last = m.position.x;
        }
        let want = soft_clip(3.0, 1.0, 0.2).0;
        assert!((last - want).abs() < 1e-6 && last < 1.0);
    }

    #[test]
    fn returns_to_neutral_when_the_demand_stops() {
        let mut st = OutputStage::new(env(1.0, 1.0, 10.0));
        for _ in 0..3000 {
            st.step(&demand_x(5.0, 0.0), 1e-3);
        }
        let mut peak_neg: f64 = 0.0;
        for _ in 0..5000 {
            let (m, _) = st.step(&demand_x(0.0, 0.0), 1e-3);
            peak_neg = peak_neg.min(m.position.x);
        }
        let m = st.motion();
        assert!(m.position.x.abs() < 1e-6 && m.velocity.x.abs() < 1e-6);
        assert!(peak_neg > -0.05, "overshoot {peak_neg}");
    }

    #[test]
    fn non_finite_demand_becomes_neutral() {
        let mut st = OutputStage::new(env(1.0, 1.0, 10.0));
        for _ in 0..100 {
            let (m, _) = st.step(&demand_x(f64::NAN, f64::INFINITY), 1e-3);
            assert!(
                m.position.x.is_finite()
                    && m.velocity.x.is_finite()
                    && m.acceleration.x.is_finite()
            );
        }
    }

    /// Drives one axis (surge) of `st` with a ramp demand `p = rate·t` for `t` seconds.
    fn ramp(st: &mut OutputStage, rate: f64, t: f64, dt: f64) {
        let n = (t / dt).round() as usize;
        for k in 1..=n {
            st.step(&demand_x(rate * k as f64 * dt, rate), dt);
        }
    }

    #[test]
    fn a_reduced_position_limit_is_reached_in_minimum_time_without_a_jump() {
        let dt = 1e-3;
        let (v_lim, a_lim) = (1.0, 6.0);
        let mut st = OutputStage::new(env(2.0, 10.0, 100.0));
        ramp(&mut st, 0.5, 1.8, dt);
        let m0 = st.motion();
        assert!((m0.position.x - 0.9).abs() < 1e-9 && (m0.velocity.x - 0.5).abs() < 1e-9);
        // The limit drops below the state, while the platform moves outwards at 0.5 m/s and
        // the demand keeps growing.
        st.set_envelope(env(0.3, v_lim, a_lim));
        let (p0, v0) = (m0.position.x, m0.velocity.x);
        // Bang-bang minimum time: brake and reverse at A up to −V, then cruise to L.
        let t1 = (v0 + v_lim) / a_lim;
        let p1 = p0 + v0 * t1 - 0.5 * a_lim * t1 * t1;
        let t_min = t1 + (p1 - 0.3) / v_lim;
        let (mut prev, mut inside_at) = (m0, None);
        for k in 1..=6000 {
            let t = 1.8 + k as f64 * dt;
            let (m, limited) = st.step(&demand_x(0.5 * t, 0.5), dt);
            let (p, v, a) = (m.position.x, m.velocity.x, m.acceleration.x);
            assert!(a.abs() <= a_lim * (1.0 + 1e-12), "k={k} a={a}");
            assert!(p <= p0 + v0 * v0 / (2.0 * a_lim) + 1e-9, "k={k} p={p}");
            assert!(
                (p - prev.position.x).abs() <= 0.5 * (v.abs() + prev.velocity.x.abs()) * dt + 1e-15
            );
            match inside_at {
                None if p <= 0.3 => inside_at = Some(k as f64 * dt),
                None => assert!(limited, "the recovery is reported"),
                Some(_) => assert!(p.abs() <= 0.3 && v.abs() <= v_lim, "k={k} p={p} v={v}"),
            }
            prev = m;
        }
        let t_in = inside_at.expect("back inside the reduced envelope");
        assert!(
            t_in <= t_min + 3.0 * dt && t_in >= t_min - 3.0 * dt,
            "{t_in} vs {t_min}"
        );
        // and it settles at the soft-zone target of the (still growing) demand
        assert!(prev.position.x > 0.29 && prev.velocity.x.abs() < 1e-3);
    }

    #[test]
    fn reduced_rate_limits_shed_the_excess_at_the_new_acceleration() {
        let dt = 1e-3;
        let mut st = OutputStage::new(env(10.0, 10.0, 100.0));
        ramp(&mut st, 0.9, 1.0, dt);
        assert!((st.motion().velocity.x - 0.9).abs() < 1e-9);
        st.set_envelope(env(10.0, 0.2, 0.5));
        let mut v_prev = 0.9;
        let mut within = None;
        for k in 1..=5000 {
            let (m, _) = st.step(&demand_x(0.9 * (1.0 + k as f64 * dt), 0.9), dt);
            let (v, a) = (m.velocity.x, m.acceleration.x);
            assert!(a.abs() <= 0.5 * (1.0 + 1e-12), "k={k} a={a}");
            match within {
                None if v <= 0.2 => within = Some(k),
                None => assert!((v_prev - v - 0.5 * dt).abs() < 1e-12, "sheds at A"),
                Some(_) => assert!(v.abs() <= 0.2 + 1e-15),
            }
            v_prev = v;
        }
        // (0.9 − 0.2)/0.5 = 1.4 s (one step more by rounding)
        assert!(matches!(within, Some(1400 | 1401)), "{within:?}");
    }

    /// The feasible state of one axis for an envelope: inside, not too fast, and able to
    /// stop before either limit.
    fn feasible(p: f64, v: f64, l: f64, vmax: f64, amax: f64) -> bool {
        let towards = if v * p >= 0.0 {
            l - p.abs()
        } else {
            l + p.abs()
        };
        p.abs() <= l && v.abs() <= vmax && v * v <= 2.0 * amax * towards.max(0.0) + 1e-9
    }

    #[test]
    fn random_limit_changes_keep_the_envelope_in_force() {
        let dt = 1e-3;
        let mut rng = Rng(0xfeed_beef);
        let mut e = env(0.5, 0.8, 5.0);
        let mut st = OutputStage::new(e);
        let (mut pd, mut vd) = (0.0, 0.0);
        // per axis: (end of the recovery window, excursion bound, speed bound)
        let mut recovery = [(0.0, 0.0, 0.0); 6];
        let mut recoveries = 0;
        for k in 0..100_000 {
            let t = k as f64 * dt;
            if rng.next() < 0.002 {
                let before = st.motion();
                for i in 0..6 {
                    e.position[i] = 0.05 + 2.0 * rng.next();
                    e.velocity[i] = 0.05 + 2.0 * rng.next();
                    e.acceleration[i] = 0.5 + 20.0 * rng.next();
                }
                e.soft_zone = 0.05 + 0.9 * rng.next();
                e.bandwidth = 0.5 + 10.0 * rng.next();
                st.set_envelope(e);
                for (i, r) in recovery.iter_mut().enumerate() {
                    let (p, v) = axis(&before, i);
                    let (l, vm, am) = (e.position[i], e.velocity[i], e.acceleration[i]);
                    if !feasible(p, v, l, vm, am) {
                        recoveries += 1;
                        let stop = v * v / (2.0 * am);
                        let speed = vm.min((4.0 * am * l).sqrt() - am * dt);
                        let window = (v.abs() + vm) / am + (p.abs() + stop + l) / speed + 10.0 * dt;
                        *r = (t + window, p.abs() + stop + 1e-9, v.abs().max(vm) + 1e-12);
                    } else {
                        *r = (0.0, 0.0, 0.0);
                    }
                }
            }
            if rng.next() < 0.01 {
                pd = (rng.next() - 0.5) * 20.0;
                vd = (rng.next() - 0.5) * 100.0;
            }
            let d = PlatformDemand {
                position: Vector3::new(pd, -pd, pd * rng.next()),
                velocity: Vector3::new(vd, vd, -vd),
                attitude: Vector3::new(pd, pd * 0.3, -pd),
                attitude_rate: Vector3::new(-vd, vd, vd),
            };
            let (m, _) = st.step(&d, dt);
            for (i, r) in recovery.iter().enumerate() {
                let (p, v) = axis(&m, i);
                let a = if i < 3 {
                    m.acceleration[i]
                } else {
                    m.attitude_acceleration[i - 3]
                };
                let (l, vm, am) = (e.position[i], e.velocity[i], e.acceleration[i]);
                assert!(a.abs() <= am * (1.0 + 1e-12), "k={k} axis {i}: a={a}");
                if t < r.0 {
                    assert!(
                        p.abs() <= r.1.max(l) && v.abs() <= r.2,
                        "k={k} axis {i}: p={p} v={v} {r:?}"
                    );
                } else {
                    assert!(
                        p.abs() <= l && v.abs() <= vm + 1e-12,
                        "k={k} axis {i}: p={p} v={v}"
                    );
                }
            }
        }
        assert!(
            recoveries > 50,
            "the test reduced limits below the state: {recoveries}"
        );
    }

    fn axis(m: &PlatformMotion, i: usize) -> (f64, f64) {
        if i < 3 {
            (m.position[i], m.velocity[i])
        } else {
            (m.attitude[i - 3], m.attitude_rate[i - 3])
        }
    }

    #[test]
    fn an_axis_with_zero_limits_is_locked_at_neutral() {
        let mut e = env(1.0, 1.0, 10.0);
        e.position[0] = 0.0;
        e.velocity[0] = 0.0;
        e.acceleration[0] = 0.0;
        let mut st = OutputStage::new(e);
        for &(p, v) in &[(0.0, 0.0), (3.0, 1.0), (-1e9, 5.0), (f64::NAN, 0.0)] {
            for _ in 0..100 {
                let (m, _) = st.step(&demand_x(p, v), 1e-3);
                assert_eq!(
                    (m.position.x, m.velocity.x, m.acceleration.x),
                    (0.0, 0.0, 0.0)
                );
            }
        }
        let (_, limited) = st.step(&demand_x(0.0, 0.0), 1e-3);
        assert!(!limited, "no demand on the locked axis, nothing limited");
    }
}
