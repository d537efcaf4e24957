"""Parameter sweeps, critical speeds, sensitivities and the probability of shimmy (issue 17).

* :func:`sweep` - stability (and, for polynomial models, spectral abscissa, damping ratio and frequency of
  the least damped mode) over a grid of parameters or a Monte Carlo / Sobol sample, as an
  ``xarray.Dataset`` whose dimensions are the swept parameters' own names.  Points are evaluated in blocks
  (:data:`DEFAULT_BLOCK`), so temporaries stay O(block) however many points are swept; with ``chunks=`` the
  result is a lazy dask-backed Dataset computed by whatever dask scheduler is active (threads, processes, a
  ``dask.distributed`` cluster).
* :func:`critical_speed` - the lowest speed at which a configuration that is stable at low speed loses
  stability, and every interval of instability in a speed range: a sign scan of the Hurwitz conditions on a
  speed grid, refined on the crossing condition ``a_n = 0`` or ``H_{n-1} = 0`` (vectorised Illinois).
* :func:`sensitivity` - ``dV_crit/dp`` for every parameter by the implicit-function theorem on the generated
  gradients of the active crossing condition (no finite differences).
* :func:`shimmy_probability` - probability of instability against speed with Wilson confidence bands, and
  the parameters ranked by their first-order Sobol indices (:func:`sobol_first_order`).

This module sits above the numeric layer and beside :mod:`shimmy_sym.stability`; it imports the numeric
layer only.  ``xarray`` (and ``dask`` for ``chunks=``) are optional: ``pip install 'shimmy_sym[sweep]'``.
"""
from __future__ import annotations

import math
import pickle
import warnings
from dataclasses import dataclass

import numpy as np

from shimmy_sym.limits import check_memory
from shimmy_sym.numeric.base import real_values, require_model
from shimmy_sym.numeric.factory import model as _builtin_model
from shimmy_sym.numeric.kernel import kernel_for
from shimmy_sym.numeric.loader import boundary_evaluator, evaluator
from shimmy_sym.numeric.roots import illinois

__all__ = ["VARIABLES", "DEFAULT_BLOCK", "MAX_POINTS", "TYRE_AXES", "MAX_SI_POINTS", "sweep", "CriticalSpeed", "critical_speed", "sensitivity",
           "wilson_interval", "sobol_first_order", "shimmy_probability"]

#: the variables a sweep can compute
VARIABLES = ("stable", "unstable_count", "spectral_abscissa", "damping_ratio", "frequency")
#: points evaluated at once (temporaries are O(block))
DEFAULT_BLOCK = 2 ** 16
#: (point, grid speed) pairs of one block of the critical-speed scan: its verdicts are one byte each (1 MB),
#: and the per-call cost of a verdict (validation, kernel lookup) is spread over this many
SCAN_BLOCK = 2 ** 20
#: largest number of points a single sweep accepts
MAX_POINTS = 2 ** 33
#: largest speed grid of :func:`critical_speed`
MAX_SPEEDS = 100_000

_ROOT_VARIABLES = ("unstable_count", "spectral_abscissa", "damping_ratio", "frequency")
_DTYPES = {"stable": bool, "unstable_count": np.int64, "spectral_abscissa": float, "damping_ratio": float,
           "frequency": float}
_FREQUENCY = {"p": "path frequency: imaginary part of the root p per unit non-dimensional distance s/a_o (6.12)",
              "s_": "time frequency: imaginary part of the root s_ in non-dimensional time (6.40)",
              "s": "time frequency: imaginary part of the root s [rad/s] (6.31)"}


def _xarray():
    try:
        import xarray
    except ImportError:
        raise ImportError("shimmy_sym.sweeps needs xarray (and dask for chunks=): "
                          "pip install 'shimmy_sym[sweep]'") from None
    return xarray


def _dask_array():
    try:
        import dask.array
    except ImportError:
        raise ImportError("sweep(chunks=...) needs dask: pip install 'shimmy_sym[sweep]'") from None
    return dask.array


# ---------------------------------------------------------------------- the model, shipped to workers
class _ModelRef:
    """A model that pickles: the object itself when it pickles, else its built-in name (rebuilt once)."""

    def __init__(self, model):
        self._model = model
        try:
            pickle.dumps(model)
            self._spec = None
        except (TypeError, AttributeError, pickle.PicklingError):
            self._spec = (model.name, model.tyre, getattr(model, "tyre_forces", None))

    def __getstate__(self):
        return {"_model": self._model if self._spec is None else None, "_spec": self._spec}

    def __setstate__(self, state):
        self.__dict__.update(state)

    def get(self):
        if self._model is None:
            self._model = _builtin_model(*self._spec)
        return self._model


# ---------------------------------------------------------------------- axes
def _is_distribution(value) -> bool:
    return hasattr(value, "ppf") and hasattr(value, "rvs")


def _describe(dist) -> str:
    name = getattr(getattr(dist, "dist", None), "name", type(dist).__name__)
    args = ", ".join(f"{a:g}" for a in getattr(dist, "args", ()))
    kwds = ", ".join(f"{k}={v:g}" for k, v in getattr(dist, "kwds", {}).items())
    return f"{name}({', '.join(s for s in (args, kwds) if s)})"


def _real_scalar(name, v, whole) -> float:
    """An end of a range as a float, by the rule of :func:`~shimmy_sym.numeric.base.real_values`."""
    arr = real_values(name, v)
    if arr.ndim != 0:
        raise ValueError(f"parameter {name!r}: the ends of a range are numbers, got {whole!r}")
    return float(arr)


def _parse(name, value, method):
    """('grid', values) | ('sample', distribution-like with ppf, description) | ('fixed', value)."""
    if _is_distribution(value):
        if method == "grid":
            raise ValueError(f"parameter {name!r}: a distribution needs method='monte_carlo' or 'sobol' "
                             "(method='grid' takes values or a (lo, hi, n) range)")
        return "sample", value, _describe(value)
    if isinstance(value, tuple):
        if len(value) == 3:
            lo, hi, n = value
            if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
                raise ValueError(f"parameter {name!r}: a range is (lo, hi, n) with an integer n >= 1, got {value!r}")
            if n > MAX_POINTS:
                raise ValueError(f"parameter {name!r}: n = {n} exceeds {MAX_POINTS}")
            check_memory(f"parameter {name!r}: a range of {n} values", 8 * int(n))
            lo, hi = (_real_scalar(name, v, value) for v in (lo, hi))
            return "grid", np.linspace(lo, hi, int(n))
        if len(value) == 2:
            if method == "grid":
                raise ValueError(f"parameter {name!r}: (lo, hi) is a sampling range (method='monte_carlo' or "
                                 f"'sobol'); a grid needs (lo, hi, n), got {value!r}")
            from scipy import stats
            lo, hi = (_real_scalar(name, v, value) for v in value)
            if not (math.isfinite(lo) and math.isfinite(hi) and hi > lo):
                raise ValueError(f"parameter {name!r}: a sampling range (lo, hi) needs finite lo < hi, got {value!r}")
            return "sample", stats.uniform(lo, hi - lo), f"uniform({lo:g}, {hi:g})"
        raise ValueError(f"parameter {name!r}: a tuple is a (lo, hi, n) range or a (lo, hi) sampling range, "
                         f"got {value!r}")
    if isinstance(value, (list, np.ndarray)) and np.ndim(value) >= 1:
        arr = real_values(name, value)          # the rule of Model.is_stable: no masked, complex, None, string
        if np.ndim(arr) != 1 or np.size(arr) == 0:
            raise ValueError(f"parameter {name!r}: swept values must be a non-empty 1-D array, got shape "
                             f"{np.shape(arr)}")
        return "grid", arr
    return "fixed", value


def _check_values(model, name, values, fixed):
    """The model's own validation (domain, finiteness) of an axis' values, at O(1) cost: min and max."""
    values = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(values)):
        spec = model.parameter_specs[name]
        raise ValueError(f"parameter {name!r} must be finite (got NaN or inf); allowed range: {spec.allowed}")
    model.validate(**{**fixed, name: np.array([values.min(), values.max()])})


