"""Exact generalized barycentric coordinates for Python: the polardual oracle.

``polardual`` computes Wachspress coordinates by the polar-dual construction of Ju,
Schaefer, Warren and Desbrun (SGP 2005) **exactly**, as :class:`fractions.Fraction`, in
any dimension; the same code evaluated in ``f64`` for numpy arrays; polar duals, vector
coordinates in cones and Colin de Verdière matrices; and the ``check`` report that judges
another implementation's numbers. Everything is computed by the Rust library ``polardual``
(this package is a thin layer over its public API); error messages are the text of the
command line's ``error:`` lines, raised as :class:`ValueError`.

Numbers given to any function may be ``int``, :class:`fractions.Fraction`, decimal or
``p/q`` strings (``"0.1"`` is exactly 1/10), or ``float`` (taken at its exact binary
value, ``Fraction(x)``, never rounded through text).

>>> from polardual import Polytope
>>> square = Polytope.from_vertices([[0, 0], [1, 0], [1, 1], [0, 1]])
>>> [str(b) for b in square.wachspress(["1/4", "1/2"]).coordinates]
['3/8', '1/8', '1/8', '3/8']
"""

from __future__ import annotations

import dataclasses
import decimal
import json
import math
import numbers
import os
from fractions import Fraction
from typing import Any, Dict, Iterable, Iterator, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _polardual as _native

__all__ = [
    "Polytope",
    "Cone",
    "Coordinates",
    "Enclosures",
    "Facet",
    "PolarDual",
    "VectorCoordinates",
    "CdvMatrix",
    "Inertia",
    "CheckReport",
    "check",
    "golden",
    "check_golden",
    "DEFAULT_TOL",
    "__version__",
]

__version__: str = _native.VERSION
#: The default tolerance of :func:`check` (the CLI's ``--tol`` default), ``1e-10``.
DEFAULT_TOL: float = _native.DEFAULT_TOL

Number = Union[int, Fraction, str, float, decimal.Decimal, numbers.Rational]


def _text(v: Any) -> str:
    """The exact text of one number, for the native module's parser."""
    if isinstance(v, (bool, np.bool_)):
        raise TypeError(f"{v!r} is a bool, not a number")
    if isinstance(v, str):
        return v
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        f = float(v)
        if not math.isfinite(f):
            # spelled as text, so that the message is the parser's, as for a file
            return repr(f)
        q = Fraction(f)  # the exact binary value of the float
        return f"{q.numerator}/{q.denominator}"
    if isinstance(v, decimal.Decimal):
        if not v.is_finite():
            return str(v)
        q = Fraction(v)
        return f"{q.numerator}/{q.denominator}"
    if isinstance(v, numbers.Rational):
        return f"{v.numerator}/{v.denominator}"
    raise TypeError(
        f"{v!r} ({type(v).__name__}) is not a number: give int, Fraction, str or float"
    )


def _row(r: Iterable[Any]) -> List[str]:
    if isinstance(r, np.ndarray):
        r = r.tolist()
    if isinstance(r, (str, bytes)):
        raise TypeError(f"a row must be a sequence of numbers, not {type(r).__name__}")
    return [_text(v) for v in r]


def _rows(rows: Iterable[Iterable[Any]]) -> List[List[str]]:
    if isinstance(rows, np.ndarray):
        rows = rows.tolist()
    return [_row(r) for r in rows]


def _q(s: str) -> Fraction:
    return Fraction(s)


def _qv(v: Sequence[str]) -> Tuple[Fraction, ...]:
    return tuple(Fraction(s) for s in v)


def _qvv(v: Sequence[Sequence[str]]) -> Tuple[Tuple[Fraction, ...], ...]:
    return tuple(_qv(r) for r in v)


@dataclasses.dataclass(frozen=True)
class Facet:
    """A facet inequality ``a·y ≤ b`` (primitive integer row)."""

    b: Fraction
    a: Tuple[Fraction, ...]


