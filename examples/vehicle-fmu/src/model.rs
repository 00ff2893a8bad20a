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
};

/// The manoeuvres of the scripted driver (parameter `manoeuvre`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Manoeuvre {
    HardBrake = 1,
    Launch = 2,
    DoubleLaneChange = 3,
    Slalom = 4,
    StepSteer = 5,
}

impl Manoeuvre {
    pub fn from_int(v: i32) -> Option<Self> {
        Some(match v {
            1 => Manoeuvre::HardBrake,
            2 => Manoeuvre::Launch,
            3 => Manoeuvre::DoubleLaneChange,
            4 => Manoeuvre::Slalom,
            5 => Manoeuvre::StepSteer,
            _ => return None,
        })
    }
}

/// State: speeds u, v (m/s, yaw-plane axes), yaw rate r (rad/s), heading ψ, position X, Y,
/// roll φ and its rate, pitch θ and its rate.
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
}

const N: usize = 10;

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
        }
    }
}

/// The driver's commands: road-wheel steering angle δ (rad, > 0 left) and the demanded
/// longitudinal acceleration (m/s², drive > 0, brake < 0).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    pub steer: f64,
    pub accel: f64,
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

/// Lateral offset of the ISO 3888-1 double-lane-change path at distance x, m: 15 m entry,
/// 30 m transition, 25 m in the 3.5 m offset lane, 25 m transition back, then straight.
pub fn lane_change_path(x: f64) -> f64 {
    let up = |x: f64, x0: f64, len: f64| ramp(x, x0, len);
    3.5 * (up(x, 15.0, 30.0) - up(x, 70.0, 25.0))
}

/// The driver's preview time in the double lane change, s.
pub const PREVIEW: f64 = 0.5;

/// The scripted driver: manoeuvre, initial speed u0, time t, state s.
pub fn driver(m: Manoeuvre, u0: f64, t: f64, s: &State) -> Command {
    let hold_speed = 0.5 * (u0 - s.u);
    match m {
        // Speed held, then full braking from t = 1 s (−8 m/s² reached in 0.2 s) to standstill.
        Manoeuvre::HardBrake => {
            let brake = ramp(t, 1.0, 0.2);
            Command {
                steer: 0.0,
                accel: (1.0 - brake) * hold_speed - 8.0 * brake,
            }
        }
        // Launch at t = 1 s: 4 m/s² for 5 s, released over 0.5 s.
        Manoeuvre::Launch => Command {
            steer: 0.0,
            accel: 4.0 * (ramp(t, 1.0, 0.3) - ramp(t, 6.0, 0.5)),
        },
        // Path following (pure pursuit of the point PREVIEW seconds ahead), speed held.
        Manoeuvre::DoubleLaneChange => {
            let preview = PREVIEW * s.u.max(1.0);
            let ahead = s.x + preview * s.psi.cos();
            let y_ahead = s.y + preview * s.psi.sin();
            let err = lane_change_path(ahead) - y_ahead;
            Command {
                steer: (2.0 * (CAR.a + CAR.b) * err / (preview * preview)).clamp(-0.5, 0.5),
                accel: hold_speed,
            }
        }
        // Sinusoidal steering, 0.5 Hz, 2° at the road wheels, from t = 1 s.
        Manoeuvre::Slalom => Command {
            steer: 2.0_f64.to_radians() * ramp(t, 1.0, 1.0) * (2.0 * PI * 0.5 * (t - 1.0)).sin(),
            accel: hold_speed,
        },
        // Step steer (ISO 7401 style): 2° at the road wheels in 0.15 s at t = 1 s.
        Manoeuvre::StepSteer => Command {
            steer: 2.0_f64.to_radians() * ramp(t, 1.0, 0.15),
            accel: hold_speed,
        },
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
    Rates {
        du,
        dv,
        dr,
        roll_acc,
        pitch_acc,
        ax,
        ay,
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
    // The CG's acceleration and velocity lie in the yaw plane; in body axes they are rotated
    // by roll and pitch (the CG's motion relative to the roll axis is neglected).
    let yaw_plane = [s.roll, s.pitch, 0.0];
    let (sp, cp) = s.psi.sin_cos();
    let (h_roll, h_pitch, h_yaw) = (s.roll / 2.0, s.pitch / 2.0, s.psi / 2.0);
    let (sr, cr) = h_roll.sin_cos();
    let (sq, cq) = h_pitch.sin_cos();
    let (sy, cy) = h_yaw.sin_cos();
    Outputs {
        acceleration: to_body(yaw_plane, [k.ax, k.ay, 0.0]),
        angular_velocity: omega,
        angular_acceleration: omega_dot,
        euler_rate: [pd, td, yd],
        velocity_body: to_body(yaw_plane, [s.u, s.v, 0.0]),
        velocity_inertial: [s.u * cp - s.v * sp, s.u * sp + s.v * cp, 0.0],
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
        // Small steer, steady state: r/δ = u / (L (1 + K u²)), K = m (b C_r − a C_f)/(L² C_f C_r).
        let u0 = 20.0;
        let h = run(Manoeuvre::StepSteer, u0, 8.0);
        let (_, s, _) = h.last().unwrap();
        let (l, u0) = (CAR.a + CAR.b, s.u);
        let k =
            CAR.m * (CAR.b * CAR.c_rear - CAR.a * CAR.c_front) / (l * l * CAR.c_front * CAR.c_rear);
        let want = u0 / (l * (1.0 + k * u0 * u0)) * 2.0_f64.to_radians();
        assert!((s.r - want).abs() < 0.02 * want, "{} vs {want}", s.r);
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

    #[test]
    fn the_double_lane_change_follows_the_path() {
        let h = run(Manoeuvre::DoubleLaneChange, 20.0, 10.0);
        let worst = h
            .iter()
            .map(|(_, s, _)| (s.y - lane_change_path(s.x)).abs())
            .fold(0.0, f64::max);
        assert!(worst < 0.6, "{worst}");
        let peak = h.iter().map(|(_, s, _)| s.y).fold(0.0, f64::max);
        assert!((peak - 3.5).abs() < 0.6, "{peak}");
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
