#!/usr/bin/env bash
# The main job: sets up and builds, runs the paper's study (experiments/paper.toml: sphere and
# irregular-a..f x 3 contact angles x 12 postures under the paper, surface and clump film
# models, on all cores; rerunning resumes), and plots
# its Figures 11, 13 and 14. Its times go to out/paper/main_job_timing.txt
# (tools/regenerate_docs.sh --results out/paper copies them into docs/results/paper/).
set -euo pipefail
cd "$(dirname "$0")/.."
# The study needs the command alone: not the tests, the tools or the Python module, nor
# ParaView (the test of VTK output's only need; tools/test.sh installs and builds those).
BUBBLEDEM_NO_PARAVIEW=1 tools/build.sh bubbledem
built=$SECONDS
build/bubbledem study experiments/paper.toml --out out/paper
/usr/bin/python3 tools/plot.py study out/paper
awk -v b="$built" -v t="$SECONDS" -v n="$(nproc)" 'BEGIN {
  printf "main job: build %.1f min, study and plots %.1f min, total %.1f min on %d cores\n",
         b / 60, (t - b) / 60, t / 60, n }' > out/paper/main_job_timing.txt
cat out/paper/main_job_timing.txt
echo "report: out/paper/report.md (figures in out/paper/plots/)"
