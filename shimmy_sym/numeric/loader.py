"""Loading and calling the generated evaluators (no sympy here).

``make derive`` writes, per model variant, a serialised casadi Function
(``generated/<key>.casadi``), the C source of its vectorised map
(``generated/c/<key>.c``) and metadata (``generated/<key>.json``).

At first use the C source is compiled once into a cache outside the
repository (``$SHIMMY_SYM_CACHE``, else ``$XDG_CACHE_HOME/shimmy_sym``, else
``~/.cache/shimmy_sym``), keyed by the hash of the source, and called
zero-copy through ``casadi.Function.buffer()``.  Without a C compiler (or
with ``SHIMMY_SYM_NO_COMPILE=1``) the casadi virtual machine evaluates the
same Function.
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca
import numpy as np

from shimmy_sym.numeric.paths import cache_dir, read_generated_text
from shimmy_sym.numeric.registry import load_metadata, model_dir

__all__ = ["Evaluator", "evaluator",
           "BoundaryEvaluator", "boundary_evaluator"]


#: compiler flags of the cached libraries (no -ffast-math: results must equal the VM's)
CFLAGS = ("-O3", "-shared", "-fPIC")


def _compiler() -> str | None:
    if os.environ.get("SHIMMY_SYM_NO_COMPILE", "") not in ("", "0"):
        return None
    return shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc")


def _compile(source_path: Path, fname: str) -> ca.Function | None:
    cc = _compiler()
    if cc is None:
        return None
    source = source_path.read_bytes()
    digest = hashlib.sha256(source + cc.encode() + " ".join(CFLAGS).encode()).hexdigest()[:16]
    target = cache_dir() / f"{source_path.stem}-{digest}.so"  # one library per source, any of its functions
    if not target.is_file():
        target.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=target.parent) as tmp:
            tmp_so = Path(tmp) / target.name
            try:
                subprocess.run([cc, *CFLAGS, "-o", str(tmp_so), str(source_path), "-lm"],
                               check=True, capture_output=True)
            except (subprocess.CalledProcessError, OSError):
                return None
            os.replace(tmp_so, target)  # atomic: parallel first uses do not see half-written files
    return ca.external(fname, str(target))


class Evaluator:
    """Vectorised evaluation of one generated casadi Function.

    Parameters
    ----------
    key : str
        Model variant key, e.g. ``"yaw_lateral"``.
    compiled : bool or None
        ``None`` (default): compiled if a C compiler is available, else the
        casadi VM.  ``False`` forces the VM.  ``True`` requires compilation.
    """

    def __init__(self, key: str, compiled: bool | None = None):
        meta = load_metadata(key)
        gdir = model_dir(key)
        self.key = key
        self.block = int(meta["block"])
        self.n_inputs = len(meta["parameters"])
        self.out_sizes = [int(meta["order"]) + 1, int(meta["order"])]
        scalar = ca.Function.deserialize(read_generated_text(gdir / meta["function"]))
        fn = None
        if compiled is not False:
            fn = _compile(gdir / meta["c_source"], meta["mapped_name"])
            if fn is None and compiled:
                raise RuntimeError("no working C compiler found for the compiled evaluator")
        self.compiled = fn is not None
        self.function = fn if fn is not None else scalar.map(meta["mapped_name"], "serial", self.block, [], [])
        self.small_block = int(meta["small_block"])
        small = None
        if self.compiled:
            small = _compile(gdir / meta["c_source"], meta["small_mapped_name"])  # same cached library
        self.small_function = small if small is not None else \
            scalar.map(meta["small_mapped_name"], "serial", self.small_block, [], [])
        self._big = self.function.buffer()
        # the small map's buffer is bound once to persistent scratch arrays: short calls (tracer
        # seeds, Newton batches) copy in and out instead of re-binding every argument
        SB = self.small_block
        self._small_in = [np.zeros(SB) for _ in range(self.n_inputs)]
        self._small_out = [np.zeros((SB, k)) for k in self.out_sizes]
        self._small, self._small_trigger = self.small_function.buffer()
        for i, arr in enumerate(self._small_in):
            self._small.set_arg(i, memoryview(arr))
        for j, arr in enumerate(self._small_out):
            self._small.set_res(j, memoryview(arr))

    def __call__(self, columns: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        """Evaluate at ``N`` points.

        Full blocks of :attr:`block` points go through the large map, bound
        zero-copy to the caller's arrays; the remainder goes through the small
        map in blocks of :attr:`small_block` (the last one padded).

        Parameters
        ----------
        columns : list of ndarray or float
            One contiguous float64 array of length ``N`` per input, in input order; a float stands
            for a constant column.

        Returns
        -------
        coefficients : ndarray, shape (N, n+1)
        hurwitz : ndarray, shape (N, n)
        """
        # a column may be a Python float: a constant, written once per call instead of once per block
        const = [not isinstance(col, np.ndarray) for col in columns]
        N = next((col.size for col, c in zip(columns, const) if not c), 1)
        outs = [np.empty((N, k)) for k in self.out_sizes]
        B = self.block
        full = N // B * B
        buf, trig = self._big
        if full:
            fixed = {i: np.full(B, float(col)) for i, col in enumerate(columns) if const[i]}
            for i, arr in fixed.items():
                buf.set_arg(i, memoryview(arr))
        for s in range(0, full, B):
            for i, col in enumerate(columns):
                if not const[i]:
                    buf.set_arg(i, memoryview(col[s:s + B]))
            for j, out in enumerate(outs):
                buf.set_res(j, memoryview(out[s:s + B]))
            trig()
        SB = self.small_block
        if full < N:
            for scratch, col, c in zip(self._small_in, columns, const):
                if c:
                    scratch[:] = float(col)
        varying = [(scratch, col) for scratch, col, c in zip(self._small_in, columns, const) if not c]
        for s in range(full, N, SB):
            e = min(s + SB, N)
            for scratch, col in varying:
                scratch[:e - s] = col[s:e]
                scratch[e - s:] = col[e - 1]  # padding: a valid point
            self._small_trigger()
            for out, scratch in zip(outs, self._small_out):
                out[s:e] = scratch[:e - s]
        return outs[0], outs[1]


@functools.lru_cache(maxsize=None)
def evaluator(key: str, compiled: bool | None = None) -> Evaluator:
    """Cached :class:`Evaluator` for a model variant.

    Parameters
    ----------
    key : str
        Model variant key.
    compiled : bool or None
        As for :class:`Evaluator`.
    """
    return Evaluator(key, compiled)


class BoundaryEvaluator:
    """Single-point evaluation of the boundary functions and their gradients, for Newton steps.

    Calls the generated ``<key>.boundary`` Function (compiled when possible)
    through ``casadi.Function.buffer()``: the parameter vector :attr:`point`
    and the outputs are numpy arrays bound once to the buffer, so a call is
    ``point[:] = ...; evaluator()`` with no allocation or conversion.


    Parameters
    ----------
    key : str
        Model variant key.
    compiled : bool or None
        ``None``: compiled if possible; ``False``: casadi VM; ``True``: require compilation.

    Attributes
    ----------
    point : ndarray, shape (P,)
        Parameter values in input order; write into it, then call.
    coefficients : ndarray, shape (n+1,)
    g : ndarray, shape (2,)
        ``[a_n, H_{n-1}]``.
    dg : ndarray, shape (2, P)
        Gradients of ``g``.
    scale : ndarray, shape (2,)
        Residual scales of ``g`` from the root scale (see ``codegen.boundary_function``).
    """

    def __init__(self, key: str, compiled: bool | None = None):
        meta = load_metadata(key)
        gdir = model_dir(key)
        self.key = key
        n = int(meta["order"])
        P = len(meta["parameters"])
        fn = None
        if compiled is not False:
            fn = _compile(gdir / meta["boundary_c_source"], meta["boundary_name"])
            if fn is None and compiled:
                raise RuntimeError("no working C compiler found for the compiled evaluator")
        if fn is None:
            fn = ca.Function.deserialize(read_generated_text(gdir / meta["boundary_function"]))
        self.compiled = fn.class_name() == "External"
        self.function = fn
        self.point = np.zeros(P)
        self.coefficients = np.zeros(n + 1)
        self.g = np.zeros(2)
        self._dg = np.zeros(2 * P)  # casadi writes column-major
        self.dg = self._dg.reshape(P, 2).T
        self.scale = np.zeros(2)
        self._buffer, self._trigger = fn.buffer()
        self._buffer.set_arg(0, memoryview(self.point))
        for j, out in enumerate((self.coefficients, self.g, self._dg, self.scale)):
            self._buffer.set_res(j, memoryview(out))

    def __call__(self):
        self._trigger()


@functools.lru_cache(maxsize=None)
def boundary_evaluator(key: str, compiled: bool | None = None) -> BoundaryEvaluator:
    """Cached :class:`BoundaryEvaluator` for a model variant (not thread safe: one shared buffer).

    Parameters
    ----------
    key : str
        Model variant key.
    compiled : bool or None
        As for :class:`BoundaryEvaluator`.
    """
    return BoundaryEvaluator(key, compiled)
