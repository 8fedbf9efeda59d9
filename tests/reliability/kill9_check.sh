#!/usr/bin/env bash
# kill -9 at a random moment of `cellsim run`, `render` and `sweep`: what is left in --out is either whole and
# consistent, or carries the PARTIAL marker (and even then every file that is there is whole: a manifest line
# only for a whole frame, no half-written CSV under its final name). Then the same command again into the same
# folder: it finishes, whole, without the marker (a sweep resumes its finished states or says it starts over).
#   kill9_check.sh CELLSIM_BINARY SWEEP_SCENE [SEED]
set -u
bin=$1
sweep_scene=$2
RANDOM=${3:-$$}
dir=$(mktemp -d "${TMPDIR:-/tmp}/cellsim_kill9_XXXXXX")
trap 'rm -rf "$dir"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# Every row of a CSV has the header's number of fields.
csv_whole() {
  awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$1" || bad "$1: a row of the wrong width"
}

# Starts the command, kills it after a random delay in [0, max_ms] ms; prints whether it was still running.
kill_at_random() {
  local max_ms=$1; shift
  "$@" > "$dir/log" 2>&1 &
  local pid=$!
  local ms=$(( RANDOM % max_ms ))
  sleep "$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000)))"
  if kill -9 "$pid" 2> /dev/null; then echo "killed after $ms ms"; else echo "had finished before $ms ms"; fi
  wait "$pid" 2> /dev/null
}

check_run() {
  local out=$1
  [ -d "$out" ] || return 0  # killed before it wrote anything: nothing there is consistent
  if [ -e "$out/PARTIAL" ]; then
    for f in timeseries.csv stages.csv summary.json; do [ -e "$out/$f" ] && bad "run: $f of an unfinished run"; done
  else
    for f in timeseries.csv stages.csv summary.json; do [ -s "$out/$f" ] || bad "run: no $f and no PARTIAL"; done
    [ -s "$out/timeseries.csv" ] && csv_whole "$out/timeseries.csv"
    tail -c 2 "$out/summary.json" | grep -q '}' || bad "run: summary.json cut"
  fi
}

check_render() {
  local out=$1 frames listed
  [ -d "$out" ] || return 0
  [ -e "$out/manifest.csv" ] || { [ -e "$out/PARTIAL" ] || bad "render: no manifest and no PARTIAL"; return; }
  csv_whole "$out/manifest.csv"
  listed=$(( $(wc -l < "$out/manifest.csv") - 1 ))
  frames=$(find "$out" -maxdepth 1 -name 'frame_*.png' | wc -l)
  tail -n +2 "$out/manifest.csv" | cut -d, -f1 | while read -r f; do
    [ -s "$out/$f" ] || echo "FAIL: render: manifest lists $f, not on disk"
    head -c 8 "$out/$f" | od -An -tx1 | grep -q '89 50 4e 47' || echo "FAIL: render: $f is not a PNG"
  done | grep FAIL && fail=1
  if [ -e "$out/PARTIAL" ]; then
    [ "$frames" -le $((listed + 1)) ] || bad "render: $frames frames but $listed manifest lines"
  else
    [ "$frames" -eq "$listed" ] || bad "render: finished with $frames frames and $listed manifest lines"
  fi
}

check_sweep() {
  local out=$1
  [ -d "$out" ] || return 0
  if [ ! -e "$out/PARTIAL" ]; then
    for f in figure4.csv fits.csv figure4.gp; do [ -s "$out/$f" ] || bad "sweep: no $f and no PARTIAL"; done
  fi
  for f in "$out"/figure4.csv "$out"/fits.csv "$out"/states/*/stages.csv; do [ -e "$f" ] && csv_whole "$f"; done
}

echo "run: $(kill_at_random 3000 "$bin" run --scene fresh_cell --until 100e-6 --out "$dir/run")"
check_run "$dir/run"
"$bin" run --scene fresh_cell --until 100e-6 --out "$dir/run" > "$dir/log" 2>&1 || bad "run: the rerun failed: $(tail -n 3 "$dir/log")"
[ -e "$dir/run/PARTIAL" ] && bad "run: the finished rerun left PARTIAL"
check_run "$dir/run"

if "$bin" render --help > /dev/null 2>&1; then
  echo "render: $(kill_at_random 4000 "$bin" render --scene fresh_cell --until 200e-6 --every 1e-6 --size 128x128 --out "$dir/render")"
  check_render "$dir/render"
  "$bin" render --scene fresh_cell --until 10e-6 --every 1e-6 --size 128x128 --out "$dir/render" > "$dir/log" 2>&1 ||
    bad "render: the rerun failed: $(tail -n 3 "$dir/log")"
  [ -e "$dir/render/PARTIAL" ] && bad "render: the finished rerun left PARTIAL"
  check_render "$dir/render"
fi

echo "sweep: $(kill_at_random 40000 "$bin" sweep --scene "$sweep_scene" --out "$dir/sweep")"
check_sweep "$dir/sweep"
"$bin" sweep --scene "$sweep_scene" --out "$dir/sweep" > "$dir/log" 2>&1 || bad "sweep: the rerun failed: $(tail -n 3 "$dir/log")"
grep -E "resuming|starting over" "$dir/log" | head -n 1
[ -e "$dir/sweep/PARTIAL" ] && bad "sweep: the finished rerun left PARTIAL"
check_sweep "$dir/sweep"

[ "$fail" -eq 0 ] && echo "kill -9: every folder whole or marked PARTIAL"
exit "$fail"
