"""Writes python/handsynth/__init__.pyi, the package's type stubs, from the command layer's
option list (so the stubs name every command and option the functions take). Run with the
package installed: `python crates/python/stubgen.py`; a test holds the file to its output."""

import pathlib
import sys

import handsynth
from handsynth import _native

HEAD = '''"""Type stubs of handsynth (written by crates/python/stubgen.py from the command layer)."""

from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

class Error(ValueError): ...
class InputError(Error): ...
class InternalError(Error): ...

class Record:
    def __init__(self, data: Dict[str, Any]) -> None: ...
    def __getattr__(self, name: str) -> Any: ...
    def __getitem__(self, name: str) -> Any: ...
    def to_dict(self) -> Dict[str, Any]: ...

class Answer(Record):
    command: str
    def svg(self) -> str: ...
    def _repr_svg_(self) -> Optional[str]: ...

class AtlasAnswer(Answer):
    @property
    def values(self) -> npt.NDArray[np.float64]: ...
    @property
    def axes(self) -> Tuple[str, str]: ...
    @property
    def x(self) -> npt.NDArray[np.float64]: ...
    @property
    def y(self) -> npt.NDArray[np.float64]: ...
    def table_csv(self) -> str: ...

class OrientationAnswer(Answer):
    @property
    def profile_phi_deg(self) -> npt.NDArray[np.float64]: ...
    @property
    def profile_area(self) -> npt.NDArray[np.float64]: ...

class SymmetricHand:
    base_side: float
    links: Tuple[float, float]
    grasp_radius: float
    def __init__(self, base_side: float, links: Tuple[float, float], grasp_radius: float) -> None: ...
    def options(self) -> Dict[str, Any]: ...

class Hand:
    toml: str
    name: str
    def __init__(
        self,
        fingers: Optional[Sequence[Dict[str, Any]]] = ...,
        outline: Optional[Sequence[Tuple[float, float]]] = ...,
        *,
        toml: Optional[str] = ...,
        name: str = ...,
    ) -> None: ...
    @classmethod
    def from_toml(cls, text: str, name: str = ...) -> Hand: ...
    @classmethod
    def from_file(cls, path: Union[str, PathLike[str]]) -> Hand: ...

COMMANDS: List[str]

class Report:
    text: str
    files: Dict[str, str]
    sections: List[str]
    format: str
    path: Optional[str]
    def write(self, out: Union[str, PathLike[str]]) -> str: ...
    def _repr_html_(self) -> Optional[str]: ...
    def _repr_markdown_(self) -> Optional[str]: ...

def report(
    *,
    hand: Union[Hand, SymmetricHand, None] = None,
    base_side: Optional[float] = None,
    links: Optional[Union[float, Sequence[float]]] = None,
    grasp_radius: Optional[float] = None,
    joint_limits: Optional[Union[Tuple[float, float], Sequence[Tuple[float, float]]]] = None,
    contact_limits: Optional[Tuple[float, float]] = None,
    object: Optional[str] = None,
    out: Union[str, PathLike[str], None] = None,
    format: str = "text",
) -> Report:
    """The research report reproduced section by section for a hand (the command line's report)."""
    ...

def export(
    *,
    joints: Optional[Union[int, Sequence[int]]] = None,
    contact_dof: Optional[Union[int, Sequence[int]]] = None,
    contact: Optional[str] = None,
    model: Optional[str] = None,
    seed: Optional[int] = None,
    planar: Optional[bool] = None,
    hand: Union[Hand, SymmetricHand, None] = None,
    base_side: Optional[float] = None,
    links: Optional[Union[float, Sequence[float]]] = None,
    grasp_radius: Optional[float] = None,
    joint_limits: Optional[Union[Tuple[float, float], Sequence[Tuple[float, float]]]] = None,
    contact_limits: Optional[Tuple[float, float]] = None,
    object: Optional[str] = None,
    phi: Optional[float] = None,
    geometry: Union[str, PathLike[str], None] = None,
    format: str = "mjcf",
    out: Union[str, PathLike[str], None] = None,
) -> str:
    """A structure as a model a simulator loads (the command line's export)."""
    ...

def serve(addr: str = "127.0.0.1:8080") -> None:
    """Serves the web page and its JSON API until interrupted (the command line's serve)."""
    ...

def areas(annuli: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
def symmetric_areas(
    base_side: npt.ArrayLike, l1: npt.ArrayLike, l2: npt.ArrayLike, l3: npt.ArrayLike, phi_deg: npt.ArrayLike
) -> npt.NDArray[np.float64]: ...
'''

SPECIAL = {"atlas": "AtlasAnswer", "orientation": "OrientationAnswer"}


def typing(kind: str) -> str:
    """`int | tuple[int, int]` (the native side's words) in `typing`'s terms."""
    parts, depth, start = [], 0, 0
    for i, c in enumerate(kind):
        depth += {"[": 1, "]": -1}.get(c, 0)
        if depth == 0 and kind.startswith(" | ", i):
            parts.append(kind[start:i])
            start = i + 3
    parts.append(kind[start:])
    # A sequence may also be a NumPy array (of numbers) or a range; an integer range a range.
    extra = []
    if any(p.startswith("Sequence[") for p in parts):
        extra += ["npt.NDArray[Any]", "range"]
    elif kind == "int | tuple[int, int]":
        extra += ["range"]
    parts = [typing(p[9:-1]).join(["Sequence[", "]"]) if p.startswith("Sequence[") else p for p in parts]
    parts = [p.replace("tuple[", "Tuple[") for p in parts] + extra
    return parts[0] if len(parts) == 1 else f"Union[{', '.join(parts)}]"


def stub() -> str:
    out = [HEAD]
    for name, about, takes_hand, _draws, options in _native.commands():
        answer = SPECIAL.get(name, "".join(p.capitalize() for p in name.split("_")) + "Answer")
        if name not in SPECIAL:
            out.append(f"class {answer}(Answer): ...")
        params = []
        if takes_hand:
            params.append("hand: Union[Hand, SymmetricHand, None] = None")
        elif any(o[0] == "base_side" for o in options):
            params.append("hand: Optional[SymmetricHand] = None")
        for option, kind, _help, _default in options:
            params.append(f"{option}: Optional[{typing(kind)}] = None")
        signature = ", ".join(["*", *params]) if params else ""
        out.append(f"def {name}({signature}) -> {answer}:\n    \"\"\"{about}\"\"\"\n    ...\n")
    return "\n".join(out)


if __name__ == "__main__":
    path = pathlib.Path(__file__).parent / "python" / "handsynth" / "__init__.pyi"
    path.write_text(stub())
    print(f"wrote {path}", file=sys.stderr)
