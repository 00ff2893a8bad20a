"""Behaviour unchanged (issue 19): every output of every algorithm, on every scenario of the
library and on step4 (with the defaults, the paper's preset and the FD301; mpc also with a
preview file), bit-identical to the table tests/data/output_hashes.json made at commit 0d3024f,
in both FMUs.

The runs and the hash are those of tools/output_hashes.py (its docstring). One test per
(FMU version, algorithm), so that pytest-xdist can spread them. The table holds the same hashes
for FMI 2.0 and FMI 3.0: both skins run one core and give the same bits.
"""

import sys

import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "tools"))

import output_hashes  # noqa: E402

TABLE = output_hashes.read_table()


@pytest.fixture(scope="module")
def fmu(fmi, fmu_path, tmp_path_factory):
    return output_hashes.Fmu(fmi, fmu_path, tmp_path_factory.mktemp(f"hashes-{fmi}"))


@pytest.mark.parametrize("algorithm", output_hashes.ALGORITHMS)
def test_every_output_is_bit_identical_to_the_table(fmu, fmi, algorithm):
    expected = TABLE["hashes"][fmi].get(algorithm)
    if expected is None:
        pytest.skip(f"algorithm {algorithm!r} is newer than the table (commit {TABLE['commit'][:7]})")
    got = output_hashes.hashes(fmu, algorithm, TABLE["outputs"])
    differ = output_hashes.differences(expected, got)
    assert not differ, (
        f"{fmi} {algorithm}: the outputs differ from those at commit {TABLE['commit'][:7]} on "
        f"{len(differ)} of {len(expected)} runs: {', '.join(differ)} "
        "(tools/output_hashes.py; a restructuring must not change a bit)"
    )


def test_the_table_covers_every_algorithm_and_both_fmus_with_the_same_hashes():
    """No algorithm of the table has disappeared from the enumeration, and FMI 2.0 and FMI 3.0
    hashes are equal (so each FMU is compared with the same bits)."""
    assert set(TABLE["hashes"]) == {"fmi2", "fmi3"}
    assert set(TABLE["hashes"]["fmi2"]) <= set(output_hashes.ALGORITHMS), "an algorithm of the table is gone"
    assert TABLE["hashes"]["fmi2"] == TABLE["hashes"]["fmi3"]
