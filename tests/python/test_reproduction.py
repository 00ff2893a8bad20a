"""docs/algorithms.md §9.0: the reproduction targets of the paper's Table 5, through the packed FMU,
on scenario step4 with the reproduction settings of docs/interface.md."""

import numpy as np
import pytest
import scenarios
from conftest import PLATFORM, peak, simulate

#: algorithm -> {quantity: (target, kind, tolerance)}; kind "rel", "abs", "max" or "range".
ROWS = {
    "classical": {"surge": (2.10, "rel", 0.05), "heave": (-0.81, "abs", 0.05), "pitch": (24.4, "abs", 1.0)},
    "adaptive": {"surge": (0.18, "rel", 0.20), "heave": (-0.82, "abs", 0.10), "pitch": (22.2, "abs", 1.0)},
    "optimal": {"surge": (1.20, "rel", 0.15), "pitch": (13.0, "abs", 2.0)},
    "cnsBased": {"surge": (0.12, "max", None), "heave": ((-0.60, -0.30), "range", None), "pitch": (22.5, "abs", 1.0)},
}

AVAILABLE = list(ROWS)


@pytest.fixture(scope="module")
def runs(fmu_path):
    return {a: simulate(fmu_path, a, "step4") for a in AVAILABLE}


def measured(r):
    return {
        "surge": peak(r["platform.surge"]),
        "heave": float(r["platform.heave"].min()),
        "pitch": float(scenarios.deg(r["platform.pitch"].max())),
    }


@pytest.mark.parametrize("algorithm", AVAILABLE)
def test_table5_row(runs, algorithm):
    got = measured(runs[algorithm])
    for q, (target, kind, tol) in ROWS[algorithm].items():
        v = got[q]
        if kind == "rel":
            assert v == pytest.approx(target, rel=tol), (q, v)
        elif kind == "abs":
            assert v == pytest.approx(target, abs=tol), (q, v)
        elif kind == "max":
            assert v <= target, (q, v)
        else:
            assert target[0] <= v <= target[1], (q, v)


def test_surge_workspace_ordering(runs):
    """[P] §5 and Table 5: cnsBased < adaptive < optimal < classical."""
    s = {a: measured(r)["surge"] for a, r in runs.items()}
    assert s["cnsBased"] < s["adaptive"] < s["optimal"] < s["classical"], s


@pytest.mark.parametrize("algorithm", ["adaptive", "cnsBased"])
def test_pitch_settles_at_the_gravity_tilt_while_the_input_is_held(runs, algorithm):
    """docs/algorithms.md §9.0: atan(4/9.81) = 22.2° ± 0.5° while the 4 m/s2 is held."""
    r = runs[algorithm]
    held = (r["time"] >= 18.0) & (r["time"] < 21.0)
    pitch = scenarios.deg(r["platform.pitch"][held])
    assert np.all(np.abs(pitch - np.degrees(np.arctan(4 / 9.81))) <= 0.5), (pitch.min(), pitch.max())


@pytest.mark.parametrize("algorithm", AVAILABLE)
def test_1ms_and_10ms_communication_steps_agree(fmu_path, runs, algorithm):
    fine = runs[algorithm]
    coarse = simulate(fmu_path, algorithm, "step4", step=0.01)
    for name in PLATFORM:
        scale = peak(fine[name])
        if scale < 1e-6:
            continue
        ref = np.interp(coarse["time"], fine["time"], fine[name])
        assert peak(coarse[name] - ref) <= 0.01 * scale, name
