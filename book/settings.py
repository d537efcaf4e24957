"""Settings shared by the figures and the derivation checks: the values the text does not print and this
reproduction chose (each figure states them in its parameters), and the chart boxes."""
from __future__ import annotations

__all__ = ["TABLE_DAMPING", "TW_BOX", "YL_BOX", "F_E", "BASE", "ALPHA_SL", "K_627"]

# Sec. 6.2-6.4: the trailing wheel's (V, e) box of Figs 6.2-6.3
TW_BOX = dict(x=("V", 0.05, 20), y=("e", -1, 5))

# Sec. 6.3: yaw + lateral compliance
YL_BOX = dict(x=("V", 0.2, 30), y=("e", -1, 6))
TABLE_DAMPING = dict(k=0.25, kappa=1.0)  # not printed; reproduces Table 6.1 (generated/ERRATA.md)
F_E = dict(m=0.4, c_y=1.0)  # Figs 6.17-6.21: not printed (Besselink 2000); (6.56) needs 1/m > (sigma + a) t = 2

# Sec. 6.5: non-linear shimmy; the text prints V = 6.66, sigma = 3, e = 0, kappa* = 0 and K = 0.0035 (Fig. 6.27)
BASE = dict(V=6.66, e=0.0, kappa=0.0)
ALPHA_SL = 0.3   # brush tyre's sliding slip angle [rad] (about 17 deg): not printed, chosen
K_627 = 0.0035