@dataclasses.dataclass(frozen=True)
class Coordinates:
    """Exact Wachspress weights and coordinates at one point.

    ``weights[i]`` is Warren's closed form of the weight ``w_i(x)`` (eq. (3)), equal to the
    volume of the dual pyramid over the dual facet of ``v_i`` (eq. (2)); ``coordinates`` are
    ``b_i = w_i / Σ w`` with ``Σ b_i = 1`` and ``Σ b_i v_i + Σ c_j r_j = x`` (eq. (1)).
    Entries follow the input's point rows (a redundant row gets 0), as ``coords --json``.
    On the boundary the weights are those of the smallest face in its own affine hull.
    """

    x: Tuple[Fraction, ...]
    location: str
    weights: Tuple[Fraction, ...]
    coordinates: Tuple[Fraction, ...]
    ray_weights: Tuple[Fraction, ...]
    ray_coordinates: Tuple[Fraction, ...]
    gradients: Optional[Tuple[Tuple[Fraction, ...], ...]]
    face: Tuple[int, ...]


@dataclasses.dataclass(frozen=True)
class Enclosures:
    """Certified enclosures of Wachspress coordinates at ``n`` points (``coords --interval``).

    For point ``k`` and input point row ``i``, ``lo[k, i] ≤ b_i(x_k) ≤ hi[k, i]`` holds for
    the exact coordinate ``b_i`` at the exact value of ``x_k``; the ``f64`` value that
    :meth:`Polytope.wachspress_f64` returns at the same point lies in it too. ``lo`` and
    ``hi`` are ``ndarray[n, m]`` (float64, one column per input point row, a redundant row
    ``[0, 0]``); an enclosure too wide to mean anything (near a pole of the exterior
    extension) is ``[-inf, inf]``. ``width[k]`` is the widest enclosure of point ``k``
    (coordinates and ray coordinates, the CLI's ``"max_width"``; ``inf`` when unbounded);
    ``exact[k]`` whether the point was evaluated exactly (``exact_fallback``), its
    enclosures then the tightest around the exact values (the value itself when it is a
    double). ``location[k]`` is ``"interior"``, ``"boundary"``, ``"vertex"`` or
    ``"exterior"``, decided exactly.

    ``lo, hi = p.wachspress_interval(points)`` unpacks the two bounds.
    """

    lo: np.ndarray
    hi: np.ndarray
    width: np.ndarray
    exact: np.ndarray
    location: Tuple[str, ...]

    def __iter__(self) -> Iterator[np.ndarray]:
        """``lo``, then ``hi``."""
        return iter((self.lo, self.hi))

    def contains(self, values: Any) -> np.ndarray:
        """``ndarray[n, m]`` of bool: where ``lo ≤ values ≤ hi`` (``values`` of shape
        ``[n, m]``, e.g. another implementation's floats at the same points)."""
        v = np.asarray(values, dtype=np.float64)
        if v.shape != self.lo.shape:
            raise ValueError(f"values: expected shape {self.lo.shape}, got {v.shape}")
        return (self.lo <= v) & (v <= self.hi)


@dataclasses.dataclass(frozen=True)
class PolarDual:
    """The polar dual ``d[P − x]`` and the quantities of eqs. (1)–(2).

    ``vertices[f] = a_f / ℓ_f(x)`` (one per facet of P, facet order); ``pyramid_weights[i]``
    is ``w_i = d · vol(conv(0, F*_i)) = α_i / |v_i − x|``, the dual pyramid over the dual
    facet ``F*_i`` of ``v_i`` (eq. (2));
    ``area_vectors[i] = A_i`` with ``Σ A_i + Σ B_j = 0`` (eq. (1), Stokes); ``volume`` is
    ``vol(d[P − x])``.
    """

    x: Tuple[Fraction, ...]
    vertices: Tuple[Tuple[Fraction, ...], ...]
    pyramid_weights: Tuple[Fraction, ...]
    area_vectors: Tuple[Tuple[Fraction, ...], ...]
    ray_weights: Tuple[Fraction, ...]
    ray_area_vectors: Tuple[Tuple[Fraction, ...], ...]
    volume: Fraction


