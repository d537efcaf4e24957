"""The compiled SIMD kernels of the polynomial models: streaming, multi-threaded, exact.

:mod:`shimmy_sym.symbolic.kernel` writes, per polynomial model variant, a plain-C structure-of-arrays kernel
(``generated/c/<key>.kernel.c``) replaying the evaluator's casadi graph; the loader compiles it at first use
(:func:`~shimmy_sym.numeric.loader.kernel_library`).  This module calls it:

* :class:`Kernel` ``.hurwitz`` gives the coefficients and Hurwitz minors ((6.13), (6.16), (6.45)), equal to
  the casadi evaluator's bit for bit;
* :class:`Kernel` ``.walk`` gives the strict Hurwitz verdict of ``Model.is_stable``, or the number of
  right-half-plane roots of ``Model.unstable_count`` from Routh's array, streamed over the points of a
  broadcast grid: the kernel's strided walker reads every parameter through its own strides and gathers each
  block of 256 points itself, so a whole task is one C call and no full-shape copy of a parameter is made.
  The plan evaluates each coefficient on the broadcast shape of the parameters it depends on (``a_0 = sigma
  V^2`` of an e x V grid on the V row only) and the walk reads it through strides.  Every parameter value is
  checked against its domain in the same pass (fused validation: :class:`OutOfDomain` names the first
  offending point).  Up to :data:`SMALL` points are one call on the calling thread.  The points the kernel
  flags (a non-finite coefficient, minors under/overflowing; for the count a first-column entry zero or not
  certain to its sign) are decided by the model's slow path (Routh on balanced coefficients; the roots).

Without a C compiler the kernel's fallback is :class:`NumpyKernel`: the same instruction list of the casadi
evaluator replayed in numpy, one ufunc per operation over blocks of 8192 points (its work arrays stay in the
cache), equal to the casadi VM bit for bit and several times faster than the VM's map.

Tasks run on a thread pool (``threads=``, or ``$SHIMMY_SYM_THREADS``; default 1): one contiguous range of
points on one thread, up to four ranges per thread otherwise, each a single ctypes call (which releases the
GIL), so two threads use two cores with no Python work per block.  ``SHIMMY_SYM_NO_KERNEL=1`` forces the casadi path
(:func:`kernel_for` returns ``None``), as does the absence of a C compiler.
"""
from __future__ import annotations

import ctypes
import functools
import os
import warnings
from concurrent.futures import ThreadPoolExecutor

import casadi as ca
import numpy as np

from shimmy_sym.numeric.loader import kernel_library, load_function
from shimmy_sym.numeric.registry import load_metadata

__all__ = ["Kernel", "NumpyKernel", "numpy_kernel", "StreamedColumns", "OutOfDomain", "kernel_for", "kernel_enabled",
           "check_threads", "default_threads", "MAX_THREADS", "CHUNK", "SMALL", "THREADS_MIN", "RUN_MIN",
           "PLAN_SHARE", "DOMAIN_CODES"]

#: largest accepted ``threads=``
MAX_THREADS = 64
#: points per streamed block (one task of the thread pool; the C kernel works in sub-blocks of 256 inside)
CHUNK = 1 << 15


def check_threads(threads) -> int:
    """``threads`` as an int in ``1..MAX_THREADS``; ``None`` gives :func:`default_threads`.

    Parameters
    ----------
    threads : int or None
        Threads over blocks.

    Raises
    ------
    ValueError
        Not an integer in ``1..MAX_THREADS``.
    """
    if threads is None:
        return default_threads()
    if isinstance(threads, (bool, np.bool_)) or not isinstance(threads, (int, np.integer)):
        raise ValueError(f"threads must be an integer between 1 and {MAX_THREADS}, got {threads!r}")
    if not 1 <= int(threads) <= MAX_THREADS:
        raise ValueError(f"threads must be between 1 and {MAX_THREADS}, got {int(threads)}")
    return int(threads)


def default_threads() -> int:
    """Threads when none are given: ``$SHIMMY_SYM_THREADS`` (1..MAX_THREADS), else 1."""
    env = os.environ.get("SHIMMY_SYM_THREADS", "").strip()
    if not env:
        return 1
    try:
        value = int(env)
    except ValueError:
        raise ValueError(f"SHIMMY_SYM_THREADS must be an integer between 1 and {MAX_THREADS}, got {env!r}") from None
    if not 1 <= value <= MAX_THREADS:
        raise ValueError(f"SHIMMY_SYM_THREADS must be between 1 and {MAX_THREADS}, got {value}")
    return value


