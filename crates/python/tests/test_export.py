"""`handsynth export` checked by the simulators' own libraries: MuJoCo loads every MJCF, the
welds hold at the exported pose, and the mobility its constraint Jacobian gives there equals the
structure's (every structure of Table 4, spatial and planar, and the catalogue's hands); yourdfpy
loads the URDF, and its forward kinematics put the fingertips where MuJoCo's do."""

import json

import mujoco
import numpy as np
import pytest
import yourdfpy

# The residual the welds may leave at the exported pose, and the rank threshold (relative to
# the largest singular value, as the screw check's).
RESIDUAL = 1e-9
RANK = 1e-9


def export(cli, tmp_path, form, *args):
    path = tmp_path / f"model.{form}"
    done = cli.run("export", "--format", form, "--out", str(path), *args)
    assert done.returncode == 0, done.stderr
    return path


def closed_mobility(path):
    """MuJoCo's mobility at the keyframe: degrees of freedom less the rank of the equality
    constraints' Jacobian; and the largest residual of those constraints."""
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    equality = data.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    jacobian = data.efc_J.reshape(data.nefc, model.nv)[equality]
    residual = float(np.abs(data.efc_pos[equality]).max()) if equality.any() else 0.0
    singular = np.linalg.svd(jacobian, compute_uv=False) if jacobian.size else np.zeros(0)
    rank = int((singular > RANK * singular.max()).sum()) if singular.size else 0
    return model.nv - rank, residual


def structures(cli, *args):
    return cli.json("synthesize", *args)["structures"]


@pytest.mark.parametrize("space", [[], ["--planar"]], ids=["spatial", "planar"])
def test_every_table_4_structure_has_its_mobility_in_mujoco(cli, tmp_path, space):
    listed = structures(cli, *space)
    assert len(listed) == (120 if not space else 11)
    for s in listed:
        joints = ",".join(map(str, s["joints"]))
        path = export(cli, tmp_path, "mjcf", "--joints", joints, "--contact-dof", str(s["contact_dof"][0]), *space)
        mobility, residual = closed_mobility(path)
        assert residual < RESIDUAL, (s, residual)
        assert mobility == s["mobility"], s
        assert_urdf_agrees(cli, tmp_path, "--joints", joints, "--contact-dof", str(s["contact_dof"][0]), *space, trials=2)


@pytest.mark.parametrize(
    "args",
    [
        ["--joints", "1,1,6", "--contact", "point-friction"],
        ["--joints", "2,2,2", "--contact", "soft-finger"],
        ["--joints", "4,4,4,4", "--contact", "point-friction", "--seed", "3"],
        ["--joints", "6,6,6", "--contact", "point"],
        ["--joints", "1,2,3", "--contact", "line", "--seed", "9"],
        ["--joints", "1,1,1", "--contact", "plane-friction"],
    ],
)
def test_an_inadmissible_structure_has_the_generic_checks_total(cli, tmp_path, args):
    generic = cli.json("mobility", *args, "--generic")["generic"]
    mobility, residual = closed_mobility(export(cli, tmp_path, "mjcf", *args))
    assert residual < RESIDUAL
    assert mobility == generic["trials"][0]["total"], generic


@pytest.mark.parametrize(
    "name", ["stanford-jpl", "utah-mit", "barrett-bh8", "dlr-ii", "shadow", "allegro", "leap", "trifinger"]
)
def test_every_catalogued_hand_with_its_couplings(cli, tmp_path, name):
    answer = cli.json("mobility", "--model", name, "--generic")
    mobility, residual = closed_mobility(export(cli, tmp_path, "mjcf", "--model", name))
    assert residual < RESIDUAL
    assert mobility == answer["generic"]["trials"][0]["total"]
    assert_urdf_agrees(cli, tmp_path, "--model", name)
    if answer["model"]["coupled_mobility"] <= 6 and answer["admissible"]:
        assert mobility == answer["model"]["coupled_mobility"]


