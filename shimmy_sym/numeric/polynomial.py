"""The user-facing model object: validated, broadcasting numeric evaluators plus lazy symbolics.

Numeric methods (``coefficients``, ``hurwitz``, ``is_stable``, ``eigenvalues``)
call the generated evaluators and never import sympy.  Symbolic attributes
(``char_poly``, ``equations``, ``conditions``) import sympy on first use.
"""
from __future__ import annotations

import math
import re

import numpy as np

from shimmy_sym.numeric.base import LinearModel
from shimmy_sym.numeric.loader import evaluator
from shimmy_sym.numeric.paths import read_generated_text
from shimmy_sym.numeric.registry import load_metadata, model_dir, user_definition

__all__ = ["Model", "path_to_time", "time_to_path"]


def path_to_time(p, V):
    """Convert a root in ``p`` (per unit non-dimensional distance, (6.12)) to ``s_`` (non-dimensional time, (6.40)).

    ``exp(p s/a_o) = exp(p V t / a_o)`` gives ``s_ = V_ p`` with ``V_`` of (6.10)/(6.40),
    so a path frequency ``omega_s_`` corresponds to the time frequency ``omega_ = V_ omega_s_``.

    Parameters
    ----------
    p : array_like
        Roots or frequencies per unit non-dimensional distance.
    V : array_like
        Non-dimensional speed V_ of (6.10)/(6.40).
    """
    return np.asarray(V) * np.asarray(p)


def time_to_path(s, V):
    """Inverse of :func:`path_to_time`: ``p = s_ / V_``.

    Parameters
    ----------
    s : array_like
        Roots or frequencies in non-dimensional time (6.40).
    V : array_like
        Non-dimensional speed V_.
    """
    return np.asarray(s) / np.asarray(V)


def _at(mats, x):
    """The matrix polynomial sum_k M_k x^k at one point."""
    return sum(M * x ** k for k, M in enumerate(mats))


