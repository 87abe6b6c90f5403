"""The command line's own two commands: `report` (a page in a folder) and `serve` (the web
page), from Python."""

import json
import pathlib
import signal
import subprocess
import sys
import urllib.request

import pytest

import handsynth

HAND = dict(base_side=1, links=(0.6, 0.4), grasp_radius=0.3)
HAND_ARGS = ["--base-side", "1", "--links", "0.6,0.4", "--grasp-radius", "0.3"]


def files(folder: pathlib.Path) -> dict:
    return {p.name: p.read_text(encoding="utf-8") for p in sorted(folder.iterdir())}


@pytest.mark.parametrize("form,args", [("md", ["--format", "md"]), ("text", [])])
def test_report_writes_the_command_lines_folder(cli, tmp_path, form, args):
    done = cli.run("report", *HAND_ARGS, *args, "--out", str(tmp_path / "cli"))
    assert done.returncode == 0, done.stderr
    page = handsynth.report(hand=handsynth.SymmetricHand(**HAND), format=form, out=tmp_path / "py")
    assert files(tmp_path / "py") == files(tmp_path / "cli")
    assert page.path == str(tmp_path / "py" / ("index.md" if form == "md" else "index.html"))
    assert len(page.sections) > 10 and page.sections[0]
    assert (page._repr_html_() is not None) == (form == "text")


def test_report_defaults_to_the_reports_hand_and_refuses_alike(cli, tmp_path):
    assert handsynth.report().text == handsynth.report(base_side=1, links=(0.6, 0.4), grasp_radius=0.5).text
    for kwargs, args in [
        (dict(base_side=-1), ["--base-side", "-1"]),
        (dict(links=(0.6, 0.4), object="ball"), ["--links", "0.6,0.4", "--object", "ball"]),
        (dict(format="json"), ["--format", "json"]),
    ]:
        with pytest.raises(handsynth.InputError) as raised:
            handsynth.report(**kwargs)
        assert str(raised.value) == cli.error("report", *args, "--out", str(tmp_path / "never"))
    (tmp_path / "file").write_text("")
    with pytest.raises(handsynth.InputError) as raised:
        handsynth.report(out=tmp_path / "file")
    assert str(raised.value) == cli.error("report", "--out", str(tmp_path / "file"))
    with pytest.raises(TypeError):
        handsynth.report(base_side="1")


SERVER = """
import handsynth
try:
    handsynth.serve("127.0.0.1:0")
except KeyboardInterrupt:
    print("stopped", flush=True)
"""


def test_serve_answers_as_the_command_line_until_interrupted(cli):
    server = subprocess.Popen([sys.executable, "-c", SERVER], stdout=subprocess.PIPE, text=True)
    try:
        line = server.stdout.readline()
        assert line.startswith("handsynth: serving on http://127.0.0.1:"), line
        url = line.split()[3]
        with urllib.request.urlopen(url + "api/mobility?joints=3,3,3&contact=point-friction", timeout=30) as r:
            served = json.load(r)
        assert served == cli.json("mobility", "--joints", "3,3,3", "--contact", "point-friction")
        server.send_signal(signal.SIGINT)
        out, _ = server.communicate(timeout=30)
        assert out.strip() == "stopped" and server.returncode == 0
    finally:
        server.kill()


def test_serve_refuses_a_bad_address(cli):
    with pytest.raises(handsynth.InputError) as raised:
        handsynth.serve("nowhere")
    assert str(raised.value) == cli.error("serve", "--addr", "nowhere")
