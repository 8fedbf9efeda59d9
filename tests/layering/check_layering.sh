#!/usr/bin/env bash
# The engine's layers include only downwards (docs/architecture.md):
#   core <- effects <- scene <- step <- run <- output <- study, and engine/snapshot.hpp includes no engine header;
# the renderer sees the engine only through engine/snapshot.hpp; the engine never includes render/ or app/.
# Prints every #include that breaks a rule and exits 1 if there is one. Usage: check_layering.sh <source root>
set -u
root=${1:?source root}
cd "$root" || exit 2
order=(core effects scene step run output study)
rank() { local i; for i in "${!order[@]}"; do [ "${order[$i]}" = "$1" ] && { echo "$i"; return; }; done; echo -1; }
bad=0
report() { echo "layering: $1:$2 includes \"$3\" ($4)"; bad=1; }
while IFS=: read -r file line text; do
  inc=$(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' <<<"$text")
  [ -n "$inc" ] || continue
  case "$file" in
    engine/snapshot.hpp)
      case "$inc" in engine/*|render/*|app/*) report "$file" "$line" "$inc" "the snapshot stands alone";; esac ;;
    engine/*/*)
      layer=${file#engine/}; layer=${layer%%/*}; from=$(rank "$layer")
      [ "$from" -ge 0 ] || { report "$file" "$line" "$inc" "engine/$layer is not a layer"; continue; }
      case "$inc" in
        render/*|app/*) report "$file" "$line" "$inc" "the engine knows nothing of the renderer or the app" ;;
        engine/snapshot.hpp) ;;
        engine/*/*)
          to=${inc#engine/}; to=${to%%/*}; r=$(rank "$to")
          if [ "$r" -lt 0 ]; then report "$file" "$line" "$inc" "engine/$to is not a layer"
          elif [ "$r" -gt "$from" ]; then report "$file" "$line" "$inc" "engine/$layer must not include the layer above it, engine/$to"; fi ;;
        engine/*) report "$file" "$line" "$inc" "no such engine header outside a layer" ;;
      esac ;;
    engine/*) report "$file" 0 "-" "engine sources belong in a layer folder" ;;
    render/*)
      case "$inc" in
        engine/snapshot.hpp|render/*) ;;
        engine/*|app/*) report "$file" "$line" "$inc" "the renderer sees only engine/snapshot.hpp" ;;
      esac ;;
  esac
done < <(grep -rn --include='*.hpp' --include='*.cpp' -E '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' engine render)
# Every engine source sits in a layer folder (or is the snapshot header).
while read -r f; do
  case "$f" in engine/snapshot.hpp) ;; engine/*/*) ;; *) report "$f" 0 "-" "engine sources belong in a layer folder";; esac
done < <(find engine -name '*.[ch]pp' | sort)
[ "$bad" -eq 0 ] && echo "layering: every include points downwards"
exit "$bad"
