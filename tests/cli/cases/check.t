stn check: verdicts, exit statuses and the conflict certificate.

The lecture's network is consistent; --witness gives a schedule from the potentials.

  $ stn check data/lecture-abcd.json
  consistent: 4 timepoints, 4 constraints, 7 arcs

  $ stn check --witness data/lecture-abcd.json
  consistent: 4 timepoints, 4 constraints, 7 arcs
  a schedule that satisfies every constraint:
    timepoint  time
    A          0
    B          1
    C          0
    D          2

  $ stn check --format json --witness data/lecture-abcd.json
  {"consistent": true, "timepoints": 4, "constraints": 4, "arcs": 7, "schedule": {"A": 0, "B": 1, "C": 0, "D": 2}}

A deadline that the rigid chain cannot meet: the conflicting constraints, with their sum.

  $ stn check data/lecture-abcd-late.json
  inconsistent: 3 bounds conflict: their arcs form a cycle of weight -0.5 < 0
    constraint                         bound  requires      arc     weight  written at
    #0 "AB"                            lower  B - A >= 1    B -> A  -1      data/lecture-abcd-late.json:7
    #4 "deadline" (D within 1.5 of A)  upper  D - A <= 1.5  A -> D  1.5     data/lecture-abcd-late.json:11
    #2 "BD"                            lower  D - B >= 1    D -> B  -1      data/lecture-abcd-late.json:9
  [1]

  $ stn check --format json data/lecture-abcd-late.json
  {"consistent": false, "negative_cycle": {"sum": -0.5, "arcs": [{"from": "B", "to": "A", "weight": -1, "constraint": 0, "id": "AB", "bound": "lower", "line": 7}, {"from": "A", "to": "D", "weight": 1.5, "constraint": 4, "id": "deadline", "bound": "upper", "line": 11}, {"from": "D", "to": "B", "weight": -1, "constraint": 2, "id": "BD", "bound": "lower", "line": 9}]}}
  [1]

  $ stn check -q data/lecture-abcd-late.json
  [1]

Standard input, DIMACS, and a round trip through convert.

  $ stn convert --to dimacs data/lecture-abcd-late.json | stn check -
  inconsistent: 3 bounds conflict: their arcs form a cycle of weight -0.5 < 0
    constraint  bound  requires      arc     weight  written at
    #1          upper  D - A <= 1.5  A -> D  1.5     <stdin>:10
    #7          upper  B - D <= -1   D -> B  -1      <stdin>:16
    #2          upper  A - B <= -1   B -> A  -1      <stdin>:11
  stn: note: dimacs: not written (the format cannot hold it): the ids of 5 constraints
  stn: note: dimacs: not written (the format cannot hold it): the labels of 1 constraint
  [1]

  $ stn convert --to dimacs data/lecture-abcd.json
  c name lecture-abcd
  c origin A
  p sp 4 7
  n 1 A
  n 2 B
  n 3 C
  n 4 D
  a 1 2 10
  a 2 1 -1
  a 2 3 -1
  a 2 4 1
  a 3 2 1
  a 3 1 0
  a 4 2 -1
  stn: note: dimacs: not written (the format cannot hold it): the ids of 4 constraints

  $ stn convert --to dimacs data/lecture-abcd.json | stn convert --from dimacs
  {
    "stn": 1,
    "name": "lecture-abcd",
    "origin": "A",
    "timepoints": ["A", "B", "C", "D"],
    "constraints": [
      {"from": "A", "to": "B", "bounds": [null, 10]},
      {"from": "B", "to": "A", "bounds": [null, -1]},
      {"from": "B", "to": "C", "bounds": [null, -1]},
      {"from": "B", "to": "D", "bounds": [null, 1]},
      {"from": "C", "to": "B", "bounds": [null, 1]},
      {"from": "C", "to": "A", "bounds": [null, 0]},
      {"from": "D", "to": "B", "bounds": [null, -1]}
    ]
  }
  stn: note: dimacs: not written (the format cannot hold it): the ids of 4 constraints

