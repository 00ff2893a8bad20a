"""Generates the flight scenarios (scenarios/flight/*.csv, but not evtol.csv, which is recorded)
from a small aircraft model.

    python scenarios/generate_flight.py [--out DIR] [--readme scenarios/flight/README.md]

Every scenario is the motion of the pilot's head in a light single-engine aeroplane, in
aerospace axes (x forward, y right, z down), as the FMU's inputs with `frame = aerospace` and
`vehicle.accelerationKind = kinematic`: the kinematic acceleration of the head point in body
axes (gravity excluded; the FMU adds it from the attitude), the body angular velocity, and the
body roll and pitch (3-2-1 Euler angles). scenarios/flight/README.md documents the model and
what it leaves out; the equations are repeated at each function below.

The model (SI units, aerospace signs, flat non-rotating Earth, still air but for the gusts):

1. The flight path is prescribed: airspeed V(t), flight-path angle γ(t), bank about the
   velocity μ(t) and sideslip β(t), each a C² blend (smootherstep) between held levels.
2. Point-mass forces normal to the path (wind axes): the side force Y = q̄ S C_Yβ β and the
   lift L that the prescribed path needs,
       m V γ̇       = L cos μ − Y sin μ − m g cos γ,
       m V cos γ χ̇ = L sin μ + Y cos μ,
   so L = (m V γ̇ + m g cos γ + Y sin μ)/cos μ and the heading rate χ̇ follows (β = 0: the
   coordinated turn, χ̇ = g tan μ / V in level flight).
3. Angle of attack from the lift, α = α₀(flaps) + L/(q̄ S C_Lα), q̄ = ½ ρ V²; on the ground
   (weight on wheels) γ = μ = β = 0 and α is the prescribed ground attitude (level, then the
   rotation to lift-off; after touchdown the de-rotation), with a C² blend at lift-off and
   touchdown.
4. Attitude: body axes = wind axes C_Iw = R_z(χ) R_y(γ) R_x(μ) turned by α and β (the
   velocity in body axes is V (cos α cos β, sin β, sin α cos β)); roll and pitch are its 3-2-1
   Euler angles, the body rates ω from [ω×] = C_Ibᵀ Ċ_Ib.
5. Turbulence (the `turbulence` scenario): Dryden gust velocities v_g, w_g of MIL-F-8785C
   (the form of MIL-HDBK-1797), low-altitude scales and intensities, fixed seed. The aeroplane
   plunges and side-slips with the air, attitude held: its velocity w_p relative to the mean
   path obeys m ẇ_p = −q̄ S C_Lα (w_p − w_g)/V (the lift of the gust's angle of attack;
   laterally C_Yβ), and ẇ_p adds to the acceleration. Left out: the longitudinal gust u_g and
   the rotary gusts, the attitude response (short period, Dutch roll) and the lift lag.
6. At the head: the c.g. acceleration in body axes a_B = C_Ibᵀ v̇_I (plus the gust
   responses), and the head at r_h from the c.g.: a_head = a_B + ω̇ × r_h + ω × (ω × r_h).

Computed on a 1 ms grid (derivatives by central differences, the heading by the trapezoidal
rule); the CSV files keep every 10th sample (100 Hz), as the car library.
"""

import argparse
import math
import pathlib
import sys

import numpy as np
from scipy import signal

from generate import COLUMNS, DECIMATE, DT, read_csv, refresh_readme, write_csv  # noqa: F401 (the table's format is the car library's)

HERE = pathlib.Path(__file__).resolve().parent / "flight"

G = 9.81

# ---- the aeroplane (a four-seat single-engine aeroplane of the Cessna 172 class; the order
# of magnitude of Roskam, "Airplane Flight Dynamics", Part I, Appendix B; our choice, not
# a measured aeroplane) -----------------------------------------------------------------------
MASS = 1000.0  # kg
WING_AREA = 16.2  # m²
RHO = 1.225  # kg/m³, sea level standard atmosphere
CL_ALPHA = 4.6  # 1/rad, lift-curve slope of the aeroplane
CY_BETA = -0.31  # 1/rad, side-force derivative
ALPHA0_CLEAN = math.radians(-3.0)  # zero-lift angle of the body x axis, flaps up
ALPHA0_FLAPS = math.radians(-7.0)  # flaps at landing setting
HEAD = np.array([0.8, -0.3, -0.6])  # m, the pilot's head from the c.g. (left seat, above)

