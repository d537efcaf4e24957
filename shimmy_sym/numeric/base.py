"""One interface for every linear model: polynomial, delay (tyre memory) and user-defined.

Everything above the model layer (tracing, charts, energy, non-linear analysis, the CLI) talks to a
:class:`LinearModel` and never asks which kind it is: a capability that a kind lacks raises a clear
``ValueError`` from the model itself.
"""
from __future__ import annotations

import abc

import numpy as np

from shimmy_sym.limits import check_memory
from shimmy_sym.numeric.parameters import ParameterSpec

__all__ = ["LinearModel", "require_model", "real_values", "SPEED_RANGE"]


#: speeds V (non-dimensional, (6.10)/(6.40)) of the book's models at which their stability verdicts and root
#: counts are verified (tests/test_robustness_api.py: the verdict, the count and, for tyre memory, the spectral
#: count agree on a log grid over the range).  Beyond it the characteristic coefficients span more than a
#: double resolves: a_0 = sigma V^2 of the trailing wheel underflows to 0 below V ~ 1e-162 (read as "not
#: stable"), and at V = 1e12 the Von Schlippe counts disagree.  Realistic speeds are 0.01..100.
SPEED_RANGE = (1e-6, 1e6)


def _is_complex(value) -> bool:
    """A complex scalar, a complex array, or a (nested) list holding a complex number."""
    if isinstance(value, (complex, np.complexfloating)):
        return True
    dtype = getattr(value, "dtype", None)
    if isinstance(dtype, np.dtype) and dtype != object:
        return dtype.kind == "c"
    if isinstance(value, (list, tuple, np.ndarray)):
        try:
            items = np.asarray(value, dtype=object).ravel()
        except (TypeError, ValueError):
            return False
        return any(isinstance(v, (complex, np.complexfloating)) or getattr(getattr(v, "dtype", None), "kind", "") == "c"
                   for v in items)
    return False


def real_values(name: str, value, required_note: str = "") -> np.ndarray:
    """The one conversion of a parameter value to a float array, shared by every entry point.

    ``Model.is_stable`` and the other evaluations, and the axes of :func:`shimmy_sym.sweep`, apply the same
    rule: a masked array is refused (its masked entries would be evaluated), so is a complex value (array or
    scalar: numpy would drop the imaginary part), a string, ``None``, a value too large for a double.

    Parameters
    ----------
    name : str
        The parameter's name (for the message).
    value : array_like
        Its value.
    required_note : str
        Appended to the message for ``None``.

    Returns
    -------
    ndarray of float64

    Raises
    ------
    ValueError
        Not a real number or array (naming the parameter).
    """
    if isinstance(value, np.ma.MaskedArray):
        raise ValueError(f"parameter {name!r} is a masked array: masked values cannot be evaluated; pass "
                         "value.compressed() or value.filled(x) instead")
    if value is None or (isinstance(value, (list, tuple)) or
                         (isinstance(value, np.ndarray) and value.dtype == object)) and \
            any(v is None for v in np.asarray(value, dtype=object).ravel()):
        raise ValueError(f"parameter {name!r} must be a real number or array, got None{required_note}")
    if isinstance(value, (str, bytes)):
        raise ValueError(f"parameter {name!r} must be a real number or array, got the string {value!r}")
    if _is_complex(value):
        raise ValueError(f"parameter {name!r} must be real, got a complex value (its imaginary part would be "
                         "dropped); pass value.real if that is meant")
    try:
        return np.asarray(value, dtype=float)
    except OverflowError:
        raise ValueError(f"parameter {name!r} is too large for a double (|value| > 1.8e308), got "
                         f"{str(value)[:40]}") from None
    except (TypeError, ValueError):
        raise ValueError(f"parameter {name!r} must be a real number or array, got {value!r}") from None


