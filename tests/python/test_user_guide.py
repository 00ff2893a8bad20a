"""docs/user-guide.md "First run in fmpy": the code block runs against the packed FMU, in at
most 10 lines, and prints exactly what the guide says it prints."""

import pathlib
import re
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
GUIDE = ROOT / "docs" / "user-guide.md"


def first_run_section():
    text = GUIDE.read_text(encoding="utf-8")
    section = text.split("## First run in fmpy", 1)[1].split("\n## ", 1)[0]
    code = re.search(r"```python\n(.*?)```", section, flags=re.S).group(1)
    printed = re.search(r"It prints `([^`]+)`", section).group(1)
    return code, printed


def test_the_first_run_is_at_most_ten_lines():
    code, _ = first_run_section()
    lines = [line for line in code.splitlines() if line.strip()]
    assert len(lines) <= 10, len(lines)


def test_the_first_run_prints_what_the_guide_says(fmu_path, tmp_path):
    code, printed = first_run_section()
    shutil.copy(fmu_path, tmp_path / "MotionCueing.fmu")
    script = tmp_path / "first_run.py"
    script.write_text(code, encoding="utf-8")
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == printed, (r.stdout, printed)
