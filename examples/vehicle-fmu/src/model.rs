//! The vehicle: a single-track (bicycle) model with saturating tyres, longitudinal dynamics
//! with load transfer, body roll and pitch as spring-damper modes, and a scripted driver.
//! Equations, parameters and axes: examples/README.md. Axes are ISO 8855 (x forward, y
//! left, z up), Euler angles 3-2-1 (roll φ > 0 right side down, pitch θ > 0 nose down).

use std::f64::consts::PI;

pub const G: f64 = 9.81;

/// The vehicle's parameters (a mid-size passenger car; examples/README.md).
#[derive(Clone, Copy, Debug)]
pub struct Car {
    /// Mass, kg.
    pub m: f64,
    /// Yaw, roll and pitch inertia of the body, kg m².
    pub iz: f64,
    pub ix: f64,
    pub iy: f64,
    /// CG to front and rear axle, m.
    pub a: f64,
    pub b: f64,
    /// CG height above ground, and above the roll axis, m.
    pub h: f64,
    pub h_roll: f64,
    /// Cornering stiffness of the front and rear axle, N/rad.
    pub c_front: f64,
    pub c_rear: f64,
    /// Roll and pitch stiffness (N m/rad) and damping (N m s/rad).
    pub k_roll: f64,
    pub d_roll: f64,
    pub k_pitch: f64,
    pub d_pitch: f64,
    /// Aerodynamic drag ½ ρ c_d A, kg/m, and rolling-resistance coefficient.
    pub drag: f64,
    pub rolling: f64,
    /// Quarter car for the heave on a rough road: a quarter of the sprung mass and one wheel
    /// (kg), suspension stiffness (N/m) and damping (N s/m), tyre stiffness (N/m).
    pub qc_sprung: f64,
    pub qc_wheel: f64,
    pub qc_k: f64,
    pub qc_c: f64,
    pub qc_tyre: f64,
}

pub const CAR: Car = Car {
    m: 1500.0,
    iz: 2500.0,
    ix: 550.0,
    iy: 2200.0,
    a: 1.2,
    b: 1.5,
    h: 0.55,
    h_roll: 0.45,
    c_front: 80_000.0,
    c_rear: 100_000.0,
    k_roll: 70_000.0,
    d_roll: 5_000.0,
    k_pitch: 150_000.0,
    d_pitch: 10_000.0,
    drag: 0.4,
    rolling: 0.012,
    qc_sprung: 400.0,
    qc_wheel: 40.0,
    qc_k: 22_000.0,
    qc_c: 1_800.0,
    qc_tyre: 200_000.0,
};

/// The manoeuvres of the scripted driver (parameter `manoeuvre`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Manoeuvre {
    HardBrake = 1,
    Launch = 2,
    DoubleLaneChange = 3,
    Slalom = 4,
    StepSteer = 5,
    CityStop = 6,
    Corner = 7,
    RoughRoad = 8,
    Composite = 9,
}

impl Manoeuvre {
    pub fn from_int(v: i32) -> Option<Self> {
        Some(match v {
            1 => Manoeuvre::HardBrake,
            2 => Manoeuvre::Launch,
            3 => Manoeuvre::DoubleLaneChange,
            4 => Manoeuvre::Slalom,
            5 => Manoeuvre::StepSteer,
            6 => Manoeuvre::CityStop,
            7 => Manoeuvre::Corner,
            8 => Manoeuvre::RoughRoad,
            9 => Manoeuvre::Composite,
            _ => return None,
        })
    }
}

/// State: speeds u, v (m/s, yaw-plane axes), yaw rate r (rad/s), heading ψ, position X, Y,
/// roll φ and its rate, pitch θ and its rate, the distance travelled (m), and the quarter
/// car's body and wheel heave z_s, z_u (m) with their rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    pub u: f64,
    pub v: f64,
    pub r: f64,
    pub psi: f64,
    pub x: f64,
    pub y: f64,
    pub roll: f64,
    pub roll_rate: f64,
    pub pitch: f64,
    pub pitch_rate: f64,
    pub distance: f64,
    pub heave: f64,
    pub heave_rate: f64,
    pub wheel: f64,
    pub wheel_rate: f64,
}

const N: usize = 15;

