"""FMU state through the packed FMU (docs/fmi-conformance.md §6b D): get, set, free, serialise.

The serialised form (src/instance/serialized.rs) is: magic `MCueFMUs`, format version (u32, 2),
the first 64 bits of the GUID (u64), payload length (u64), payload, CRC-32 of all that (zlib's crc32).
"""

import zlib
from ctypes import byref, c_size_t, c_void_p, create_string_buffer

import fmpy
import numpy as np
import pytest
import scenarios
from conftest import slave, vr
from test_robustness import ERROR, OK, Raw, drive, io, lib  # noqa: F401 (fixtures)

HEADER, TRAILER = 28, 4


def get_state(r, reuse=None):
    st = reuse if reuse is not None else c_void_p()
    assert r.GetFMUstate(byref(st)) == OK, r.log.text()
    return st


def serialise(r, st):
    size = c_size_t()
    assert r.SerializedFMUstateSize(st, byref(size)) == OK
    buf = create_string_buffer(size.value)
    assert r.SerializeFMUstate(st, buf, size.value) == OK
    return buf.raw


def deserialise(r, blob):
    st = c_void_p()
    status = r.DeSerializeFMUstate(blob, len(blob), byref(st))
    return status, st


def guid_id(guid):
    """The build identifier of the header: the first 64 bits of the GUID."""
    return int(guid.strip("{}").replace("-", "")[:16], 16)


def reseal(blob):
    """The blob with its CRC-32 made valid again."""
    body = blob[:-TRAILER]
    return body + zlib.crc32(body).to_bytes(4, "little")


#: (algorithm, fd301.enabled): every algorithm of the generated enumeration, on the 6-DOF platform
#: and on the FD301.
CONFIGURATIONS = [(a, fd301) for a in scenarios.ALGORITHMS.values() for fd301 in (False, True)]


def ready(lib, md, algorithm, fd301, name="raw"):  # noqa: F811
    return Raw(lib, md.guid, name=name).init(integers={vr(md, "algorithm"): algorithm},
                                             booleans={vr(md, "fd301.enabled"): fd301})


@pytest.mark.parametrize("algorithm, fd301", CONFIGURATIONS)
def test_d1_get_step_set_step_is_bit_identical(lib, model_description, io, algorithm, fd301):  # noqa: F811
    r = ready(lib, model_description, algorithm, fd301)
    drive(r, io, 0, 200)
    st = get_state(r)
    first = drive(r, io, 200, 150)
    assert r.SetFMUstate(st) == OK
    assert np.array_equal(drive(r, io, 200, 150), first)
    # again: the state survives being set
    assert r.SetFMUstate(st) == OK
    assert np.array_equal(drive(r, io, 200, 150), first)
    # Get with *state != NULL reuses the allocation
    address = st.value
    assert get_state(r, reuse=st).value == address
    assert r.FreeFMUstate(byref(st)) == OK and st.value is None  # Free writes NULL
    assert r.FreeFMUstate(byref(st)) == OK  # Free(NULL) is ignored
    assert r.FreeFMUstate(None) == ERROR  # a NULL fmi2FMUstate* is not
    r.free()


def test_d1_a_stale_or_foreign_state_is_refused_without_a_crash(lib, model_description):  # noqa: F811
    a = Raw(lib, model_description.guid).init()
    b = Raw(lib, model_description.guid).init()
    st = get_state(a)
    assert b.SetFMUstate(st) == ERROR and "not one of this instance's" in b.log.text()
    assert a.FreeFMUstate(byref(c_void_p(st.value))) == OK
    assert a.SetFMUstate(st) == ERROR  # freed
    assert a.SetFMUstate(c_void_p(12345)) == ERROR  # never a state
    left = get_state(b)  # left for FreeInstance to free
    assert left.value
    a.free()
    b.free()


@pytest.mark.parametrize("algorithm, fd301", CONFIGURATIONS)
def test_d2_a_serialised_state_continues_identically_in_a_fresh_instance(lib, model_description, io,  # noqa: F811
                                                                         algorithm, fd301):
    md = model_description
    r = ready(lib, md, algorithm, fd301)
    drive(r, io, 0, 250)
    st = get_state(r)
    blob = serialise(r, st)
    size = c_size_t()
    assert r.SerializedFMUstateSize(st, byref(size)) == OK and size.value == len(blob)
    assert blob[:8] == b"MCueFMUs"
    assert int.from_bytes(blob[20:28], "little") == len(blob) - HEADER - TRAILER
    assert zlib.crc32(blob[:-TRAILER]) == int.from_bytes(blob[-TRAILER:], "little")
    # too small a buffer is refused; a larger one receives the same bytes
    small = create_string_buffer(len(blob) - 1)
    assert r.SerializeFMUstate(st, small, len(blob) - 1) == ERROR
    assert r.SetFMUstate(st) == OK
    big = create_string_buffer(len(blob) + 100)
    assert r.SerializeFMUstate(st, big, len(big)) == OK and big.raw[: len(blob)] == blob
    original = drive(r, io, 250, 150)
    # a fresh instance, still instantiated, with its own (default) settings
    fresh = Raw(lib, md.guid, name="fresh")
    status, st2 = deserialise(fresh, blob)
    assert status == OK, fresh.log.text()
    assert fresh.SetFMUstate(st2) == OK
    assert np.array_equal(drive(fresh, io, 250, 150), original)
    r.free()
    fresh.free()


