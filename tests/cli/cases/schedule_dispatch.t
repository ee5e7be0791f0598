Offline schedules and online dispatch on the lecture's network (origin A).

  $ stn schedule data/lecture-abcd.json
  timepoint  time  window
  A          0     [0, 0]
  C          0     [0, 9]
  B          1     [1, 10]
  D          2     [2, 11]

  $ stn schedule --policy latest data/lecture-abcd.json
  timepoint  time  window
  A          0     [0, 0]
  C          9     [0, 9]
  B          10    [1, 10]
  D          11    [2, 11]

  $ stn schedule --policy greedy --pick middle --format json data/lecture-abcd.json
  {"schedule": {"A": 0, "B": 5, "C": 4, "D": 6}, "windows": {"A": [0, 0], "B": [1, 10], "C": [0, 9], "D": [2, 11]}}

  $ stn schedule --policy greedy --pick random --seed 7 data/lecture-abcd.json
  timepoint  time  window
  A          0     [0, 0]
  C          9     [0, 9]
  B          10    [1, 10]
  D          11    [2, 11]

The precomputed schedule t_A = 0, t_B = 3, t_C = 2, t_D = 4 is one of many. If B really
happens at 3.1, the fixed schedule is broken (C was at 2: B must be at 3); dispatched online,
C waits and the whole chain absorbs it:

  $ printf 'A 0\nC 2.1\nB 3.1\nD 4.1\n' | stn dispatch --observe - data/lecture-abcd.json
  enabled: A [0, 0], C [0, 9]
  0  A  window [0, 0]
  2.1  C  window [0, 9]  ->  B [3.1, 3.1]
  newly enabled: B [3.1, 3.1]
  3.1  B  window [3.1, 3.1]  ->  D [4.1, 4.1]
  newly enabled: D [4.1, 4.1]
  4.1  D  window [4.1, 4.1]
  enabled: (all executed)

But once C has run at 2, B is fixed at 3. A refused observation changes nothing:

  $ printf 'A 0\nC 2\nB 3.1\nB 3\n' | stn dispatch --observe - data/lecture-abcd.json
  enabled: A [0, 0], C [0, 9]
  0  A  window [0, 0]
  2  C  window [0, 9]  ->  B [3, 3]
  newly enabled: B [3, 3]
  refused: B at 3.1: too late: B had to run by 3 (violates "CB" C -> B [1, 1])
  3  B  window [3, 3]  ->  D [4, 4]
  newly enabled: D [4, 4]
  stn: unfinished: the observations end with events not executed: D (--partial if that is meant)
  [1]

B at 4 with C at 3 is fine; B at 100 is past every deadline (C by 9, B by 10):

  $ printf 'A 0\nC 3\nB 4\nD 5\n' | stn dispatch --observe - data/lecture-abcd.json | tail -2
  5  D  window [5, 5]
  enabled: (all executed)

  $ printf 'A 0\nC 99\n' | stn dispatch --observe - data/lecture-abcd.json
  enabled: A [0, 0], C [0, 9]
  0  A  window [0, 0]
  refused: C at 99: too late: C had to run by 9 (its window relative to the origin)
  stn: unfinished: the observations end with events not executed: B, C, D (--partial if that is meant)
  [1]

  $ printf 'A 0\nB 100\n' | stn dispatch --observe - data/lecture-abcd.json
  enabled: A [0, 0], C [0, 9]
  0  A  window [0, 0]
  refused: B at 100: it is not enabled: C must run first (violates "CB" C -> B [1, 1])
  stn: unfinished: the observations end with events not executed: B, C, D (--partial if that is meant)
  [1]

Events are enabled only after their predecessors over negative edges:

  $ printf 'A 0\nD 2\n' | stn dispatch --observe - --format json data/lecture-abcd.json
  {"enabled": {"A": [0, 0], "C": [0, 9]}}
  {"time": 0, "events": ["A"], "window": [0, 0], "updates": {}, "newly_enabled": {}}
  {"refused": "D", "time": 2, "reason": "it is not enabled: B must run first", "violates": [{"id": "BD", "from": "B", "to": "D", "bounds": [1, 1]}]}
  stn: unfinished: the observations end with events not executed: B, C, D (--partial if that is meant)
  [1]
  $ printf 'A 0\nC 1\n' | stn dispatch --observe - --format json --enabled all --partial data/lecture-abcd.json
  {"enabled": {"A": [0, 0], "C": [0, 9]}}
  {"time": 0, "events": ["A"], "window": [0, 0], "updates": {}, "enabled": {"C": [0, 9]}}
  {"time": 1, "events": ["C"], "window": [0, 9], "updates": {"B": [2, 2]}, "enabled": {"B": [2, 2]}}

Simulation, with a delay the plan absorbs and one it does not:

  $ stn dispatch data/lecture-abcd.json
  0  A  window [0, 0]
  0  C  window [0, 9]  ->  B [1, 1]
  1  B  window [1, 1]  ->  D [2, 2]
  2  D  window [2, 2]

  $ stn dispatch --pick random --seed 3 --delay C=+4 data/lecture-abcd.json
  0  A  window [0, 0]
  5.762  C  window [0, 9]  (planned 1.762, delayed by 4)  ->  B [6.762, 6.762]
  6.762  B  window [6.762, 6.762]  ->  D [7.762, 7.762]
  7.762  D  window [7.762, 7.762]

  $ stn dispatch --delay B=+0.5 data/lecture-abcd.json
  0  A  window [0, 0]
  0  C  window [0, 9]  ->  B [1, 1]
  refused: B at 1.5: too late: B had to run by 1 (violates "CB" C -> B [1, 1])
  [1]

  $ stn dispatch --realtime --time-scale 0.001 data/lecture-abcd.json
  0 A
  0 C
  1 B
  2 D

