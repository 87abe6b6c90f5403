"""Type stubs of handsynth (written by crates/python/stubgen.py from the command layer)."""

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

class ContactsAnswer(Answer): ...
def contacts() -> ContactsAnswer:
    """The report's Table 1: the freedoms each contact leaves, in space and in the plane."""
    ...

class HandsAnswer(Answer): ...
def hands() -> HandsAnswer:
    """The catalogue of real hands (Stanford/JPL, Utah/MIT, Barrett, DLR II, Shadow, Allegro, LEAP, TriFinger) with their sources, through the report's conditions: mobility with every joint and with the couplings, and the report's verdict."""
    ...

class MobilityAnswer(Answer): ...
def mobility(*, joints: Optional[Union[int, Sequence[int], npt.NDArray[Any], range]] = None, contact_dof: Optional[Union[int, Sequence[int], npt.NDArray[Any], range]] = None, contact: Optional[str] = None, model: Optional[str] = None, generic: Optional[bool] = None, trials: Optional[int] = None, seed: Optional[int] = None, mobility: Optional[Union[int, Tuple[int, int], range]] = None, fingers: Optional[Union[int, Tuple[int, int], range]] = None, min_joints: Optional[int] = None, max_joints: Optional[int] = None, planar: Optional[bool] = None) -> MobilityAnswer:
    """Grübler's mobility of one hand and every admissibility condition, with its numbers."""
    ...

class SynthesizeAnswer(Answer): ...
def synthesize(*, contact_dof: Optional[Union[int, Tuple[int, int], range]] = None, contact: Optional[str] = None, mixed: Optional[bool] = None, count: Optional[bool] = None, explain: Optional[bool] = None, verify: Optional[bool] = None, trials: Optional[int] = None, seed: Optional[int] = None, mobility: Optional[Union[int, Tuple[int, int], range]] = None, fingers: Optional[Union[int, Tuple[int, int], range]] = None, min_joints: Optional[int] = None, max_joints: Optional[int] = None, planar: Optional[bool] = None) -> SynthesizeAnswer:
    """Enumerate every admissible hand structure. With no options: the report's Table 4."""
    ...

class PaperCheckAnswer(Answer): ...
def paper_check() -> PaperCheckAnswer:
    """The report's Tables 2-4 beside the computed ones, and its workspace criteria against the exact answer."""
    ...

class WorkspaceAnswer(Answer): ...
def workspace(*, hand: Union[Hand, SymmetricHand, None] = None, base_side: Optional[float] = None, links: Optional[Union[float, Sequence[float], npt.NDArray[Any], range]] = None, grasp_radius: Optional[float] = None, joint_limits: Optional[Union[Tuple[float, float], Sequence[Tuple[float, float]], npt.NDArray[Any], range]] = None, contact_limits: Optional[Tuple[float, float]] = None, object: Optional[str] = None, phi: Optional[float] = None, phi_range: Optional[Tuple[float, float]] = None, actuated: Optional[str] = None, characteristic_length: Optional[float] = None) -> WorkspaceAnswer:
    """The exact workspace of the object's reference point P at one orientation."""
    ...

class CriteriaAnswer(Answer): ...
def criteria(*, hand: Optional[SymmetricHand] = None, base_side: Optional[float] = None, links: Optional[Union[float, Sequence[float], npt.NDArray[Any], range]] = None) -> CriteriaAnswer:
    """The report's Eq. 24/25 ranges of the grasp radius l3 beside the exact ones."""
    ...

class ChartAnswer(Answer): ...
def chart(*, hand: Optional[SymmetricHand] = None, base_side: Optional[float] = None, links: Optional[Union[float, Sequence[float], npt.NDArray[Any], range]] = None, x: Optional[str] = None, phis: Optional[Union[float, Sequence[float], npt.NDArray[Any], range]] = None) -> ChartAnswer:
    """Design charts: l3 against φ (the exact feasible set and the report's Eq. 20 set), or against l1 + l2 or |l1 − l2| (the report's Eq. 20 hyperbolas)."""
    ...

def orientation(*, hand: Union[Hand, SymmetricHand, None] = None, base_side: Optional[float] = None, links: Optional[Union[float, Sequence[float], npt.NDArray[Any], range]] = None, grasp_radius: Optional[float] = None, joint_limits: Optional[Union[Tuple[float, float], Sequence[Tuple[float, float]], npt.NDArray[Any], range]] = None, contact_limits: Optional[Tuple[float, float]] = None, object: Optional[str] = None, profile: Optional[int] = None) -> OrientationAnswer:
    """The orientations φ at which the object can be held at all, as exact intervals."""
    ...

def atlas(*, hand: Optional[SymmetricHand] = None, base_side: Optional[float] = None, grasp_radius: Optional[float] = None, l1: Optional[Tuple[float, float]] = None, l2: Optional[Tuple[float, float]] = None, total_length: Optional[float] = None, ratio: Optional[Tuple[float, float]] = None, palm: Optional[Tuple[float, float]] = None, grid: Optional[int] = None, metric: Optional[str] = None, phi: Optional[float] = None, joint_limits: Optional[Union[Tuple[float, float], Sequence[Tuple[float, float]], npt.NDArray[Any], range]] = None, contact_limits: Optional[Tuple[float, float]] = None, object: Optional[str] = None) -> AtlasAnswer:
    """An atlas of designs: a metric of the report's symmetric hand over an N × N grid of (l1, l2), as CSV and a heat map."""
    ...

class OptimizeAnswer(Answer): ...
def optimize(*, hand: Union[Hand, SymmetricHand, None] = None, metric: Optional[str] = None, phi: Optional[float] = None, phi_range: Optional[Tuple[float, float]] = None, base_side: Optional[Union[float, Tuple[float, float]]] = None, links: Optional[Union[Sequence[Union[float, Tuple[float, float]]], npt.NDArray[Any], range]] = None, grasp_radius: Optional[Union[float, Tuple[float, float]]] = None, total_length: Optional[float] = None, actuated: Optional[str] = None, seed: Optional[int] = None, starts: Optional[int] = None, max_iterations: Optional[int] = None) -> OptimizeAnswer:
    """The dimensions of the report's symmetric hand that maximise a metric: every dimension given as a range A..B is a variable; seeded multi-start Nelder–Mead, beside the best cell of an atlas over the same space."""
    ...