def kernel_enabled() -> bool:
    """False when ``SHIMMY_SYM_NO_KERNEL`` is set (to anything but ``0``): the casadi path is forced."""
    return os.environ.get("SHIMMY_SYM_NO_KERNEL", "") in ("", "0")


class StreamedColumns:
    """Parameter columns of a broadcast shape, produced block by block (never the full broadcast grid).

    A block is a run of consecutive flat (C-order) indices: a range along one axis (the first whose trailing
    dimensions exceed :data:`CHUNK` points) at fixed leading indices.  A scalar parameter is a constant
    column, an array of the full shape a view of its flat storage, any other a broadcast copied into a
    block-sized buffer.

    Parameters
    ----------
    values : list of ndarray
        Validated parameter values, each of its own shape (``LinearModel.validated_values``).
    shape : tuple
        Their broadcast shape.
    chunk : int
        Largest block.
    """

    def __init__(self, values, shape, chunk: int = CHUNK):
        self.shape = tuple(shape)
        self.size = int(np.prod(self.shape, dtype=np.int64))
        self.chunk = int(chunk)
        self._kinds = []
        for v in values:
            if v.size == 1:     # a constant column, shared read-only by every block
                self._kinds.append(("const", np.full(min(self.size, self.chunk), float(v.reshape(-1)[0]))))
            elif v.shape == self.shape:
                self._kinds.append(("full", np.ascontiguousarray(v, dtype=float).reshape(-1)))
            else:
                self._kinds.append(("bcast", np.broadcast_to(v, self.shape)))

    def blocks(self):
        """``[(start, stop, index)]``: consecutive flat ranges covering every point once, in order."""
        shape, chunk = self.shape, self.chunk
        if self.size == 0:
            return []
        k, inner = len(shape), 1
        while k > 0 and inner * shape[k - 1] <= chunk:
            inner *= shape[k - 1]
            k -= 1
        if k == 0:
            return [(0, self.size, ())]
        axis = k - 1
        per = max(1, chunk // inner)
        out, start = [], 0
        for lead in np.ndindex(*shape[:axis]):
            for j0 in range(0, shape[axis], per):
                j1 = min(j0 + per, shape[axis])
                out.append((start, start + (j1 - j0) * inner, lead + (slice(j0, j1),)))
                start += (j1 - j0) * inner
        return out

    def columns(self, start: int, stop: int, index) -> list:
        """Contiguous float64 columns of the points ``start:stop`` of one block.

        Parameters
        ----------
        start, stop : int
            The block's flat range.
        index : tuple
            The block's index into the broadcast shape (from :meth:`blocks`).
        """
        m = stop - start
        cols = []
        for kind, v in self._kinds:
            if kind == "const":
                cols.append(v[:m])
            elif kind == "full":
                cols.append(v[start:stop])
            else:
                part = v[index]
                buf = np.empty(m)
                np.copyto(buf.reshape(part.shape), part)
                cols.append(buf)
        return cols

    def strided(self):
        """The grid as the strided C verdict walks it: ``(shape, bases, strides, views)``.

        Each parameter is its broadcast view over :attr:`shape` (stride 0 along a broadcast axis), given by a
        base pointer and its strides in elements; axes of length 1 are dropped and axes every parameter walks
        contiguously are merged (a full array becomes one axis), so the kernel's runs along the last axis are
        as long as possible.

        Returns
        -------
        shape : ndarray of int64, shape (ndim,)
        bases : ndarray of int64, the address of each parameter's base
        strides : ndarray of int64, shape (parameters, ndim)
        views : list of ndarray
            The broadcast views the pointers point into (keep them alive during the call).
        """
        views = []
        for kind, v in self._kinds:
            if kind == "const":
                v = v[:1].reshape((1,) * len(self.shape))
            elif kind == "full":
                v = v.reshape(self.shape)
            views.append(v)
        return _layout(views, self.shape)

    def take(self, flat_index: np.ndarray) -> list:
        """Columns of the points at the given flat indices (for the few points of a slow path).

        Parameters
        ----------
        flat_index : ndarray of int
            Flat (C-order) indices into the broadcast shape.
        """
        out = []
        for kind, v in self._kinds:
            if kind == "const":
                out.append(np.full(flat_index.size, v[0]))
            elif kind == "full":
                out.append(v[flat_index])
            else:
                out.append(np.ascontiguousarray(v.flat[flat_index]))
        return out


# numpy >= 2 moved byte_bounds to numpy.lib.array_utils (the pyproject floor is numpy 1.24)
_byte_bounds = getattr(getattr(np.lib, "array_utils", None), "byte_bounds", None) or getattr(np, "byte_bounds")


def _check_reach(view: np.ndarray, shape, strides) -> None:
    """Refuse a layout whose offsets leave the memory of ``view`` (the C kernel trusts the strides it gets: a
    wrong layout is a clear error here, never a read out of bounds).

    Parameters
    ----------
    view : ndarray
        The parameter's broadcast view (its base pointer is the kernel's).
    shape, strides : sequence of int
        The walked axes and the parameter's strides along them, in elements.

    Raises
    ------
    RuntimeError
        Some reachable offset lies outside ``view``'s memory (an internal error).
    """
    reach = [(n - 1) * d for n, d in zip(shape, strides)]
    lowest = view.ctypes.data + 8 * sum(r for r in reach if r < 0)
    highest = view.ctypes.data + 8 * sum(r for r in reach if r > 0) + 8
    low, high = _byte_bounds(view)
    if lowest < low or highest > high:
        raise RuntimeError(f"the strided layout of a parameter leaves its memory (shape {list(shape)}, strides "
                           f"{list(strides)}): an internal error of shimmy_sym")


def _layout(arrays, shape, check: bool = True):
    """The grid as the strided C walker reads it: ``(shape, bases, strides, views)`` (see
    :meth:`StreamedColumns.strided`); ``arrays`` broadcast to ``shape``.  ``bases`` is an int64 array of
    addresses.  A one-value array is a constant (strides 0, nothing to check); ``check=False`` skips
    :func:`_check_reach` for the others too (only for views this module built itself over exactly ``shape``).
    """
    shape = tuple(shape)
    views, own = [], []
    for v in arrays:
        if v.dtype != np.float64 or any(st % 8 for st in v.strides):   # e.g. a field of a record array
            v = np.ascontiguousarray(v, dtype=np.float64)               # (a copy of its own size only)
        if v.size == 1:
            views.append(v)
            own.append(None)
        else:
            view = np.broadcast_to(v, shape)
            views.append(view)
            own.append(view.strides)
    axes = [d for d, length in enumerate(shape) if length != 1]
    dims = [shape[d] for d in axes]
    strides = [[0] * len(axes) if st is None else [st[d] // 8 for d in axes] for st in own]
    k = len(dims) - 1
    while k > 0:            # merge axis k into k-1 where every source walks the pair as one axis
        if all(st[k - 1] == st[k] * dims[k] for st in strides):
            dims[k - 1] *= dims[k]
            del dims[k]
            for st in strides:
                st[k - 1] = st[k]
                del st[k]
        k -= 1
    if not dims:
        dims, strides = [1], [[0] for _ in views]
    if check:
        for view, st, o in zip(views, strides, own):
            if o is not None:
                _check_reach(view, dims, st)
    bases = np.array([v.ctypes.data for v in views], dtype=np.int64)
    return (np.array(dims, dtype=np.int64), bases,
            np.array(strides, dtype=np.int64).reshape(len(views), len(dims)), views)


class OutOfDomain(Exception):
    """A parameter value the fused validation of the walker refused: ``index`` is its flat point in ``shape``.

    Parameters
    ----------
    index : int
        Flat (C-order) index of the first offending point.
    shape : tuple
        The grid the walker was walking (the broadcast shape, or the own shape of a precomputed value).
    """

    def __init__(self, index: int, shape):
        super().__init__(f"a parameter is outside its domain at flat point {index} of {tuple(shape)}")
        self.index, self.shape = int(index), tuple(shape)


#: codes of the fused validation (the walker's ``dom``): a parameter's ``domain`` -> what it checks
DOMAIN_CODES = {"real": 1, "positive": 2, "nonnegative": 3}
#: at most this many points take the single-threaded small path (no thread pool, no plan, no layout checks)
SMALL = 4096
#: below this many points a walk is one call on the calling thread whatever ``threads=`` says: starting the
#: pool (about 0.1 ms) would cost more than a second core saves (at 3-30 ns per point)
THREADS_MIN = 1 << 17
#: a walk whose last axis is shorter than this goes along its longest axis instead (long runs)
RUN_MIN = 256
#: a block-1 value is precomputed on its own broadcast shape when that has at most this share of the points
PLAN_SHARE = 0.5


def _tasks(N: int, threads: int) -> list:
    """Contiguous ``(start, stop)`` ranges of ``N`` points: one C call each, nothing per block from Python.

    One range on one thread; otherwise up to four per thread (of at least :data:`CHUNK` points), so that a
    slower core (a shared machine) does not hold the others back at the end.
    """
    tasks = 1 if threads == 1 else min(4 * threads, max(1, N // CHUNK))
    edges = [N * i // tasks for i in range(tasks + 1)]
    return [(s, e) for s, e in zip(edges, edges[1:]) if e > s]


def _pointers(arrays):
    return (ctypes.c_void_p * len(arrays))(*[a.ctypes.data for a in arrays])


def _check_columns(columns, n_inputs: int, key: str, names=None) -> list:
    """The kernel's input columns as contiguous float64 arrays of one length ``N``, checked before any C call.

    The C entry points trust the pointers they get (``N`` values behind each): a column of another length
    would be read out of bounds (a crash or garbage), so every column must be a real 1-D array of the
    common length ``N``; a column of length 1 (or a scalar) is broadcast to ``N``.

    Parameters
    ----------
    columns : sequence of array_like
        One column per parameter.
    n_inputs : int
        Columns the kernel takes.
    key : str
        Model variant key (for the message).
    names : sequence of str, optional
        The parameters' names (for the message).

    Raises
    ------
    ValueError
        Wrong number of columns, a column not 1-D, not real, or of a length other than ``N`` (or 1).
    """
    columns = list(columns)
    if len(columns) != n_inputs:
        raise ValueError(f"the kernel of {key!r} takes {n_inputs} columns, got {len(columns)}")
    names = list(names) if names is not None and len(names) == n_inputs else [f"#{i}" for i in range(n_inputs)]
    arrays = []
    for name, c in zip(names, columns):
        a = np.asarray(c)
        if a.dtype.kind not in "biuf" or isinstance(c, np.ma.MaskedArray):
            raise ValueError(f"kernel column {name} of {key!r} must be a real (unmasked) float array, "
                             f"got dtype {a.dtype}")
        if a.ndim > 1:
            raise ValueError(f"kernel column {name} of {key!r} must be 1-D, got shape {a.shape}")
        arrays.append(a.reshape(-1))
    lengths = [a.size for a in arrays if a.size != 1]
    N = max(set(lengths), key=lengths.count) if lengths else (arrays[0].size if arrays else 0)
    odd = [f"{nm} has {a.size}" for nm, a in zip(names, arrays) if a.size not in (1, N)]
    if odd:
        raise ValueError(f"the kernel columns of {key!r} must all have one length N (or 1): "
                         f"{', '.join(odd)} where the others have {N}")
    return [np.ascontiguousarray(np.broadcast_to(a, (N,)) if a.size != N else a, dtype=np.float64)
            for a in arrays]


class Kernel:
    """The compiled SIMD kernel of one polynomial model variant (thread safe: no state between calls).

    Parameters
    ----------
    key : str
        Model variant key.

    Raises
    ------
    RuntimeError
        The variant has no kernel or it could not be compiled (use :func:`kernel_for`, which gives ``None``).

    Attributes
    ----------
    flags : tuple of str
        The compiler flags of the loaded library (the native build, or the portable one).
    """

    def __init__(self, key: str):
        meta = load_metadata(key)
        loaded = kernel_library(key)
        if loaded is None:
            raise RuntimeError(f"no compiled kernel for {key!r}")
        lib, self.flags = loaded
        self._bind(lib, meta["kernel_name"], key, len(meta["parameters"]), int(meta["order"]),
                   [p["name"] if isinstance(p, dict) else str(p) for p in meta["parameters"]])

    @classmethod
    def from_library(cls, lib, name: str, n_inputs: int, order: int, key: str = "") -> Kernel:
        """A :class:`Kernel` over a library compiled from :func:`~shimmy_sym.symbolic.kernel.kernel_source`.

        Parameters
        ----------
        lib : ctypes.CDLL
            The loaded library.
        name : str
            Its entry points' prefix.
        n_inputs, order : int
            Parameters and polynomial order of the evaluator it was written from.
        key : str
            A name for messages.
        """
        kern = cls.__new__(cls)
        kern.flags = ()
        kern._bind(lib, name, key, n_inputs, order)
        return kern

    def _bind(self, lib, name, key, n_inputs, order, parameters=None):
        self.key = key
        self.n_inputs = int(n_inputs)
        # parameter names for messages (a kernel built from a bare library: p0, p1, ...)
        self.parameters = list(parameters) if parameters is not None else [f"p{i}" for i in range(self.n_inputs)]
        self.order = int(order)
        self._hurwitz = getattr(lib, name + "_hurwitz")
        self._hurwitz.restype = None
        self._hurwitz.argtypes = [ctypes.c_long, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
        self._walk = getattr(lib, name + "_strided")
        self._walk.restype = ctypes.c_long
        self._walk.argtypes = [ctypes.c_long] * 4 + [ctypes.c_void_p] * 8
        plan = getattr(lib, name + "_plan")
        plan.restype = ctypes.c_long
        plan.argtypes = [ctypes.c_void_p]
        self.n_values = int(plan(None))
        rows = (self.n_values + 1) * self.n_inputs
        table = np.zeros(rows + max(self.n_values + 1, self.n_inputs), dtype=np.int64)
        plan(table.ctypes.data)
        #: operations of each block-1 value's own loop, and of the fused loop of all coefficients
        self.ops = table[rows:rows + self.n_values + 1].copy()
        #: deps[k, j]: block-1 value k (coefficients a_0..a_n, then temporaries) reads parameter j; the last
        #: row: the parameters the minors read directly
        self.deps = table[:(self.n_values + 1) * self.n_inputs].reshape(self.n_values + 1, self.n_inputs) != 0

    def _run(self, tasks, work, threads):
        threads = check_threads(threads)
        if threads == 1 or len(tasks) <= 1:
            return [work(t) for t in tasks]
        with ThreadPoolExecutor(max_workers=min(threads, len(tasks))) as pool:
            return list(pool.map(work, tasks))

    def hurwitz(self, columns, threads=None):
        """Coefficients and Hurwitz minors of ``N`` points, equal to the casadi evaluator's bit for bit.

        Parameters
        ----------
        columns : list of ndarray
            One real 1-D array of length ``N`` (or 1, broadcast) per parameter (``LinearModel.validate``).
        threads : int, optional
            Threads over blocks (1..MAX_THREADS; default :func:`default_threads`).

        Returns
        -------
        coefficients : ndarray, shape (N, n+1)
        hurwitz : ndarray, shape (N, n)
            Views of structure-of-arrays storage (``(n+1, N)``, ``(n, N)``).

        Raises
        ------
        ValueError
            Columns of different lengths, not 1-D or not real (checked before the C call, which trusts them).
        """
        threads = check_threads(threads)
        cols = _check_columns(columns, self.n_inputs, self.key, self.parameters)
        N = cols[0].size if cols else 0
        a = np.empty((self.order + 1, N))
        h = np.empty((self.order, N))

        def work(se):
            s, e = se
            self._hurwitz(e - s, _pointers([c[s:e] for c in cols]), _pointers([r[s:e] for r in a]),
                          _pointers([r[s:e] for r in h]))

        self._run(_tasks(N, threads), work, threads)
        return a.T, h.T

    def stable(self, source: StreamedColumns, threads=None):
        """Strict Hurwitz verdict of every point of ``source``, streamed block by block in the kernel.

        The strided walker reads the broadcast grid (:meth:`StreamedColumns.strided`): memory O(block)
        besides the one-byte-per-point answer, one C call per task of :func:`_tasks`.  (The model's
        :meth:`walk` adds the plan and the fused validation.)

        Parameters
        ----------
        source : StreamedColumns
        threads : int, optional
            Threads over blocks (1..MAX_THREADS; default :func:`default_threads`).

        Returns
        -------
        verdict : ndarray of uint8, shape (N,)
            1 stable, 0 not stable, 2 to be decided by the slow path (``Model.is_stable``'s Routh table or
            its overflow error).
        flagged : int
            Number of 2s.
        """
        threads = check_threads(threads)
        out = np.empty(source.size, dtype=np.uint8)
        if source.size == 0:
            return out, 0
        layout = source.strided()
        zeros = np.zeros(max(self.n_values, self.n_inputs), dtype=np.int64)
        flagged = self._call(0, layout, zeros, zeros, out, None, source.size, threads)
        return out, int(flagged)

    def _call(self, mode, layout, pre, dom, out, vals, size, threads):
        """One walk of a laid-out grid on the thread pool; the summed flags, or :class:`OutOfDomain`.

        ``layout`` is ``(shape, bases, strides, views)`` (:func:`_layout`), ``bases`` a ctypes pointer array
        or the address of an int64 array of addresses.  The integer arguments travel in one int64 array (one
        address taken: the fixed cost of a small call).
        """
        shape, bases, strides, views = layout
        C, ndim = self.n_inputs + self.n_values, len(shape)
        if strides.shape[0] < C:                      # the value sources the plan did not precompute
            bases = np.concatenate([bases, np.full(C - len(bases), bases[0], dtype=np.int64)])
            strides = np.vstack([strides, np.zeros((C - strides.shape[0], ndim), dtype=np.int64)])
        keep = bases
        bases = bases.ctypes.data
        tasks = _tasks(size, threads) if size >= THREADS_MIN else [(0, size)]
        ints = np.concatenate([shape, strides.reshape(-1), pre, dom, np.full(len(tasks), -1)]).astype(np.int64)
        at = ints.ctypes.data
        o_strides = at + 8 * ndim
        o_pre = o_strides + 8 * strides.size
        o_dom = o_pre + 8 * pre.size
        o_bad = o_dom + 8 * dom.size
        out_ptr = out.ctypes.data if out is not None else None
        vals_ptr = _pointers(vals) if vals is not None else None

        def work(t):
            s, e = tasks[t]
            got = self._walk(mode, s, e - s, ndim, at, bases, o_strides, o_pre, o_dom,
                             None if out_ptr is None else out_ptr + s, vals_ptr, o_bad + 8 * t)
            if got == -1:
                raise RuntimeError(f"the strided kernel of {self.key!r} refused its arguments (ndim {ndim})")
            return got

        results = self._run(range(len(tasks)), work, threads) if len(tasks) > 1 else [work(0)]
        del views, keep                # alive until every call has returned
        refused = [int(ints[-len(tasks) + t]) for t, got in enumerate(results) if got == -2]
        if refused:
            raise OutOfDomain(min(refused), ())
        return sum(results)

    def walk(self, mode: str, values, shape, domains=None, threads=None):
        """Verdicts or root counts of a broadcast grid, each block-1 value on its own broadcast shape.

        The plan: a coefficient (or a temporary of the minors) that depends only on parameters of a smaller
        broadcast shape (``a_0 = sigma V^2`` on an e x V grid: the V row) is evaluated once on that shape by
        the walker's mode 2 (a grid of its own, at most :data:`PLAN_SHARE` of the points); the full-shape
        walk reads it through strides (0 along the axes it does not depend on) and computes only the rest.
        No full-shape copy of a parameter is made.  Up to :data:`SMALL` points take a single call on the
        calling thread, on flat columns of their own size.

        Parameters
        ----------
        mode : {"stable", "count"}
            The strict Hurwitz verdict, or Routh's count of right-half-plane roots.
        values : list of ndarray
            One float64 array per parameter, each of its own shape (``LinearModel.validated_values``).
        shape : tuple
            Their broadcast shape.
        domains : sequence of str or None, optional
            Per parameter ``"real"``, ``"positive"``, ``"nonnegative"``: checked in the walk (finite, and
            ``> 0`` / ``>= 0``; the fused validation), or ``None`` (not checked).
        threads : int, optional
            Threads over blocks (1..MAX_THREADS; default :func:`default_threads`).

        Returns
        -------
        out : ndarray of uint8, shape (N,)
            ``"stable"``: 1 stable, 0 not stable, 2 slow path; ``"count"``: the count, 255 where the
            eigenvalues decide (a first-column entry zero or not certain to its sign).
        flagged : int
            Number of 2s (255s).

        Raises
        ------
        OutOfDomain
            A checked parameter breaks its domain (the first such point, in C order of the grid walked).
        """
        threads = check_threads(threads)
        code = {"stable": 0, "count": 1}[mode]
        shape = tuple(shape)
        size = int(np.prod(shape, dtype=np.int64))
        P, Kv = self.n_inputs, self.n_values
        dom = np.zeros(max(P, 1), dtype=np.int64)
        if domains is not None:
            dom[:P] = [DOMAIN_CODES.get(d, 1) for d in domains]
        out = np.empty(size, dtype=np.uint8)
        if size == 0:
            return out, 0
        pre = np.zeros(max(Kv, 1), dtype=np.int64)
        if size <= SMALL:                      # small: flat columns of their own size, one call, this thread
            buf = np.empty((max(P, 1), size))
            for j, v in enumerate(values):
                np.copyto(buf[j].reshape(shape), v)
            C = P + Kv
            addresses = buf.ctypes.data + 8 * size * np.minimum(np.arange(C, dtype=np.int64), max(P - 1, 0))
            layout = (np.array([size], dtype=np.int64), addresses, np.ones((C, 1), dtype=np.int64), [buf])
            try:
                return out, int(self._call(code, layout, pre, dom, out, None, size, 1))
            except OutOfDomain as exc:
                raise OutOfDomain(exc.index, shape) from None
        nd = len(shape)
        own = [(1,) * (nd - v.ndim) + v.shape for v in values]
        groups = {}
        for k in range(Kv):
            used = [own[j] for j in range(P) if self.deps[k, j]]
            sub = np.broadcast_shapes(*used) if used else ()
            sub = (1,) * (nd - len(sub)) + tuple(sub)
            if np.prod(sub, dtype=np.int64) <= PLAN_SHARE * size:
                groups.setdefault(sub, []).append(k)
        planned = [k for ks in groups.values() for k in ks]
        # worth it only if the operations saved per point exceed what is lost: the values computed one by
        # one instead of in the fused loop (its shared sub-expressions), and a gather per planned value
        saved = sum(int(self.ops[k]) for k in planned)
        lost = max(0, sum(int(self.ops[k]) for k in range(Kv) if k not in planned) - (int(self.ops[Kv]) - saved))
        if saved <= lost + 2 * len(planned):
            groups = {}
        sources = [v.reshape(o) for v, o in zip(values, own)]
        extra = [None] * Kv
        for sub, ks in groups.items():        # mode 2: the values of one own shape, on that grid
            n_sub = int(np.prod(sub, dtype=np.int64))
            arrays = [np.empty(n_sub) if k in ks else None for k in range(Kv)]
            want = np.zeros(max(Kv, 1), dtype=np.int64)
            want[ks] = 1
            layout = _layout([np.broadcast_to(x, sub) if all(a in (1, b) for a, b in zip(x.shape, sub))
                              else x.reshape(-1)[:1].reshape((1,) * nd) for x in sources], sub)
            try:
                self._call(2, layout, want, dom, None, [a if a is not None else arrays[ks[0]] for a in arrays],
                           n_sub, threads)
            except OutOfDomain as exc:
                raise OutOfDomain(exc.index, sub) from None
            for k in ks:
                extra[k] = arrays[k].reshape(sub)
            pre[ks] = 1
        walked = [x if x is not None else sources[0].reshape(-1)[:1] for x in extra] if groups else []
        walked = sources + walked                # (a placeholder is never read: its value is not planned)
        # a short last axis makes short runs (the (draws, 1) x (1, speeds) grid of a Monte Carlo): the walk
        # then goes along the longest axis instead, and the one-byte answer is transposed back
        order = None
        if nd >= 2 and shape[-1] < RUN_MIN:
            longest = int(np.argmax(shape))
            if shape[longest] >= 4 * shape[-1]:
                order = [d for d in range(nd) if d != longest] + [longest]
        if order is not None:
            walk_shape = tuple(shape[d] for d in order)
            walked = [x if x.size == 1 else x.transpose(order) for x in walked]
            target = np.empty(size, dtype=np.uint8)
        else:
            walk_shape, target = shape, out
        layout = _layout(walked, walk_shape)
        try:
            flagged = self._call(code, layout, pre, dom, target, None, size, threads)
        except OutOfDomain as exc:
            index = exc.index
            if order is not None:
                at = np.unravel_index(index, walk_shape)
                index = int(np.ravel_multi_index(tuple(at[order.index(d)] for d in range(nd)), shape))
            raise OutOfDomain(index, shape) from None
        if order is not None:
            np.copyto(out.reshape(shape), target.reshape(walk_shape).transpose(np.argsort(order)))
        return out, int(flagged)


_CACHE: dict = {}


def kernel_for(key: str) -> Kernel | None:
    """The :class:`Kernel` of a model variant, or ``None`` (no kernel, no compiler, ``SHIMMY_SYM_NO_KERNEL=1``).

    Parameters
    ----------
    key : str
        Model variant key.
    """
    if not kernel_enabled():
        return None
    # the fixed cost of a small call: what decides the library (kernel_library's token) read from the
    # environment only, the compiler lookup on PATH skipped when nothing changed
    env = os.environ
    token = ("fast", key, env.get("SHIMMY_SYM_NO_COMPILE", ""), env.get("CC", ""), env.get("PATH", ""),
             env.get("SHIMMY_SYM_CACHE", ""), env.get("XDG_CACHE_HOME", ""), env.get("HOME", ""))
    if token in _CACHE:
        return _CACHE[token]
    kern = _kernel_for(key)
    if kern is not None:
        _CACHE[token] = kern
    return kern


def _kernel_for(key: str) -> Kernel | None:
    loaded = kernel_library(key)
    if loaded is None:
        return None
    kern = _CACHE.get(loaded[0]._name)
    if kern is None:
        try:
            kern = _CACHE.setdefault(loaded[0]._name, Kernel(key))
        except AttributeError as exc:       # a library an older generator wrote (an entry point missing)
            warnings.warn(f"shimmy_sym: the SIMD kernel of {key!r} lacks an entry point ({exc}); the casadi "
                          "evaluators are used instead (regenerate the model's files)", RuntimeWarning,
                          stacklevel=2)
            return None
    return kern


# casadi operation -> numpy, as the casadi VM evaluates it (casadi_math.hpp); (ufunc, arity, first operand twice)
_NUMPY_OPS = {
    ca.OP_ASSIGN: (np.copyto, 1, False), ca.OP_ADD: (np.add, 2, False), ca.OP_SUB: (np.subtract, 2, False),
    ca.OP_MUL: (np.multiply, 2, False), ca.OP_DIV: (np.divide, 2, False), ca.OP_NEG: (np.negative, 1, False),
    ca.OP_SQ: (np.multiply, 1, True), ca.OP_TWICE: (np.add, 1, True), ca.OP_INV: (np.reciprocal, 1, False),
    ca.OP_SQRT: (np.sqrt, 1, False), ca.OP_FABS: (np.fabs, 1, False), ca.OP_POW: (np.power, 2, False),
    ca.OP_CONSTPOW: (np.power, 2, False), ca.OP_FMAX: (np.fmax, 2, False), ca.OP_FMIN: (np.fmin, 2, False),
}


class NumpyKernel:
    """The evaluator's casadi instruction list replayed in numpy: the fallback of :class:`Kernel` without a compiler.

    The coefficients first, then the minors in the ``a_i`` (the nested graph of the generated evaluator), one
    numpy ufunc per operation on blocks of :attr:`block` points, in casadi's work registers: the same
    operations in the same order as the casadi VM, hence the same bits.

    Parameters
    ----------
    key : str
        Model variant key.
    block : int
        Points per block (the work arrays, ``sz_w x block`` doubles, stay in the cache).
    """

    def __init__(self, key: str, block: int = 8192):
        fn = load_function(key, "evaluator")          # the serialised Function (what the VM runs)
        self.key = key
        self.block = int(block)
        self.n_inputs = fn.n_in()
        self.sizes = [fn.nnz_out(0), fn.nnz_out(1)]
        self.registers = fn.sz_w()
        program = []
        for k in range(fn.n_instructions()):
            op, args, res = fn.instruction_id(k), fn.instruction_input(k), fn.instruction_output(k)
            if op == ca.OP_INPUT:
                program.append(("input", args[0], res[0]))
            elif op == ca.OP_OUTPUT:
                program.append(("output", args[0], tuple(res)))
            elif op == ca.OP_CONST:
                program.append(("const", float(fn.instruction_constant(k)), res[0]))
            elif op in _NUMPY_OPS:
                ufunc, arity, twice = _NUMPY_OPS[op]
                operands = (args[0], args[0]) if twice else tuple(args[:arity])
                program.append((ufunc, operands, res[0]))
            else:
                raise ValueError(f"the evaluator of {key!r} uses casadi operation {op}, which has no numpy form")
        self.program = program

    def hurwitz(self, columns):
        """Coefficients (N, n+1) and Hurwitz minors (N, n) of ``N`` points (as :meth:`Kernel.hurwitz`).

        Parameters
        ----------
        columns : list of ndarray
            One float64 array of length ``N`` per parameter.
        """
        cols = _check_columns(columns, self.n_inputs, self.key)
        N = cols[0].size if cols else 0
        outs = [np.empty((k, N)) for k in self.sizes]
        work = np.empty((self.registers, min(self.block, max(N, 1))))
        # IEEE results as the VM's (inf, nan) without numpy's warnings: the model refuses non-finite
        # coefficients with a clear error
        with np.errstate(over="ignore", invalid="ignore", divide="ignore", under="ignore"):
            for s in range(0, N, self.block):
                e = min(s + self.block, N)
                w = work[:, :e - s]
                for op, args, res in self.program:
                    if op == "input":
                        w[res] = cols[args][s:e]
                    elif op == "output":
                        outs[res[0]][res[1], s:e] = w[args]
                    elif op == "const":
                        w[res] = args
                    elif op is np.copyto:
                        np.copyto(w[res], w[args[0]])
                    else:
                        op(*[w[a] for a in args], out=w[res])
        return outs[0].T, outs[1].T


@functools.lru_cache(maxsize=None)
def numpy_kernel(key: str) -> NumpyKernel:
    """The cached :class:`NumpyKernel` of a model variant (stateless between calls: thread safe).

    Parameters
    ----------
    key : str
        Model variant key.
    """
    return NumpyKernel(key)
