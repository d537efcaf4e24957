"""Magic Formula tyre files (issue 25): reader, linearised tyre parameters, units, messy files.

Oracles, independent of the code under test:

* the slopes (casadi algorithmic differentiation) against the complex-step derivative of the package's numpy
  evaluation of the full F_y0(alpha), M_z0(alpha) curves, against an 8th-order central difference of those
  curves, and against a separate implementation of the MF 6.1 pure-slip equations at zero camber written
  here from Pacejka, Tyre and Vehicle Dynamics, (4.E19)-(4.E47), differentiated by complex step;
* K_yalpha against the closed form (4.E25) evaluated by hand;
* C_Fy, sigma, a against the MF-Tyre 6.1 structural / contact-patch formulas evaluated by hand;
* the same tyre written in m/N/rad and in mm/kN/deg: equal results to 1e-12.
"""
from __future__ import annotations

import math
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

import shimmy_sym as ss
from shimmy_sym.tyres import tir as tirmod

ROOT = Path(__file__).resolve().parent.parent
PASSENGER = ROOT / "examples" / "tyres" / "passenger_205_55R16.tir"
NOSE = ROOT / "examples" / "tyres" / "nose_gear_5.00-5.tir"


@pytest.fixture(scope="module")
def tyre():
    return ss.read_tir(PASSENGER)


def _coeffs(path):
    """Every KEY = number of a plain file (the test's own reading, for the hand formulas)."""
    out = {}
    for line in Path(path).read_text().splitlines():
        m = re.match(r"\s*([A-Z0-9_]+)\s*=\s*([-+0-9.eE]+)\s*(\$.*)?$", line)
        if m:
            out[m.group(1)] = float(m.group(2))
    return out


# ---------------------------------------------------------------------- reader
def test_sections_keys_comments_version(tyre):
    assert tyre.fittyp == 61 and tyre.mf_version == "6.1"
    assert "LATERAL_COEFFICIENTS" in tyre.sections and "PKY1" in tyre.sections["LATERAL_COEFFICIENTS"]
    assert tyre.raw("pky1") == -17.8                               # keys in any case
    assert tyre.comment("PKY1") == "Maximum value of stiffness Kfy/Fznom"
    assert tyre.raw("FILE_TYPE") == "tir" and tyre.raw("TYRESIDE") == "LEFT"
    assert tyre.entry("FNOMIN").line == 37
    assert [row for _, row in tyre.tables["SHAPE"]][0] == "{radial width}"
    assert isinstance(ss.TirFile, type) and isinstance(tyre, ss.TirFile)


@pytest.mark.parametrize("fittyp, version", [(6, "5.2"), (21, "5.2"), (61, "6.1"), (62, "6.2")])
def test_fittyp_gives_the_version(tmp_path, fittyp, version):
    text = PASSENGER.read_text().replace("FITTYP                   = 61", f"FITTYP = {fittyp}")
    p = tmp_path / "t.tir"
    p.write_text(text)
    assert ss.read_tir(p).mf_version == version


def test_unknown_fittyp_is_refused_with_the_supported_list(tmp_path):
    p = tmp_path / "t.tir"
    p.write_text(PASSENGER.read_text().replace("FITTYP                   = 61", "FITTYP = 52"))
    with pytest.raises(ValueError, match=r"t.tir:\d+: FITTYP = 52.0 is not supported; supported: 6 \(MF 5.2\), "
                                         r"21 \(MF 5.2\), 61 \(MF 6.1\), 62 \(MF 6.2\)"):
        ss.read_tir(p)


def _messy(text: str) -> str:
    """The example file made messy the ways real files are."""
    text = text.replace("[LATERAL_COEFFICIENTS]", "[lateral_coefficients]   $ lower-case section")
    text = text.replace("PKY2                     = 1.6 ", "pky2=1.6 ")
    text = text.replace("MASS                     = 9.5 ", "MASS = 9.5 ! kg, with a bang comment ")
    text = text.replace("TYRESIDE                 = 'LEFT'", "TYRESIDE = LEFT")
    text = text.replace("INFLPRES                 = 230000", "INFLPRES =            ")
    text = text.replace("[MODEL]", "[MODEL]\nPROPERTY_FILE_FORMAT = \"MF61\" $ double quotes, a $ inside: 'x'")
    text = text.replace("[SHAPE]", "[MF_SWIFT_UNUSED]\nBELT_MASS = 7.1\n$ Reifen für Prüfstand (Latin-1)\n[SHAPE]")
    text = text.replace("QDZ1                     = 0.095", "QDZ1 = 9.5D-2")   # Fortran exponent
    return text


