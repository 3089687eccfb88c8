#!/usr/bin/env bash
# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
#
# Create or update the project's environment in .venv/ (called by `make setup`):
#   1. a CPython 3.11 venv in .venv/
#   2. every Python dependency from requirements.txt (all pinned), then `pip check`
#   3. the CMake path fix for the ROS wheels, inside the venv only (scripts/fix_cmake_paths.py)
#   4. msg_schemas/ (package cruise_planner_msgs) built with plain cmake in build/ and installed
#      into the venv
#   5. `pip install -e .` (no dependency resolution) so the console scripts exist, and links to
#      setup.py's data_files in .venv/share (scripts/install_data_files.py)
#   6. `cruise-planner warm-up`: every kernel compiled into numba's cache, once per version of
#      the physics sources (the cache folder is keyed on their hash)
# Each step is skipped when a stamp in .venv/.setup/ matches the hash of its inputs, so a rerun
# with nothing changed takes well under a second. Safe to run concurrently (it takes a lock).
#
# Environment: PYTHON (interpreter to create the venv with, default python3.11),
# SETUP_VERBOSE=1 (show pip and cmake output instead of logging it to build/setup/).

set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv"
STAMPS="$VENV/.setup"
LOGS="$ROOT/build/setup"
MSG_BUILD="$ROOT/build/cruise_planner_msgs"
PYTHON="${PYTHON:-python3.11}"
START_S=$SECONDS

say() { printf 'setup: %s\n' "$*"; }
STEP_S=$SECONDS
step() { STEP_S=$SECONDS; say "$*"; }
step_done() { say "  done in $((SECONDS - STEP_S)) s"; }
die() { printf 'setup: ERROR: %s\n' "$*" >&2; exit 1; }

# Run a command, its output going to a log file (or the terminal with SETUP_VERBOSE=1);
# on failure show the end of the log.
run_logged() {
    local log="$LOGS/$1.log"
    shift
    if [ "${SETUP_VERBOSE:-0}" = 1 ]; then
        "$@"
        return
    fi
    if ! "$@" >"$log" 2>&1; then
        tail -n 40 "$log" >&2
        die "'$*' failed; full log: $log"
    fi
}

# Hash of files' names and contents (paths relative to ROOT; missing ones are skipped).
hash_files() {
    (cd "$ROOT" && for p in "$@"; do
        [ -e "$p" ] || continue
        find "$p" -type f ! -name '*.pyc' ! -path '*/__pycache__/*' -print
    done | LC_ALL=C sort | while IFS= read -r f; do
        printf '%s\n' "$f"
        sha256sum <"$f"
    done) | sha256sum | cut -d' ' -f1
}

stamp_ok() { [ -f "$STAMPS/$1" ] && [ "$(cat "$STAMPS/$1")" = "$2" ]; }
stamp_set() { printf '%s\n' "$2" >"$STAMPS/$1"; }

mkdir -p "$LOGS"
command -v flock >/dev/null || die "flock not found (Debian package util-linux)"
exec 9>"$LOGS/.lock"
if ! flock -n 9; then
    say "waiting for another setup run to finish"
    flock 9
fi

# 1. The venv.
venv_python_ok() {
    [ -x "$VENV/bin/python" ] &&
        "$VENV/bin/python" -S -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' 2>/dev/null
}
if ! venv_python_ok; then
    command -v "$PYTHON" >/dev/null || die "$PYTHON not found (need CPython 3.11)"
    "$PYTHON" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' ||
        die "$PYTHON is not CPython 3.11"
    step "creating .venv with $("$PYTHON" --version 2>&1)"
    rm -rf "$VENV"
    "$PYTHON" -m venv "$VENV" || die "venv creation failed (Debian: apt-get install python3.11-venv)"
    step_done
fi
mkdir -p "$STAMPS"
PY_ID="$("$VENV/bin/python" -S -c 'import sys; print(sys.version)')"

# Everything below runs with the venv's tools first on PATH.
export PATH="$VENV/bin:$PATH"
export VIRTUAL_ENV="$VENV"
# ament_cmake finds the rosidl generators and typesupports through the ament index: in
# AMENT_PREFIX_PATH, else only in CMAKE_INSTALL_PREFIX.
export AMENT_PREFIX_PATH="$VENV" CMAKE_PREFIX_PATH="$VENV"
export PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_INPUT=1

