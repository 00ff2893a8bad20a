"""The peer of `cargo xtask bench`: the classical washout written the way existing open-source
motion-cueing code is written — a Python object updated once per sample, plain Python floats,
the math module, explicit (semi-implicit Euler) filter updates per sample.

It computes what MotionCueing's classical algorithm computes with its default parameters
([P] Table 3): the vehicle's specific force (gravity added from the vehicle attitude), the
Reid–Nahon feedback a_I = L_IS(β) f + g, the translational high-pass HP_TR = s²/(s² + 2ζωs + ω²)
(ζ 0.75, ω 1 rad/s) integrated twice to position, tilt coordination through the low-pass
LP = ω²/(s² + 2ζωs + ω²) (ζ 0.75, ω 1 rad/s) with the small-angle tilt law and the 3 °/s tilt-rate
limit, the Euler rates T_S(β)·ω and the rotational high-pass HP_RO = s/(s + ω) (ω 1 rad/s)
integrated to attitude. Inputs and outputs are in ISO 8855 axes like the FMU's defaults. It has
no FMI layer and no output stage, so the comparison favours the peer.

    python3 classical_peer.py --input FILE --steps N [--chunk 10000] [--cpu C]

FILE holds float64 rows of the 8 inputs (written by `host mode=input`, cycled); prints one JSON
object: ns per step (median, p10, p90 over chunks; every chunk) and the 12 platform outputs
after N steps.
"""

import argparse
import array
import json
import math
import os
import time

G = 9.81  # frames::GRAVITY
DT = 1e-3


