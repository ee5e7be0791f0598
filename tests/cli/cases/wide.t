Bounds as programs print doubles: 17 decimal places next to 1000000 need more than int64
ticks (10^23 of them), so every command reads the file into 128-bit ticks, exactly:

  $ stn check data/doubles.json
  consistent: 4 timepoints, 5 constraints, 9 arcs
  $ stn schedule data/doubles.json
  timepoint  time                  window
  start      0                     [0, 0]
  arrive     319.90010000000007    [319.90010000000007, 86398.42119349822048894]
  sampled    321.2122398351129144  [321.2122398351129144, 86399.73333333333333334]
  uplink     600                   [600, 86400]
  $ stn apsp --format table data/doubles.json
                           start                    arrive                   sampled                  uplink
  start                    0                        86398.42119349822048894  86399.73333333333333334  86400
  arrive                   -319.90010000000007      0                        60.000000000000014       280.1
  sampled                  -321.2122398351129144    -1.3121398351128444      0                        278.7878601648871556
  uplink                   -600                     -1.57880650177951106     -0.26666666666666666     0
  $ stn minimize data/doubles.json | stn check --format json | jq -c .
  {"consistent":true,"timepoints":4,"constraints":6,"arcs":9}
  $ stn explain data/doubles.json arrive uplink
  t(uplink) - t(arrive) <= 280.1, the sum of the chain from arrive to uplink:
    constraint  bound  requires                  arc               weight  sum    written at
    #4 "late"   upper  uplink - arrive <= 280.1  arrive -> uplink  280.1   280.1  data/doubles.json:11
  t(uplink) - t(arrive) >= 1.57880650177951106, the sum of the chain from uplink to arrive, negated:
    constraint   bound  requires                                 arc                weight                sum                   written at
    #2 "wait"    lower  uplink - sampled >= 0.26666666666666666  uplink -> sampled  -0.26666666666666666  -0.26666666666666666  data/doubles.json:9
    #1 "sample"  lower  sampled - arrive >= 1.3121398351128444   sampled -> arrive  -1.3121398351128444   -1.57880650177951106  data/doubles.json:8
  $ stn dispatch --pick latest data/doubles.json
  0  start  window [0, 0]
  86398.42119349822048894  arrive  window [319.90010000000007, 86398.42119349822048894]  ->  sampled [86399.73333333333333334, 86399.73333333333333334]
  86399.73333333333333334  sampled  window [86399.73333333333333334, 86399.73333333333333334]  ->  uplink [86400, 86400]
  86400  uplink  window [86400, 86400]
  $ stn dispatch --observe - data/doubles.json <<< $'start 0\narrive 400.123\nsampled 402\nuplink 650'
  enabled: start [0, 0]
  0  start  window [0, 0]
  newly enabled: arrive [319.90010000000007, 86398.42119349822048894]
  400.123  arrive  window [319.90010000000007, 86398.42119349822048894]  ->  sampled [401.4351398351128444, 460.123000000000014], uplink [600, 680.223]
  newly enabled: sampled [401.4351398351128444, 460.123000000000014]
  402  sampled  window [401.4351398351128444, 460.123000000000014]
  newly enabled: uplink [600, 680.223]
  650  uplink  window [600, 680.223]
  enabled: (all executed)
  $ stn dot data/doubles.json | grep -c -- '->'
  8
  $ stn convert --to plain data/doubles.json | head -3
  # KIND OF NETWORK
  STN
  # Num Time-Points
  stn: note: plain: not written (the format cannot hold it): the ids of 5 constraints
  stn: note: plain: not written (the format cannot hold it): the network's name
  stn: note: plain: not written (the format cannot hold it): the units "s"
  stn: note: plain: not written (the format cannot hold it): the scale: bounds are written as integer ticks of 10^-17 units (the format holds integers)
  stn: note: plain: not written (the format cannot hold it): the origin "start" (the format's origin is a timepoint named Z)

A conflict among such bounds is reported as exactly:

  $ jq '.constraints[4].bounds = [null, 0.5]' data/doubles.json | stn check
  inconsistent: 3 bounds conflict: their arcs form a cycle of weight -1.07880650177951106 < 0
    constraint   bound  requires                                 arc                weight                written at
    #1 "sample"  lower  sampled - arrive >= 1.3121398351128444   sampled -> arrive  -1.3121398351128444   <stdin>:16
    #4 "late"    upper  uplink - arrive <= 0.5                   arrive -> uplink   0.5                   <stdin>:43
    #2 "wait"    lower  uplink - sampled >= 0.26666666666666666  uplink -> sampled  -0.26666666666666666  <stdin>:25
  [1]

Sums that int64 ticks cannot hold are held in 128 bits, by every command alike:

  $ printf '{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [9223372036854775807, 9223372036854775807]}, {"from": "b", "to": "c", "bounds": [1, 1]}]}' > $SCRATCH/big.json; for command in check "check --witness" schedule minimize; do stn $command $SCRATCH/big.json 2>&1 | sed "s|$SCRATCH|SCRATCH|"; done
  consistent: 3 timepoints, 2 constraints, 4 arcs
  consistent: 3 timepoints, 2 constraints, 4 arcs
  a schedule that satisfies every constraint:
    timepoint  time
    a          0
    b          9223372036854775807
    c          9223372036854775808
  timepoint  time                 window
  a          0                    [0, ∞)
  b          9223372036854775807  [9223372036854775807, ∞)
  c          9223372036854775808  [9223372036854775808, ∞)
  {
    "stn": 1,
    "form": "dispatchable",
    "timepoints": ["a", "b", "c"],
    "constraints": [
      {"from": "a", "to": "b", "bounds": [9223372036854775807, 9223372036854775807]},
      {"from": "b", "to": "c", "bounds": [1, 1]}
    ]
  }

The executive works at thousandths (`--decimals 3`, for observed times and delays): bounds
that fit int64 ticks in the file but whose sums do not at that scale move to 128 bits too:

  $ echo '{"stn": 1, "origin": "a", "constraints": [{"from": "a", "to": "b", "bounds": [0, 5000000000000000]}, {"from": "b", "to": "c", "bounds": [0, 5000000000000000]}]}' | stn dispatch --pick latest
  0  a  window [0, 0]
  5000000000000000  b  window [0, 5000000000000000]  ->  c [5000000000000000, 10000000000000000]
  10000000000000000  c  window [5000000000000000, 10000000000000000]

DIMACS weights beyond int64 too:

  $ printf 'p sp 3 2\na 1 2 99999999999999999999\na 2 3 -1\n' | stn schedule
  timepoint  time  window
  1          0     [0, ∞)
  3          0     [0, ∞)
  2          1     [1, ∞)

Beyond 128 bits, the number that does not fit is named:

  $ echo '{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [0.00000000000000001, 100000000000000000000000]}]}' | stn check
  stn: error: <stdin>:1:85: bound 100000000000000000000000 does not fit in 128-bit ticks at 17 decimal places
  [2]
  $ printf '{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [0, 1e37]}, {"from": "b", "to": "c", "bounds": [0, 1e37]}, {"from": "c", "to": "d", "bounds": [0, 1e37]}, {"from": "d", "to": "e", "bounds": [0, 1e37]}, {"from": "e", "to": "f", "bounds": [0, 1e37]}]}' | stn apsp
  stn: error: <stdin>: the bounds are too large to compute with exactly: with bounds up to 10000000000000000000000000000000000000, paths through 6 timepoints can sum beyond 128-bit ticks (2^125 of them, with room for the algorithms)
  [2]

Plans compile into 128-bit ticks the same way:

  $ echo '{"stn": 1, "activities": [{"id": "drive", "duration": [319.90010000000007, 1000000]}, {"id": "sample", "duration": [1.3121398351128444, 60]}], "relations": [{"a": "drive", "rel": "meets", "b": "sample"}]}' | stn compile | stn schedule
  timepoint     time                  window
  drive.start   0                     [0, ∞)
  drive.end     319.90010000000007    [319.90010000000007, ∞)
  sample.start  319.90010000000007    [319.90010000000007, ∞)
  sample.end    321.2122398351129144  [321.2122398351129144, ∞)
