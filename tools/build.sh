#!/usr/bin/env bash
# Installs the Debian packages bubbledem needs (if missing) and builds it in build/.
#   tools/build.sh              every target: the library, bubbledem, the tools, the tests and
#                               the Python module (what tools/test.sh runs)
#   tools/build.sh TARGET...    only those targets and what they need (tools/main_job.sh
#                               builds `bubbledem` alone)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
if [ $# -gt 0 ]; then
  cmake --build build -j"$(nproc)" --target "$@"
else
  cmake --build build -j"$(nproc)"
fi
