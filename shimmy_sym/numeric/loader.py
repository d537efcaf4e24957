"""The one loader of generated casadi Functions: compile-or-VM, the compilation cache, thread safety.

``make derive`` writes, per model variant, serialised casadi Functions (``generated/<key>.casadi``,
``<key>.boundary.casadi``, ``<key>.laplace.casadi``, ``<key>.quasi.casadi``, ``yaw_lateral.mechanism.casadi``),
the C sources of the ones worth compiling (``generated/c/*.c``) and metadata (``generated/<key>.json``).
:func:`load_function` is the only place that decides how a Function runs:

* compiled: at first use the C source is compiled once into the cache (:func:`~shimmy_sym.numeric.paths.cache_dir`),
  one shared library per source, named by the hash of source, compiler and flags;
* otherwise (no compiler, ``SHIMMY_SYM_NO_COMPILE=1``, an unusable cache, a failed compilation) the casadi
  virtual machine evaluates the same Function, with one warning naming the reason.  Both give the same
  numbers (``-O3`` without fast-math; a test compares them).

The cache cannot be planted and heals itself: the folder is created with mode 0700 and refused when it is
owned by another user or writable by others; every library is test-loaded in a child process after
compilation (a broken library crashes the child, never the caller), and its SHA-256 digest is recorded
beside it; a library is loaded only when its recorded digest matches, else it is removed and compiled
again once.  Any OS error on the cache path means "virtual machine and one warning", never a traceback.
Files are written under a temporary name and replaced by an atomic rename only (never written into a file
that may be mapped), and a process runs an unlinked private copy of the bytes it checked
(:func:`_load_private`): a library overwritten in place while loaded cannot crash the process.  Threat
model: the digest detects damage, not an attacker - whoever can write the owner-only folder can write a
matching digest next to a planted library, which is then loaded; the folder's ownership and mode are the
protection against other users.

The SIMD kernels (``generated/c/<key>.kernel.c``, :mod:`shimmy_sym.symbolic.kernel`) are a further role of
the same cache (:func:`kernel_library`): compiled with :data:`KERNEL_CFLAGS` (the widest instruction set of
this machine, ``-march=native``; a portable ``-O2`` build if that fails), never with fast-math, loaded with
ctypes; their child test-load runs the kernel's self-test, so a library built for another CPU crashes the
child only (and the native key includes this CPU's feature flags).

Thread safety: casadi's ``Function.buffer()`` work memory is not shareable, so every buffer here is
per thread (:class:`threading.local`); evaluators may be called from many threads at once.
"""
from __future__ import annotations

import ctypes
import functools
import hashlib
import os
import platform
import shutil
import stat
import subprocess
import sys
import tempfile
import threading
import warnings
from pathlib import Path

import casadi as ca
import numpy as np

from shimmy_sym.numeric.paths import cache_dir, read_generated_text
from shimmy_sym.numeric.registry import load_metadata, model_dir

__all__ = ["ROLES", "CFLAGS", "KERNEL_CFLAGS", "kernel_library", "load_function", "load_generated_function", "Evaluator", "evaluator",
           "BoundaryEvaluator", "boundary_evaluator", "compiler"]

#: compiler flags of the cached libraries (no -ffast-math: results must equal the VM's)
CFLAGS = ("-O3", "-shared", "-fPIC")

#: compiler flags of the SIMD kernels, tried in order: this machine's widest instruction set, then a portable
#: build; exact IEEE arithmetic in both (no fast-math, no contraction of a*b+c into an FMA)
KERNEL_CFLAGS = (("-O3", "-march=native", "-ffp-contract=off", "-fno-fast-math", "-shared", "-fPIC"),
                 ("-O2", "-ffp-contract=off", "-fno-fast-math", "-shared", "-fPIC"))

#: generated function roles -> metadata keys of (serialised Function, C source); the quasi-polynomial
#: coefficients of the delay models use the same keys as the evaluator
ROLES = {
    "evaluator": ("function", "c_source"),
    "boundary": ("boundary_function", "boundary_c_source"),
    "quasi": ("function", "c_source"),
    "laplace": (("laplace", "function"), None),
    "kernel": (None, "kernel_c_source"),        # ctypes library, see kernel_library
}

_WARNED: set = set()
_LOCK = threading.Lock()