# 2 and 3. Requirements and the CMake path fix.
REQ_HASH="$(printf '%s\n%s\n' "$PY_ID" "$(hash_files requirements.txt scripts/fix_cmake_paths.py)" |
    sha256sum | cut -d' ' -f1)"
if ! stamp_ok requirements "$REQ_HASH"; then
    step "installing requirements.txt into .venv (30-60 s on a fresh machine)"
    rm -f "$STAMPS/requirements"
    run_logged pip "$VENV/bin/python" -m pip install -r "$ROOT/requirements.txt"
    run_logged pip-check "$VENV/bin/python" -m pip check
    run_logged fix-cmake "$VENV/bin/python" "$ROOT/scripts/fix_cmake_paths.py"
    stamp_set requirements "$REQ_HASH"
    step_done
fi

# 4. The interface package, built against and installed into the venv.
MSG_CMAKE_ARGS=(
    -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH="$VENV"
    -DCMAKE_INSTALL_PREFIX="$VENV"
    -DPython3_EXECUTABLE="$VENV/bin/python"
    -DBUILD_TESTING=OFF
)
MSG_HASH="$(printf '%s\n%s\n%s\n' "$REQ_HASH" "${MSG_CMAKE_ARGS[*]}" "$(hash_files msg_schemas)" |
    sha256sum | cut -d' ' -f1)"
if ! stamp_ok msgs "$MSG_HASH"; then
    step "building msg_schemas/ (cruise_planner_msgs) with cmake (30-80 s)"
    rm -f "$STAMPS/msgs"
    # Build first and install at the end, so the venv's copy is replaced in one quick step
    # (others may be running tests from this venv meanwhile).
    rm -rf "$MSG_BUILD"
    run_logged msgs-configure cmake -S "$ROOT/msg_schemas" -B "$MSG_BUILD" "${MSG_CMAKE_ARGS[@]}"
    run_logged msgs-build cmake --build "$MSG_BUILD" -j "$(nproc)"
    run_logged msgs-install cmake --install "$MSG_BUILD"
    # Remove files the previous build installed and this one did not (a deleted interface).
    if [ -f "$STAMPS/msgs.manifest" ]; then
        LC_ALL=C sort -u "$MSG_BUILD/install_manifest.txt" >"$MSG_BUILD/manifest.new"
        LC_ALL=C sort -u "$STAMPS/msgs.manifest" | LC_ALL=C comm -23 - "$MSG_BUILD/manifest.new" |
            while IFS= read -r f; do
                case "$f" in "$VENV"/*) rm -f -- "$f" ;; esac
            done
    fi
    cp "$MSG_BUILD/install_manifest.txt" "$STAMPS/msgs.manifest"
    stamp_set msgs "$MSG_HASH"
    step_done
fi

# 5. This package, editable (PEP 660, so console scripts land in .venv/bin). setuptools'
# editable mode skips data_files, so scripts/install_data_files.py links them into .venv/share
# (package.xml, config/, launch/, the ament index marker); which files exist is in the stamp.
PKG_HASH="$(printf '%s\n%s\n' "$REQ_HASH" \
    "$(hash_files setup.py setup.cfg package.xml resource config launch \
        scripts/install_data_files.py)" |
    sha256sum | cut -d' ' -f1)"
if ! stamp_ok package "$PKG_HASH"; then
    step "installing cruise_planner into .venv (pip install -e . --no-deps, data files linked)"
    rm -f "$STAMPS/package"
    run_logged pip-editable "$VENV/bin/python" -m pip install --no-deps --no-build-isolation \
        --use-pep517 -e "$ROOT"
    run_logged data-files "$VENV/bin/python" "$ROOT/scripts/install_data_files.py" "$ROOT"
    stamp_set package "$PKG_HASH"
    step_done
fi

# 6. The compiled kernels, into numba's cache (a folder keyed on the physics sources, see
# cruise_planner/physics/kernel_cache.py): once per version of the physics, so that no node,
# test or benchmark compiles them cold.
read -r KERNEL_STATE KERNEL_DIR < <("$VENV/bin/python" -S "$ROOT/cruise_planner/physics/kernel_cache.py")
if [ "$KERNEL_STATE" != warm ]; then
    step "compiling the planner's kernels into numba's cache $KERNEL_DIR (1-3 min, once per version of the physics)"
    run_logged warm-up "$VENV/bin/cruise-planner" warm-up
    step_done
fi

say "ready in $((SECONDS - START_S)) s: .venv ($("$VENV/bin/python" -S --version)); run commands after '. scripts/env.sh'"
