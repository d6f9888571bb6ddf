# hydro-impedance: `make demo` and `make test` create .venv, install, and run.
# torch is installed first, pinned to the CPU wheel (2.13.0), so that the project's
# own range requirement never pulls a multi-GB CUDA build.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
TORCH  := torch==2.13.0
PIP    := pip==26.3.1
# Every version fixed (constraints.txt), so that a registry update cannot change what
# `make test` installs; `make check-latest` sets it empty in a venv of its own.
CONSTRAINTS := -c constraints.txt

.PHONY: all venv test typecheck test-slow demo bench bench-tests train tables lint clean \
	constraints check-latest

all: test

$(STAMP): pyproject.toml constraints.txt requirements-dev.txt
	@echo "==> creating $(VENV) and installing into it (once; the first time takes several minutes of downloads)"
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet $(PIP)
	@echo "==> 1/2: torch 2.13.0, the CPU wheel (pinned, so that no CUDA build is pulled in)"
	$(PY) -m pip install --progress-bar on $(CONSTRAINTS) $(TORCH)
	@echo "==> 2/2: hydro-impedance (editable) with the [clients] extra a user installs, and the development tools (requirements-dev.txt)"
	$(PY) -m pip install --progress-bar on $(CONSTRAINTS) -e ".[clients]" -r requirements-dev.txt
	@echo "==> pygame-ce again, last: morl-baselines' pygame and mo-gymnasium's pygame-ce share one folder"
	$(PY) -m pip install --quiet --force-reinstall --no-deps $(CONSTRAINTS) pygame-ce
	@echo "==> installed: $$($(PY) -c 'import hydro_env, torch; print("hydro_env", hydro_env.__version__, "with torch", torch.__version__)')"
	touch $(STAMP)

venv: $(STAMP)

## Default test run (its measured time beside two CPU-bound jobs, in a fresh clone: docs/speed.md): the type
## check of every package, then the tests in two pytest-xdist workers (a test file per
## worker at a time: module fixtures are built once); slow tests are marked and excluded.
test: typecheck
	$(PY) -m pytest -n 2 --dist loadfile --durations=15