def test_messy_file_parses_and_gives_the_same_tyre(tmp_path, tyre):
    p = tmp_path / "messy.tir"
    p.write_bytes(_messy(PASSENGER.read_text()).replace("\n", "\r\n").encode("latin-1"))
    messy = ss.read_tir(p)
    assert messy.encoding == "latin-1"
    assert messy.raw("TYRESIDE") == "LEFT" and messy.raw("PROPERTY_FILE_FORMAT") == "MF61"
    assert messy.raw("INFLPRES") is None and messy.raw("BELT_MASS") == 7.1
    ref = tyre.linear(4000.0, pressure=220000.0)           # the empty INFLPRES falls back to NOMPRES
    got = messy.linear(4000.0)
    assert got.pressure == 220000.0
    for k in ("C_Falpha", "C_Malpha", "K_yalpha", "t", "C_Fy", "sigma", "a"):
        assert getattr(got, k) == pytest.approx(getattr(ref, k), rel=1e-15), k


@pytest.mark.parametrize("change, message", [
    (("PKY1                     = -17.8", ""), r"key 'PKY1' is missing"),
    (("PKY1                     = -17.8", "PKY1 ="), r"passenger.tir:\d+: key 'PKY1' is empty"),
    (("PKY1                     = -17.8", "PKY1 = stiff"), r"passenger.tir:\d+: key 'PKY1' = 'stiff' is not a number"),
    (("FNOMIN                   = 4000", "FNOMIN = '4000"), r"passenger.tir:\d+: key 'FNOMIN': cannot read"),
    (("[SHAPE]", "[SHAPE]\nthis is not a tir line"), r"passenger.tir:\d+: cannot read 'this is not a tir line'"),
    (("PCY1                     = 1.32", "PCY1 = 1.32\nPCY1 = 1.4"), r"key 'PCY1' is given twice in "
                                                                      r"\[LATERAL_COEFFICIENTS\] \(first on line"),
    (("LENGTH                   = 'meter'", "LENGTH = 'furlong'"), r"\[UNITS\] LENGTH = 'furlong' is not a unit"),
])
def test_bad_values_name_key_file_and_line(tmp_path, change, message):
    p = tmp_path / "passenger.tir"
    p.write_text(PASSENGER.read_text().replace(*change))
    with pytest.raises(ValueError, match=message):
        ss.read_tir(p).linear(4000.0)


def test_the_line_named_is_the_line_of_the_key(tmp_path):
    text = PASSENGER.read_text().replace("PKY1                     = -17.8", "PKY1 =")
    p = tmp_path / "t.tir"
    p.write_text(text)
    line = 1 + [n for n, s in enumerate(text.splitlines()) if s.startswith("PKY1 =")][0]
    with pytest.raises(ValueError, match=rf"t.tir:{line}: key 'PKY1' is empty"):
        ss.read_tir(p).linear(4000.0)


def test_reading_is_bounded(tmp_path, monkeypatch):
    big = tmp_path / "big.tir"
    big.write_text(PASSENGER.read_text() + "$" + "x" * (tirmod.MAX_BYTES) + "\n")
    with pytest.raises(ValueError, match="more than MAX_BYTES"):
        ss.read_tir(big)
    long = tmp_path / "long.tir"
    long.write_text(PASSENGER.read_text() + "$" + "x" * tirmod.MAX_LINE + "\n")
    with pytest.raises(ValueError, match=r"long.tir:\d+: line of \d+ characters, longer than MAX_LINE"):
        ss.read_tir(long)
    monkeypatch.setattr(tirmod, "MAX_LINES", 50)
    with pytest.raises(ValueError, match="more than MAX_LINES = 50"):
        ss.read_tir(PASSENGER)
    binary = tmp_path / "bin.tir"
    binary.write_bytes(b"[MODEL]\x00FITTYP = 61")
    with pytest.raises(ValueError, match="binary"):
        ss.read_tir(binary)
    with pytest.raises(ValueError, match="not found"):
        ss.read_tir(tmp_path / "none.tir")
    with pytest.raises(ValueError, match="is a folder"):
        ss.read_tir(tmp_path)


