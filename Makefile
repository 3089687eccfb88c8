# cruise_planner: set-up and tests. `make test` creates/updates .venv first (make setup).
SHELL := /bin/bash
.DEFAULT_GOAL := test

VENV := .venv
# Extra pytest arguments, e.g. make test PYTEST_ARGS='-k interfaces -x'
PYTEST_ARGS ?=
# Test processes (pytest-xdist); each test module stays in one process (--dist loadscope), so
# a module's fixtures (its ROS domain, its node processes) are made once. 1 = no xdist.
TEST_WORKERS ?= 2
# Runs a command inside the project's environment (scripts/env.sh is the one place for it).
IN_ENV := . scripts/env.sh &&

.PHONY: setup demo test lint bench clean distclean

setup:
	@scripts/setup_env.sh

# The main job: Zagreb-London through the ROS nodes; results in out/demo/.
# Extra demo arguments, e.g. make demo DEMO_ARGS='--sample-interval-s 10'
DEMO_ARGS ?=

demo: setup
	@$(IN_ENV) $(VENV)/bin/cruise-planner demo $(DEMO_ARGS)

test: setup
	@$(IN_ENV) $(VENV)/bin/python -m pytest test $(if $(filter-out 1,$(TEST_WORKERS)),-n $(TEST_WORKERS) --dist loadscope) $(PYTEST_ARGS)

lint: setup
	@$(IN_ENV) $(VENV)/bin/python -m pytest test -m linter $(PYTEST_ARGS)

# Benchmarks (bench/): prints a table, writes out/bench/results.json and the measured table
# of docs/performance.md.
bench: setup
	@$(IN_ENV) $(VENV)/bin/python bench/run_all.py

# Build outputs and caches; keeps .venv (use distclean for a fresh set-up).
clean:
	rm -rf build install log out .pytest_cache .hypothesis .mypy_cache *.egg-info
	find . -name __pycache__ -type d -not -path './$(VENV)/*' -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV)
