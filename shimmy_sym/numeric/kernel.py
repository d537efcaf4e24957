"""The compiled SIMD kernels of the polynomial models: streaming, multi-threaded, exact.

:mod:`shimmy_sym.symbolic.kernel` writes, per polynomial model variant, a plain-C structure-of-arrays kernel
(``generated/c/<key>.kernel.c``) replaying the evaluator's casadi graph; the loader compiles it at first use
(:func:`~shimmy_sym.numeric.loader.kernel_library`).  This module calls it:

* :class:`Kernel` ``.hurwitz`` gives the coefficients and Hurwitz minors ((6.13), (6.16), (6.45)), equal to
  the casadi evaluator's bit for bit;
* :class:`Kernel` ``.stable`` gives the strict Hurwitz verdict of ``Model.is_stable`` streamed over the
  points (:class:`StreamedColumns`: memory O(block), broadcast inputs are never broadcast to the full grid):
  the kernel's strided entry point reads every parameter through its own strides and gathers each block of
  256 points itself, so a whole task is one C call; the points the kernel flags (a non-finite coefficient,
  minors under/overflowing) are decided by the model's slow path.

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

__all__ = ["Kernel", "NumpyKernel", "numpy_kernel", "StreamedColumns", "kernel_for", "kernel_enabled", "check_threads", "default_threads",
           "MAX_THREADS", "CHUNK"]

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
        bases : ctypes array of void pointers, one per parameter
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
            if v.dtype != np.float64 or any(st % 8 for st in v.strides):   # e.g. a field of a record array
                v = np.ascontiguousarray(v, dtype=np.float64)               # (a copy of its own size only)
            views.append(np.broadcast_to(v, self.shape))
        axes = [d for d, length in enumerate(self.shape) if length != 1]
        shape = [self.shape[d] for d in axes]
        strides = [[view.strides[d] // 8 for d in axes] for view in views]
        k = len(shape) - 1
        while k > 0:            # merge axis k into k-1 where every parameter walks the pair as one axis
            if all(st[k - 1] == st[k] * shape[k] for st in strides):
                shape[k - 1] *= shape[k]
                del shape[k]
                for st in strides:
                    st[k - 1] = st[k]
                    del st[k]
            k -= 1
        if not shape:
            shape, strides = [1], [[0] for _ in views]
        for view, st in zip(views, strides):
            _check_reach(view, shape, st)
        bases = _pointers(views) if views else (ctypes.c_void_p * 0)()
        return (np.array(shape, dtype=np.int64), bases,
                np.array(strides, dtype=np.int64).reshape(len(views), len(shape)), views)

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
        name = meta["kernel_name"]
        self.key = key
        self.n_inputs = len(meta["parameters"])
        self.parameters = [p["name"] if isinstance(p, dict) else str(p) for p in meta["parameters"]]
        self.order = int(meta["order"])
        self._hurwitz = getattr(lib, name + "_hurwitz")
        self._hurwitz.restype = None
        self._hurwitz.argtypes = [ctypes.c_long, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
        self._strided = getattr(lib, name + "_stable_strided")
        self._strided.restype = ctypes.c_long
        self._strided.argtypes = [ctypes.c_long, ctypes.c_long, ctypes.c_long, ctypes.c_void_p, ctypes.c_void_p,
                                  ctypes.c_void_p, ctypes.c_void_p]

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

        The strided entry point walks the broadcast grid (:meth:`StreamedColumns.strided`): memory O(block)
        besides the one-byte-per-point answer, one C call per task of :func:`_tasks`.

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
        shape, bases, strides, views = source.strided()
        ndim, base = len(shape), out.ctypes.data

        def work(se):
            s, e = se
            got = self._strided(s, e - s, ndim, shape.ctypes.data, bases, strides.ctypes.data, base + s)
            if got < 0:
                raise RuntimeError(f"the strided kernel of {self.key!r} refused its arguments (ndim {ndim})")
            return got

        flagged = sum(self._run(_tasks(source.size, threads), work, threads))
        del views                      # alive until every call has returned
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
