"""Type stubs of the native module (python/src/lib.rs). Exact numbers are texts "p/q"."""

from typing import List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

DEFAULT_TOL: float
VERSION: str

TextRows = List[List[str]]
Points = Union[npt.NDArray[np.float64], TextRows]
Report = Tuple[str, str, bool]

class NativePolytope:
    @property
    def dim(self) -> int: ...
    @property
    def source(self) -> str: ...
    def vertices(self) -> TextRows: ...
    def rays(self) -> TextRows: ...
    def input_vertices(self) -> TextRows: ...
    def input_rays(self) -> TextRows: ...
    def facets(self) -> List[Tuple[str, List[str]]]: ...
    def redundant_rows(self) -> List[int]: ...
    def f_vector(self) -> List[int]: ...
    def wachspress(
        self, x: List[str], gradient: bool = False, extend: bool = False
    ) -> Tuple[
        str, List[str], List[str], List[str], List[str], Optional[TextRows], List[int]
    ]: ...
    def wachspress_f64(
        self,
        points: npt.NDArray[np.float64],
        extend: bool = False,
        threads: Optional[int] = None,
    ) -> npt.NDArray[np.float64]: ...
    def wachspress_interval(
        self,
        points: Points,
        extend: bool = False,
        exact_fallback: bool = False,
        threads: Optional[int] = None,
    ) -> Tuple[
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.bool_],
        List[str],
    ]: ...
    def polar_dual(
        self, x: List[str]
    ) -> Tuple[TextRows, List[str], TextRows, List[str], TextRows, str]: ...
    def cdv_matrix(
        self, inertia: bool = True
    ) -> Tuple[
        int,
        List[Tuple[int, int]],
        List[Tuple[int, int, str]],
        Optional[Tuple[int, int, int, str, bool]],
        List[Tuple[str, bool]],
    ]: ...
    def check(
        self,
        points: Points,
        values: npt.NDArray[np.float64],
        tol: float,
        relative: bool = False,
        weights: bool = False,
        extend: bool = False,
    ) -> Report: ...
    def golden(
        self,
        points: Points,
        path: str,
        gradient: bool = False,
        extend: bool = False,
        notes: List[str] = ...,
    ) -> int: ...

class NativeCone:
    @staticmethod
    def from_rays(rays: TextRows) -> "NativeCone": ...
    @property
    def dim(self) -> int: ...
    def rays(self) -> TextRows: ...
    def vector_coordinates(self, v: List[str]) -> Tuple[str, List[str], str, List[int]]: ...

def read(path: str) -> NativePolytope: ...
def from_rows(kind: str, rows: TextRows, rays: TextRows = ...) -> NativePolytope: ...
def check_golden(
    path: str, values: npt.NDArray[np.float64], tol: float, relative: bool = False
) -> Report: ...
def _panic_for_test() -> None: ...
