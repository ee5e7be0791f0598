stn explain: why a bound holds, why a window, and what to relax.

The chains behind the bounds on t(D) - t(A), and behind D's window from the origin:

  $ stn explain data/lecture-abcd.json A D
  t(D) - t(A) <= 11, the sum of the chain from A to D:
    constraint  bound  requires     arc     weight  sum  written at
    #0 "AB"     upper  B - A <= 10  A -> B  10      10   data/lecture-abcd.json:7
    #2 "BD"     upper  D - B <= 1   B -> D  1       11   data/lecture-abcd.json:9
  t(D) - t(A) >= 2, the sum of the chain from D to A, negated:
    constraint  bound  requires    arc     weight  sum  written at
    #2 "BD"     lower  D - B >= 1  D -> B  -1      -1   data/lecture-abcd.json:9
    #0 "AB"     lower  B - A >= 1  B -> A  -1      -2   data/lecture-abcd.json:7
  $ stn explain data/lecture-abcd.json C
  t(C) - t(A) <= 9, the sum of the chain from A to C:
    constraint  bound  requires     arc     weight  sum  written at
    #0 "AB"     upper  B - A <= 10  A -> B  10      10   data/lecture-abcd.json:7
    #1 "CB"     lower  B - C >= 1   B -> C  -1      9    data/lecture-abcd.json:8
  t(C) - t(A) >= 0, the sum of the chain from C to A, negated:
    constraint  bound  requires    arc     weight  sum  written at
    #3 "AC"     lower  C - A >= 0  C -> A  0       0    data/lecture-abcd.json:10
  $ stn explain --format json data/lecture-abcd.json A D | jq -c '[.upper.bound, .lower.bound, [.upper.chain[].id]]'
  [11,2,["AB","BD"]]

A direction without a bound, and a timepoint against itself:

  $ stn explain data/lecture-abcd.json C A
  t(A) - t(C) <= 0, the sum of the chain from C to A:
    constraint  bound  requires    arc     weight  sum  written at
    #3 "AC"     lower  C - A >= 0  C -> A  0       0    data/lecture-abcd.json:10
  t(A) - t(C) >= -9, the sum of the chain from A to C, negated:
    constraint  bound  requires     arc     weight  sum  written at
    #0 "AB"     upper  B - A <= 10  A -> B  10      10   data/lecture-abcd.json:7
    #1 "CB"     lower  B - C >= 1   B -> C  -1      9    data/lecture-abcd.json:8
  $ stn explain data/lecture-abcd.json B B
  t(B) - t(B) = 0: the same timepoint
  $ stn explain --format json data/lecture-abcd.json A C | jq -c .upper
  {"bound":9,"chain":[{"from":"A","to":"B","weight":10,"constraint":0,"id":"AB","bound":"upper","line":7},{"from":"B","to":"C","weight":-1,"constraint":1,"id":"CB","bound":"lower","line":8}]}

An inconsistent plan: the conflict, then the least change to each bound alone:

  $ stn explain data/lecture-abcd-late.json
  inconsistent: 3 bounds conflict: their arcs form a cycle of weight -0.5 < 0
    constraint                         bound  requires      arc     weight  written at
    #0 "AB"                            lower  B - A >= 1    B -> A  -1      data/lecture-abcd-late.json:7
    #4 "deadline" (D within 1.5 of A)  upper  D - A <= 1.5  A -> D  1.5     data/lecture-abcd-late.json:11
    #2 "BD"                            lower  D - B >= 1    D -> B  -1      data/lecture-abcd-late.json:9
  repairs: each changes one bound, the least that restores consistency with every other bound as it is
    constraint                         bound  now  change to                    by
    #4 "deadline" (D within 1.5 of A)  upper  1.5  2                            0.5
    #2 "BD"                            lower  1    0.5                          0.5
    #0 "AB"                            lower  1    (removing it is not enough)
  [1]
  $ stn explain --format json data/lecture-abcd-late.json | jq -c '.repairs[]'
  {"constraint":4,"id":"deadline","bound":"upper","now":1.5,"to":2,"by":0.5}
  {"constraint":2,"id":"BD","bound":"lower","now":1,"to":0.5,"by":0.5}
  {"constraint":0,"id":"AB","bound":"lower","now":1,"to":null,"by":null}
  $ stn explain data/formats/two-cycle.graphml
  inconsistent: 2 bounds conflict: their arcs form a cycle of weight -2 < 0
    constraint  bound  requires     arc     weight  written at
    #0          upper  B - A <= 3   A -> B  3       data/formats/two-cycle.graphml:12
    #1          upper  A - B <= -5  B -> A  -5      data/formats/two-cycle.graphml:15
  repairs: each changes one bound, the least that restores consistency with every other bound as it is
    constraint  bound  now  change to  by
    #0          upper  3    5          2
    #1          upper  -5   -3         2
  [1]