class Model(LinearModel):
    """A linear shimmy model with generated evaluators.

    Use :func:`model` to construct.  All numeric methods take the parameters
    as keyword arguments (defaults from :attr:`parameters`); arrays broadcast
    against each other, e.g.
    ``m.is_stable(e=np.linspace(-1, 5, 601)[:, None], V=np.linspace(0.1, 20, 400))``.

    Attributes
    ----------
    key : str
        Variant key (``"trailing_wheel-single_point"``).
    name, tyre : str
    order : int
        Degree n of the characteristic polynomial.
    variable : str
        Variable of the polynomial: ``"p"`` (per unit non-dimensional distance,
        (6.12)-(6.13)), ``"s_"`` (non-dimensional time, (6.40)-(6.41)) or ``"s"``
        (time [rad/s], (6.31)).
    """

    kind = "polynomial"
    #: options of :meth:`boundary_plane` that :func:`~shimmy_sym.stability.tracing.trace` passes on
    plane_options = ("seed_grid",)

    def __init__(self, key: str):
        self._init_metadata(key, load_metadata(key))
        self.order = int(self._meta["order"])
        self.variable = self._meta["variable"]

    def __repr__(self):
        return f"<shimmy_sym model {self.key!r}: order {self.order} in {self.variable}>"

    def _evaluate(self, params):
        cols, shape = self.validate(**params)
        coeffs, minors = evaluator(self.key)(cols)
        return coeffs.reshape(shape + (self.order + 1,)), minors.reshape(shape + (self.order,))

    # ------------------------------------------------------------------ numerics
    def coefficients(self, **params) -> np.ndarray:
        """Coefficients ``a_0..a_n`` [..., n+1], highest power first, normalised as printed ((6.13), (6.42), (6.31)).

        Parameters
        ----------
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        return self._evaluate(params)[0]

    def hurwitz(self, **params) -> np.ndarray:
        """Hurwitz determinants ``H_1..H_n`` [..., n] of (6.16)/(6.45), evaluated nested (a_i first).

        Parameters
        ----------
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        return self._evaluate(params)[1]

    def is_stable(self, **params) -> np.ndarray:
        """Asymptotic stability by the Hurwitz criterion, bool [...].

        Stable iff ``a_0 H_1, a_0^2 H_2, ...`` are all positive, i.e. all minors of
        the polynomial scaled to positive ``a_0`` are positive.  ``a_0 = 0`` (a
        root at infinity, order drop) counts as not stable.

        Parameters
        ----------
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        coeffs, minors = self._evaluate(params)
        sign = np.sign(coeffs[..., :1])
        powers = np.arange(1, self.order + 1)
        return np.all(minors * sign**powers > 0, axis=-1) & (sign[..., 0] != 0)

    def unstable_modes(self, **params):
        """Right-half-plane roots split by kind: ``(oscillatory_pairs, real_roots)``, int arrays [...].

        A root counts as unstable when its real part exceeds ``1e-10 |root|``
        (roots on the imaginary axis to rounding are neutral).

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        roots = self.eigenvalues(**params)
        tol = 1e-10 * np.maximum(np.abs(roots), 1e-300)
        rhp = roots.real > tol
        real = np.abs(roots.imag) <= 1e-12 * np.maximum(np.abs(roots), 1e-300)
        return (np.sum(rhp & ~real, axis=-1) // 2).astype(int), np.sum(rhp & real, axis=-1).astype(int)

    def rightmost(self, **params) -> np.ndarray:
        """All roots of the characteristic polynomial, sorted by decreasing real part (see :meth:`eigenvalues`).

        Parameters
        ----------
        **params
            Parameter values by name; arrays broadcast.
        """
        return self.eigenvalues(**params)

    def boundary_plane(self, x, y, fixed: dict, seed_grid=(41, 41)):
        """The Hurwitz boundary plane (``a_n = 0``, ``H_{n-1} = 0``) of two parameters, for the tracer.

        Parameters
        ----------
        x, y : tuple (name, lo, hi)
            Parsed chart axes.
        fixed : dict
            Scalar values of the other parameters.
        seed_grid : int or (int, int)
            Nodes of the coarse seed grid per axis (at least 3).

        Returns
        -------
        HurwitzPlane
        """
        from shimmy_sym.numeric.hurwitz_plane import HurwitzPlane
        cols, _ = self.validate(**{**fixed, x[0]: x[1], y[0]: y[1]})
        return HurwitzPlane(self, x, y, [c[0] for c in cols], seed_grid=seed_grid)

    def eigenvalues(self, **params) -> np.ndarray:
        """Roots of the characteristic polynomial, complex [..., n], in :attr:`variable`.

        Sorted by decreasing real part (ties: increasing imaginary part).  For
        ``trailing_wheel`` they are path-Laplace roots ``p``; convert with
        :func:`path_to_time`.

        Parameters
        ----------
        **params
            Parameter values by name (defaults from :attr:`parameters`); arrays broadcast.
        """
        coeffs = self.coefficients(**params)
        shape = coeffs.shape[:-1]
        c = coeffs.reshape(-1, self.order + 1)
        if np.any(c[:, 0] == 0):
            raise ValueError("leading coefficient a_0 is zero: the polynomial drops order")
        n = self.order
        comp = np.zeros((c.shape[0], n, n))
        comp[:, 0, :] = -c[:, 1:] / c[:, :1]
        comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
        roots = np.linalg.eigvals(comp)
        order = np.lexsort((roots.imag, -roots.real), axis=-1)
        roots = np.take_along_axis(roots, order, axis=-1)
        return roots.reshape(shape + (n,))

    # ------------------------------------------------------------------ state space
    def _matrix_polynomial(self, params):
        info = self._meta.get("laplace")
        if not info:
            raise ValueError(f"state_space is not available for {self.key!r}: its order follows from the "
                             "non-holonomic constraint (6.29) and its matrix keeps m_A (eliminated only from the "
                             "determinant)")
        if not hasattr(self, "_laplace_fn"):
            import casadi as ca
            self._laplace_fn = ca.Function.deserialize(read_generated_text(model_dir(self.key) / info["function"]))
        for name, value in params.items():
            if np.ndim(value) != 0:
                raise ValueError(f"state_space takes scalar parameters; {name!r} has shape {np.shape(value)}")
        cols, _ = self.validate(**params)
        vec = np.array([c[0] for c in cols])
        return [np.array(M.full()) for M in self._laplace_fn.call([vec])]

    def state_space(self, inputs=None, time: bool = True, control: bool = False, **params):
        """A state-space realisation ``x' = A x + B u``, ``y = C x + D u`` of the linear model.

        Built from the model's own equations: the transfer functions from each
        input to each motion variable are ``adj(M)[j, r] / det M`` of the
        non-dimensional Laplace matrix ``M`` ((6.12); (6.37)-(6.39)); per input
        a controllable canonical form whose ``A`` is the companion matrix of
        the characteristic polynomial (so ``eig(A)`` are exactly its roots).

        Parameters
        ----------
        inputs : list of str, optional
            Equation numbers (as in :attr:`equations`, e.g. ``"6.1"``) whose
            right-hand side gets an external input (a non-dimensional moment or
            force).  Default: every dynamic equation of the mechanism
            (``(6.1)`` for the trailing wheel, ``(6.37)`` and ``(6.38)`` for yaw_lateral).
        time : bool
            ``True`` (default): derivatives with respect to non-dimensional time
            (6.40).  ``False``: with respect to the model's own variable (path
            ``s/a_o`` for the trailing wheel, (6.12)).
        control : bool
            Return a ``control.StateSpace`` (python-control must be installed:
            ``pip install 'shimmy_sym[control]'``).
        **params
            Scalar parameter values.

        Returns
        -------
        (A, B, C, D) : tuple of ndarray
            ``n m`` states for ``m`` inputs (one canonical block per input);
            outputs: the motion variables listed in ``output_names`` of
            :meth:`state_space_names`.
        """
        info = self._meta.get("laplace") or {}
        mats = self._matrix_polynomial(params)
        degrees = info["degrees"]
        labels = info["equations"]
        unknowns = info["unknowns"]
        if inputs is None:
            top = mats[-1]
            inputs = [labels[i] for i in range(top.shape[0]) if np.any(top[i] != 0)]
        if isinstance(inputs, str):
            inputs = [inputs]
        bad = [r for r in inputs if r not in labels]
        if bad:
            raise ValueError(f"unknown input equation {bad[0]!r}; equations are {labels}")
        rows = [labels.index(r) for r in inputs]
        outputs = [j for j, d in enumerate(degrees) if d >= 1]
        coeffs = self.coefficients(**params)
        n = self.order
        if coeffs[0] == 0:
            raise ValueError("leading coefficient a_0 is zero: the polynomial drops order")
        a = coeffs / coeffs[0]
        # sample points on a circle of the roots' scale: numerators N = P(x) [M(x)^-1]_{j r}
        roots = self.eigenvalues(**params)
        radius = max(1.0, float(np.max(np.abs(roots)))) * 1.5
        xs = radius * np.exp(2j * np.pi * (np.arange(n + 1) + 0.25) / (n + 1))
        P = np.polyval(a, xs)
        vals = np.empty((n + 1, len(outputs), len(rows)), dtype=complex)
        for k, x in enumerate(xs):
            Mx = _at(mats, x)
            sol = np.linalg.solve(Mx, np.eye(Mx.shape[0])[:, rows])
            vals[k] = sol[outputs] * P[k]
        V = np.vander(xs, n + 1)   # highest power first
        num = np.linalg.solve(V, vals.reshape(n + 1, -1)).real.reshape(n + 1, len(outputs), len(rows))
        m = len(rows)
        A = np.zeros((n * m, n * m))
        B = np.zeros((n * m, m))
        C = np.zeros((len(outputs), n * m))
        D = np.zeros((len(outputs), m))
        comp = np.zeros((n, n))
        comp[:-1, 1:] = np.eye(n - 1)
        comp[-1, :] = -a[::-1][:-1]          # x_n' = -a_n x_1 - ... - a_1 x_n
        for r in range(m):
            blk = slice(r * n, (r + 1) * n)
            A[blk, blk] = comp
            B[r * n + n - 1, r] = 1.0
            for j in range(len(outputs)):
                nj = num[:, j, r]             # degree <= n, highest first
                d = nj[0]
                rem = nj[1:] - d * a[1:]      # N = d P + R, deg R < n
                D[j, r] = d
                C[j, blk] = rem[::-1]         # controllable form: C = [r_0 ... r_{n-1}] (lowest power first)
        if time and self.variable == "p":
            Vnd = float(params.get("V"))
            A, B = A * Vnd, B * Vnd
        if control:
            try:
                import control as ct
            except ImportError:
                raise ValueError("control=True needs python-control: pip install 'shimmy_sym[control]'") from None
            # python-control signal names may not contain '.': u_6_1 is the input of equation (6.1)
            return ct.ss(A, B, C, D, inputs=["u_" + re.sub(r"\W", "_", str(r)) for r in inputs],
                         outputs=[unknowns[j] for j in outputs])
        return A, B, C, D

    def mode_shapes(self, **params) -> list:
        """Eigenvalues with their mode shapes (eigenvectors of the model's own Laplace matrix).

        For every root ``x`` of the characteristic polynomial the null vector of
        ``M(x)`` (non-dimensional, as in :meth:`state_space`) gives the complex
        amplitudes of all unknowns; they are scaled so that the largest motion
        variable has amplitude 1 and phase 0.  Ratios such as ``ybar / psi``
        (Table 6.1, Figs 6.18-6.19) follow directly.

        Parameters
        ----------
        **params
            Scalar parameter values.

        Returns
        -------
        list of dict
            In the order of :meth:`eigenvalues`: ``{"root": complex, "shape": {unknown: complex}}``.
        """
        info = self._meta.get("laplace") or {}
        mats = self._matrix_polynomial(params)
        roots = self.eigenvalues(**params)
        motion = [j for j, d in enumerate(info["degrees"]) if d >= 1]
        out = []
        for x in np.atleast_1d(roots):
            Mx = _at(mats, x)
            _, _, vh = np.linalg.svd(Mx)
            v = vh[-1].conj()
            big = v[motion][np.argmax(np.abs(v[motion]))]
            v = v / big
            out.append({"root": complex(x), "shape": {info["unknowns"][j]: complex(v[j]) for j in range(len(v))}})
        return out

    def state_space_names(self, inputs=None) -> dict:
        """Names of the inputs (equation numbers) and outputs (motion variables) of :meth:`state_space`.

        Parameters
        ----------
        inputs : list of str, optional
            Not used; kept for symmetry with :meth:`state_space`.
        """
        info = self._meta.get("laplace")
        if not info:
            raise ValueError(f"state_space is not available for {self.key!r}")
        outputs = [u for u, d in zip(info["unknowns"], info["degrees"]) if d >= 1]
        return {"outputs": outputs, "equations": info["equations"]}

    # ------------------------------------------------------------------ symbolics (lazy)
    def _derived(self):
        if not hasattr(self, "_derived_cache"):
            # the one upward import of the numeric side: symbolic attributes are optional and lazy
            from shimmy_sym.symbolic.pipeline import derive, derive_definition
            user = user_definition(self.key)
            self._derived_cache = derive_definition(user) if user is not None else derive(self.name, self.tyre)
        return self._derived_cache

    @property
    def char_poly(self):
        """Characteristic polynomial (sympy Poly in :attr:`variable`; non-dimensional except rigid_wheel)."""
        return self._derived().char_poly

    @property
    def equations(self):
        """Dimensional equations of motion as ``(book number, sympy.Eq)`` pairs."""
        return self._derived().definition.equations

    @property
    def conditions(self):
        """Stability conditions (:class:`~shimmy_sym.symbolic.pipeline.Condition`), reduced as in the text."""
        return self._derived().conditions
