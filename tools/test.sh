#!/usr/bin/env bash
# Sets up, builds and runs every test (unit, physics against closed forms, end to end).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