def assert_urdf_agrees(cli, tmp_path, *args, trials=3):
    """The URDF's fingertips where MuJoCo's contact bodies are, at the pose and at random
    angles of the same joints (mimics following their joints)."""
    mjcf = mujoco.MjModel.from_xml_path(str(export(cli, tmp_path, "mjcf", *args)))
    urdf = yourdfpy.URDF.load(str(export(cli, tmp_path, "urdf", *args)))
    data = mujoco.MjData(mjcf)
    rng = np.random.default_rng(7)
    fingers = sorted({name.split("_")[0] for name in urdf.link_map if name.endswith("_tip")})
    assert fingers
    for trial in range(trials):
        angles = {j: (0.0 if trial == 0 else float(rng.uniform(-1, 1))) for j in urdf.actuated_joint_names}
        urdf.update_cfg(angles)
        mujoco.mj_resetDataKeyframe(mjcf, data, 0)
        for joint_name in urdf.joint_names:
            joint = urdf.joint_map[joint_name]
            if joint.type == "fixed":
                continue
            value = angles.get(joint_name)
            if value is None:  # a mimic: multiplier times its joint's angle
                value = joint.mimic.multiplier * angles[joint.mimic.joint]
            data.qpos[mjcf.jnt_qposadr[mujoco.mj_name2id(mjcf, mujoco.mjtObj.mjOBJ_JOINT, joint_name)]] = value
        mujoco.mj_kinematics(mjcf, data)
        for f in fingers:
            tip = urdf.get_transform(f"{f}_tip", "palm")[:3, 3]
            body = mujoco.mj_name2id(mjcf, mujoco.mjtObj.mjOBJ_BODY, f"{f}_contact")
            assert np.allclose(tip, data.xpos[body], atol=1e-9, rtol=0), (args, f, tip, data.xpos[body])


@pytest.mark.parametrize(
    "args",
    [
        ["--joints", "3,3,3", "--contact", "point-friction"],
        ["--joints", "2,3,4,5", "--contact-dof", "2", "--seed", "4"],
        ["--model", "barrett-bh8"],
        ["--joints", "3,3,3", "--contact", "point-friction", "--planar"],
    ],
)
def test_the_urdf_puts_the_fingertips_where_mujoco_does(cli, tmp_path, args):
    assert_urdf_agrees(cli, tmp_path, *args)


def test_a_bad_export_is_refused_in_one_line(cli, tmp_path):
    assert cli.error("export", "--joints", "3,3,3", "--contact", "point-friction") == (
        "export writes a model: add --format mjcf (MuJoCo) or --format urdf"
    )
    assert cli.error("export", "--format", "json", "--joints", "3,3,3", "--contact", "point-friction").startswith(
        "invalid value 'json' for '--format': export writes a model"
    )
    for args, says in [
        (["--base-side", "1", "--links", "0.6,0.4", "--grasp-radius", "0.3", "--seed", "3"], "cannot be used with '--seed'"),
        (["--joints", "3,3,3", "--contact", "point-friction", "--phi", "3"], "cannot be used with '--phi'"),
        (["--geometry", "x.toml", "--planar"], "cannot be used with '--planar'"),
    ]:
        assert says in cli.error("export", "--format", "mjcf", *args)
    assert cli.error("workspace", "--format", "mjcf", "--phi", "0").startswith(
        "invalid value 'mjcf' for '--format': a model is written by export alone"
    )
    assert "not a catalogued hand" in cli.error("export", "--format", "mjcf", "--model", "nobody")
    assert not (tmp_path / "never.xml").exists()