# ---------------------------------------------------------------------- the linear tyre
def _mf61_reference(c, alpha, Fz, p):
    """Pacejka (4.E19)-(4.E47) at zero camber, zeta = 1, lambda = 1: F_y0 and M_z0, written for this test."""
    Fz0 = c["FNOMIN"]
    dfz = (Fz - Fz0) / Fz0
    dpi = (p - c["NOMPRES"]) / c["NOMPRES"]
    sa = np.tan(alpha)
    Kya = c["PKY1"] * Fz0 * (1 + c["PPY1"] * dpi) * np.sin(c["PKY4"] * np.arctan(Fz / Fz0 / (c["PKY2"] * (1 + c["PPY2"] * dpi))))
    SHy = c["PHY1"] + c["PHY2"] * dfz
    SVy = Fz * (c["PVY1"] + c["PVY2"] * dfz)
    ay = sa + SHy
    Cy = c["PCY1"]
    Dy = (c["PDY1"] + c["PDY2"] * dfz) * (1 + c["PPY3"] * dpi + c["PPY4"] * dpi ** 2) * Fz
    Ey = (c["PEY1"] + c["PEY2"] * dfz) * (1 - c["PEY3"] * np.sign(np.real(ay)))
    eps = 1e-6                                      # the manual's epsilon_y, epsilon_K (keep B finite at D = 0)
    By = Kya / (Cy * Dy + eps)
    Fy = Dy * np.sin(Cy * np.arctan(By * ay - Ey * (By * ay - np.arctan(By * ay)))) + SVy
    at = sa + c["QHZ1"] + c["QHZ2"] * dfz
    Bt = c["QBZ1"] + c["QBZ2"] * dfz + c["QBZ3"] * dfz ** 2
    Ct = c["QCZ1"]
    Dt = Fz * c["UNLOADED_RADIUS"] / Fz0 * (c["QDZ1"] + c["QDZ2"] * dfz) * (1 - c["PPZ1"] * dpi)
    Et = (c["QEZ1"] + c["QEZ2"] * dfz + c["QEZ3"] * dfz ** 2) * (1 + c["QEZ4"] * 2 / np.pi * np.arctan(Bt * Ct * at))
    t0 = Dt * np.cos(Ct * np.arctan(Bt * at - Et * (Bt * at - np.arctan(Bt * at)))) * np.cos(alpha)
    ar = sa + SHy + SVy / (Kya - eps)                 # K'_yalpha = K_yalpha + eps sgn(K_yalpha), K < 0 here
    Br = c["QBZ9"] + c["QBZ10"] * By * Cy
    Dr = Fz * c["UNLOADED_RADIUS"] * (c["QDZ6"] + c["QDZ7"] * dfz)
    Mzr = Dr * np.cos(np.arctan(Br * ar)) * np.cos(alpha)
    return Fy, -t0 * Fy + Mzr


LOADS = (1500.0, 4000.0, 7500.0)


@pytest.mark.parametrize("Fz", LOADS)
@pytest.mark.parametrize("p", (170000.0, 230000.0, 300000.0))
def test_slopes_against_an_independent_mf61_by_complex_step(tyre, Fz, p):
    c = _coeffs(PASSENGER)
    h = 1e-30
    Fy, Mz = _mf61_reference(c, 1j * h, Fz, p)
    lin = tyre.linear(Fz, pressure=p)
    assert lin.C_Falpha == pytest.approx(-Fy.imag / h, rel=1e-12)
    assert lin.C_Malpha == pytest.approx(Mz.imag / h, rel=1e-12)
    assert lin.t == pytest.approx((Mz.imag / h) / (-Fy.imag / h), rel=1e-12)


