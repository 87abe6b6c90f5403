"""The README's Python examples, run: each ```python block of its "Python" section, in one
namespace, prints the ```text block that follows it."""

import contextlib
import io
import os

import pytest


def blocks(readme: str):
    section = readme.split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    parts = section.split("```")
    # Fenced blocks are the odd parts: "python\n…" then "text\n…".
    fenced = [parts[i] for i in range(1, len(parts), 2)]
    pairs = []
    for code, output in zip(fenced, fenced[1:]):
        if code.startswith("python\n") and output.startswith("text\n"):
            pairs.append((code[len("python\n"):], output[len("text\n"):]))
    return pairs


def test_the_readmes_python_examples_print_what_it_shows(root, tmp_path, monkeypatch):
    pytest.importorskip("pandas")
    pytest.importorskip("matplotlib")
    pytest.importorskip("mujoco")
    pairs = blocks((root / "README.md").read_text())
    assert len(pairs) == 3
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for code, shown in pairs:
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(code, "README.md", "exec"), namespace)
        assert out.getvalue() == shown
    assert os.path.getsize(tmp_path / "atlas.png") > 1000
