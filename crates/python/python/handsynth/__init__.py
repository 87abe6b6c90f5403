"""handsynth: structural synthesis and workspace analysis of multi-fingered robot hands.

Every command of the command line is a function here, with keyword arguments named as its
options (underscores for dashes)::

    import handsynth
    handsynth.mobility(joints=[1, 1, 6], contact="point-friction").mobility
    handsynth.workspace(hand=handsynth.SymmetricHand(1, (0.6, 0.4), 0.3), phi=20).svg()

Each returns an answer object: its JSON fields as attributes, ``to_dict()`` the command's
``--format json`` exactly, ``svg()`` its picture where it has one (a notebook shows it). Bad
values raise :class:`InputError` (a ``ValueError``) with the command line's one-line message;
values of the wrong type raise ``TypeError``.

The area kernels run over NumPy arrays on all cores: :func:`areas` (annuli) and
:func:`symmetric_areas` (the report's hand).
"""

from __future__ import annotations

import csv
import inspect
import io
import os
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple

import numpy as np

from . import _native
from ._native import Error, InputError, InternalError

__all__ = [
    "Error",
    "InputError",
    "InternalError",
    "Answer",
    "Record",
    "Hand",
    "SymmetricHand",
    "Report",
    "areas",
    "symmetric_areas",
    "report",
    "export",
    "serve",
]


class Record:
    """A JSON object of an answer: its keys are attributes (nested objects are records, lists of
    objects lists of records); ``to_dict()`` gives the JSON back."""

    __slots__ = ("_data",)

    def __init__(self, data: Dict[str, Any]):
        self._data = data

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            # (Not a field, but a slot not set yet: copy and pickle look them up first.)
            raise AttributeError(name)
        try:
            return _wrap(self._data[name])
        except KeyError:
            raise AttributeError(
                f"{type(self).__name__} has no field '{name}' (fields: {', '.join(self._data)})"
            ) from None

    def __getitem__(self, name: str) -> Any:
        return _wrap(self._data[name])

    def __dir__(self) -> List[str]:
        return sorted(set(super().__dir__()) | set(self._data))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Record) and self._data == other._data

    def __repr__(self) -> str:
        fields = ", ".join(f"{k}={v!r}" for k, v in list(self._data.items())[:6])
        more = ", …" if len(self._data) > 6 else ""
        return f"{type(self).__name__}({fields}{more})"

    def to_dict(self) -> Dict[str, Any]:
        """The JSON object, as plain dicts, lists and numbers (a copy)."""
        import copy

        return copy.deepcopy(self._data)

    def __getstate__(self) -> Dict[str, Any]:
        return {name: getattr(self, name) for name in _slots(type(self)) if hasattr(self, name)}

    def __setstate__(self, state: Dict[str, Any]) -> None:
        for name, value in state.items():
            object.__setattr__(self, name, value)

    def __copy__(self) -> "Record":
        twin = object.__new__(type(self))
        twin.__setstate__(self.__getstate__())
        return twin

    def __deepcopy__(self, memo: Dict[int, Any]) -> "Record":
        import copy

        twin = object.__new__(type(self))
        twin.__setstate__(copy.deepcopy(self.__getstate__(), memo))
        return twin


def _slots(cls: type) -> List[str]:
    return [name for klass in cls.__mro__ for name in getattr(klass, "__slots__", ())]


def _wrap(value: Any) -> Any:
    if isinstance(value, dict):
        return Record(value)
    if isinstance(value, list):
        return [_wrap(v) for v in value]
    return value


class Answer(Record):
    """A command's answer. ``to_dict()`` equals the command line's ``--format json``."""

    __slots__ = ("_svg", "_csv")
    #: The command that answered.
    command: str = ""

    def __init__(self, data: Dict[str, Any], svg: Optional[str], table: Optional[str]):
        super().__init__(data)
        object.__setattr__(self, "_svg", svg)
        object.__setattr__(self, "_csv", table)

    def svg(self) -> str:
        """The answer's picture, as SVG text (what the command line writes with ``--svg``)."""
        if self._svg is None:
            raise AttributeError(f"'{self.command}' answers have no picture")
        return self._svg

    def _repr_svg_(self) -> Optional[str]:
        return self._svg


