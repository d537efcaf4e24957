"""One traced stability boundary (:class:`Boundary`) and writing boundaries to JSON or CSV."""
from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["Boundary", "write_boundaries"]


@dataclass
class Boundary:
    """One traced stability boundary in the (x, y) plane.

    Attributes
    ----------
    kind : {"oscillatory", "divergent"}
        ``H_{n-1} = 0`` with an imaginary pair ``±iω``, or ``a_n = 0``.
    x, y : ndarray
        Points on the curve (values of the two chart parameters).
    omega : ndarray
        Frequency of the crossing pair along the curve, as *time* frequency in
        the model's time unit: non-dimensional ``ω_ = V_ ω_s_`` for the
        non-dimensional models ((6.22), (6.40)), [rad/s] for ``rigid_wheel``.
        Zero on divergent boundaries.
    omega_s : ndarray
        The same as *path* frequency ``ω_s = ω / V`` (non-dimensional ``a ω_s``
        of (6.22), Figs 6.2-6.3; [rad/m] for ``rigid_wheel``).
    closed : bool
        True for a closed loop inside the box (first point repeated at the end).
    x_name, y_name : str
        The chart parameters.
    fixed : dict
        Values of all other parameters.
    residual : float
        Largest ``|g| / (max_i |a_i|)^deg`` over the points (``g = a_n`` or ``H_{n-1}``); for delay
        models the largest normalised residual of ``F(i omega_s) = 0``.
    stability : ndarray of bool or None
        Delay models (D-subdivision): True where one side of the curve has no unstable root (a true
        stability boundary), False where it separates unstable regions.  ``None`` for polynomial models.
    x_range, y_range : tuple
        The box of the trace.
    plane : object or None
        The boundary plane the curve was traced in (``model.boundary_plane``); it refines
        :meth:`crossings`.  ``None``: crossings are interpolated between the points.
    criticality : ndarray or None
        ``trace(..., criticality=True)``, oscillatory boundaries: per point the coefficient ``c`` of the
        amplitude equation ``dA/ds = Re lambda_s A + c A^order`` (:func:`shimmy_sym.criticality`; NaN where
        undefined); soft (supercritical) where ``c < 0`` and ``order > 1``.  None otherwise.
    criticality_order : int or None
        The order of that amplitude equation (3: analytic tyre characteristic, 2: brush, 0: dry friction).
    criticality_changes : list
        The points where the criticality changes sign along the curve (Bautin / generalised Hopf points,
        :class:`~shimmy_sym.nonlinear.criticality.SpecialPoint`).
    """

    kind: str
    x: np.ndarray
    y: np.ndarray
    omega: np.ndarray
    omega_s: np.ndarray
    closed: bool
    x_name: str
    y_name: str
    fixed: dict = field(default_factory=dict)
    residual: float = 0.0
    x_range: tuple = (0.0, 1.0)
    y_range: tuple = (0.0, 1.0)
    stability: np.ndarray | None = None
    plane: object = field(default=None, repr=False, compare=False)
    criticality: np.ndarray | None = None
    criticality_order: int | None = None
    criticality_changes: list = field(default_factory=list)

    @property
    def soft(self) -> np.ndarray | None:
        """Per point True where the onset is soft (supercritical), False where hard; None without criticality."""
        if self.criticality is None:
            return None
        if self.criticality_order is not None and self.criticality_order < 1:
            return np.zeros(len(self.criticality), dtype=bool)
        return np.asarray(self.criticality) < 0

    def __repr__(self):
        xs, ys = np.asarray(self.x), np.asarray(self.y)
        span = (f", {self.x_name} in [{xs.min():.4g}, {xs.max():.4g}], {self.y_name} in [{ys.min():.4g}, {ys.max():.4g}]"
                if len(xs) else "")
        return f"<Boundary {self.kind}: {len(xs)} points{span}{', closed' if self.closed else ''}>"

    def __len__(self):
        return len(self.x)

    def to_dict(self, speed_unit=None, frequency_unit=None) -> dict:
        """JSON-ready dict ``{kind, closed, x, y, omega, omega_s, x_name, y_name}``.

        Parameters
        ----------
        speed_unit, frequency_unit : None
            Accepted for the signature of the dimensional boundaries
            (:meth:`~shimmy_sym.dimensional.DimensionalBoundary.to_dict`) only: a non-dimensional curve has no
            physical units, so any other value is refused.
        """
        for name, value in (("speed_unit", speed_unit), ("frequency_unit", frequency_unit)):
            if value is not None:
                raise ValueError(f"{name}={value!r}: a non-dimensional boundary has no physical units; "
                                 "units apply to dimensional boundaries (trace_dimensional, --dimensional)")
        out = {"kind": self.kind, "closed": bool(self.closed), "x_name": self.x_name, "y_name": self.y_name,
               "x": self.x.tolist(), "y": self.y.tolist(), "omega": self.omega.tolist(),
               "omega_s": self.omega_s.tolist()}
        if self.stability is not None:
            out["stability"] = [bool(s) for s in self.stability]
        if self.criticality is not None:     # NaN (undefined) as None: valid JSON
            out["criticality"] = [float(c) if np.isfinite(c) else None for c in self.criticality]
            out["criticality_order"] = self.criticality_order
            out["criticality_changes"] = {"points": [p.to_dict() for p in self.criticality_changes]}
        return out

    def crossings(self, name: str, value: float) -> np.ndarray:
        """Where the curve crosses ``name = value`` (``name`` = x or y): the other coordinate, sorted.

        Found between traced points, then refined by Newton on the exact
        boundary equations with ``name`` held at ``value`` (``plane.refine``: the generated
        gradients), so the result is accurate to rounding, not to the step size.

        Parameters
        ----------
        name : str
            The chart parameter held fixed (``x_name`` or ``y_name``).
        value : float
            Its value.
        """
        if name == self.x_name:
            a, b = self.x, self.y
            ra, rb = np.ptp(self.x_range), np.ptp(self.y_range)
        elif name == self.y_name:
            a, b = self.y, self.x
            ra, rb = np.ptp(self.y_range), np.ptp(self.x_range)
        else:
            raise ValueError(f"{name!r} is neither {self.x_name!r} nor {self.y_name!r}")
        d = a - value
        n_pts = len(d) - 1 if self.closed else len(d)  # a closed curve repeats its first point
        on = b[:n_pts][d[:n_pts] == 0]  # traced points exactly on the line (e.g. box-edge ends)
        idx = np.nonzero(np.sign(d[:-1]) * np.sign(d[1:]) < 0)[0]
        w = d[idx] / (d[idx] - d[idx + 1])
        guesses = b[idx] + w * (b[idx + 1] - b[idx])
        if self.plane is None or len(guesses) == 0:
            return np.sort(np.concatenate([on, guesses]))
        omegas = self.omega_s[idx] + w * (self.omega_s[idx + 1] - self.omega_s[idx])
        # Newton must stay on this segment's branch: within one chord length of the guess
        reach = [math.hypot((a[i + 1] - a[i]) / ra, (b[i + 1] - b[i]) / rb) * rb for i in idx]
        refined = self.plane.refine(name == self.x_name, value, guesses, omegas, self.kind, reach)
        return np.sort(np.concatenate([on, refined]))


