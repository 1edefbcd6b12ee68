"""Every ```python block of the user guide's Python chapter (docs/python.md), run in order in one namespace from
the repository's root, as a reader would in a notebook."""

import os
import re

import pytest

from conftest import REPO

CHAPTER = REPO / "docs" / "python.md"


def test_every_python_snippet_runs(monkeypatch):
    pytest.importorskip("Basilisk.simulation.linearSpringMassDamper")
    pytest.importorskip("pandas")
    pytest.importorskip("control")
    blocks = re.findall(r"```python\n(.*?)```", CHAPTER.read_text(), flags=re.S)
    assert len(blocks) >= 8
    monkeypatch.chdir(REPO)
    namespace: dict = {}
    for k, block in enumerate(blocks):
        exec(compile(block, f"{os.fspath(CHAPTER)} block {k + 1}", "exec"), namespace)
