#!/usr/bin/env bash
# tests/static/empty_root.sh STN: the static stn is one file that needs nothing else. It must be
# statically linked (no interpreter, no shared library), and every command, dot included, must
# run in an empty root directory that holds only the binary and an input file (by chroot, or by
# unshare in a user namespace when not root).
set -euo pipefail
stn="$1"
data="$(dirname "$0")/../../data"
if readelf -l "$stn" | grep -q INTERP || readelf -d "$stn" | grep -q NEEDED; then
  echo "FAIL: $stn is dynamically linked:" >&2
  readelf -d "$stn" | grep NEEDED >&2 || true
  exit 1
fi
root="$(mktemp -d)"
trap 'rm -rf "$root"' EXIT
cp "$stn" "$root/stn"
cp "$data/lecture-abcd.json" "$root/plan.json"
cp "$data/rovers.rmpl" "$root/plan.rmpl"
if [ "$(id -u)" -eq 0 ]; then
  inside=(chroot "$root")
elif unshare -r true 2>/dev/null; then
  inside=(unshare -r chroot "$root")
else
  echo "SKIP: neither root nor user namespaces here: cannot make an empty root" >&2
  exit 77
fi
failed=0
run() {
  local expected="$1"
  shift
  local status=0
  "${inside[@]}" /stn "$@" >"$root/out" 2>"$root/err" || status=$?
  if [ "$status" -ne "$expected" ] || [ ! -s "$root/out" ]; then
    echo "FAIL: stn $* in an empty root: exit $status (expected $expected)" >&2
    cat "$root/err" >&2
    failed=1
  fi
}
run 0 --version
grep -q "libcgraph 2.42.2-7+deb12u1, built in" "$root/out" ||
  { echo "FAIL: --version does not name the libcgraph built in: $(cat "$root/out")" >&2; failed=1; }
run 0 check /plan.json
run 0 apsp /plan.json
run 0 minimize /plan.json
run 0 schedule /plan.json
run 0 dispatch /plan.json
run 0 dot /plan.json
run 0 explain /plan.json A C
run 0 compile /plan.rmpl
run 0 convert --to dimacs /plan.json
run 0 gen random -n 10 -m 20
run 0 help check
exit "$failed"