# ---------------------------------------------------------------------- evaluation of one block of points
def _root_variables(roots, variables):
    """unstable_count, spectral_abscissa, damping_ratio, frequency from the roots (N, n)."""
    out = {}
    mag = np.maximum(np.abs(roots), 1e-300)
    if "unstable_count" in variables:
        # the rule of Model.unstable_modes: real part above 1e-10 |root|; real roots to 1e-12 |root|
        rhp = roots.real > 1e-10 * mag
        real = np.abs(roots.imag) <= 1e-12 * mag
        out["unstable_count"] = 2 * (np.sum(rhp & ~real, axis=-1) // 2) + np.sum(rhp & real, axis=-1)
    if "spectral_abscissa" in variables:
        out["spectral_abscissa"] = roots.real.max(axis=-1)
    if "damping_ratio" in variables or "frequency" in variables:
        osc = np.abs(roots.imag) > 1e-12 * mag
        zeta = np.where(osc, -roots.real / mag, np.inf)
        least = np.argmin(zeta, axis=-1)
        best = np.take_along_axis(zeta, least[:, None], axis=-1)[:, 0]
        none = ~np.isfinite(best)
        if "damping_ratio" in variables:
            out["damping_ratio"] = np.where(none, np.nan, best)
        if "frequency" in variables:
            freq = np.abs(np.take_along_axis(roots.imag, least[:, None], axis=-1)[:, 0])
            out["frequency"] = np.where(none, np.nan, freq)
    return out


def _evaluate(model, params, variables, N):
    """Every requested variable at N points given as flat arrays (and scalars) of parameters."""
    out = {}
    if "stable" in variables:
        out["stable"] = np.asarray(model.is_stable(**params)).reshape(N)
    wanted = [v for v in variables if v in _ROOT_VARIABLES]
    if wanted == ["unstable_count"] and callable(getattr(model, "hurwitz", None)):
        # a polynomial model counts from Routh's array in the SIMD kernel (no roots; the roots only at the
        # points on or near the boundary): the same counts as from the eigenvalues
        out["unstable_count"] = np.asarray(model.unstable_count(**params)).reshape(N)
    elif wanted:
        if callable(getattr(model, "eigenvalues", None)):
            roots = np.asarray(model.eigenvalues(**params)).reshape(N, -1)
            out.update(_root_variables(roots, wanted))
        else:
            # a quasi-polynomial (infinitely many roots): counts by the model's own argument principle, the
            # other variables from its rightmost roots (spectral discretisation, Re p > -1)
            if "unstable_count" in wanted:
                out["unstable_count"] = np.asarray(model.unstable_count(**params)).reshape(N)
            rest = [v for v in wanted if v != "unstable_count"]
            if rest:
                roots = np.asarray(model.rightmost_batch(**params)).reshape(N, -1)   # conjugates included
                with np.errstate(invalid="ignore"):
                    out.update(_root_variables(roots, rest))
    return out


def _evaluate_dims(model, dims, fixed, variables, block, progress=False):
    """The variables on the outer product of ``dims`` (list of {param: 1-D values}), streamed in blocks."""
    sizes = tuple(len(next(iter(d.values()))) for d in dims)
    total = int(np.prod(sizes, dtype=np.int64))
    out = {v: np.empty(total, dtype=_DTYPES[v]) for v in variables}
    starts = range(0, total, block)
    if progress:
        from shimmy_sym.progress import progress as _bar
        starts = _bar(starts, desc=f"sweep {model.key}: {total} points")
    for start in starts:
        stop = min(start + block, total)
        idx = np.unravel_index(np.arange(start, stop), sizes)
        params = dict(fixed)
        for d, i in zip(dims, idx):
            for name, values in d.items():
                params[name] = values[i]
        for v, arr in _evaluate(model, params, variables, stop - start).items():
            out[v][start:stop] = arr
    return {v: a.reshape(sizes) for v, a in out.items()}


def _chunk_function(ref, keys, fixed, variables, block):
    """The per-chunk function of the dask graph (module level: it pickles)."""
    return _ChunkFunction(ref, keys, fixed, variables, block)


class _ChunkFunction:
    def __init__(self, ref, keys, fixed, variables, block):
        self.ref, self.keys, self.fixed, self.variables, self.block = ref, keys, fixed, variables, block

    def __call__(self, *blocks):
        dims, it = [], iter(blocks)
        for names in self.keys:
            if isinstance(names, _Sampler):                      # the sample dimension: drawn here, not shipped
                index = next(it)
                dims.append(names.values(int(index[0]), int(index[-1]) + 1) if index.size else
                            {name: np.zeros(0) for name in names.names})
            else:
                dims.append({name: np.asarray(next(it), dtype=float) for name in names})
        res = _evaluate_dims(self.ref.get(), dims, self.fixed, self.variables, self.block)
        shape = tuple(len(next(iter(d.values()))) for d in dims)
        layers = [res[v].astype(float) for v in self.variables]
        if self.keys and isinstance(self.keys[0], _Sampler):     # the drawn sample travels with the results
            for name in self.keys[0].names:
                layers.append(np.broadcast_to(dims[0][name].reshape((-1,) + (1,) * (len(shape) - 1)), shape))
        return np.stack(layers, axis=-1)


class _Sampler:
    """Rows ``start:stop`` of a reproducible sample: the same numbers whichever chunk asks, in any process.

    Monte Carlo: ``numpy.random.Generator(PCG64(seed)).random((n, d))``, row ``i`` reached by advancing the bit
    generator ``i d`` draws; Sobol: the scrambled ``scipy.stats.qmc.Sobol(d, seed=seed)``, fast-forwarded.
    """

    def __init__(self, method, n, seed, dists):
        self.method, self.n, self.seed = method, n, seed
        self.names = [name for name, _ in dists]
        self.dists = [dist for _, dist in dists]

    def unit(self, start, stop):
        d = len(self.dists)
        if self.method == "sobol":
            from scipy.stats import qmc
            engine = qmc.Sobol(d, scramble=True, seed=self.seed)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)    # n not a power of two: balance warning
                if start:
                    engine.fast_forward(start)
                return engine.random(stop - start)
        bits = np.random.PCG64(self.seed)
        bits.advance(start * d)
        return np.random.Generator(bits).random((stop - start, d))

    def values(self, start, stop):
        u = self.unit(start, stop)
        # contiguous columns: scipy's ppf is some 30x slower on a strided column (1e7 uniform draws: 7.5 s
        # against 0.25 s), the same values
        return {name: np.asarray(dist.ppf(np.ascontiguousarray(u[:, j])), dtype=float)
                for j, (name, dist) in enumerate(zip(self.names, self.dists))}


def _seed_int(seed):
    """An integer seed: the one given, one drawn from a Generator given, fresh entropy for None."""
    if isinstance(seed, np.random.Generator):
        return int(seed.integers(2 ** 63))
    if seed is None:
        return int(np.random.default_rng().integers(2 ** 63))       # fits a NetCDF int64 attribute
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, a numpy Generator or None, got {seed!r}")
    return int(seed)


