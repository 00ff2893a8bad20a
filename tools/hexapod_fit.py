"""The two hexapod presets: the geometry fit of the mid-size linear hexapod and the generator of
presets/hexapod-midsize.ssv and presets/hexapodRotary-hobby.ssv (docs/kinematics.md).

    python tools/hexapod_fit.py fit              # re-run the fit, print MIDSIZE (about 1 min)
    python tools/hexapod_fit.py presets [--check] # write both presets (--check: compare only)

The mid-size fit. The target is the published single-axis excursions of a commercial mid-size
electric hexapod: ±0.259 m surge and sway, ±0.178 m heave, ±21° roll, ±22° pitch and yaw, each
the largest |pose| on that axis alone that keeps every actuator inside its stroke (the smaller
of the two signs, tools/hexapod.py `excursions`). The geometry: three pairs of base joints on
one circle (z = 0) and three pairs of platform joints on another, in the platform's reference
plane (the reference point is the centre of the upper joint circle), mirror symmetric about the
x–z plane: base pairs centred at 0° and ±θ_b, platform pairs at 180° and ±θ_p, each joint
±γ from its pair's centre, leg i joining base joint i to platform joint i of the neighbouring
pairs. Free: the radii r_b, r_p, the half-angles γ_b, γ_p, the pair angles θ_b, θ_p, the
neutral height h and the stroke [minLength, maxLength].

Why θ_b, θ_p are free: with pairs 120° apart (θ_b = 120°, θ_p = 60°, three-fold symmetry) the
six targets cannot be met. To first order an excursion is s/max_i |J_ik| (s the stroke margin
at neutral, J the leg Jacobian); three-fold symmetry makes every leg's unit vector u and moment
m = b × u the same up to rotation, so max|J_surge| = ρ·cos δ, max|J_heave| = u_z,
max|J_roll| ≥ |m_h|·cos δ_m, |J_yaw| = |m_z| ≤ ρ·|m_h|/u_z, with ρ = |u_h| and δ, δ_m ≤ 30°
(the angle to the nearest leg direction; the bound on |m_z| holds wherever the reference
point is). That bounds e_yaw/e_roll ≥ (e_surge/e_heave)·cos δ·cos δ_m, and equal surge and sway
need δ = 15°: ≥ 1.455 · cos 15° · cos 30° = 1.22, where the published 22°/21° is 1.05.
`fit --three-fold` (the linear stage with θ_b, θ_p held at 120°, 60°) stops at 8 % residuals. Breaking the three-fold
symmetry (keeping the mirror) removes the bound.

The fit, in two stages from FIT_STARTS seeded random starts: (1) least squares of the linearised
excursions s/max_i|J_ik| at neutral (fast, smooth enough), (2) least squares of the exact
excursions (scan and bisection) from that solution, minLength = L0 − s and maxLength = L0 + s to
start. Of the converged geometries (residual < 1e-6 of each target) with a plausible build —
any two joints of the base or of the platform at least MIN_SPACING apart, a retracted actuator at least MIN_DEAD longer than
its stroke (housing and bearings) — it keeps the one with the largest sampled reachable
fraction of the box of the published excursions: the most box-like workspace.

Actuator speed and acceleration: at neutral an actuator moves at J·q̇, so the single-axis rate
v_k of axis k needs max_i |J_ik|·v_k; `maxVelocity` is the largest of these over the published
rates (0.5 m/s surge and sway, 0.3 m/s heave, 30 °/s roll and pitch, 40 °/s yaw: our per-axis
reading of the published "30–40 °/s"), `maxAcceleration` likewise over 0.6 g in surge, sway and
heave (from rest the quadratic term vanishes, so J·q̈ is exact). The published figures give no
rotational acceleration; we take for each rotation the largest one those actuators allow at
neutral, maxAcceleration / max_i|J_ik|, floored to whole °/s².
"""

import argparse
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import hexapod as hx  # noqa: E402
import ssp  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
MIDSIZE_PATH = ROOT / "presets" / "hexapod-midsize.ssv"
ROTARY_PATH = ROOT / "presets" / "hexapodRotary-hobby.ssv"

