"""Every name of docs/interface.md is declared with its causality and unit.

The list below is docs/interface.md's tables written out (the `.x/.y/.z` shorthands expanded);
a change to the contract shows up here as a failing test."""

import pytest

XYZ = ("x", "y", "z")

INPUTS = (
    [(f"vehicle.acceleration.{a}", "m/s2") for a in XYZ]
    + [(f"vehicle.angularVelocity.{a}", "rad/s") for a in XYZ]
    + [("vehicle.attitude.roll", "rad"), ("vehicle.attitude.pitch", "rad")]
)

PARAMETERS = (
    [("algorithm", None), ("frame", None), ("vehicle.accelerationKind", None)]
    + [(f"platform.limit.{a}", "m") for a in ("surge", "sway", "heave")]
    + [(f"platform.limit.{a}", "rad") for a in ("roll", "pitch", "yaw")]
    + [("tilt.rateLimit", "rad/s"), ("fd301.enabled", None), ("cns.targetDistance", "m")]
)


def perception(side):
    return (
        [(f"perception.{side}.angularVelocity.{a}", "rad/s") for a in XYZ]
        + [(f"perception.{side}.specificForce.{a}", "m/s2") for a in XYZ]
        + [(f"perception.{side}.tilt.roll", "rad"), (f"perception.{side}.tilt.pitch", "rad")]
        + [(f"perception.{side}.vor.{a}", "rad/s") for a in XYZ]
    )


OUTPUTS = (
    [(f"platform.{a}", "m") for a in ("surge", "sway", "heave")]
    + [(f"platform.{a}", "rad") for a in ("roll", "pitch", "yaw")]
    + [(f"platform.velocity.{a}", "m/s") for a in ("surge", "sway", "heave")]
    + [(f"platform.velocity.{a}", "rad/s") for a in ("roll", "pitch", "yaw")]
    + perception("vehicle")
    + perception("simulator")
    + [("perception.error.specificForce", "m/s2"), ("perception.error.angularVelocity", "rad/s"),
       ("perception.error.vor", "rad/s")]
    + [("fd301.heave", "m"), ("fd301.roll", "rad"), ("fd301.pitch", "rad"), ("fd301.saturated", None),
       ("status.limited", None)]
)


@pytest.mark.parametrize("causality,names", [("input", INPUTS), ("parameter", PARAMETERS), ("output", OUTPUTS)])
def test_declared(model_description, causality, names):
    declared = {v.name: v for v in model_description.modelVariables}
    for name, unit in names:
        assert name in declared, name
        v = declared[name]
        assert v.causality == causality, name
        if unit is not None:
            assert v.unit == unit, name


def test_enumerations_have_the_values_of_interface_md(model_description):
    types = {t.name: {i.name: int(i.value) for i in t.items} for t in model_description.typeDefinitions}
    # the published codes never change: the four of docs/interface.md, mpc (issue 13) after them;
    # an algorithm added later takes the next code
    published = {"classical": 1, "adaptive": 2, "optimal": 3, "cnsBased": 4, "mpc": 5}
    algorithm = types["Algorithm"]
    assert dict(list(algorithm.items())[:len(published)]) == published
    assert list(algorithm.values()) == list(range(1, len(algorithm) + 1))
    assert types["Frame"] == {"iso8855": 1, "aerospace": 2}
    assert types["AccelerationKind"] == {"kinematic": 1, "specificForce": 2}


def test_tunable_and_fixed(model_description):
    """docs/interface.md: gains, scale factors and limits are tunable; what shapes state or needs
    a new Riccati solution is fixed."""
    v = {x.name: x for x in model_description.modelVariables}
    for name in ["tilt.rateLimit", "platform.limit.surge", "cns.targetDistance"]:
        assert v[name].variability == "tunable", name
    for name in ["algorithm", "frame", "fd301.enabled", "solver.maxStep"]:
        assert v[name].variability == "fixed", name
    assert all(x.variability == "fixed" for x in model_description.modelVariables if x.name.startswith("optimal."))
    # the mpc's condensed problem is built once, at initialisation
    # (every mpc.* parameter; the FMI 3.0 array input mpc.preview.vehicle is continuous)
    assert all(x.variability == "fixed" for x in model_description.modelVariables
               if x.name.startswith("mpc.") and x.causality == "parameter")
    assert all(x.causality in ("parameter", "input") for x in model_description.modelVariables
               if x.name.startswith("mpc."))
