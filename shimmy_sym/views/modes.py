"""Modes against speed: eigenvalues, frequency, damping ratio and mode shape of every mode, tracked (issue 26).

:func:`modes` evaluates a model on a speed grid and returns a :class:`ModalSweep`:

* polynomial models - every root of the characteristic polynomial ((6.13), (6.42), (6.31); the batched
  companion matrices of :meth:`~shimmy_sym.numeric.polynomial.Model.eigenvalues`), and for each root the
  null vector of the model's own Laplace matrix ``M(x)`` (the equations of motion (6.1)-(6.9), (6.37)-(6.39)
  before the determinant is taken) over the states of the minimal realisation
  (:meth:`~shimmy_sym.numeric.polynomial.Model.state_space_names`: ``psi, dpsi/dt, y, dy/dt, v_1``): the state
  ``d^i u/dt^i`` of a mode with time root ``s_`` has the amplitude ``s_^i U`` (so the shape is the
  eigenvector of the state matrix ``A``, which a test checks);
* delay models (Von Schlippe, exact string) - the rightmost roots of the quasi-polynomial by the spectral
  discretisation refined by Newton (:meth:`~shimmy_sym.numeric.delay.DelayModel.rightmost_batch`), with the
  null vectors of :meth:`~shimmy_sym.numeric.delay.DelayModel.laplace_matrix`; roots enter and leave the
  region ``Re p > re_min``, so a tracked mode may be absent (NaN) at some speeds;
* a model without a Laplace matrix (``rigid_wheel``) is tracked by its eigenvalues alone (no mode shapes).

Modes are **tracked** across speed, not sorted: from one speed to the next every mode is assigned to the
root that minimises, over all assignments at once (:func:`scipy.optimize.linear_sum_assignment`), the
distance to its linearly predicted eigenvalue plus the loss of modal assurance ``1 - MAC`` of the shapes
(:func:`track`).  Each mode is named from its dominant state (:data:`MODE_NAMES`).

With a dimensional set (:class:`~shimmy_sym.units.Parameters`) the speeds are in m/s or km/h, the
eigenvalues also in 1/s and the frequencies in rad/s and Hz ((6.10), (6.40)).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import shimmy_sym.si as _si
from shimmy_sym.numeric.base import require_model
from shimmy_sym.plotting.style import MODE_COLORS  # the colour language: one colour per tracked mode

__all__ = ["MODE_NAMES", "MAX_SPEEDS", "BLOCK", "MODE_COLORS", "ModalSweep", "Margin", "modes", "track", "mac"]

#: the name of a mode after its dominant displacement state (book notation: (6.1), (6.7), (6.37)-(6.39))
MODE_NAMES = {"psi": "yaw (shimmy)", "y": "lateral", "ybar": "lateral", "v_1": "tyre lag", "y_1": "tyre lag"}
#: largest speed grid of :func:`modes`
MAX_SPEEDS = 100_000
#: speeds evaluated at once (the memory of a block is O(BLOCK n U^2))
BLOCK = 2048
#: mechanical displacement states that name an oscillatory mode (the tyre deflection v_1 rides along)
_MECHANICAL = ("psi", "y", "ybar")


def _xarray():
    try:
        import xarray
    except ImportError:
        raise ImportError("ss.modes needs xarray: pip install 'shimmy_sym[sweep]'") from None
    return xarray


def mac(phi, psi):
    """Modal assurance criterion ``|phi^H psi|^2 / ((phi^H phi)(psi^H psi))`` of shapes, in [0, 1].

    Parameters
    ----------
    phi : array_like, complex (..., K, S)
        Shapes of K modes over S states.
    psi : array_like, complex (..., L, S)
        Shapes of L modes.

    Returns
    -------
    ndarray (..., K, L)
        1 for shapes equal up to a complex factor, 0 for orthogonal ones.
    """
    phi, psi = np.asarray(phi, dtype=complex), np.asarray(psi, dtype=complex)
    cross = np.abs(np.einsum("...ks,...ls->...kl", phi.conj(), psi)) ** 2
    na = np.einsum("...ks,...ks->...k", phi.conj(), phi).real
    nb = np.einsum("...ls,...ls->...l", psi.conj(), psi).real
    with np.errstate(all="ignore"):
        out = cross / (na[..., :, None] * nb[..., None, :])
    return np.where(np.isfinite(out), out, 0.0)


def track(speeds, eigenvalues, shapes=None, mac_weight: float = 1.0, max_modes: int | None = None):
    """Follow modes across speed by continuity of eigenvalue and mode shape (not by sorting).

    At each speed the modes present at the previous one are assigned to the roots found here by one optimal
    assignment (Hungarian method) of the cost ``|lambda_pred - lambda| / scale + mac_weight (1 - MAC)``, where
    ``lambda_pred`` is the eigenvalue extrapolated linearly from the two previous speeds and ``scale`` the size
    of the mode's last step (at least 1e-3 of its modulus; a mode seen at one speed only is allowed a change
    proportional to the relative speed step); a root no mode claims (or claims at a cost above 50, a jump of
    fifty steps) starts a new mode.  :func:`modes` tracks the time roots (smooth in V), not the path roots.

    Parameters
    ----------
    speeds : array (NV,)
        Increasing speeds.
    eigenvalues : complex array (NV, K)
        Roots per speed in any order; NaN (or -inf) marks an empty slot.
    shapes : complex array (NV, K, S), optional
        Mode shapes of the roots (without them the eigenvalues alone decide).
    mac_weight : float
        Weight of ``1 - MAC`` against the eigenvalue distance (``0``: eigenvalues only).
    max_modes : int, optional
        Most tracked modes (default ``4 K``); more raises ``RuntimeError`` (a grid too coarse to follow).

    Returns
    -------
    index : int array (NV, M)
        ``eigenvalues[k, index[k, j]]`` is mode j at speed k; ``-1`` where mode j is absent.
    """
    from scipy.optimize import linear_sum_assignment

    lam = np.asarray(eigenvalues, dtype=complex)
    NV, K = lam.shape
    present = np.isfinite(lam)
    max_modes = 4 * K if max_modes is None else int(max_modes)
    index = np.full((NV, max_modes), -1, dtype=int)
    values = np.full((NV, max_modes), np.nan + 0j)
    shape_of = None if shapes is None else np.asarray(shapes, dtype=complex)
    if shape_of is not None:        # unit shapes once: the MAC of two is then |phi^H psi|^2 (as mac())
        with np.errstate(all="ignore"):
            norm = np.linalg.norm(shape_of, axis=-1, keepdims=True)
            shape_of = np.where(norm > 0, shape_of / np.where(norm > 0, norm, 1.0), 0.0)
        shape_of = np.where(np.isfinite(shape_of), shape_of, 0.0)
    last_shape = None if shapes is None else np.zeros((max_modes, shape_of.shape[-1]), dtype=complex)
    n_modes = 0
    for k in range(NV):
        roots = np.flatnonzero(present[k])
        active = [j for j in range(n_modes) if k > 0 and index[k - 1, j] >= 0]
        claimed = set()
        if active and len(roots):
            prev = values[k - 1, active]
            pred = prev.copy()
            step = np.full(len(active), np.nan)
            if k > 1:
                before = values[k - 2, active]
                ok = np.isfinite(before)
                ratio = (speeds[k] - speeds[k - 1]) / (speeds[k - 1] - speeds[k - 2])
                pred = np.where(ok, prev + (prev - before) * ratio, prev)
                step = np.where(ok, np.abs(prev - before) * ratio, np.nan)
            # a mode seen at one speed only has no step yet: allow it the change of a root proportional to speed
            first = np.abs(prev) * abs(speeds[k] - speeds[k - 1]) / max(abs(speeds[k - 1]), 1e-300)
            scale = np.maximum(np.where(np.isfinite(step), step, first), 1e-3 * np.abs(prev))
            scale = np.where(scale > 0, scale, 1e-3)
            cost = np.abs(pred[:, None] - lam[k, roots][None, :]) / scale[:, None]
            if shape_of is not None and mac_weight:
                cost = cost + mac_weight * (1.0 - np.abs(last_shape[active].conj() @ shape_of[k, roots].T) ** 2)
            rows, cols = linear_sum_assignment(cost)
            for r, c in zip(rows, cols):
                if cost[r, c] <= 50.0 or len(active) == len(roots) == K:
                    j = active[r]
                    index[k, j] = roots[c]
                    claimed.add(c)
        for c in range(len(roots)):
            if c in claimed:
                continue
            if n_modes >= max_modes:
                raise RuntimeError(f"more than {max_modes} tracked modes: roots appear and vanish between speeds; "
                                   "use a finer V grid")
            index[k, n_modes] = roots[c]
            n_modes += 1
        for j in range(n_modes):
            if index[k, j] >= 0:
                values[k, j] = lam[k, index[k, j]]
                if shape_of is not None:
                    last_shape[j] = shape_of[k, index[k, j]]
    return index[:, :n_modes]


@dataclass(frozen=True)
class Margin:
    """The stability margin of an operating point (:meth:`ModalSweep.margin`).

    Attributes
    ----------
    V : float
        The operating speed (the sweep's speed unit).
    damping_ratio : float
        Smallest damping ratio of all modes there (negative: unstable).
    mode : str
        The mode that has it.
    stable : bool
        Every root in the open left half plane.
    critical_speed : float
        The critical speed of the sweep nearest to V (NaN if none in its range).
    distance : float
        ``critical_speed - V`` (negative: the nearest crossing lies below V).
    critical_mode : str
        The mode crossing there.
    unit : str
        Unit of V and the speeds.
    """

    V: float
    damping_ratio: float
    mode: str
    stable: bool
    critical_speed: float
    distance: float
    critical_mode: str
    unit: str

    def __str__(self):
        state = "stable" if self.stable else "UNSTABLE"
        name, u = ("V_", "") if self.unit == "-" else ("V", " " + self.unit)
        text = f"{name} = {self.V:.4g}{u}: {state}, smallest damping ratio {self.damping_ratio:.4g} ({self.mode})"
        if math.isfinite(self.critical_speed):
            text += (f"; nearest critical speed {self.critical_speed:.4g}{u} ({self.critical_mode}), "
                     f"{abs(self.distance):.4g}{u} {'above' if self.distance > 0 else 'below'}")
        else:
            text += "; no critical speed in the swept range"
        return text


class ModalSweep:
    """Modes of a model against speed (the result of :func:`modes`, which builds it).

    Parameters
    ----------
    data, model, fixed, parameters, speed_unit
        As the attributes below.
    conjugate : sequence of bool
        Per mode: it is the conjugate mirror of an oscillatory mode.
    re_min : float
        The strip ``Re p > re_min`` of a delay model's roots (used again when refining critical speeds).

    Attributes
    ----------
    data : xarray.Dataset
        Dims ``V`` and ``mode`` (and ``state``); variables ``eigenvalue`` (complex, the model's variable),
        ``eigenvalue_time`` (non-dimensional time (6.40), or rad/s for an SI model), ``eigenvalue_si``
        (1/s, dimensional sets only), ``frequency`` (|Im| of the time root: non-dimensional, or rad/s),
        ``frequency_hz`` (dimensional only), ``damping_ratio`` (``-Re/|lambda|``) and ``mode_shape``
        (``V, mode, state``, largest state 1 at phase 0); coordinate ``name`` on ``mode``; NaN where a mode is
        absent.
    names : list of str
        One name per tracked mode (dominant displacement state, :data:`MODE_NAMES`; the yaw angle counted as
        ``a psi``, as in Table 6.1's ratio ``ybar / (a psi)``; an oscillatory mode by psi and y only, the tyre
        deflection riding along); the mirror of an oscillatory mode (the conjugate root) is named
        ``"... (conjugate)"``.
    model : LinearModel
    fixed : dict
        The model's other parameter values.
    parameters : Parameters or None
        The dimensional set, if one was given.
    speed_unit : str
        ``"-"`` (non-dimensional V_ of (6.10)/(6.40)), ``"m/s"`` or ``"km/h"``.
    units : Units or None
        The scales of a dimensional call (:mod:`shimmy_sym.si`); None for a call in the model's units.
    si : dict or None
        The physical values of a dimensional call (see :func:`modes`); None otherwise.
    """

    units = None
    si = None

    def __init__(self, data, model, fixed, parameters, speed_unit, conjugate, re_min):
        self.data = data
        self.model = model
        self.fixed = fixed
        self.parameters = parameters
        self.speed_unit = speed_unit
        self._conjugate = np.asarray(conjugate, dtype=bool)
        self._re_min = re_min

    @property
    def names(self) -> list:
        """Name of each tracked mode (in mode order)."""
        return [str(n) for n in self.data["name"].values]

    @property
    def primary(self) -> list:
        """Indices of the modes to show: every mode except the conjugate mirrors of oscillatory ones."""
        return [j for j in range(self.data.sizes["mode"]) if not self._conjugate[j]]

    def __repr__(self):
        V = self.data["V"].values
        return (f"<ModalSweep {self.model.key!r}: {len(V)} speeds {V[0]:.4g}..{V[-1]:.4g} {self.speed_unit}, "
                f"{self.data.sizes['mode']} modes {self.names}>")

    # ------------------------------------------------------------------ critical speeds
    def critical_speeds(self) -> list:
        """Every speed at which a tracked mode's damping ratio changes sign, refined on the model.

        The sign change of ``Re lambda`` between two grid speeds is refined by the secant (Illinois) method on
        the real part of the root that continues the mode (the model's root nearest the interpolated
        eigenvalue at each trial speed), to 1e-10 relative.

        Returns
        -------
        list of dict
            ``{"V": speed, "mode": index, "name": str, "direction": "unstable" | "stable", "frequency": ...}``
            in increasing speed (conjugate mirrors left out); ``frequency`` in the unit of ``frequency``.
        """
        V = self.data["V"].values
        lam = self.data["eigenvalue"].values
        out = []
        for j in self.primary:
            re_ = lam[:, j].real
            for k in range(len(V) - 1):
                a, b = re_[k], re_[k + 1]
                if not (np.isfinite(a) and np.isfinite(b)) or a * b > 0 or a == b or (a == 0 and k > 0):
                    continue
                Vc, root = self._refine(V[k], V[k + 1], lam[k, j], lam[k + 1, j])
                out.append({"V": Vc, "mode": j, "name": self.names[j],
                            "direction": "unstable" if b > a else "stable",
                            "frequency": float(abs(self._time_root(root, Vc).imag) * self._frequency_scale())})
        return sorted(out, key=lambda c: c["V"])

    def _frequency_scale(self):
        return 1.0 / self._time_unit() if self.parameters is not None else 1.0

    def _time_unit(self):
        """Reference time T [s] of the dimensional set (6.10)/(6.40)."""
        return float(self.parameters.scales(self.model.name, self.parameters.values.get("e", 0.0))["time"])

    def _nd_speed(self, V):
        """The model's V of a speed in the sweep's unit."""
        if self.parameters is None:
            return V
        v_si = V / 3.6 if self.speed_unit == "km/h" else V
        return v_si * self.data.attrs["nd_speed_per_si"]

    def _time_root(self, root, V):
        return root * self._nd_speed(V) if self.model.variable == "p" else root

    def _roots(self, V):
        """All roots of the model at one speed (the sweep's unit)."""
        p = {**self.fixed, "V": float(self._nd_speed(V))}
        r = self.model.modal_roots(re_min=self._re_min, n_roots=self.data.attrs["n_roots"], **p)["roots"][0]
        return r[np.isfinite(r)]

    def _refine(self, V0, V1, l0, l1):
        def f(V):
            guess = l0 + (l1 - l0) * (V - V0) / (V1 - V0)
            roots = self._roots(V)
            r = roots[np.argmin(np.abs(roots - guess))]
            return r.real, r
        f0, f1 = l0.real, l1.real
        a, b, r = V0, V1, l0
        side = 0
        for _ in range(60):
            c = b - f1 * (b - a) / (f1 - f0) if f1 != f0 else 0.5 * (a + b)
            fc, r = f(c)
            if abs(b - a) <= 1e-10 * max(1.0, abs(c)) or fc == 0:
                break
            if fc * f1 < 0:
                a, f0 = b, f1
                side = 0
            else:
                side += 1
                if side >= 2:
                    f0 *= 0.5
            b, f1 = c, fc
        return float(c), complex(r)

    # ------------------------------------------------------------------ one mode at one speed
    def resolve_mode(self, mode) -> int:
        """The index of a mode given by index or name.

        Parameters
        ----------
        mode : int or str
        """
        n = self.data.sizes["mode"]
        if isinstance(mode, str):
            if mode not in self.names:
                raise ValueError(f"unknown mode {mode!r}; modes are {self.names}")
            return self.names.index(mode)
        if isinstance(mode, bool) or not isinstance(mode, (int, np.integer)) or not 0 <= mode < n:
            raise ValueError(f"mode must be a name in {self.names} or an index 0..{n - 1}, got {mode!r}")
        return int(mode)

    def mode_at(self, V, mode):
        """Eigenvalue (time root; 1/s for a dimensional set) and normalised shape of one mode at a speed.

        Evaluated on the model at exactly ``V`` (not interpolated): the root nearest the tracked path there.

        Parameters
        ----------
        V : float
            Speed in the sweep's unit, inside the swept range.
        mode : int or str
            Index or name of the mode.

        Returns
        -------
        (complex, ndarray, LinearModel)
            The time root, the shape over :attr:`data` ``["state"]``, the model.
        """
        j = self.resolve_mode(mode)
        grid = self.data["V"].values
        try:
            V = float(V)
        except (TypeError, ValueError):
            raise ValueError(f"V must be a number in {self.speed_unit}, got {V!r}") from None
        if not (grid[0] <= V <= grid[-1]):
            raise ValueError(f"V = {V:g} {self.speed_unit} lies outside the swept range [{grid[0]:g}, {grid[-1]:g}]")
        lam = self.data["eigenvalue"].values[:, j]
        ok = np.isfinite(lam)
        if not ok.any():
            raise ValueError(f"mode {self.names[j]!r} is absent from the sweep")
        guess = np.interp(V, grid[ok], lam[ok].real) + 1j * np.interp(V, grid[ok], lam[ok].imag)
        Vnd = float(self._nd_speed(V))
        cols, _ = self.model.validate(**{**self.fixed, "V": Vnd})
        strip = self._re_min - 0.5
        roots, time_roots, names, shapes, _, _ = _modal_data(self.model, cols, np.array([Vnd]), strip,
                                                             self.data.attrs["n_roots"])
        r = roots[0]
        i = int(np.nanargmin(np.abs(r - guess)))
        lam_t = complex(time_roots[0, i])
        if self.parameters is not None:
            lam_t = lam_t / self._time_unit()
        shape = shapes[0, i] if shapes is not None else np.zeros(0, dtype=complex)
        return lam_t, shape, self.model

    # ------------------------------------------------------------------ margin
    def margin(self, V) -> Margin:
        """Smallest damping ratio at an operating speed and the distance to the nearest critical speed.

        Parameters
        ----------
        V : float
            Operating speed in the sweep's unit (:attr:`speed_unit`), inside the swept range.

        Returns
        -------
        Margin
        """
        grid = self.data["V"].values
        try:
            V = float(V)
        except (TypeError, ValueError):
            raise ValueError(f"V must be a number in {self.speed_unit}, got {V!r}") from None
        if not (grid[0] <= V <= grid[-1]):
            raise ValueError(f"V = {V:g} {self.speed_unit} lies outside the swept range "
                             f"[{grid[0]:g}, {grid[-1]:g}]")
        roots = self._roots(V)
        zeta = -roots.real / np.maximum(np.abs(roots), 1e-300)
        i = int(np.argmin(zeta))
        k = int(np.clip(np.searchsorted(grid, V), 1, len(grid) - 1))
        here = self.data["eigenvalue"].values[k]
        found = np.isfinite(here)
        j = int(np.flatnonzero(found)[np.argmin(np.abs(here[found] - roots[i]))])
        name = self.names[j].replace(" (conjugate)", "")
        crit = self.critical_speeds()
        if crit:
            c = min(crit, key=lambda c: abs(c["V"] - V))
            Vc, cname = c["V"], c["name"]
        else:
            Vc, cname = float("nan"), ""
        return Margin(V=V, damping_ratio=float(zeta[i]), mode=name, stable=bool(np.all(roots.real < 0)),
                      critical_speed=float(Vc), distance=float(Vc - V), critical_mode=cname,
                      unit=self.speed_unit)

    # ------------------------------------------------------------------ tables
    def table(self, V=None) -> str:
        """A text table of the modes at some speeds (default: at most 12 of the grid).

        Parameters
        ----------
        V : array_like, optional
            Grid speeds to list (the nearest grid speed is shown).

        Returns
        -------
        str
        """
        grid = self.data["V"].values
        if V is None:
            pick = np.unique(np.linspace(0, len(grid) - 1, min(12, len(grid))).round().astype(int))
        else:
            pick = np.unique([int(np.argmin(np.abs(grid - float(v)))) for v in np.atleast_1d(V)])
        freq_unit = self.data["frequency"].attrs["units"]
        lines = [f"{'V [' + self.speed_unit + ']':>12} {'mode':<26} {'eigenvalue':>26} "
                 f"{'frequency [' + freq_unit + ']':>18} {'damping ratio':>14}"]
        lam = self.data["eigenvalue"].values
        for k in pick:
            for j in self.primary:
                if not np.isfinite(lam[k, j]):
                    continue
                lines.append(f"{grid[k]:>12.5g} {self.names[j]:<26} {lam[k, j].real:>12.5g}{lam[k, j].imag:+12.5g}j "
                             f"{float(self.data['frequency'][k, j]):>18.5g} "
                             f"{float(self.data['damping_ratio'][k, j]):>14.5g}")
        crit = self.critical_speeds()
        lines.append("critical speeds: " + (", ".join(f"{c['V']:.4g} {self.speed_unit} ({c['name']}, becomes "
                                                       f"{c['direction']})" for c in crit) or "none in range"))
        return "\n".join(lines)

    def to_frame(self):
        """The sweep as a flat table (one row per speed and mode; complex values split into re/im columns).

        Returns
        -------
        pandas.DataFrame
        """
        ds = self.data.drop_vars(["mode_shape", "state"])
        out = {}
        for name, var in ds.data_vars.items():
            if np.iscomplexobj(var.values):
                out[name + "_re"] = var.real
                out[name + "_im"] = var.imag
            else:
                out[name] = var
        xr = _xarray()
        return xr.Dataset(out, coords=ds.coords).to_dataframe().reset_index()

    def to_netcdf(self, path):
        """Write :attr:`data` to a netCDF file (complex variables split into ``_re``/``_im``).

        Parameters
        ----------
        path : str or Path
        """
        xr = _xarray()
        ds = self.data
        out = {}
        for name, var in ds.data_vars.items():
            if np.iscomplexobj(var.values):
                out[name + "_re"] = var.real
                out[name + "_im"] = var.imag
            else:
                out[name] = var
        xr.Dataset(out, coords=ds.coords, attrs={k: v for k, v in ds.attrs.items()
                                                 if isinstance(v, (str, int, float))}).to_netcdf(path)

    # ------------------------------------------------------------------ figures
    def plot(self, ax=None, conjugates: bool = False):
        """Damping ratio (top) and frequency (bottom) against speed, one colour per mode, critical speeds marked.

        Parameters
        ----------
        ax : matplotlib Axes or pair of Axes, optional
            Two Axes (damping ratio, frequency), or one Axes for the damping ratio alone (e.g. inside an app);
            default a new figure with both.
        conjugates : bool
            Also draw the conjugate mirrors of oscillatory modes (same damping ratio).

        Returns
        -------
        ndarray of Axes (or the one Axes given)
        """
        from shimmy_sym.plotting.draw import new_axes  # noqa: F401  (matplotlib only when drawing)
        import matplotlib.pyplot as plt

        single = ax is not None and not isinstance(ax, (list, tuple, np.ndarray))
        if ax is None:
            _, axes = plt.subplots(2, 1, figsize=(7.5, 6.2), sharex=True, layout="constrained")
        else:
            axes = [ax] if single else list(ax)
        V = self.data["V"].values
        zeta = self.data["damping_ratio"].values
        freq = self.data["frequency"].values
        shown = [j for j in range(self.data.sizes["mode"]) if conjugates or not self._conjugate[j]]
        present = np.isfinite(zeta).mean(axis=0)
        brief = [j for j in shown if present[j] < 0.1]          # roots crossing the strip of a delay model
        shown = [j for j in shown if present[j] >= 0.1]
        osc = np.abs(self.data["eigenvalue"].values.imag) > 0
        real_mode = [j for j in shown if not np.any(osc[:, j])]
        # the scale of the damping-ratio panel is that of the oscillatory modes (real roots sit at +-1)
        zs = zeta[:, [j for j in shown if j not in real_mode]]
        zs = zs[np.isfinite(zs)]
        lo, hi = (float(zs.min()), float(zs.max())) if zs.size else (-1.0, 1.0)
        pad = 0.08 * max(hi - lo, 0.05)
        lo, hi = min(lo, 0.0) - pad, max(hi, 0.0) + 3 * pad     # headroom: the critical-speed labels
        for n, j in enumerate(shown):
            color = MODE_COLORS[n % len(MODE_COLORS)]
            z = zeta[:, j]
            inside = bool(np.all((z[np.isfinite(z)] >= lo) & (z[np.isfinite(z)] <= hi)))
            label = self.names[j]
            if j in real_mode and not inside:
                label += f" (real root, ζ = {np.nanmedian(z):+.0f}: off this scale)"
            else:
                axes[0].plot(V, z, color=color, linewidth=1.5, label=label)
            if len(axes) > 1:
                axes[1].plot(V, freq[:, j], color=color, linewidth=1.5, label=label)
            elif j in real_mode and not inside:
                axes[0].plot([], [], color=color, linewidth=1.5, label=label)
        for n, j in enumerate(brief):
            label = f"{len(brief)} roots present at < 10% of the speeds" if n == 0 else None
            axes[0].plot(V, zeta[:, j], color="#bbbbbb", linewidth=0.8, label=label)
            if len(axes) > 1:
                axes[1].plot(V, freq[:, j], color="#bbbbbb", linewidth=0.8)
        axes[0].set_ylim(lo, hi)
        axes[0].axhline(0.0, color="k", linewidth=0.8)
        crit = self.critical_speeds()
        for c in crit:
            color = MODE_COLORS[shown.index(c["mode"]) % len(MODE_COLORS)] if c["mode"] in shown else "k"
            axes[0].plot([c["V"]], [0.0], marker="o", color=color, markersize=5, zorder=5)
            for a_ in axes:
                a_.axvline(c["V"], color=color, linewidth=0.8, linestyle=":")
            # the value at the top of its dotted line, clear of the curves
            axes[0].annotate(f"{c['V']:.3g}", (c["V"], 1.0), xycoords=("data", "axes fraction"), xytext=(2, -3),
                             textcoords="offset points", ha="left", va="top", rotation=90, fontsize=8, color=color)
        if crit:
            vname = "V_" if self.speed_unit == "-" else f"V [{self.speed_unit}]"
            axes[0].plot([], [], "o:", color="k", markersize=5, linewidth=0.8,
                         label=f"critical speed (labelled with its {vname})")
        axes[0].set_ylabel("damping ratio ζ = −Re λ/|λ| [-]")
        if len(axes) > 1:
            axes[1].legend(fontsize=8, loc="best")
        else:
            axes[0].legend(fontsize=8, loc="best")
        if len(axes) > 1 and crit:
            axes[0].legend(handles=axes[0].get_legend_handles_labels()[0][-1:], fontsize=8, loc="best")
        vunit = "V_ [-] ((6.10), (6.40))" if self.speed_unit == "-" else f"V [{self.speed_unit}]"
        axes[-1].set_xlabel("speed " + vunit)
        if len(axes) > 1:
            funit = self.data["frequency"].attrs["units"]
            axes[1].set_ylabel("frequency ω_ = |Im s_| [-] (6.40)" if funit == "-" else f"frequency ω [{funit}]")
        axes[0].set_title(f"modes of {self.model.key} against speed", fontsize=10)
        return axes[0] if single else np.asarray(axes)

    def root_locus(self, ax=None, conjugates: bool = True):
        """The eigenvalues in the complex plane of the time root, coloured by speed (one marker per mode).

        Parameters
        ----------
        ax : matplotlib Axes, optional
        conjugates : bool
            Draw the conjugate mirrors too (default: the full, symmetric locus).

        Returns
        -------
        matplotlib Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7.5, 5.0), layout="constrained")
        V = self.data["V"].values
        lam = self.data["eigenvalue_si" if "eigenvalue_si" in self.data else "eigenvalue_time"].values
        markers = "ovs^Dp*hX<>"
        sc = None
        shown = [j for j in range(self.data.sizes["mode"]) if conjugates or not self._conjugate[j]]
        for n, j in enumerate(shown):
            ok = np.isfinite(lam[:, j])
            sc = ax.scatter(lam[ok, j].real, lam[ok, j].imag, c=V[ok], cmap="viridis", s=6,
                            marker=markers[self.primary.index(j) % len(markers)] if j in self.primary else ".",
                            vmin=V[0], vmax=V[-1])
        for j in self.primary:
            ok = np.isfinite(lam[:, j])
            if ok.any():
                ax.scatter([], [], marker=markers[self.primary.index(j) % len(markers)], color="k", s=12,
                           label=self.names[j])
        ax.axvline(0.0, color="k", linewidth=0.8)
        unit = self.data["eigenvalue_si" if "eigenvalue_si" in self.data else "eigenvalue_time"].attrs["units"]
        ax.set_xlabel(f"Re λ [{unit}]")
        ax.set_ylabel(f"Im λ [{unit}]")
        if sc is not None:
            vunit = "V_ [-]" if self.speed_unit == "-" else f"V [{self.speed_unit}]"
            ax.figure.colorbar(sc, ax=ax, label="speed " + vunit)
        ax.legend(fontsize=8, loc="best")
        ax.set_title(f"root locus of {self.model.key}", fontsize=10)
        return ax


# ---------------------------------------------------------------------- computation
def _speeds(V):
    if V is None:
        raise ValueError("V (the speeds) is required: an increasing 1-D array of at least 2 speeds")
    try:
        arr = np.asarray(V, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"V must be an increasing 1-D array of speeds, got {V!r}") from None
    if arr.ndim != 1 or arr.size < 2:
        raise ValueError(f"V must be an increasing 1-D array of at least 2 speeds, got shape {arr.shape}")
    if arr.size > MAX_SPEEDS:
        raise ValueError(f"V has {arr.size} speeds; at most MAX_SPEEDS = {MAX_SPEEDS}")
    if not np.all(np.isfinite(arr)):
        raise ValueError("V must be finite (got NaN or inf)")
    if not np.all(np.diff(arr) > 0):
        raise ValueError("V must be strictly increasing (modes are tracked from one speed to the next)")
    if arr[0] <= 0:
        raise ValueError(f"V must be > 0 (speed), got min {arr[0]:g}")
    return arr


def _modal_data(model, cols, Vnd, re_min, n_roots):
    """Roots (model variable and time), the state list and the normalised shapes at every speed.

    Evaluated in blocks of :data:`BLOCK` speeds: the Laplace matrices of a block are O(block n U^2) complex.
    """
    parts = []
    for s in range(0, len(Vnd), BLOCK):
        block = [c[s:s + BLOCK] for c in cols]
        parts.append(model.modal_roots(re_min=re_min, n_roots=n_roots, **dict(zip(model.parameter_specs, block))))
    out = parts[0]
    roots = np.concatenate([p["roots"] for p in parts])
    time_roots = roots * Vnd[:, None] if model.variable == "p" else roots
    if out["amplitudes"] is None:
        return roots, time_roots, [], None, [], out.get("strip")
    U = np.concatenate([p["amplitudes"] for p in parts])
    unknowns = out["unknowns"]
    spec = out["states"]
    shapes = np.stack([U[..., unknowns.index(u)] * time_roots ** order for u, order in spec], axis=-1)
    return roots, time_roots, list(out["state_names"]), _normalise(shapes), spec, out.get("strip")


def _normalise(shapes):
    """Divide each shape by its largest component (amplitude 1, phase 0)."""
    idx = np.argmax(np.abs(np.nan_to_num(shapes)), axis=-1)
    big = np.take_along_axis(shapes, idx[..., None], axis=-1)
    with np.errstate(all="ignore"):
        out = shapes / np.where(big == 0, 1.0, big)
    return out


def _name_modes(lam, shapes, spec, a=1.0):
    """A name per tracked mode from its dominant displacement state; mirrors of oscillatory modes marked.

    The yaw angle counts as the lateral motion ``a psi`` it gives at the edge of the contact patch (the ratio
    ``ybar / (a psi)`` of Table 6.1), so yaw and lateral amplitudes compare in one length unit.
    """
    NV, M = lam.shape
    osc = np.abs(lam.imag) > 1e-9 * np.maximum(np.abs(lam), 1e-300)
    names, conjugate = [], []
    for j in range(M):
        ok = np.isfinite(lam[:, j])
        oscillatory = osc[ok, j].sum() > 0.5 * ok.sum()
        mirror = bool(oscillatory and (lam[ok, j].imag < 0).sum() > 0.5 * osc[ok, j].sum())
        base = f"mode {j}"
        if shapes is not None and spec:
            disp = [i for i, (u, order) in enumerate(spec) if order == 0]
            mech = [i for i in disp if spec[i][0] in _MECHANICAL] if oscillatory else []
            pool = mech or disp
            weight = np.array([a if spec[i][0] == "psi" else 1.0 for i in pool])
            amp = (np.nanmean(np.abs(shapes[ok][:, j][:, pool]), axis=0) if ok.any() else np.zeros(len(pool))) * weight
            dom = spec[pool[int(np.argmax(amp))]][0]
            base = MODE_NAMES.get(dom, f"{dom} mode")
        elif not oscillatory:
            base = "real mode"
        else:
            base = "oscillatory mode"
        names.append(base)
        conjugate.append(mirror)
    # unique names: a mirror carries "(conjugate)", repeats a number
    out = []
    for j, base in enumerate(names):
        label = base
        same = [i for i in range(M) if names[i] == base and conjugate[i] == conjugate[j]]
        if len(same) > 1:
            label = f"{base} {same.index(j) + 1}"
        out.append(label + (" (conjugate)" if conjugate[j] else ""))
    return out, conjugate


def modes(model, params=None, *, V=None, speed_unit: str | None = None, re_min: float = -1.0, n_roots: int = 16,
          mac_weight: float = 1.0, **values) -> ModalSweep:
    """Eigenvalues, frequencies, damping ratios and mode shapes of every mode against speed, tracked.

    Parameters
    ----------
    model : LinearModel
        Any model (``ss.model(...)``, a user model, a delay model).
    params : Parameters, optional
        A dimensional set (``ss.Parameters``, ``ss.load_parameters``; the package's SI convention, issue 29:
        ``params=P`` or the argument after the model) for ``trailing_wheel`` or ``yaw_lateral``: the model's
        parameters follow from it by (6.10)/(6.40), and the results carry SI units (eigenvalues in 1/s,
        frequencies in rad/s and Hz).
    V : array_like
        Strictly increasing speeds (at least 2, at most :data:`MAX_SPEEDS`): the model's non-dimensional V
        ((6.10), (6.40); the model's declared unit for rigid_wheel and SI user models), or in ``speed_unit``
        with ``params``.
    speed_unit : {"m/s", "km/h"}, optional
        Unit of ``V`` (and of the sweep's ``V`` coordinate) with ``params``; default m/s.  The physical view
        ``result.si`` reports speeds in this unit when it is given, else in the set's speed unit
        (:attr:`~shimmy_sym.units.Parameters.speed_unit`, the convention of :mod:`shimmy_sym.si`).
    re_min : float
        Delay models: roots with ``Re p > re_min`` are tracked (``<= 0``).
    n_roots : int
        Delay models: most roots per speed (1 to 64), found in the strip ``Re p > re_min - 0.5``.
    mac_weight : float
        Weight of the mode shapes in the tracking (:func:`track`); ``0`` tracks by eigenvalues alone.
    **values
        The model's other parameters (non-dimensional, or SI quantities of the set with ``params``, as
        numbers in SI or strings with a unit such as ``"0.1 m"``).

    Returns
    -------
    ModalSweep
        With a dimensional set (or values with units for a user model) it also carries ``.units`` (a
        :class:`~shimmy_sym.si.Units`) and ``.si``, like every analysis of :mod:`shimmy_sym.si`: ``V_<unit>``
        (the speeds), ``eigenvalue_1_s`` (time roots [1/s]), ``omega_rad_s`` and ``frequency_hz`` (|Im| of
        the time root), ``damping_ratio`` (arrays ``(V, mode)``) and ``names``.

    Raises
    ------
    ValueError
        Bad speeds, an unknown or missing parameter, a set's quantity the model does not use, an unknown unit.

    Examples
    --------
    >>> import numpy as np, shimmy_sym as ss
    >>> sw = ss.modes(ss.model("yaw_lateral"), V=np.linspace(0.2, 30, 300), e=0.5, beta=0.2, c_y=2, k=0.25, kappa=1)
    >>> [round(c["V"], 2) for c in sw.critical_speeds()]
    [1.22, 4.43, 9.61, 28.46]
    """
    m = require_model(model)
    if not isinstance(mac_weight, (int, float)) or isinstance(mac_weight, bool) or not (0 <= mac_weight < 1e6):
        raise ValueError(f"mac_weight must be a number >= 0, got {mac_weight!r}")
    speeds = _speeds(V)
    if "V" in values:
        raise ValueError("give the speeds as V=, once")
    v_unit = m.parameter_specs["V"].unit.strip("[] ") if "V" in m.parameter_specs else "-"
    unit = v_unit or "-"                                 # the model's own unit of V: "-" or m/s (rigid_wheel, SI users)
    nd_per_si = None
    units = None
    parameters = params
    if parameters is not None:
        from shimmy_sym.dimensional import si_value
        from shimmy_sym.units import Parameters
        if not isinstance(parameters, Parameters):
            raise ValueError(f"params must be an ss.Parameters set, got {type(parameters).__name__}")
        if m.name not in ("trailing_wheel", "yaw_lateral"):
            raise ValueError(f"a dimensional set applies to trailing_wheel and yaw_lateral, not {m.name!r}")
        if speed_unit not in (None, "m/s", "km/h"):
            raise ValueError(f"speed_unit must be 'm/s' or 'km/h', got {speed_unit!r}")
        given_unit, speed_unit = speed_unit, speed_unit or "m/s"
        over = {k: si_value(k, v) for k, v in values.items()}
        pset = parameters.replace(**over) if over else parameters
        unused = pset.unused(m.name)
        if unused:
            raise ValueError(f"quantities {unused} of the parameter set are not used by {m.name!r}; remove them")
        # the one conversion layer (issue 29): the groups (6.10)/(6.40) and the scales of this call
        kw, units = _si.prepare(m, parameters, over, given_unit or parameters.speed_unit)
        kw.pop("V", None)                                   # the grid replaces the set's operating speed
        extra = sorted(k for k in kw if k not in m.parameter_specs)
        if extra:
            raise ValueError(f"the set gives {extra}, which {m.key!r} does not take")
        v_si = speeds / 3.6 if speed_unit == "km/h" else speeds
        Vnd = np.asarray(units.to_model("V", v_si), dtype=float)
        nd_per_si = 1.0 / units.speed
        fixed = {k: float(np.asarray(v)) for k, v in kw.items()}
        parameters, unit = pset, speed_unit
    elif _si._has_units(values):
        # a dimensional (user) model with values carrying units: converted to its declared units (scales 1)
        Vnd = speeds
        fixed, units = _si.prepare(m, None, values, speed_unit or "m/s")
    else:
        Vnd = speeds
        fixed = dict(values)
    cols, _ = m.validate(**{**fixed, "V": Vnd})
    if not (isinstance(re_min, (int, float)) and math.isfinite(re_min) and -50.0 <= re_min <= 0.0):
        raise ValueError(f"re_min must be a real number in [-50, 0], got {re_min!r}")
    # roots are found in a wider strip than reported: a root near Re p = re_min that enters and leaves the
    # strip between speeds stays one tracked mode (hidden, not restarted, where Re p <= re_min)
    roots, time_roots, state_names, shapes, spec, strip = _modal_data(m, cols, Vnd, max(-50.0, re_min - 0.5),
                                                                      n_roots)
    # tracked on the time roots: smooth in V (a path root p = s_/V_ of (6.40) runs off at low speed)
    index = track(speeds, time_roots, shapes if state_names else None, mac_weight=mac_weight)
    take = np.where(index >= 0, index, 0)

    def pick(a):
        out = np.take_along_axis(a, take if a.ndim == 2 else take[..., None], axis=1)
        mask = index < 0 if a.ndim == 2 else (index < 0)[..., None]
        return np.where(mask, np.nan + 0j, out)

    lam, lam_t = pick(roots), pick(time_roots)
    shp = pick(shapes) if state_names else np.zeros(lam.shape + (0,), dtype=complex)
    if strip is not None:           # roots found in a strip (delay models): report those with Re > re_min only
        hidden = ~(lam.real > re_min)
        lam[hidden], lam_t[hidden], shp[hidden] = np.nan, np.nan, np.nan
        keep = np.flatnonzero(np.any(np.isfinite(lam), axis=0))
        lam, lam_t, shp = lam[:, keep], lam_t[:, keep], shp[:, keep]
    # modes in order of persistence (present at most speeds first), then of their first appearance
    count = np.isfinite(lam).sum(axis=0)
    first = np.argmax(np.isfinite(lam), axis=0)
    order = np.lexsort((np.arange(lam.shape[1]), first, -count))
    lam, lam_t, shp = lam[:, order], lam_t[:, order], shp[:, order]
    a_len = float(fixed.get("a", m.parameter_specs["a"].default or 1.0)) if "a" in m.parameter_specs else 1.0
    names, conjugate = _name_modes(lam, shp if state_names else None, spec, a=a_len)
    with np.errstate(all="ignore"):
        zeta = -lam.real / np.abs(lam)
    xr = _xarray()
    var = {"p": "p: path-Laplace root per unit non-dimensional distance s/a_o (6.12)",
           "s_": "s_: root in non-dimensional time (6.40)", "s": "s: root in time [1/s] (6.31)"}[m.variable]
    t_unit = "1/s" if m.variable == "s" else "-"
    f_unit = "rad/s" if m.variable == "s" else "-"
    data = {
        "eigenvalue": (("V", "mode"), lam, {"long_name": "eigenvalue", "description": var}),
        "eigenvalue_time": (("V", "mode"), lam_t, {"long_name": "eigenvalue in time", "units": t_unit}),
        "damping_ratio": (("V", "mode"), zeta, {"long_name": "damping ratio -Re/|lambda|", "units": "-"}),
        "mode_shape": (("V", "mode", "state"), shp,
                       {"long_name": "mode shape over the states, largest 1 at phase 0"}),
    }
    freq = np.abs(lam_t.imag)
    coords = {"V": ("V", speeds, {"units": unit}), "mode": np.arange(lam.shape[1]),
              "name": ("mode", names), "state": list(state_names), "V_nd": ("V", Vnd, {"units": "-"})}
    if parameters is not None:
        T = float(parameters.scales(m.name, parameters.values.get("e", 0.0))["time"])
        data["eigenvalue_si"] = (("V", "mode"), lam_t / T, {"long_name": "eigenvalue", "units": "1/s"})
        data["frequency"] = (("V", "mode"), freq / T, {"long_name": "frequency", "units": "rad/s"})
        data["frequency_hz"] = (("V", "mode"), freq / T / (2 * np.pi), {"long_name": "frequency", "units": "Hz"})
    else:
        data["frequency"] = (("V", "mode"), freq, {"long_name": "frequency |Im| of the time root", "units": f_unit})
    attrs = {"model": m.key, "variable": m.variable, "speed_unit": unit, "n_roots": int(n_roots),
             "nd_speed_per_si": nd_per_si if nd_per_si is not None else float("nan"),
             "fixed": repr(fixed), "tracking": f"eigenvalue continuity + MAC (weight {mac_weight})"}
    ds = xr.Dataset(data, coords=coords, attrs=attrs)
    sweep = ModalSweep(ds, m, fixed, parameters, unit, conjugate, re_min)
    if units is None:
        return sweep                        # the model's own units in, the model's own units out
    return _si.CONVERTERS["modes"](sweep, units)


def _modes_si(sweep, units):
    """The physical view of a sweep (the converter registered with :func:`shimmy_sym.si.register`): speeds in
    ``units.speed_unit``, time roots in 1/s, frequencies in rad/s and Hz, from the model-unit values."""
    lam_t = sweep.data["eigenvalue_time"].values          # roots in the model's time (6.40) (1 s for SI models)
    with np.errstate(all="ignore"):
        zeta = -lam_t.real / np.abs(lam_t)
    si = {_si.si_key("V", units.speed_unit): units.speed_of(sweep.data["V_nd"].values),
          "eigenvalue_1_s": lam_t / units.time, **units.frequencies("omega", np.abs(lam_t.imag)),
          "damping_ratio": zeta, "names": sweep.names}
    return _si.attach(sweep, units, si)


_si.register("modes", _modes_si)
