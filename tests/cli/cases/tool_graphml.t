GraphML as the CSTNU Tool reads it: node coordinates, one edge per ordered pair, no timepoint
that activates two contingent links or activates one and ends another. What the writer
changed is said on standard error, and stn reads the file back to the same answers.

Parallel bounds on one ordered pair are merged into the tightest:

  $ printf '{"constraints": [{"from": "A", "to": "B", "bounds": [1, 10]}, {"from": "A", "to": "B", "bounds": [2, 8]}, {"from": "B", "to": "A", "bounds": [-9, null]}]}' > $SCRATCH/parallel.json
  $ stn convert --to graphml $SCRATCH/parallel.json > $SCRATCH/parallel.graphml
  stn: note: graphml: merged for the CSTNU Tool, which holds one edge per ordered pair: 3 bounds beside a tighter one on the same pair (the tightest kept)
  $ grep -c '<edge ' $SCRATCH/parallel.graphml; grep -c '<data key="x">' $SCRATCH/parallel.graphml
  2
  2
  $ stn apsp --format table $SCRATCH/parallel.json; stn apsp --format table $SCRATCH/parallel.graphml
      A   B
  A   0   8
  B   -2  0
      A   B
  A   0   8
  B   -2  0

A requirement beside a contingent link: left out when the link implies it, else moved to a new
timepoint tied to the activation at distance 0 (the Tool holds one edge per pair):

  $ printf '{"constraints": [{"from": "A", "to": "C", "bounds": [2, 5], "contingent": true}, {"from": "A", "to": "C", "bounds": [0, 9]}]}' | stn convert --to graphml | grep -c '<edge '
  2
  stn: note: graphml: left out for the CSTNU Tool: 2 requirements beside a contingent link that implies it
  $ printf '{"constraints": [{"from": "A", "to": "C", "bounds": [2, 5], "contingent": true}, {"from": "A", "to": "C", "bounds": [0, 4]}]}' > $SCRATCH/squeezed.json
  $ stn convert --to graphml $SCRATCH/squeezed.json > $SCRATCH/squeezed.graphml
  stn: note: graphml: left out for the CSTNU Tool: 1 requirement beside a contingent link that implies it
  stn: note: graphml: changed for the CSTNU Tool, which holds one edge per ordered pair: 1 requirement tighter than the contingent link beside it now from a new timepoint tied to the link's activation at distance 0 (an equivalent network)
  $ grep -o 'source="[^"]*" target="[^"]*"' $SCRATCH/squeezed.graphml
  source="A" target="C"
  source="A" target="A_2"
  source="C" target="A"
  source="A_2" target="A"
  source="A_2" target="C"
  $ stn check $SCRATCH/squeezed.json | head -1; stn check $SCRATCH/squeezed.graphml | head -1
  not dynamically controllable: 2 timepoints, 1 contingent link, 1 requirement constraint
  not dynamically controllable: 3 timepoints, 1 contingent link, 3 requirement constraints

A timepoint that activates two links: the second starts at a new timepoint tied to it:

  $ printf '{"constraints": [{"from": "A", "to": "C1", "bounds": [1, 3], "contingent": true}, {"from": "A", "to": "C2", "bounds": [2, 4], "contingent": true}, {"from": "C1", "to": "C2", "bounds": [-2, 3]}]}' > $SCRATCH/two.json
  $ stn convert --to graphml $SCRATCH/two.json > $SCRATCH/two.graphml
  stn: note: graphml: changed for the CSTNU Tool, which refuses a timepoint that activates two contingent links (and holds one edge per ordered pair): 1 link starts at a new timepoint tied to its activation at distance 0 (an equivalent network)
  $ grep -o 'source="A[^"]*" target="[^"]*"' $SCRATCH/two.graphml
  source="A" target="C1"
  source="A" target="A_2"
  source="A_2" target="A"
  source="A_2" target="C2"
  $ stn check $SCRATCH/two.json | head -1; stn check $SCRATCH/two.graphml | head -1
  dynamically controllable: 3 timepoints, 2 contingent links, 1 requirement constraint
  dynamically controllable: 4 timepoints, 2 contingent links, 4 requirement constraints

A link that starts at another's contingent end starts at a new timepoint tied to that end: the
Tool reads the chain as it is, but its RUL2021 (its default), RUL2018 and FD_STNU then call
this network controllable, which nature's choice of 44 and 63 (107 > 102) shows it is not; its
Morris2014 agrees with stn, and so do all four on the file as written:

  $ printf '{"constraints": [{"from": "t0", "to": "t1", "bounds": [25, 44], "contingent": true}, {"from": "t1", "to": "t9", "bounds": [47, 63], "contingent": true}, {"from": "t0", "to": "t9", "bounds": [0, 102]}]}' > $SCRATCH/chain.json
  $ stn convert --to graphml $SCRATCH/chain.json > $SCRATCH/chain.graphml
  stn: note: graphml: changed for the CSTNU Tool, whose RUL2021 misjudges a contingent link that starts at another's contingent end: 1 link starts at a new timepoint tied to that end at distance 0 (an equivalent network)
  $ grep -o 'source="[^"]*" target="[^"]*"' $SCRATCH/chain.graphml
  source="t0" target="t1"
  source="t0" target="t9"
  source="t1" target="t0"
  source="t1" target="t1_2"
  source="t9" target="t0"
  source="t9" target="t1_2"
  source="t1_2" target="t1"
  source="t1_2" target="t9"
  $ stn check $SCRATCH/chain.json | head -1; stn check $SCRATCH/chain.graphml | head -1
  not dynamically controllable: 3 timepoints, 2 contingent links, 1 requirement constraint
  not dynamically controllable: 4 timepoints, 2 contingent links, 4 requirement constraints

Generated STNUs (parallel requirements among the lanes) keep their verdict through GraphML:

  $ for seed in 1 2 3 4 5 6; do for side in --dc --not-dc; do stn gen workers -n 60 --seed $seed $side > $SCRATCH/w.json; stn convert --to graphml $SCRATCH/w.json 2>/dev/null | stn check --edges-only - | head -1 | cut -d: -f1; stn check $SCRATCH/w.json | head -1 | cut -d: -f1; done; done | sort | uniq -c
       12 dynamically controllable
       12 not dynamically controllable

Two links between the same timepoints, in turn (A ends one and starts the other): each starts
at a new timepoint tied to the other's end, so that no ordered pair holds two contingent edges
(the answer, of course inconsistent, is the same):

  $ printf '{"constraints": [{"from": "A", "to": "B", "bounds": [1, 2], "contingent": true}, {"from": "B", "to": "A", "bounds": [1, 2], "contingent": true}]}' | stn convert --to graphml | stn check --edges-only - | head -1
  inconsistent: 4 bounds conflict: their arcs form a cycle of weight -2 < 0
  stn: note: graphml: changed for the CSTNU Tool, whose RUL2021 misjudges a contingent link that starts at another's contingent end: 2 links start at a new timepoint tied to that end at distance 0 (an equivalent network)
  $ printf '{"constraints": [{"from": "A", "to": "B", "bounds": [1, 2], "contingent": true}, {"from": "B", "to": "A", "bounds": [1, 2], "contingent": true}]}' | stn check - | head -1
  inconsistent: 2 bounds conflict: their arcs form a cycle of weight -2 < 0