impl State {
    fn to_array(self) -> [f64; N] {
        [
            self.u,
            self.v,
            self.r,
            self.psi,
            self.x,
            self.y,
            self.roll,
            self.roll_rate,
            self.pitch,
            self.pitch_rate,
            self.distance,
            self.heave,
            self.heave_rate,
            self.wheel,
            self.wheel_rate,
        ]
    }
    fn from_array(s: [f64; N]) -> Self {
        State {
            u: s[0],
            v: s[1],
            r: s[2],
            psi: s[3],
            x: s[4],
            y: s[5],
            roll: s[6],
            roll_rate: s[7],
            pitch: s[8],
            pitch_rate: s[9],
            distance: s[10],
            heave: s[11],
            heave_rate: s[12],
            wheel: s[13],
            wheel_rate: s[14],
        }
    }
}

/// The driver's commands and the road: road-wheel steering angle δ (rad, > 0 left), the
/// demanded longitudinal acceleration (m/s², drive > 0, brake < 0) and the road height under
/// the wheel z_r (m, ISO 8608 profile; 0 on a smooth road). All held over an internal step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    pub steer: f64,
    pub accel: f64,
    pub road: f64,
}

/// A smooth step 0 → 1 over [t0, t0 + d] (raised cosine).
fn ramp(t: f64, t0: f64, d: f64) -> f64 {
    if t <= t0 {
        0.0
    } else if t >= t0 + d {
        1.0
    } else {
        0.5 - 0.5 * (PI * (t - t0) / d).cos()
    }
}

/// A pulse of level 1 over [t0, t1], entered and left with raised-cosine ramps of `r` s
/// inside the interval (the scenario library's `Drive.accel`).
fn pulse(t: f64, t0: f64, t1: f64, r: f64) -> f64 {
    ramp(t, t0, r) * (1.0 - ramp(t, t1 - r, r))
}

/// Steady-state road-wheel steer for a lateral acceleration `ay` (m/s²) at speed `u` (m/s)
/// of the linear single-track model of this car: δ = (L + K u²) a_y/u², with the
/// understeer gradient K = m/L (b/C_f − a/C_r) (s²/m).
pub fn steer_for(ay: f64, u: f64) -> f64 {
    let l = CAR.a + CAR.b;
    let k = CAR.m / l * (CAR.b / CAR.c_front - CAR.a / CAR.c_rear);
    (l + k * u * u) * ay / (u * u)
}

/// ISO 8608 displacement PSD at n₀ = 0.1 cycles/m, the geometric mean of classes B and C, m³.
pub const ISO8608_B: f64 = 64e-6;
pub const ISO8608_C: f64 = 256e-6;

/// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
/// OOPSLA 2014): the `i`-th number of the sequence of `seed`, as a fraction in [0, 1).
fn uniform(seed: u64, i: u64) -> f64 {
    let mut z = seed.wrapping_add((i + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// A road profile of unit ISO 8608 class (G_d(n₀) = 1 m³) at distance `x` (m): the sum of
/// cosines √(2 G_d(n) Δn) cos(2π n x + φ_k), G_d(n) = (n/n₀)⁻², n₀ = 0.1 cycles/m, n from
/// 0.011 to 2.83 cycles/m in steps Δn = 0.01 (the standard's range, as scenarios/generate.py),
/// phases φ_k uniform in [0, 2π) from `seed`. Scale by √G_d(n₀) for a class.
pub fn road_profile(seed: u64, x: f64) -> f64 {
    let dn = 0.01;
    let mut z = 0.0;
    for k in 0..282 {
        let n = 0.011 + dn * k as f64;
        let amp = (2.0 * (0.1 / n) * (0.1 / n) * dn).sqrt();
        let phase = 2.0 * PI * uniform(seed, k);
        z += amp * (2.0 * PI * n * x + phase).cos();
    }
    z
}

/// The road of the rough-road stretch [t0, t1] (faded in and out over 1 s): class B, blended
/// into class C over 1 s from `t_c` (class C from the start when `t_c` ≤ t0).
fn rough(t: f64, x: f64, t0: f64, t1: f64, t_c: f64, seed: u64) -> f64 {
    let envelope = pulse(t, t0, t1, 1.0);
    if envelope == 0.0 {
        return 0.0;
    }
    let (b, c) = (ISO8608_B.sqrt(), ISO8608_C.sqrt());
    let scale = if t_c <= t0 {
        c
    } else {
        b + (c - b) * ramp(t, t_c, 1.0)
    };
    envelope * scale * road_profile(seed, x)
}

/// The acceleration that cancels the driving resistances (drag and rolling) while the car
/// moves, m/s², so that the speed follows the integral of the demanded profile.
fn resistance(u: f64) -> f64 {
    if u > 1e-3 {
        (CAR.drag * u * u) / CAR.m + CAR.rolling * G
    } else {
        0.0
    }
}

/// Braking to standstill: −d ramped in over 0.5 s from t0, scaled by √(u/1.5 m/s) below
/// 1.5 m/s so that it fades out as the car stops (no stop jerk), active until t1.
fn stop(t: f64, u: f64, t0: f64, t1: f64, d: f64) -> f64 {
    if t < t0 || t >= t1 {
        return 0.0;
    }
    -d * ramp(t, t0, 0.5) * (u.max(0.0) / 1.5).sqrt().min(1.0)
}

/// The scripted driver: manoeuvre, initial speed u0, time t, state s. The plan of each
/// manoeuvre and its source: examples/README.md. Manoeuvres 2 to 9 are the steer, speed and
/// road scripts of the scenario library (scenarios/generate.py) with the steer amplitudes of
/// this car's own steady-state gain ([`steer_for`]).
pub fn driver(m: Manoeuvre, u0: f64, t: f64, s: &State) -> Command {
    let hold_speed = 0.5 * (u0 - s.u);
    // Speed held against the driving resistances (manoeuvres 3 to 8).
    let hold = |steer: f64| Command {
        steer,
        accel: hold_speed + resistance(s.u),
        road: 0.0,
    };
    let sine = |t: f64, t0: f64, period: f64, cycles: f64| {
        if t < t0 || t > t0 + cycles * period {
            0.0
        } else {
            (2.0 * PI * (t - t0) / period).sin()
        }
    };
    match m {
        // Speed held, then full braking from t = 1 s (−8 m/s² reached in 0.2 s) to standstill.
        Manoeuvre::HardBrake => {
            let brake = ramp(t, 1.0, 0.2);
            Command {
                steer: 0.0,
                accel: (1.0 - brake) * hold_speed - 8.0 * brake,
                road: 0.0,
            }
        }
        // Launch from rest: 4 m/s² from t = 1 s to 4.6 s, overlapped from 4.3 s by 2 m/s² to
        // 9.3 s (0.3 s ramps), then coasting without resistance.
        Manoeuvre::Launch => Command {
            steer: 0.0,
            accel: 4.0 * pulse(t, 1.0, 4.6, 0.3) + 2.0 * pulse(t, 4.3, 9.3, 0.3) + resistance(s.u),
            road: 0.0,
        },
        // Two one-period steer sines of 2.6 s, 1.1 s apart, from t = 2 s, for a_y = 3.5 m/s²
        // (first to the left); speed held.
        Manoeuvre::DoubleLaneChange => {
            let amp = steer_for(3.5, u0.max(1.0));
            hold(amp * (sine(t, 2.0, 2.6, 1.0) - sine(t, 5.7, 2.6, 1.0)))
        }
        // Cones 18 m apart: sine steer of period 36 m / u0, 5 periods from t = 2 s, for
        // a_y = 3 m/s²; speed held.
        Manoeuvre::Slalom => {
            let u = u0.max(1.0);
            hold(steer_for(3.0, u) * sine(t, 2.0, 36.0 / u, 5.0))
        }
        // Step steer (ISO 7401 style): to a_y = 4 m/s² in 0.2 s at t = 2 s, held, released in
        // 0.2 s at t = 6.8 s; speed held.
        Manoeuvre::StepSteer => hold(steer_for(4.0, u0.max(1.0)) * pulse(t, 2.0, 7.0, 0.2)),
        // Brake at −2.5 m/s² from t = 2 s to standstill, stand, pull away at 2 m/s² from
        // t = 13 s to 21 s.
        Manoeuvre::CityStop => Command {
            steer: 0.0,
            accel: stop(t, s.u, 2.0, 13.0, 2.5) + 2.0 * pulse(t, 13.0, 21.0, 0.5) + resistance(s.u),
            road: 0.0,
        },
        // Steady-state corner to the left: 2 s entry from t = 2 s to a_y = 4 m/s², held 8 s,
        // 2 s exit; speed held.
        Manoeuvre::Corner => hold(steer_for(4.0, u0.max(1.0)) * pulse(t, 2.0, 14.0, 2.0)),
        // Rough road from t = 1 s to 23 s: ISO 8608 class B, class C from 12 s; speed held.
        Manoeuvre::RoughRoad => Command {
            road: rough(t, s.distance, 1.0, 23.0, 12.0, 8608),
            ..hold(0.0)
        },
        // The composite drive of the scenario library, 150 s from rest.
        Manoeuvre::Composite => {
            let a1 = steer_for(3.5, 20.0);
            let a2 = steer_for(3.0, 20.0);
            let a3 = steer_for(2.5, 20.0);
            let a4 = steer_for(3.0, 10.0);
            let steer = a1 * pulse(t, 14.0, 22.0, 2.0) - a1 * pulse(t, 27.0, 33.5, 1.5)
                + a2 * sine(t, 38.0, 2.8, 1.0)
                + a3 * sine(t, 60.0, 2.0, 4.0)
                - a4 * pulse(t, 78.0, 83.0, 1.0);
            let accel = 2.5 * pulse(t, 2.0, 10.5, 0.5) - 5.0 * pulse(t, 72.0, 74.3, 0.3)
                + 1.5 * pulse(t, 88.0, 90.9, 0.3)
                + stop(t, s.u, 98.0, 115.0, 2.5)
                + 2.0 * pulse(t, 115.0, 123.0, 0.5)
                - 1.5 * pulse(t, 130.0, 134.0, 0.5)
                + resistance(s.u);
            Command {
                steer,
                accel,
                road: rough(t, s.distance, 45.0, 57.0, 45.0, 3888),
            }
        }
    }
}

/// The vehicle's accelerations at a state and command: (u̇, v̇, ṙ, φ̈, θ̈) and the CG
/// acceleration in the yaw plane a_x = u̇ − v r, a_y = v̇ + u r.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rates {
    pub du: f64,
    pub dv: f64,
    pub dr: f64,
    pub roll_acc: f64,
    pub pitch_acc: f64,
    pub ax: f64,
    pub ay: f64,
    /// The quarter car's body and wheel heave accelerations z̈_s, z̈_u, m/s².
    pub heave_acc: f64,
    pub wheel_acc: f64,
}

/// Saturating tyre: F = μ F_z tanh(C α / (μ F_z)) (linear C α for small slip α).
fn tyre(c: f64, alpha: f64, fz: f64, mu: f64) -> f64 {
    let cap = (mu * fz).max(1.0);
    cap * (c * alpha / cap).tanh()
}

/// The equations of motion (examples/README.md). `ax_prev` is the longitudinal acceleration
/// of the last step, for the load transfer (no algebraic loop).
pub fn rates(car: &Car, mu: f64, s: &State, cmd: &Command, ax_prev: f64) -> Rates {
    let l = car.a + car.b;
    let fz_front = car.m * (G * car.b - car.h * ax_prev) / l;
    let fz_rear = car.m * (G * car.a + car.h * ax_prev) / l;
    let u_eff = s.u.max(1.0);
    let alpha_f = cmd.steer - (s.v + car.a * s.r) / u_eff;
    let alpha_r = -(s.v - car.b * s.r) / u_eff;
    let fy_f = tyre(car.c_front, alpha_f, fz_front, mu);
    let fy_r = tyre(car.c_rear, alpha_r, fz_rear, mu);
    // Longitudinal force: the demand, within the friction of both axles.
    let fx = (car.m * cmd.accel).clamp(-mu * car.m * G, mu * car.m * G);
    let resist = car.drag * s.u * s.u + car.rolling * car.m * G;
    let moving = s.u > 1e-3;
    let mut du =
        (fx - if moving { resist } else { 0.0 } - fy_f * cmd.steer.sin()) / car.m + s.v * s.r;
    if !moving && du < 0.0 {
        du = 0.0; // at standstill the brakes hold the car
    }
    let dv = (fy_f * cmd.steer.cos() + fy_r) / car.m - s.u * s.r;
    let dr = (car.a * fy_f * cmd.steer.cos() - car.b * fy_r) / car.iz;
    let ax = du - s.v * s.r;
    let ay = dv + s.u * s.r;
    // Body roll: the lateral inertia force at h_roll rolls the body outwards (φ > 0 for a
    // left turn, a_y > 0); pitch: braking (a_x < 0) dives the nose (θ > 0).
    let roll_acc = (car.m * car.h_roll * (ay + G * s.roll.sin())
        - car.k_roll * s.roll
        - car.d_roll * s.roll_rate)
        / car.ix;
    let pitch_acc =
        (-car.m * car.h * ax - car.k_pitch * s.pitch - car.d_pitch * s.pitch_rate) / car.iy;
    // Heave: the quarter car on the road height z_r under the wheel (static equilibrium = 0).
    let spring = car.qc_k * (s.heave - s.wheel) + car.qc_c * (s.heave_rate - s.wheel_rate);
    let heave_acc = -spring / car.qc_sprung;
    let wheel_acc = (spring - car.qc_tyre * (s.wheel - cmd.road)) / car.qc_wheel;
    Rates {
        du,
        dv,
        dr,
        roll_acc,
        pitch_acc,
        ax,
        ay,
        heave_acc,
        wheel_acc,
    }
}

fn derivative(car: &Car, mu: f64, s: [f64; N], cmd: &Command, ax_prev: f64) -> [f64; N] {
    let st = State::from_array(s);
    let k = rates(car, mu, &st, cmd, ax_prev);
    let (sp, cp) = st.psi.sin_cos();
    [
        k.du,
        k.dv,
        k.dr,
        st.r,
        st.u * cp - st.v * sp,
        st.u * sp + st.v * cp,
        st.roll_rate,
        k.roll_acc,
        st.pitch_rate,
        k.pitch_acc,
        st.u,
        st.heave_rate,
        k.heave_acc,
        st.wheel_rate,
        k.wheel_acc,
    ]
}

/// One classical Runge-Kutta step of h seconds with the command held.
pub fn rk4(car: &Car, mu: f64, s: &State, cmd: &Command, ax_prev: f64, h: f64) -> State {
    let x = s.to_array();
    let add = |a: [f64; N], b: [f64; N], f: f64| -> [f64; N] {
        let mut o = a;
        for i in 0..N {
            o[i] += f * b[i];
        }
        o
    };
    let k1 = derivative(car, mu, x, cmd, ax_prev);
    let k2 = derivative(car, mu, add(x, k1, h / 2.0), cmd, ax_prev);
    let k3 = derivative(car, mu, add(x, k2, h / 2.0), cmd, ax_prev);
    let k4 = derivative(car, mu, add(x, k3, h), cmd, ax_prev);
    let mut o = x;
    for i in 0..N {
        o[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    let mut s = State::from_array(o);
    if s.u < 1e-3 && cmd.accel <= 0.0 {
        s.u = 0.0; // stopped
    }
    s
}

/// What the vehicle outputs, ISO 8855 axes: the CG's kinematic acceleration in body axes,
/// body rates, body angular acceleration, Euler rates, body and inertial velocity, attitude
/// and its quaternion (body to inertial).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub acceleration: [f64; 3],
    pub angular_velocity: [f64; 3],
    pub angular_acceleration: [f64; 3],
    pub euler_rate: [f64; 3],
    pub velocity_body: [f64; 3],
    pub velocity_inertial: [f64; 3],
    pub attitude: [f64; 3],
    pub quaternion: [f64; 4],
}

/// v_body = Rᵀ v for R = R_z(ψ) R_y(θ) R_x(φ) (body to inertial, 3-2-1).
fn to_body(e: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    let (sf, cf) = e[0].sin_cos();
    let (st, ct) = e[1].sin_cos();
    let (sp, cp) = e[2].sin_cos();
    let r = [
        [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
        [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
        [-st, sf * ct, cf * ct],
    ];
    [0, 1, 2].map(|j| r[0][j] * v[0] + r[1][j] * v[1] + r[2][j] * v[2])
}

/// The outputs of state `s` with rates `k`.
pub fn outputs(s: &State, k: &Rates) -> Outputs {
    let e = [s.roll, s.pitch, s.psi];
    let (sf, cf) = s.roll.sin_cos();
    let (st, ct) = s.pitch.sin_cos();
    let (pd, td, yd) = (s.roll_rate, s.pitch_rate, s.r);
    let (pdd, tdd, ydd) = (k.roll_acc, k.pitch_acc, k.dr);
    // ω = T_S⁻¹ β̇ and its derivative ω̇ = T_S⁻¹ β̈ + (d/dt T_S⁻¹) β̇.
    let omega = [
        pd - st * yd,
        cf * td + sf * ct * yd,
        -sf * td + cf * ct * yd,
    ];
    let omega_dot = [
        pdd - st * ydd - ct * td * yd,
        cf * tdd + sf * ct * ydd - sf * pd * td + (cf * ct * pd - sf * st * td) * yd,
        -sf * tdd + cf * ct * ydd - cf * pd * td - (sf * ct * pd + cf * st * td) * yd,
    ];
    // The CG's acceleration and velocity: the yaw-plane motion plus the quarter car's heave,
    // rotated into body axes by roll and pitch (the CG's motion relative to the roll axis is
    // neglected).
    let yaw_plane = [s.roll, s.pitch, 0.0];
    let (sp, cp) = s.psi.sin_cos();
    let (h_roll, h_pitch, h_yaw) = (s.roll / 2.0, s.pitch / 2.0, s.psi / 2.0);
    let (sr, cr) = h_roll.sin_cos();
    let (sq, cq) = h_pitch.sin_cos();
    let (sy, cy) = h_yaw.sin_cos();
    Outputs {
        acceleration: to_body(yaw_plane, [k.ax, k.ay, k.heave_acc]),
        angular_velocity: omega,
        angular_acceleration: omega_dot,
        euler_rate: [pd, td, yd],
        velocity_body: to_body(yaw_plane, [s.u, s.v, s.heave_rate]),
        velocity_inertial: [s.u * cp - s.v * sp, s.u * sp + s.v * cp, s.heave_rate],
        attitude: e,
        quaternion: [
            cr * cq * cy + sr * sq * sy,
            sr * cq * cy - cr * sq * sy,
            cr * sq * cy + sr * cq * sy,
            cr * cq * sy - sr * sq * cy,
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(m: Manoeuvre, u0: f64, t_end: f64) -> Vec<(f64, State, Rates)> {
        let h = 1e-3;
        let mut s = State {
            u: u0,
            ..Default::default()
        };
        let mut ax = 0.0;
        let mut out = vec![];
        for k in 0..(t_end / h) as usize {
            let t = k as f64 * h;
            let cmd = driver(m, u0, t, &s);
            let r = rates(&CAR, 1.0, &s, &cmd, ax);
            out.push((t, s, r));
            s = rk4(&CAR, 1.0, &s, &cmd, ax, h);
            ax = r.ax;
        }
        out
    }

    #[test]
    fn steady_cornering_matches_the_linear_single_track_gain() {
        // Steady state of the corner (steer held from 4 s to 12 s):
        // r/δ = u / (L (1 + K u²)), K = m (b C_r − a C_f)/(L² C_f C_r).
        let u0 = 20.0;
        let h = run(Manoeuvre::Corner, u0, 11.0);
        let (_, s, _) = h.last().unwrap();
        let (l, u0) = (CAR.a + CAR.b, s.u);
        let k =
            CAR.m * (CAR.b * CAR.c_rear - CAR.a * CAR.c_front) / (l * l * CAR.c_front * CAR.c_rear);
        let want = u0 / (l * (1.0 + k * u0 * u0)) * steer_for(4.0, 20.0);
        assert!((s.r - want).abs() < 0.03 * want, "{} vs {want}", s.r);
        // Left steer: left yaw, the body rolls to the right (φ > 0).
        assert!(s.r > 0.0 && s.roll > 0.0);
    }

    #[test]
    fn hard_braking_stops_the_car_and_dives_the_nose() {
        let h = run(Manoeuvre::HardBrake, 25.0, 6.0);
        let (_, s, _) = h.last().unwrap();
        assert!(s.u == 0.0);
        let mid = &h[2000];
        assert!((mid.2.ax + 8.0).abs() < 0.3, "{}", mid.2.ax);
        assert!(mid.1.pitch > 0.0);
        // Stopping distance ≈ u²/(2·8) plus the delay.
        assert!((s.x - (25.0 + 25.0 * 25.0 / 16.0)).abs() < 3.0, "{}", s.x);
    }

    fn peak(h: &[(f64, State, Rates)], f: impl Fn(&State, &Rates) -> f64) -> f64 {
        h.iter().map(|(_, s, r)| f(s, r).abs()).fold(0.0, f64::max)
    }

    #[test]
    fn the_steer_scripts_reach_their_lateral_acceleration() {
        // The steady-state gain of steer_for holds on the nonlinear model within 5 %
        // (tyre saturation at 0.4 g); the lane change and the slalom stay below their target.
        let h = run(Manoeuvre::Corner, 20.0, 12.0);
        let ay = h[10_000].2.ay;
        assert!((ay - 4.0).abs() < 0.2, "{ay}");
        let h = run(Manoeuvre::DoubleLaneChange, 80.0 / 3.6, 10.0);
        let first = h.iter().find(|(_, _, r)| r.ay.abs() > 1.0).unwrap();
        assert!(first.2.ay > 0.0, "the lane change starts to the left");
        let p = peak(&h, |_, r| r.ay);
        assert!(p > 2.5 && p < 4.0, "{p}");
    }

    #[test]
    fn the_city_stop_stops_without_a_jerk_and_pulls_away() {
        let h = run(Manoeuvre::CityStop, 13.9, 24.0);
        let standing: Vec<_> = h
            .iter()
            .filter(|(t, _, _)| *t > 10.0 && *t < 13.0)
            .collect();
        assert!(standing.iter().all(|(_, s, r)| s.u == 0.0 && r.ax == 0.0));
        let worst = h
            .iter()
            .filter(|(t, _, _)| *t > 2.6 && *t < 12.0)
            .map(|(_, _, r)| r.ax)
            .fold(0.0, f64::min);
        assert!((worst + 2.5).abs() < 0.1, "{worst}");
        let (_, s, _) = h.last().unwrap();
        // 2 m/s² for 7.5 s (the ramps included) from rest.
        assert!((s.u - 15.0).abs() < 0.5, "{}", s.u);
    }

    #[test]
    fn the_rough_road_heaves_the_body_by_its_class() {
        // Quarter car at 20 m/s: the body's RMS acceleration doubles from class B to class C
        // (the profile's amplitude doubles, the model is linear).
        let h = run(Manoeuvre::RoughRoad, 20.0, 24.0);
        let rms = |t0: f64, t1: f64| {
            let v: Vec<f64> = h
                .iter()
                .filter(|(t, _, _)| *t > t0 && *t < t1)
                .map(|(_, _, r)| r.heave_acc * r.heave_acc)
                .collect();
            (v.iter().sum::<f64>() / v.len() as f64).sqrt()
        };
        let (b, c) = (rms(3.0, 11.0), rms(14.0, 22.0));
        assert!(b > 0.2 && (c / b - 2.0).abs() < 0.5, "{b} {c}");
        assert!(peak(&h[..500], |_, r| r.heave_acc) == 0.0);
        assert!(peak(&h, |_, r| r.ax) < 0.05 && peak(&h, |_, r| r.ay) < 1e-9);
    }

    #[test]
    fn the_road_profile_has_the_iso_8608_variance() {
        // Σ 2 G_d(n) Δn / 2 over the components = the variance of a unit class.
        let want: f64 = (0..282)
            .map(|k| {
                let n = 0.011 + 0.01 * k as f64;
                (0.1 / n) * (0.1 / n) * 0.01
            })
            .sum();
        let n = 50_000;
        let var = (0..n)
            .map(|i| road_profile(8608, i as f64 * 0.37).powi(2))
            .sum::<f64>()
            / n as f64;
        assert!((var / want - 1.0).abs() < 0.1, "{var} vs {want}");
    }

    #[test]
    fn the_quaternion_is_the_rotation_of_the_euler_angles() {
        let s = State {
            roll: 0.2,
            pitch: -0.1,
            psi: 1.3,
            ..Default::default()
        };
        let o = outputs(&s, &Rates::default());
        let [w, x, y, z] = o.quaternion;
        // Rotate body x with q and with R.
        let rx = [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y + w * z),
            2.0 * (x * z - w * y),
        ];
        let (st, ct) = s.pitch.sin_cos();
        let (sp, cp) = s.psi.sin_cos();
        let want = [ct * cp, ct * sp, -st];
        for i in 0..3 {
            assert!((rx[i] - want[i]).abs() < 1e-12);
        }
    }
}
