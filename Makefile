# shimmy_sym — every target bootstraps its own virtualenv (.venv) first.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
# Hash seed fixed only as a belt-and-braces measure: outputs are checked to be seed independent.
export PYTHONHASHSEED := 0

.PHONY: derive test check bench figures docs clean-cache mutants

$(STAMP): pyproject.toml
	@echo "== setting up $(VENV) (first run or pyproject.toml changed): creating the virtualenv ..."
	$(PYTHON) -m venv $(VENV)
	@echo "== installing pip, then shimmy_sym with its [dev] extras (sympy, casadi, numpy, scipy, matplotlib, pytest ...); 1-3 minutes, quiet ..."
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	touch $(STAMP)
	@echo "== $(VENV) ready"

## make derive: regenerate generated/ (evaluators, C code, LaTeX, checks, errata, manifest)
derive: $(STAMP)
	@echo "== deriving every model from its equations of motion into generated/ (sympy, then code generation) ..."
	$(PY) -m derivations.run_all --out generated

## make test: run the whole test suite (slow tests included; what CI runs), one worker per core
## (pytest-xdist, a test file per worker: module fixtures such as the gallery build run once); TEST_WORKERS=0: serial
TEST_WORKERS ?= 2
test: $(STAMP)
	@command -v pdflatex >/dev/null 2>&1 || echo "== note: pdflatex is not installed, so the LaTeX compilation tests will be skipped; for the full run install it (Debian/Ubuntu: sudo apt-get install texlive-latex-base, as .ci/run does) and run make test again"
	$(PY) -m pytest -v --durations=15 -n $(TEST_WORKERS) --dist loadfile --no-loadscope-reorder
	@command -v pdflatex >/dev/null 2>&1 || echo "== note: LaTeX compilation tests were skipped (no pdflatex): sudo apt-get install texlive-latex-base for the full run"

## make check: the quick tier for day-to-day work (everything not marked slow)
check: $(STAMP)
	$(PY) -m pytest -q -m "not slow"

## make mutants: apply the deliberate mistakes of shimmy_sym/**/mutants.toml to a copy, each must fail a behaviour test of the quick tier (tests that read source text are left out; the report names the killing test and its time)
mutants: $(STAMP)
	$(PY) tests/mutants/run_mutants.py --python $(PY) --report mutants-report.md

## make figures: the chapter's figures -> docs/figures/ (PNG, SVG) and the gallery docs/figures.md
figures: $(STAMP)
	MPLBACKEND=Agg $(PY) -m book.figures --out docs/figures --gallery docs/figures.md
	MPLBACKEND=Agg $(PY) examples/landing_gear_study.py --out docs
	MPLBACKEND=Agg $(PY) examples/modes_gallery.py --out docs

## make docs: the API reference docs/api.md from the docstrings, and the parameter-file key table of docs/user_guide.md
docs: $(STAMP)
	$(PY) -m shimmy_sym._apidoc docs/api.md
	$(PY) -c "from shimmy_sym.units import write_key_table; write_key_table('docs/user_guide.md')"
	$(PY) -c "from shimmy_sym.plotting.style import write_colour_table; write_colour_table('docs/stability_charts.md')"

## make bench: benchmarks, ratios measured against baselines in the same run
bench: $(STAMP)
	$(PY) benchmarks/bench_hurwitz.py
	$(PY) benchmarks/bench_tracing.py
	$(PY) benchmarks/bench_orders.py
	$(PY) benchmarks/bench_delay.py
	$(PY) benchmarks/bench_nonlinear.py
	$(PY) benchmarks/bench_cycles.py
	$(PY) benchmarks/bench_sweep.py
	$(PY) benchmarks/bench_kernel.py
	$(PY) benchmarks/bench_modes.py
	$(PY) benchmarks/bench_app.py
	$(PY) benchmarks/bench_api.py

## make clean-cache: delete the compilation cache ($$SHIMMY_SYM_CACHE, else $$XDG_CACHE_HOME/shimmy_sym, else ~/.cache/shimmy_sym)
clean-cache:
	rm -rf "$${SHIMMY_SYM_CACHE:-$${XDG_CACHE_HOME:-$$HOME/.cache}/shimmy_sym}"