class AtlasAnswer(Answer):
    """``atlas``'s answer, with its grid of values as a 2-D array and its axes."""

    # The grid parsed from the CSV, on first use.
    __slots__ = ("_parsed",)

    def _grid(self) -> Tuple[Tuple[str, str], np.ndarray, np.ndarray, np.ndarray]:
        if hasattr(self, "_parsed"):
            return self._parsed
        text = self._csv or ""
        header = text.split("\n", 1)[0].split(",")
        data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2)
        n = int(self._data["grid"])
        # Row-major: the first axis varies slowest (the CSV's own order), N × N whatever the
        # values (an axis of one value repeats it).
        x = data[::n, 0] if len(data) else np.array([])
        y = data[:n, 1] if len(data) else np.array([])
        values = data[:, -1].reshape(n, n).T if len(data) == n * n else np.full((n, n), np.nan)
        grid = ((header[0], header[1]), x, y, values)
        object.__setattr__(self, "_parsed", grid)
        return grid

    @property
    def values(self) -> np.ndarray:
        """The metric over the grid: ``values[j, i]`` at ``x[i]``, ``y[j]`` (N × N)."""
        return self._grid()[3]

    @property
    def axes(self) -> Tuple[str, str]:
        """The names of the grid's two axes (the CSV's first two columns)."""
        return self._grid()[0]

    @property
    def x(self) -> np.ndarray:
        """The first axis's N values."""
        return self._grid()[1]

    @property
    def y(self) -> np.ndarray:
        """The second axis's N values."""
        return self._grid()[2]

    def table_csv(self) -> str:
        """The grid as CSV (what the command line writes with ``--csv``)."""
        return self._csv or ""


class OrientationAnswer(Answer):
    """``orientation``'s answer; with ``profile=N``, the area profile as arrays."""

    __slots__ = ()

    @property
    def profile_phi_deg(self) -> np.ndarray:
        """The profile's orientations, degrees (empty without ``profile``)."""
        return np.array([p["phi_deg"] for p in self._data.get("profile") or []], dtype=float)

    @property
    def profile_area(self) -> np.ndarray:
        """The workspace's area at each of the profile's orientations."""
        return np.array([p["area"] for p in self._data.get("profile") or []], dtype=float)


class SymmetricHand:
    """The report's symmetric hand: base triangle of side ``base_side``, every finger's links
    ``links = (l1, l2)``, the grasp triangle's circumradius ``grasp_radius``. Given as
    ``hand=`` it stands for the options ``base_side``, ``links`` and ``grasp_radius``."""

    def __init__(self, base_side: float, links: Tuple[float, float], grasp_radius: float):
        self.base_side = base_side
        self.links = tuple(links)
        self.grasp_radius = grasp_radius

    def options(self) -> Dict[str, Any]:
        """The command options it stands for."""
        return {"base_side": self.base_side, "links": self.links, "grasp_radius": self.grasp_radius}

    def __repr__(self) -> str:
        return f"SymmetricHand(base_side={self.base_side!r}, links={self.links!r}, grasp_radius={self.grasp_radius!r})"


class Hand:
    """A planar hand from a hand file (TOML: ``[[finger]]`` tables of ``base``, ``links``,
    ``contact``, and optionally ``joint_limits_deg``, ``contact_limits_deg``, ``actuated``; an
    ``[object]`` table with an ``outline``), checked as the commands check it.

    ``Hand(fingers=[{"base": (0, 0), "links": (0.6, 0.4), "contact": (0.3, 0)}, …],
    outline=[(x, y), …])`` writes the file from Python values."""

    def __init__(
        self,
        fingers: Optional[Sequence[Dict[str, Any]]] = None,
        outline: Optional[Sequence[Tuple[float, float]]] = None,
        *,
        toml: Optional[str] = None,
        name: str = "hand.toml",
    ):
        if toml is None:
            if fingers is None:
                raise TypeError("Hand() takes fingers=[…] or toml=text")
            toml = _hand_toml(fingers, outline)
        elif fingers is not None or outline is not None:
            raise TypeError("Hand() takes fingers=[…] or toml=text, not both")
        _native.check_hand(name, toml)
        self.toml = toml
        self.name = name

    @classmethod
    def from_toml(cls, text: str, name: str = "hand.toml") -> "Hand":
        """The hand a hand file's text describes."""
        return cls(toml=text, name=name)

    @classmethod
    def from_file(cls, path: "os.PathLike[str] | str") -> "Hand":
        """The hand of the hand file at ``path``."""
        name = os.fspath(path)
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except UnicodeDecodeError:
            why = "stream did not contain valid UTF-8"
            raise InputError(_native.readable(f"cannot read hand file '{name}': {why}")) from None
        except OSError as e:
            why = f"{e.strerror} (os error {e.errno})"
            raise InputError(_native.readable(f"cannot read hand file '{name}': {why}")) from None
        return cls(toml=text, name=name)

    def __repr__(self) -> str:
        return f"Hand.from_toml(<{self.name}>)"


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, np.integer, np.floating)):
        return repr(float(value)) if isinstance(value, (float, np.floating)) else str(int(value))
    if isinstance(value, str):
        import json

        return json.dumps(value)
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"Hand(): a hand file holds numbers, strings and lists, not {type(value).__name__}")