G = 9.80665
DEG = math.pi / 180.0

#: The published single-axis excursions (AXES order; m, rad).
PUBLISHED_EXCURSION = np.array([0.259, 0.259, 0.178, 21 * DEG, 22 * DEG, 22 * DEG])
#: The published rates (m/s, rad/s) and translational accelerations (m/s2).
PUBLISHED_VELOCITY = np.array([0.5, 0.5, 0.3, 30 * DEG, 30 * DEG, 40 * DEG])
PUBLISHED_ACCELERATION = 0.6 * G

FIT_STARTS = 150
FIT_SEED = 1
MIN_SPACING = 0.2  # m, between any two joints of the base or of the platform
MIN_DEAD = 0.3  # m, retracted length minus stroke
FRACTION_SAMPLES = 20_000


def midsize_geometry(rb, rp, gb, gp, h, lmin, lmax, tb, tp):
    """The mirror-symmetric three-pair geometry of the module docstring (angles in rad)."""

    def at(r, a):
        return [r * math.cos(a), r * math.sin(a), 0.0]

    base = [at(rb, -gb), at(rb, gb), at(rb, tb - gb), at(rb, tb + gb), at(rb, -tb - gb), at(rb, -tb + gb)]
    plat = [at(rp, -tp + gp), at(rp, tp - gp), at(rp, tp + gp), at(rp, math.pi - gp), at(rp, -math.pi + gp), at(rp, -tp - gp)]
    return hx.Geometry("hexapod", np.array(base), np.array(plat), h, min_length=lmin, max_length=lmax,
                       max_velocity=1.0, max_acceleration=1.0)


#: The fit's result (`python tools/hexapod_fit.py fit` prints it): r_b, r_p (m), γ_b, γ_p (rad),
#: h, minLength, maxLength (m), θ_b, θ_p (rad).
MIDSIZE = (1.4369948944304654, 0.6926844377774553, 0.0869162040031128, 0.7109539262286334, 0.9981233059981899,
           1.121653972599789, 1.5458276801905035, 1.9876653118278362, 1.3679448472180544)


def spacing(g):
    """The smallest distance between two joints of the base or of the platform."""
    return min(
        float(np.min(np.linalg.norm(pts[:, None] - pts[None, :], axis=2)[np.triu_indices(6, 1)]))
        for pts in (g.base, g.platform)
    )


def linear_excursions(x):
    rb, rp, gb, gp, h, s, tb, tp = x
    jac = hx.leg_jacobian(midsize_geometry(rb, rp, gb, gp, h, 0.0, 10.0, tb, tp), np.zeros(6))
    return s / np.abs(jac).max(axis=0)


def exact_excursions(x, scan=256):
    e = hx.symmetric_excursions(midsize_geometry(*x), scan=scan)
    return np.array([e[a] for a in hx.AXES])


