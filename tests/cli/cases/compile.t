stn compile: the rover program of the lecture (data/rovers.rmpl), verbatim.

  $ stn compile data/rovers.rmpl | stn check
  consistent: 22 timepoints, 22 constraints, 42 arcs

Each rover's sequence spans exactly [17, 35]; the plan ends no earlier than 17 after it starts.

  $ stn compile data/rovers.rmpl | stn apsp | grep -E '"from": "(Sequence#.\.start|imageScienceTargets.start)", "to": "(Sequence#.|imageScienceTargets)\.end"'
      {"from": "imageScienceTargets.start", "to": "imageScienceTargets.end", "bounds": [17, null]},
      {"from": "imageScienceTargets.start", "to": "Sequence#1.end", "bounds": [17, 35]},
      {"from": "imageScienceTargets.start", "to": "Sequence#2.end", "bounds": [17, 35]},
      {"from": "Sequence#1.start", "to": "Sequence#1.end", "bounds": [17, 35]},
      {"from": "Sequence#1.start", "to": "Sequence#2.end", "bounds": [17, 35]},
      {"from": "Sequence#2.start", "to": "Sequence#2.end", "bounds": [17, 35]},

From text to a minimal dispatchable network: the sequences' zero-gap links collapse into
rigid chains.

  $ stn compile data/rovers.rmpl | stn minimize | grep -c '"from"'
  24

  $ stn compile data/rovers.rmpl | stn schedule | head -6
  timepoint                      time  window
  imageScienceTargets.start      0     [0, 0]
  Sequence#1.start               0     [0, 0]
  Rover1.goto(p4)#1.start        0     [0, 0]
  Sequence#2.start               0     [0, 0]
  Rover2.goto(p1)#1.start        0     [0, 0]

A JSON plan: activities, Allen relations, plain constraints and meta, mixed.

  $ stn compile data/store.plan.json | stn schedule --format json
  {"schedule": {"wake": 0, "bake.start": 5, "eat.start": 71, "bake.end": 45, "shop.start": 46, "shop.end": 61, "go.start": 16, "go.end": 46, "back.start": 61, "back.end": 71, "eat.end": 81}, "windows": {"wake": [0, 0], "bake.start": [5, 20], "eat.start": [71, 120], "bake.end": [45, 80], "shop.start": [46, 95], "shop.end": [61, 110], "go.start": [16, 79], "go.end": [46, 95], "back.start": [61, 110], "back.end": [71, 120], "eat.end": [81, 140]}}

  $ stn compile --epsilon 0.5 data/store.plan.json | grep overlaps
      {"from": "bake.start", "to": "go.start", "bounds": [0.5, null], "label": "bake overlaps go"},
      {"from": "go.start", "to": "bake.end", "bounds": [0.5, null], "label": "bake overlaps go"},
      {"from": "bake.end", "to": "go.end", "bounds": [0.5, null], "label": "bake overlaps go"}

A block bound that its children cannot meet: the conflict names the activities.

  $ printf 'p() {Parallel [0, 15] {Sequence [10, 20] a.x(); [6, 8] b.y(); }}' | stn compile | stn check
  inconsistent: 6 bounds conflict: their arcs form a cycle of weight -1 < 0
    constraint                                 bound  requires                                 arc                                 weight  written at
    #0 "a.x()#1" (a.x())                       lower  a.x()#1.end - a.x()#1.start >= 10        a.x()#1.end -> a.x()#1.start        -10     <stdin>:7
    #1 (Sequence#1 in order)                   lower  a.x()#1.start - Sequence#1.start >= 0    a.x()#1.start -> Sequence#1.start   0       <stdin>:8
    #5 "Sequence#1" (the bound of Sequence#1)  upper  Sequence#1.end - Sequence#1.start <= 15  Sequence#1.start -> Sequence#1.end  15      <stdin>:12
    #4 (Sequence#1 in order)                   lower  Sequence#1.end - b.y()#1.end >= 0        Sequence#1.end -> b.y()#1.end       0       <stdin>:11
    #2 "b.y()#1" (b.y())                       lower  b.y()#1.end - b.y()#1.start >= 6         b.y()#1.end -> b.y()#1.start        -6      <stdin>:9
    #3 (Sequence#1 in order)                   lower  b.y()#1.start - a.x()#1.end >= 0         b.y()#1.start -> a.x()#1.end        0       <stdin>:10
  [1]

Errors, with their place and what was expected:

  $ printf 'p()\n{Sequence\n  [1, 2] a.b()\n  }\n' | stn compile
  stn: error: <stdin>:4:3: expected ';' after activity, got '}'
  [2]

  $ printf '{"stn": 1, "activities": [{"id": "A"}, {"id": "B"}],\n "relations": [{"a": "A", "rel": "disjoint", "b": "B"}]}' | stn compile
  stn: error: <stdin>:2:34: "disjoint" (before or after) is a disjunction, which an STN cannot express; choose "before" or "after"
  [2]

  $ stn compile --epsilon 0 data/store.plan.json
  stn: error: data/store.plan.json: --epsilon: expected a positive time, got "0"
  [2]

Numbers with different decimal places in one plan compile to exactly the numbers written, in
an interval, next to a block bound, and in a gap:

  $ echo '{"stn":1,"activities":[{"id":"drive","duration":[30,45.5]}]}' | stn compile | grep bounds
      {"id": "drive", "from": "drive.start", "to": "drive.end", "bounds": [30, 45.5], "label": "drive"}
  $ printf 'p() [1, 100] {Sequence [5, 10.5] a(); }' | stn compile --from rmpl | grep bounds
      {"id": "a()#1", "from": "a()#1.start", "to": "a()#1.end", "bounds": [5, 10.5], "label": "a()"},
      {"from": "p.start", "to": "a()#1.start", "bounds": [0, 0], "label": "p in order"},
      {"from": "a()#1.end", "to": "p.end", "bounds": [0, 0], "label": "p in order"},
      {"id": "p", "from": "p.start", "to": "p.end", "bounds": [1, 100], "label": "the bound of p"}
  $ echo '{"stn":1,"activities":[{"id":"A","duration":[1,2]},{"id":"B"}],"relations":[{"a":"A","rel":"before","b":"B","gap":[3,4.25]}]}' | stn compile | grep bounds
      {"id": "A", "from": "A.start", "to": "A.end", "bounds": [1, 2], "label": "A"},
      {"id": "B", "from": "B.start", "to": "B.end", "bounds": [0, null], "label": "B"},
      {"from": "A.end", "to": "B.start", "bounds": [3, 4.25], "label": "A before B"}
