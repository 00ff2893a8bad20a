"""The preview plumbing of `algorithm = mpc` (docs/interface.md#preview), in both FMUs.

- the String parameter `mpc.preview.file`: set and read back; a missing file is fmi2Error
  (fmi3Error) at exitInitializationMode with a logged message naming the parameter and the
  file; a relative path is read from the unpacked FMU's resources folder (the test writes a
  file there), an absolute one as it is (a scenario CSV of the library);
- the FMI 3.0 array input `mpc.preview.vehicle`: in the FMI 3.0 description with its two
  Dimensions, absent from the FMI 2.0 one; set and read back whole (nValues counts every
  element); `mpc.preview.useArray = true` refused in FMI 2.0;
- both descriptions pass fmpy's validation.
"""

import ctypes
import pathlib

import pytest
from conftest import FMUS, ROOT, Logged
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

import motion_cueing_interface as interface

MPC = interface.ENUMERATIONS["Algorithm"]["mpc"]
CLASSICAL = interface.ENUMERATIONS["Algorithm"]["classical"]
ROWS, COLUMNS = interface.DIMENSIONS["mpc.preview.vehicle"]
PREVIEW = "time,vehicle.acceleration.x,vehicle.attitude.pitch\n0,0,0\n1,2,0.05\n5,2,0.05\n"


def vr(fmi, name):
    """The value reference of `name` in the FMU of standard `fmi`."""
    entry = interface.VARIABLES[name]
    return entry[8] if fmi == "fmi3" else entry[7]


class Session:
    """One instance of the FMU of standard `fmi`, unpacked into `folder`, with its log."""

    def __init__(self, fmi, folder):
        self.fmi = fmi
        self.folder = pathlib.Path(extract(str(FMUS[fmi]), unzipdir=str(folder)))
        md = read_model_description(str(FMUS[fmi]))
        self.messages = []
        if fmi == "fmi2":
            self.log = Logged()
            self.s = FMU2Slave(guid=md.guid, unzipDirectory=str(self.folder), modelIdentifier="MotionCueing",
                               instanceName="preview")
            self.s.instantiate(callbacks=self.log.callbacks)
        else:
            self.log = None
            self.s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=str(self.folder),
                               modelIdentifier="MotionCueing", instanceName="preview")

            def log(env, status, category, message):
                self.messages.append(message.decode())

            self.s.instantiate(logMessage=log)

    def text(self):
        return self.log.text() if self.log else "\n".join(self.messages)

    @property
    def resources(self):
        return self.folder / "resources"

    def set_string(self, name, text):
        self.s.setString([vr(self.fmi, name)], [text])

    def get_string(self, name):
        x = self.s.getString([vr(self.fmi, name)])[0]
        return x.decode() if isinstance(x, bytes) else x

    def set_int(self, name, x):
        if self.fmi == "fmi2":
            self.s.setInteger([vr(self.fmi, name)], [x])
        elif interface.VARIABLES[name][0] == "Enumeration":
            self.s.setInt64([vr(self.fmi, name)], [x])
        else:
            self.s.setInt32([vr(self.fmi, name)], [x])

    def set_bool(self, name, x):
        self.s.setBoolean([vr(self.fmi, name)], [x])

    def enter(self):
        if self.fmi == "fmi2":
            self.s.setupExperiment(startTime=0.0)
        self.s.enterInitializationMode(**({} if self.fmi == "fmi2" else {"startTime": 0.0}))

    def get_real(self, name):
        v = [vr(self.fmi, name)]
        return (self.s.getReal(v) if self.fmi == "fmi2" else self.s.getFloat64(v))[0]

    def step(self, t, h):
        self.s.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def free(self):
        self.s.freeInstance()


@pytest.fixture(params=["fmi2", "fmi3"])
def session(request, tmp_path):
    s = Session(request.param, tmp_path / "fmu")
    yield s
    s.free()


def test_the_string_parameter_reads_back_what_was_set(session):
    session.enter()
    assert session.get_string("mpc.preview.file") == "", "the start value"
    session.set_string("mpc.preview.file", "/some where/é.csv")
    assert session.get_string("mpc.preview.file") == "/some where/é.csv"


def test_a_missing_file_is_an_error_naming_the_parameter_and_the_file(session, tmp_path):
    missing = tmp_path / "nowhere" / "preview.csv"
    session.set_int("algorithm", MPC)
    session.set_string("mpc.preview.file", str(missing))
    session.enter()
    with pytest.raises(Exception):
        session.s.exitInitializationMode()
    text = session.text()
    assert "mpc.preview.file" in text and str(missing) in text and "cannot read" in text, text


def test_a_missing_relative_file_is_looked_for_in_the_resources_folder(session):
    session.set_int("algorithm", MPC)
    session.set_string("mpc.preview.file", "nowhere.csv")
    session.enter()
    with pytest.raises(Exception):
        session.s.exitInitializationMode()
    text = session.text()
    assert str(session.resources / "nowhere.csv") in text, text


