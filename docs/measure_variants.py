"""The variants of docs/algorithms.md §9: scenario step4 with the reproduction settings, each
line one change from the defaults, through the packed FMU.

    cargo xtask fmu && target/venv/bin/python docs/measure_variants.py
"""

import math
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

import fmpy  # noqa: E402
import numpy as np  # noqa: E402
import scenarios  # noqa: E402

FMU = ROOT / "target" / "fmu" / "MotionCueing.fmu"
TILT_3_DEG_S = math.radians(3.0)
OBSERVER_GAINS = {"cns.gain.omega": 8, "cns.gain.f": 4, "cns.gain.fOmega": 8, "cns.gain.a": -4}

VARIANTS = [
    ("classical", {}),
    ("classical", {"classical.translation.zeta": 0.7, "classical.tilt.zeta": 0.7}),
    ("classical", {"classical.tilt.law": 2}),
    ("classical", {"classical.tilt.law": 3}),
    ("classical", {"tilt.rateLimit": TILT_3_DEG_S}),
    ("adaptive", {}),
    ("adaptive", {"tilt.rateLimit": TILT_3_DEG_S}),
    ("optimal", {}),
    ("cnsBased", {}),
    ("cnsBased", OBSERVER_GAINS),
]


def run(algorithm, changes):
    values = scenarios.reproduction_settings()
    values["algorithm"] = scenarios.ALGORITHMS[algorithm]
    values.update(changes)
    r = fmpy.simulate_fmu(str(FMU), start_values=values, input=scenarios.scenario_input("step4"),
                          stop_time=scenarios.stop_time("step4"), step_size=scenarios.STEP,
                          output_interval=scenarios.STEP,
                          output=["platform.surge", "platform.heave", "platform.pitch", "platform.velocity.pitch"])
    pitch, rate = np.degrees(r["platform.pitch"]), np.degrees(r["platform.velocity.pitch"])
    return (f"| {algorithm} | {', '.join(f'{k} = {v:g}' for k, v in changes.items()) or 'defaults'} "
            f"| {r['platform.surge'].max():+.2f} / {r['platform.surge'].min():+.2f} "
            f"| {r['platform.heave'].max():+.2f} / {r['platform.heave'].min():+.2f} "
            f"| {pitch.max():+.1f} / {pitch.min():+.1f} | {np.abs(rate).max():.0f} |")


if __name__ == "__main__":
    print("| algorithm | change | surge max / min (m) | heave max / min (m) | pitch max / min (°) | peak pitch rate (°/s) |")
    print("|---|---|---|---|---|---|")
    for algorithm, changes in VARIANTS:
        print(run(algorithm, changes), flush=True)