def require_model(model, argument: str = "model") -> "LinearModel":
    """``model`` itself if it is a model object; a ``TypeError`` naming the argument otherwise.

    Parameters
    ----------
    model : object
        What the caller passed.
    argument : str
        The argument's name, for the message.
    """
    if isinstance(model, LinearModel):
        return model
    if isinstance(model, str):
        raise TypeError(f"{argument} must be a model object, got the string {model!r}: use "
                        f"ss.model({model!r}) (or load_factory('path.py:factory') for a user model)")
    raise TypeError(f"{argument} must be a model object (ss.model(...)), got {type(model).__name__}")


class LinearModel(abc.ABC):
    """Base class of the linear shimmy models (numeric side, no sympy).

    Subclasses set, from their generated metadata, the attributes below and implement the root
    counts, the rightmost roots and the boundary plane used by the tracer.

    Attributes
    ----------
    key : str
        Variant key (``"trailing_wheel-single_point"``, ``"trailing_wheel-von_schlippe-normalised"``,
        ``"gear@<hash>"`` for a user model).
    name, tyre, title : str
        Model name, tyre variant (``None`` without one), printable title.
    kind : str
        ``"polynomial"`` (characteristic polynomial, Hurwitz minors) or ``"delay"`` (quasi-polynomial).
    order : int
        Degree n of the characteristic polynomial (leading degree for a quasi-polynomial).
    variable : str
        Variable of the characteristic equation: ``"p"`` (per unit non-dimensional distance, (6.12)),
        ``"s_"`` (non-dimensional time, (6.40)) or ``"s"`` (time [rad/s], (6.31)).
    parameter_specs : dict of str -> ParameterSpec
        Parameters with book symbol, unit, default and domain.
    """

    kind: str = ""

    def _check_speeds(self, values) -> None:
        """Refuse speeds outside :data:`SPEED_RANGE` for the verdicts and counts of a book model (a user model
        chooses its own units: not checked).

        Parameters
        ----------
        values : list of ndarray
            The validated values in :attr:`parameter_specs` order (:meth:`validated_values`).

        Raises
        ------
        ValueError
            A speed outside the range, naming it.
        """
        if "@" in self.key or "V" not in self.parameter_specs:
            return
        V = values[list(self.parameter_specs).index("V")]
        if not V.size:
            return
        lo, hi = float(V.min()), float(V.max())
        if not (np.isfinite(lo) and np.isfinite(hi)) or lo <= 0:
            return      # outside V's domain: the validation (in Python or fused in the kernel's walk) names it
        if lo < SPEED_RANGE[0] or hi > SPEED_RANGE[1]:
            bad = lo if lo < SPEED_RANGE[0] else hi
            raise ValueError(f"parameter 'V' = {bad:g} is outside the speed range [{SPEED_RANGE[0]:g}, "
                             f"{SPEED_RANGE[1]:g}] where the stability verdicts and root counts of {self.key!r} are "
                             "verified (beyond it the characteristic coefficients leave what a double resolves)")

    #: whether the boundary plane can be mapped onto a plane of SI quantities (:meth:`mapped_boundary_plane`)
    si_tracing: bool = False

    def _init_metadata(self, key: str, meta: dict) -> None:
        self._meta = meta
        self.key = key
        self.name = meta["name"]
        self.tyre = meta.get("tyre")
        self.title = meta["title"]
        self.variable_meaning = meta["variable_meaning"]
        self.parameter_specs = {p["name"]: ParameterSpec(**p) for p in meta["parameters"]}

    # ------------------------------------------------------------------ parameters
    @property
    def parameters(self) -> dict:
        """Parameter name -> book default (``None``: required, no book value)."""
        return {n: s.default for n, s in self.parameter_specs.items()}

    def validate(self, **params):
        """Validate parameter values, fill defaults and broadcast; the columns every evaluator takes.

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast against each other.

        Returns
        -------
        columns : list of ndarray
            One contiguous float64 array per parameter (in :attr:`parameter_specs` order), flattened.
        shape : tuple
            The broadcast shape of the inputs.

        Raises
        ------
        ValueError
            Unknown or missing parameter (naming it and its allowed range), a value outside its domain,
            NaN or inf, a non-numeric value, arrays that do not broadcast.
        """
        values, shape = self.validated_values(**params)
        points = int(np.prod(shape, dtype=np.int64)) if shape else 1
        check_memory(f"{points} points of {self.key!r} (shape {shape})", 8 * points * (len(values) + 1))
        cols = [np.ascontiguousarray(np.broadcast_to(v, shape), dtype=float).ravel() for v in values]
        return cols, shape

    def validated_values(self, **params):
        """What :meth:`validate` checks, without broadcasting: each parameter's own float array, and the shape.

        Streaming evaluators broadcast block by block from these (no array of the full broadcast shape).

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast against each other.

        Returns
        -------
        values : list of ndarray
            One float64 array per parameter (in :attr:`parameter_specs` order), of its own shape.
        shape : tuple
            The broadcast shape.
        """
        return self._validated(params)

    def _validated(self, params, fused=frozenset()):
        """:meth:`validated_values`; the parameters named in ``fused`` skip
        the domain reductions here: the SIMD kernel's walk checks every value it reads (fused validation)."""
        unknown = sorted(set(params) - set(self.parameter_specs))
        if unknown:
            raise ValueError(f"unknown parameter(s) {unknown} for model {self.key!r}; "
                             f"parameters are {list(self.parameter_specs)}")
        values = []
        for name, spec in self.parameter_specs.items():
            if name in params:
                value = params[name]
            elif spec.default is not None:
                value = spec.default
            else:
                raise ValueError(f"parameter {name!r} ({spec.description}) is required for model "
                                 f"{self.key!r}; allowed range: {spec.allowed}")
            arr = real_values(name, value, "" if spec.default is not None else " (it is required: no book default)")
            if name in fused:
                values.append(arr)
                continue
            # two reductions instead of element-wise masks (no temporaries; min/max propagate NaN), over the
            # distinct elements only: a broadcast view (stride 0) is reduced over its base, not its size
            distinct = arr[tuple(slice(0, 1) if st == 0 else slice(None) for st in arr.strides)] if arr.ndim else arr
            lo, hi = (float(distinct.min()), float(distinct.max())) if arr.size else (1.0, 1.0)   # empty: nothing to refuse
            if not (np.isfinite(lo) and np.isfinite(hi)):
                raise ValueError(f"parameter {name!r} must be finite (got NaN or inf); allowed range: {spec.allowed}")
            if spec.domain == "positive" and lo <= 0:
                raise ValueError(f"parameter {name!r} must be > 0 ({spec.description}); got min {lo}")
            if spec.domain == "nonnegative" and lo < 0:
                raise ValueError(f"parameter {name!r} must be >= 0 ({spec.description}); got min {lo}")
            values.append(arr)
        try:
            shape = np.broadcast_shapes(*(v.shape for v in values))
        except ValueError:
            raise ValueError("parameter arrays do not broadcast: shapes "
                             + ", ".join(f"{n}{v.shape}" for n, v in zip(self.parameter_specs, values))) from None
        points = int(np.prod(shape, dtype=np.int64)) if shape else 1
        check_memory(f"{points} points of {self.key!r} (shape {shape})", points)     # the answer: >= 1 byte each
        return values, shape

    # ------------------------------------------------------------------ stability
    @abc.abstractmethod
    def is_stable(self, **params) -> np.ndarray:
        """True where no characteristic root lies in the closed right half plane, bool [...].

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """

    @abc.abstractmethod
    def unstable_modes(self, **params):
        """``(oscillatory_pairs, real_roots)``: right-half-plane roots by kind, int arrays [...].

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """

    def unstable_count(self, **params) -> np.ndarray:
        """Number of characteristic roots with positive real part, int [...].

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        pairs, real = self.unstable_modes(**params)
        return 2 * pairs + real

    @abc.abstractmethod
    def rightmost(self, **params) -> np.ndarray:
        """Rightmost characteristic roots (complex, decreasing real part) for one parameter set.

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """

    @abc.abstractmethod
    def boundary_plane(self, x, y, fixed: dict):
        """The equations of the stability boundaries in the plane of two parameters, for the tracer.

        Parameters
        ----------
        x, y : tuple (name, lo, hi)
            Parsed chart axes.
        fixed : dict
            Scalar values of the other parameters.
        """

    # ------------------------------------------------------------------ capabilities some kinds lack
    def _unavailable(self, what: str, why: str):
        raise ValueError(f"{what} is not available for {self.key!r}: {why}")

    def mapped_boundary_plane(self, x, y, base, transform, **options):
        """The boundary plane in coordinates ``(X, Y)`` that ``transform`` maps onto parameter vectors.

        Used by SI tracing (:func:`shimmy_sym.dimensional.trace_dimensional`), where the axes are physical
        quantities and several non-dimensional groups change along each.

        Parameters
        ----------
        x, y : tuple (name, lo, hi)
            The axes (SI quantities).
        base : ndarray
            A parameter vector of the plane (at the box corner).
        transform : callable
            ``transform(X, Y) -> parameter vectors (..., P)``.
        **options
            Plane options (e.g. ``seed_grid``).
        """
        self._unavailable("dimensional tracing", "its boundary equations work in the non-dimensional groups "
                          "(6.10) only; trace it with ss.trace")

    def state_space(self, inputs=None, time: bool = True, control: bool = False, **params):
        """A state-space realisation (polynomial models with a Laplace matrix).

        Parameters
        ----------
        inputs : list of str, optional
            Equations that get an input.
        time : bool
            Derivatives in non-dimensional time.
        control : bool
            Return a python-control ``StateSpace``.
        **params
            Scalar parameter values.
        """
        self._unavailable("state_space", "the model has no finite-dimensional state space")

    def mode_shapes(self, **params) -> list:
        """Eigenvalues with their mode shapes (polynomial models with a Laplace matrix).

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        self._unavailable("mode_shapes", "the model has no Laplace matrix of finite order")

    def modal_roots(self, re_min: float = -1.0, n_roots: int = 16, **params) -> dict:
        """Roots at many parameter points with the amplitudes of the unknowns and the named states (modes).

        What :func:`shimmy_sym.views.modes.modes` tracks across speed.

        Parameters
        ----------
        re_min : float
            Delay models: roots with ``Re p > re_min`` (polynomial models return every root).
        n_roots : int
            Delay models: most roots per point (polynomial models: all n).
        **params
            Parameter values by name; arrays broadcast (flattened to N points).

        Returns
        -------
        dict
            ``roots`` (N, K) complex in :attr:`variable` (NaN: no root in a slot); ``amplitudes`` (N, K, U)
            complex null vectors of the Laplace matrix over ``unknowns`` (``None`` without one); ``states``: the
            named states ``[(unknown, derivative order), ...]`` of the mode shapes; ``state_names``.
        """
        self._unavailable("modal_roots", "the model has no roots to track")

    def latex(self, name: str = "char_poly") -> str:
        """LaTeX of a derived result without importing sympy.

        Parameters
        ----------
        name : str
            A key of the model's generated LaTeX table (e.g. ``"char_poly"``, ``"a0"``, ``"H2"``).
        """
        table = self._meta.get("latex", {})
        if not isinstance(name, str) or name not in table:
            raise ValueError(f"no LaTeX entry {name!r}; available: {sorted(table)}")
        return table[name]

    def _repr_latex_(self):
        entry = self._meta.get("latex", {}).get("char_poly")
        return "$" + entry + "$" if entry else None