# ---------------------------------------------------------------------- sweep
def sweep(model, *, method: str = "grid", n: int | None = None, seed=None, chunks=None, block: int = DEFAULT_BLOCK,
          variables=None, si=None, progress: bool = False, **axes_and_fixed):
    """Stability and modal quantities over a parameter grid or sample, as an ``xarray.Dataset``.

    ``ss.sweep(m, e=np.linspace(-1, 5, 61), V=np.linspace(0.1, 20, 50), k=0.1)`` has the dimensions ``e`` and
    ``V`` (in the order given), ``k = 0.1`` and every other parameter at its book default.

    Parameters
    ----------
    model : LinearModel
        A model object (``ss.model(...)``).
    method : {"grid", "monte_carlo", "sobol"}
        ``"grid"``: the outer product of the swept parameters.  ``"monte_carlo"`` (independent random
        draws) and ``"sobol"`` (a scrambled Sobol sequence, ``scipy.stats.qmc``; powers of two of ``n`` keep
        its balance): the sampled parameters share one dimension ``sample`` of length ``n`` and are its
        coordinates; parameters given as values or ``(lo, hi, n)`` stay grid dimensions after ``sample``.
    n : int, optional
        Number of samples (``method="monte_carlo"`` or ``"sobol"`` only).
    seed : int or numpy.random.Generator, optional
        Seed of the sample (the same seed gives the same Dataset).
    chunks : int, tuple or dict, optional
        Points per chunk along each dimension (dask notation; a dict by dimension name).  Given, the result
        is lazy and dask-backed; ``.compute()`` runs on the active dask scheduler.  A sample is then drawn
        inside each chunk (the same numbers as serially), so its values are checked against the parameter
        domains where the chunk is computed (a ``ValueError`` naming the parameter at ``.compute()``).
    block : int
        Points evaluated at once (temporaries are O(block)); default :data:`DEFAULT_BLOCK`.
    variables : list of str, optional
        A subset of :data:`VARIABLES` (default: all).  ``stable`` alone needs no roots (Hurwitz only).
    si : Parameters, optional
        A dimensional parameter set (:func:`shimmy_sym.load_parameters`).  Given, the axes and fixed values
        are SI quantities of :data:`shimmy_sym.units.QUANTITIES` (numbers in SI or strings with a unit: ``V``
        in m/s, ``e`` in m, ...) and, for a set with a ``[tir]`` table, the tyre's ``load`` [N] and
        ``pressure`` [Pa] (:data:`TYRE_AXES`): a, sigma, t and C_Falpha then come from the tyre file at every
        grid point and are data variables of the result.  Grid only.
    progress : bool
        A progress bar over the blocks on stderr (serial sweeps, ``chunks=None``; the blocks are then at most
        a twentieth of the points, so the bar moves).
    **axes_and_fixed
        Per parameter: a 1-D array of values or a ``(lo, hi, n)`` range (a grid dimension), a distribution
        (anything with ``ppf`` and ``rvs``, e.g. ``scipy.stats.norm(1, 0.1)``) or a ``(lo, hi)`` range
        (uniform) to sample, or a scalar (fixed).

    Returns
    -------
    xarray.Dataset
        Variables ``stable`` (bool), ``unstable_count`` (int), ``spectral_abscissa`` (largest real part of
        the roots), ``damping_ratio`` (smallest ``-Re/|root|`` over the oscillatory roots; NaN without one)
        and ``frequency`` (``|Im|`` of the least damped oscillatory root, in the model's :attr:`variable`:
        a path frequency for ``p``, a time frequency for ``s_`` and ``s``; the attribute ``meaning`` says
        which).  For a delay model (quasi-polynomial) ``unstable_count`` is the argument-principle count
        and the other three come from its roots right of ``Re p = -1`` (:meth:`DelayModel.rightmost_batch`,
        spectral discretisation refined by Newton): the damping ratio and frequency are those of the
        least damped oscillatory root there (further left, a retarded quasi-polynomial has infinitely many
        roots whose damping ratio tends to 0; NaN without an oscillatory root in the region).  Coordinates
        carry ``unit``, ``latex`` and ``description``; every
        parameter that is not swept is a scalar coordinate.

    Raises
    ------
    ValueError
        An unknown method or variable, a parameter value outside its domain (naming it and its allowed
        range), a distribution with ``method="grid"``, ``n`` missing or not allowed, more than
        :data:`MAX_POINTS` points, a bad ``block``.
    ImportError
        ``xarray`` (or ``dask`` with ``chunks=``) is not installed.
    """
    xr = _xarray()
    model = require_model(model)
    if si is not None or any(k in axes_and_fixed for k in TYRE_AXES):   # SI quantities, a tyre's load/pressure
        if si is None:
            raise ValueError("load and pressure are axes of a tyre file: give si= a Parameters with a [tir] "
                             "table (ss.load_parameters)")
        if method != "grid" or n is not None or seed is not None or chunks is not None:
            raise ValueError("a sweep with si= (SI quantities) is a grid: method, n, seed and chunks do not "
                             "apply")
        variables = list(VARIABLES if variables is None else ([variables] if isinstance(variables, str) else variables))
        bad = [v for v in variables if v not in VARIABLES]
        if bad or not variables:
            raise ValueError(f"variables must be a non-empty subset of {list(VARIABLES)}, got {bad or variables}")
        if isinstance(block, bool) or not isinstance(block, (int, np.integer)) or not 1 <= block <= 2 ** 24:
            raise ValueError(f"block must be an integer in [1, {2 ** 24}], got {block!r}")
        return _sweep_si(model, si, variables, block, axes_and_fixed)
    if method not in ("grid", "monte_carlo", "sobol"):
        raise ValueError(f"method must be 'grid', 'monte_carlo' or 'sobol', got {method!r}")
    if isinstance(block, bool) or not isinstance(block, (int, np.integer)) or not 1 <= block <= 2 ** 24:
        raise ValueError(f"block must be an integer in [1, {2 ** 24}], got {block!r}")
    variables = list(VARIABLES if variables is None else ([variables] if isinstance(variables, str) else variables))
    bad = [v for v in variables if v not in VARIABLES]
    if bad or not variables:
        raise ValueError(f"variables must be a non-empty subset of {list(VARIABLES)}, got {bad or variables}")
    unknown = sorted(set(axes_and_fixed) - set(model.parameter_specs))
    if unknown:
        raise ValueError(f"unknown parameter(s) {unknown} for model {model.key!r}; "
                         f"parameters are {list(model.parameter_specs)}")
    parsed = {name: _parse(name, value, method) for name, value in axes_and_fixed.items()}
    fixed = {name: p[1] for name, p in parsed.items() if p[0] == "fixed"}
    for name, value in fixed.items():
        if np.ndim(value) != 0:
            raise ValueError(f"parameter {name!r}: a fixed value must be a scalar, got shape {np.shape(value)}")
    grid = {name: p[1] for name, p in parsed.items() if p[0] == "grid"}
    sampled = {name: p for name, p in parsed.items() if p[0] == "sample"}
    # fixed values and defaults checked once, the swept parameters standing in by one of their values
    base = {**fixed, **{k: v[0] for k, v in grid.items()}, **{k: float(p[1].ppf(0.5)) for k, p in sampled.items()}}
    cols, _ = model.validate(**base)
    fixed_all = {name: float(c[0]) for name, c in zip(model.parameter_specs, cols)}
    for name, values in grid.items():
        _check_values(model, name, values, base)
    dims, keys, coords = [], [], {}
    if method == "grid":
        if n is not None:
            raise ValueError("n is the number of samples of method='monte_carlo' or 'sobol'; a grid takes its "
                             "sizes from the axes")
    else:
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 1 <= n <= MAX_POINTS:
            raise ValueError(f"n must be an integer in [1, {MAX_POINTS}] for method={method!r}, got {n!r}")
        if not sampled:
            raise ValueError(f"method={method!r} needs at least one sampled parameter (a distribution or a "
                             "(lo, hi) range)")
        if chunks is None:      # the sample columns and the answers, before anything is drawn
            grid_points = int(np.prod([len(v) for v in grid.values()], dtype=np.int64))
            check_memory(f"the sweep of {int(n)} samples x {grid_points} grid points",
                         int(n) * (8 * len(sampled) + grid_points * _point_bytes(variables)))
        sampler = _Sampler(method, int(n), _seed_int(seed), [(name, p[1]) for name, p in sampled.items()])
        if chunks is None:
            samples = sampler.values(0, int(n))
            for name, values in samples.items():
                _check_values(model, name, values, base)
                coords[name] = xr.Variable(("sample",), values, attrs={**_spec_attrs(model, name),
                                                                        "distribution": sampled[name][2]})
            dims.append(samples)
        else:                           # drawn chunk by chunk where computed; checked there by the model
            dims.append({name: _LazyLength(int(n)) for name in sampled})
        coords["sample"] = ("sample", np.arange(int(n)))
        keys.append(("sample", sampler))
    for name, values in grid.items():
        dims.append({name: values})
        keys.append((name, [name]))
        coords[name] = xr.Variable((name,), values, attrs=_spec_attrs(model, name))
    if not dims:
        raise ValueError("nothing to sweep: give at least one parameter as values, a (lo, hi, n) range or a "
                         "distribution")
    dim_names = tuple(k[0] for k in keys)
    sizes = tuple(len(next(iter(d.values()))) for d in dims)
    total = int(np.prod(sizes, dtype=np.int64))
    if total > MAX_POINTS:
        raise ValueError(f"the sweep has {total} points, more than MAX_POINTS = {MAX_POINTS}")
    if chunks is None:
        check_memory(f"the sweep of {total} points", total * _point_bytes(variables))
    else:
        chunks = _check_chunks(chunks)
    for name, value in fixed_all.items():
        if name not in grid and name not in sampled:
            coords[name] = xr.Variable((), value, attrs=_spec_attrs(model, name))
    if chunks is None:
        if progress:
            block = max(1, min(int(block), -(-total // 20)))
        res = _evaluate_dims(model, dims, _without(fixed_all, grid, sampled), variables, int(block), bool(progress))
        data = {v: (dim_names, res[v]) for v in variables}
    else:
        da = _dask_array()
        if isinstance(chunks, dict):
            unknown = sorted(set(chunks) - set(dim_names))
            if unknown:
                raise ValueError(f"chunks names unknown dimension(s) {unknown}; dimensions are {list(dim_names)}")
            chunks = tuple(chunks.get(d, -1) for d in dim_names)
        norm = da.core.normalize_chunks(chunks, shape=sizes, dtype=float)
        args = []
        for i, (d, c, key) in enumerate(zip(dims, norm, keys)):
            if isinstance(key[1], _Sampler):
                index = da.arange(sizes[i], chunks=(c,))
                args += [index, (f"d{i}",)]
                continue
            for values in d.values():
                args += [da.from_array(values, chunks=(c,)), (f"d{i}",)]
        fn = _chunk_function(_ModelRef(model), [k[1] for k in keys], _without(fixed_all, grid, sampled),
                             variables, int(block))
        out_ind = tuple(f"d{i}" for i in range(len(dims))) + ("v",)
        drawn = keys[0][1].names if keys and isinstance(keys[0][1], _Sampler) else []
        stacked = da.blockwise(fn, out_ind, *args, new_axes={"v": len(variables) + len(drawn)}, dtype=float,
                               concatenate=True, meta=np.empty((0,) * (len(dims) + 1)))
        data = {v: (dim_names, stacked[..., j].astype(_DTYPES[v])) for j, v in enumerate(variables)}
        for j, name in enumerate(drawn):          # sample coordinates: slices of the same tasks, not recomputed
            column = stacked[(slice(None),) + (0,) * (len(dims) - 1) + (len(variables) + j,)]
            coords[name] = xr.Variable(("sample",), column,
                                       attrs={**_spec_attrs(model, name), "distribution": sampled[name][2]})
    ds = xr.Dataset(data, coords=coords)
    for v in variables:
        ds[v].attrs.update(_variable_attrs(model, v))
    ds.attrs.update({"model": model.key, "title": model.title, "method": method, "variable": model.variable,
                     "created_by": "shimmy_sym.sweeps"})
    if method != "grid":
        ds.attrs["n"] = int(n)
        ds.attrs["seed"] = keys[0][1].seed            # the integer seed actually used (drawn if none was given)
    return ds


def _point_bytes(variables) -> int:
    """Bytes per point of a sweep held at once: its answers, plus the block's temporaries (O(block), not counted)."""
    return sum(np.dtype(_DTYPES[v]).itemsize for v in variables)


def _check_chunks(chunks):
    """``chunks`` as dask takes them, each size a positive integer (or -1: the whole dimension); a dict's
    names are checked against the dimensions later.  (``chunks=0`` used to be dask's ZeroDivisionError.)"""
    def one(c):
        if c is None or c == "auto":
            return c
        if isinstance(c, bool) or not isinstance(c, (int, np.integer)) or not (c >= 1 or c == -1):
            raise ValueError(f"chunks must be positive integers (or -1: a whole dimension), got {chunks!r}")
        return int(c)
    if isinstance(chunks, dict):
        return {k: one(v) for k, v in chunks.items()}
    if isinstance(chunks, (tuple, list)):
        return tuple(one(c) for c in chunks)
    return one(chunks)


def _without(fixed_all, *swept):
    names = set().union(*swept)
    return {k: v for k, v in fixed_all.items() if k not in names}


def _spec_attrs(model, name):
    s = model.parameter_specs[name]
    return {"unit": s.unit, "latex": s.latex, "description": s.description}


def _variable_attrs(model, v):
    var = model.variable
    if v == "stable":
        return {"description": "asymptotically stable (Hurwitz criterion: every root in the open left half plane)",
                "unit": "[-]"}
    if v == "unstable_count":
        return {"description": "number of characteristic roots with positive real part", "unit": "[-]"}
    polynomial = callable(getattr(model, "eigenvalues", None))
    na = "" if polynomial else " (a quasi-polynomial: over its roots with Re p > -1, spectral discretisation)"
    if v == "spectral_abscissa":
        return {"description": f"largest real part of the characteristic roots in {var}" + na,
                "unit": "[rad/s]" if var == "s" else "[-]", "latex": r"\max \mathrm{Re}\," + var}
    if v == "damping_ratio":
        return {"description": "smallest damping ratio -Re/|root| over the oscillatory roots (NaN: none)" + na,
                "unit": "[-]", "latex": r"\zeta_{\min}"}
    return {"description": "|Im| of the least damped oscillatory root (NaN: none)" + na,
            "meaning": _FREQUENCY.get(var, f"imaginary part of the root in {var}"),
            "unit": "[rad/s]" if var == "s" else "[-]", "latex": r"\omega"}


# ---------------------------------------------------------------------- critical speed
@dataclass
class CriticalSpeed:
    """The result of :func:`critical_speed` (arrays of the broadcast shape of the parameters).

    Three cases, told apart by ``status`` (never by NaN): ``"onset"`` - stable at the lowest speed of the
    range, unstable from ``speed`` on; ``"unstable_at_low"`` - already unstable at the lowest speed:
    ``speed`` is the range's lower end and ``stable_at_low`` is False (this is *not* stable: see
    ``ranges``); ``"stable"`` - stable throughout the range: ``speed`` is ``inf``.

    Attributes
    ----------
    speed : ndarray of float
        Lowest speed in the range at which the configuration is unstable: the crossing where a configuration
        stable at the lowest speed loses stability (``status == "onset"``); the range's lower end where it
        is unstable there (``"unstable_at_low"``); ``inf`` where it stays stable (``"stable"``).
    status : ndarray of str
        ``"onset"``, ``"unstable_at_low"`` or ``"stable"`` per point.
    condition : ndarray of str
        The crossing condition at ``speed``: ``"a_n"`` (a real root through zero), ``"H_{n-1}"`` (a pair of
        roots through the imaginary axis), ``"bisection"`` (neither changed sign alone between two grid
        speeds: located by bisection on the stability verdict), ``""`` where there is no crossing at ``speed``.
    stable_at_low : ndarray of bool
        Stable at the lowest speed of the range.
    ranges : ndarray of object, or list
        Per point an array (k, 2) of the speed intervals of instability within the range (a start at the
        range's lower end or an end at its upper end is that end, not a crossing); for scalar parameters
        (one point) a list of ``(start, end)`` pairs.
    V : tuple
        The speed range ``(lo, hi)`` and the number of grid speeds.
    """

    speed: np.ndarray
    condition: np.ndarray
    stable_at_low: np.ndarray
    ranges: np.ndarray
    V: tuple
    status: np.ndarray = None

    def __repr__(self):
        if np.ndim(self.speed) == 0:
            return (f"CriticalSpeed({self.status}: speed = {float(self.speed):.6g}, condition {str(self.condition)!r}, "
                    f"unstable in {[(round(a, 6), round(b, 6)) for a, b in self.ranges]}, V range {self.V})")
        counts = {k: int(np.sum(self.status == k)) for k in _STATUSES}
        return f"CriticalSpeed({np.shape(self.speed)} points: {counts}, V range {self.V})"


#: the statuses of :class:`CriticalSpeed`
_STATUSES = ("onset", "unstable_at_low", "stable")


_CONDITIONS = ("a_n", "H_{n-1}", "bisection")


def _speed_range(model, V, n_speeds):
    if "V" not in model.parameter_specs:
        raise ValueError(f"model {model.key!r} has no speed parameter 'V'")
    if not isinstance(V, tuple) or len(V) not in (2, 3):
        raise ValueError(f"V must be a speed range (lo, hi) or (lo, hi, n), got {V!r}")
    if len(V) == 3:
        n_speeds = V[2]
    lo, hi = float(V[0]), float(V[1])
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        spec = model.parameter_specs["V"]
        raise ValueError(f"V range must satisfy 0 < lo < hi (V {spec.allowed}), got {V!r}")
    if isinstance(n_speeds, bool) or not isinstance(n_speeds, (int, np.integer)) or not 2 <= n_speeds <= MAX_SPEEDS:
        raise ValueError(f"the number of grid speeds must be an integer in [2, {MAX_SPEEDS}], got {n_speeds!r}")
    return lo, hi, int(n_speeds)


def _hurwitz_capable(model, what):
    if not callable(getattr(model, "hurwitz", None)):
        raise ValueError(f"{what} needs the Hurwitz conditions of a polynomial model; {model.key!r} has none "
                         "(its characteristic equation is not a polynomial)")


def _conditions(model, cols):
    """(g_a, g_h) at columns: the sign-normalised a_n and H_{n-1} (positive where stable).

    The SIMD kernel where the model has one (the same bits as the casadi evaluator, several times faster).
    """
    kern = kernel_for(model.key)
    coeffs, minors = kern.hurwitz(cols) if kern is not None else evaluator(model.key)(cols)
    n = model.order
    s = np.sign(coeffs[:, 0])
    g_a = s * coeffs[:, n]
    g_h = s ** (n - 1) * minors[:, n - 2] if n >= 2 else np.ones_like(g_a)
    return g_a, g_h


def _scan(model, names, P, grid):
    """Sign scan of many points P (N, n_par) on the speed grid: verdicts and the changes between grid speeds."""
    iv = names.index("V")
    params = {name: P[:, i][:, None] for i, name in enumerate(names) if i != iv}
    stable = np.asarray(model.is_stable(V=grid[None, :], **params))
    pt, j = np.nonzero(stable[:, :-1] != stable[:, 1:])
    if pt.size == 0:
        return stable, pt, j, np.zeros((4, 0))
    rows = np.concatenate([P[pt], P[pt]])
    rows[:, iv] = np.concatenate([grid[j], grid[j + 1]])
    g_a, g_h = _conditions(model, [np.ascontiguousarray(rows[:, i]) for i in range(len(names))])
    E = pt.size
    return stable, pt, j, np.stack([g_a[:E], g_a[E:], g_h[:E], g_h[E:]])


def _refine(model, names, Pe, x0, x1, g, low_stable):
    """The crossing speed in every bracket [x0, x1] of the points Pe, and the condition that crossed there."""
    iv = names.index("V")
    ga0, ga1, gh0, gh1 = g
    use_a = np.sign(ga0) != np.sign(ga1)
    use_h = ~use_a & (np.sign(gh0) != np.sign(gh1))
    cond = np.where(use_a, 0, np.where(use_h, 1, 2))
    where = np.zeros(x0.size)
    smooth = cond < 2
    if np.any(smooth):
        Ps, cs = Pe[smooth].copy(), cond[smooth]

        def f(x):
            Ps[:, iv] = x
            a, h = _conditions(model, [np.ascontiguousarray(Ps[:, i]) for i in range(len(names))])
            return np.where(cs == 0, a, h)

        f0 = np.where(cs == 0, ga0[smooth], gh0[smooth])
        f1 = np.where(cs == 0, ga1[smooth], gh1[smooth])
        where[smooth] = illinois(f, x0[smooth], x1[smooth], f0, f1, iters=60, rtol=1e-14)
    rough = ~smooth
    if np.any(rough):
        Pr = Pe[rough].copy()
        a, b = x0[rough], x1[rough]
        sa = low_stable[rough]
        for _ in range(60):                                       # bounded: 2^-60 of a grid step
            mid = 0.5 * (a + b)
            Pr[:, iv] = mid
            same = np.asarray(model.is_stable(**{name: Pr[:, i] for i, name in enumerate(names)})) == sa
            a, b = np.where(same, mid, a), np.where(same, b, mid)
        where[rough] = 0.5 * (a + b)
    return where, cond


def critical_speed(model, V=None, n_speeds: int = 256, *, si=None, **params) -> CriticalSpeed:
    """Lowest speed of instability and every speed interval of instability, per parameter point.

    ``status`` tells the three cases apart: ``"onset"`` (stable at the range's lowest speed, unstable from
    ``speed`` on), ``"unstable_at_low"`` (``speed`` is the lowest speed ``lo`` and ``stable_at_low`` is False:
    unstable already there - not stable) and ``"stable"`` (never unstable in the range: ``speed = inf``).

    The stability verdict (:meth:`is_stable`) is scanned on ``n_speeds`` speeds between ``V = (lo, hi)``
    for every point; each change between two grid speeds is refined on the crossing condition that
    changed sign there, ``a_n`` (a real root through zero) or ``H_{n-1}`` (a pair of roots through the
    imaginary axis), both of the polynomial normalised to ``a_0 > 0``, by the Illinois method to
    ``1e-14`` relative; where neither changed sign alone (several conditions at once, ``a_0`` through
    zero) the change is located by bisection on the verdict.  Intervals of instability narrower than the
    grid step can be missed: choose ``n_speeds`` accordingly.

    Parameters
    ----------
    model : LinearModel
        A polynomial model with a speed parameter ``V``.
    V : tuple
        Speed range ``(lo, hi)`` or ``(lo, hi, n)`` in the model's units of ``V``, ``0 < lo < hi``.
    n_speeds : int
        Number of grid speeds (2 to :data:`MAX_SPEEDS`; overridden by ``n`` in ``V``).
    si : Parameters, optional
        A dimensional parameter set: ``V`` and the speeds of the result are then in m/s and ``**params`` are
        SI quantities, among them a ``[tir]`` set's tyre ``load`` [N] and ``pressure`` [Pa] (arrays
        broadcast; a, sigma, t, C_Falpha follow the tyre at each point; each point is scanned on its own
        ``n_speeds`` speeds between ``lo`` and ``hi``).
    **params
        The other parameters; arrays broadcast (the result has their broadcast shape).

    Returns
    -------
    CriticalSpeed
        ``speed``, ``status``, ``condition``, ``stable_at_low``, ``ranges`` (a list of intervals for scalar
        parameters).

    Raises
    ------
    ValueError
        A model without Hurwitz conditions or without ``V``, a bad range, parameters outside their domain.
    """
    model = require_model(model)
    _hurwitz_capable(model, "critical_speed")
    if si is not None or any(k in params for k in TYRE_AXES):
        if si is None:
            raise ValueError("load and pressure are axes of a tyre file: give si= a Parameters with a [tir] table")
        return _critical_speed_si(model, si, V, n_speeds, params)
    if V is None:
        raise ValueError("critical_speed needs a speed range V=(lo, hi)")
    lo, hi, nV = _speed_range(model, V, n_speeds)
    names = list(model.parameter_specs)
    cols, shape = model.validate(**{**params, "V": lo})
    P = np.stack(cols, axis=-1)
    N = P.shape[0]
    grid = np.linspace(lo, hi, nV)
    speed = np.full(N, np.nan)
    cond = np.full(N, "", dtype=object)
    ranges = np.empty(N, dtype=object)
    step = max(1, SCAN_BLOCK // nV)
    first, last, pts, js, gs = np.zeros(N, dtype=bool), np.zeros(N, dtype=bool), [], [], []
    for s in range(0, N, step):                                  # scan in blocks of points: O(block) temporaries
        e = min(s + step, N)
        stable, pt, j, g = _scan(model, names, P[s:e], grid)
        first[s:e], last[s:e] = stable[:, 0], stable[:, -1]
        pts.append(pt + s)
        js.append(j)
        gs.append(g)
    pt, j, g = np.concatenate(pts), np.concatenate(js), np.concatenate(gs, axis=1)
    # crossings of a point alternate: the k-th change is an onset iff (k even) == stable at the lowest speed
    k = np.arange(pt.size) - np.searchsorted(pt, pt)
    onset = (k % 2 == 0) == first[pt]
    where, cd = _refine(model, names, P[pt], grid[j], grid[j + 1], g, onset) if pt.size else (np.zeros(0), pt)
    low = first
    bounds = np.searchsorted(pt, np.arange(N + 1))
    # a point stable at the lowest speed loses stability at its first crossing
    onsets = first & (np.diff(bounds) > 0)
    speed[onsets] = where[bounds[:-1][onsets]]
    cond[onsets] = np.array(_CONDITIONS, dtype=object)[np.asarray(cd, dtype=int)[bounds[:-1][onsets]]]
    # the ends of the unstable ranges, point by point in order: lo (unstable at the lowest speed), the
    # crossings, hi (unstable at the highest): start, end, start, end, ...
    lead, trail = ~first, ~last
    offset = np.concatenate([[0], np.cumsum(np.diff(bounds) + lead + trail)])
    ends = np.empty(offset[-1])
    ends[offset[:-1][lead]] = lo
    ends[offset[1:][trail] - 1] = hi
    ends[offset[pt] + lead[pt] + k] = where
    for i in range(N):                                            # bounded: one pass over the points
        ranges[i] = ends[offset[i]:offset[i + 1]].reshape(-1, 2)
    status = np.where(onsets, "onset", np.where(first, "stable", "unstable_at_low"))
    speed[~first] = lo                                            # unstable at the lowest speed: from lo on
    speed[first & ~onsets] = np.inf                               # never unstable in the range
    ranges = ranges.reshape(shape)
    if shape == ():
        ranges = [(float(a), float(b)) for a, b in ranges[()]]
    return CriticalSpeed(speed.reshape(shape), cond.astype(str).reshape(shape), low.reshape(shape),
                         ranges, (lo, hi, nV), status.reshape(shape))


def sensitivity(model, V=None, n_speeds: int = 256, **params) -> dict:
    """``dV_crit/dp`` of the critical speed for every parameter, exact from the generated gradients.

    At the critical speed (:func:`critical_speed`) the active crossing condition ``g(p, V) = 0`` (``a_n`` or
    ``H_{n-1}``) holds; the implicit-function theorem gives ``dV/dp_i = -(dg/dp_i) / (dg/dV)`` with the
    gradients of the generated boundary function (casadi's algorithmic differentiation of the nested
    minors: no finite differences).

    Parameters
    ----------
    model : LinearModel
        A polynomial model with a speed parameter ``V``.
    V : tuple
        Speed range ``(lo, hi)`` or ``(lo, hi, n)``, as for :func:`critical_speed`.
    n_speeds : int
        Number of grid speeds of the scan.
    **params
        The other parameters; arrays broadcast.

    Returns
    -------
    dict
        ``"V_crit"``: the critical speed; then per parameter other than ``V`` the derivative ``dV_crit/dp``
        (arrays of the broadcast shape; NaN where there is no onset in the range - ``status`` of
        :func:`critical_speed` not ``"onset"``, ``V_crit`` then ``lo`` or ``inf`` - or it was located by
        bisection).
    """
    crit = critical_speed(model, V=V, n_speeds=n_speeds, **params)
    names = list(model.parameter_specs)
    iv = names.index("V")
    cols, shape = model.validate(**{**params, "V": V[0]})
    P = np.stack(cols, axis=-1)
    speed, cond = np.asarray(crit.speed).ravel(), np.asarray(crit.condition).ravel()
    out = np.full((P.shape[0], len(names)), np.nan)
    be = boundary_evaluator(model.key)
    for i in np.nonzero(np.isin(cond, _CONDITIONS[:2]))[0]:         # bounded: one call per point
        be.point[:] = P[i]
        be.point[iv] = speed[i]
        be()
        row = be.dg[_CONDITIONS.index(cond[i])]
        out[i] = -row / row[iv]
    result = {"V_crit": crit.speed}
    result.update({name: out[:, k].reshape(shape) for k, name in enumerate(names) if k != iv})
    return result


# ---------------------------------------------------------------------- probability of shimmy
def wilson_interval(k, n, level: float = 0.95):
    """Wilson score interval of a binomial proportion ``k / n``.

    Parameters
    ----------
    k : array_like
        Successes (here: unstable samples).
    n : int or array_like
        Trials.
    level : float
        Confidence level in (0, 1).

    Returns
    -------
    (p, lower, upper) : tuple of ndarray
    """
    from scipy.stats import norm
    if not 0 < level < 1:
        raise ValueError(f"level must be in (0, 1), got {level!r}")
    k, n = np.asarray(k, dtype=float), np.asarray(n, dtype=float)
    if np.any(n < 1) or np.any(k < 0) or np.any(k > n):
        raise ValueError("wilson_interval needs n >= 1 and 0 <= k <= n")
    z = norm.ppf(0.5 + level / 2)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return p, np.maximum(centre - half, 0.0), np.minimum(centre + half, 1.0)


def sobol_first_order(f_A, f_B, f_AB):
    """First-order Sobol indices by the Saltelli (2010) estimator, centred as SALib does.

    ``S_i = mean(f_B (f_AB_i - f_A)) / Var([f_A, f_B])`` with ``AB_i`` the matrix A whose column i is taken
    from B, every ``f`` first centred by the mean over all evaluations (``f_A``, ``f_B``, ``f_AB``; this
    lowers the estimator's variance and leaves its expectation unchanged).

    Parameters
    ----------
    f_A, f_B : ndarray, shape (N, ...)
        The output at the two independent base samples A and B.
    f_AB : ndarray, shape (d, N, ...)
        The output at ``AB_i`` for every parameter i.

    Returns
    -------
    ndarray, shape (d, ...)
        NaN where the output does not vary.
    """
    f_A, f_B, f_AB = (np.asarray(x, dtype=float) for x in (f_A, f_B, f_AB))
    mean = (f_A.sum(axis=0) + f_B.sum(axis=0) + f_AB.sum(axis=(0, 1))) / (f_A.shape[0] * (2 + f_AB.shape[0]))
    f_A, f_B, f_AB = f_A - mean, f_B - mean, f_AB - mean
    var = np.var(np.concatenate([f_A, f_B]), axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.mean(f_B[None] * (f_AB - f_A[None]), axis=1) / np.where(var > 0, var, np.nan)


def _unstable_on(model, speeds, samples, fixed, transform, block):
    """Unstable indicator (N, nV) of the samples (dict of (N,)) at the speeds, in blocks of points."""
    N, nV = len(next(iter(samples.values()))), speeds.size
    out = np.empty((N, nV), dtype=bool)
    if transform is None and kernel_for(model.key) is not None:
        # the SIMD kernel walks the (N, 1) x (1, nV) grid itself (memory O(its block) besides the answer): one
        # call, each sample drawn once, the speeds broadcast, coefficients of the samples alone planned on (N, 1)
        values = {**fixed, **{k: v[:, None] for k, v in samples.items()}, "V": speeds[None, :]}
        np.logical_not(np.broadcast_to(np.asarray(model.is_stable(**values)), (N, nV)), out=out)
        return out
    step = max(1, block // nV)
    for s in range(0, N, step):
        e = min(s + step, N)
        values = {**fixed, **{k: v[s:e, None] for k, v in samples.items()}, "V": speeds[None, :]}
        params = transform(values) if transform is not None else values
        out[s:e] = ~np.broadcast_to(np.asarray(model.is_stable(**params)), (e - s, nV))
    return out


def shimmy_probability(model, speeds, distributions: dict, n: int = 4096, seed=None, level: float = 0.95,
                       n_sobol: int | None = 1024, transform=None, block: int = DEFAULT_BLOCK, **fixed):
    """Probability of instability against speed, with Wilson bands, and the parameters ranked by effect.

    The probability comes from ``n`` independent Monte Carlo draws of the parameters (so the Wilson interval
    of a binomial proportion applies).  The ranking comes from first-order Sobol indices of the instability
    indicator (:func:`sobol_first_order` on a Saltelli design of ``n_sobol`` base points from a scrambled
    Sobol sequence), per speed and aggregated over the speeds weighted by the indicator's variance (the
    variance-weighted index of a vector output).

    Parameters
    ----------
    model : LinearModel
        A model with a speed parameter ``V`` (polynomial or delay).
    speeds : array_like
        Speeds (1-D), in the model's units of ``V``, or in the caller's units with ``transform``.
    distributions : dict
        Parameter name -> distribution (``ppf`` and ``rvs``, e.g. ``scipy.stats.uniform(0.85, 0.3)``).
    n : int
        Monte Carlo draws (1 to :data:`MAX_POINTS`).
    seed : int or numpy.random.Generator, optional
        Seed of both samples (a Generator gives one integer seed; ``None`` draws one); the integer used is
        the attribute ``seed``.
    level : float
        Confidence level of the bands.
    n_sobol : int or None
        Base points of the Sobol design (``(d + 2) n_sobol`` evaluations per speed); ``None`` skips it.
    transform : callable, optional
        ``transform(values) -> model parameters``: ``values`` holds the sampled quantities as arrays (N, 1),
        ``"V"`` as the speeds (1, nV) and the ``fixed`` ones; e.g. SI quantities to the non-dimensional groups
        with :meth:`shimmy_sym.units.Parameters.nondimensional`.
    block : int
        Points evaluated at once by ``transform`` and by a model without a SIMD kernel (a polynomial model's
        kernel streams every point of the draws x speeds grid in one call, in memory of its own block).
    **fixed
        Fixed values of other parameters (passed through ``transform`` when given); not ``V``.

    Returns
    -------
    xarray.Dataset
        ``probability``, ``lower``, ``upper`` over ``V``; ``first_order`` (parameter, V) and
        ``first_order_total`` (parameter) - the first-order index aggregated over the speeds, not a total-order
        index; estimates scatter by about 1/sqrt(n_sobol), so a small negative value means no measurable
        effect - with the attribute ``ranking`` (names by
        decreasing aggregated index).

    Raises
    ------
    ValueError
        Bad speeds, distributions, sizes or seed; ``V`` sampled or fixed (it is the axis).
    """
    xr = _xarray()
    model = require_model(model)
    speeds = np.asarray(speeds, dtype=float)
    if speeds.ndim != 1 or speeds.size == 0 or not np.all(np.isfinite(speeds)):
        raise ValueError("speeds must be a non-empty 1-D array of finite speeds")
    if not isinstance(distributions, dict) or not distributions:
        raise ValueError("distributions must be a non-empty dict: parameter name -> scipy.stats distribution")
    for name, dist in distributions.items():
        if not _is_distribution(dist):
            raise ValueError(f"distributions[{name!r}] must be a distribution with ppf and rvs, got {dist!r}")
        if transform is None and name not in model.parameter_specs:
            raise ValueError(f"unknown parameter {name!r} for model {model.key!r}; parameters are "
                             f"{list(model.parameter_specs)}")
    if "V" in distributions:      # it would be replaced by the speeds, yet recorded and ranked
        raise ValueError("distributions['V']: V is the axis of shimmy_probability (the speeds), it cannot be "
                         "sampled; give the speeds to cover instead")
    if "V" in fixed:
        raise ValueError("V= : V is the axis of shimmy_probability (the speeds); do not also pass V=")
    seed = _seed_int(seed)
    for name, val in (("n", n), ("n_sobol", 1 if n_sobol is None else n_sobol)):
        if isinstance(val, bool) or not isinstance(val, (int, np.integer)) or not 1 <= val <= MAX_POINTS:
            raise ValueError(f"{name} must be an integer in [1, {MAX_POINTS}], got {val!r}")
    d = len(distributions)
    check_memory(f"shimmy_probability with n = {int(n)} draws at {speeds.size} speeds",
                 int(n) * (8 * d + 2 * speeds.size))
    if n_sobol is not None:
        check_memory(f"shimmy_probability with n_sobol = {int(n_sobol)} ({(d + 2) * int(n_sobol)} points) at "
                     f"{speeds.size} speeds", (d + 2) * int(n_sobol) * (16 * d + 9 * speeds.size))
    names = list(distributions)
    d = len(names)
    u = np.random.default_rng(seed).random((int(n), d))
    mc = {k: np.asarray(distributions[k].ppf(np.ascontiguousarray(u[:, j])), dtype=float)
          for j, k in enumerate(names)}                      # contiguous: see _Sampler.values
    unstable = _unstable_on(model, speeds, mc, fixed, transform, block)
    p, lower, upper = wilson_interval(unstable.sum(axis=0), int(n), level)
    ds = xr.Dataset({"probability": ("V", p), "lower": ("V", lower), "upper": ("V", upper)},
                    coords={"V": speeds})
    ds["probability"].attrs["description"] = f"probability of instability ({int(n)} Monte Carlo draws)"
    ds["lower"].attrs["description"] = f"lower end of the {level:.0%} Wilson interval"
    ds["upper"].attrs["description"] = f"upper end of the {level:.0%} Wilson interval"
    if n_sobol is not None:
        from scipy.stats import qmc
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            w = qmc.Sobol(2 * d, scramble=True, seed=seed).random(int(n_sobol))
        A, B = w[:, :d], w[:, d:]
        design = [A, B] + [np.where(np.arange(d) == i, B, A) for i in range(d)]
        U = np.concatenate(design)
        values = {k: np.asarray(distributions[k].ppf(np.ascontiguousarray(U[:, j])), dtype=float)
                  for j, k in enumerate(names)}
        f = _unstable_on(model, speeds, values, fixed, transform, block).astype(float)
        f = f.reshape(d + 2, int(n_sobol), speeds.size)
        S = sobol_first_order(f[0], f[1], f[2:])                        # (d, nV)
        var = np.var(np.concatenate([f[0], f[1]]), axis=0)
        total = np.nansum(np.where(var > 0, S * var, 0.0), axis=1) / var.sum() if var.sum() > 0 else np.full(d, np.nan)
        ds = ds.assign_coords(parameter=("parameter", names))
        ds["first_order"] = (("parameter", "V"), S)
        ds["first_order_total"] = ("parameter", total)
        ds["first_order"].attrs["description"] = "first-order Sobol index of the instability indicator per speed"
        ds["first_order_total"].attrs["description"] = (
            "first-order Sobol index aggregated over the speeds, weighted by the indicator's variance (not the "
            "total-order index S_T); an estimate: about +-1/sqrt(n_sobol) around 0 for a parameter without "
            "effect, so small negative values mean no measurable effect")
        ds.attrs["ranking"] = ", ".join(names[i] for i in np.argsort(-np.nan_to_num(total, nan=-np.inf)))
    ds.attrs.update({"model": model.key, "n": int(n), "level": level,
                     "distributions": "; ".join(f"{k}: {_describe(v)}" for k, v in distributions.items())})
    ds.attrs["seed"] = seed                 # the integer seed actually used (drawn if none was given)
    return ds


class _LazyLength:
    """Stands for a sample not drawn yet (lazy sweeps): only its length is known."""

    def __init__(self, n):
        self.n = n

    def __len__(self):
        return self.n


# ---------------------------------------------------------------------- SI sweeps over a tyre's load and pressure
#: the axes of an SI sweep besides the quantities of :data:`shimmy_sym.units.QUANTITIES`: the tyre's operating point
TYRE_AXES = {"load": ("N", "vertical wheel load of the tyre file"),
             "pressure": ("Pa", "inflation pressure of the tyre file")}
#: largest number of points of an SI critical-speed request (one scan per point: each has its own speed scale)
MAX_SI_POINTS = 100_000


def _si_value(name, value):
    """An SI axis value: numbers are SI; strings carry their unit."""
    from shimmy_sym.tyres.setting import parse_load, parse_pressure
    from shimmy_sym.units import parse_quantity
    if isinstance(value, str):
        if name == "load":
            return parse_load(value)
        if name == "pressure":
            return parse_pressure(value)
        return parse_quantity(name, value)
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"parameter {name!r}: values must be finite, got {value!r}")
    return arr


def _si_overrides(model, params, values: dict, what: str):
    """Non-dimensional parameters of ``model`` at SI ``values`` (arrays broadcast), the tyre quantities too."""
    from shimmy_sym.units import QUANTITIES, Parameters
    if not isinstance(params, Parameters):
        raise ValueError(f"si must be a shimmy_sym.Parameters (e.g. from ss.load_parameters), got {params!r}")
    unknown = sorted(set(values) - set(QUANTITIES) - set(TYRE_AXES))
    if unknown:
        raise ValueError(f"unknown quantity {unknown} of an SI {what}; known: {sorted(QUANTITIES)} and "
                         f"{list(TYRE_AXES)}")
    overrides = {k: v for k, v in values.items() if k not in TYRE_AXES}
    tyre_q = {}
    if "load" in values or "pressure" in values:
        if params.tyre is None:
            raise ValueError("load and pressure are axes of a tyre file: give si= a Parameters with a [tir] table "
                             "(ss.load_parameters of a TOML file with [tir] file = ..., load = ...)")
        tyre_q = params.tyre.quantities(values.get("load"), values.get("pressure"))
        clash = sorted(set(tyre_q) & set(overrides))
        if clash:
            raise ValueError(f"{', '.join(clash)} {'is' if len(clash) == 1 else 'are'} given by the tyre at each "
                             "load and pressure; do not sweep or fix them as well")
        overrides.update(tyre_q)
    nd = params.nondimensional(model.name, overrides)
    dropped = sorted(set(nd) - set(model.parameter_specs))
    if dropped:
        raise ValueError(f"{model.key} has no parameter {', '.join(dropped)} (from the parameter set's quantities)")
    return nd, tyre_q


def _sweep_si(model, params, variables, block, axes):
    """:func:`sweep` over SI quantities and a tyre's load and pressure (grid only)."""
    from shimmy_sym.units import QUANTITIES
    xr = _xarray()
    grid, fixed = {}, {}
    for name, value in axes.items():
        v = _si_value(name, value)
        if np.ndim(v) == 0:
            fixed[name] = float(v)
        elif np.ndim(v) == 1 and len(v) > 0:
            grid[name] = np.asarray(v, dtype=float)
        else:
            raise ValueError(f"parameter {name!r}: give a scalar or a 1-D array of values, got shape {np.shape(v)}")
    if not grid:
        raise ValueError("nothing to sweep: give at least one quantity as a 1-D array of values")
    names = list(grid)
    sizes = tuple(len(grid[n]) for n in names)
    total = int(np.prod(sizes, dtype=np.int64))
    if total > MAX_POINTS:
        raise ValueError(f"the sweep has {total} points, more than MAX_POINTS = {MAX_POINTS}")
    mesh = np.meshgrid(*(grid[n] for n in names), indexing="ij")
    values = {**fixed, **dict(zip(names, mesh))}
    nd, tyre_q = _si_overrides(model, params, values, "sweep")
    cols, shape = model.validate(**{k: np.broadcast_to(v, sizes) for k, v in nd.items()})
    flat = {name: c for name, c in zip(model.parameter_specs, cols)}
    out = {v: np.empty(total, dtype=_DTYPES[v]) for v in variables}
    for s in range(0, total, int(block)):                         # bounded temporaries, as the grid sweep
        e = min(s + int(block), total)
        for v, arr in _evaluate(model, {k: c[s:e] for k, c in flat.items()}, variables, e - s).items():
            out[v][s:e] = arr
    data = {v: (tuple(names), out[v].reshape(sizes)) for v in variables}
    unit = lambda n: TYRE_AXES[n][0] if n in TYRE_AXES else QUANTITIES[n].unit
    text = lambda n: TYRE_AXES[n][1] if n in TYRE_AXES else QUANTITIES[n].description
    coords = {n: xr.Variable((n,), grid[n], attrs={"unit": unit(n), "description": text(n)}) for n in names}
    for n, v in fixed.items():
        coords[n] = xr.Variable((), v, attrs={"unit": unit(n), "description": text(n)})
    ds = xr.Dataset(data, coords=coords)
    for v in variables:
        ds[v].attrs.update(_variable_attrs(model, v))
    for k, v in tyre_q.items():
        ds[k] = (tuple(names), np.broadcast_to(v, sizes).copy())
        ds[k].attrs.update({"unit": QUANTITIES[k].unit, "description": QUANTITIES[k].description + " (tyre file)"})
    ds.attrs.update({"model": model.key, "title": model.title, "method": "grid", "variable": model.variable,
                     "created_by": "shimmy_sym.sweeps", "units": "SI"})
    if params.tyre is not None:
        ds.attrs["tyre"] = params.tyre.describe()
    return ds


def _critical_speed_si(model, params, V, n_speeds, axes) -> CriticalSpeed:
    """:func:`critical_speed` with ``V`` in m/s and SI quantities (a tyre's load and pressure), broadcast."""
    if V is None:
        raise ValueError("critical_speed needs a speed range V=(lo, hi) [m/s]")
    lo, hi, nV = _speed_range(model, V, n_speeds)
    values = {k: _si_value(k, v) for k, v in axes.items()}
    if "V" in values:
        raise ValueError("V is the scanned speed range; do not give it as a quantity")
    shape = np.broadcast_shapes(*(np.shape(v) for v in values.values())) if values else ()
    N = int(np.prod(shape, dtype=np.int64)) if shape else 1
    if N > MAX_SI_POINTS:
        raise ValueError(f"{N} points, more than MAX_SI_POINTS = {MAX_SI_POINTS} (each point is one speed scan)")
    values = {k: np.broadcast_to(v, shape) for k, v in values.items()}
    nd, _ = _si_overrides(model, params, {**values, "V": np.ones(shape)}, "critical speed")
    per_ms = np.broadcast_to(nd.pop("V"), shape).ravel()          # non-dimensional V of 1 m/s, per point
    nd = {k: np.broadcast_to(v, shape).ravel() for k, v in nd.items()}
    speed, cond = np.full(N, np.nan), np.full(N, "", dtype=object)
    low, ranges = np.zeros(N, dtype=bool), np.empty(N, dtype=object)
    status = np.full(N, "", dtype=object)
    for i in range(N):                                             # bounded by MAX_SI_POINTS
        one = critical_speed(model, V=(lo * per_ms[i], hi * per_ms[i], nV), **{k: v[i] for k, v in nd.items()})
        speed[i] = float(one.speed) / per_ms[i]
        cond[i] = str(one.condition)
        low[i] = bool(one.stable_at_low)
        status[i] = str(one.status)
        r = one.ranges.item() if isinstance(one.ranges, np.ndarray) else one.ranges
        ranges[i] = np.asarray(r, dtype=float).reshape(-1, 2) / per_ms[i]
    ranges = ranges.reshape(shape)
    if shape == ():
        ranges = [(float(a), float(b)) for a, b in ranges[()]]
    return CriticalSpeed(speed.reshape(shape), cond.astype(str).reshape(shape), low.reshape(shape),
                         ranges, (lo, hi, nV), status.astype(str).reshape(shape))
