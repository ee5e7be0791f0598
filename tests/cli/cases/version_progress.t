`stn --version` says the version, the source revision it was built from (a git describe:
the commit, and -dirty for uncommitted changes), and the libcgraph it has: Debian's version,
built in, in the static build (tests/static/empty_root.sh checks that one), or the shared
library's.

  $ stn --version | sed -E 's/source [0-9a-f]{12}(-dirty)?; libcgraph .*\)$/source REVISION; libcgraph VERSION)/'
  stn 0.1.0 (source REVISION; libcgraph VERSION)

Progress shows only for a stage that lasts a second: a quick run prints the same with it
forced on, and nothing more.

  $ stn check --progress data/lecture-abcd.json
  consistent: 4 timepoints, 4 constraints, 7 arcs

  $ stn schedule --no-progress data/lecture-abcd.json | head -2
  timepoint  time  window
  A          0     [0, 0]

Every command takes both flags, after its name.

  $ stn apsp --progress --no-progress data/lecture-abcd.json --format table
      A   B   C   D
  A   0   10  9   11
  B   -1  0   -1  1
  C   0   1   0   2
  D   -2  -1  -2  0
