"""Each function against the binary: the same arguments, the same JSON; bad values, the same
message; wrong types, TypeError."""

import pytest

import handsynth
from conftest import strip

REPORT = dict(base_side=1, links=(0.6, 0.4), grasp_radius=0.3)
REPORT_ARGS = ["--base-side", "1", "--links", "0.6,0.4", "--grasp-radius", "0.3"]

# (function, keyword arguments, the same on the command line)
CASES = [
    ("contacts", {}, []),
    ("hands", {}, []),
    ("mobility", dict(model="barrett-bh8", generic=True), ["--model", "barrett-bh8", "--generic"]),
    ("mobility", dict(model="trifinger"), ["--model", "trifinger"]),
    ("mobility", dict(joints=[1, 1, 6], contact="point-friction"), ["--joints", "1,1,6", "--contact", "point-friction"]),
    ("mobility", dict(joints=[3, 3, 3], contact="point-friction", generic=True, seed=7),
     ["--joints", "3,3,3", "--contact", "point-friction", "--generic", "--seed", "7"]),
    ("mobility", dict(contact_dof=[3, 3, 3], joints=[3, 3, 3]), ["--contact-dof", "3,3,3", "--joints", "3,3,3"]),
    ("synthesize", dict(mobility=3, fingers=3), ["--mobility", "3", "--fingers", "3"]),
    ("synthesize", dict(mobility=(3, 4), fingers=(2, 3), planar=True), ["--mobility", "3..4", "--fingers", "2..3", "--planar"]),
    ("synthesize", dict(mobility=6, fingers=3, contact="point-friction"),
     ["--mobility", "6", "--fingers", "3", "--contact", "point-friction"]),
    ("paper_check", {}, []),
    ("workspace", dict(phi=20, **REPORT), ["--phi", "20", *REPORT_ARGS]),
    ("workspace", dict(phi=0, actuated="elbow", **REPORT), ["--phi", "0", "--actuated", "elbow", *REPORT_ARGS]),
    ("workspace", dict(phi_range=(-10, 10), **REPORT), ["--phi-range", "-10..10", *REPORT_ARGS]),
    ("workspace", dict(phi=10, joint_limits=[(-30, 120), (0, 150)], **REPORT),
     ["--phi", "10", "--joint-limits", "-30..120,0..150", *REPORT_ARGS]),
    ("criteria", dict(base_side=1, links=(0.6, 0.4)), ["--base-side", "1", "--links", "0.6,0.4"]),
    ("criteria", dict(base_side=2.5, links=(1.2, 0.3)), ["--base-side", "2.5", "--links", "1.2,0.3"]),
    ("chart", dict(base_side=1, links=(0.6, 0.4)), ["--base-side", "1", "--links", "0.6,0.4", "--svg", "{tmp}/chart.svg"]),
    ("chart", dict(base_side=1, links=(0.6, 0.4), x="difference", phis=[0, 45]),
     ["--base-side", "1", "--links", "0.6,0.4", "--x", "difference", "--phis", "0,45", "--svg", "{tmp}/chart.svg"]),
    ("optimize", dict(metric="orientation", base_side=1, links=[(0.3, 0.8), 0.4], grasp_radius=0.3, seed=2, starts=2,
                      max_iterations=20),
     ["--metric", "orientation", "--base-side", "1", "--links", "0.3..0.8,0.4", "--grasp-radius", "0.3",
      "--seed", "2", "--starts", "2", "--max-iterations", "20"]),
    ("chart", dict(base_side=1, links=(0.6, 0.4), x="reach"),
     ["--base-side", "1", "--links", "0.6,0.4", "--x", "reach", "--svg", "{tmp}/chart.svg"]),
    ("orientation", dict(**REPORT), REPORT_ARGS),
    ("orientation", dict(profile=5, **REPORT), ["--profile", "5", *REPORT_ARGS]),
    ("atlas", dict(grid=4, grasp_radius=0.3, base_side=1, l1=(0.1, 0.9), l2=(0.1, 0.9)),
     ["--grid", "4", "--grasp-radius", "0.3", "--base-side", "1", "--l1", "0.1..0.9", "--l2", "0.1..0.9"]),
    ("atlas", dict(grid=3, grasp_radius=0.3, total_length=1, ratio=(0.5, 2), palm=(1, 3)),
     ["--grid", "3", "--grasp-radius", "0.3", "--total-length", "1", "--ratio", "0.5..2", "--palm", "1..3"]),
    ("optimize", dict(metric="area", phi=0, base_side=(0.5, 2), links=(0.6, 0.4), grasp_radius=0.3, seed=1, starts=2),
     ["--metric", "area", "--phi", "0", "--base-side", "0.5..2", "--links", "0.6,0.4", "--grasp-radius", "0.3",
      "--seed", "1", "--starts", "2"]),
]