def test_d3_every_flipped_byte_truncation_and_foreign_blob_is_refused(lib, model_description, io):  # noqa: F811
    md = model_description
    r = Raw(lib, md.guid).init()
    drive(r, io, 0, 20)
    good = get_state(r)
    blob = serialise(r, good)
    target = Raw(lib, md.guid)
    refused = 0
    for k in range(len(blob)):
        bad = bytearray(blob)
        bad[k] ^= 0xFF
        n = len(target.log.messages)
        status, st = deserialise(target, bytes(bad))
        assert status == ERROR and st.value is None, f"byte {k}"
        assert "fmi2DeSerializeFMUstate: refused" in target.log.messages[n][2], target.log.messages[n:]
        refused += 1
    for n in list(range(0, HEADER + TRAILER + 64)) + list(range(len(blob) - 64, len(blob))):
        assert deserialise(target, blob[:n])[0] == ERROR, f"truncated to {n}"
    assert target.DeSerializeFMUstate(None, 0, byref(c_void_p())) == ERROR  # size 0
    assert target.DeSerializeFMUstate(None, 8, byref(c_void_p())) == ERROR  # NULL bytes
    assert "size 0" in target.log.text()

    def refused_with(b, words):
        n = len(target.log.messages)
        assert deserialise(target, b)[0] == ERROR
        assert words in target.log.messages[n][2], target.log.messages[n:]

    v1 = bytearray(blob)
    v1[8:12] = (1).to_bytes(4, "little")
    refused_with(reseal(bytes(v1)), "format version 1")
    foreign = bytearray(blob)
    foreign[12:20] = guid_id("{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}").to_bytes(8, "little")
    refused_with(reseal(bytes(foreign)), "another FMU")
    refused_with(blob + b"\0", "payload")
    refused_with(b"not a state at all, just thirty-two or more bytes", "magic")
    # after all that (the instance is in the error state), the good blob still works and
    # brings the instance back
    status, st = deserialise(target, blob)
    assert status == OK and target.SetFMUstate(st) == OK
    assert np.array_equal(drive(target, io, 20, 30), drive(r, io, 20, 30))
    assert refused == len(blob) > 1000
    r.free()
    target.free()


def test_d4_fmpy_continues_a_simulation_from_a_serialised_state(unzipdir, model_description):
    """fmpy's fmu_state= argument: 0..3 s, serialise, then 3..20 s in a fresh instance."""
    md = model_description
    outputs = [f"platform.{a}" for a in scenarios.AXES] + ["perception.error.specificForce"]
    settings = dict(scenarios.reproduction_settings(), algorithm=scenarios.ALGORITHMS["cnsBased"])
    common = dict(fmi_type="CoSimulation", input=scenarios.scenario_input("rampStepRamp2"), step_size=0.01,
                  output_interval=0.01, output=outputs)
    whole = fmpy.simulate_fmu(unzipdir, start_values=settings, stop_time=20.0, **common)
    first = slave(unzipdir, md, name="first")
    first.instantiate()
    fmpy.simulate_fmu(unzipdir, start_values=settings, stop_time=3.0, fmu_instance=first, terminate=False,
                      set_stop_time=False, **common)
    blob = first.serializeFMUstate(first.getFMUstate())
    first.terminate()
    first.freeInstance()
    second = slave(unzipdir, md, name="second")
    second.instantiate()
    rest = fmpy.simulate_fmu(unzipdir, start_time=3.0, stop_time=20.0, fmu_instance=second, fmu_state=blob,
                             **common)  # terminates
    second.freeInstance()
    tail = whole[whole["time"] >= 3.0 - 1e-9]
    assert len(rest) == len(tail) == 1701
    for name in outputs:
        # fmpy computes 3 + n*0.01 where the whole run has (300 + n)*0.01: the steps may
        # differ in the last bit, nothing more
        np.testing.assert_allclose(rest[name], tail[name], rtol=1e-9, atol=1e-12, err_msg=name)
    assert np.max(np.abs(tail["platform.surge"])) > 0.01  # the state carries a real motion