def fit(starts=FIT_STARTS, seed=FIT_SEED, three_fold=False, log=print):
    """The fit of the module docstring; returns (x, reachable fraction). `three_fold` holds
    θ_b, θ_p at 120°, 60° and returns the linear stage's best residuals instead."""
    from scipy.optimize import least_squares

    rng = np.random.default_rng(seed)
    lower = [0.3, 0.3, 2 * DEG, 2 * DEG, 0.3, 0.01, 60 * DEG, 30 * DEG]
    upper = [3.0, 3.0, 59 * DEG, 59 * DEG, 3.0, 1.0, 170 * DEG, 120 * DEG]

    def linear_residual(y):
        x = y if not three_fold else np.concatenate([y, [120 * DEG, 60 * DEG]])
        return (linear_excursions(x) - PUBLISHED_EXCURSION) / PUBLISHED_EXCURSION

    def exact_residual(x):
        try:
            return (exact_excursions(x) - PUBLISHED_EXCURSION) / PUBLISHED_EXCURSION
        except ValueError:  # neutral out of the stroke
            return np.full(6, 10.0)

    best, best_linear = None, None
    n = 6 if three_fold else 8
    for k in range(starts):
        x0 = [rng.uniform(0.6, 2.0), rng.uniform(0.3, 1.2), rng.uniform(2, 30) * DEG, rng.uniform(2, 30) * DEG,
              rng.uniform(0.4, 2.0), 0.15, rng.uniform(90, 150) * DEG, rng.uniform(40, 80) * DEG]
        lin = least_squares(linear_residual, x0[:n], bounds=(lower[:n], upper[:n]))
        if best_linear is None or lin.cost < best_linear.cost:
            best_linear = lin
        if three_fold or lin.cost > 1e-12:
            continue
        rb, rp, gb, gp, h, s, tb, tp = lin.x
        l0 = hx.leg_lengths(midsize_geometry(rb, rp, gb, gp, h, 0.0, 10.0, tb, tp), np.zeros(6))[0]
        x1 = np.array([rb, rp, gb, gp, h, l0 - s, l0 + s, tb, tp])
        ex = least_squares(exact_residual, x1, diff_step=1e-6, x_scale=np.abs(x1))
        if np.max(np.abs(ex.fun)) > 1e-6:
            continue
        g = midsize_geometry(*ex.x)
        if spacing(g) < MIN_SPACING or g.min_length - (g.max_length - g.min_length) < MIN_DEAD:
            continue
        frac, _ = hx.reachable_fraction(g, PUBLISHED_EXCURSION, samples=FRACTION_SAMPLES)
        log(f"start {k}: reachable {100 * frac:.1f} %, x = {ex.x.tolist()}")
        if best is None or frac > best[1]:
            best = (ex.x, frac)
    if three_fold:
        return best_linear.x, linear_residual(best_linear.x)
    return best


# --- presets --------------------------------------------------------------------------------


def jacobian_max(g):
    """max_i |J_ik| per axis at neutral (lengths or crank angles)."""
    return np.abs(hx.actuator_jacobian(g, np.zeros(6))).max(axis=0)


def midsize():
    """(Geometry with its actuator limits, platform limits: position, velocity, acceleration)."""
    g = midsize_geometry(*MIDSIZE)
    jmax = jacobian_max(g)
    g.max_velocity = float(np.max(jmax * PUBLISHED_VELOCITY))
    g.max_acceleration = float(np.max(jmax[:3] * PUBLISHED_ACCELERATION))
    exc = hx.symmetric_excursions(g)
    position = np.array([exc[a] for a in hx.AXES])
    rot_acc = np.floor(g.max_acceleration / jmax[3:] / DEG) * DEG
    acceleration = np.concatenate([np.full(3, PUBLISHED_ACCELERATION), rot_acc])
    return g, position, PUBLISHED_VELOCITY.copy(), acceleration


