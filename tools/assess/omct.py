"""The Objective Motion Cueing Test (OMCT) of ICAO 9625 Ed. 4 (Advani & Hosman), through the
packed FMU: docs/omct.md says what the test is, its sources and what we chose where it leaves
room.

Ten tests, each a sinusoidal vehicle motion at the pilot (here: driver) reference point in one
axis at twelve frequencies, 0.1 to 15.85 rad/s (10^(k/5 − 1), k = 0..11); the frequency
response of the simulator motion at that point, in one axis, is the result:

    1 pitch → pitch rate      2 roll → roll rate       3 yaw → yaw rate
    4 surge → f_x             5 sway → f_y             6 heave → f_z
    7 pitch → f_x             8 roll → f_y             (rotation leaking into specific force)
    9 f_x → pitch             10 f_y → roll            (tilt coordination)

The runs use aerospace axes (`frame = aerospace`, x forward, y right, z down, as the
standard's aircraft axes) and `vehicle.accelerationKind = specificForce`: a rotational test
turns the vehicle at an unchanged specific force (0, 0, −g), a translational test adds a sine
to it. Tests 1/7, 2/8, 4/9 and 5/10 share their input, so six runs per frequency give all ten.

`response(t, u, y, w, window)` is the evaluation (a single-frequency Fourier fit of input and
output over whole periods); tests/python/test_omct.py checks it on LTI filters whose response
is known in closed form.
"""

import math

import numpy as np

import metrics

#: The twelve OMCT frequencies, rad/s.
FREQUENCIES = 10.0 ** (np.arange(12) / 5.0 - 1.0)

#: Input channels: name -> (FMU input, kind, amplitude rule). Rotational inputs are body rates
#: of a sinusoidal attitude of amplitude A (rate A ω sin ωt), A = min(5°, (10 °/s)/ω): 5° up to
#: 2 rad/s, then a 10 °/s rate amplitude. Translational inputs add 0.5 m/s² · sin ωt to the
#: specific force (docs/omct.md: our choice, small enough for the tilt-rate limit of 3 °/s
#: below about 0.5 rad/s, to keep the responses near their linear range).
ROTATION_ANGLE = math.radians(5.0)
ROTATION_RATE = math.radians(10.0)
FORCE_AMPLITUDE = 0.5

CHANNELS = {
    "roll": ("vehicle.angularVelocity.x", "rotation", 0),
    "pitch": ("vehicle.angularVelocity.y", "rotation", 1),
    "yaw": ("vehicle.angularVelocity.z", "rotation", 2),
    "surge": ("vehicle.acceleration.x", "force", 0),
    "sway": ("vehicle.acceleration.y", "force", 1),
    "heave": ("vehicle.acceleration.z", "force", 2),
}

#: test number -> (name, input channel, response kind, response axis index, unit of the gain).
#: Response kinds: "rate" (platform body angular velocity / input rate), "force" (platform
#: specific force / input specific force), "force/angle" (platform specific force / input
#: attitude), "angle/force" (platform attitude / input specific force).
TESTS = {
    1: ("pitch → pitch", "pitch", "rate", 1, "1"),
    2: ("roll → roll", "roll", "rate", 0, "1"),
    3: ("yaw → yaw", "yaw", "rate", 2, "1"),
    4: ("surge → surge", "surge", "force", 0, "1"),
    5: ("sway → sway", "sway", "force", 1, "1"),
    6: ("heave → heave", "heave", "force", 2, "1"),
    7: ("pitch → surge f_x", "pitch", "force/angle", 0, "(m/s²)/rad"),
    8: ("roll → sway f_y", "roll", "force/angle", 1, "(m/s²)/rad"),
    9: ("surge f_x → pitch", "surge", "angle/force", 1, "rad/(m/s²)"),
    10: ("sway f_y → roll", "sway", "angle/force", 0, "rad/(m/s²)"),
}

#: The parameters of every OMCT run (besides the algorithm and the envelope).
SETTINGS = {"frame": 2, "vehicle.accelerationKind": 2}


def timing(w):
    """(settle s, measure s): settling for at least 10 s and half a period, then measuring
    over whole periods, at least 3 s and one period."""
    period = 2.0 * math.pi / w
    settle = max(10.0, 0.5 * period)
    measure = math.ceil(max(3.0, period) / period - 1e-9) * period
    return settle, measure