@pytest.mark.parametrize(
    "kwargs,args",
    [
        (dict(joints=[3, 3, 3], contact="point-friction"), ["--joints", "3,3,3", "--contact", "point-friction"]),
        (dict(model="dlr-ii", seed=5, format="urdf"), ["--model", "dlr-ii", "--seed", "5", "--format", "urdf"]),
        (dict(joints=[2, 2, 2], contact_dof=1, planar=True), ["--joints", "2,2,2", "--contact-dof", "1", "--planar"]),
    ],
)
def test_the_python_export_is_the_command_lines(cli, tmp_path, kwargs, args):
    import handsynth

    hand = handsynth.SymmetricHand(1, (0.6, 0.4), 0.3)
    posed = cli.run("export", "--format", "urdf", "--base-side", "1", "--links", "0.6,0.4", "--grasp-radius", "0.3", "--phi", "20")
    assert handsynth.export(hand=hand, phi=20, format="urdf") == posed.stdout
    limited = ["--base-side", "1", "--links", "0.6,0.4", "--grasp-radius", "0.3", "--joint-limits", "-30..150,-150..0", "--phi", "20"]
    assert handsynth.export(base_side=1, links=(0.6, 0.4), grasp_radius=0.3, joint_limits=[(-30, 150), (-150, 0)], phi=np.int64(20)) == cli.run(
        "export", "--format", "mjcf", *limited).stdout
    for phi in [float("nan"), 1e400]:
        with pytest.raises(handsynth.InputError) as raised:
            handsynth.export(hand=hand, phi=phi)
        assert str(raised.value) == cli.error("export", "--format", "mjcf", "--base-side", "1", "--links", "0.6,0.4", "--grasp-radius", "0.3", "--phi", repr(phi))

    if "--format" not in args:
        args = [*args, "--format", "mjcf"]
    done = cli.run("export", *args)
    assert done.returncode == 0, done.stderr
    assert handsynth.export(**kwargs) == done.stdout
    assert handsynth.export(**kwargs, out=tmp_path / "m.xml") == (tmp_path / "m.xml").read_text()
    with pytest.raises(handsynth.InputError) as raised:
        handsynth.export(joints=[3, 3, 3], contact="glue")
    assert str(raised.value) == cli.error("export", "--format", "mjcf", "--joints", "3,3,3", "--contact", "glue")


HANDS = [
    ["--base-side", "1", "--links", "0.6,0.4", "--grasp-radius", "0.3", "--phi", "20"],
    ["--base-side", "1", "--links", "0.6,0.4", "--grasp-radius", "0.3", "--phi", "20", "--joint-limits", "-30..150,-150..0"],
    ["--base-side", "1", "--links", "0.6,0.4", "--grasp-radius", "0.5", "--phi", "-10", "--contact-limits", "90..270"],
    ["--hand", "examples/real-hand.toml", "--phi", "0"],
]


@pytest.mark.parametrize("args", HANDS, ids=["report", "joint-limits", "contact-limits", "real-hand"])
def test_a_planar_hand_holds_its_object_at_the_witness_pose(cli, root, tmp_path, args):
    args = [a if not a.startswith("examples/") else str(root / a) for a in args]
    path = export(cli, tmp_path, "mjcf", *args)
    mobility, residual = closed_mobility(path)
    assert residual < RESIDUAL
    assert mobility == 3  # planar Grübler: 3 + 6 − 3·2, deep inside the workspace
    model = mujoco.MjModel.from_xml_path(str(path))
    keyframe = model.key_qpos[0]
    for j in range(model.njnt):
        if model.jnt_limited[j]:
            lo, hi = model.jnt_range[j]
            assert lo - 1e-12 <= keyframe[model.jnt_qposadr[j]] <= hi + 1e-12, mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j)
    # The URDF's forward kinematics at the pose put every fingertip at our contact point.
    urdf = yourdfpy.URDF.load(str(export(cli, tmp_path, "urdf", *args)))
    angles = {
        name: float(keyframe[model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)]])
        for name in urdf.actuated_joint_names
    }
    urdf.update_cfg(angles)
    workspace = [a for a in args]
    witness = cli.json("workspace", *workspace)["witness"]
    for pose in witness["fingers"]:
        tip = urdf.get_transform(f"f{pose['finger']}_tip", "palm")[:3, 3]
        assert np.allclose(tip[:2], pose["tip"], atol=1e-9, rtol=0) and abs(tip[2]) < 1e-12, (pose, tip)
    for j in urdf.robot.joints:
        if j.type == "revolute":
            assert j.limit.lower <= angles[j.name] <= j.limit.upper