#: Dryden, MIL-F-8785C §3.7 low altitude (h < 1000 ft): the altitude of the turbulence
#: scenario and the wind at 20 ft (light turbulence: 15 kt).
TURB_ALTITUDE = 300.0  # m
TURB_W20 = 15 * 0.514444  # m/s
TURB_SEED = 23


def smootherstep(x):
    """0 for x ≤ 0, 1 for x ≥ 1, the C² polynomial 6x⁵ − 15x⁴ + 10x³ between."""
    x = np.clip(x, 0.0, 1.0)
    return x * x * x * (x * (6.0 * x - 15.0) + 10.0)


def rot_x(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, -s], -1), np.stack([z, s, c], -1)], -2)


def rot_y(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, z, s], -1), np.stack([z, o, z], -1), np.stack([-s, z, c], -1)], -2)


def rot_z(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2)


def dryden(t, speed, altitude, w20, seed):
    """Lateral and vertical gust velocities (v_g, w_g) (m/s, body y and z) on the grid t at
    airspeed `speed`: white noise through the Dryden forming filters of MIL-F-8785C,

        H_v(s) = σ_v √(L_v/(π V)) (1 + √3 (L_v/V) s) / (1 + (L_v/V) s)²,   H_w alike,

    driven by unit-PSD white noise (variance π/dt on the grid, held over each step, so that
    each output's variance is σ²), with the low-altitude scales and intensities (h in ft):
    L_w = h, L_v = h / (0.177 + 0.000823 h)^1.2, σ_w = 0.1 W₂₀,
    σ_v = σ_w / (0.177 + 0.000823 h)^0.4."""
    h = altitude / 0.3048
    scales = (h / (0.177 + 0.000823 * h) ** 1.2 * 0.3048, altitude)
    sw = 0.1 * w20
    sigmas = (sw / (0.177 + 0.000823 * h) ** 0.4, sw)
    noise = np.random.default_rng(seed).standard_normal((2, t.size)) * math.sqrt(math.pi / DT)
    out = []
    for sigma, scale, n in zip(sigmas, scales, noise):
        tau = scale / speed
        k = sigma * math.sqrt(scale / (math.pi * speed))
        _, y, _ = signal.lsim(signal.lti([k * math.sqrt(3) * tau, k], [tau * tau, 2 * tau, 1.0]), n, t, interp=False)
        out.append(np.asarray(y))
    return np.stack(out), {"sigma": sigmas, "scale": scales}


