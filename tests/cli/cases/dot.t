stn dot: every stage of the lecture's network matches its golden file and renders with Graphviz.

  $ for s in input distance apsp minimal schedule; do stn dot --stage $s data/lecture-abcd.json | cmp - tests/cli/golden/lecture-abcd.$s.dot && echo "$s same"; done
  input same
  distance same
  apsp same
  minimal same
  schedule same

  $ for s in input distance apsp minimal schedule; do stn dot --stage $s data/lecture-abcd.json | dot -Tsvg | grep -c '<g id="node'; done
  4
  4
  4
  4
  4

The pipeline of the design, through minimize:

  $ stn minimize data/lecture-abcd.json | stn dot --stage minimal | cmp - tests/cli/golden/lecture-abcd.minimal.dot && echo same
  same

An inconsistent network is drawn with its cycle in red at the input and distance stages:

  $ stn dot data/lecture-abcd-late.json | cmp - tests/cli/golden/lecture-abcd-late.input.dot && echo same
  same

  $ stn dot --stage distance data/lecture-abcd-late.json | cmp - tests/cli/golden/lecture-abcd-late.distance.dot && echo same
  same

  $ stn dot --stage distance data/lecture-abcd-late.json | grep -c 'color=red'
  6

  $ stn dot --stage minimal data/lecture-abcd-late.json
  inconsistent: 3 bounds conflict: their arcs form a cycle of weight -0.5 < 0
    constraint                         bound  requires      arc     weight  written at
    #0 "AB"                            lower  B - A >= 1    B -> A  -1      data/lecture-abcd-late.json:7
    #4 "deadline" (D within 1.5 of A)  upper  D - A <= 1.5  A -> D  1.5     data/lecture-abcd-late.json:11
    #2 "BD"                            lower  D - B >= 1    D -> B  -1      data/lecture-abcd-late.json:9
  [1]

Names that need quoting are quoted by Graphviz itself:

  $ printf '{"stn": 1, "constraints": [{"id": "say \\"hi\\"", "from": "a\\\\b", "to": "x -> y", "bounds": [0, 1]}]}' | stn dot | dot -Tsvg >/dev/null && echo renders
  renders

Drawings of the all-pairs network past --max-nodes are refused:

  $ stn dot --stage apsp --max-nodes 3 data/lecture-abcd.json
  stn: error: the all-pairs drawing of 4 timepoints would be unreadable (more than --max-nodes 3)
  [2]

The same network gives the same bytes, from a file or a pipe (ranks are written in time
order, not in an order that memory decides):

  $ stn compile data/rovers.rmpl > $SCRATCH/r.json; for s in input apsp minimal schedule; do cmp <(stn dot --stage $s $SCRATCH/r.json) <(cat $SCRATCH/r.json | stn dot --stage $s) && echo "$s same"; done
  input same
  apsp same
  minimal same
  schedule same