@pytest.mark.parametrize("name,kwargs,args", CASES, ids=[f"{c[0]}-{i}" for i, c in enumerate(CASES)])
def test_each_function_answers_as_the_binary(cli, tmp_path, name, kwargs, args):
    answer = getattr(handsynth, name)(**kwargs)
    expected = cli.json(name.replace("_", "-"), *(a.replace("{tmp}", str(tmp_path)) for a in args))
    assert strip(answer.to_dict()) == strip(expected)


def test_every_command_is_a_function():
    assert handsynth.COMMANDS == [
        "contacts", "hands", "mobility", "synthesize", "paper_check", "workspace",
        "criteria", "chart", "orientation", "atlas", "optimize",
    ]
    tested = {c[0] for c in CASES}
    assert tested == set(handsynth.COMMANDS)


def test_every_subcommand_of_the_binary_is_a_function(cli):
    # (report and serve too: tests/test_report_and_serve.py.)
    section = cli.run("--help").stdout.split("Commands:")[1].split("Options:")[0]
    names = [l.split()[0] for l in section.splitlines() if l.startswith("  ") and not l.startswith("   ")]
    assert "report" in names and "serve" in names
    names.remove("help")
    assert [n for n in names if not callable(getattr(handsynth, n.replace("-", "_"), None))] == []


def test_a_hand_file_answers_as_the_binary(cli, root):
    path = root / "examples" / "limited-hand.toml"
    hand = handsynth.Hand.from_file(path)
    answer = handsynth.workspace(hand=hand, phi=0)
    expected = cli.json("workspace", "--hand", str(path), "--phi", "0")
    # The label names the file as each was given it.
    assert strip(answer.to_dict()) == strip(expected)


def test_a_hand_from_python_values_is_the_same_hand(root):
    text = (root / "examples" / "limited-hand.toml").read_text()
    from_file = handsynth.workspace(hand=handsynth.Hand.from_toml(text), phi=0).to_dict()
    fingers = [
        dict(base=(0.0, 0.0), links=(0.6, 0.45), contact=(-0.15, -0.09), joint_limits_deg=[(0.0, 110.0), (0.0, 120.0)]),
        dict(base=(1.0, 0.0), links=(0.6, 0.45), contact=(0.15, -0.09), joint_limits_deg=[(70.0, 180.0), (-120.0, 0.0)]),
        dict(base=(0.5, 0.87), links=(0.6, 0.45), contact=(0.0, 0.17), joint_limits_deg=[(190.0, 350.0), (-30.0, 120.0)],
             contact_limits_deg=(30.0, 150.0)),
    ]
    built = handsynth.workspace(hand=handsynth.Hand(fingers=fingers), phi=0).to_dict()
    assert built["area"] == from_file["area"] and built["arcs"] == from_file["arcs"]


def test_answers_have_attributes_and_pictures():
    answer = handsynth.workspace(hand=handsynth.SymmetricHand(1, (0.6, 0.4), 0.3), phi=20)
    assert answer.outcome == answer.to_dict()["outcome"]
    assert answer.svg().startswith("<svg")
    assert answer._repr_svg_() == answer.svg()
    mobility = handsynth.mobility(joints=[3, 3, 3], contact="point-friction")
    assert mobility.mobility == 6 and mobility.admissible
    assert isinstance(mobility.checks[0], handsynth.Record)
    with pytest.raises(AttributeError):
        mobility.svg()


