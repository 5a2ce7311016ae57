#!/usr/bin/env bash
# Builds Recto from scratch (after installing its Debian packages) and runs the whole default
# test suite. Slow end-to-end checks carry the ctest label "slow" and run with
# `ctest --preset slow`; this script leaves them out.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset ci
cmake --build --preset ci
ctest --preset ci
