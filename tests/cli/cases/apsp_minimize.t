stn apsp and stn minimize on the lecture's network (data/lecture-abcd.json). B, C and D are
rigid: C is the earliest of them, so the chain runs C -> B -> D and A attaches to C.

The table is the lecture's (data/lecture-abcd.apsp.txt):

  $ stn apsp --format table data/lecture-abcd.json
      A   B   C   D
  A   0   10  9   11
  B   -1  0   -1  1
  C   0   1   0   2
  D   -2  -1  -2  0

  $ stn apsp --format table data/lecture-abcd.json | diff - <(grep -v '^#' data/lecture-abcd.apsp.txt | tr '\t' ' ' | sed 's/  */  /g; s/^ *//') >/dev/null || echo "(spacing differs only)"
  (spacing differs only)

  $ stn apsp --algorithm floyd-warshall data/lecture-abcd.json
  {
    "stn": 1,
    "name": "lecture-abcd",
    "origin": "A",
    "timepoints": ["A", "B", "C", "D"],
    "constraints": [
      {"id": "AB", "from": "A", "to": "B", "bounds": [1, 10]},
      {"id": "AC", "from": "A", "to": "C", "bounds": [0, 9]},
      {"from": "A", "to": "D", "bounds": [2, 11]},
      {"id": "CB", "from": "C", "to": "B", "bounds": [1, 1]},
      {"id": "BD", "from": "B", "to": "D", "bounds": [1, 1]},
      {"from": "C", "to": "D", "bounds": [2, 2]}
    ]
  }

  $ stn apsp --algorithm johnson data/lecture-abcd.json | stn apsp --format table
      A   B   C   D
  A   0   10  9   11
  B   -1  0   -1  1
  C   0   1   0   2
  D   -2  -1  -2  0

The minimal dispatchable network: three constraints, A -> C [0, 9] and the rigid chain.

  $ stn minimize data/lecture-abcd.json
  {
    "stn": 1,
    "name": "lecture-abcd",
    "origin": "A",
    "form": "dispatchable",
    "timepoints": ["A", "B", "C", "D"],
    "constraints": [
      {"id": "AC", "from": "A", "to": "C", "bounds": [0, 9]},
      {"id": "CB", "from": "C", "to": "B", "bounds": [1, 1]},
      {"id": "BD", "from": "B", "to": "D", "bounds": [1, 1]}
    ]
  }

  $ stn minimize --algorithm filter data/lecture-abcd.json | cmp - <(stn minimize data/lecture-abcd.json) && echo same
  same

Equivalent to the input: the same all-pairs network.

  $ cmp <(stn minimize data/lecture-abcd.json | stn apsp --format table) <(stn apsp --format table data/lecture-abcd.json) && echo equivalent
  equivalent

Deterministic, and idempotent.

  $ stn minimize data/lecture-abcd.json | stn minimize | cmp - <(stn minimize data/lecture-abcd.json) && echo idempotent
  idempotent

Two rigid components, from the CSTNU Tool's tests.

  $ stn minimize data/literature/cstnu_twoRigidComponentsSTN.json
  {
    "stn": 1,
    "name": "twoRigidComponentsSTN",
    "form": "dispatchable",
    "timepoints": ["n1", "n6", "n7", "n9", "n2", "n4", "n5", "n3"],
    "constraints": [
      {"from": "n1", "to": "n9", "bounds": [null, -8]},
      {"id": "e2", "from": "n1", "to": "n2", "bounds": [-1, 1]},
      {"from": "n1", "to": "n4", "bounds": [null, 0]},
      {"id": "e0", "from": "n1", "to": "n3", "bounds": [-1, 1]},
      {"id": "e8", "from": "n6", "to": "n7", "bounds": [-4, -4]},
      {"id": "e10", "from": "n9", "to": "n7", "bounds": [4, 4]},
      {"id": "e4", "from": "n2", "to": "n4", "bounds": [null, -1]},
      {"from": "n4", "to": "n9", "bounds": [null, -8]},
      {"id": "e5", "from": "n4", "to": "n5", "bounds": [1, 1]},
      {"id": "e12", "from": "n3", "to": "n9", "bounds": [null, -7]}
    ]
  }

Inconsistent input: exit 1 with check's evidence, and -o is left alone.

  $ stn apsp data/lecture-abcd-late.json
  inconsistent: 3 bounds conflict: their arcs form a cycle of weight -0.5 < 0
    constraint                         bound  requires      arc     weight  written at
    #0 "AB"                            lower  B - A >= 1    B -> A  -1      data/lecture-abcd-late.json:7
    #4 "deadline" (D within 1.5 of A)  upper  D - A <= 1.5  A -> D  1.5     data/lecture-abcd-late.json:11
    #2 "BD"                            lower  D - B >= 1    D -> B  -1      data/lecture-abcd-late.json:9
  [1]

  $ echo keep > $SCRATCH/m.json; stn minimize data/lecture-abcd-late.json -o $SCRATCH/m.json 2>/dev/null; cat $SCRATCH/m.json
  keep

An n x n answer above --max-memory is refused before any work [int64 ticks] (cells of 128-bit
ticks take twice this):

  $ stn gen random -n 30000 -m 10 | stn apsp
  stn: error: the 30000 x 30000 answer needs 6.7 GiB, more than --max-memory 4G; raise --max-memory to allow it
  [2]

Cells of int64 ticks take 8 bytes [int64 ticks]:

  $ stn apsp --max-memory 100 data/lecture-abcd.json
  stn: error: the 4 x 4 answer needs 128 bytes, more than --max-memory 100; raise --max-memory to allow it
  [2]

  $ stn apsp --max-memory lots data/lecture-abcd.json
  stn: error: --max-memory: expected a size such as 512M or 4G, got "lots"
  [2]