class Flight:
    """A scenario under construction on the 1 ms grid: levels of V̇, γ, μ, β, flaps, and the
    weight on wheels, each changed by C² blends."""

    def __init__(self, duration, speed0, on_ground=False):
        self.n = int(round(duration / DT)) + 1
        self.t = np.arange(self.n) * DT
        self.speed0 = float(speed0)
        self.vdot = np.zeros(self.n)
        self.gamma = np.zeros(self.n)
        self.bank = np.zeros(self.n)
        self.sideslip = np.zeros(self.n)
        self.flaps = np.zeros(self.n)  # 0 up, 1 landing setting
        self.ground = np.full(self.n, 1.0 if on_ground else 0.0)  # 1: weight on wheels
        self.ground_pitch = np.zeros(self.n)
        self.gusts = None

    def change(self, name, t0, duration, delta):
        """Adds `delta` to the level `name` from t0, blended over `duration` s."""
        getattr(self, name)[:] += delta * smootherstep((self.t - t0) / duration)

    def pulse(self, name, t0, t1, value, ramp):
        """`value` from t0 to t1, reached and left by blends of `ramp` s inside [t0, t1]."""
        self.change(name, t0, ramp, value)
        self.change(name, t1 - ramp, ramp, -value)

    def gust_response(self, gust, tau):
        """The acceleration (m/s²) a gust velocity gives the aeroplane along its axis, attitude
        held: the velocity w_p relative to the mean path follows the air with the aerodynamic
        damping of the axis, ẇ_p = (w_g − w_p)/τ, τ = m V/(q̄ S C_Lα) (vertical; C_Yβ
        laterally); returns ẇ_p."""
        tau = float(np.mean(tau))
        _, w, _ = signal.lsim(signal.lti([1.0], [tau, 1.0]), gust, self.t, interp=True)
        return (gust - np.asarray(w)) / tau

    def turbulence(self, speed):
        self.gusts, self.turb = dryden(self.t, speed, TURB_ALTITUDE, TURB_W20, TURB_SEED)

    def build(self):
        """The FMU input table (COLUMNS) at the CSV sample rate."""
        t = self.t
        v = self.speed0 + np.concatenate([[0.0], np.cumsum(0.5 * (self.vdot[1:] + self.vdot[:-1])) * DT])
        air = 1.0 - self.ground
        gamma, mu, beta = self.gamma * air, self.bank * air, self.sideslip * air
        # the lift of the flight path's own γ, μ, β: on the ground the wheels carry the rest
        qbar = 0.5 * RHO * v * v
        side = qbar * WING_AREA * CY_BETA * self.sideslip
        lift = (MASS * v * np.gradient(self.gamma, DT) + MASS * G * np.cos(self.gamma)
                + side * np.sin(self.bank)) / np.cos(self.bank)
        vmin = np.maximum(v, 1.0)
        chi_dot = (lift * np.sin(mu) + side * air * np.cos(mu)) / (MASS * vmin * np.cos(gamma)) * air
        chi = np.concatenate([[0.0], np.cumsum(0.5 * (chi_dot[1:] + chi_dot[:-1])) * DT])
        alpha0 = ALPHA0_CLEAN + (ALPHA0_FLAPS - ALPHA0_CLEAN) * self.flaps
        alpha_air = alpha0 + lift / (np.maximum(qbar, 1.0) * WING_AREA * CL_ALPHA)
        alpha = air * alpha_air + self.ground * self.ground_pitch
        c_iw = rot_z(chi) @ rot_y(gamma) @ rot_x(mu)
        ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
        # wind → body (velocity in body axes V (cα cβ, sβ, sα cβ)); its transpose turns body to wind
        c_bw = np.stack([np.stack([ca * cb, -ca * sb, -sa], -1),
                         np.stack([sb, cb, np.zeros_like(sb)], -1),
                         np.stack([sa * cb, -sa * sb, ca], -1)], -2)
        c_ib = c_iw @ np.swapaxes(c_bw, -1, -2)
        vel = v[:, None] * c_iw[:, :, 0]
        acc = np.gradient(vel, DT, axis=0)
        a_b = np.einsum("nji,nj->ni", c_ib, acc)
        if self.gusts is not None:
            a_b[:, 1] += self.gust_response(self.gusts[0], MASS * v / (qbar * WING_AREA * -CY_BETA))
            a_b[:, 2] += self.gust_response(self.gusts[1], MASS * v / (qbar * WING_AREA * CL_ALPHA))
        c_dot = np.gradient(c_ib, DT, axis=0)
        skew = np.swapaxes(c_ib, -1, -2) @ c_dot
        w = np.stack([0.5 * (skew[:, 2, 1] - skew[:, 1, 2]), 0.5 * (skew[:, 0, 2] - skew[:, 2, 0]),
                      0.5 * (skew[:, 1, 0] - skew[:, 0, 1])], axis=1)
        w_dot = np.gradient(w, DT, axis=0)
        a_head = a_b + np.cross(w_dot, HEAD) + np.cross(w, np.cross(w, HEAD))
        roll = np.arctan2(c_ib[:, 2, 1], c_ib[:, 2, 2])
        pitch = -np.arcsin(np.clip(c_ib[:, 2, 0], -1.0, 1.0))
        table = np.column_stack([t, a_head, w, roll, pitch])[::DECIMATE]
        self.summary = {
            "duration": t[-1],
            "speed": (v.min(), v.max()),
            "a": [(a_head[:, i].min(), a_head[:, i].max()) for i in range(3)],
            "load": (lift / (MASS * G) * air).max(),
            "bank": np.degrees(np.abs(roll).max()),
            "pitch": (np.degrees(pitch.min()), np.degrees(pitch.max())),
            "rate": np.degrees(np.abs(w).max(axis=0)),
            "heading": np.degrees(chi[-1]),
        }
        return table