@pytest.mark.parametrize("Fz", LOADS)
def test_slopes_against_the_curves_complex_step_and_finite_differences(tyre, Fz):
    lin = tyre.linear(Fz, camber=0.02)
    h = 1e-30
    Fy, Mz = tyre.forces(1j * h, Fz, camber=0.02)
    assert lin.C_Falpha == pytest.approx(-Fy.imag / h, rel=1e-13)
    assert lin.C_Malpha == pytest.approx(Mz.imag / h, rel=1e-13)
    # 8th-order central difference of the real curves (rounding ~ 1e-16 |F| / d); the stencil stays
    # inside |alpha| < S_Hy, where sgn(alpha_y) in E_y (4.E24) is constant and the curves are smooth
    d = 1e-4
    w = np.array([1 / 280, -4 / 105, 1 / 5, -4 / 5, 0, 4 / 5, -1 / 5, 4 / 105, -1 / 280])
    alphas = d * np.arange(-4, 5)
    Fy, Mz = tyre.forces(alphas, Fz, camber=0.02)
    assert lin.C_Falpha == pytest.approx(-(w @ Fy) / d, rel=1e-10)
    assert lin.C_Malpha == pytest.approx((w @ Mz) / d, rel=1e-9)


def test_K_yalpha_is_the_closed_form_of_the_manual(tyre):
    # (4.E25) at zero camber, hand-evaluated: PKY1 FNOMIN (1 + PPY1 dpi) sin(PKY4 atan(Fz/FNOMIN / (PKY2 (1 + PPY2 dpi))))
    Fz, p = 6000.0, 190000.0
    dpi = (190000.0 - 220000.0) / 220000.0
    expected = 17.8 * 4000.0 * (1 + 0.1 * dpi) * math.sin(2.0 * math.atan(1.5 / (1.6 * (1 + 0.3 * dpi))))
    assert tyre.linear(Fz, pressure=p).K_yalpha == pytest.approx(expected, rel=1e-14)


def test_structural_quantities_against_hand_formulas(tyre):
    Fz, p = 3000.0, 200000.0
    dfz, dpi = (3000.0 - 4000.0) / 4000.0, (200000.0 - 220000.0) / 220000.0
    lin = tyre.linear(Fz, pressure=p)
    C_Fy = 170000.0 * (1 + 0.25 * dfz) * (1 + 0.35 * dpi)
    assert lin.C_Fy == pytest.approx(C_Fy, rel=1e-14)
    assert lin.sigma == pytest.approx(lin.K_yalpha / C_Fy, rel=1e-14)
    rho = 3000.0 / (210000.0 * (1 + 0.75 * dpi) * 0.316)
    assert lin.a == pytest.approx(0.316 * (0.35 * rho + 0.85 * math.sqrt(rho)), rel=1e-14)
    assert lin.Fz == 3000.0 and lin.pressure == 200000.0 and lin.source == str(PASSENGER)
    assert lin.missing == {} and lin.defaults == ()


def test_default_pressure_is_inflpres(tyre):
    assert tyre.linear(4000.0).pressure == 230000.0
    assert tyre.linear(4000.0).C_Falpha == tyre.linear(4000.0, pressure=230000.0).C_Falpha


def test_book_signs_and_plausible_magnitudes(tyre):
    lin = tyre.linear(np.array(LOADS))
    for k in ("C_Falpha", "C_Malpha", "K_yalpha", "t", "C_Fy", "sigma", "a"):
        assert np.all(getattr(lin, k) > 0), k
    # shifts (PHY1, PVY1) make the slope at alpha = 0 differ from B C D, by a little
    assert np.all(np.abs(lin.C_Falpha / lin.K_yalpha - 1) < 0.01)
    assert np.all(np.abs(lin.C_Falpha / lin.K_yalpha - 1) > 1e-6)


def test_arrays_broadcast_and_equal_the_scalar_results(tyre):
    Fz = np.array([[1000.0], [4000.0], [8000.0]])
    p = np.array([180000.0, 260000.0])
    lin = tyre.linear(Fz, pressure=p)
    assert lin.C_Falpha.shape == (3, 2) and lin.a.shape == (3, 2) and lin.pressure.shape == (3, 2)
    for i in range(3):
        for j in range(2):
            one = tyre.linear(float(Fz[i, 0]), pressure=float(p[j]))
            for k in ("C_Falpha", "C_Malpha", "t", "sigma", "a", "C_Fy"):
                assert getattr(lin, k)[i, j] == pytest.approx(getattr(one, k), rel=1e-14)


