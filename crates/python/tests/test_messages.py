"""Every refusal against the command line's: for each command, a valid call with each option
left out, each option given each bad value of its kind, and every pair of options given bad
values together (which is named first follows the order given, as on the command line). The
function must raise the binary's one-line message, of the same kind (exit code 2: InputError;
1: InternalError), or both must succeed."""

import itertools
import math

import pytest

import handsynth
import handsynth._native as native

# A valid call of each command that takes options (contacts and paper_check take none).
VALID = {
    "mobility": dict(joints=[3, 3, 3], contact="point-friction"),
    "synthesize": dict(mobility=3, fingers=3),
    "workspace": dict(phi=20.0, base_side=1.0, links=[0.6, 0.4], grasp_radius=0.3),
    "criteria": dict(base_side=1.0, links=[0.6, 0.4]),
    "chart": dict(base_side=1.0, links=[0.6, 0.4], phis=[0.0, 30.0]),
    "orientation": dict(base_side=1.0, links=[0.6, 0.4], grasp_radius=0.3),
    "atlas": dict(grid=4, grasp_radius=0.3, base_side=1.0, l1=(0.1, 0.9), l2=(0.1, 0.9)),
    "optimize": dict(base_side=1.0, links=[(0.3, 0.7), (0.2, 0.5)], grasp_radius=0.3, starts=1,
                     max_iterations=5),
}

INTS = [0, -1, 10**30, 7]
FLOATS = [-1.0, 0.0, math.nan, math.inf, 1e308, 1e-320]
INT_RANGES = [(5, 2), (0, 0), (-1, 3), (1, 10**20)]
FLOAT_RANGES = [(0.9, 0.1), (0.0, 0.0), (math.nan, 1.0), (-1.0, 1.0), (0.1, 1e308)]
WORDS = ["glue", "", "x" * 300, "a\nb", "sum", " phi"]
INT_LISTS = [[], [0], [1, 2, 3, 4, 5, 6, 7, 8], [-1, 2]]
FLOAT_LISTS = [[], [0.5], [0.1, 0.2, 0.3], [-0.5, 0.5], [math.nan, 0.5], [0.5, math.nan], [1e400]]

# Bad values by the Python types an option takes (the stubs' words).
BAD = {
    "int": INTS,
    "int | tuple[int, int]": INTS + INT_RANGES,
    "int | Sequence[int]": INTS + INT_LISTS,
    "float": FLOATS,
    "float | Sequence[float]": FLOATS + FLOAT_LISTS,
    "tuple[float, float]": FLOAT_RANGES,
    "float | tuple[float, float]": FLOATS + FLOAT_RANGES,
    "tuple[float, float] | Sequence[tuple[float, float]]": FLOAT_RANGES + [[(0.0, 10.0)], [(0.0, 10.0)] * 5],
    "Sequence[float | tuple[float, float]]": FLOAT_LISTS + [[(0.5, 0.1), 0.3]],
    "str": WORDS,
    "bool": [],
}


def text(value) -> str:
    """A value as the command line is given it: a tuple is a range, a list a list."""
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (int, str)):
        return str(value)
    if isinstance(value, tuple):
        return f"{text(value[0])}..{text(value[1])}"
    return ",".join(text(v) for v in value)


def argv(command: str, options: dict) -> list:
    args = [command.replace("_", "-")]
    for key, value in options.items():
        flag = "--" + key.replace("_", "-")
        if value is True:
            args.append(flag)
        elif value is not False:
            args += [flag, text(value)]
    return args


def cases():
    for command, _about, _hand, _draws, options in native.commands():
        if command not in VALID:
            continue
        valid = VALID[command]
        for key in valid:
            yield command, {k: v for k, v in valid.items() if k != key}
        takes = [(name, BAD[kind]) for name, kind, _help, _default in options if BAD[kind]]
        for name, bad in takes:
            for value in bad:
                yield command, {**valid, name: value}
        for (a, bad_a), (b, bad_b) in itertools.combinations(takes, 2):
            yield command, {**valid, a: bad_a[0], b: bad_b[0]}


def outcome_of_function(command: str, options: dict):
    try:
        getattr(handsynth, command)(**options)
    except handsynth.InputError as e:
        return 2, str(e)
    except handsynth.InternalError as e:
        return 1, str(e)
    return 0, ""


def outcome_of_binary(cli, tmp_path, command: str, options: dict):
    args = argv(command, options)
    if command == "chart":  # a chart is a picture: the command line needs a file for it
        args += ["--svg", str(tmp_path / "chart.svg")]
    done = cli.run(*args, "--format", "json")
    if done.returncode == 0:
        return 0, ""
    line = done.stderr.strip()
    assert line.startswith("error: ") and "\n" not in line, line
    return done.returncode, line[len("error: "):]


def test_every_refusal_is_the_command_lines(cli, tmp_path):
    compared = refused = 0
    differ = []
    for command, options in cases():
        mine = outcome_of_function(command, options)
        theirs = outcome_of_binary(cli, tmp_path, command, options)
        compared += 1
        refused += mine[0] != 0
        if mine != theirs:
            differ.append((" ".join(argv(command, options)), theirs, mine))
    assert not differ, "\n".join(f"{a}\n  command line: {t}\n  Python:       {m}" for a, t, m in differ[:10])
    # Not vacuous: most of the calls are refusals, and every command was tried.
    assert compared > 600 and refused > 400, (compared, refused)


@pytest.mark.parametrize(
    "options,first",
    [
        (dict(joints=[3, 3, 3], contact="point", contact_dof=[1, 1, 1]), "--contact"),
        (dict(joints=[3, 3, 3], contact_dof=[1, 1, 1], contact="point"), "--contact-dof"),
    ],
)
def test_the_option_given_first_is_named_first(options, first):
    with pytest.raises(handsynth.InputError) as raised:
        handsynth.mobility(**options)
    assert str(raised.value).startswith(f"the argument '{first}' cannot be used with")
