`stn info`: what a network is, in one screen (the times of the answers vary, shown as TIME).
The lecture's network (its tick width is int64's) [int64 ticks]:

  $ stn info data/lecture-abcd.json | sed -E 's/\([0-9.]+ (us|ms|s)\)/(TIME)/'
  format                json
  name                  lecture-abcd
  timepoints            4
  constraints           4 (1 one-sided, 2 rigid)
  origin                "A" (declared)
  connected components  1
  largest bound         10
  decimals              0 (integer ticks)
  ticks                 64-bit
  check                 consistent (TIME)

An STNU in the CSTNU Tool's plain text [int64 ticks]:

  $ stn info data/formats/rovers.stnu | sed -E 's/\([0-9.]+ (us|ms|s)\)/(TIME)/'
  format                   plain
  timepoints               4
  constraints              6 (6 one-sided, 2 on a pair another one joins too)
  contingent links         1
  origin                   "Z" (the CSTNU Tool's rule: every timepoint at or after Z)
  connected components     1
  largest bound            60
  decimals                 0 (integer ticks)
  ticks                    64-bit
  check                    consistent (TIME)
  dynamic controllability  dynamically controllable (TIME)
  strong controllability   not strongly controllable (TIME)

A planner's doubles, which need 128-bit ticks:

  $ stn info data/doubles.json | sed -E 's/\([0-9.]+ (us|ms|s)\)/(TIME)/'
  format                json
  name                  a rover's day, as a planner that prints doubles writes it
  units                 s
  timepoints            4
  constraints           5 (1 one-sided)
  origin                "start" (declared)
  connected components  1
  largest bound         1000000
  decimals              17 (ticks of 10^-17)
  ticks                 128-bit
  check                 consistent (TIME)
  $ stn info data/lecture-abcd-late.json | tail -1 | sed -E 's/\([0-9.]+ (us|ms|s)\)/(TIME)/'
  check                 inconsistent (TIME)

As JSON [int64 ticks]:

  $ stn info --format json data/stnu/sample.json | jq -c 'del(.. | .seconds?)'
  {"format":"json","name":"sample","units":"minutes","timepoints":3,"constraints":2,"one_sided":1,"rigid":0,"repeated_pairs":0,"self_loops":0,"contingent_links":1,"waits":0,"dispatchable_form":false,"origin":null,"origin_by":"none","components":1,"largest_bound":10,"decimals":0,"tick_bits":64,"consistent":{"yes":true},"dynamically_controllable":{"yes":true},"strongly_controllable":{"yes":false}}
  $ stn info --format json data/formats/wait-saved.stnu --keep-derived | jq -c '{constraints, waits, origin, origin_by}'
  {"constraints":9,"waits":1,"origin":"Z","origin_by":"z_rule"}

Standard input, a plan (not a network), and a file that is not one:

  $ stn info < data/formats/drive.tpn | head -2
  format                   tpn
  name                     drive and charge
  $ stn info data/rovers.rmpl
  stn: error: data/rovers.rmpl is an RMPL plan, not a network: `stn compile` turns it into one
  [2]
  $ printf 'hello' | stn info
  stn: error: <stdin>:1:1: unrecognized input: expected STN JSON or HEATlab JSON ('{'), DIMACS ('c', 'p' lines), the CSTNU Tool's plain text ('#') or GraphML, or MIT TPN XML ('<')
  [2]

Every file of data/ and of the other tools' specimens, as a script loops over a folder: an
answer each (exit 0), and JSON that jq reads:

  $ for f in data/*.json data/literature/*.json data/formats/* data/stnu/*.json; do case $f in *plan*) continue;; esac; stn info --format json "$f" 2>/dev/null | jq -e .timepoints >/dev/null || echo "FAIL $f"; done; echo done
  done
