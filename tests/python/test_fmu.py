"""The packed FMU as a user meets it: validation, loading, the FMI call rules."""

import ctypes
import pathlib
import subprocess
import zipfile

import numpy as np
import pytest
from conftest import Logged, slave, vr
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

FMI2_CS_FUNCTIONS = 34


def test_fmpy_validate_finds_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_archive_layout_and_zip_rules(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
        for required in [
            "modelDescription.xml",
            "model.png",
            "binaries/linux64/MotionCueing.so",
            "documentation/index.html",
            "documentation/licenses/license.txt",
        ]:
            assert required in names
        for info in z.infolist():
            assert info.compress_type in (0, 8), info.filename
            assert info.extract_version <= 20, info.filename
            assert "\\" not in info.filename and not info.filename.startswith(("./", "/"))
            assert info.flag_bits & 0x1 == 0  # not encrypted
            assert (info.external_attr >> 16) & 0o170000 != 0o120000  # no symlink
        assert z.read("model.png")[:8] == b"\x89PNG\r\n\x1a\n"


def test_exports_exactly_the_34_functions(unzipdir):
    so = pathlib.Path(unzipdir, "binaries", "linux64", "MotionCueing.so")
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True).stdout
    names = sorted(line.split()[2] for line in out.splitlines() if len(line.split()) == 3)
    assert len(names) == FMI2_CS_FUNCTIONS and all(n.startswith("fmi2") for n in names), names


def test_description_declares_the_interface(model_description):
    md = model_description
    assert md.fmiVersion == "2.0" and md.variableNamingConvention == "structured"
    cs = md.coSimulation
    assert cs.modelIdentifier == "MotionCueing"
    assert cs.canHandleVariableCommunicationStepSize and cs.canNotUseMemoryManagementFunctions
    de = md.defaultExperiment
    assert (float(de.startTime), float(de.stopTime), float(de.stepSize)) == (0.0, 40.0, 0.001)
    assert md.generationDateAndTime.endswith("Z")
    names = {v.name: v for v in md.modelVariables}
    for n in ["vehicle.acceleration.x", "vehicle.angularVelocity.z", "vehicle.attitude.pitch"]:
        assert names[n].causality == "input" and float(names[n].start) == 0.0
    for n in ["platform.surge", "platform.velocity.yaw", "perception.vehicle.vor.x", "perception.simulator.tilt.pitch",
              "perception.error.vor", "fd301.heave", "fd301.saturated", "status.limited"]:
        assert names[n].causality == "output", n
    assert names["platform.pitch"].unit == "rad" and names["platform.pitch"].displayUnit == "deg"
    assert names["platform.velocity.pitch"].displayUnit == "deg/s"
    assert names["frame"].declaredType.name == "Frame"
    assert names["vehicle.accelerationKind"].declaredType.name == "AccelerationKind"
    assert names["algorithm"].declaredType.name == "Algorithm"
    # classical: the default chosen on the scenario library (issue 12; tests/python/test_cue_targets.py)
    assert int(names["algorithm"].start) == 1
    limits = {"surge": 1.0, "sway": 1.0, "heave": 0.5, "roll": np.radians(30), "pitch": np.radians(30), "yaw": np.radians(30)}
    for axis, want in limits.items():
        assert float(names[f"platform.limit.{axis}"].start) == pytest.approx(want)
    assert float(names["tilt.rateLimit"].start) == pytest.approx(np.radians(3))
    assert float(names["cns.targetDistance"].start) == 1.0
    assert names["fd301.enabled"].start in ("false", False)


def test_checks_fmpy_misses(fmu_path, model_description):
    """docs/fmi-conformance.md §6b A4: no initial on inputs, unique VRs per type, start in range."""
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(fmu_path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    for sv in root.iter("ScalarVariable"):
        if sv.get("causality") == "input":
            assert sv.get("initial") is None, sv.get("name")
        if sv.get("causality") != "output":
            assert sv.get("variability") is not None, sv.get("name")
    seen = set()
    for v in model_description.modelVariables:
        key = (v.type if v.type != "Enumeration" else "Integer", v.valueReference)
        assert key not in seen, v.name
        seen.add(key)
        if v.start is not None and v.type == "Real":
            s = float(v.start)
            if v.min is not None:
                assert s >= float(v.min), v.name
            if v.max is not None:
                assert s <= float(v.max), v.name


def test_start_values_are_burned_in(unzipdir, model_description):
    s = slave(unzipdir, model_description)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for v in model_description.modelVariables:
        if v.causality in ("parameter", "input"):
            if v.type == "Real":
                assert s.getReal([v.valueReference])[0] == pytest.approx(float(v.start)), v.name
            elif v.type in ("Integer", "Enumeration"):
                assert s.getInteger([v.valueReference])[0] == int(v.start), v.name
            elif v.type == "Boolean":
                assert bool(s.getBoolean([v.valueReference])[0]) == (v.start in ("true", True)), v.name
    s.exitInitializationMode()
    s.terminate()
    s.freeInstance()


def test_wrong_guid_gives_null_and_the_host_survives(unzipdir, model_description):
    log = Logged()
    s = slave(unzipdir, model_description, guid="{00000000-0000-0000-0000-000000000000}")
    with pytest.raises(Exception, match="Failed to instantiate"):
        s.instantiate(callbacks=log.callbacks)
    assert "Wrong GUID" in log.text()


def test_wrong_call_order_is_an_error_and_reset_recovers(unzipdir, model_description):
    log = Logged()
    s = slave(unzipdir, model_description)
    s.instantiate(callbacks=log.callbacks)
    with pytest.raises(FMICallException) as e:
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.001)
    assert e.value.status == 3
    assert "Illegal call sequence" in log.text()
    with pytest.raises(FMICallException):
        s.terminate()  # not allowed after an error
    s.reset()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.001)
    s.terminate()
    s.freeInstance()


def test_logger_gets_percent_signs_verbatim(unzipdir, model_description):
    log = Logged()
    s = slave(unzipdir, model_description)
    s.instantiate(callbacks=log.callbacks)
    with pytest.raises(FMICallException):
        s.setDebugLogging(True, ["no %s such %n category"])
    assert "no %s such %n category" in log.text()
    s.freeInstance()


def test_non_finite_input_is_refused_and_outputs_stay_finite(unzipdir, model_description):
    log = Logged()
    s = slave(unzipdir, model_description)
    s.instantiate(callbacks=log.callbacks)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    ax = vr(model_description, "vehicle.acceleration.x")
    s.setReal([ax], [3.0])
    # fmpy's setReal raises only for Error and Fatal; call the C function to see the status.
    status = s.fmi2SetReal(s.component, (ctypes.c_uint * 1)(ax), 1, (ctypes.c_double * 1)(float("nan")))
    assert status == 1  # fmi2Warning: refused, last good value kept
    assert "vehicle.acceleration.x" in log.text()
    assert s.getReal([ax])[0] == 3.0
    outs = [v.valueReference for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]
    t = 0.0
    for _ in range(100):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
        t += 0.01
        assert np.all(np.isfinite(s.getReal(outs)))
    s.terminate()
    s.freeInstance()