## mypy over the five packages under their installed names (pyproject.toml's package-dir):
## a tree of links in build/typecheck, so that hydro_env.agents, .baselines, .benchmark and .tools resolve.
TYPECHECK := build/typecheck
typecheck: $(STAMP)
	rm -rf $(TYPECHECK)/hydro_env && mkdir -p $(TYPECHECK)/hydro_env
	ln -s $(CURDIR)/hydro_env/*.py $(TYPECHECK)/hydro_env/
	ln -s $(CURDIR)/hydro_env/reference $(TYPECHECK)/hydro_env/reference
	ln -s $(CURDIR)/agents $(TYPECHECK)/hydro_env/agents
	ln -s $(CURDIR)/baselines $(TYPECHECK)/hydro_env/baselines
	ln -s $(CURDIR)/benchmark $(TYPECHECK)/hydro_env/benchmark
	ln -s $(CURDIR)/hydro_tools $(TYPECHECK)/hydro_env/tools
	cd $(TYPECHECK) && $(CURDIR)/$(PY) -m mypy --config-file $(CURDIR)/pyproject.toml hydro_env

## The slow tests only.
test-slow: $(STAMP)
	$(PY) -m pytest -m slow

## The main job: hydro-bench of the whole ladder (EDOBC, fuzzy, best_fixed_paper, best_fixed,
## switching, the two learned tables, the shipped agent, oracle_const) on the paper suite, on
## the test suite and on the shift suite (families outside train); tables printed (with the
## per-scenario dominance on the paper figures), files and Pareto plots under results/demo/;
## then the learned tables in the paper's form with their heat maps; then an MP4 of the
## shipped agent on Fig. 11; then the two-objective fronts of the conditioned scheduler
## (stored by hydro-bench --preferences: configs/fronts_<suite>.yaml) under results/demo/fronts/;
## last, the images the README and docs show are copied from this run into docs/.
BENCH_POLICIES := edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,ppo,oracle_const
demo: $(STAMP)
	$(BIN)/hydro-bench --policies $(BENCH_POLICIES) --suite paper --jobs 2 \
		--out results/demo/paper --overwrite --dominance
	$(BIN)/hydro-bench --policies $(BENCH_POLICIES) --suite test --jobs 2 \
		--out results/demo/test --overwrite
	$(BIN)/hydro-bench --policies $(BENCH_POLICIES) --suite shift --jobs 2 \
		--out results/demo/shift --overwrite
	$(BIN)/hydro-fuzzy show --figure results/demo/fuzzy_tables.png \
		--markdown results/demo/fuzzy_tables.md > /dev/null
	$(PY) -m hydro_env.tools.record --policy ppo --scenario paper_fig11 \
		--out results/demo/ppo_paper_fig11.mp4
	$(PY) -m hydro_env.tools.fronts configs/fronts_test.yaml configs/fronts_shift.yaml \
		--out results/demo/fronts
	@echo "==> the README's and docs' images, from this run"
	cp results/demo/test/pareto.png docs/results_pareto_test.png
	cp results/demo/shift/pareto.png docs/results_pareto_shift.png
	cp results/demo/paper/traces_paper_fig11.png docs/results_traces_fig11.png
	cp results/demo/fronts/fronts_test.png docs/results_fronts_test.png
	cp results/demo/fronts/fronts_shift.png docs/results_fronts_shift.png
	cp results/demo/fuzzy_tables.png docs/fuzzy_tables.png
	@echo "==> the reference runs' table and figures, from their stored results files (no training)"
	$(PY) -m hydro_env.tools.reference_runs report results/reference --out results/demo/reference
	mkdir -p docs/reference
	cp results/demo/reference/table.md docs/reference/table.md
	cp results/demo/reference/readme_table.md docs/reference/readme_table.md
	cp results/demo/reference/curves_validation.png docs/reference/curves_validation.png
	cp results/demo/reference/profile_test.png docs/reference/profile_test.png
	cp results/demo/reference/profile_shift.png docs/reference/profile_shift.png

## Speed benchmarks, each recorded in the results file $(SPEED) with its date and machine,
## then rendered as docs/speed.md (the only place the docs quote speed figures): the first
## use (the README's quickstart cold and warm), the compiled closed loop, the environments against Pendulum-v1, the lane kernel against the scalar one,
## the grid engine on each backend (local processes, Ray), the fuzzy scheduler's three tables,
## PPO's training throughput, the exported scheduler's latency and mpc's compute per decision.
SPEED := docs/speed.json
bench: $(STAMP)
	$(PY) -m hydro_env.tools.bench_first_use --results $(SPEED)
	$(PY) -m hydro_env.tools.bench_sim --results $(SPEED)
	$(PY) -m hydro_env.tools.bench_env --results $(SPEED)
	$(PY) -m hydro_env.tools.bench_env --compare --results $(SPEED)
	$(PY) -m hydro_env.tools.bench_executor --results $(SPEED)
	$(PY) -m hydro_env.tools.bench_fuzzy --results $(SPEED)
	$(PY) -m hydro_env.tools.bench_fuzzy --table fuzzy_tuned --results $(SPEED)
	$(PY) -m hydro_env.tools.bench_fuzzy --table fuzzy_distilled --results $(SPEED)
	$(PY) -m hydro_env.tools.bench_train --results $(SPEED)
	$(PY) -m hydro_env.tools.bench_export --results $(SPEED)
	$(PY) -m hydro_env.tools.mpc_runs timing --results $(SPEED)
	$(PY) -m hydro_env.tools.speed --results $(SPEED) --out docs/speed.md

## The default test run's wall time, three runs each beside two CPU-bound jobs (a load of about 4),
## recorded in $(SPEED) and docs/speed.md like the benchmarks.
bench-tests: $(STAMP)
	$(PY) -m hydro_env.tools.bench_make --target test --runs 3 --busy 2 --results $(SPEED)
	$(PY) -m hydro_env.tools.speed --results $(SPEED) --out docs/speed.md

## Reproduce the shipped scheduler models/ppo_scheduler.zip: PPO seed $(SHIP_SEED), the checkpoint
## with the best validation cost (about 6 min on 2 cores).
SHIP_SEED := 2
train: $(STAMP)
	$(BIN)/hydro-train --algo ppo --config configs/agents/ppo.yaml --seed $(SHIP_SEED) \
		--n-envs 32 --timesteps 4000000 --out runs/ppo_shipped --overwrite --no-progress
	mkdir -p models
	cp runs/ppo_shipped/best_model.zip models/ppo_scheduler.zip
	cp runs/ppo_shipped/best_model.yaml models/ppo_scheduler.yaml

## Reproduce the learned tables: CMA-ES on the closed-loop cost (configs/fuzzy_tuned.yaml),
## then the shipped agent distilled into a table (configs/fuzzy_distilled.yaml).
tables: $(STAMP)
	$(BIN)/hydro-fuzzy tune --overwrite --no-progress
	$(BIN)/hydro-fuzzy distill --no-progress

## Write constraints.txt anew from what $(VENV) holds (VENV=.venv-latest after a passing
## `make check-latest`: the newest releases become the pins).
constraints: $(STAMP)
	{ sed -n '1,/^# `make check-latest`/p' constraints.txt; \
	  $(PY) -m pip freeze --all --exclude-editable | grep -v '^hydro-impedance\|^pip==' \
	  | sed 's/^torch==2.13.0+cpu$$/torch==2.13.0/'; } > constraints.txt.new
	mv constraints.txt.new constraints.txt

## Drift check, to run on a schedule: the newest releases of every dependency and tool in a
## venv of their own (.venv-latest), a table of what differs from constraints.txt, then the
## type check and the default tests there. A failure here is seen before it breaks `make test`.
check-latest:
	rm -rf .venv-latest
	$(MAKE) --no-print-directory VENV=.venv-latest CONSTRAINTS= PIP=pip venv
	.ci/compare_versions constraints.txt .venv-latest/bin/python
	$(MAKE) --no-print-directory VENV=.venv-latest CONSTRAINTS= test

lint: $(STAMP)
	$(PY) -m ruff check .

clean:
	rm -rf $(VENV) .venv-latest results build *.egg-info
