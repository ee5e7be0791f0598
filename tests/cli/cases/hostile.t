Hostile and broken input: a clear error or a right answer, never a crash, a hang or a
half-written file.

A timepoint name of 10 MB:

  $ python3 -c 'import sys; n = "x" * 10_000_000; sys.stdout.write("{\"stn\": 1, \"constraints\": [{\"from\": \"%s\", \"to\": \"b\", \"bounds\": [0, 1]}]}" % n)' | stn check
  consistent: 2 timepoints, 1 constraint, 2 arcs

Nesting 100,000 levels deep, under meta and under an unknown key (read iteratively):

  $ python3 -c 'print("{\"stn\": 1, \"meta\": " + "[" * 100000 + "]" * 100000 + "}")' | stn check
  consistent: 0 timepoints, 0 constraints, 0 arcs

  $ python3 -c 'print("{\"stn\": 1, \"deep\": " + "{\"a\": " * 100000 + "1" + "}" * 100000 + "}")' | stn check
  consistent: 0 timepoints, 0 constraints, 0 arcs
  stn: warning: <stdin>:1:12: unknown key "deep" ignored (keep extra data under "meta")

An unknown key in each of 300,000 constraints: one warning, counted (not one per use, and
not a quadratic search for each one's line):

  $ python3 -c 'print("{\"stn\": 1, \"constraints\": [" + ",\n".join("{\"from\": \"a%d\", \"to\": \"a%d\", \"bounds\": [0, 1], \"x\": 1}" % (i, i + 1) for i in range(300000)) + "]}")' | stn check
  consistent: 300001 timepoints, 300000 constraints, 600000 arcs
  stn: warning: <stdin>:1:73: unknown key "x" ignored (keep extra data under "meta"), here and 299999 more times

A truncated file:

  $ head -c 200 data/lecture-abcd.json | stn check
  stn: error: <stdin>:8:26: JSON syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal
  [2]

Duplicate keys, a UTF-8 byte order mark, a name with control characters:

  $ printf '{"stn": 1, "stn": 1}' | stn check
  stn: error: <stdin>:1:12: duplicate key "stn"
  [2]

  $ printf '\xef\xbb\xbf{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [1, 2]}]}' | stn check
  consistent: 2 timepoints, 1 constraint, 2 arcs

  $ printf '{"stn": 1, "constraints": [{"from": "a\\u0007b", "to": "a\\u0007b", "bounds": [1, 2]}]}' | stn check
  inconsistent: 1 bound conflicts: their arcs form a cycle of weight -1 < 0
    constraint  bound  requires              arc               weight  written at
    #0          lower  a\x07b - a\x07b >= 1  a\x07b -> a\x07b  -1      <stdin>:1
  [1]

Names that DIMACS lines cannot hold are refused, not written half-right:

  $ printf '{"stn": 1, "constraints": [{"from": "a\\nb", "to": " c", "bounds": [1, 2]}]}' | stn convert --to dimacs
  stn: error: timepoint "a\x0ab" cannot be written to DIMACS: line breaks or edge blanks
  [2]

Ten million timepoints and no constraints (JSON); in DIMACS, a million, and past 2^20 nodes
a p line must declare at least one arc per four nodes (so that a few bytes cannot ask for
gigabytes):

  $ python3 -c 'print("{\"stn\": 1, \"timepoints\": [" + ", ".join("\"t%d\"" % i for i in range(10000000)) + "]}")' | stn check
  consistent: 10000000 timepoints, 0 constraints, 0 arcs

  $ printf 'p sp 1000000 0\n' | stn check
  consistent: 1000000 timepoints, 0 constraints, 0 arcs

  $ (printf 'p sp 10000000 2500000\n'; yes 'a 1 2 5' | head -n 2500000) | stn check
  consistent: 10000000 timepoints, 2500000 constraints, 2500000 arcs

  $ printf 'p sp 10000000 0\n' | stn check
  stn: error: <stdin>:1:15: the p line declares 10000000 nodes for 0 arcs: past 1048576 nodes, stn wants at least one arc per four nodes
  [2]

Nor can a count of arcs that the file's bytes cannot hold (an arc line takes at least 8):

  $ printf 'p sp 77737717 735777777777\n' | stn check
  stn: error: <stdin>:1:15: the p line declares 77737717 nodes for 735777777777 arcs (a file of 27 bytes holds at most 3): past 1048576 nodes, stn wants at least one arc per four nodes
  [2]

Standard input redirected from a file is mapped like a file, from where the shell left it:

  $ stn check < data/lecture-abcd.json
  consistent: 4 timepoints, 4 constraints, 7 arcs

  $ { read -r first; stn check; } < data/lecture-abcd.json
  stn: error: <stdin>:1:3: unrecognized input: expected STN JSON or HEATlab JSON ('{'), DIMACS ('c', 'p' lines), the CSTNU Tool's plain text ('#') or GraphML, or MIT TPN XML ('<')
  [2]

A network too big for the n x n answer is refused up front, not after minutes of swapping
[int64 ticks]:

  $ printf 'p sp 1000000 0\n' | stn apsp
  stn: error: the 1000000 x 1000000 answer needs 7.3 TiB, more than --max-memory 4G; raise --max-memory to allow it
  [2]

Killed in the middle of writing -o, the old file is intact:

  $ echo old > $SCRATCH/big.json; (stn gen random -n 2000000 -m 30000000 -o $SCRATCH/big.json & pid=$!; sleep 1; kill -9 $pid; wait $pid 2>/dev/null); cat $SCRATCH/big.json
  old

A reader that goes away ends the writer quietly (SIGPIPE, as any Unix filter):

  $ stn gen random -n 100000 -m 1000000 | head -c 10; echo " ${PIPESTATUS[0]}"
  {
    "stn": 141
  stn: note: gen: 999989 constraints of the 1000000 drawn: a pair drawn twice is one constraint, and a timepoint drawn with itself none

Inputs that the fuzzers found slow (p lines declaring tens of millions of nodes in a few
bytes) answer at once:

  $ for f in tests/fuzz/regressions/*; do timeout 10 stn check -q "$f" 2>/dev/null; rc=$?; echo "$(basename "$f") $rc"; done
  dimacs-huge-p-line-1.dimacs 2
  dimacs-huge-p-line-2.dimacs 2
  dimacs-huge-p-line-3.dimacs 2
  dimacs-huge-p-line-4.dimacs 2
  dimacs-huge-p-line-5.dimacs 2