class ClassicalWashout:
    def __init__(self, dt=DT, tr_zeta=0.75, tr_omega=1.0, lp_zeta=0.75, lp_omega=1.0, ro_omega=1.0,
                 tilt_rate_limit=math.radians(3.0), gain=1.0, limit=1000.0):
        self.dt = dt
        self.tr_zeta, self.tr_omega = tr_zeta, tr_omega
        self.lp_zeta, self.lp_omega = lp_zeta, lp_omega
        self.ro_omega = ro_omega
        self.tilt_rate_limit = tilt_rate_limit
        self.gain, self.limit = gain, limit
        # HP_TR states per inertial axis: position and velocity
        self.px = self.py = self.pz = 0.0
        self.vx = self.vy = self.vz = 0.0
        # LP states for f_x and f_y: value and rate
        self.lx = self.ly = 0.0
        self.ldx = self.ldy = 0.0
        # HP_RO states: the high-passed Euler angles
        self.hr = self.hp = self.hy = 0.0
        # rate-limited tilt, and the attitude fed back
        self.tilt_roll = self.tilt_pitch = 0.0
        self.roll = self.pitch = self.yaw = 0.0

    def scale(self, u):
        return max(-self.limit, min(self.limit, self.gain * u))

    def step(self, ax, ay, az, wx, wy, wz, roll_v, pitch_v):
        dt = self.dt
        # ISO 8855 -> aerospace axes (y, z flip); Euler roll keeps, pitch flips
        ay, az, wy, wz, pitch_v = -ay, -az, -wy, -wz, -pitch_v
        # specific force of the vehicle: kinematic acceleration plus gravity from its attitude
        sr, cr = math.sin(roll_v), math.cos(roll_v)
        sp, cp = math.sin(pitch_v), math.cos(pitch_v)
        fx = ax + G * sp
        fy = ay - G * sr * cp
        fz = az - G * cr * cp
        # scaling of the motion part (about the level-at-rest trim [0, 0, -g])
        fx = self.scale(fx)
        fy = self.scale(fy)
        fz = -G + self.scale(fz + G)
        wx, wy, wz = self.scale(wx), self.scale(wy), self.scale(wz)

        # translational channel: a_I = L_IS(beta) f + g_I, HP_TR, integrated to position
        phi, theta, psi = self.roll, self.pitch, self.yaw
        sf, cf = math.sin(phi), math.cos(phi)
        st, ct = math.sin(theta), math.cos(theta)
        ss, cs = math.sin(psi), math.cos(psi)
        aix = ct * cs * fx + (sf * st * cs - cf * ss) * fy + (cf * st * cs + sf * ss) * fz
        aiy = ct * ss * fx + (sf * st * ss + cf * cs) * fy + (cf * st * ss - sf * cs) * fz
        aiz = -st * fx + sf * ct * fy + cf * ct * fz + G
        z2, w2 = 2.0 * self.tr_zeta * self.tr_omega, self.tr_omega * self.tr_omega
        self.vx += dt * (aix - z2 * self.vx - w2 * self.px)
        self.vy += dt * (aiy - z2 * self.vy - w2 * self.py)
        self.vz += dt * (aiz - z2 * self.vz - w2 * self.pz)
        self.px += dt * self.vx
        self.py += dt * self.vy
        self.pz += dt * self.vz

        # tilt coordination: LP on f_x, f_y, small-angle tilt, rate limit
        z2, w2 = 2.0 * self.lp_zeta * self.lp_omega, self.lp_omega * self.lp_omega
        self.ldx += dt * (w2 * (fx - self.lx) - z2 * self.ldx)
        self.ldy += dt * (w2 * (fy - self.ly) - z2 * self.ldy)
        self.lx += dt * self.ldx
        self.ly += dt * self.ldy
        roll_c = max(-math.pi / 2, min(math.pi / 2, -self.ly / G))
        pitch_c = max(-math.pi / 2, min(math.pi / 2, self.lx / G))
        m = self.tilt_rate_limit * dt
        d_roll = max(-m, min(m, roll_c - self.tilt_roll))
        d_pitch = max(-m, min(m, pitch_c - self.tilt_pitch))
        self.tilt_roll += d_roll
        self.tilt_pitch += d_pitch

        # rotational channel: Euler rates T_S(beta) w, HP_RO, integrated to attitude
        tt = st / ct
        er = wx + sf * tt * wy + cf * tt * wz
        ep = cf * wy - sf * wz
        ey = (sf * wy + cf * wz) / ct
        w = self.ro_omega
        rr, rp, ry = er - w * self.hr, ep - w * self.hp, ey - w * self.hy
        self.hr += dt * rr
        self.hp += dt * rp
        self.hy += dt * ry

        self.roll = self.hr + self.tilt_roll
        self.pitch = self.hp + self.tilt_pitch
        self.yaw = self.hy
        # outputs in ISO 8855: surge, sway, heave, roll, pitch, yaw and their rates
        return (self.px, -self.py, -self.pz, self.roll, -self.pitch, -self.yaw,
                self.vx, -self.vy, -self.vz, rr + d_roll / dt, -(rp + d_pitch / dt), -ry)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--input", required=True)
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--chunk", type=int, default=10000)
    ap.add_argument("--cpu", type=int, default=-1)
    a = ap.parse_args()
    if a.cpu >= 0:
        os.sched_setaffinity(0, {a.cpu})
    raw = array.array("d")
    with open(a.input, "rb") as f:
        raw.frombytes(f.read())
    rows = [tuple(raw[i:i + 8]) for i in range(0, len(raw), 8)]
    period = len(rows)
    washout = ClassicalWashout()
    y = None
    chunks = []
    k = 0
    while k < a.steps:
        n = min(a.chunk, a.steps - k)
        t0 = time.perf_counter_ns()
        for i in range(k, k + n):
            y = washout.step(*rows[i % period])
        chunks.append((time.perf_counter_ns() - t0) / n)
        k += n
    chunks.sort()
    q = lambda p: chunks[min(len(chunks) - 1, round(p * (len(chunks) - 1)))]  # noqa: E731
    print(json.dumps({
        "steps": a.steps, "chunk": a.chunk, "cpu": sorted(os.sched_getaffinity(0)),
        "median_ns": q(0.5), "p10_ns": q(0.1), "p90_ns": q(0.9), "final": list(y), "chunks_ns": chunks,
    }))


if __name__ == "__main__":
    main()