#: The rotary rig: the defaults of the open 6-DOF rotary Stewart controller
#: github.com/knaufinator/6DOF-Rotary-Stewart-Motion-Simulator (Controller/main/
#: InverseKinematics.cpp, initDefaultStewartConfig and buildPlatformFromConfig; docs/
#: platform_geometry.md), in inches there, converted ×25.4 mm: platform joint radius 15.75 in,
#: base (shaft) radius 16 in, crank 7.25 in, rod 28.5 in, home height 25.517 in, cranks ±60°.
ROTARY_PLATFORM_RADIUS = 0.40005
ROTARY_BASE_RADIUS = 0.4064
ROTARY_CRANK = 0.18415
ROTARY_ROD = 0.7239
ROTARY_HOME_HEIGHT = 0.648134
ROTARY_CRANK_LIMIT = 60 * DEG
#: Its layout, actuator k = 1..6: pair-centre angles 30°, 30°, −90°, −90°, 30°, 30° with the
#: x coordinate mirrored for k = 4..6, each joint offset by ±10° (platform) or ±30° (base)
#: within its pair, and the arm directions θ_s (their β_k, the same convention as our azimuth:
#: the arm's direction at angle 0, α > 0 lifting it). Their x is surge and z is up (their
#: IK adds the home height to z and rotates by Rz·Ry·Rx, a right-handed frame), so their y is
#: left: their coordinates are ISO 8855 as they stand.
ROTARY_X_SIGN = (1, 1, 1, -1, -1, -1)
ROTARY_OFFSET_SIGN = (1, -1, 1, 1, -1, 1)
ROTARY_PAIR_ANGLE = (30 * DEG, 30 * DEG, -90 * DEG, -90 * DEG, 30 * DEG, 30 * DEG)
ROTARY_PLATFORM_OFFSET = 10 * DEG
ROTARY_BASE_OFFSET = 30 * DEG
ROTARY_AZIMUTH = (150 * DEG, -90 * DEG, 30 * DEG, 150 * DEG, -90 * DEG, 30 * DEG)
#: Crank rate and acceleration (inference from the same source's docs/AASD15A_DRIVE_SETTINGS.md:
#: AC servos behind a 50:1 gearbox; at the firmware's 1:1 electronic gear the step engine's
#: 250 kHz ceiling gives 180 °/s at the arm; the drive's original S-curve ramp Pn111 = 300 ms
#: to that speed gives 600 °/s²).
ROTARY_MAX_RATE = 180 * DEG
ROTARY_MAX_ACCELERATION = 600 * DEG


def rotary():
    """(Geometry, platform limits: position, velocity, acceleration) of the hobby rig: position
    its single-axis excursions, velocity and acceleration what the cranks allow on each axis
    alone at neutral (maxRate or maxAcceleration / max_i |∂α_i/∂q_k|)."""

    def joint(r, k, offset):
        a = ROTARY_PAIR_ANGLE[k] + ROTARY_OFFSET_SIGN[k] * offset
        return [ROTARY_X_SIGN[k] * r * math.cos(a), r * math.sin(a), 0.0]

    base = np.array([joint(ROTARY_BASE_RADIUS, k, ROTARY_BASE_OFFSET) for k in range(6)])
    plat = np.array([joint(ROTARY_PLATFORM_RADIUS, k, ROTARY_PLATFORM_OFFSET) for k in range(6)])
    g = hx.Geometry("hexapodRotary", base, plat, ROTARY_HOME_HEIGHT, crank=ROTARY_CRANK, rod=ROTARY_ROD,
                    azimuth=np.array(ROTARY_AZIMUTH), min_angle=-ROTARY_CRANK_LIMIT, max_angle=ROTARY_CRANK_LIMIT,
                    max_rate=ROTARY_MAX_RATE, max_crank_acceleration=ROTARY_MAX_ACCELERATION)
    exc = hx.symmetric_excursions(g)
    position = np.array([exc[a] for a in hx.AXES])
    jmax = jacobian_max(g)
    return g, position, ROTARY_MAX_RATE / jmax, ROTARY_MAX_ACCELERATION / jmax


UNITS = {"m": "m", "rad": "rad"}


#: mpc's plan on the mid-size preset: 0.6 of each planned limit (the default is 0.75). With 0.75 its
#: composite run's wrong-way cue is 0.54 m/s² against the target 0.5 (the preset envelope of the
#: Hexapods section of docs/assessment.md); with 0.6 all 27 runs meet every target (docs/kinematics.md).
MIDSIZE_MPC = [("mpc.limitFraction", "Real", "0.6", None)]


