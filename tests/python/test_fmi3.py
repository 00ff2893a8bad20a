"""The FMI 3.0 FMU against the FMI 2.0 one, and what only FMI 3.0 has.

Both FMUs carry the same library (it exports the FMI 2.0 and the FMI 3.0 functions), so the
same inputs must give bit-identical outputs; the FMI 3.0 calls reach the same instance core
through their own value references (the declaration index), types (Float64, Int32, Int64 for
Enumerations, one-byte Boolean) and state machine.
"""

import pathlib
import subprocess
import zipfile

import numpy as np
import pytest
from conftest import FMUS, ROOT
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave

import motion_cueing_interface as interface
import scenarios


@pytest.fixture(scope="module")
def fmi3():
    path = FMUS["fmi3"]
    if not path.exists():
        pytest.fail(f"{path} does not exist: run `cargo xtask fmu`")
    md = read_model_description(str(path))
    return str(path), md, extract(str(path))


def outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output"]


def run(path, algorithm, names, extra=None):
    values = scenarios.reproduction_settings()
    values["algorithm"] = scenarios.ALGORITHMS[algorithm]
    values.update(extra or {})
    t = np.linspace(0.0, 6.0, 61)
    rng = np.random.default_rng(3)
    signals = [("time", t)]
    for i, name in enumerate(["vehicle.acceleration.x", "vehicle.acceleration.y", "vehicle.angularVelocity.z"]):
        signals.append((name, rng.normal(0.0, 1.0 + i, t.size)))
    table = np.array(list(zip(*[s for _, s in signals])), dtype=[(n, np.float64) for n, _ in signals])
    return simulate_fmu(path, fmi_type="CoSimulation", start_values=values, input=table, stop_time=6.0,
                        step_size=0.001, output_interval=0.001, output=names)


@pytest.mark.parametrize("algorithm", list(scenarios.ALGORITHMS))
def test_fmi3_outputs_are_bit_identical_to_fmi2(fmi3, algorithm):
    path3, md3, _ = fmi3
    names = outputs(md3)
    extra = {"fd301.enabled": True} if algorithm == "classical" else {}
    r2 = run(str(FMUS["fmi2"]), algorithm, names, extra)
    r3 = run(path3, algorithm, names, extra)
    assert r2.shape == r3.shape and len(r2) == 6001
    differing = [n for n in names if not np.array_equal(r2[n], r3[n])]
    assert differing == [], differing
    moving = [n for n in names if np.ptp(r3[n].astype(float)) > 0.0]
    assert len(moving) > len(names) // 2, moving  # the inputs moved the platform and the perception


def test_description_is_fmi3_with_unique_value_references_and_the_same_token(fmi3):
    _, md3, _ = fmi3
    md2 = read_model_description(str(FMUS["fmi2"]))
    assert md3.fmiVersion == "3.0" and md3.instantiationToken == md2.guid
    assert md3.coSimulation.modelIdentifier == "MotionCueing"
    vrs = [v.valueReference for v in md3.modelVariables]
    assert vrs == list(range(len(vrs)))
    types = {v.name: v.type for v in md3.modelVariables}
    assert types["vehicle.acceleration.x"] == "Float64" and types["algorithm"] == "Enumeration"
    assert types["algorithmCode"] == "Int32" and types["status.limited"] == "Boolean"
    *declared, time = md3.modelVariables
    # FMI 3.0 has every variable of FMI 2.0, in order, and the FMI 3.0-only array input
    fmi3_only = [v.name for v in declared if interface.VARIABLES[v.name][7] is None]
    assert fmi3_only == ["mpc.preview.vehicle"]
    assert [v.name for v in declared if v.name not in fmi3_only] == [v.name for v in md2.modelVariables]
    assert (time.name, time.causality, time.valueReference) == ("time", "independent", interface.FMI3_TIME_VR)
    # The generated Python module is the interface of both.
    assert list(interface.VARIABLES) == [v.name for v in declared]
    for v in declared:
        assert interface.VARIABLES[v.name][8] == v.valueReference, v.name
    for t in md3.typeDefinitions:
        assert {i.name: int(i.value) for i in t.items} == interface.ENUMERATIONS[t.name]


def test_archive_layout_and_exports(fmi3):
    path3, _, unzipdir = fmi3
    with zipfile.ZipFile(path3) as z:
        names = z.namelist()
        assert z.read("terminalsAndIcons/icon.png")[:8] == b"\x89PNG\r\n\x1a\n"
    for required in ["modelDescription.xml", "binaries/x86_64-linux/MotionCueing.so", "documentation/index.html",
                     "documentation/licenses/license.txt"]:
        assert required in names
    so = pathlib.Path(unzipdir, "binaries", "x86_64-linux", "MotionCueing.so")
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True).stdout
    syms = sorted(line.split()[2] for line in out.splitlines() if len(line.split()) == 3)
    fmi3_syms = [s for s in syms if s.startswith("fmi3")]
    assert len(fmi3_syms) == 75 and "fmi3DoStep" in fmi3_syms and "fmi3GetInt64" in fmi3_syms
    assert all(s.startswith(("fmi2", "fmi3")) for s in syms), syms


def slave3(fmi3, name="t3"):
    _, md3, unzipdir = fmi3
    s = FMU3Slave(guid=md3.instantiationToken, unzipDirectory=unzipdir, modelIdentifier="MotionCueing",
                  instanceName=name)
    s.instantiate()
    return s


def vr3(name):
    return interface.VARIABLES[name][8]


def test_enumerations_are_int64_their_aliases_int32_and_mismatches_are_errors(fmi3):
    from fmpy.fmi1 import FMICallException

    s = slave3(fmi3)
    s.enterInitializationMode(startTime=0.0)
    assert s.getInt64([vr3("algorithm")]) == [int(interface.VARIABLES["algorithm"][3])]  # the declared default
    s.setInt64([vr3("algorithm")], [interface.ALGORITHM["optimal"]])
    assert s.getInt64([vr3("algorithm")]) == [3]
    s.setInt32([vr3("frameCode")], [interface.FRAME["aerospace"]])
    assert s.getInt32([vr3("frameCode")]) == [2]
    assert s.getBoolean([vr3("fd301.enabled")]) == [False]
    with pytest.raises(FMICallException):
        s.getInt32([vr3("algorithm")])  # an Enumeration is an Int64
    s.freeInstance()


def test_state_serialised_and_restored_continues_bit_identically(fmi3):
    s = slave3(fmi3, "state3")
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    ax, surge = vr3("vehicle.acceleration.x"), vr3("platform.surge")
    t = 0.0
    for _ in range(200):
        s.setFloat64([ax], [3.0])
        s.doStep(t, 0.005)
        t += 0.005
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    s.freeFMUState(state)

    def continue_from(t0):
        out, t = [], t0
        for _ in range(100):
            s.setFloat64([ax], [-1.0])
            s.doStep(t, 0.005)
            t += 0.005
            out.append(s.getFloat64([surge])[0])
        return out

    first = continue_from(t)
    restored = s.deserializeFMUState(blob)
    s.setFMUState(restored)
    s.freeFMUState(restored)
    assert continue_from(t) == first
    s.terminate()
    s.freeInstance()


def test_the_generated_interface_module_is_the_one_the_suite_imports():
    assert pathlib.Path(interface.__file__).resolve() == ROOT / "tools" / "motion_cueing_interface.py"