@dataclasses.dataclass(frozen=True)
class VectorCoordinates:
    """Vector coordinates ``Σ_j mu_j r_j = omega · v`` in a pointed cone (eqs. (4)–(6)).

    ``omega`` is the dual-pyramid weight of the vertex ``−v`` of ``C − v`` (eq. (6)).
    """

    location: str
    mu: Tuple[Fraction, ...]
    omega: Fraction
    face: Tuple[int, ...]


@dataclasses.dataclass(frozen=True)
class Inertia:
    """A certified inertia ``(positive, zero, negative)``; ``verified``: the certificate was
    re-checked exactly; ``method``: ``"ldl"`` or ``"schur"``."""

    positive: int
    zero: int
    negative: int
    method: str
    verified: bool


@dataclasses.dataclass(frozen=True)
class CdvMatrix:
    """A Colin de Verdière matrix by the cone construction (eqs. (7), (8)).

    ``entries`` maps ``(i, j)`` to the exact entry (vertex indices in vertex order);
    ``matrix`` is a ``scipy.sparse.csr_array`` of the nearest floats when scipy is
    importable, else the same dict as ``entries``. ``inertia`` is certified exactly; for a
    3-polytope the theorem says ``(1, d, n − d − 1)``. ``checks``: the exact identities
    (symmetry, edge pattern, ``M V = 0``, row sums, total).
    """

    n: int
    edges: Tuple[Tuple[int, int], ...]
    entries: Dict[Tuple[int, int], Fraction]
    matrix: Any
    inertia: Optional[Inertia]
    checks: Dict[str, bool]

    def dense(self) -> List[List[Fraction]]:
        """The exact matrix as a list of rows."""
        m = [[Fraction(0)] * self.n for _ in range(self.n)]
        for (i, j), v in self.entries.items():
            m[i][j] = v
        return m


@dataclasses.dataclass(frozen=True)
class CheckReport:
    """The report of ``polardual check`` (``polardual::oracle::Report``).

    Errors are computed and compared with ``tol`` exactly; the numbers shown are the
    nearest floats. ``worst_point`` is the 0-based index of the worst point; ``worst`` its
    details (``x``, ``expected``, ``given`` as exact texts, ``entry``, ``error``, …);
    ``histogram`` the bins of the per-point errors as in the CLI's JSON; ``text`` the
    CLI's text report; ``json`` the CLI's JSON object.
    """

    points: int
    max_abs_error: float
    max_rel_error: float
    worst_point: Optional[int]
    beyond_tolerance: int
    first_beyond: Optional[int]
    histogram: Any
    passed: bool
    tol: float
    relative: bool
    weights: bool
    worst: Optional[Dict[str, Any]]
    text: str
    json: Dict[str, Any]

    def __bool__(self) -> bool:
        return self.passed


def _report(res: Tuple[str, str, bool]) -> CheckReport:
    js, text, passed = res
    o = json.loads(js)
    return CheckReport(
        points=o["points"],
        max_abs_error=float(o["max_abs_error"]),
        max_rel_error=float(o["max_rel_error"]),
        worst_point=o["worst_point"],
        beyond_tolerance=o["beyond_tolerance"],
        first_beyond=o.get("first_beyond"),
        histogram=o["histogram"],
        passed=passed,
        tol=float(o["tol"]),
        relative=o["relative"],
        weights=o["weights"],
        worst=o.get("worst"),
        text=text,
        json=o,
    )


def _points_arg(points: Any) -> Any:
    """Float arrays go to the native module as they are (each float is taken exactly there);
    anything else as exact texts."""
    if isinstance(points, np.ndarray) and points.dtype.kind == "f":
        a = np.ascontiguousarray(points, dtype=np.float64)
        if a.ndim == 1:
            a = a.reshape(-1, 1)  # the points of a segment
        if a.ndim != 2:
            raise ValueError(f"points: expected a 2-dimensional array, got shape {a.shape}")
        return a
    return _rows(points)