def test_given_geometry_keeps_its_special_mobility(cli, root, tmp_path):
    # Every axis vertical, the contacts on one line: 7 where Grübler counts 6.
    path = tmp_path / "given.xml"
    done = cli.run("export", "--format", "mjcf", "--geometry", str(root / "examples/parallel-fingers.toml"), "--out", str(path))
    assert done.returncode == 0, done.stderr
    assert "mobility 6 by Grübler, 7 on this geometry" in done.stdout
    import handsynth

    assert handsynth.export(geometry=root / "examples/parallel-fingers.toml") == path.read_text()
    mobility, residual = closed_mobility(path)
    assert residual < RESIDUAL and mobility == 7
    # Random given geometry, spatial and planar, every contact of Table 1: MuJoCo's count is
    # the analysis', and the URDF's fingertips (every joint at 0) are the file's contact points.
    rng = np.random.default_rng(11)
    spatial = ["point-friction", "point", "line", "line-friction", "plane", "plane-friction", "soft-finger"]
    cases = [("spatial", c, [2, 3, 1]) for c in spatial]
    cases += [("planar", c, [2, 2, 2, 1]) for c in ["point-friction", "point", "line", "line-friction"]]
    for space, contact, joints in cases:
        dim = 3 if space == "spatial" else 2
        numbers = lambda values: ", ".join(f"{v:.6f}" for v in values)
        lines = [f'space = "{space}"']
        points = []
        for n in joints:
            lines += ["[[finger]]", f'contact = "{contact}"']
            parts = []
            for _ in range(n):
                axis = f", axis = [{numbers(rng.normal(size=3))}]" if dim == 3 else ""
                parts.append(f"{{ point = [{numbers(rng.uniform(-1, 1, dim))}]{axis} }}")
            lines.append(f"joints = [{', '.join(parts)}]")
            point = np.round(rng.uniform(-1, 1, dim), 6)
            points.append(np.append(point, 0.0) if dim == 2 else point)
            lines.append(f"contact_point = [{numbers(point)}]")
            if dim == 3:
                lines.append(f"contact_normal = [{numbers(rng.normal(size=3))}]")
        toml_path = tmp_path / f"{space}-{contact}.toml"
        toml_path.write_text("\n".join(lines) + "\n")
        done = cli.run("export", "--format", "mjcf", "--geometry", str(toml_path), "--out", str(path))
        assert done.returncode == 0, done.stderr
        said = int(done.stdout.split(", ")[-1].split()[0])
        mobility, residual = closed_mobility(path)
        assert residual < RESIDUAL and mobility == said, (space, contact, done.stdout)
        urdf_path = tmp_path / "given.urdf"
        assert cli.run("export", "--format", "urdf", "--geometry", str(toml_path), "--out", str(urdf_path)).returncode == 0
        urdf = yourdfpy.URDF.load(str(urdf_path))
        for i, point in enumerate(points):
            tip = urdf.get_transform(f"f{i + 1}_tip", "palm")[:3, 3]
            assert np.allclose(tip, point, atol=1e-9, rtol=0), (space, contact, i, tip, point)
        assert_urdf_agrees(cli, tmp_path, "--geometry", str(toml_path), trials=2)
    (tmp_path / "bad.toml").write_text('[[finger]]\ncontact = "glue"\njoints = [{ point = [0, 0, 0], axis = [0, 0, 1] }]\ncontact_point = [0, 0, 0]\n')
    message = cli.error("export", "--format", "mjcf", "--geometry", str(tmp_path / "bad.toml"))
    assert message.startswith("geometry file '") and "': finger 1: contact: unknown contact 'glue'" in message, message
