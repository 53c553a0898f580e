#!/usr/bin/env bash
# The main job: sets up and builds, then runs the default experiment. Until the paper's
# study lands this is one sphere and one polyhedron trajectory.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
build/bubbledem simulate --shape sphere --x0-um 300 --out out/sphere
build/bubbledem simulate --shape irregular-e --x0-um 300 --out out/irregular-e
echo "results: out/sphere/summary.json, out/irregular-e/summary.json"