def test_out_of_range_load_and_pressure_warn_once(tmp_path):
    p = tmp_path / "t.tir"
    p.write_text(PASSENGER.read_text())
    tyre = ss.read_tir(p)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        tyre.linear(9000.0)
        tyre.linear(np.array([200.0, 9500.0]))
        tyre.linear(4000.0, pressure=400000.0)
        tyre.linear(4000.0, pressure=100000.0)
        tyre.linear(4000.0, pressure=230000.0)
    texts = [str(w.message) for w in caught]
    assert len(texts) == 2
    assert "outside FZMIN-FZMAX = 500-8500 N: the Magic Formula fit is extrapolated" in texts[0]
    assert "outside PRESMIN-PRESMAX = 150000-350000 Pa" in texts[1]


@pytest.mark.parametrize("bad", [0.0, -1.0, np.nan, [4000.0, -3.0]])
def test_bad_load_is_refused(tyre, bad):
    with pytest.raises(ValueError, match=r"Fz must be finite and > 0 \[N\]"):
        tyre.linear(bad)


def test_missing_structural_data_is_reported_not_invented(tmp_path):
    text = PASSENGER.read_text().replace("LATERAL_STIFFNESS        = 170000", "")
    text = text.replace("Q_RA1                    = 0.85", "Q_RA1 = 0").replace("Q_RA2                    = 0.35", "")
    p = tmp_path / "t.tir"
    p.write_text(text)
    lin = ss.read_tir(p).linear(4000.0)
    assert lin.C_Fy is None and lin.sigma is None and lin.a is None
    assert set(lin.missing) == {"C_Fy", "sigma", "a"}
    assert "LATERAL_STIFFNESS" in lin.missing["C_Fy"] and "Q_RA1 = Q_RA2 = 0" in lin.missing["a"]
    assert set(lin.quantities()) == {"t", "C_Falpha"}
    assert lin.C_Falpha > 0


# ---------------------------------------------------------------------- units
_MM_KN_DEG = {  # key -> factor from SI to the file's units (mm, kN, deg, s, kg), the test's own table
    "UNLOADED_RADIUS": 1e3, "WIDTH": 1e3, "RIM_RADIUS": 1e3, "RIM_WIDTH": 1e3,
    "FNOMIN": 1e-3, "FZMIN": 1e-3, "FZMAX": 1e-3,
    "VERTICAL_STIFFNESS": 1e-6, "LATERAL_STIFFNESS": 1e-6, "LONGITUDINAL_STIFFNESS": 1e-6,
    "VERTICAL_DAMPING": 1e-6, "LONGVL": 1e3, "VXLOW": 1e3,
    "ALPMIN": 180 / math.pi, "ALPMAX": 180 / math.pi, "CAMMIN": 180 / math.pi, "CAMMAX": 180 / math.pi,
}


def _rewrite(text, factors, pressure_factor):
    out = []
    for line in text.splitlines():
        m = re.match(r"(\s*([A-Z0-9_]+)\s*=\s*)([-+0-9.eE]+)(.*)$", line)
        if m and (m.group(2) in factors or m.group(2) in ("NOMPRES", "INFLPRES", "PRESMIN", "PRESMAX")):
            f = factors.get(m.group(2), pressure_factor)
            line = f"{m.group(1)}{float(m.group(3)) * f!r}{m.group(4)}"
        out.append(line)
    return "\n".join(out) + "\n"


@pytest.mark.parametrize("pressure_unit, pressure_factor", [(None, 1e-9), ("bar", 1e-5)])
def test_the_same_tyre_in_mm_kN_deg_gives_the_same_results(tmp_path, tyre, pressure_unit, pressure_factor):
    text = PASSENGER.read_text()
    units = "LENGTH = 'mm'\nFORCE = 'kN'\nANGLE = 'deg'\nMASS = 'kg'\nTIME = 'second'\n"
    if pressure_unit:
        units += f"PRESSURE = '{pressure_unit}'\n"
    text = re.sub(r"\[UNITS\]\n(?:.*\n){5}", "[UNITS]\n" + units, text)
    p = tmp_path / "mm.tir"
    p.write_text(_rewrite(text, _MM_KN_DEG, pressure_factor))
    other = ss.read_tir(p)
    assert other.units["LENGTH"] == 1e-3 and other.raw("FNOMIN") == 4.0
    assert other.value("ALPMAX") == pytest.approx(0.26, rel=1e-14)
    for Fz, pr in ((1500.0, 170000.0), (4000.0, None), (7500.0, 300000.0)):
        a, b = tyre.linear(Fz, pressure=pr), other.linear(Fz, pressure=pr)
        for k in ("C_Falpha", "C_Malpha", "K_yalpha", "t", "C_Fy", "sigma", "a", "pressure"):
            assert getattr(b, k) == pytest.approx(getattr(a, k), rel=1e-12, abs=0), (k, Fz)


