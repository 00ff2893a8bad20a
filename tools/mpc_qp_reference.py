#!/usr/bin/env python3
"""Clarabel reference solution of one QP of the mpc washout (the golden test).

Reads the problem that the Rust side writes (src/washout/mpc/tests.rs, test `mpc_qp_matches_clarabel`)
to tests/data/mpc_qp_problem.txt — the condensed surge+pitch QP of one solve of scenario step4 at
t = 1.5 s, with active position, tilt-rate, planned-stop and terminal constraints:

    minimise 1/2 x'P x + q'x   subject to   l <= A x <= u

solves it with Clarabel (an interior-point method, independent of the in-crate ADMM solver),
and writes the solution x to tests/data/mpc_qp_clarabel.txt in the same plain-text block format
(a line `name rows cols`, then one line per row, 17 significant digits). The Rust test compares
its own solution with this one (relative 1e-6); tests/python/test_mpc.py re-solves the committed
problem and checks both.

Regenerate (from the repository root), after a change of the golden problem:

    MOTION_CUEING_WRITE_MPC_QP=1 cargo test --lib mpc_qp_matches_clarabel
    target/venv/bin/python tools/mpc_qp_reference.py

(target/venv is made by `cargo xtask test` with the pinned tests/python/requirements.txt).
"""

import pathlib
import sys

import clarabel
import numpy as np
import scipy.sparse as sp

ROOT = pathlib.Path(__file__).resolve().parent.parent
PROBLEM = ROOT / "tests" / "data" / "mpc_qp_problem.txt"
SOLUTION = ROOT / "tests" / "data" / "mpc_qp_clarabel.txt"


def read_blocks(path):
    """Parses `name rows cols` headers followed by `rows` lines of `cols` numbers."""
    lines = [l.strip() for l in pathlib.Path(path).read_text().splitlines()]
    lines = [l for l in lines if l and not l.startswith("#")]
    blocks, i = {}, 0
    while i < len(lines):
        name, rows, cols = lines[i].split()
        rows, cols = int(rows), int(cols)
        data = [[float(v) for v in lines[i + 1 + r].split()] for r in range(rows)]
        blocks[name] = np.array(data, dtype=float).reshape(rows, cols)
        i += 1 + rows
    return blocks


def solve(blocks):
    """The QP of `blocks` by Clarabel: l <= Ax <= u as [A; -A] x + s = [u; -l], s >= 0."""
    p = 0.5 * (blocks["P"] + blocks["P"].T)
    q = blocks["q"].ravel()
    a = blocks["A"]
    lo, hi = blocks["l"].ravel(), blocks["u"].ravel()
    big = np.vstack([a, -a])
    b = np.concatenate([hi, -lo])
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = 1e-10
    settings.tol_gap_rel = 1e-10
    settings.tol_feas = 1e-10
    settings.tol_ktratio = 1e-10
    settings.max_iter = 500
    solver = clarabel.DefaultSolver(
        sp.csc_matrix(np.triu(p)), q, sp.csc_matrix(big), b, [clarabel.NonnegativeConeT(len(b))], settings
    )
    result = solver.solve()
    if str(result.status) != "Solved":
        raise RuntimeError(f"Clarabel: {result.status}")
    return np.array(result.x)


def main():
    blocks = read_blocks(PROBLEM)
    x = solve(blocks)
    ours = blocks["x_ours"].ravel()
    rel = np.linalg.norm(ours - x) / np.linalg.norm(x)
    lines = [
        "# Clarabel " + clarabel.__version__ + " solution of tests/data/mpc_qp_problem.txt (tools/mpc_qp_reference.py).",
        f"x {len(x)} 1",
    ] + [f"{v:.17e}" for v in x]
    SOLUTION.write_text("\n".join(lines) + "\n")
    print(f"wrote {SOLUTION}; |x_ours - x_clarabel| / |x_clarabel| = {rel:.3e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