def _values_arg(values: Any) -> np.ndarray:
    a = np.asarray(values, dtype=np.float64)
    if a.ndim != 2:
        raise ValueError(f"values: expected a 2-dimensional array, got shape {a.shape}")
    return np.ascontiguousarray(a)


class Polytope:
    """A full-dimensional pointed convex polyhedron with exact combinatorics.

    Build one with :meth:`from_vertices`, :meth:`from_inequalities` or :meth:`read`.
    Vertices keep the order of the input rows that produced them; facets are primitive
    integer rows ``(b, a)`` meaning ``a·y ≤ b``.
    """

    __slots__ = ("_n",)

    def __init__(self, native: Any) -> None:
        self._n = native

    @classmethod
    def from_vertices(
        cls, rows: Iterable[Iterable[Number]], rays: Iterable[Iterable[Number]] = ()
    ) -> "Polytope":
        """The convex hull of the points ``rows`` (plus the cone of ``rays``), exactly.

        Messages name rows as lines of ``<vertices>``, numbered from 1 (rays after points).
        """
        return cls(_native.from_rows("V", _rows(rows), _rows(rays)))

    @classmethod
    def from_inequalities(cls, rows: Iterable[Iterable[Number]]) -> "Polytope":
        """The polyhedron ``{y : a·y ≤ b}`` of rows ``[b, a_1, …, a_d]`` (the JSON format's
        convention), exactly. Messages name rows as lines of ``<inequalities>``."""
        return cls(_native.from_rows("H", _rows(rows)))

    @classmethod
    def read(cls, path: Union[str, "os.PathLike[str]"]) -> "Polytope":
        """Reads a cdd ``.ine``/``.ext``, ``.off`` or ``.json`` file as ``polardual FILE``
        does; a bad file raises :class:`ValueError` with the CLI's message."""
        return cls(_native.read(os.fspath(path)))

    @property
    def dim(self) -> int:
        """The ambient dimension ``d``."""
        return self._n.dim

    @property
    def vertices(self) -> Tuple[Tuple[Fraction, ...], ...]:
        """The vertices, exactly."""
        return _qvv(self._n.vertices())

    @property
    def rays(self) -> Tuple[Tuple[Fraction, ...], ...]:
        """The extreme rays, as primitive integer directions."""
        return _qvv(self._n.rays())

    @property
    def input_vertices(self) -> Tuple[Tuple[Fraction, ...], ...]:
        """The points coordinates are reported for: the input's point rows in input order
        (including redundant ones, whose coordinate is 0), or the vertices for an
        H-representation — the ``"vertices"`` of ``coords --json``."""
        return _qvv(self._n.input_vertices())

    @property
    def facets(self) -> Tuple[Facet, ...]:
        """The facets ``a·y ≤ b``."""
        return tuple(Facet(_q(b), _qv(a)) for b, a in self._n.facets())

    @property
    def redundant_rows(self) -> Tuple[int, ...]:
        """The 0-based input rows that are neither vertices, extreme rays nor facets."""
        return tuple(self._n.redundant_rows())

    def f_vector(self, *, max_work: int = 1 << 28) -> Tuple[int, ...]:
        """``(f_0, …, f_{d−1})``: the number of faces of each dimension.

        The face lattice behind it can be exponentially large (the 15-dimensional cut
        polytope of K6 has 32 vertices, 368 facets and over a million faces): its work is
        charged before it is done, in units of one 64-bit word of an incidence set
        (``hull --out json --max-face-work``; the default is a few seconds), and
        ``ValueError`` is raised past ``max_work``.
        """
        return tuple(self._n.f_vector(max_work))

    def wachspress(
        self, x: Iterable[Number], *, gradient: bool = False, extend: bool = False
    ) -> Coordinates:
        """Exact Wachspress weights and coordinates at ``x`` (eqs. (2), (3)).

        ``gradient``: also ``∇b_i`` (interior and exterior points). ``extend``: outside P,
        the signed rational extension instead of an error. The same numbers as
        ``polardual coords FILE --at X --json``.
        """
        xs = _row(x)
        loc, w, b, rw, rc, g, face = self._n.wachspress(xs, gradient, extend)
        return Coordinates(
            x=tuple(Fraction(t) for t in xs),
            location=loc,
            weights=_qv(w),
            coordinates=_qv(b),
            ray_weights=_qv(rw),
            ray_coordinates=_qv(rc),
            gradients=None if g is None else _qvv(g),
            face=tuple(face),
        )

    def wachspress_f64(
        self, points: Any, *, extend: bool = False, threads: Optional[int] = None
    ) -> np.ndarray:
        """Wachspress coordinates of ``points`` (``ndarray[n, d]``) in ``f64``:
        ``ndarray[n, m]``, one column per input point row (as ``coords --f64``).

        The location and the combinatorics are decided exactly (each float is taken at its
        exact value); the closed form (eq. (3)) is evaluated in floating point. Runs on all
        cores (``threads`` to choose) with the GIL released. Ray coefficients of unbounded
        polyhedra are not included: use :meth:`wachspress`.
        """
        a = np.ascontiguousarray(points, dtype=np.float64)
        if a.ndim == 1 and self.dim == 1:
            a = a.reshape(-1, 1)
        if a.ndim != 2:
            raise ValueError(f"points: expected a 2-dimensional array, got shape {a.shape}")
        return self._n.wachspress_f64(a, extend, threads)

    def wachspress_interval(
        self,
        points: Any,
        *,
        extend: bool = False,
        exact_fallback: bool = False,
        threads: Optional[int] = None,
    ) -> Enclosures:
        """Certified enclosures ``[lo, hi]`` of the Wachspress coordinates of ``points``:
        :class:`Enclosures`, the numbers of ``coords --interval``.

        ``points``: a float array ``[n, d]`` (each float taken at its exact value) or rows
        of exact numbers (``int``, :class:`~fractions.Fraction`, ``"p/q"``, …). The
        location and the combinatorics are decided exactly, as for :meth:`wachspress_f64`;
        the closed form (eq. (3)) is evaluated on intervals with outward-rounded ``f64``
        bounds, so each enclosure contains the exact coordinate and the ``f64`` one.
        ``extend``: outside P, the exterior extension instead of an error.
        ``exact_fallback``: a point whose enclosure is too wide to be useful (near a pole
        of the exterior extension) is evaluated exactly instead and flagged in
        ``exact`` (``coords --interval=exact-fallback``). Runs on all cores (``threads``
        to choose) with the GIL released. Ray coefficients of unbounded polyhedra are not
        included: use :meth:`wachspress`.
        """
        pts = _points_arg(points)
        lo, hi, width, exact, location = self._n.wachspress_interval(
            pts, extend, exact_fallback, threads
        )
        return Enclosures(lo=lo, hi=hi, width=width, exact=exact, location=tuple(location))

    def polar_dual(self, x: Optional[Iterable[Number]] = None) -> PolarDual:
        """The polar dual ``d[P − x]`` (``x`` default 0, which must be interior): its
        vertices, pyramid weights (eq. (2)), area vectors (eq. (1)) and volume."""
        xs = _row(x) if x is not None else ["0"] * self.dim
        v, pw, av, rw, rav, vol = self._n.polar_dual(xs)
        return PolarDual(
            x=tuple(Fraction(t) for t in xs),
            vertices=_qvv(v),
            pyramid_weights=_qv(pw),
            area_vectors=_qvv(av),
            ray_weights=_qv(rw),
            ray_area_vectors=_qvv(rav),
            volume=_q(vol),
        )

    def cdv_matrix(self, *, inertia: bool = True) -> CdvMatrix:
        """The Colin de Verdière matrix by the cone construction (eqs. (7), (8)), with its
        exact checks and (``inertia=True``) its certified inertia, as ``polardual cdv``."""
        n, edges, entries, cert, checks = self._n.cdv_matrix(inertia)
        exact = {(i, j): Fraction(v) for i, j, v in entries}
        matrix: Any = exact
        try:
            import scipy.sparse as sp  # type: ignore[import-untyped]

            rows = [i for i, _, _ in entries]
            cols = [j for _, j, _ in entries]
            vals = [float(exact[(i, j)]) for i, j, _ in entries]
            matrix = sp.csr_array((vals, (rows, cols)), shape=(n, n))
        except ImportError:
            pass
        return CdvMatrix(
            n=n,
            edges=tuple(tuple(e) for e in edges),  # type: ignore[misc]
            entries=exact,
            matrix=matrix,
            inertia=None if cert is None else Inertia(*cert),
            checks=dict(checks),
        )

    def __repr__(self) -> str:
        return (
            f"Polytope(dim={self.dim}, vertices={len(self._n.vertices())}, "
            f"rays={len(self._n.rays())}, facets={len(self._n.facets())})"
        )