def _hand_toml(fingers: Sequence[Dict[str, Any]], outline: Optional[Sequence[Any]]) -> str:
    lines: List[str] = []
    for finger in fingers:
        if not isinstance(finger, dict):
            raise TypeError(f"Hand(): each finger is a dict of its keys, not {type(finger).__name__}")
        lines.append("[[finger]]")
        for key in finger:
            if not (isinstance(key, str) and key.replace("_", "").isalnum() and key.isascii()):
                raise TypeError(f"Hand(): a finger's keys are names such as 'links', not {key!r}")
        lines.extend(f"{key} = {_toml_value(value)}" for key, value in finger.items())
        lines.append("")
    if outline is not None:
        lines += ["[object]", f"outline = {_toml_value(outline)}", ""]
    return "\n".join(lines)


def _plain(value: Any) -> Any:
    """NumPy arrays and scalars, and ranges, as the lists and numbers they hold."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, range):
        return list(value)
    if isinstance(value, (list, tuple)):
        return type(value)(_plain(v) for v in value)
    return value


_ANSWERS = {"atlas": AtlasAnswer, "orientation": OrientationAnswer}


def _answer_class(command: str) -> type:
    base = _ANSWERS.get(command, Answer)
    name = "".join(part.capitalize() for part in command.split("_")) + "Answer"
    if base is not Answer:
        base.command = command
        return base
    # (Named in the module, so that pickle finds it.)
    cls = type(name, (Answer,), {"__slots__": (), "command": command, "__doc__": f"``{command}``'s answer."})
    cls.__module__ = __name__
    globals()[name] = cls
    return cls


def _make_command(name: str, about: str, takes_hand: bool, options: List[Tuple[str, str, str, Optional[str]]]):
    answer_class = _answer_class(name)
    symmetric = any(o[0] == "base_side" for o in options)
    command = name.replace("_", "-")

    names = {o[0] for o in options}
    ranges = {o[0] for o in options if o[1] == "int | tuple[int, int]"}

    def _range_option(function: str, key: str, value: Any) -> Any:
        """A Python ``range`` for an integer range option: ``range(3, 7)`` is ``3..6``."""
        if key in ranges and isinstance(value, range):
            if value.step != 1 or len(value) == 0:
                raise TypeError(f"{function}(): {key} takes a non-empty range of step 1, not {value!r}")
            return (value.start, value.stop - 1)
        return value

    def call(**kwargs: Any) -> Answer:
        hand = kwargs.pop("hand", None)
        file = None
        if isinstance(hand, SymmetricHand):
            # Only the dimensions the command takes (atlas sweeps the links itself).
            for key, value in hand.options().items():
                if key not in names:
                    continue
                if kwargs.get(key) is not None:
                    raise TypeError(f"{name}(): {key} given twice (by hand= and by itself)")
                kwargs[key] = value
        elif isinstance(hand, Hand) and takes_hand:
            file = (hand.name, hand.toml)
        elif hand is not None:
            takes = "a Hand or a SymmetricHand" if takes_hand else "a SymmetricHand"
            raise TypeError(f"{name}(): hand takes {takes}, not {type(hand).__name__}")
        kwargs = {key: _plain(_range_option(name, key, value)) for key, value in kwargs.items()}
        data, svg, table = _native.run(command, kwargs, file)
        import json

        return answer_class(json.loads(data), svg, table)

    params = []
    if takes_hand or symmetric:
        params.append(inspect.Parameter("hand", inspect.Parameter.KEYWORD_ONLY, default=None))
    for option, kind, _help, _default in options:
        params.append(inspect.Parameter(option, inspect.Parameter.KEYWORD_ONLY, default=None))
    signature = inspect.Signature(params, return_annotation=answer_class)

    def function(*args: Any, **kwargs: Any) -> Answer:
        try:
            signature.bind(*args, **kwargs)  # (refuses what the signature does not take)
        except TypeError as e:
            raise TypeError(f"{name}(): {e}") from None
        # In the order given: the first bad value named is the one the command line names.
        return call(**kwargs)

    function.__name__ = name
    function.__qualname__ = name
    function.__signature__ = signature  # type: ignore[attr-defined]
    doc = [about, "", "Keyword arguments (the command line's options, underscores for dashes):", ""]
    if takes_hand or symmetric:
        hands = "a Hand or a SymmetricHand" if takes_hand else "a SymmetricHand"
        doc.append(f"hand ({hands}): the hand, instead of its options")
    for option, kind, help_text, default in options:
        tail = f" (default {default})" if default is not None else ""
        doc.append(f"{option} ({kind}): {help_text}{tail}")
    function.__doc__ = "\n".join(doc)
    return function


COMMANDS: List[str] = []
for _name, _about, _takes_hand, _draws, _options in _native.commands():
    globals()[_name] = _make_command(_name, _about, _takes_hand, _options)
    COMMANDS.append(_name)
    __all__.append(_name)


class Report:
    """The research report reproduced for a hand (the command line's ``report``).

    ``text`` is the page — one self-contained HTML page (``format="text"``, as on the command
    line) or Markdown (``format="md"``) — ``files`` the SVG files a Markdown page links to, by
    name, and ``sections`` the sections' titles. ``write(folder)`` writes it as ``report --out``
    does; a notebook shows it."""

    __slots__ = ("text", "files", "sections", "format", "path")

    def __init__(self, text: str, files: Dict[str, str], sections: List[str], format: str):
        self.text = text
        self.files = files
        self.sections = sections
        self.format = format
        self.path: Optional[str] = None

    def write(self, out: Any) -> str:
        """Writes the page into the folder ``out`` (created if missing) as ``index.html`` or
        ``index.md`` with its pictures beside it, each file whole or not at all; returns the
        page's path."""
        folder = os.fspath(out)
        if folder == "":
            raise InputError("invalid value '' for '--out': expected a folder")
        if os.path.exists(folder) and not os.path.isdir(folder):
            raise InputError(_native.readable(f"invalid value '{folder}' for '--out': it exists and is not a folder"))
        try:
            os.makedirs(folder, exist_ok=True)
        except OSError as e:
            raise InputError(
                _native.readable(f"invalid value '{folder}' for '--out': cannot create the folder: {e.strerror}")
            ) from None
        # The pictures first: the page never links to a file that is not there yet.
        for name, svg in self.files.items():
            _write_whole(os.path.join(folder, name), svg)
        self.path = os.path.join(folder, "index.md" if self.format == "md" else "index.html")
        _write_whole(self.path, self.text)
        return self.path

    def _repr_html_(self) -> Optional[str]:
        return self.text if self.format == "text" else None

    def _repr_markdown_(self) -> Optional[str]:
        return self.text if self.format == "md" else None

    def __repr__(self) -> str:
        return f"<handsynth.Report: {len(self.sections)} sections, {self.format}>"


def _write_whole(path: str, text: str) -> None:
    """Writes ``text`` into ``path`` through a file beside it, renamed over it when complete."""
    partial = f"{path}.{os.getpid()}.tmp"
    try:
        with open(partial, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(partial, path)
    except OSError as e:
        if os.path.exists(partial):
            os.remove(partial)
        raise InputError(_native.readable(f"cannot write '{path}': {e.strerror}")) from None


def _hand_and_options(function: str, hand: Any, options: Dict[str, Any]) -> Tuple[Dict[str, Any], Any]:
    """The hand options with a SymmetricHand's merged in, and a Hand's file ``(name, text)``."""
    if isinstance(hand, SymmetricHand):
        for key, value in hand.options().items():
            if key in options:
                raise TypeError(f"{function}(): {key} given twice (by hand= and by itself)")
            options[key] = _plain(value)
        return options, None
    if isinstance(hand, Hand):
        return options, (hand.name, hand.toml)
    if hand is not None:
        raise TypeError(f"{function}(): hand takes a Hand or a SymmetricHand, not {type(hand).__name__}")
    return options, None


def report(
    *,
    hand: Any = None,
    base_side: Any = None,
    links: Any = None,
    grasp_radius: Any = None,
    joint_limits: Any = None,
    contact_limits: Any = None,
    object: Any = None,
    out: Any = None,
    format: str = "text",
) -> Report:
    """The research report reproduced section by section for a hand — Table 1, Tables 2-4
    recomputed with every difference explained, the closed form, the hand's workspace, the
    orientation profile, the design charts and the counterexamples — the command line's
    ``report``. The hand: ``hand`` (a Hand or a SymmetricHand) or the symmetric hand's options,
    the report's default hand (L = 1, links 0.6, 0.4, grasp radius 0.5) where a dimension is not
    given. ``format``: ``"text"`` (an HTML page, the command line's default) or ``"md"``
    (Markdown with its SVG files beside it). With ``out``, written into that folder
    (:meth:`Report.write`)."""
    if not isinstance(format, str):
        raise TypeError(f"report(): format takes str, not {type(format).__name__}")
    if format not in ("text", "md"):
        raise InputError(_native.readable(
            f"invalid value '{format}' for '--format': the report is a document: expected text "
            "(the default, an HTML page) or md (Markdown with its SVG files beside it)"
        ))
    given = dict(base_side=base_side, links=links, grasp_radius=grasp_radius,
                 joint_limits=joint_limits, contact_limits=contact_limits, object=object)
    options, file = _hand_and_options("report", hand, {k: _plain(v) for k, v in given.items() if v is not None})
    text, files, sections = _native.report(options, file, format == "md")
    answer = Report(text, dict(files), list(sections), format)
    if out is not None:
        answer.write(out)
    return answer


def export(
    *,
    joints: Any = None,
    contact_dof: Any = None,
    contact: Any = None,
    model: Any = None,
    seed: Any = None,
    planar: Any = None,
    hand: Any = None,
    base_side: Any = None,
    links: Any = None,
    grasp_radius: Any = None,
    joint_limits: Any = None,
    contact_limits: Any = None,
    object: Any = None,
    phi: Any = None,
    geometry: Any = None,
    format: str = "mjcf",
    out: Any = None,
) -> str:
    """A structure as a model a simulator loads — the command line's ``export``: ``joints``
    with ``contact`` or ``contact_dof``, or a catalogued hand ``model``, on the generic geometry
    of ``seed`` (as ``mobility(generic=True)``'s first instance). ``format``: ``"mjcf"``
    (MuJoCo: the hand holding its object, each contact the joints of its freedoms closed by a
    weld, couplings as joint equalities, the pose its first keyframe) or ``"urdf"`` (the open
    hand). Or a planar hand, ``hand`` (a Hand or a SymmetricHand), holding its object at the
    witness pose of orientation ``phi`` (degrees, default 0), or the symmetric hand's options
    (``base_side``, ``links``, ``grasp_radius``, ``joint_limits``, ``contact_limits``, ``object``)
    as the command line takes them. Returns the model's text; with
    ``out``, also writes it there (whole or not at all). Or ``geometry``: given joint axes and
    contact frames, a path to the TOML ``export --geometry`` reads (ARCHITECTURE.md)."""
    if not isinstance(format, str):
        raise TypeError(f"export(): format takes str, not {type(format).__name__}")
    if format not in ("mjcf", "urdf"):
        raise InputError(
            _native.readable(f"invalid value '{format}' for '--format': export writes a model: expected mjcf (MuJoCo) or urdf")
        )
    given = dict(joints=joints, contact_dof=contact_dof, contact=contact, model=model, seed=seed, planar=planar)
    options = {k: _plain(v) for k, v in given.items() if v is not None}
    shape = dict(base_side=base_side, links=links, grasp_radius=grasp_radius,
                 joint_limits=joint_limits, contact_limits=contact_limits, object=object)
    hand_options = {k: _plain(v) for k, v in shape.items() if v is not None}
    posed = hand is not None or bool(hand_options)
    if (posed or geometry is not None) and options:
        raise TypeError(f"export(): {', '.join(options)} describe a structure: not with a hand or a geometry")
    if phi is not None and not posed:
        raise TypeError("export(): phi poses a planar hand: give hand= or the hand's options")
    if geometry is not None:
        if posed:
            raise TypeError("export(): geometry takes no hand")
        if not isinstance(geometry, (str, os.PathLike)):
            raise TypeError(f"export(): geometry takes a path, not {type(geometry).__name__}")
        path = os.fspath(geometry)
        try:
            with open(path, "rb") as f:
                raw = f.read()
        except OSError as e:
            raise InputError(_native.readable(f"cannot read geometry file '{path}': {e.strerror} (os error {e.errno})")) from None
        try:
            text_in = raw.decode("utf-8")
        except UnicodeDecodeError:
            raise InputError(_native.readable(f"cannot read geometry file '{path}': stream did not contain valid UTF-8")) from None
        text = _native.export_geometry(path, text_in, format == "mjcf")
    elif posed:
        hand_options, file = _hand_and_options("export", hand, hand_options)
        text = _native.export_hand(hand_options, file, _plain(phi), format == "mjcf")
    else:
        text, _dofs, _mobility, _total = _native.export(options, format == "mjcf")
    if out is not None:
        _write_whole(os.fspath(out), text)
    return text


def serve(addr: str = "127.0.0.1:8080") -> None:
    """Serves the web page and its JSON API on ``addr`` (``IP:PORT``; port 0 picks a free one)
    until interrupted (Ctrl-C raises ``KeyboardInterrupt``) — the command line's ``serve``. It
    prints the address it listens on."""
    if not isinstance(addr, str):
        raise TypeError(f"serve(): addr takes str, not {type(addr).__name__}")
    _native.serve(addr)


def areas(annuli: Any) -> np.ndarray:
    """The area of the intersection of each design's annuli.

    ``annuli``: a float64 array of shape ``(N, k, 4)`` — per design, per finger, the centre's
    ``x`` and ``y``, the inner and the outer radius. Returns ``N`` areas, computed by the
    command line's area kernel on all cores with the GIL released (each design decided with the
    tolerance of its size, the largest ``|centre| + outer``)."""
    array = _real_array("areas", "annuli", annuli)
    if array.ndim != 3:
        raise InputError(
            f"invalid value for 'annuli': {array.ndim} dimension(s), expected 3: (N, k, 4)"
        )
    return _native.areas(array)


def symmetric_areas(base_side: Any, l1: Any, l2: Any, l3: Any, phi_deg: Any) -> np.ndarray:
    """The workspace area of the report's symmetric hand (base side, links ``l1``, ``l2``,
    grasp radius ``l3``) at orientation ``phi_deg`` (degrees), over NumPy arrays (or numbers)
    that broadcast together; the result has their broadcast shape. On all cores, the GIL
    released; each design is checked as ``workspace`` checks it."""
    given = {"base_side": base_side, "l1": l1, "l2": l2, "l3": l3, "phi_deg": phi_deg}
    real = [_real_array("symmetric_areas", k, v) for k, v in given.items()]
    try:
        arrays = np.broadcast_arrays(*real)
    except ValueError:
        shapes = ", ".join(f"{k} {a.shape}" for k, a in zip(given, real))
        raise InputError(f"symmetric_areas: the arrays do not broadcast together: {shapes}") from None
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(a.reshape(-1), dtype=np.float64) for a in arrays]
    try:
        return _native.symmetric_areas(*flat).reshape(shape)
    except InputError as e:
        # The design's index in the broadcast shape, not in the flattened arrays.
        message = str(e)
        head, _, rest = message.partition(": ")
        if head.startswith("design ") and head[7:].isdigit() and len(shape) > 1:
            index = np.unravel_index(int(head[7:]), shape)
            message = f"design {tuple(int(i) for i in index)}: {rest}"
        raise InputError(message) from None


def _real_array(function: str, name: str, value: Any) -> np.ndarray:
    """`value` as a float64 array, refused (TypeError) unless it holds real numbers."""
    if value is None or isinstance(value, (str, bytes)):
        raise TypeError(f"{function}(): {name} takes an array of real numbers, not {type(value).__name__}")
    try:
        array = np.asarray(value)
    except (TypeError, ValueError):
        raise TypeError(f"{function}(): {name} takes an array of real numbers") from None
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{function}(): {name} takes an array of real numbers, not {array.dtype} values")
    return np.asarray(array, dtype=np.float64)
