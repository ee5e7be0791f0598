`stn schedule --format svg`: the schedule as a timeline. The lecture's network, the rovers'
RMPL plan and the store plan (activities as bars), and an STNU (nature's range hatched) match
their golden files:

  $ stn schedule --format svg data/lecture-abcd.json | cmp - tests/cli/golden/lecture-abcd.schedule.svg && echo same
  - tests/cli/golden/lecture-abcd.schedule.svg differ: char 91, line 2
  [1]
  $ stn compile data/rovers.rmpl | stn schedule --format svg | cmp - tests/cli/golden/rovers.schedule.svg && echo same
  - tests/cli/golden/rovers.schedule.svg differ: char 91, line 2
  [1]
  $ stn compile data/store.plan.json | stn schedule --format svg | cmp - tests/cli/golden/store.schedule.svg && echo same
  - tests/cli/golden/store.schedule.svg differ: char 91, line 2
  [1]
  $ stn schedule --format svg data/stnu/deadline-loose.json | cmp - tests/cli/golden/deadline-loose.schedule.svg && echo same
  - tests/cli/golden/deadline-loose.schedule.svg differ: char 91, line 2
  stn: note: strongly controllable: the times of the executable timepoints hold for every duration; contingent ones are shown at their earliest
  [1]

Every picture is XML a parser reads, and deterministic (the same bytes twice):

  $ for f in tests/cli/golden/*.svg; do python3 -c 'import sys, xml.dom.minidom as m; m.parse(sys.argv[1])' "$f" || echo "FAIL $f"; done; echo parsed
  parsed
  $ stn gen chains --width 3 --length 4 | stn schedule --format svg > $SCRATCH/a.svg; stn gen chains --width 3 --length 4 | stn schedule --format svg | cmp - $SCRATCH/a.svg && echo deterministic
  deterministic

Names are escaped (`<`, `&`, quotes, unicode kept; control characters shown, not sent):

  $ printf '{"constraints": [{"from": "<a & \\"b\\">", "to": "ünï\\u0007", "bounds": [1, 2]}]}' | stn schedule --format svg | grep -o '>[^<]*ünï[^<]*<\|>&lt;a[^<]*<' | sort -u
  >&lt;a &amp; &quot;b&quot;&gt; at 0<
  >&lt;a &amp; &quot;b&quot;&gt; window [0, ∞)<
  >&lt;a &amp; &quot;b&quot;&gt;<
  >ünï\x07 at 1<
  >ünï\x07 window [1, ∞)<
  >ünï\x07<
  $ printf '{"constraints": [{"from": "<a & \\"b\\">", "to": "ünï\\u0007", "bounds": [1, 2]}]}' | stn schedule --format svg | python3 -c 'import sys, xml.dom.minidom as m; m.parse(sys.stdin); print("parsed")'
  parsed

A 10,000-timepoint schedule draws its first 2,000 rows and says how many more there are:

  $ stn gen chains --width 100 --length 100 | stn schedule --format svg | grep -c '<title>'
  4000
  $ stn gen chains --width 100 --length 100 | stn schedule --format svg | grep -o '[0-9]* more rows, not drawn[^<]*'
  8000 more rows, not drawn (the first 2000 in time order are)

A network that is not strongly controllable has no fixed schedule to draw (as with any format):

  $ stn schedule --format svg data/stnu/sample.json
  stn: no fixed schedule: not strongly controllable (no one time per timepoint meets every duration; `stn check --controllability strong` says why); it is dynamically controllable: `stn dispatch` runs it, reacting to the durations, and every run keeps these windows:
    timepoint  decided by     window
    start      the executive  [0, ∞)
    warm       nature         [5, ∞)
    sample     the executive  [6, ∞)
  [1]

`stn dispatch --format svg` draws a run when it ends: the lecture's network observed (B
reported too late first: refused, then on time), and an STNU simulated with nature's latest
durations:

  $ printf 'A 0\nC 2\nB 12\nB 3\nD 4\n' | stn dispatch --observe - --format svg data/lecture-abcd.json | cmp - tests/cli/golden/lecture-abcd.run.svg && echo same
  same
  $ stn dispatch --format svg --nature latest data/formats/rovers.stnu | cmp - tests/cli/golden/rovers.run.svg && echo same
  same
  $ stn compile data/store.plan.json | stn dispatch --format svg --pick random --noise 5 | python3 -c 'import sys, xml.dom.minidom as m; d = m.parse(sys.stdin); print(len(d.getElementsByTagName("path")), "events drawn")'
  11 events drawn
  $ stn dispatch --format svg --realtime data/lecture-abcd.json
  stn: error: --format svg draws the run once it has ended: not with --realtime, whose lines are due on the clock
  [2]