class Cone:
    """A full-dimensional pointed polyhedral cone with apex 0."""

    __slots__ = ("_n",)

    def __init__(self, native: Any) -> None:
        self._n = native

    @classmethod
    def from_rays(cls, rays: Iterable[Iterable[Number]]) -> "Cone":
        """The cone spanned by ``rays``; messages name rows as lines of ``<rays>``."""
        return cls(_native.NativeCone.from_rays(_rows(rays)))

    @property
    def dim(self) -> int:
        """The dimension."""
        return self._n.dim

    @property
    def rays(self) -> Tuple[Tuple[Fraction, ...], ...]:
        """The rays as given."""
        return _qvv(self._n.rays())

    def vector_coordinates(self, v: Iterable[Number]) -> VectorCoordinates:
        """``mu``, ``omega`` with ``Σ mu_j r_j = omega · v`` (eqs. (4)–(6)), one ``mu`` per
        ray as given (0 off the smallest face containing ``v``)."""
        loc, mu, omega, face = self._n.vector_coordinates(_row(v))
        return VectorCoordinates(loc, _qv(mu), _q(omega), tuple(face))


def check(
    polytope: Polytope,
    points: Any,
    values: Any,
    tol: float = DEFAULT_TOL,
    *,
    relative: bool = False,
    weights: bool = False,
    extend: bool = False,
) -> CheckReport:
    """Judges another implementation's ``values`` (``[n, m]``, one column per input point
    row) at ``points`` against the exact coordinates, as ``polardual check``.

    Each point and value is taken at its exact value; errors are exact, compared exactly
    with ``tol``. ``relative``: judge the relative error; ``weights``: ``values`` are
    unnormalized weights (normalized exactly first); ``extend``: judge points outside
    against the exterior extension. Returns a :class:`CheckReport` (truthy when passed).
    """
    return _report(
        polytope._n.check(
            _points_arg(points), _values_arg(values), float(tol), relative, weights, extend
        )
    )


def golden(
    polytope: Polytope,
    points: Any,
    path: Union[str, "os.PathLike[str]"],
    *,
    gradient: bool = False,
    extend: bool = False,
    notes: Sequence[str] = (),
) -> int:
    """Writes the exact golden file of ``points`` (the format of ``polardual golden``,
    ``docs/GOLDEN.md``) to ``path``, atomically; returns the number of points."""
    return polytope._n.golden(
        _points_arg(points), os.fspath(path), gradient, extend, list(notes)
    )


def check_golden(
    path: Union[str, "os.PathLike[str]"],
    values: Any,
    tol: float = DEFAULT_TOL,
    *,
    relative: bool = False,
) -> CheckReport:
    """Judges ``values`` against the exact coordinates of a golden file (written by
    :func:`golden` or ``polardual golden``), as ``polardual check --golden``."""
    return _report(
        _native.check_golden(os.fspath(path), _values_arg(values), float(tol), relative)
    )