Any format; the mistakes people make:

  $ stn explain data/formats/drive.tpn charged 2>/dev/null
  t(charged) - t(start) <= 60, the sum of the chain from start to charged:
    constraint     bound  requires               arc               weight  sum  written at
    #2 "deadline"  upper  charged - start <= 60  start -> charged  60      60   data/formats/drive.tpn:34
  t(charged) - t(start) >= 25, the sum of the chain from charged to start, negated:
    constraint                     bound  requires                 arc                  weight  sum  written at
    #3 "charge" ((charge rover1))  lower  charged - charging >= 5  charged -> charging  -5      -5   data/formats/drive.tpn:44
    #1 "wait"                      lower  charging - arrived >= 0  charging -> arrived  0       -5   data/formats/drive.tpn:26
    #0 "drive"                     lower  arrived - start >= 20    arrived -> start     -20     -25  data/formats/drive.tpn:17
  $ stn explain data/lecture-abcd.json
  consistent: nothing to repair (name two timepoints to see why a bound holds, or one for its window)
  $ stn explain data/lecture-abcd.json A X
  stn: error: no timepoint "X"
  [2]
  $ stn explain data/lecture-abcd.json A B C
  stn: error: expected FILE and at most two timepoints, got 4 arguments
  [2]
  $ stn gen random -n 20 -m 40 --seed 2 | stn explain - 5
  5's window is [201750, ∞), after a virtual origin that precedes every timepoint (the network has none); nothing bounds it above; 7 runs no earlier than that origin, and:
  t(5) - t(7) >= 201750, the sum of the chain from 5 to 7, negated:
    constraint  bound  requires           arc       weight   sum      written at
    #23         upper  19 - 5 <= 626214   5 -> 19   626214   626214   <stdin>:28
    #17         upper  13 - 19 <= -46823  19 -> 13  -46823   579391   <stdin>:22
    #26         upper  7 - 13 <= -781141  13 -> 7   -781141  -201750  <stdin>:31
  stn: note: gen: 38 constraints of the 40 drawn: a pair drawn twice is one constraint, and a timepoint drawn with itself none

Every minimal conflict, not one at a time:

  $ stn explain --all data/lecture-abcd-late.json
  conflict 1: inconsistent: 3 bounds conflict: their arcs form a cycle of weight -0.5 < 0
    constraint                         bound  requires      arc     weight  written at
    #0 "AB"                            lower  B - A >= 1    B -> A  -1      data/lecture-abcd-late.json:7
    #4 "deadline" (D within 1.5 of A)  upper  D - A <= 1.5  A -> D  1.5     data/lecture-abcd-late.json:11
    #2 "BD"                            lower  D - B >= 1    D -> B  -1      data/lecture-abcd-late.json:9
  conflict 2: inconsistent: 4 bounds conflict: their arcs form a cycle of weight -0.5 < 0
    constraint                         bound  requires      arc     weight  written at
    #1 "CB"                            lower  B - C >= 1    B -> C  -1      data/lecture-abcd-late.json:8
    #3 "AC"                            lower  C - A >= 0    C -> A  0       data/lecture-abcd-late.json:10
    #4 "deadline" (D within 1.5 of A)  upper  D - A <= 1.5  A -> D  1.5     data/lecture-abcd-late.json:11
    #2 "BD"                            lower  D - B >= 1    D -> B  -1      data/lecture-abcd-late.json:9
  2 conflicts in all
  repairs: each changes one bound, the least that restores consistency with every other bound as it is
    constraint                         bound  now  change to                    by
    #4 "deadline" (D within 1.5 of A)  upper  1.5  2                            0.5
    #2 "BD"                            lower  1    0.5                          0.5
    #0 "AB"                            lower  1    (removing it is not enough)
  [1]
  $ stn explain --all --limit 1 --format json data/lecture-abcd-late.json | jq -c '[.complete, (.conflicts | length)]'
  [false,1]