def entries(g, position, velocity, acceleration, extra=()):
    """The .ssv entries (name, type, value text, unit) of a preset, `extra` last."""
    params = hx.to_parameters(g)
    out = [("platform.kinematics", "Enumeration", params.pop("platform.kinematics"), None)]
    for name, value in params.items():
        if name.endswith("azimuth") or name.endswith("Angle"):
            unit = "rad"
        elif name.endswith("maxRate"):
            unit = "rad/s"
        elif name == "hexapod.crank.maxAcceleration":
            unit = "rad/s2"
        elif name.endswith("maxVelocity"):
            unit = "m/s"
        elif name.endswith("maxAcceleration"):
            unit = "m/s2"
        else:
            unit = "m"
        out.append((name, "Real", ssp.format_real(value), unit))
    for k, a in enumerate(hx.AXES):
        rot = k >= 3
        out.append((f"platform.limit.{a}", "Real", ssp.format_real(position[k]), "rad" if rot else "m"))
    for k, a in enumerate(hx.AXES):
        out.append((f"platform.limit.velocity.{a}", "Real", ssp.format_real(velocity[k]), "rad/s" if k >= 3 else "m/s"))
    for k, a in enumerate(hx.AXES):
        out.append((f"platform.limit.acceleration.{a}", "Real", ssp.format_real(acceleration[k]), "rad/s2" if k >= 3 else "m/s2"))
    return out + list(extra)


MIDSIZE_DESCRIPTION = (
    "A mid-size six-actuator (linear) hexapod whose single-axis excursions are a commercial mid-size "
    "platform's published ones (0.259 m surge and sway, 0.178 m heave, 21 deg roll, 22 deg pitch and yaw), "
    "with actuators fast enough at neutral for its published 0.5 m/s (0.3 m/s heave), 30 deg/s roll and pitch, "
    "40 deg/s yaw and 0.6 g. The geometry is fitted, not the vendor's: tools/hexapod_fit.py (its docstring and "
    "docs/kinematics.md say how). platform.limit.* is the box of those excursions and rates; "
    "mpc.limitFraction 0.6 (docs/kinematics.md). Written by python tools/hexapod_fit.py presets."
)
ROTARY_DESCRIPTION = (
    "A rotary (crank and rod) hobby hexapod: the published defaults of the open 6-DOF rotary Stewart "
    "controller github.com/knaufinator/6DOF-Rotary-Stewart-Motion-Simulator (Controller/main/"
    "InverseKinematics.cpp, docs/platform_geometry.md): platform joint radius 400.05 mm, base 406.4 mm, "
    "crank 184.15 mm, rod 723.9 mm, home height 648.134 mm, cranks +-60 deg, its joint layout and crank "
    "directions in our convention. Crank rate 180 deg/s and 600 deg/s2 are our inference from its drive "
    "settings. platform.limit.* is the rig's single-axis excursions and what its cranks allow on each axis "
    "at neutral. Written by python tools/hexapod_fit.py presets."
)


def preset_texts():
    """{path: text} of both presets."""
    out = {}
    for path, name, desc, (g, pos, vel, acc), extra in (
        (MIDSIZE_PATH, "hexapod-midsize", MIDSIZE_DESCRIPTION, midsize(), MIDSIZE_MPC),
        (ROTARY_PATH, "hexapodRotary-hobby", ROTARY_DESCRIPTION, rotary(), ()),
    ):
        out[path] = ssp.write(path, name, desc, entries(g, pos, vel, acc, extra))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    f = sub.add_parser("fit")
    f.add_argument("--three-fold", action="store_true", help="hold the pairs 120 deg apart (shows the bound)")
    p = sub.add_parser("presets")
    p.add_argument("--check", action="store_true")
    args = ap.parse_args(argv)
    if args.command == "fit":
        if args.three_fold:
            x, residual = fit(three_fold=True)
            print(f"three-fold: best linear residuals (relative, AXES order) {np.round(residual, 4).tolist()}")
            return 0
        x, frac = fit()
        print(f"best: reachable {100 * frac:.2f} % of the published box ({FRACTION_SAMPLES} samples)")
        print(f"MIDSIZE = {tuple(float(v) for v in x)!r}")
        return 0
    texts = preset_texts()
    if args.check:
        stale = [p for p, t in texts.items() if not p.exists() or p.read_text(encoding="utf-8") != t]
        for p in stale:
            print(f"{p} is not what `python tools/hexapod_fit.py presets` writes: run it", file=sys.stderr)
        return 1 if stale else 0
    for p, t in texts.items():
        p.write_text(t, encoding="utf-8")
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
