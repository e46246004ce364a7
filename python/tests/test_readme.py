"""The README's "From Python" example runs as written (the block is extracted and run)."""

from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parents[2] / "README.md"


def python_blocks():
    text = README.read_text()
    start = text.index("## From Python")
    end = text.find("\n## ", start + 1)
    section = text[start : end if end != -1 else len(text)]
    return re.findall(r"```python\n(.*?)```", section, flags=re.S)


def test_the_readme_example_runs(tmp_path, monkeypatch):
    blocks = python_blocks()
    assert blocks, "the README has no python block under 'From Python'"
    monkeypatch.chdir(tmp_path)
    for code in blocks:
        namespace: dict = {"__name__": "readme"}
        exec(compile(code, str(README), "exec"), namespace)
        # the example's own asserts ran; it also leaves its report behind
        assert "report" in namespace
