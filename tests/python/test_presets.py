"""The parameter presets (presets/*.ssv, SSP 1.0 parameter-value files): presets/paper.ssv is
what `tools/ssp.py paper` writes (drift check), it names every algorithm parameter of the FMU
with a value of the right type inside the variable's range, it survives a write/read round
trip, it is packed in the FMU's resources/, and the reproduction runs (tools/scenarios.py)
apply it."""

import math
import sys
import zipfile

import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "tools"))

import scenarios  # noqa: E402
import ssp  # noqa: E402

PAPER = ROOT / "presets" / "paper.ssv"


def test_paper_preset_is_what_the_generator_writes():
    assert ssp.main(["paper", "--check"]) == 0


def test_paper_preset_covers_every_algorithm_parameter_in_range(model_description):
    values = ssp.read(PAPER)
    wanted = ssp.algorithm_parameters(ssp.model_parameters())
    assert list(values) == wanted
    by_name = {v.name: v for v in model_description.modelVariables}
    for name, value in values.items():
        v = by_name[name]
        assert v.causality == "parameter", name
        if v.type == "Real":
            assert isinstance(value, float) and math.isfinite(value), name
            if v.min is not None:
                assert value >= float(v.min), name
            if v.max is not None:
                assert value <= float(v.max), name
        elif v.type == "Boolean":
            assert isinstance(value, bool), name
        elif v.type == "Enumeration":
            assert value in [i.name for i in v.declaredType.items], name
        else:
            assert isinstance(value, int), name
    assert not any(n.startswith(("platform.limit", "fd301.")) for n in values), "a preset sets no envelope"


def test_round_trip_keeps_every_value_and_type(tmp_path):
    entries = [
        ("a.real", "Real", repr(0.1 + 0.2), "m/s2"),
        ("a.int", "Integer", "3", None),
        ("a.bool", "Boolean", "true", None),
        ("algorithm", "Enumeration", "classical", None),
    ]
    path = tmp_path / "x.ssv"
    path.write_text(ssp.write(path, "x", "test", entries), encoding="utf-8")
    back = ssp.read(path)
    assert back == {"a.real": 0.1 + 0.2, "a.int": 3, "a.bool": True, "algorithm": "classical"}
    # and the committed preset reads back to what it was written from
    values = ssp.read(PAPER)
    params = ssp.model_parameters()
    again = tmp_path / "paper.ssv"
    again.write_text(ssp.write(again, "paper", ssp.PAPER_DESCRIPTION, [
        (n, params[n]["type"], ssp.format_real(v) if isinstance(v, float) else (str(v).lower() if isinstance(v, bool) else str(v)), params[n]["unit"])
        for n, v in values.items()]), encoding="utf-8")
    assert ssp.read(again) == values


def test_a_foreign_file_is_refused(tmp_path):
    bad = tmp_path / "bad.ssv"
    bad.write_text('<?xml version="1.0"?><ParameterSet/>', encoding="utf-8")
    with pytest.raises(ValueError, match="not an SSP ParameterSet"):
        ssp.read(bad)


def test_presets_are_packed_in_the_fmu_resources(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        assert z.read("resources/paper.ssv") == PAPER.read_bytes()
        for p in sorted((ROOT / "presets").glob("*.ssv")):
            assert z.read(f"resources/{p.name}") == p.read_bytes()


def test_reproduction_runs_apply_the_paper_preset():
    paper = scenarios.paper_values()
    rep = scenarios.reproduction_settings()
    exp = scenarios.experiment_settings(fd301=True)
    for name, value in paper.items():
        if name == "tilt.rateLimit":
            continue  # the reproduction opens it (docs/interface.md)
        assert rep[name] == value and exp[name] == value, name
    assert rep["tilt.rateLimit"] == 100.0
