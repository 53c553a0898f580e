#!/bin/bash
# Benchmark (issue 4): the whole paper study at 1 and at 2 jobs; wall time, trajectories,
# steps, speed-up, and a check that both runs wrote the same files.
#   tools/bench_study.sh [BUILD_DIR] [STUDY_FILE]
# Defaults: build/ and experiments/paper.toml without its film_models line (the paper's
# study under the paper's film model, 219 cases; the file's second model, "surface", is
# timed per trajectory by tools/bench_surface.sh). Output goes to a temporary directory.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
bin="$build/bubbledem"
[ -x "$bin" ] || { echo "bench_study: no $bin (build first, or give the build directory)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if [ -n "${2:-}" ]; then
  study="$2"
else
  study="$work/paper_model.toml"
  grep -v '^film_models' "$here/experiments/paper.toml" > "$study"
fi

declare -A wall
for jobs in 1 2; do
  out="$work/jobs$jobs"
  start=$(date +%s.%N)
  line=$("$bin" study "$study" --out "$out" --jobs "$jobs" 2>/dev/null | head -1)
  end=$(date +%s.%N)
  wall[$jobs]=$(awk "BEGIN{print $end - $start}")
  traj=$(echo "$line" | sed -E 's/.* ([0-9]+) trajectories.*/\1/')
  steps=$(echo "$line" | sed -E 's/.* ([0-9]+) steps.*/\1/')
  printf "jobs %d: wall %7.2f s, %s trajectories, %s steps\n" "$jobs" "${wall[$jobs]}" "$traj" "$steps"
done
printf "speed-up with 2 jobs: %.2fx\n" "$(awk "BEGIN{print ${wall[1]} / ${wall[2]}}")"
for f in study.csv summary.csv report.md study.json; do
  cmp -s "$work/jobs1/$f" "$work/jobs2/$f" || { echo "bench_study: $f differs between 1 and 2 jobs" >&2; exit 1; }
done
echo "outputs identical for 1 and 2 jobs"