def _warn_once(reason: str) -> None:
    with _LOCK:
        if reason in _WARNED:
            return
        _WARNED.add(reason)
    warnings.warn(f"shimmy_sym: {reason}; the casadi virtual machine evaluates the generated functions "
                  "instead (same results, slower)", RuntimeWarning, stacklevel=3)


def compiler() -> str | None:
    """The C compiler used for the cache (``$CC``, else ``cc``/``gcc``), ``None`` if none or disabled.

    ``SHIMMY_SYM_NO_COMPILE=1`` disables compilation.
    """
    if os.environ.get("SHIMMY_SYM_NO_COMPILE", "") not in ("", "0"):
        return None
    return shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc")


_compiler = compiler   # the name the tests and benchmarks used before


def _usable_cache() -> Path | None:
    """The cache folder, created 0700; ``None`` (with one warning) if it cannot be trusted or used."""
    folder = cache_dir()
    try:
        if not folder.exists():
            folder.mkdir(mode=0o700, parents=True)
        info = folder.stat()
        if not stat.S_ISDIR(info.st_mode):
            _warn_once(f"the compilation cache {folder} is not a directory")
            return None
        if hasattr(os, "getuid") and info.st_uid != os.getuid():
            _warn_once(f"the compilation cache {folder} is owned by another user (refused)")
            return None
        if info.st_mode & stat.S_IWOTH:
            _warn_once(f"the compilation cache {folder} is writable by others (refused)")
            return None
        if not os.access(folder, os.W_OK | os.X_OK):
            _warn_once(f"the compilation cache {folder} is not writable")
            return None
    except OSError as exc:
        _warn_once(f"the compilation cache {folder} cannot be used ({exc.strerror or exc})")
        return None
    return folder


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


_CASADI_CHILD = "import sys, casadi; casadi.external(sys.argv[1], sys.argv[2])"
# a kernel library: load it and run its self-test (executes the instructions it was compiled for)
_KERNEL_CHILD = "import sys, ctypes; sys.exit(getattr(ctypes.CDLL(sys.argv[2]), sys.argv[1] + '_selftest')())"


def _loads_in_child(library: Path, fname: str, code: str = _CASADI_CHILD) -> bool:
    """Load the library in a child process first: a damaged one crashes the child, not the caller."""
    try:
        done = subprocess.run([sys.executable, "-c", code, fname, str(library)], capture_output=True, timeout=120)
    except (OSError, subprocess.SubprocessError):
        return False
    return done.returncode == 0


def _trusted(library: Path) -> bool:
    record = library.with_name(library.name + ".sha256")
    try:
        return record.read_text().strip() == _sha256(library)
    except OSError:
        return False


#: library path -> what its private copy loaded into (a ctypes.CDLL or a casadi.Importer), per process
_LOADED: dict = {}