# ---------------------------------------------------------------------- MF 5.2
@pytest.mark.skipif(not NOSE.exists(), reason="no MF 5.2 example file")
def test_mf52_nose_gear_file():
    tyre = ss.read_tir(NOSE)
    assert tyre.mf_version == "5.2"
    c = _coeffs(NOSE)
    lin = tyre.linear(c["FNOMIN"])
    # MF 5.2 relaxation length at the nominal load (the MF-Tyre 5.2 formula evaluated here)
    sigma = c["PTY1"] * math.sin(2 * math.atan(1 / c["PTY2"])) * c["UNLOADED_RADIUS"]
    assert lin.sigma == pytest.approx(sigma, rel=1e-14)
    assert lin.C_Fy is None and "C_Fy" in lin.missing and lin.pressure is None
    Kya = -c["PKY1"] * c["FNOMIN"] * math.sin(2 * math.atan(1 / c["PKY2"]))
    assert lin.K_yalpha == pytest.approx(Kya, rel=1e-14)
    h = 1e-30
    Fy, Mz = tyre.forces(1j * h, c["FNOMIN"])
    assert lin.C_Falpha == pytest.approx(-Fy.imag / h, rel=1e-13)
    assert lin.C_Malpha == pytest.approx(Mz.imag / h, rel=1e-13)
    with pytest.raises(ValueError, match="MF 5.2 file .* has no inflation-pressure dependence"):
        tyre.linear(c["FNOMIN"], pressure=5e5)


# ---------------------------------------------------------------------- into the workflow: [tir], shimmy tyre, sweeps
CASE = ROOT / "examples" / "caster_wheel_tyre.toml"


def _case(tmp_path, tir_table: str, parameters: str) -> Path:
    (tmp_path / "tyres").mkdir(exist_ok=True)
    (tmp_path / "tyres" / "front.tir").write_text(PASSENGER.read_text())
    p = tmp_path / "case.toml"
    p.write_text(f'model = "trailing_wheel"\n[tir]\n{tir_table}\n[parameters]\n{parameters}\n')
    return p


def test_tir_table_gives_the_tyre_quantities_and_says_where_they_came_from(tmp_path, tyre):
    p = _case(tmp_path, 'file = "tyres/front.tir"\nload = "4.2 kN"\npressure = "2.4 bar"',
              'I = "1.2 kg m^2"\nV = "60 km/h"')
    _, params = ss.load_parameters(p)
    lin = tyre.linear(4200.0, pressure=240000.0)
    for k in ("a", "sigma", "t", "C_Falpha"):
        assert params[k] == pytest.approx(getattr(lin, k), rel=1e-15), k
        assert params.sources[k] == "tyre front.tir at Fz = 4200 N, p = 240000 Pa"
    assert params.sources["I"] == "case.toml [parameters]"
    listing = params.listing()
    assert re.search(rf"sigma\s+= {lin.sigma:.8g}\s+m\s+\(tyre front.tir at Fz = 4200 N, p = 240000 Pa\)", listing)
    assert params.tyre.load == 4200.0 and params.tyre.pressure == 240000.0