def test_atlas_gives_its_grid_as_an_array():
    atlas = handsynth.atlas(grid=5, grasp_radius=0.3, base_side=1, l1=(0.1, 0.9), l2=(0.1, 0.9))
    assert atlas.values.shape == (5, 5)
    assert list(atlas.x) == pytest.approx([0.1, 0.3, 0.5, 0.7, 0.9])
    assert atlas.axes == ("l1", "l2")
    best = atlas.best
    j, i = divmod(int(atlas.values.argmax()), 5)
    assert (atlas.x[i], atlas.y[j]) == pytest.approx((best.l1, best.l2))


def test_a_python_range_is_an_integer_range():
    # range(3, 5) is 3..4, as the command line's --mobility 3..4; a list option takes its items.
    assert handsynth.synthesize(mobility=range(3, 5), fingers=3).to_dict() == handsynth.synthesize(mobility=(3, 4), fingers=3).to_dict()
    assert handsynth.mobility(joints=range(1, 4), contact="point-friction").joints == [1, 2, 3]
    with pytest.raises(TypeError):
        handsynth.synthesize(mobility=range(3, 7, 2), fingers=3)


def test_orientation_profile_as_arrays():
    answer = handsynth.orientation(profile=9, **REPORT)
    assert answer.profile_phi_deg.shape == (9,)
    assert answer.profile_area.max() > 0


# (function, keyword arguments, the same on the command line): refused alike.
BAD = [
    ("workspace", dict(phi=0, base_side=-1, links=(0.6, 0.4), grasp_radius=0.3),
     ["workspace", "--phi", "0", "--base-side", "-1", "--links", "0.6,0.4", "--grasp-radius", "0.3"]),
    ("workspace", dict(phi=0), ["workspace", "--phi", "0"]),
    ("mobility", dict(joints=[1, 1, 6], contact="glue"), ["mobility", "--joints", "1,1,6", "--contact", "glue"]),
    ("synthesize", dict(mobility=(5, 2), fingers=3), ["synthesize", "--mobility", "5..2", "--fingers", "3"]),
    ("workspace", dict(phi=0, actuated="knee", **REPORT), ["workspace", "--phi", "0", "--actuated", "knee", *REPORT_ARGS]),
    ("atlas", dict(grid=0, grasp_radius=0.3, base_side=1, l1=(0.1, 0.9), l2=(0.1, 0.9)),
     ["atlas", "--grid", "0", "--grasp-radius", "0.3", "--base-side", "1", "--l1", "0.1..0.9", "--l2", "0.1..0.9"]),
]


@pytest.mark.parametrize("name,kwargs,args", BAD, ids=[f"{c[0]}-{i}" for i, c in enumerate(BAD)])
def test_bad_values_raise_the_command_lines_message(cli, name, kwargs, args):
    with pytest.raises(handsynth.InputError) as raised:
        getattr(handsynth, name)(**kwargs)
    assert isinstance(raised.value, handsynth.Error) and isinstance(raised.value, ValueError)
    assert str(raised.value) == cli.error(*args)


@pytest.mark.parametrize(
    "name,kwargs",
    [
        ("mobility", dict(joints="1,1,6")),
        ("mobility", dict(joints=[1, 1, 6], contact=3)),
        ("workspace", dict(phi="20", **REPORT)),
        ("workspace", dict(phi=True, **REPORT)),
        ("synthesize", dict(mobility=3.5, fingers=3)),
        ("workspace", dict(phi=0, hand="hand.toml")),
        ("workspace", dict(phi=0, elbow=1, **REPORT)),
        ("synthesize", dict(mobility=3, fingers=3, planar="yes")),
    ],
)
def test_wrong_types_raise_type_error(name, kwargs):
    with pytest.raises(TypeError):
        getattr(handsynth, name)(**kwargs)


def test_a_bad_hand_file_is_refused_when_made():
    with pytest.raises(handsynth.InputError, match="hand file 'bad.toml'"):
        handsynth.Hand.from_toml("[[finger]]\nbase = [0, 0]\n", name="bad.toml")