def _load_private(library: Path, load):
    """``load(copy)`` of a private, unlinked copy of a cached library whose bytes match its recorded digest.

    The bytes are read once, checked against the digest and written to a new file in the (0700) cache folder
    that is loaded and unlinked at once: the mapping the process runs from is a file nobody can open by name,
    so a writer into the cache file (``cp`` over it, a truncation) cannot change code that is running (an
    in-place overwrite of a mapped library is a SIGBUS or garbage), and what is checked is what is loaded.
    One copy per library and process (cached).

    Raises
    ------
    OSError
        The library or its record cannot be read, or the digest does not match (the caller heals).
    """
    with _LOCK:
        if library in _LOADED:
            return _LOADED[library]
    record = library.with_name(library.name + ".sha256")
    data = library.read_bytes()
    if record.read_text().strip() != hashlib.sha256(data).hexdigest():
        raise OSError(f"{library.name} does not match its recorded digest")
    fd, name = tempfile.mkstemp(prefix=".loaded-", suffix=".so", dir=library.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        loaded = load(Path(name))
    finally:
        _remove(Path(name))
    with _LOCK:
        return _LOADED.setdefault(library, loaded)


def _remove(*paths: Path) -> None:
    for p in paths:
        try:
            p.unlink()
        except OSError:
            pass


class _CacheUnusable(Exception):
    """Why a library cannot be compiled or loaded (the caller warns once and falls back)."""


def _machine_tag(flags) -> str:
    """What a ``-march=native`` build depends on: the CPU's feature flags (empty for portable flags)."""
    if "-march=native" not in flags:
        return ""
    try:
        with open("/proc/cpuinfo") as f:
            features = next((line for line in f if line.startswith(("flags", "Features"))), "")
    except OSError:
        features = ""
    return platform.machine() + (features or platform.processor())


_NO_CACHE = "no usable compilation cache"      # _usable_cache has warned already


def _cached_library(source_path: Path, fname: str, flags, child: str, load):
    """``load(path)`` of the trusted cached library of a generated C source, compiled (and healed) if needed.

    Raises ``_CacheUnusable`` (with the reason) when there is no compiler, no usable cache, or the source does
    not compile into a library that loads.
    """
    cc = compiler()
    if cc is None:
        raise _CacheUnusable("no C compiler")
    folder = _usable_cache()
    if folder is None:
        raise _CacheUnusable(_NO_CACHE)
    try:
        source = source_path.read_bytes()
    except OSError as exc:
        raise _CacheUnusable(f"the generated C source {source_path} cannot be read ({exc.strerror or exc})")
    key = hashlib.sha256(source + cc.encode() + " ".join(flags).encode() + _machine_tag(flags).encode()
                         ).hexdigest()[:16]
    library = folder / f"{source_path.stem}-{key}.so"   # one library per source, any of its functions
    record = library.with_name(library.name + ".sha256")
    for attempt in range(2):
        if library.is_file():
            try:
                return _load_private(library, load)
            except (RuntimeError, OSError):
                pass                                   # damaged, planted or loads no more: heal below, once
        try:
            _build(cc, source_path, library, record, fname, heal=attempt == 0, flags=flags, child=child)
        except OSError as exc:
            raise _CacheUnusable(f"compiling {source_path.name} into {folder} failed ({exc.strerror or exc})")
    raise _CacheUnusable(f"the compiled library {library} could not be loaded")


def _compiled(source_path: Path, fname: str) -> ca.Function | None:
    """The compiled Function ``fname`` of a generated C source, or ``None`` (then the caller uses the VM)."""
    if compiler() is None:
        return None
    try:
        importer = _cached_library(source_path, fname, CFLAGS, _CASADI_CHILD, lambda lib: ca.Importer(str(lib), "dll"))
        return ca.external(fname, importer)
    except _CacheUnusable as exc:
        if str(exc) != _NO_CACHE:
            _warn_once(str(exc))
        return None
    except RuntimeError as exc:                        # the library lacks the function
        _warn_once(f"the compiled library of {source_path.name} has no function {fname} ({exc})")
        return None


def _build(cc: str, source_path: Path, library: Path, record: Path, fname: str, heal: bool, flags=CFLAGS,
           child: str = _CASADI_CHILD) -> None:
    """Compile into a temporary file, test-load it in a child, record its digest, move it in place."""
    import fcntl
    with open(library.with_name(library.name + ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)             # parallel first uses: one compiles, the others wait
        if library.is_file() and _trusted(library) and heal:
            return                                      # another process finished it meanwhile
        _remove(library, record)                        # not ours, damaged, or failed to load
        with tempfile.TemporaryDirectory(dir=library.parent) as tmp:
            tmp_so = Path(tmp) / library.name
            try:
                subprocess.run([cc, *flags, "-o", str(tmp_so), str(source_path), "-lm"],
                               check=True, capture_output=True, timeout=600)
            except (subprocess.CalledProcessError, subprocess.TimeoutExpired) as exc:
                raise OSError(f"{cc} failed") from exc
            if not tmp_so.is_file() or not _loads_in_child(tmp_so, fname, child):
                raise OSError(f"{cc} wrote no loadable library")
            tmp_record = Path(tmp) / record.name
            tmp_record.write_text(_sha256(tmp_so) + "\n")
            os.replace(tmp_record, record)
            os.replace(tmp_so, library)                 # atomic: no process sees half a file


_KERNELS: dict = {}


def kernel_library(key: str):
    """The compiled SIMD kernel library of a polynomial model variant (ctypes), or ``None``.

    ``None`` when the variant ships no kernel, when compilation is disabled or impossible
    (``SHIMMY_SYM_NO_COMPILE=1``, no compiler, an unusable cache) or when neither the native nor the
    portable build of :data:`KERNEL_CFLAGS` compiles and passes its self-test (one warning).  The result is
    cached per process and cache folder (thread safe).

    Parameters
    ----------
    key : str
        Model variant key.

    Returns
    -------
    (ctypes.CDLL, tuple) or None
        The library and the compiler flags it was built with.
    """
    token = (key, str(cache_dir()), compiler())
    with _LOCK:
        if token in _KERNELS:
            return _KERNELS[token]
    meta = load_metadata(key)
    result = None
    source, name = meta.get("kernel_c_source"), meta.get("kernel_name")
    if source and name and compiler() is not None:
        reason = None
        for flags in KERNEL_CFLAGS:
            try:
                lib = _cached_library(model_dir(key) / source, name, flags, _KERNEL_CHILD, ctypes.CDLL)
            except _CacheUnusable as exc:
                reason = str(exc)
                if reason in ("no C compiler", _NO_CACHE):
                    break
                continue
            result = (lib, tuple(flags))
            break
        if result is None and reason not in (None, _NO_CACHE):
            _warn_kernel(key, reason)
    with _LOCK:
        return _KERNELS.setdefault(token, result)


def _warn_kernel(key: str, reason: str) -> None:
    with _LOCK:
        if ("kernel", key, reason) in _WARNED:
            return
        _WARNED.add(("kernel", key, reason))
    warnings.warn(f"shimmy_sym: the SIMD kernel of {key!r} is not available ({reason}); the casadi evaluators "
                  "are used instead (same results, slower)", RuntimeWarning, stacklevel=3)


def load_function(key: str, role: str, name: str | None = None, compiled: bool | None = None) -> ca.Function:
    """A generated casadi Function of a model variant: compiled if possible, else the serialised one (VM).

    Parameters
    ----------
    key : str
        Model variant key.
    role : {"evaluator", "boundary", "quasi", "laplace"}
        Which generated function (see :data:`ROLES`; the ``"kernel"`` role is loaded by :func:`kernel_library`).
    name : str, optional
        Name of the compiled function in the C source (e.g. the mapped evaluator ``<key>_map``); ``None``
        gives the serialised scalar Function (always the VM).
    compiled : bool or None
        ``None`` (default): compiled if possible; ``False``: the VM; ``True``: compilation required
        (``RuntimeError`` if impossible).

    Returns
    -------
    casadi.Function
        ``class_name() == "External"`` when compiled.
    """
    if role == "kernel":
        raise ValueError("the kernel role is a ctypes library: use kernel_library(key)")
    if role not in ROLES:
        raise ValueError(f"role must be one of {sorted(ROLES)}, got {role!r}")
    meta = load_metadata(key)
    folder = model_dir(key)
    fn_key, c_key = ROLES[role]
    if name is not None and compiled is not False and c_key and c_key in meta:
        fn = _compiled(folder / meta[c_key], name)
        if fn is not None:
            return fn
        if compiled:
            raise RuntimeError(f"no working C compiler or cache for the compiled {role} of {key!r}")
    elif compiled:
        raise RuntimeError(f"the {role} of {key!r} has no compiled form")
    entry = meta[fn_key[0]][fn_key[1]] if isinstance(fn_key, tuple) else meta[fn_key]
    return load_generated_function(folder / entry)


@functools.lru_cache(maxsize=None)
def load_generated_function(path: Path) -> ca.Function:
    """A serialised casadi Function from a generated file (its ``#`` header stripped), loaded once.

    Parameters
    ----------
    path : Path
        The ``.casadi`` file.
    """
    return ca.Function.deserialize(read_generated_text(Path(path)))


class Evaluator:
    """Vectorised evaluation of one generated casadi Function (coefficients and Hurwitz minors).

    Safe to call from many threads at once: each thread binds its own casadi buffers.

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
        self.key = key
        self.block = int(meta["block"])
        self.small_block = int(meta["small_block"])
        self.n_inputs = len(meta["parameters"])
        self.out_sizes = [int(meta["order"]) + 1, int(meta["order"])]
        fn = load_function(key, "evaluator", meta["mapped_name"], compiled)
        self.compiled = fn.class_name() == "External"
        if self.compiled:
            small = load_function(key, "evaluator", meta["small_mapped_name"], True)   # same cached library
        else:
            scalar = load_function(key, "evaluator", compiled=False)
            fn = scalar.map(meta["mapped_name"], "serial", self.block, [], [])
            small = scalar.map(meta["small_mapped_name"], "serial", self.small_block, [], [])
        self.function, self.small_function = fn, small
        self._local = threading.local()

    def _buffers(self):
        """This thread's buffers: the large map's, and the small map's bound once to scratch arrays."""
        state = getattr(self._local, "state", None)
        if state is None:
            SB = self.small_block
            small_in = [np.zeros(SB) for _ in range(self.n_inputs)]
            small_out = [np.zeros((SB, k)) for k in self.out_sizes]
            small, small_trigger = self.small_function.buffer()
            # short calls (tracer seeds, Newton batches) copy in and out instead of re-binding every argument
            for i, arr in enumerate(small_in):
                small.set_arg(i, memoryview(arr))
            for j, arr in enumerate(small_out):
                small.set_res(j, memoryview(arr))
            state = (self.function.buffer(), small_in, small_out, (small, small_trigger))
            self._local.state = state
        return state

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
        (buf, trig), small_in, small_out, (_, small_trigger) = self._buffers()
        # a column may be a Python float: a constant, written once per call instead of once per block
        const = [not isinstance(col, np.ndarray) for col in columns]
        N = next((col.size for col, c in zip(columns, const) if not c), 1)
        outs = [np.empty((N, k)) for k in self.out_sizes]
        B = self.block
        full = N // B * B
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
            for scratch, col, c in zip(small_in, columns, const):
                if c:
                    scratch[:] = float(col)
        varying = [(scratch, col) for scratch, col, c in zip(small_in, columns, const) if not c]
        for s in range(full, N, SB):
            e = min(s + SB, N)
            for scratch, col in varying:
                scratch[:e - s] = col[s:e]
                scratch[e - s:] = col[e - 1]  # padding: a valid point
            small_trigger()
            for out, scratch in zip(outs, small_out):
                out[s:e] = scratch[:e - s]
        return outs[0], outs[1]


@functools.lru_cache(maxsize=None)
def evaluator(key: str, compiled: bool | None = None) -> Evaluator:
    """Cached :class:`Evaluator` for a model variant (thread safe).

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
    ``point[:] = ...; evaluator()`` with no allocation or conversion.  An
    instance holds state (its arrays): use one per thread, as
    :func:`boundary_evaluator` does.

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
    dg_column_major : ndarray, shape (2 P,)
        The storage of :attr:`dg` as casadi writes it.
    trigger : callable
        Evaluates into the bound arrays (what ``__call__`` does, without the method call: the tracer's hot path).
    """

    def __init__(self, key: str, compiled: bool | None = None):
        meta = load_metadata(key)
        self.key = key
        n = int(meta["order"])
        P = len(meta["parameters"])
        fn = load_function(key, "boundary", meta["boundary_name"], compiled)
        self.compiled = fn.class_name() == "External"
        self.function = fn
        self.point = np.zeros(P)
        self.coefficients = np.zeros(n + 1)
        self.g = np.zeros(2)
        self.dg_column_major = np.zeros(2 * P)  # casadi writes column-major
        self.dg = self.dg_column_major.reshape(P, 2).T
        self.scale = np.zeros(2)
        self._buffer, self.trigger = fn.buffer()
        self._buffer.set_arg(0, memoryview(self.point))
        for j, out in enumerate((self.coefficients, self.g, self.dg_column_major, self.scale)):
            self._buffer.set_res(j, memoryview(out))

    def __call__(self):
        self.trigger()


_BOUNDARY = threading.local()


def boundary_evaluator(key: str, compiled: bool | None = None) -> BoundaryEvaluator:
    """This thread's cached :class:`BoundaryEvaluator` for a model variant (one per thread: it holds state).

    Parameters
    ----------
    key : str
        Model variant key.
    compiled : bool or None
        As for :class:`BoundaryEvaluator`.
    """
    cache = getattr(_BOUNDARY, "cache", None)
    if cache is None:
        cache = _BOUNDARY.cache = {}
    if (key, compiled) not in cache:
        cache[key, compiled] = BoundaryEvaluator(key, compiled)
    return cache[key, compiled]
