The formats of other tools, read from the content and written by `convert --to`.

The lecture's network in each format gives the lecture's answer:

  $ for f in data/formats/lecture-abcd.stn data/formats/lecture-abcd.graphml data/lecture-abcd.json; do stn apsp --format table $f; done
      A   B   C   D
  A   0   10  9   11
  B   -1  0   -1  1
  C   0   1   0   2
  D   -2  -1  -2  0
      A   B   C   D
  A   0   10  9   11
  B   -1  0   -1  1
  C   0   1   0   2
  D   -2  -1  -2  0
      A   B   C   D
  A   0   10  9   11
  B   -1  0   -1  1
  C   0   1   0   2
  D   -2  -1  -2  0
  $ stn apsp --format table data/formats/lecture-abcd.heatlab.json
       0    1    2    3    4
  0    0    inf  inf  inf  inf
  1    0    0    10   9    11
  2    -1   -1   0    -1   1
  3    0    0    1    0    2
  4    -2   -2   -1   -2   0

An STNU in plain text, with quoted names holding blanks and the CSTNU Tool's rule for Z:

  $ stn check data/formats/rovers.stnu
  dynamically controllable: 4 timepoints, 1 contingent link, 6 requirement constraints
  $ stn convert data/formats/rovers.stnu 2>/dev/null | jq -c '.constraints[] | select(.contingent)'
  {"from":"drive start","to":"drive end","bounds":[20,40],"contingent":true}
  $ stn convert --edges-only data/formats/rovers.stnu 2>/dev/null | jq '.constraints | length'
  4
  $ stn dispatch --nature latest data/formats/rovers.stnu | tail -1
  41  dock  window [41, 45]

A negative 2-cycle in GraphML: the conflict names the edges' lines.

  $ stn check data/formats/two-cycle.graphml
  inconsistent: 2 bounds conflict: their arcs form a cycle of weight -2 < 0
    constraint  bound  requires     arc     weight  written at
    #0          upper  B - A <= 3   A -> B  3       data/formats/two-cycle.graphml:12
    #1          upper  A - B <= -5  B -> A  -5      data/formats/two-cycle.graphml:15
  [1]
  $ stn check --format json data/formats/two-cycle.graphml | jq -c '[.negative_cycle.arcs[].line]'
  [12,15]

Doubles with 17 digits in HEATlab JSON, exact, with its root 0 and `Infinity`:

  $ stn convert data/formats/doubles.heatlab.json 2>/dev/null
  {
    "stn": 1,
    "origin": "0",
    "timepoints": ["0", "1", "2", "3"],
    "constraints": [
      {"from": "0", "to": "1", "bounds": [0, null]},
      {"from": "0", "to": "2", "bounds": [0, null]},
      {"from": "0", "to": "3", "bounds": [0, null]},
      {"from": "1", "to": "2", "bounds": [0.26666666666666666, 1.3121398351128444], "contingent": true},
      {"from": "2", "to": "3", "bounds": [0, 2.0000000000000004]},
      {"from": "1", "to": "3", "bounds": [1.5, null]}
    ]
  }
  $ stn schedule data/formats/doubles.heatlab.json 2>/dev/null
  timepoint  time                 window
  0          0                    [0, 0]
  1          0                    [0, ∞)
  2          0.26666666666666666  [0.26666666666666666, ∞)
  3          1.5                  [1.5, ∞)