def amplitude(channel, w):
    """Input amplitude: rad/s of rate for rotations, m/s² for specific force."""
    _, kind, _ = CHANNELS[channel]
    if kind == "rotation":
        return min(ROTATION_ANGLE, ROTATION_RATE / w) * w
    return FORCE_AMPLITUDE


def input_signal(channel, w, dt):
    """(inputs dict for the runner, time, input sine, settle s): the sine faded in with a C¹
    ramp over the first half of the settling time (the second half lets the transient of the
    fade decay), at full amplitude over the measurement window."""
    settle, measure = timing(w)
    n = int(round((settle + measure) / dt))
    t = np.arange(n + 1) * dt
    fade = np.clip(t / (0.5 * settle), 0.0, 1.0)
    fade = 0.5 - 0.5 * np.cos(np.pi * fade)
    a = amplitude(channel, w)
    u = a * fade * np.sin(w * t)
    name, kind, _ = CHANNELS[channel]
    inputs = {k: np.zeros(n + 1) for k in ("vehicle.acceleration.x", "vehicle.acceleration.y")}
    inputs["vehicle.acceleration.z"] = np.full(n + 1, -metrics.GRAVITY)  # at rest, z down
    inputs[name] = inputs.get(name, np.zeros(n + 1)) + u
    return inputs, t, u, settle


def fourier(t, x, w):
    """The complex amplitude X of x ≈ Re(X e^{jωt}) over t (whole periods): (2/N) Σ x e^{−jωt}."""
    return 2.0 * np.mean(np.asarray(x, float) * np.exp(-1j * w * np.asarray(t, float)))


def response(t, u, y, w, start):
    """Frequency response of y to u at ω from the samples with t ≥ start (a whole number of
    periods after it): (H complex, linearity), linearity = the share of y's variance in the
    window that the fundamental explains (1 for an LTI response in steady state)."""
    t = np.asarray(t, float)
    period = 2.0 * math.pi / w
    dt = t[1] - t[0]
    k0 = int(round(start / dt))
    periods = math.floor((t[-1] - t[k0] + dt) / period)
    if periods < 1:
        raise ValueError(f"less than one period of ω = {w} rad/s after t = {start} s")
    count = int(round(periods * period / dt))
    sel = slice(k0, k0 + count)
    uu, yy, tt = np.asarray(u, float)[sel], np.asarray(y, float)[sel], t[sel]
    U, Y = fourier(tt, uu, w), fourier(tt, yy, w)
    var = np.var(yy)
    linearity = float(abs(Y) ** 2 / 2.0 / var) if var > 0 else 1.0
    return Y / U, min(linearity, 1.0)


def cases(dt=0.001):
    """Every (channel, frequency) run: list of (channel, ω, inputs, t, u, settle)."""
    return [(ch, w) + input_signal(ch, w, dt) for ch in CHANNELS for w in FREQUENCIES]


def evaluate(channel_runs, dt, frequencies=FREQUENCIES):
    """channel_runs: {(channel, ω): (t, u, settle, outputs of the FMU)} -> {test: list of
    (ω, gain, phase °, linearity)} for the ten tests."""
    results = {n: [] for n in TESTS}
    for n, (_, channel, kind, axis, _) in TESTS.items():
        for w in frequencies:
            t, u, settle, out = channel_runs[(channel, float(w))]
            f, om = metrics.platform_head_motion(out, dt, frame="aerospace")
            rest = -metrics.gravity_vector("aerospace")  # specific force at rest, (0, 0, −g)
            if kind == "rate":
                y = om[:, axis]
                h, lin = response(t, u, y, w, settle)
            elif kind == "force":
                y = f[:, axis] - rest[axis]
                h, lin = response(t, u, y, w, settle)
            elif kind == "force/angle":
                # input attitude amplitude: the rate u = A ω cos ωt integrates to A sin ωt: U/(jω)
                y = f[:, axis] - rest[axis]
                h, lin = response(t, u, y, w, settle)
                h = h * (1j * w)
            else:  # angle/force: platform attitude from its body rate, Ω/(jω)
                y = om[:, axis]
                h, lin = response(t, u, y, w, settle)
                h = h / (1j * w)
            results[n].append((float(w), float(abs(h)), float(np.degrees(np.angle(h))), lin))
    return results
