"""The FMI call surface through the packed FMU, call by call (docs/fmi-conformance.md §6b B and C).

The tests call the library of the unpacked FMU through ctypes (`Lib`, every status returned,
never raised), so each argument and state can be chosen freely; the C host of `tests/c/host.c`
(built here with the system cc) runs what needs speed, real threads or valgrind.
"""

import ctypes
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

import numpy as np
import pytest
from conftest import ROOT, Logged, vr

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
ILLEGAL = "Illegal call sequence"

_vrp, _dp, _ip, _sp = POINTER(c_uint), POINTER(c_double), POINTER(c_int), POINTER(c_char_p)

#: The 34 functions with their C signatures (fmi2FunctionTypes.h).
SIGNATURES = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (c_int, [c_void_p, c_int, c_size_t, _sp]),
    "fmi2Instantiate": (c_void_p, [c_char_p, c_int, c_char_p, c_char_p, c_void_p, c_int, c_int]),
    "fmi2FreeInstance": (None, [c_void_p]),
    "fmi2SetupExperiment": (c_int, [c_void_p, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (c_int, [c_void_p]),
    "fmi2ExitInitializationMode": (c_int, [c_void_p]),
    "fmi2Terminate": (c_int, [c_void_p]),
    "fmi2Reset": (c_int, [c_void_p]),
    "fmi2GetReal": (c_int, [c_void_p, _vrp, c_size_t, _dp]),
    "fmi2GetInteger": (c_int, [c_void_p, _vrp, c_size_t, _ip]),
    "fmi2GetBoolean": (c_int, [c_void_p, _vrp, c_size_t, _ip]),
    "fmi2GetString": (c_int, [c_void_p, _vrp, c_size_t, _sp]),
    "fmi2SetReal": (c_int, [c_void_p, _vrp, c_size_t, _dp]),
    "fmi2SetInteger": (c_int, [c_void_p, _vrp, c_size_t, _ip]),
    "fmi2SetBoolean": (c_int, [c_void_p, _vrp, c_size_t, _ip]),
    "fmi2SetString": (c_int, [c_void_p, _vrp, c_size_t, _sp]),
    "fmi2GetFMUstate": (c_int, [c_void_p, POINTER(c_void_p)]),
    "fmi2SetFMUstate": (c_int, [c_void_p, c_void_p]),
    "fmi2FreeFMUstate": (c_int, [c_void_p, POINTER(c_void_p)]),
    "fmi2SerializedFMUstateSize": (c_int, [c_void_p, c_void_p, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (c_int, [c_void_p, c_void_p, c_void_p, c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [c_void_p, c_void_p, c_size_t, POINTER(c_void_p)]),
    "fmi2GetDirectionalDerivative": (c_int, [c_void_p, _vrp, c_size_t, _vrp, c_size_t, _dp, _dp]),
    "fmi2SetRealInputDerivatives": (c_int, [c_void_p, _vrp, c_size_t, _ip, _dp]),
    "fmi2GetRealOutputDerivatives": (c_int, [c_void_p, _vrp, c_size_t, _ip, _dp]),
    "fmi2DoStep": (c_int, [c_void_p, c_double, c_double, c_int]),
    "fmi2CancelStep": (c_int, [c_void_p]),
    "fmi2GetStatus": (c_int, [c_void_p, c_int, _ip]),
    "fmi2GetRealStatus": (c_int, [c_void_p, c_int, _dp]),
    "fmi2GetIntegerStatus": (c_int, [c_void_p, c_int, _ip]),
    "fmi2GetBooleanStatus": (c_int, [c_void_p, c_int, _ip]),
    "fmi2GetStringStatus": (c_int, [c_void_p, c_int, _sp]),
}

DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = 0, 1, 2, 3


def so_path(unzipdir):
    return str(pathlib.Path(unzipdir, "binaries", "linux64", "MotionCueing.so"))


class Lib:
    """The FMU's library through ctypes, with the C signatures of all 34 functions."""

    def __init__(self, path):
        self.dll = ctypes.CDLL(path)
        for name, (res, args) in SIGNATURES.items():
            f = getattr(self.dll, name)
            f.restype, f.argtypes = res, args
            setattr(self, name[4:], f)


def uints(xs):
    return (c_uint * len(xs))(*xs)


def doubles(xs):
    return (c_double * len(xs))(*xs)


def ints(xs):
    return (c_int * len(xs))(*xs)


class Raw:
    """One instance, called through `Lib`; `raw.DoStep(t, h, 0)` is `fmi2DoStep(c, t, h, 0)`."""

    def __init__(self, lib, guid, name="raw", logging=False, log=None, uri=None):
        self.lib, self.log = lib, log or Logged()
        self.c = lib.Instantiate(name.encode(), 1, guid.encode(), uri, byref(self.log.callbacks), 0, int(logging))
        assert self.c, self.log.text()

    def __getattr__(self, name):
        f = getattr(self.lib, name)
        return lambda *args: f(self.c, *args)

    def init(self, start=0.0, stop=None, integers=None, reals=None, booleans=None):
        assert self.SetupExperiment(0, 0.0, start, stop is not None, stop or 0.0) == OK
        assert self.EnterInitializationMode() == OK
        for k, v in (integers or {}).items():
            assert self.SetInteger(uints([k]), 1, ints([v])) == OK
        for k, v in (booleans or {}).items():
            assert self.SetBoolean(uints([k]), 1, ints([int(v)])) == OK
        for k, v in (reals or {}).items():
            assert self.SetReal(uints([k]), 1, doubles([v])) == OK
        assert self.ExitInitializationMode() == OK, self.log.text()
        return self

    def get_real(self, vrs):
        out = (c_double * len(vrs))()
        assert self.GetReal(uints(vrs), len(vrs), out) == OK, self.log.text()
        return list(out)

    def set_real(self, vrs, values):
        return self.SetReal(uints(vrs), len(vrs), doubles(values))

    def time(self):
        t = c_double()
        assert self.GetRealStatus(LAST_SUCCESSFUL_TIME, byref(t)) == OK
        return t.value

    def free(self):
        self.lib.FreeInstance(self.c)
        self.c = None


@pytest.fixture(scope="session")
def lib(unzipdir):
    return Lib(so_path(unzipdir))


@pytest.fixture(scope="session")
def io(model_description):
    md = model_description
    # The 8 head-motion inputs of 00-interface.xml (inputs(k) gives 8 values), not the vehicle
    # model's alternatives of 05-vehicle.xml.
    ins = [v.valueReference for v in md.modelVariables if v.causality == "input"][:8]
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    return ins, outs


def inputs(k):
    """Lively, deterministic vehicle inputs for step k (8 values)."""
    t = 1e-3 * k
    return [3 * math.sin(0.7 * t), -2 * math.cos(1.3 * t), 1.5 * math.sin(0.4 * t), 0.3 * math.sin(2.1 * t),
            -0.2 * math.cos(0.9 * t), 0.4 * math.sin(0.5 * t), 0.05 * math.sin(0.3 * t), -0.04 * math.cos(0.2 * t)]


def drive(raw, io, k0, n, h=1e-3):
    """n steps from the instance's time; the outputs after each step, as float bit patterns."""
    ins, outs = io
    rows = []
    for k in range(k0, k0 + n):
        assert raw.set_real(ins, inputs(k)) == OK
        assert raw.DoStep(raw.time(), h, 0) == OK, raw.log.text()
        rows.append(np.array(raw.get_real(outs)).view(np.uint64))
    return np.array(rows)


# ---------------------------------------------------------------------------------------
# B1, B2, B3, B4, B5: inquiry, instantiation, resources, callbacks, NULL components


def test_b2_instantiate_refuses_bad_arguments_with_null_and_a_message(lib, model_description):
    guid = model_description.guid.encode()
    cases = {
        "instanceName NULL": (None, 1, guid),
        'instanceName ""': (b"", 1, guid),
        "instanceName blank": (b" \t ", 1, guid),
        "GUID NULL": (b"a", 1, None),
        "GUID wrong": (b"a", 1, b"{00000000-0000-0000-0000-000000000000}"),
        # the GUID of the Reference FMU BouncingBall, another FMU altogether
        "GUID of another FMU": (b"a", 1, b"{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}"),
        "fmuType ModelExchange": (b"a", 0, guid),
        "fmuType 7": (b"a", 7, guid),
    }
    for what, (name, kind, g) in cases.items():
        log = Logged()
        assert lib.Instantiate(name, kind, g, None, byref(log.callbacks), 0, 0) is None, what
        assert log.messages and log.messages[-1][0] == ERROR, what
    assert lib.Instantiate(b"a", 1, guid, None, None, 0, 0) is None  # functions NULL
    log = Logged()
    log.callbacks.logger = type(log.callbacks.logger)()  # logger NULL
    assert lib.Instantiate(b"a", 1, guid, None, byref(log.callbacks), 0, 0) is None


def test_b3_every_form_of_resource_uri_is_accepted(lib, model_description, tmp_path):
    folder = tmp_path / "a b" / "résumé" / "resources"
    folder.mkdir(parents=True)
    decoded = str(folder)
    quoted = folder.as_uri()  # percent-encoded, as fmpy passes it
    cases = {
        quoted: decoded,
        "file:" + decoded: decoded,  # file:/a b/... with a raw space
        "file://localhost" + decoded: decoded,
        quoted + "/": decoded + "/",
        "file:///does/not/exist": "/does/not/exist",
        "http://example.org/resources": None,
        None: None,
    }
    for uri, path in cases.items():
        r = Raw(lib, model_description.guid, logging=True, uri=uri and uri.encode())
        text = r.log.text()
        if path is not None:
            assert f"resources at {path}" in text, (uri, text)
        elif uri is not None:
            assert "not a local file URI" in text, text
        r.init()
        assert r.DoStep(0.0, 1e-3, 0) == OK
        r.free()


def test_b4_the_callbacks_struct_is_copied(lib, model_description):
    log = Logged()
    c = lib.Instantiate(b"copy", 1, model_description.guid.encode(), None, byref(log.callbacks), 0, 0)
    assert c
    saved_logger = log.callbacks.logger  # keep the proxy's target alive
    ctypes.memset(byref(log.callbacks), 0, ctypes.sizeof(log.callbacks))
    assert lib.DoStep(c, 0.0, 1e-3, 0) == ERROR
    assert ILLEGAL in log.text()
    lib.FreeInstance(c)
    del saved_logger


def test_b5_null_components_are_errors_and_free_null_is_a_no_op(lib):
    lib.FreeInstance(None)
    for name, (res, args) in SIGNATURES.items():
        if args[:1] != [c_void_p] or name == "fmi2FreeInstance":
            continue
        rest = [0.0 if a is c_double else (0 if a in (c_int, c_size_t) else None) for a in args[1:]]
        assert getattr(lib.dll, name)(None, *rest) == ERROR, name
    assert lib.GetTypesPlatform() == b"default" and lib.GetVersion() == b"2.0"


# ---------------------------------------------------------------------------------------
# B6, B14, B15: start values, Reset, Terminate


def start_value_table(model_description):
    table = []
    for v in model_description.modelVariables:
        if v.causality in ("parameter", "input"):
            if v.type == "Real":
                table.append(("Real", v.valueReference, float(v.start)))
            elif v.type in ("Integer", "Enumeration"):
                table.append(("Integer", v.valueReference, int(v.start)))
            else:
                table.append(("Boolean", v.valueReference, int(v.start in ("true", True))))
    return table


def read_back(raw, table):
    got = []
    for kind, ref, _ in table:
        if kind == "Real":
            out = (c_double * 1)()
            assert raw.GetReal(uints([ref]), 1, out) == OK
        else:
            out = (c_int * 1)()
            assert getattr(raw, "Get" + kind)(uints([ref]), 1, out) == OK
        got.append(out[0])
    return got


def test_b6_b14_start_values_are_burned_in_exactly_and_reset_restores_them(lib, model_description):
    """Every parameter and input reads back its XML start value bit for bit in
    initialisation mode; after a run with other settings and fmi2Reset, again."""
    table = start_value_table(model_description)
    want = [x for _, _, x in table]
    r = Raw(lib, model_description.guid)
    assert r.SetupExperiment(0, 0.0, 0.0, 0, 0.0) == OK
    assert r.EnterInitializationMode() == OK
    assert read_back(r, table) == want
    assert r.SetInteger(uints([vr(model_description, "algorithm")]), 1, ints([1])) == OK
    assert r.set_real([vr(model_description, "tilt.rateLimit")], [0.2]) == OK
    assert r.ExitInitializationMode() == OK
    assert r.DoStep(0.0, 0.01, 0) == OK
    assert r.Reset() == OK
    assert r.SetupExperiment(0, 0.0, 0.0, 0, 0.0) == OK
    assert r.EnterInitializationMode() == OK
    assert read_back(r, table) == want
    r.free()


def test_b14_a_second_run_after_reset_is_bit_identical(lib, model_description, io):
    alg = vr(model_description, "algorithm")
    for algorithm in (1, 2, 3, 4):
        r = Raw(lib, model_description.guid).init(integers={alg: algorithm})
        first = drive(r, io, 0, 300, h=2e-3)
        assert r.Terminate() == OK
        assert r.Reset() == OK
        r.init(integers={alg: algorithm})
        assert np.array_equal(drive(r, io, 0, 300, h=2e-3), first), algorithm
        r.free()


def test_b15_values_stay_readable_after_terminate(lib, model_description, io):
    ins, outs = io
    r = Raw(lib, model_description.guid).init()
    drive(r, io, 0, 50)
    before, t = r.get_real(ins + outs), r.time()
    assert r.Terminate() == OK
    assert r.get_real(ins + outs) == before
    assert r.time() == t
    assert r.DoStep(t, 1e-3, 0) == ERROR and ILLEGAL in r.log.text()
    r.free()


# ---------------------------------------------------------------------------------------
# B7, B8: SetupExperiment and DoStep


def test_b7_setup_experiment_sets_start_and_stop(lib, model_description, io):
    g = model_description.guid
    r = Raw(lib, g).init(start=1.5, stop=2.0)
    assert r.time() == 1.5
    assert r.DoStep(0.0, 1e-3, 0) == ERROR, "the first step must start at startTime"
    r.free()
    r = Raw(lib, g).init(start=1.5, stop=2.0)
    assert r.DoStep(1.5, 0.25, 0) == OK
    assert r.DoStep(1.75, 0.25 + 1e-12, 0) == OK, "a master's rounding at stopTime is accepted"
    r.free()
    r = Raw(lib, g).init(start=1.5, stop=2.0)
    assert r.DoStep(1.5, 0.5 + 1e-3, 0) == ERROR
    assert "stopTime" in r.log.text()
    r.free()
    # stopTimeDefined = false: the stopTime argument means nothing.
    r = Raw(lib, g)
    assert r.SetupExperiment(0, 0.0, 0.0, 0, 0.5) == OK
    assert r.EnterInitializationMode() == OK and r.ExitInitializationMode() == OK
    assert r.DoStep(0.0, 3.0, 0) == OK
    r.free()
    # the tolerance is not used: any value, defined or not, gives the same run
    results = []
    for defined, tol in [(0, 0.0), (1, 1e-12), (1, 0.5)]:
        r = Raw(lib, g)
        assert r.SetupExperiment(defined, tol, 0.0, 0, 0.0) == OK
        assert r.EnterInitializationMode() == OK and r.ExitInitializationMode() == OK
        assert r.set_real(io[0][:1], [2.0]) == OK
        assert r.DoStep(0.0, 0.1, 0) == OK
        results.append(r.get_real(io[1]))
        r.free()
    assert results[0] == results[1] == results[2]
    for start, stop in [(math.nan, 1.0), (0.0, -1.0), (math.inf, 1.0), (0.0, math.nan)]:
        r = Raw(lib, g)
        assert r.SetupExperiment(0, 0.0, start, 1, stop) == ERROR, (start, stop)
        r.free()


def test_b8_do_step_time_and_step_checks(lib, model_description):
    g = model_description.guid
    r = Raw(lib, g).init()
    assert r.DoStep(1e-12, 1e-3, 0) == OK, "1e-12 off is the master's rounding"
    assert r.time() == 1e-12 + 1e-3, "the FMU's time is the master's point plus its step"
    r.free()
    bad = [(1e-3, 1e-3), (0.0, 0.0), (0.0, -1e-3), (0.0, math.nan), (math.nan, 1e-3), (0.0, math.inf),
           (0.0, 1e300), (0.0, 1e9)]
    for t, h in bad:
        r = Raw(lib, g).init()
        assert r.DoStep(t, h, 0) == ERROR, (t, h)
        assert r.log.messages and r.log.messages[-1][0] == ERROR
        r.free()


def test_b8_varying_steps_from_a_microsecond_to_a_second(lib, model_description, io):
    ins, outs = io
    r = Raw(lib, model_description.guid).init()
    rng = np.random.default_rng(8)
    t = 0.0
    for k, h in enumerate(10 ** rng.uniform(-6, 0, 400)):
        assert r.set_real(ins, inputs(k)) == OK
        assert r.DoStep(t, float(h), 0) == OK
        t += float(h)
        assert abs(r.time() - t) <= 1e-9 * max(1.0, t)
        assert all(map(math.isfinite, r.get_real(outs)))
    r.free()


# ---------------------------------------------------------------------------------------
# B9, B10: Get and Set arguments


def test_b9_get_and_set_arguments(lib, model_description):
    md = model_description
    r = Raw(lib, md.guid).init()
    for f in ("GetReal", "GetInteger", "GetBoolean", "GetString", "SetReal", "SetInteger", "SetBoolean", "SetString"):
        assert getattr(r, f)(None, 0, None) == OK, f
    assert r.GetReal(None, 1, None) == ERROR and "NULL" in r.log.text()
    r.free()
    n = {"Real": 0, "Integer": 0, "Boolean": 0, "String": 0}
    for v in md.modelVariables:
        n["Integer" if v.type == "Enumeration" else v.type] += 1
    unknown = [("GetReal", n["Real"], c_double), ("GetInteger", n["Integer"], c_int),
               ("GetBoolean", n["Boolean"], c_int), ("GetString", n["String"], c_char_p),
               ("SetReal", n["Real"] + 7, c_double), ("SetInteger", 1 << 30, c_int),
               ("SetBoolean", 4294967295, c_int), ("SetString", n["String"], c_char_p)]
    for f, ref, ty in unknown:
        r = Raw(lib, md.guid).init()
        assert getattr(r, f)(uints([ref]), 1, (ty * 1)()) == ERROR, f
        assert "unknown value reference" in r.log.text(), f
        r.free()
    # no constants and no independent variable to refuse
    assert {v.variability for v in md.modelVariables} <= {"fixed", "tunable", "discrete", "continuous"}
    assert all(v.causality != "independent" for v in md.modelVariables)
    # the String parameter: fmi2SetString copies the input (the caller's buffer is reused at
    # once), fmi2GetString's buffer outlives the call
    strings = [v for v in md.modelVariables if v.type == "String"]
    assert [v.name for v in strings] == ["mpc.preview.file"]
    r = Raw(lib, md.guid)
    assert r.SetupExperiment(0, 0.0, 0.0, 0, 0.0) == OK and r.EnterInitializationMode() == OK
    sv = uints([strings[0].valueReference])
    buf = ctypes.create_string_buffer(b"/first/path.csv")
    assert r.SetString(sv, 1, (c_char_p * 1)(ctypes.addressof(buf))) == OK
    buf.value = b"/overwritten"
    out = (c_char_p * 1)()
    assert r.GetString(sv, 1, out) == OK
    assert r.GetReal(uints([0]), 1, doubles([0.0])) == OK  # another call between
    assert out[0] == b"/first/path.csv"
    assert r.SetString(sv, 1, (c_char_p * 1)()) == ERROR and "mpc.preview.file refused: the value is NULL" in r.log.text()
    r.free()
    r = Raw(lib, md.guid)
    assert r.SetString(sv, 1, (c_char_p * 1)(b"\xff\xfe")) == ERROR and "not UTF-8" in r.log.text()
    r.free()
    # fixed parameters: settable before initialisation ends, not after
    fixed = [v for v in md.modelVariables if v.causality == "parameter" and v.variability == "fixed"]
    for v in fixed:
        r = Raw(lib, md.guid).init()
        setter = {"Real": r.SetReal, "Boolean": r.SetBoolean, "String": r.SetString}.get(v.type, r.SetInteger)
        arr = {"Real": lambda: doubles([float(v.start)]),
               "String": lambda: (c_char_p * 1)(b"x.csv")}.get(v.type, lambda: ints([0]))()
        assert setter(uints([v.valueReference]), 1, arr) == ERROR, v.name
        assert "fixed parameter" in r.log.text(), v.name
        r.free()
    # tunable parameters are accepted after initialisation; outputs never
    r = Raw(lib, md.guid).init()
    assert r.set_real([vr(md, "tilt.rateLimit")], [0.1]) == OK
    assert r.set_real([vr(md, "platform.surge")], [0.0]) == ERROR and "output" in r.log.text()
    r.free()
    # bad values: inputs keep the last good value with a warning, parameters are errors
    r = Raw(lib, md.guid).init()
    ax = vr(md, "vehicle.acceleration.x")
    assert r.set_real([ax], [1.0]) == OK
    for bad in (math.nan, math.inf, -math.inf, 201.0):
        assert r.set_real([ax], [bad]) == WARNING
        assert r.get_real([ax]) == [1.0]
    assert r.set_real([vr(md, "tilt.rateLimit")], [math.nan]) == ERROR
    r.free()


def test_b10_get_after_set_without_a_step_gives_the_pre_step_outputs(lib, model_description, io):
    ins, outs = io
    r = Raw(lib, model_description.guid).init()
    drive(r, io, 0, 20)
    before = r.get_real(outs)
    assert r.set_real(ins, [5.0] * 3 + [0.5] * 5) == OK
    assert r.get_real(outs) == before
    assert r.get_real(ins) == [5.0] * 3 + [0.5] * 5
    r.free()


# ---------------------------------------------------------------------------------------
# B11: SetDebugLogging


def session(r, model_description, io):
    """A run that makes the FMU log in every way it can."""
    ins, _ = io
    r.init()
    drive(r, io, 0, 5)
    assert r.set_real(ins[:1], [math.nan]) == WARNING
    assert r.GetStatus(DO_STEP_STATUS, byref(c_int())) == DISCARD
    st = c_void_p()
    assert r.GetFMUstate(byref(st)) == OK
    assert r.SetFMUstate(st) == OK
    assert r.FreeFMUstate(byref(st)) == OK
    assert r.CancelStep() == ERROR
    assert r.Reset() == OK


def test_b11_nothing_but_warnings_and_errors_while_logging_is_off(lib, model_description, io):
    r = Raw(lib, model_description.guid, logging=False)
    session(r, model_description, io)
    statuses = {s for s, _, _ in r.log.messages}
    assert statuses == {WARNING, ERROR}, r.log.messages
    r.free()
    r = Raw(lib, model_description.guid, logging=False)
    assert r.SetDebugLogging(1, 0, None) == OK  # nCategories = 0: all on
    session(r, model_description, io)
    assert {s for s, _, _ in r.log.messages} == {OK, WARNING, DISCARD, ERROR}
    assert r.SetDebugLogging(0, 0, None) == OK  # all off again (this call itself is still logged)
    n = len(r.log.messages)
    session(r, model_description, io)
    assert {s for s, _, _ in r.log.messages[n:]} == {WARNING, ERROR}
    r.free()


def test_b11_categories_are_checked_and_every_message_has_a_declared_one(lib, model_description, io):
    declared = {c.name for c in model_description.logCategories} if model_description.logCategories else set()
    assert {"logEvents", "logStatusError", "logFmiCalls", "logAll"} <= declared
    r = Raw(lib, model_description.guid, logging=True)
    cats = (c_char_p * 2)(b"logEvents", b"logFmiCalls")
    assert r.SetDebugLogging(1, 2, cats) == OK
    session(r, model_description, io)
    used = {c for _, c, _ in r.log.messages}
    assert used <= declared and {"logEvents", "logFmiCalls", "logStatusError"} <= used, used
    assert r.SetDebugLogging(1, 1, (c_char_p * 1)(b"noSuchCategory")) == ERROR
    assert "noSuchCategory" in r.log.text()
    assert r.Reset() == OK
    assert r.SetDebugLogging(1, 3, None) == ERROR, "categories NULL with nCategories > 0"
    r.free()


def test_b11_user_text_reaches_the_logger_verbatim(lib, model_description):
    log = Logged()
    weird = b"{%s%n%x%%}"
    assert lib.Instantiate(b"%n%s", 1, weird, None, byref(log.callbacks), 0, 0) is None
    assert weird.decode() in log.text()
    r = Raw(lib, model_description.guid, name="%s%n%d")
    assert r.SetDebugLogging(1, 1, (c_char_p * 1)(b"100% %s %n ok")) == ERROR
    assert "100% %s %n ok" in r.log.text()
    r.free()


# ---------------------------------------------------------------------------------------
# B12, B13: status inquiries and the functions not offered


def test_b12_status_kinds(lib, model_description):
    r = Raw(lib, model_description.guid).init(start=0.25)
    assert r.DoStep(0.25, 0.5, 0) == OK
    s, x, i, b, p = c_int(), c_double(), c_int(), c_int(-1), c_char_p()
    assert r.GetStatus(DO_STEP_STATUS, byref(s)) == DISCARD
    assert r.GetStatus(PENDING_STATUS, byref(s)) == DISCARD
    assert r.GetRealStatus(LAST_SUCCESSFUL_TIME, byref(x)) == OK and x.value == 0.75
    assert r.GetBooleanStatus(TERMINATED, byref(b)) == OK and b.value == 0
    assert r.GetIntegerStatus(DO_STEP_STATUS, byref(i)) == DISCARD
    assert r.GetStringStatus(PENDING_STATUS, byref(p)) == DISCARD
    assert r.GetRealStatus(DO_STEP_STATUS, byref(x)) == DISCARD
    for kind in (4, -1, 1 << 20):
        r2 = Raw(lib, model_description.guid).init()
        assert r2.GetStatus(kind, byref(s)) == ERROR and "fmi2StatusKind" in r2.log.text()
        r2.free()
    assert r.GetStatus(0, None) == ERROR
    r.free()


def test_b13_functions_not_offered_say_why(lib, model_description):
    ref = uints([0])
    calls = {
        "CancelStep": (lambda r: r.CancelStep(), ILLEGAL),  # allowed in stepInProgress only
        "SetRealInputDerivatives": (lambda r: r.SetRealInputDerivatives(ref, 1, ints([1]), doubles([0.0])),
                                    "canInterpolateInputs"),
        "GetRealOutputDerivatives": (lambda r: r.GetRealOutputDerivatives(uints([11]), 1, ints([1]), doubles([0])),
                                     "maxOutputDerivativeOrder"),
        "GetDirectionalDerivative": (lambda r: r.GetDirectionalDerivative(uints([11]), 1, ref, 1, doubles([1]),
                                                                          doubles([0])),
                                     "providesDirectionalDerivative"),
    }
    for name, (call, why) in calls.items():
        r = Raw(lib, model_description.guid).init()
        status = call(r)
        assert status == ERROR and why in r.log.text(), name
        r.free()


# ---------------------------------------------------------------------------------------
# C1, C2: the state machine, table-driven

STATES = ["instantiated", "initializationMode", "stepComplete", "terminated", "error"]
I, N, S, T, E = STATES
EVERY = set(STATES)

#: FMI 2.0.4 §4.2.4, transcribed independently of src/fmi2/state.rs: where each function
#: is allowed (stepInProgress, stepFailed, stepCanceled are never reached: DoStep is
#: synchronous), and the status a valid call gives there.
TABLE = {
    "SetDebugLogging": (EVERY, OK),
    "SetupExperiment": ({I}, OK),
    "EnterInitializationMode": ({I}, OK),
    "ExitInitializationMode": ({N}, OK),
    "Terminate": ({S}, OK),
    "Reset": (EVERY, OK),
    "GetReal": ({N, S, T, E}, OK),
    "GetInteger": ({N, S, T, E}, OK),
    "GetBoolean": ({N, S, T, E}, OK),
    "GetString": ({N, S, T, E}, OK),
    "SetReal": ({I, N, S}, OK),
    "SetInteger": ({I, N, S}, OK),
    # the only Boolean parameters are fixed: after initialisation that is an Error (B9)
    "SetBoolean": ({I, N, S}, {I: OK, N: OK, S: ERROR}),
    "SetString": ({I, N, S}, OK),
    "GetFMUstate": (EVERY, OK),
    "SetFMUstate": (EVERY, OK),
    "FreeFMUstate": (EVERY, OK),
    "SerializedFMUstateSize": (EVERY, OK),
    "SerializeFMUstate": (EVERY, OK),
    "DeSerializeFMUstate": (EVERY, OK),
    "GetDirectionalDerivative": ({N, S, T, E}, ERROR),  # not offered
    "SetRealInputDerivatives": ({I, N, S}, ERROR),  # not offered
    "GetRealOutputDerivatives": ({S, T, E}, ERROR),  # not offered
    "DoStep": ({S}, OK),
    "CancelStep": (set(), ERROR),
    "GetStatus": ({S, T}, DISCARD),
    "GetRealStatus": ({S, T}, OK),
    "GetIntegerStatus": ({S, T}, DISCARD),
    "GetBooleanStatus": ({S, T}, OK),
    "GetStringStatus": ({S, T}, DISCARD),
}


def reach(lib, md, state):
    r = Raw(lib, md.guid)
    if state == I:
        return r
    assert r.SetupExperiment(0, 0.0, 0.0, 0, 0.0) == OK and r.EnterInitializationMode() == OK
    if state == N:
        return r
    assert r.ExitInitializationMode() == OK and r.DoStep(0.0, 1e-3, 0) == OK
    if state == T:
        assert r.Terminate() == OK
    if state == E:
        assert r.DoStep(r.time(), -1.0, 0) == ERROR
    return r


def valid_call(r, name, md):
    """`name` called on r with arguments that are right in every state."""
    real_vr = uints([vr(md, "vehicle.acceleration.x")])
    int_vr = uints([vr(md, "classical.scaling.specificForce.shape")])
    bool_vr = uints([vr(md, "fd301.enabled")])
    st = c_void_p()
    if name in ("SetFMUstate", "FreeFMUstate", "SerializedFMUstateSize", "SerializeFMUstate",
                "DeSerializeFMUstate"):
        assert r.GetFMUstate(byref(st)) == OK
    if name == "DeSerializeFMUstate":
        size = c_size_t()
        assert r.SerializedFMUstateSize(st, byref(size)) == OK
        buf = ctypes.create_string_buffer(size.value)
        assert r.SerializeFMUstate(st, buf, size.value) == OK
    return {
        "SetDebugLogging": lambda: r.SetDebugLogging(1, 1, (c_char_p * 1)(b"logEvents")),
        "SetupExperiment": lambda: r.SetupExperiment(0, 0.0, 0.0, 0, 0.0),
        "EnterInitializationMode": lambda: r.EnterInitializationMode(),
        "ExitInitializationMode": lambda: r.ExitInitializationMode(),
        "Terminate": lambda: r.Terminate(),
        "Reset": lambda: r.Reset(),
        "GetReal": lambda: r.GetReal(real_vr, 1, doubles([0])),
        "GetInteger": lambda: r.GetInteger(int_vr, 1, ints([0])),
        "GetBoolean": lambda: r.GetBoolean(bool_vr, 1, ints([0])),
        "GetString": lambda: r.GetString(None, 0, None),
        "SetReal": lambda: r.SetReal(real_vr, 1, doubles([1.0])),
        "SetInteger": lambda: r.SetInteger(int_vr, 1, ints([2])),
        "SetBoolean": lambda: r.SetBoolean(bool_vr, 1, ints([0])),
        "SetString": lambda: r.SetString(None, 0, None),
        "GetFMUstate": lambda: r.GetFMUstate(byref(st)),
        "SetFMUstate": lambda: r.SetFMUstate(st),
        "FreeFMUstate": lambda: r.FreeFMUstate(byref(st)),
        "SerializedFMUstateSize": lambda: r.SerializedFMUstateSize(st, byref(c_size_t())),
        "SerializeFMUstate": lambda: r.SerializeFMUstate(st, ctypes.create_string_buffer(1 << 16), 1 << 16),
        "DeSerializeFMUstate": lambda: r.DeSerializeFMUstate(buf, len(buf), byref(c_void_p())),
        "GetDirectionalDerivative": lambda: r.GetDirectionalDerivative(uints([11]), 1, real_vr, 1, doubles([1]),
                                                                       doubles([0])),
        "SetRealInputDerivatives": lambda: r.SetRealInputDerivatives(real_vr, 1, ints([1]), doubles([0.0])),
        "GetRealOutputDerivatives": lambda: r.GetRealOutputDerivatives(uints([11]), 1, ints([1]), doubles([0])),
        "DoStep": lambda: r.DoStep(1e-3, 1e-3, 0),  # reach() leaves stepComplete at t = 1 ms
        "CancelStep": lambda: r.CancelStep(),
        "GetStatus": lambda: r.GetStatus(DO_STEP_STATUS, byref(c_int())),
        "GetRealStatus": lambda: r.GetRealStatus(LAST_SUCCESSFUL_TIME, byref(c_double())),
        "GetIntegerStatus": lambda: r.GetIntegerStatus(DO_STEP_STATUS, byref(c_int())),
        "GetBooleanStatus": lambda: r.GetBooleanStatus(TERMINATED, byref(c_int())),
        "GetStringStatus": lambda: r.GetStringStatus(DO_STEP_STATUS, byref(c_char_p())),
    }[name]()


@pytest.mark.parametrize("state", STATES)
def test_c1_every_function_in_every_state(lib, model_description, state):
    assert len(TABLE) + 4 == 34  # + GetTypesPlatform, GetVersion, Instantiate, FreeInstance
    for name, (allowed, expect) in TABLE.items():
        r = reach(lib, model_description, state)
        assert lib.GetTypesPlatform() == b"default" and lib.GetVersion() == b"2.0"  # B1
        n = len(r.log.messages)
        status = valid_call(r, name, model_description)
        new = "\n".join(m for _, _, m in r.log.messages[n:])
        if state in allowed:
            want = expect[state] if isinstance(expect, dict) else expect
            assert status == want, (name, state, new)
            assert ILLEGAL not in new, (name, state, new)
        else:
            assert status == ERROR, (name, state)
            assert ILLEGAL in new and f"fmi2{name}" in new, (name, state, new)
        r.free()  # C2: freeing is allowed in every state, the error state included


def test_c2_after_an_error_only_the_error_column_works_and_recovery(lib, model_description, io):
    """Terminate after an error is refused; Reset and SetFMUstate each recover."""
    r = Raw(lib, model_description.guid).init()
    drive(r, io, 0, 30)
    st = c_void_p()
    assert r.GetFMUstate(byref(st)) == OK
    expected = drive(r, io, 30, 40)
    assert r.SetFMUstate(st) == OK
    t = r.time()
    assert r.DoStep(t, math.nan, 0) == ERROR
    assert r.Terminate() == ERROR and r.DoStep(t, 1e-3, 0) == ERROR
    assert r.SetFMUstate(st) == OK  # recovery by an FMU state
    assert np.array_equal(drive(r, io, 30, 40), expected)
    assert r.DoStep(0.0, 1e-3, 0) == ERROR  # wrong time
    assert r.Reset() == OK  # recovery by Reset
    r.init()
    fresh = Raw(lib, model_description.guid).init()
    assert np.array_equal(drive(r, io, 0, 5), drive(fresh, io, 0, 5))
    fresh.free()
    assert r.FreeFMUstate(byref(st)) == OK and st.value is None
    r.free()


def test_c5_two_instances_with_different_parameters_do_not_interfere(lib, model_description, io):
    alg = vr(model_description, "algorithm")
    alone = []
    for algorithm in (1, 3):
        r = Raw(lib, model_description.guid).init(integers={alg: algorithm})
        alone.append(drive(r, io, 0, 200))
        r.free()
    a = Raw(lib, model_description.guid).init(integers={alg: 1})
    b = Raw(lib, model_description.guid).init(integers={alg: 3})
    rows_a, rows_b = [], []
    for k in range(0, 200, 10):  # interleaved, ten steps each
        rows_a.append(drive(a, io, k, 10))
        rows_b.append(drive(b, io, k, 10))
    assert np.array_equal(np.vstack(rows_a), alone[0]) and np.array_equal(np.vstack(rows_b), alone[1])
    assert not np.array_equal(alone[0], alone[1])
    a.free()
    b.free()


def test_c7_inputs_reach_no_output_within_the_step_and_each_one_after_it(lib, model_description, io):
    """Every output declares dependencies="" (no direct feedthrough): perturbing any input
    leaves every output unchanged at the same communication point; after the step, each
    input changes some output (it is used)."""
    import xml.etree.ElementTree as ET

    root = ET.parse(pathlib.Path(lib.dll._name).parents[2] / "modelDescription.xml").getroot()
    assert all(u.get("dependencies") == "" for u in root.find("ModelStructure/Outputs"))
    ins, outs = io
    r = Raw(lib, model_description.guid).init()
    drive(r, io, 0, 100)
    base = inputs(100)
    st = c_void_p()
    assert r.GetFMUstate(byref(st)) == OK
    assert r.set_real(ins, base) == OK
    assert r.DoStep(r.time(), 1e-3, 0) == OK
    reference = r.get_real(outs)
    for i in range(len(ins)):
        assert r.SetFMUstate(st) == OK
        before = r.get_real(outs)
        u = list(base)
        u[i] += 0.5
        assert r.set_real(ins, u) == OK
        assert r.get_real(outs) == before, f"input {i} reaches an output within the step"
        assert r.DoStep(r.time(), 1e-3, 0) == OK
        assert r.get_real(outs) != reference, f"input {i} changes no output"
    r.free()


# ---------------------------------------------------------------------------------------
# The C host: 10^6 steps, 10 000 cycles, threads, valgrind


@pytest.fixture(scope="session")
def host(tmp_path_factory, unzipdir, model_description, io):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler (cc) on this machine")
    exe = tmp_path_factory.mktemp("host") / "host"
    subprocess.run([cc, "-std=c11", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic", "-o", str(exe),
                    str(ROOT / "tests" / "c" / "host.c"), "-ldl", "-lpthread", "-lm"], check=True)
    ins, outs = io
    args = [so_path(unzipdir), model_description.guid, ",".join(map(str, ins)), ",".join(map(str, outs)),
            str(vr(model_description, "algorithm"))]

    def run(*command, wrapper=(), timeout=600):
        p = subprocess.run([*wrapper, str(exe), *args, *map(str, command)], capture_output=True, text=True,
                           timeout=timeout)
        assert p.returncode == 0, f"host {command}: exit {p.returncode}\n{p.stdout}\n{p.stderr[-4000:]}"
        values = dict(line.split(" ", 1) for line in p.stdout.splitlines() if " " in line)
        return values, p

    return run


def test_b8_c6_a_million_steps_keep_the_masters_time_and_memory_flat(host):
    v, _ = host("steps", 1_000_000, 1e-3)
    assert float(v["max_time_difference"]) <= 1e-9
    assert float(v["fmu_time"]) == float(v["master_time"])
    assert abs(float(v["master_time"]) - 1000.0) < 1e-6
    assert v["early_fds"] == v["late_fds"] and v["early_maps"] == v["late_maps"]
    assert int(v["late_rss_kb"]) - int(v["early_rss_kb"]) < 512
    assert int(v["late_heap_bytes"]) == int(v["early_heap_bytes"]), "the step allocates nothing it keeps"
    assert v["log_messages"] == "0"


def test_c6_ten_thousand_instances_leak_nothing(host):
    v, _ = host("cycles", 10_000)
    assert v["early_fds"] == v["late_fds"] and v["early_maps"] == v["late_maps"]
    # flat: an instance with its pipeline and states is over 10 kB, 9 000 of them 90 MB
    assert int(v["late_rss_kb"]) - int(v["early_rss_kb"]) < 1024
    assert int(v["late_heap_bytes"]) - int(v["early_heap_bytes"]) < 256 * 1024


def test_c5_eight_threads_match_the_serial_runs_and_an_instance_moves_between_threads(host):
    v, _ = host("threads")
    assert v["parallel_equal_serial"] == "8/8"
    assert v["runs_distinct"] == "1"
    a, b, c = v["handoff_threads"].split()
    assert len({a, b, c}) == 3
    assert v["handoff_equal"] == "1"


def valgrind():
    return shutil.which("valgrind")


@pytest.mark.skipif(valgrind() is None, reason="valgrind is not installed")
def test_c6_valgrind_memcheck_finds_no_error_and_no_leak(host):
    """Skipped cleanly where valgrind is absent."""
    vg = [valgrind(), "--error-exitcode=99", "--leak-check=full", "--errors-for-leak-kinds=definite,indirect",
          "--show-leak-kinds=definite,indirect"]
    v, p = host("tour", wrapper=vg)
    assert v["tour_ok"] == "1"
    assert "ERROR SUMMARY: 0 errors" in p.stderr
    # What is still allocated at exit does not depend on how many instances came and went.
    in_use = []
    for n in (20, 60):
        _, p = host("cycles", n, wrapper=vg)
        in_use.append(re.search(r"in use at exit: ([\d,]+) bytes in ([\d,]+) blocks", p.stderr).groups())
    assert in_use[0] == in_use[1], in_use


def test_c6_load_use_unload_and_reload_the_library_a_hundred_times(unzipdir, model_description, tmp_path):
    from fmpy.fmi2 import FMU2Slave

    # A copy of its own, so that no other handle (the `lib` fixture's) keeps the library loaded.
    unzipdir = shutil.copytree(unzipdir, tmp_path / "fmu")
    so = so_path(unzipdir)

    def usage():
        rss = int(pathlib.Path("/proc/self/statm").read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024
        return rss, len(os.listdir("/proc/self/fd")), len(pathlib.Path("/proc/self/maps").read_text().splitlines())

    ax = vr(model_description, "vehicle.acceleration.x")
    surge = vr(model_description, "platform.surge")
    results, marks, mapped = [], [], []
    for i in range(100):
        s = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir, modelIdentifier="MotionCueing",
                      instanceName=f"reload{i}")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.setReal([ax], [2.0])
        for k in range(50):
            s.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
        results.append(s.getReal([surge])[0])
        s.terminate()
        s.freeInstance()
        s.freeLibrary()
        if i in (9, 99):
            marks.append(usage())
        mapped.append(so in pathlib.Path("/proc/self/maps").read_text())
    assert len(set(results)) == 1 and results[0] != 0.0
    # Each reload is real: the FMU starts no thread and registers no thread-local destructor,
    # so dlclose unmaps it (docs/fmi-conformance.md §5.5).
    assert not any(mapped)
    (rss0, fds0, maps0), (rss1, fds1, maps1) = marks
    assert fds1 == fds0 and maps1 <= maps0 + 2, marks
    assert rss1 - rss0 < 4096, marks


# ---------------------------------------------------------------------------------------
# Binary hygiene: the C runtime only, and the glibc baseline of the README

C_RUNTIME = re.compile(r"^(linux-vdso\.so\.1|libc\.so\.6|libm\.so\.6|libgcc_s\.so\.1|ld-linux-x86-64\.so\.2|"
                       r"/lib64/ld-linux-x86-64\.so\.2|libpthread\.so\.0|libdl\.so\.2|librt\.so\.1)$")


def test_a7_links_only_the_c_runtime(unzipdir):
    out = subprocess.run(["ldd", so_path(unzipdir)], capture_output=True, text=True, check=True).stdout
    libs = [line.split()[0] for line in out.splitlines() if line.strip()]
    assert libs and all(C_RUNTIME.match(x) for x in libs), libs
    dyn = subprocess.run(["readelf", "-d", so_path(unzipdir)], capture_output=True, text=True, check=True).stdout
    runpath = re.findall(r"\((?:RUNPATH|RPATH)\).*\[(.*)\]", dyn)
    assert runpath in ([], ["$ORIGIN"]), runpath


def glibc_versions(path):
    out = subprocess.run(["objdump", "-T", path], capture_output=True, text=True, check=True).stdout
    return sorted({tuple(map(int, m)) for m in re.findall(r"GLIBC_(\d+)\.(\d+)(?:\.\d+)?", out)})


def test_a7_glibc_symbol_versions_stay_within_the_readme_baseline(unzipdir):
    """The every-platform FMU (`cargo xtask fmu --all-platforms`, linked against glibc 2.17 by
    zig) promises the README's baseline; a native `cargo xtask fmu` links against this
    machine's glibc and promises the README's native line."""
    readme = (ROOT / "README.md").read_text()
    release = re.search(r"glibc baseline:\s+`GLIBC_(\d+)\.(\d+)`", readme)
    native = re.search(r"native build:\s+`GLIBC_(\d+)\.(\d+)`", readme)
    assert release and native, "README.md states: glibc baseline: `GLIBC_x.y` ... native build: `GLIBC_x.y`"
    every_platform = pathlib.Path(unzipdir, "binaries", "win64").exists()
    m = release if every_platform else native
    baseline = (int(m[1]), int(m[2]))
    versions = glibc_versions(so_path(unzipdir))
    assert versions and versions[-1] <= baseline, f"needs GLIBC_{versions[-1]}, the README promises {baseline}"


def test_a6_exports_exactly_the_34_names(unzipdir):
    out = subprocess.run(["nm", "-D", "--defined-only", so_path(unzipdir)], capture_output=True, text=True,
                         check=True).stdout
    names = sorted(line.split()[2] for line in out.splitlines() if len(line.split()) == 3)
    # The one library serves both FMUs: the FMI 2.0 functions, and the FMI 3.0 ones (test_fmi3.py).
    fmi2 = [n for n in names if not n.startswith("fmi3")]
    assert fmi2 == sorted(SIGNATURES), set(fmi2) ^ set(SIGNATURES)


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))
