"""The generated flight scenarios (scenarios/flight/, scenarios/generate_flight.py): the
committed CSV files are what the generator computes today (drift check), the README's summary
is current, and the model does what scenarios/flight/README.md says (a coordinated turn has no
lateral specific force at the centre of gravity, an uncoordinated one has; the Dryden gusts
have the intensity of MIL-F-8785C; aerospace signs)."""

import math
import sys

import numpy as np
import pytest
from conftest import ROOT, assert_same_table

sys.path.insert(0, str(ROOT / "scenarios"))

import generate_flight as gf  # noqa: E402

NAMES = list(gf.SCENARIOS)
FLIGHT = ROOT / "scenarios" / "flight"


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    out = tmp_path_factory.mktemp("flight")
    rows = gf.generate(out)
    return out, gf.SUMMARY_HEAD + "\n" + "\n".join(rows)


@pytest.mark.parametrize("name", NAMES)
def test_committed_csv_is_what_the_generator_gives(regenerated, name):
    committed = gf.read_csv(FLIGHT / f"{name}.csv")
    fresh = gf.read_csv(regenerated[0] / f"{name}.csv")
    assert_same_table(committed, fresh, gf.COLUMNS, name)


def test_the_readme_summary_is_current(regenerated):
    text = (FLIGHT / "README.md").read_text(encoding="utf-8")
    assert regenerated[1] in text, "stale: run scenarios/generate_flight.py --readme scenarios/flight/README.md"


def specific_force_at_cg(flight):
    """Specific force at the c.g. in body axes (aerospace), from the model's table with the
    head terms removed: f = a − C_Ibᵀ g_I, g_I = (0, 0, g)."""
    table = flight.build()
    cols = dict(zip(gf.COLUMNS, table.T))
    roll, pitch = cols["vehicle.attitude.roll"], cols["vehicle.attitude.pitch"]
    a = np.stack([cols[f"vehicle.acceleration.{c}"] for c in "xyz"], 1)
    w = np.stack([cols[f"vehicle.angularVelocity.{c}"] for c in "xyz"], 1)
    wd = np.gradient(w, gf.DT * gf.DECIMATE, axis=0)
    a = a - np.cross(wd, gf.HEAD) - np.cross(w, np.cross(w, gf.HEAD))
    g_body = gf.G * np.stack([-np.sin(pitch), np.sin(roll) * np.cos(pitch), np.cos(roll) * np.cos(pitch)], 1)
    return cols, a - g_body


def test_a_coordinated_turn_has_no_side_force_and_its_load_factor():
    cols, f = specific_force_at_cg(gf.coordinated_turn())
    t = cols["time"]
    assert np.max(np.abs(f[:, 1])) < 0.05, "a coordinated turn: no lateral specific force at the c.g."
    steady = (t > 8.0) & (t < 24.0)  # 30° bank
    np.testing.assert_allclose(np.degrees(cols["vehicle.attitude.roll"][steady]), 30.0, atol=0.2)
    # load factor 1/cos 30° along −z, turn rate g tan 30° / V about the vertical
    np.testing.assert_allclose(-f[steady, 2] / gf.G, 1 / math.cos(math.radians(30)), rtol=0.01)
    w = np.stack([cols[f"vehicle.angularVelocity.{c}"] for c in "xyz"], 1)[steady]
    np.testing.assert_allclose(np.linalg.norm(w, axis=1), gf.G * math.tan(math.radians(30)) / 55.0, rtol=0.01)


def test_an_uncoordinated_turn_has_the_side_force_of_its_sideslip():
    cols, f = specific_force_at_cg(gf.uncoordinated_turn())
    t = cols["time"]
    skid = (t > 7.0) & (t < 14.0)
    want = 0.5 * gf.RHO * 50.0**2 * gf.WING_AREA * gf.CY_BETA * math.radians(8.0) / gf.MASS
    np.testing.assert_allclose(f[skid, 1], want, rtol=0.02)
    assert want < -0.5  # felt: well above the 0.17 m/s² threshold of docs/metrics.md


def test_dryden_gusts_have_the_intensity_of_mil_f_8785c():
    t = np.arange(0, 1200.0, gf.DT)
    gusts, info = gf.dryden(t, 55.0, gf.TURB_ALTITUDE, gf.TURB_W20, seed=1)
    assert info["sigma"][1] == pytest.approx(0.1 * gf.TURB_W20)
    for g, sigma in zip(gusts, info["sigma"]):
        assert np.std(g) == pytest.approx(sigma, rel=0.1)


def test_aerospace_signs_of_the_takeoff_and_the_landing():
    take = dict(zip(gf.COLUMNS, gf.takeoff().build().T))
    t = take["time"]
    assert take["vehicle.acceleration.x"][(t > 3) & (t < 6)].min() > 2.5  # pushed forward
    assert np.degrees(take["vehicle.attitude.pitch"][(t > 16) & (t < 25)]).min() > 5.0  # nose up in the climb
    land = dict(zip(gf.COLUMNS, gf.landing().build().T))
    t = land["time"]
    assert land["vehicle.acceleration.x"][(t > 35) & (t < 43)].max() < -1.9  # braking
    np.testing.assert_allclose(land["vehicle.attitude.pitch"][t > 35], 0.0, atol=1e-6)  # on its wheels, level
