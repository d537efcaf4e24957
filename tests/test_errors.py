"""Bad input gets a ValueError naming the parameter and the allowed range."""
import numpy as np
import pytest

import shimmy_sym as ss


def test_unknown_model():
    with pytest.raises(ValueError, match="unknown model 'bicycle'"):
        ss.model("bicycle")


def test_unknown_tyre():
    with pytest.raises(ValueError, match="tyre must be one of"):
        ss.model("trailing_wheel", tyre="magic_formula")
    with pytest.raises(ValueError, match="no tyre option"):
        ss.model("yaw_lateral", tyre="single_point")


def test_unknown_parameter():
    with pytest.raises(ValueError, match=r"unknown parameter\(s\) \['c_y'\]"):
        ss.model("trailing_wheel").is_stable(V=1, c_y=2)


def test_missing_required_parameter():
    with pytest.raises(ValueError, match="parameter 'V' .* is required"):
        ss.model("trailing_wheel").coefficients(e=0.5)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite(bad):
    with pytest.raises(ValueError, match="parameter 'e' must be finite"):
        ss.model("trailing_wheel").hurwitz(V=1.0, e=bad)


@pytest.mark.parametrize("name,value,rng", [("sigma", 0.0, "> 0"), ("sigma", -1.0, "> 0"), ("V", 0.0, "> 0"),
                                            ("V", -2.0, "> 0"), ("m", -0.5, "> 0"), ("a", -1.0, ">= 0"),
                                            ("k", -0.1, ">= 0")])
def test_out_of_range(name, value, rng):
    p = {"V": 1.0, name: value}
    with pytest.raises(ValueError, match=f"parameter '{name}' must be {rng}"):
        ss.model("yaw_lateral").is_stable(**p)


def test_negative_mass_rigid_wheel():
    with pytest.raises(ValueError, match="parameter 'm_B' must be >= 0"):
        ss.model("rigid_wheel").is_stable(I_star=1, m_B=-1, e=0.1, V=1, c_y=1)


def test_array_with_one_bad_entry_is_not_clipped():
    with pytest.raises(ValueError, match="'V' must be > 0"):
        ss.model("trailing_wheel").is_stable(V=np.array([1.0, 0.0, 2.0]))


def test_non_numeric():
    with pytest.raises(ValueError, match="parameter 'e' must be a real number"):
        ss.model("trailing_wheel").is_stable(V=1.0, e="large")


def test_shapes_that_do_not_broadcast():
    with pytest.raises(ValueError, match="do not broadcast"):
        ss.model("trailing_wheel").is_stable(V=np.ones(3), e=np.ones(4))


# ----------------------------------------------------------------------------- user model files
@pytest.mark.parametrize("source, spec, match", [
    ("def f(:\n", "bad.py:f", r"bad\.py: syntax error on line 1"),
    ("import shimmy_no_such_module_xyz\n", "bad.py:f", r"bad\.py: an import failed .*shimmy_no_such_module_xyz"),
    ("raise KeyError('oops')\n", "bad.py:f", r"bad\.py: executing the model file raised KeyError: 'oops'"),
    ("import sys\nsys.exit(0)\n", "bad.py:f", r"bad\.py: the model file called sys\.exit\(0\)"),
    ("def f():\n    raise RuntimeError('boom')\n", "bad.py:f", r"bad\.py: f\(\) raised RuntimeError: boom"),
    ("def f():\n    import sys\n    sys.exit(3)\n", "bad.py:f", r"bad\.py: f\(\) called sys\.exit\(3\)"),
    ("def f(n, m=1):\n    return n\n", "bad.py:f", r"bad\.py: f\(n, m=1\) needs arguments"),
    ("f = 3\n", "bad.py:f", r"bad\.py: 'f' is not a function"),
    ("def f():\n    return 3\n", "bad.py:f", r"bad\.py: f\(\) returned int, not a model definition"),
    ("def f():\n    return 3\n", "bad.py:g", r"bad\.py has no function 'g'"),
    ("def f():\n    return 3\n", "bad.py", r"expected path/to/model\.py:factory"),
    ("def f():\n    return 3\n", "bad.txt:f", r"bad\.txt' is not a Python file \(\.py\)"),
    ("def f():\n    return 3\n", "missing.py:f", r"model file '.*missing\.py' not found"),
])
def test_user_model_file_errors_name_the_file(tmp_path, source, spec, match):
    from shimmy_sym.symbolic.define import load_factory
    name = spec.split(":")[0]
    if not name.startswith("missing"):
        (tmp_path / name).write_text(source)
    with pytest.raises(ValueError, match=match):
        load_factory(str(tmp_path / spec))


def test_user_model_file_is_documented_as_executed():
    from shimmy_sym.symbolic.define import load_factory
    assert "executed as Python code" in load_factory.__doc__


def test_a_folder_is_not_a_model_file(tmp_path):
    from shimmy_sym.symbolic.define import load_factory
    with pytest.raises(ValueError, match="is not a file"):
        load_factory(f"{tmp_path}:f")
