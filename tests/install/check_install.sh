#!/usr/bin/env bash
# `cmake --install` into a fresh prefix; the installed binary, run from elsewhere, lists and runs the scenes it
# was installed with (a scene present only in the prefix proves it does not read the source tree).
# Usage: check_install.sh <build dir>
set -euo pipefail
build=${1:?build dir}
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
test -x "$prefix/bin/cellsim"
test -f "$prefix/share/cellsim/scenes/fresh_cell.toml"
test -f "$prefix/share/cellsim/reference/karunasena2014_sem.csv"
sed 's/^description = .*/description = "present only in the installed prefix"/' \
  "$prefix/share/cellsim/scenes/fresh_cell.toml" > "$prefix/share/cellsim/scenes/installed_only.toml"
cd "$prefix"
env -u CELLSIM_ASSETS bin/cellsim scenes | grep -q '^installed_only .*present only in the installed prefix' \
  || { echo "the installed binary did not list the installed scenes"; exit 1; }
env -u CELLSIM_ASSETS bin/cellsim run --scene installed_only --until 1e-6 --out "$prefix/out" > /dev/null
test -s "$prefix/out/summary.json"
echo "install: the installed binary finds and runs its scenes"