def write_boundaries(curves, path, speed_unit=None, frequency_unit=None) -> None:
    """Write traced boundaries to ``.json`` (a list of ``to_dict()``) or ``.csv`` (one row per point).

    CSV columns: ``curve, kind, closed`` and then the columns of ``to_dict()`` that hold one value per point,
    the two coordinates named after their parameters (``e, V, omega, omega_s``; on SI output with the unit,
    ``V [m/s], e [m], speed_m_s, ...``), as the JSON's ``x_name``/``y_name`` do.

    Parameters
    ----------
    curves : list of Boundary or DimensionalBoundary
    path : str or Path
        Output file; the suffix chooses the format.
    speed_unit : {"m/s", "km/h"}, optional
        Dimensional curves only: unit of a speed axis and of the speed column (``V [km/h]``, ``speed_km_h``).
    frequency_unit : {"Hz", "rad/s"}, optional
        Dimensional curves only: the time frequency in this unit only (``frequency_hz`` or ``omega_rad_s``;
        default both).
    """
    path = Path(path)
    if path.suffix.lower() not in (".json", ".csv"):
        raise ValueError(f"boundary file must end in .json or .csv, got {path.name!r}")
    dicts = [c.to_dict(speed_unit=speed_unit, frequency_unit=frequency_unit) for c in curves]
    if path.suffix.lower() == ".json":
        path.write_text(json.dumps(dicts))
        return
    if path.suffix.lower() != ".csv":
        raise ValueError(f"boundary file must end in .json or .csv, got {path.name!r}")
    keys = []          # per-point columns of any curve (e.g. criticality on oscillatory ones only), in order
    for d in dicts:
        keys += [k for k, v in d.items() if isinstance(v, list) and k not in keys]
    columns = [_column_name(dicts[0], k) for k in keys]
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["curve", "kind", "closed"] + columns)
        for i, d in enumerate(dicts):
            n = len(d["x"])
            for j in range(n):
                w.writerow([i, d["kind"], int(d["closed"])] + [_cell(d.get(c), j) for c in keys])


def _cell(values, j):
    """One CSV cell: the value's repr, empty where the curve has no such column or the value is undefined."""
    if values is None or values[j] is None:
        return ""
    return repr(float(values[j]))


def _column_name(d: dict, key: str) -> str:
    """CSV column of a per-point key: the coordinates ``x``/``y`` by their parameter (and unit, if any)."""
    if key in ("x", "y"):
        name, unit = d.get(f"{key}_name", key), d.get(f"{key}_unit")
        return f"{name} [{unit}]" if unit else name
    return key