Every writer, and back: the same answer, and what a format cannot hold is said on stderr.

  $ for to in json dimacs plain graphml heatlab; do stn convert --to $to data/lecture-abcd-late.json | stn check --quiet -; echo "$to: $?"; done
  json: 1
  dimacs: 1
  plain: 1
  graphml: 1
  heatlab: 1
  stn: note: dimacs: not written (the format cannot hold it): the ids of 5 constraints
  stn: note: dimacs: not written (the format cannot hold it): the labels of 1 constraint
  stn: note: plain: not written (the format cannot hold it): the ids of 5 constraints
  stn: note: plain: not written (the format cannot hold it): the labels of 1 constraint
  stn: note: plain: not written (the format cannot hold it): the network's name
  stn: note: plain: not written (the format cannot hold it): the scale: bounds are written as integer ticks of 10^-1 units (the format holds integers)
  stn: note: plain: not written (the format cannot hold it): the origin "A" (the format's origin is a timepoint named Z)
  stn: note: graphml: not written (the format cannot hold it): the ids of 5 constraints
  stn: note: graphml: not written (the format cannot hold it): the labels of 1 constraint
  stn: note: graphml: not written (the format cannot hold it): the scale: bounds are written as integer ticks of 10^-1 units (the format holds integers)
  stn: note: graphml: not written (the format cannot hold it): the origin "A" (the format's origin is a timepoint named Z)
  stn: note: heatlab: not written (the format cannot hold it): the ids of 5 constraints
  stn: note: heatlab: not written (the format cannot hold it): the labels of 1 constraint
  stn: note: heatlab: not written (the format cannot hold it): the network's name
  stn: note: heatlab: not written (the format cannot hold it): the timepoint names (HEATlab numbers its nodes from 1, in order, the origin is its root 0)
  $ stn convert --to graphml data/formats/rovers.stnu | stn convert --to plain --edges-only | stn convert --edges-only 2>&1 | grep -c contingent
  1
  stn: note: plain: read back as the CSTNU Tool reads it, 3 timepoints are put at or after Z, which this network does not say (read it back with --edges-only to keep the network as it is)
  $ stn convert --to plain data/store.plan.json
  stn: error: data/store.plan.json:7:3: this is a plan ("activities"): compile it first with `stn compile`
  [2]

Forced with --from, and the mistakes people make:

  $ stn check --from plain data/lecture-abcd.json
  stn: error: data/lecture-abcd.json:1:1: expected a "# KIND OF NETWORK" section first
  [2]
  $ printf '# KIND OF NETWORK\nSTN\n# Num Time-Points\n2\n# Time-Point Names\nA B\n# Ordinary Edges\nA 1 C\n' | stn check
  stn: error: <stdin>:8:5: timepoint "C" is not declared
  [2]
  $ printf '<graphml><graph><node id="a"/><edge source="a" target="a"/></graph></graphml>' | stn check
  stn: error: <stdin>:1:32: edge a -> a has no Value
  [2]
  $ printf '{"constraints": [{"from": "a", "to": "b", "bounds": [1, 5], "contingent": true}, {"from": "c", "to": "b", "bounds": [1, 5], "contingent": true}]}' | stn check
  stn: error: <stdin>:1:82: timepoint "b" ends two contingent links, #0 (a -> b) and #1 (c -> b): nature cannot choose it twice
  [2]
  $ printf '{"constraints": [{"from": "a", "to": "b", "bounds": [1, null], "contingent": true}]}' | stn check
  stn: error: <stdin>:1:18: contingent link "a" -> "b": a link has two finite bounds 0 <= l <= u, not [1, ∞)
  [2]

MIT TPN XML: episodes are constraints (their dispatch a label), an uncertain duration is a
contingent link, the start event the origin:

  $ stn schedule data/formats/drive.tpn 2>/dev/null
  timepoint  time  window
  start      0     [0, 0]
  arrived    20    [20, 40]
  charging   40    [20, 55]
  charged    45    [25, 60]
  $ stn convert data/formats/drive.tpn 2>/dev/null | jq -c '.constraints[]'
  {"id":"drive","from":"start","to":"arrived","bounds":[20,40],"contingent":true}
  {"id":"wait","from":"arrived","to":"charging","bounds":[0,null]}
  {"id":"deadline","from":"start","to":"charged","bounds":[null,60]}
  {"id":"charge","from":"charging","to":"charged","bounds":[5,10],"label":"(charge rover1)"}
  $ stn convert --to tpn data/formats/drive.tpn 2>/dev/null | stn convert --to graphml | stn convert --to tpn | stn schedule 2>/dev/null
  timepoint  time  window
  start      0     [0, ∞)
  arrived    20    [20, ∞)
  charging   40    [20, ∞)
  charged    45    [25, ∞)
  stn: note: graphml: not written (the format cannot hold it): the ids of 4 constraints
  stn: note: graphml: not written (the format cannot hold it): the labels of 1 constraint
  stn: note: graphml: not written (the format cannot hold it): the origin "start" (the format's origin is a timepoint named Z)
  stn: note: tpn: written with ids that the network does not have (TPN requires one): 5 constraints

Every literature network gives the same answer through every writer and back (the CSTNU
formats read back with --edges-only, as the network does not say that all is after Z):

  $ for f in data/literature/*.json; do a=$(stn check --quiet $f; echo $?); for to in dimacs plain graphml heatlab tpn; do b=$(stn convert --to $to $f 2>/dev/null | stn check --quiet --edges-only - 2>/dev/null; echo $?); [ "$a" = "$b" ] || echo "$f as $to: $a, then $b"; done; done; echo compared
  compared
  $ stn convert --to plain data/literature/cstnu_testGraphML.json 2>&1 >/dev/null | grep 'read back'
  stn: note: plain: read back as the CSTNU Tool reads it, 7 timepoints are put at or after Z, which this network does not say (read it back with --edges-only to keep the network as it is)