# ---- the scenarios ----------------------------------------------------------------------------

D = math.radians


def takeoff():
    """Takeoff roll from standstill with takeoff flaps (2.6 m/s² falling to 1.4 m/s² with
    speed), rotation at 28 m/s to 7° in 2 s, lift-off, climb out at 5° flight path, level off,
    flaps up."""
    f = Flight(45.0, 0.0, on_ground=True)
    f.flaps[:] = 0.5
    f.change("vdot", 1.0, 1.5, 2.6)
    f.change("vdot", 6.0, 6.0, -1.2)  # thrust minus drag falls with speed
    f.change("ground_pitch", 13.0, 2.0, D(7.0))
    f.change("ground", 14.5, 1.5, -1.0)  # lift-off
    f.change("gamma", 14.5, 4.0, D(5.0))
    f.change("vdot", 15.0, 3.0, -1.4)  # climb at about 34 m/s
    f.change("flaps", 33.0, 8.0, -0.5)
    f.change("vdot", 30.0, 3.0, 0.8)
    f.change("gamma", 32.0, 5.0, D(-5.0))  # level off, accelerate
    f.change("vdot", 40.0, 4.0, -0.8)
    return f


def climb():
    """Cruise at 55 m/s, pull up into a 6° climb at constant airspeed, climb 20 s, push over (5 s each)."""
    f = Flight(35.0, 55.0)
    f.change("gamma", 3.0, 5.0, D(6.0))
    f.change("gamma", 25.0, 5.0, D(-6.0))
    return f


def coordinated_turn():
    """Level coordinated turn at 55 m/s: roll in to 30° bank in 3 s (load factor 1.15, turn
    rate 5.9 °/s), 20 s in the turn, roll out; then a 45° bank turn the other way."""
    f = Flight(60.0, 55.0)
    f.pulse("bank", 3.0, 29.0, D(30.0), 3.0)
    f.pulse("bank", 35.0, 55.0, D(-45.0), 4.0)
    return f


def uncoordinated_turn():
    """Uncoordinated turns at 50 m/s: a skid (15° bank with 8° of sideslip, too much rudder),
    level flight, then a slip (20° bank, −8° sideslip, crossed controls)."""
    f = Flight(45.0, 50.0)
    f.pulse("bank", 3.0, 18.0, D(15.0), 3.0)
    f.pulse("sideslip", 3.0, 18.0, D(8.0), 3.0)
    f.pulse("bank", 24.0, 40.0, D(20.0), 3.0)
    f.pulse("sideslip", 24.0, 40.0, D(-8.0), 3.0)
    return f


def turbulence():
    """Level flight at 55 m/s, 300 m above ground, in light Dryden turbulence (MIL-F-8785C,
    W₂₀ = 15 kt), 60 s."""
    f = Flight(60.0, 55.0)
    f.turbulence(55.0)
    return f