def test_a_value_given_twice_is_an_error_unless_overridden(tmp_path):
    table = 'file = "tyres/front.tir"\nload = "4 kN"'
    with pytest.raises(ValueError, match=r"case.toml: key 'sigma' is given in \[parameters\] and by the tyre file "
                                         r"tyres/front.tir \(\[tir\]\).*override = \[\"sigma\"\]"):
        ss.load_parameters(_case(tmp_path, table, 'I = "1 kg m^2"\nsigma = "0.3 m"'))
    with pytest.raises(ValueError, match=r"key 'C_Malpha' is given in \[parameters\] and by the tyre"):
        ss.load_parameters(_case(tmp_path, table, 'I = "1 kg m^2"\nC_Malpha = "2000 N m/rad"'))
    _, params = ss.load_parameters(_case(tmp_path, table + '\noverride = ["sigma"]', 'I = "1 kg m^2"\nsigma = "3 a"'))
    assert params["sigma"] == pytest.approx(3 * params["a"], rel=1e-15)       # "3 a" with the tyre's a
    assert params.sources["sigma"].startswith("case.toml [parameters], overriding the tyre front.tir")


@pytest.mark.parametrize("table, message", [
    ('file = "tyres/front.tir"', r"\[tir\] needs key 'load'"),
    ('file = "tyres/front.tir"\nload = "4 kg"', r"\[tir\] load: unit 'kg' is not accepted; accepted: N, kN"),
    ('file = "tyres/front.tir"\nload = "4 kN"\npressure = "2"', r"\[tir\] pressure: cannot read '2'"),
    ('file = "tyres/front.tir"\nload = "4 kN"\nwheel = 1', r"\[tir\] has unknown key\(s\) \['wheel'\]"),
    ('file = "tyres/none.tir"\nload = "4 kN"', r"\[tir\] tyre file '.*none.tir' not found"),
    ('file = "tyres/front.tir"\nload = "4 kN"\noverride = ["sigma"]', r"override 'sigma': \[parameters\] gives no"),
    ('file = "tyres/front.tir"\nload = "4 kN"\noverride = ["I"]', r"override \['I'\]: the tyre gives only"),
])
def test_bad_tir_tables_are_refused(tmp_path, table, message):
    with pytest.raises(ValueError, match=message):
        ss.load_parameters(_case(tmp_path, table, 'I = "1 kg m^2"'))