The literature's networks.

  $ for f in data/literature/*.json; do printf '%s ' "$f"; stn check -q "$f"; echo $?; done
  data/literature/chronoland_fig6b.json 0
  data/literature/chronoland_fig7.json 1
  data/literature/cstnu_stn01.json 0
  data/literature/cstnu_stn20151201.json 0
  data/literature/cstnu_stn20211230.json 0
  data/literature/cstnu_stn20211230_implicit.json 0
  data/literature/cstnu_testGraphML.json 0
  data/literature/cstnu_testSTNCycle8nodes.json 0
  data/literature/cstnu_testSTNwithNegativeCycle.json 1
  data/literature/cstnu_testSTNwithNegativeCycle8nodes.json 0
  data/literature/cstnu_twoRigidComponentsSTN.json 0
  data/literature/cstnu_twoRigidComponentsSTN_implicit.json 0
  data/literature/dc-1.json 0
  data/literature/dc-3.json 0
  data/literature/dc-5.json 0
  data/literature/dc-hunsberger-0.json 0
  data/literature/dc-hunsberger-1.json 0
  data/literature/dc-hunsberger-2.json 0
  data/literature/dc-original.json 0
  data/literature/twentynode3-failed.json 0
  data/literature/twentynode3-passed.json 0

A constraint whose lower bound is above its upper one cannot be satisfied: that is an answer
(exit 1), the constraint alone is the conflict, and every command that needs a consistent
network says so too:

  $ printf '{"stn": 1, "constraints": [\n  {"id": "c3", "from": "a", "to": "b", "bounds": [5, -3]},\n  {"from": "b", "to": "c", "bounds": [0, 1]}]}' | stn check
  inconsistent: 2 bounds conflict: their arcs form a cycle of weight -8 < 0
    constraint  bound  requires     arc     weight  written at
    #0 "c3"     upper  b - a <= -3  a -> b  -3      <stdin>:2
    #0 "c3"     lower  b - a >= 5   b -> a  -5      <stdin>:2
  [1]
  $ printf '{"stn": 1, "constraints": [{"id": "c3", "from": "a", "to": "b", "bounds": [5, -3]}]}' | stn check --format json
  {"consistent": false, "negative_cycle": {"sum": -8, "arcs": [{"from": "a", "to": "b", "weight": -3, "constraint": 0, "id": "c3", "bound": "upper", "line": 1}, {"from": "b", "to": "a", "weight": -5, "constraint": 0, "id": "c3", "bound": "lower", "line": 1}]}}
  [1]
  $ echo '{"stn":1,"activities":[{"id":"A","duration":[5,2]}]}' | stn compile | stn schedule
  inconsistent: 2 bounds conflict: their arcs form a cycle of weight -3 < 0
    constraint  bound  requires              arc               weight  written at
    #0 "A" (A)  upper  A.end - A.start <= 2  A.start -> A.end  2       <stdin>:5
    #0 "A" (A)  lower  A.end - A.start >= 5  A.end -> A.start  -5      <stdin>:5
  [1]

A conflict in a DIMACS file names the lines of its arcs.

  $ printf 'c a cycle\np sp 3 3\na 1 2 4\nc between\na 2 3 -2\na 3 1 -3\n' | stn check
  inconsistent: 3 bounds conflict: their arcs form a cycle of weight -1 < 0
    constraint  bound  requires     arc     weight  written at
    #0          upper  2 - 1 <= 4   1 -> 2  4       <stdin>:3
    #1          upper  3 - 2 <= -2  2 -> 3  -2      <stdin>:5
    #2          upper  1 - 3 <= -3  3 -> 1  -3      <stdin>:6
  [1]
  $ printf 'p sp 2 2\na 1 2 -1\na 2 1 0\n' | stn check --format json | jq -c '[.negative_cycle.arcs[].line]'
  [2,3]
