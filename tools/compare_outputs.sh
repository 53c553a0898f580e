#!/usr/bin/env bash
# Byte-for-byte comparison of two builds' outputs (for refactors that must not change results):
# the README's worked example and a few simulate runs (both film models, a polyhedron, VTK),
# a critical search, a capture map, the paper's study under the paper model, the film_models
# study (with --full) and a render, run by each binary into its own directory; every file is
# compared with cmp, except the wall-time line of summary.json (measured, not computed), the
# order of a journal's lines and their "at" times (when the jobs finished), and shape.json's
# mesh paths (each binary reads the meshes of its own tree).
#   tools/compare_outputs.sh [--full] BASE_BINARY NEW_BINARY [WORK_DIR]
# Exit 0 when every file is identical; lists the files that differ otherwise. With
# REUSE_BASE=1 and WORK_DIR/base from an earlier comparison, the base runs are not repeated;
# with STUDY=FILE that study (e.g. tests/data/small_study.toml) replaces the paper's, for time.
set -euo pipefail
usage() { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; }
full=0
case "${1:-}" in
  -h|--help) usage; exit 0 ;;
  --full) full=1; shift ;;
esac
[ $# -ge 2 ] || { usage >&2; exit 2; }
base="$(realpath "$1")"; new="$(realpath "$2")"
for b in "$base" "$new"; do [ -x "$b" ] || { echo "compare_outputs: $b is not an executable" >&2; exit 2; }; done
here="$(cd "$(dirname "$0")/.." && pwd)"
work="${3:-$(mktemp -d)}"
mkdir -p "$work"
paper_model="$work/paper_model.toml"
grep -v '^film_models' "${STUDY:-$here/experiments/paper.toml}" > "$paper_model"

run_all() {  # BINARY OUT
  local bin="$1" out="$2"
  rm -rf "$out"; mkdir -p "$out"
  "$bin" simulate --shape irregular-e --x0-um 250 --out "$out/example" > /dev/null
  "$bin" simulate --out "$out/sphere" > /dev/null
  "$bin" simulate --shape irregular-a --x0-um 100 --set 'film.model="surface"' --vtk \
    --out "$out/surface_a" > /dev/null
  "$bin" simulate --shape cube --theta-deg 85.7 --posture 3 --x0-um 150 --out "$out/cube" > /dev/null
  "$bin" simulate --shape irregular-c --collision-angle-deg 30 --out "$out/angle" > /dev/null
  "$bin" critical --shape irregular-b --posture 3 --out "$out/critical" > /dev/null
  "$bin" capture-map --shape irregular-d --azimuths 3 --set critical.tolerance_um=2 \
    --out "$out/capture_map" > /dev/null
  "$bin" shape irregular-a irregular-f --json > "$out/shape.json"
  "$bin" config --defaults > "$out/defaults.txt"
  "$bin" study "$paper_model" --out "$out/paper_model" --jobs 2 > /dev/null 2>&1
  if [ "$full" = 1 ]; then
    "$bin" study "$here/experiments/film_models.toml" --out "$out/film_models" --jobs 2 \
      > /dev/null 2>&1
  fi
  "$bin" render "$out/example" --at C D E --out "$out/render" > /dev/null
}

if [ "${REUSE_BASE:-0}" = 1 ] && [ -d "$work/base" ]; then
  echo "base: $work/base (reused)"
else
  echo "base: $base"; run_all "$base" "$work/base"
fi
echo "new:  $new";  run_all "$new" "$work/new"
status=0
while IFS= read -r -d '' f; do
  rel="${f#"$work/base/"}"
  g="$work/new/$rel"
  if [ ! -f "$g" ]; then echo "missing in new: $rel"; status=1; continue; fi
  if [[ "$rel" == */journal.jsonl ]]; then  # appended in order of completion, "at" the wall clock
    cmp -s <(sed 's/"at":[0-9.e+]*,//' "$f" | sort) <(sed 's/"at":[0-9.e+]*,//' "$g" | sort) ||
      { echo "differs: $rel"; status=1; }
  elif [[ "$rel" == shape.json ]]; then  # "file": the mesh's path in each binary's own tree
    cmp -s <(grep -v '"file"' "$f") <(grep -v '"file"' "$g") || { echo "differs: $rel"; status=1; }
  elif [[ "$rel" == */summary.json ]]; then
    cmp -s <(grep -v '"wall_time_s"' "$f") <(grep -v '"wall_time_s"' "$g") ||
      { echo "differs: $rel"; status=1; }
  else
    cmp -s "$f" "$g" || { echo "differs: $rel"; status=1; }
  fi
done < <(find "$work/base" -type f -print0 | sort -z)
while IFS= read -r -d '' g; do
  rel="${g#"$work/new/"}"
  [ -f "$work/base/$rel" ] || { echo "only in new: $rel"; status=1; }
done < <(find "$work/new" -type f -print0 | sort -z)
files=$(find "$work/base" -type f | wc -l)
[ "$status" = 0 ] && echo "all $files files identical (in $work)"
exit "$status"
