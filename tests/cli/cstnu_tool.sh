#!/usr/bin/env bash
# tests/cli/cstnu_tool.sh STN: where the CSTNU Tool is present (STN_CSTNU_TOOL: its jar, built
# from its public source; java on PATH), the Tool loads every GraphML file stn writes for the
# STNUs of data/ and for generated ones, and gives stn's verdict. Skipped (77) without it.
set -euo pipefail
stn="$1"
jar="${STN_CSTNU_TOOL:-}"
if [ -z "$jar" ] || ! command -v java >/dev/null; then
  echo "skipped: set STN_CSTNU_TOOL to the CSTNU Tool's jar to run it"
  exit 77
fi
source_dir="$(cd "$(dirname "$0")/../.." && pwd)"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for seed in 1 2 3; do
  for side in --dc --not-dc; do
    "$stn" gen workers -n 100 --seed "$seed" "$side" -o "$scratch/workers-$seed$side.json"
  done
done
failed=0
for network in "$source_dir"/data/stnu/*.json "$source_dir"/data/formats/rovers.stnu "$scratch"/*.json; do
  file="$scratch/$(basename "$network").graphml"
  "$stn" convert --to graphml "$network" -o "$file" 2>/dev/null
  ours="$("$stn" check "$network" | head -1 | cut -d: -f1)"
  theirs="$(java -cp "$jar" it.univr.di.cstnu.algorithms.STNU "$file" 2>&1 || true)"
  case "$theirs" in
    *"is dynamic controllable"*) verdict="dynamically controllable" ;;
    *"is not dynamic controllable"*) verdict="not dynamically controllable" ;;
    *) verdict="refused: $(echo "$theirs" | head -3)" ;;
  esac
  if [ "$verdict" != "$ours" ]; then
    echo "FAIL $(basename "$network"): stn says $ours, the Tool $verdict" >&2
    failed=1
  fi
done
exit "$failed"
