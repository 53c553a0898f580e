#!/usr/bin/env bash
# Benchmark (issue 6, item 5): the cost of one trajectory under film.model = "surface"
# against the same trajectory under "paper", for the cube and the six irregular shapes,
# released at x0 = 100 um (captured), 250 um and 500 um (grazing: the offsets a critical
# search visits under "surface"; passes or captured after sliding on the film), theta =
# 55.4 deg, adaptive steps. Each time is the best of five runs on one core; ratio is
# surface/paper per trajectory, per_step per time step (the two models can end a release
# differently: captured, or passing the bubble).
#   tools/bench_surface.sh [build-dir]        (default: build)
set -euo pipefail
usage() { sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; }
case "${1:-}" in -h|--help) usage; exit 0 ;; esac
build="${1:-build}"
bench="$build/bench_trajectory"
[[ -x "$bench" ]] || { echo "bench_surface: $bench not found: run tools/build.sh first" >&2; exit 1; }

run_once() {  # shape x0 film -> "wall_s steps"
  "$bench" --no-fixed --x0-um "$2" --shape "$1" --set "film.model=$3" | awk '$2 == "'"$3"'" {print $6, $5}'
}

# Best of five runs per model, the two models alternating, so that both see the same
# machine (on a shared machine single runs vary by tens of percent).
best_pair() {  # shape x0 -> "paper_s paper_steps surface_s surface_steps"
  local bp="" np="" bs="" ns="" w n
  for _ in 1 2 3 4 5; do
    read -r w n < <(run_once "$1" "$2" paper)
    if [[ -z "$bp" ]] || awk "BEGIN{exit !($w < $bp)}"; then bp=$w; np=$n; fi
    read -r w n < <(run_once "$1" "$2" surface)
    if [[ -z "$bs" ]] || awk "BEGIN{exit !($w < $bs)}"; then bs=$w; ns=$n; fi
  done
  echo "$bp $np $bs $ns"
}

printf "%-12s %6s %10s %10s %10s %10s %8s %9s\n" shape x0_um paper_s surface_s paper_steps surf_steps ratio per_step
for shape in cube irregular-a irregular-b irregular-c irregular-d irregular-e irregular-f; do
  for x0 in 100 250 500; do
    read -r wp np ws ns < <(best_pair "$shape" "$x0")
    printf "%-12s %6s %10.3f %10.3f %10s %10s %8.1f %9.1f\n" "$shape" "$x0" "$wp" "$ws" "$np" "$ns" \
      "$(awk "BEGIN{print $ws / $wp}")" "$(awk "BEGIN{print ($ws / $ns) / ($wp / $np)}")"
  done
done