def test_a_relative_path_is_read_from_the_resources_folder(session):
    (session.resources / "preview.csv").write_text(PREVIEW)
    session.set_int("algorithm", MPC)
    session.set_string("mpc.preview.file", "preview.csv")
    session.enter()
    session.s.exitInitializationMode()
    for k in range(20):
        session.step(k * 0.01, 0.01)
    assert abs(session.get_real("platform.surge")) < 10.0


def test_an_absolute_path_reads_a_scenario_of_the_library(session):
    scenario = ROOT / "scenarios" / "hardBrake.csv"
    session.set_int("algorithm", MPC)
    session.set_string("mpc.preview.file", str(scenario))
    session.enter()
    session.s.exitInitializationMode()
    for k in range(10):
        session.step(k * 0.01, 0.01)


def test_another_algorithm_warns_that_the_file_is_not_used(session):
    session.set_int("algorithm", CLASSICAL)
    session.set_string("mpc.preview.file", "does-not-exist.csv")
    session.enter()
    session.s.exitInitializationMode()  # a warning, not an error
    assert "mpc.preview.file is only used by algorithm = mpc" in session.text()


def test_use_array_is_refused_in_fmi2_and_accepted_in_fmi3(session):
    session.set_int("algorithm", MPC)
    session.set_bool("mpc.preview.useArray", True)
    session.enter()
    if session.fmi == "fmi2":
        with pytest.raises(Exception):
            session.s.exitInitializationMode()
        assert "exists in FMI 3.0 only" in session.text()
    else:
        session.s.exitInitializationMode()
        session.step(0.0, 0.01)


def test_the_array_input_round_trips_whole_in_fmi3(tmp_path):
    s = Session("fmi3", tmp_path / "fmu")
    try:
        a = vr("fmi3", "mpc.preview.vehicle")
        n = ROWS * COLUMNS
        x = [0.001 * k - 0.2 for k in range(n)]
        s.s.setFloat64([a], x)
        s.enter()
        assert list(s.s.getFloat64([a], nValues=n)) == x
        # a scalar beside it: nValues = 1 + n, in the order of the value references
        ax = vr("fmi3", "vehicle.acceleration.x")
        s.s.setFloat64([ax, a], [1.5] + x[::-1])
        got = s.s.getFloat64([a, ax], nValues=n + 1)
        assert list(got) == x[::-1] + [1.5]
        # nValues that does not count every element is an error
        values = (ctypes.c_double * n)(*x)
        refs = (ctypes.c_uint32 * 1)(a)
        status = s.s.dll.fmi3SetFloat64(s.s.component, refs, 1, values, n - 1)
        assert status == 3
        assert "nValues = 407" in s.text()
    finally:
        s.free()


def test_the_array_is_in_the_fmi3_description_only():
    md3 = read_model_description(str(FMUS["fmi3"]))
    v = next(v for v in md3.modelVariables if v.name == "mpc.preview.vehicle")
    assert v.type == "Float64" and v.causality == "input"
    assert [int(d.start) for d in v.dimensions] == [ROWS, COLUMNS] == [51, 8]
    md2 = read_model_description(str(FMUS["fmi2"]))
    assert "mpc.preview.vehicle" not in {v.name for v in md2.modelVariables}
    names2 = {v.name: v for v in md2.modelVariables}
    assert names2["mpc.preview.file"].type == "String"
    assert names2["mpc.preview.useArray"].type == "Boolean"


@pytest.mark.parametrize("standard", ["fmi2", "fmi3"])
def test_fmpy_validates_both_descriptions(standard):
    assert validate_fmu(str(FMUS[standard])) == []


def test_a_serialised_state_carries_the_preview_rows(tmp_path):
    """The serialised state grows by exactly the preview table (src/instance/serialized.rs:
    columns u32 + their value references u32 each + rows u64 + time and values f64) and the
    path's bytes: the number of docs/fmi/fmu-state.md."""
    scenario = ROOT / "scenarios" / "composite.csv"
    rows = len(scenario.read_text().strip().splitlines()) - 1
    sizes = {}
    for file in ["", str(scenario)]:
        s = Session("fmi2", tmp_path / f"fmu{len(sizes)}")
        s.set_int("algorithm", MPC)
        s.set_string("mpc.preview.file", file)
        s.enter()
        s.s.exitInitializationMode()
        state = s.s.getFMUstate()
        sizes[file] = len(s.s.serializeFMUstate(state))
        s.s.freeFMUstate(state)
        s.free()
    assert rows == 15001
    table = 4 + 8 * 4 + 8 + rows * (1 + 8) * 8
    # (with the placeholder Pipeline::set_preview of this branch, which adds no pipeline
    # state; a preview-dependent pipeline state would add its own bytes)
    assert sizes[str(scenario)] - sizes[""] == table + len(str(scenario).encode())