def test_shimmy_tyre_prints_the_table_and_json(capsys, tyre):
    import json

    from shimmy_sym.cli import main
    assert main(["tyre", str(PASSENGER), "--load", "4.2kN", "--pressure", "2.4bar", "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    lin = tyre.linear(4200.0, pressure=240000.0)
    for k in ("C_Falpha", "C_Malpha", "K_yalpha", "t", "C_Fy", "sigma", "a"):
        assert got[k] == getattr(lin, k), k
    assert got["units"]["sigma"] == "m"
    assert main(["tyre", str(PASSENGER), "--load", "4200 N"]) == 0
    text = capsys.readouterr().out
    assert re.search(r"C_Falpha\s+6\d{4}\.\d N/rad", text) and "Magic Formula 6.1" in text
    assert main(["tyre", "--params", str(CASE)]) == 0
    assert "(tyre passenger_205_55R16.tir at Fz = 4000 N, p = 230000 Pa)" in capsys.readouterr().out
    with pytest.raises(SystemExit) as exc:
        main(["tyre", str(PASSENGER), "--load", "4.2"])
    assert exc.value.code == 2
    assert "load: cannot read '4.2'" in capsys.readouterr().err


def test_sweep_over_load_matches_pointwise_parameter_sets():
    pytest.importorskip("xarray")
    _, params = ss.load_parameters(CASE)
    m = ss.model("trailing_wheel")
    loads = np.array([1000.0, 2500.0, 4000.0, 6000.0, 8000.0])
    speeds = np.array([2.0, 8.0, 20.0, 40.0])
    ds = ss.sweep(m, si=params, load=loads, V=speeds, variables=["stable", "spectral_abscissa"])
    assert ds["stable"].dims == ("load", "V") and ds["load"].attrs["unit"] == "N"
    for i, Fz in enumerate(loads):
        q = params.tyre.linear(Fz).quantities()
        assert float(ds["sigma"][i, 0]) == q["sigma"]
        one = params.replace(**q)
        for j, V in enumerate(speeds):
            nd = one.nondimensional("trailing_wheel", {"V": V})
            roots = np.asarray(m.eigenvalues(**nd)).ravel()
            assert bool(ds["stable"][i, j]) == bool(np.max(roots.real) < 0)     # the roots, not the verdict


def test_critical_speed_against_load_is_where_a_root_crosses():
    _, params = ss.load_parameters(CASE)
    m = ss.model("trailing_wheel")
    loads = np.array([1500.0, 3000.0, 5000.0, 7000.0])
    crit = ss.critical_speed(m, V=(0.5, 80.0), si=params, load=loads, e="0.1 m")
    assert crit.speed.shape == (4,)
    found = 0
    for i, Fz in enumerate(loads):
        one = params.replace(e=0.1, **params.tyre.linear(Fz).quantities())
        if not np.isfinite(crit.speed[i]):
            continue
        found += 1
        V = crit.speed[i]
        below = np.asarray(m.eigenvalues(**one.nondimensional("trailing_wheel", {"V": V * (1 - 1e-6)}))).ravel()
        above = np.asarray(m.eigenvalues(**one.nondimensional("trailing_wheel", {"V": V * (1 + 1e-6)}))).ravel()
        assert np.max(below.real) < 0 < np.max(above.real), Fz
    assert found >= 2


def test_load_axes_need_a_tyre():
    pytest.importorskip("xarray")
    m = ss.model("trailing_wheel")
    with pytest.raises(ValueError, match="load and pressure are axes of a tyre file"):
        ss.sweep(m, load=np.array([1000.0, 2000.0]), V=np.array([1.0, 2.0]))
    plain = ss.load_parameters(ROOT / "examples" / "caster_wheel.toml")[1]
    with pytest.raises(ValueError, match="load and pressure are axes of a tyre file"):
        ss.critical_speed(m, V=(1.0, 50.0), si=plain, load=np.array([1000.0, 2000.0]))


def test_camber_coefficients_are_needed_only_at_camber(tmp_path, tyre):
    # real MF 6.1/6.2 files often have no QBZ6: straight running does not need it, a camber angle does
    p = tmp_path / "t.tir"
    p.write_text(PASSENGER.read_text().replace("QBZ6                     = 0.0 ", ""))
    other = ss.read_tir(p)
    assert "QBZ6" not in other
    assert other.linear(4000.0).C_Malpha == tyre.linear(4000.0).C_Malpha
    with pytest.raises(ValueError, match=r"t.tir: camber != 0 needs QBZ6 \(MF 6.1 camber coefficients\)"):
        other.linear(4000.0, camber=0.01)
    with pytest.raises(ValueError, match="needs QBZ6"):
        other.forces(0.01, 4000.0, camber=-0.01)


def test_worked_example_page_quotes_this_code(monkeypatch):
    """docs/tyre_files.md's generated block is what examples/tyre_shimmy.py computes now (freshness)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("tyre_shimmy", ROOT / "examples" / "tyre_shimmy.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    params, _, ranges = mod.study()
    page = (ROOT / "docs" / "tyre_files.md").read_text()
    block = page.split(mod.BEGIN, 1)[1].split(mod.END, 1)[0].strip()
    assert block == mod.tables(params, ranges=ranges), "run: python examples/tyre_shimmy.py --out docs"


def test_linear_is_thread_safe(tmp_path):
    from concurrent.futures import ThreadPoolExecutor
    p = tmp_path / "t.tir"
    p.write_text(PASSENGER.read_text())
    tyre = ss.read_tir(p)                          # fresh file: the evaluator is built under the threads
    loads = np.linspace(1000.0, 8000.0, 16)
    with ThreadPoolExecutor(max_workers=8) as pool:
        got = list(pool.map(lambda Fz: tyre.linear(Fz).C_Malpha, loads))
    assert got == [ss.read_tir(PASSENGER).linear(Fz).C_Malpha for Fz in loads]


def test_mf52_nose_gear_parameter_file_gives_what_the_tyre_has():
    _, params = ss.load_parameters(ROOT / "examples" / "nose_gear_tyre.toml")
    lin = ss.read_tir(NOSE).linear(3000.0)
    assert "a" in lin.missing and params.sources["a"] == "nose_gear_tyre.toml [parameters]"
    for k in ("sigma", "t", "C_Falpha"):
        assert params[k] == getattr(lin, k) and params.sources[k] == "tyre nose_gear_5.00-5.tir at Fz = 3000 N"
    nd = params.nondimensional("yaw_lateral")
    assert nd["sigma"] == pytest.approx(lin.sigma / 0.06, rel=1e-15)