A bad observation is an error with its place, and the run goes on (a script's misspelled
event does not end the execution); the exit status at the end says whether the plan was met:

  $ printf 'A 0\nX 1\nC 2\nB 3\nD 4\n' | stn dispatch --observe - data/lecture-abcd.json
  enabled: A [0, 0], C [0, 9]
  0  A  window [0, 0]
  2  C  window [0, 9]  ->  B [3, 3]
  newly enabled: B [3, 3]
  3  B  window [3, 3]  ->  D [4, 4]
  newly enabled: D [4, 4]
  4  D  window [4, 4]
  enabled: (all executed)
  stn: error: <stdin>:2:1: unknown event "X"

  $ printf 'A 0\nX 1\nC 2\nB 3\nD 4\n' | stn dispatch --observe - --format json data/lecture-abcd.json 2>/dev/null | grep error
  {"error": "<stdin>:2:1: unknown event \"X\""}
  $ printf 'A zero\n' | stn dispatch --observe - data/lecture-abcd.json
  enabled: A [0, 0], C [0, 9]
  stn: error: <stdin>:1:3: the time "zero" is not a number
  stn: unfinished: the observations end with events not executed: A, B, C, D (--partial if that is meant)
  [1]

  $ printf 'A\n' | stn dispatch --observe - data/lecture-abcd.json
  enabled: A [0, 0], C [0, 9]
  stn: error: <stdin>:1:1: expected `EVENT TIME`, got "A"
  stn: unfinished: the observations end with events not executed: A, B, C, D (--partial if that is meant)
  [1]

  $ stn dispatch --delay Q=+1 data/lecture-abcd.json
  stn: error: --delay: unknown event "Q"
  [2]

Inconsistent input: exit 1 with the conflict.

  $ stn schedule data/lecture-abcd-late.json
  inconsistent: 3 bounds conflict: their arcs form a cycle of weight -0.5 < 0
    constraint                         bound  requires      arc     weight  written at
    #0 "AB"                            lower  B - A >= 1    B -> A  -1      data/lecture-abcd-late.json:7
    #4 "deadline" (D within 1.5 of A)  upper  D - A <= 1.5  A -> D  1.5     data/lecture-abcd-late.json:11
    #2 "BD"                            lower  D - B >= 1    D -> B  -1      data/lecture-abcd-late.json:9
  [1]

Without an origin, a virtual one precedes every timepoint:

  $ printf '{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [2, 5]}, {"from": "c", "to": "b", "bounds": [1, null]}]}' | stn schedule
  timepoint  time  window
  a          0     [0, ∞)
  c          0     [0, ∞)
  b          2     [2, ∞)

Noise explores the flexibility and never manufactures a failure: the origin is never delayed,
nor any event past its window:

  $ for seed in 1 2 3 4 5 6 7 8 9 10; do stn dispatch --noise 0.5 --seed $seed data/lecture-abcd.json > /dev/null || echo "seed $seed: $?"; done

After each observed event the trace says what changed: the windows it narrowed and the
events it newly enabled. `--enabled all` prints every enabled event instead, with windows
from now on; an unfinished observation is a "no" unless it is meant:

  $ echo '{"stn": 1, "origin": "O", "constraints": [{"from": "O", "to": "X", "bounds": [0, 10]}, {"from": "O", "to": "Y", "bounds": [0, 10]}]}' > $SCRATCH/xy.json; printf 'O 0\nX 5\n' | stn dispatch --observe - --partial --enabled all $SCRATCH/xy.json
  enabled: O [0, 0], X [0, 10], Y [0, 10]
  0  O  window [0, 0]
  enabled: X [0, 10], Y [0, 10]
  5  X  window [0, 10]
  enabled: Y [5, 10]
  $ printf 'O 0\nX 5\n' | stn dispatch --observe - $SCRATCH/xy.json
  enabled: O [0, 0], X [0, 10], Y [0, 10]
  0  O  window [0, 0]
  5  X  window [0, 10]
  stn: unfinished: the observations end with events not executed: Y (--partial if that is meant)
  [1]
  $ stn dispatch --realtime --time-scale 0.001 --format json data/lecture-abcd.json
  {"time": 0, "event": "A"}
  {"time": 0, "event": "C"}
  {"time": 1, "event": "B"}
  {"time": 2, "event": "D"}
  $ stn dispatch -o $SCRATCH/trace.txt data/lecture-abcd.json; cat $SCRATCH/trace.txt
  0  A  window [0, 0]
  0  C  window [0, 9]  ->  B [1, 1]
  1  B  window [1, 1]  ->  D [2, 2]
  2  D  window [2, 2]

Each observation is answered as it arrives, not when the input ends (here the input stays
open for 4 seconds, and the dispatcher is stopped after 3):

  $ { echo 'A 0'; sleep 4; } | timeout 3 stn dispatch --observe - --partial data/lecture-abcd.json
  enabled: A [0, 0], C [0, 9]
  0  A  window [0, 0]
  [124]
  $ stn dispatch --enabled all data/lecture-abcd.json
  stn: error: --enabled requires --observe
  (try `stn dispatch --help`)
  [2]
  $ stn dispatch --observe - < data/lecture-abcd.json
  stn: error: --observe -: the plan is read from standard input; give one of them as a file
  [2]