def landing():
    """Final approach at 35 m/s on a 3° glide path with landing flaps (extended in the first
    5 s), flare from 3° to 0.5° descent over 4 s, touchdown at about 0.3 m/s sink, de-rotation
    to the nose wheel in 2 s, braking at 2 m/s² to 8 m/s."""
    f = Flight(50.0, 38.0)
    f.change("flaps", 1.0, 5.0, 1.0)
    f.change("vdot", 1.0, 3.0, -0.6)
    f.change("vdot", 6.0, 3.0, 0.6)  # 35 m/s on the glide path
    f.change("gamma", 2.0, 4.0, D(-3.0))
    f.change("vdot", 26.0, 2.0, -0.8)  # power to idle in the flare
    f.change("gamma", 26.0, 4.0, D(2.5))
    f.ground_pitch[:] = D(4.7)  # the attitude at the end of the flare: main wheels first
    f.change("ground", 31.0, 0.4, 1.0)  # touchdown: the 0.3 m/s sink stopped in 0.4 s
    f.change("ground_pitch", 32.0, 2.0, D(-4.7))  # de-rotation
    f.change("vdot", 33.0, 1.0, -1.2)  # brakes: -2 m/s² in all
    f.change("vdot", 44.5, 1.0, 2.0)  # release at about 8 m/s
    return f


def go_around():
    """Approach at 35 m/s on 3° with landing flaps; at 50 ft go-around: full power (+1.5 m/s²),
    pitch up to a 6° climb, flaps retracted over 10 s, accelerate to 40 m/s, level off."""
    f = Flight(45.0, 35.0)
    f.flaps[:] = 1.0
    f.gamma[:] = D(-3.0)
    f.change("vdot", 10.0, 1.5, 1.5)
    f.change("gamma", 10.5, 3.5, D(9.0))
    f.change("vdot", 12.0, 3.0, -1.3)
    f.change("flaps", 15.0, 10.0, -1.0)
    f.change("vdot", 25.0, 3.0, -0.2)
    f.change("gamma", 36.0, 5.0, D(-6.0))
    return f


SCENARIOS = {
    "takeoff": (takeoff, "Takeoff roll from standstill, rotation at 28 m/s, lift-off, climb-out at 5°, level-off."),
    "climb": (climb, "Pull-up from cruise (55 m/s) into a 6° climb, 20 s, push-over."),
    "coordinatedTurn": (coordinated_turn, "Coordinated level turns at 55 m/s: 30° bank for 20 s, then 45° the other way for 12 s."),
    "uncoordinatedTurn": (uncoordinated_turn, "At 50 m/s a skid (15° bank, 8° sideslip) and a slip (20° bank, −8° sideslip)."),
    "turbulence": (turbulence, "Level flight at 55 m/s in light Dryden turbulence (MIL-F-8785C, 300 m, W₂₀ = 15 kt, seed 23)."),
    "landing": (landing, "3° approach at 35 m/s with flaps, flare, touchdown, de-rotation, braking at 2 m/s²."),
    "goAround": (go_around, "3° approach at 35 m/s, go-around: full power, 6° climb, flaps up, level-off."),
}


SUMMARY_HEAD = (
    "| scenario | s | airspeed (m/s) | a_x min / max (m/s²) | a_y min / max (m/s²) | a_z min / max (m/s²) "
    "| peak load factor | peak \\|roll\\| (°) | pitch min / max (°) | peak \\|p\\|, \\|q\\|, \\|r\\| (°/s) | heading change (°) | what |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|"
)


def generate(out_dir):
    """Writes every scenario's CSV into out_dir; the summary rows."""
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = []
    for name, (factory, text) in SCENARIOS.items():
        f = factory()
        write_csv(out_dir / f"{name}.csv", f.build())
        s = f.summary
        a = " | ".join(f"{lo:+.2f} / {hi:+.2f}" for lo, hi in s["a"])
        rows.append(
            f"| `{name}` | {s['duration']:.0f} | {s['speed'][0]:.1f}–{s['speed'][1]:.1f} | {a} | {s['load']:.2f} | "
            f"{s['bank']:.1f} | {s['pitch'][0]:+.1f} / {s['pitch'][1]:+.1f} | "
            + ", ".join(f"{x:.1f}" for x in s["rate"]) + f" | {s['heading']:+.0f} | {text} |"
        )
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(HERE))
    ap.add_argument("--readme", help="refresh the summary table between the generate:summary markers")
    args = ap.parse_args()
    rows = generate(args.out)
    table = SUMMARY_HEAD + "\n" + "\n".join(rows)
    print(table)
    if args.readme:
        refresh_readme(args.readme, table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
