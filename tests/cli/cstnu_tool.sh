#!/usr/bin/env bash
# tests/cli/cstnu_tool.sh STN: where the CSTNU Tool is present (STN_CSTNU_TOOL: its jar or class
# path, built from its public source, e.g. by bench/cstnu_tool/build.sh; STN_CSTNU_JAVA: its
# java, else the one on PATH), the Tool loads every GraphML file stn writes for the STNUs of
# data/ and for generated ones, and gives stn's verdict. Skipped (77) without it.
set -euo pipefail
stn="$1"
jar="${STN_CSTNU_TOOL:-}"
java="${STN_CSTNU_JAVA:-java}"
if [ -z "$jar" ] || ! command -v "$java" >/dev/null; then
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
# And bench/hard_stnu.py's family, small, on both sides of the boundary (windows from 3 to 283
# wide): chains of links among them (seed 14 has one that breaks a requirement), which the
# Tool's RUL2021 misjudged as stn wrote them before.
for seed in $(seq 1 40); do
  python3 "$source_dir/bench/hard_stnu.py" 30 5 120 $((seed % 8 * 40 + 3)) "$seed" >"$scratch/hard-$seed.json"
done
failed=0
for network in "$source_dir"/data/stnu/*.json "$source_dir"/data/formats/rovers.stnu "$scratch"/*.json; do
  file="$scratch/$(basename "$network").graphml"
  "$stn" convert --to graphml "$network" -o "$file" 2>/dev/null
  ours="$("$stn" check "$network" | head -1 | cut -d: -f1 || true)"  # exit 1: not controllable
  theirs="$("$java" -cp "$jar" it.univr.di.cstnu.algorithms.STNU "$file" 2>&1 || true)"
  case "$theirs" in
    *"is dynamic controllable"*) verdict="dynamically controllable" ;;
    *"is NOT dynamic controllable"*) verdict="not dynamically controllable" ;;
    *) verdict="refused: $(echo "$theirs" | head -3)" ;;
  esac
  if [ "$verdict" != "$ours" ]; then
    echo "FAIL $(basename "$network"): stn says $ours, the Tool $verdict" >&2
    failed=1
  fi
done
exit "$failed"
