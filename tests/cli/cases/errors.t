Every kind of bad input: a clear message with its place, exit status 2, nothing written.

  $ printf '{"stn": 1, "constraints": [\n  {"id": "c3", "from": "a", "to": "b", "bounds": [5, "-3"]}]}' > $SCRATCH/bad.json; stn check $SCRATCH/bad.json 2>&1 | sed "s|$SCRATCH|SCRATCH|"
  stn: error: SCRATCH/bad.json:2:54: expected a number or null, got a string

  $ printf '{"stn": 1, "timepoints": ["a"], "constraints": [{"from": "a", "to": "b", "bounds": [0, 1]}]}' | stn check
  stn: error: <stdin>:1:69: timepoint "b" is not declared in "timepoints"
  [2]

  $ printf '{"stn": 1, "timepoints": ["a", "a"]}' | stn check
  stn: error: <stdin>:1:32: duplicate timepoint "a" (listed first at 1:27)
  [2]

  $ printf '{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [0, "x"]}]}' | stn check
  stn: error: <stdin>:1:67: expected a number or null, got a string
  [2]

  $ printf '{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [0, NaN]}]}' | stn check
  stn: error: <stdin>:1:67: JSON syntax error while parsing value - invalid literal; last read: '0, N'
  [2]

  $ printf '{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [0, 1e400]}]}' | stn check
  stn: error: <stdin>:1:67: number 1e400 is out of range
  [2]

  $ printf '{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [0, 1234567890123456789012345678901234567890]}]}' | stn check
  stn: error: <stdin>:1:67: bound 1234567890123456789012345678901234567890 is out of range
  [2]

  $ printf '{"stn": 1, "constraints": [{"from": "a", "to": "b", "bounds": [0, 1]' | stn check
  stn: error: <stdin>:1:69: JSON syntax error while parsing object - unexpected end of input; expected '}'
  [2]

Unknown keys are warnings, not errors.

  $ printf '{"stn": 1, "extra": true}' | stn check
  consistent: 0 timepoints, 0 constraints, 0 arcs
  stn: warning: <stdin>:1:12: unknown key "extra" ignored (keep extra data under "meta")

  $ printf '' | stn check
  stn: error: <stdin>:1:1: empty input: expected an STN (JSON or DIMACS)
  [2]

  $ printf '   \n\t ' | stn check
  stn: error: <stdin>:1:1: empty input: expected an STN (JSON or DIMACS)
  [2]

  $ printf '\x01\x02\xff binary' | stn check
  stn: error: <stdin>:1:1: unrecognized input: expected STN JSON or HEATlab JSON ('{'), DIMACS ('c', 'p' lines), the CSTNU Tool's plain text ('#') or GraphML, or MIT TPN XML ('<')
  [2]

  $ printf 'p sp 3 2\na 1 2 5\na 2 4 1\n' | stn check
  stn: error: <stdin>:3:5: node 4 is out of range 1..3 (the p line declares 3 nodes)
  [2]

  $ printf 'p sp 3 9\na 1 2 5\n' | stn check
  stn: error: <stdin>:1:1: the p line declares 9 arcs, the file has 1
  [2]

  $ printf 'p sp 2 1\na 1 2 2.5\n' | stn check
  stn: error: <stdin>:2:7: expected an integer weight, got "2.5"
  [2]

  $ stn check /nonexistent.json
  stn: error: /nonexistent.json: cannot open: No such file or directory
  [2]

  $ stn check data
  stn: error: data: is a directory
  [2]

  $ stn check --format yaml data/lecture-abcd.json
  stn: error: --format: "yaml" is not one of text, json
  (try `stn check --help`)
  [2]

  $ stn frobnicate
  stn: error: unknown command "frobnicate"
  (try `stn --help`)
  [2]

  $ stn
  stn: error: a command is required
  (try `stn --help`)
  [2]

A failed run leaves the old output file intact and no temporary file behind.

  $ echo old > $SCRATCH/out.json; printf '{' | stn convert -o $SCRATCH/out.json; cat $SCRATCH/out.json; ls $SCRATCH | grep -c tmp
  old
  0
  stn: error: <stdin>:1:2: JSON syntax error while parsing object key - unexpected end of input; expected string literal
  [1]

A full disk is an error, whether through -o or standard output.

  $ stn convert data/lecture-abcd.json -o /dev/full
  stn: error: /dev/full: cannot write output: No space left on device
  [2]

  $ stn convert data/lecture-abcd.json > /dev/full
  stn: error: <stdout>: cannot write output: No space left on device
  [2]

Detected formats say what to do with a file that the command does not read:

  $ stn check data/rovers.rmpl
  stn: error: data/rovers.rmpl:1:1: this is an RMPL plan: compile it first with `stn compile`
  [2]
  $ printf '{Sequence [1, 2] a(); }' | stn compile | grep bounds
      {"id": "a()#1", "from": "a()#1.start", "to": "a()#1.end", "bounds": [1, 2], "label": "a()"},
      {"from": "plan.start", "to": "a()#1.start", "bounds": [0, 0], "label": "plan in order"},
      {"from": "a()#1.end", "to": "plan.end", "bounds": [0, 0], "label": "plan in order"}
  $ stn gen chains --width 1 --length 2 --to dimacs > $SCRATCH/chain.gr; stn compile $SCRATCH/chain.gr 2>&1 | sed "s|$SCRATCH|SCRATCH|"
  stn: error: SCRATCH/chain.gr is a DIMACS network, not a plan: it needs no compiling (`stn convert` writes it as STN JSON)

Meta values that are literals travel whole:

  $ echo '{"stn": 1, "meta": true, "constraints": [{"from": "a", "to": "b", "bounds": [1, 2], "meta": false}]}' | stn convert | grep meta
      {"from": "a", "to": "b", "bounds": [1, 2], "meta": false}
    "meta": true

A command that needs a consistent network prints the conflict on standard error, never into
a pipe, and exits 1:

  $ for command in apsp minimize schedule dispatch "dot --stage minimal" "dot --stage schedule"; do stn $command data/lecture-abcd-late.json 2>/dev/null | wc -c; echo "status ${PIPESTATUS[0]}"; done
  0
  status 1
  0
  status 1
  0
  status 1
  0
  status 1
  0
  status 1
  0
  status 1

Usage mistakes say what was meant, and where to read more:

  $ stn check --fromat json data/lecture-abcd.json
  stn: error: unknown option --fromat (did you mean --format?)
  (try `stn check --help`)
  [2]
  $ stn chek data/lecture-abcd.json
  stn: error: unknown command "chek" (did you mean check?)
  (try `stn --help`)
  [2]
  $ stn check data/lecture-abcd.json data/lecture-abcd-late.json --witness
  stn: error: --witness takes one file (each has its own schedule)
  [2]
  $ stn help dispatch | head -3
  Execute the plan online, event by event, as real times are observed
  Usage: stn dispatch [OPTIONS] [FILE]
  
  $ stn help frob
  stn: error: unknown command "frob"
  (try `stn --help`)
  [2]
  $ stn dispatch --delay C=+4,B=+1 data/lecture-abcd.json
  0  A  window [0, 0]
  4  C  window [0, 9]  (planned 0, delayed by 4)  ->  B [5, 5]
  refused: B at 6: too late: B had to run by 5 (violates "CB" C -> B [1, 1])
  [1]
  $ stn dispatch --observe - --pick latest data/lecture-abcd.json < /dev/null
  stn: error: --pick: with --observe, only on the clock (--realtime), where the executive times its own events; without it every time is observed
  [2]
  $ stn dispatch --realtime --pick latest --time-scale 0.001 data/lecture-abcd.json
  0 A
  9 C
  10 B
  11 D
  $ stn dispatch --time-scale 2 data/lecture-abcd.json
  stn: error: --time-scale requires --realtime
  (try `stn dispatch --help`)
  [2]
  $ stn dispatch --decimals -1 data/lecture-abcd.json
  stn: error: --decimals: Value -1 not in range 0 to 18
  (try `stn dispatch --help`)
  [2]
  $ stn schedule --pick latest data/lecture-abcd.json
  stn: error: --pick applies to --policy greedy only
  [2]
  $ stn gen grid -n 50 --width 2 --length 2
  stn: error: --timepoints does not apply to this family (see `stn gen --help`)
  [2]
  $ stn gen random --seed -1
  stn: error: --seed: expected a number 0 or more, got -1
  (try `stn gen --help`)
  [2]
  $ stn gen chains --width 1 --length 2 --format dimacs | head -2
  p sp 2 2
  a 1 2 6
  $ echo '{"stn": 1, "orign": "a", "constraints": []}' | stn check
  consistent: 0 timepoints, 0 constraints, 0 arcs
  stn: warning: <stdin>:1:12: unknown key "orign" ignored (did you mean origin?)

Several files, as grep: a line each, the worst status:

  $ stn check data/lecture-abcd.json data/lecture-abcd-late.json data/rovers.rmpl
  data/lecture-abcd.json: consistent: 4 timepoints, 4 constraints, 7 arcs
  data/lecture-abcd-late.json: inconsistent: 3 bounds conflict: their arcs form a cycle of weight -0.5 < 0
  stn: error: data/rovers.rmpl:1:1: this is an RMPL plan: compile it first with `stn compile`
  [2]
  $ stn check --format json data/lecture-abcd.json data/lecture-abcd-late.json | jq -c '.[] | [.file, .consistent]'
  ["data/lecture-abcd.json",true]
  ["data/lecture-abcd-late.json",false]

Not an STN at all:

  $ stn schedule --format json data/lecture-abcd.json | stn check
  stn: error: <stdin>:1:1: this is a schedule (what `stn schedule --format json` prints), not a network
  [2]
  $ stn check --format json data/lecture-abcd.json | stn apsp
  stn: error: <stdin>:1:1: this is an answer of `stn check --format json`, not a network
  [2]
  $ echo '{}' | stn check
  stn: error: <stdin>:1:1: no "constraints": is this an STN? (STN JSON has "constraints", possibly empty, or "stn": 1)
  [2]
  $ echo '{"directed": true, "nodes": [{"id": "a"}, {"id": "b"}], "links": [{"source": "a", "target": "b", "weight": -1}]}' | stn check
  stn: error: <stdin>:1:1: this is another tool's graph ("nodes" and "links"), not STN JSON, whose constraints are under "constraints"
  [2]

Generated inconsistent networks are sane, for every seed:

  $ for seed in 1 2 3 4 5 6 7 8; do stn gen random -n 30 -m 80 --inconsistent 2 --seed $seed | stn check -q; echo -n "$? "; done; echo
  1 1 1 1 1 1 1 1 

Files of other tools that stn does not read yet say what they are:

  $ printf '<?xml version="1.0"?>\n<graphml xmlns="http://graphml.graphdrawing.org/xmlns/graphml">\n' | stn check
  stn: error: <stdin>:2:64: XML: Start-end tags mismatch
  [2]
  $ printf '# KIND OF NETWORK\nSTNU\n# Num Time-Points\n2\n' | stn check
  stn: error: <stdin>:4:1: the file declares 2 time-points, it has 0
  [2]
  $ echo '{"nodes": [{"node_id": 1}], "constraints": [{"first_node": 1, "second_node": 2, "type": "stc", "min_duration": 1, "max_duration": 2}]}' | stn check
  stn: error: <stdin>:1:78: timepoint "2" is not declared
  [2]

Two DIMACS nodes with one name: both are named where they are written.

  $ printf 'p sp 3 1\nn 1 x\nn 3 x\na 1 2 5\n' | stn check
  stn: error: <stdin>:3:1: two nodes are named "x": node 1 (line 2) and node 3 (line 3)
  [2]

An option given two values in one go does not swallow the file, and says how to give two.

  $ stn dispatch --delay C=+4 B=+1 data/lecture-abcd.json
  stn: error: unexpected argument "data/lecture-abcd.json" (the command reads one FILE; an option takes one value each time: repeat it, or join the values with commas)
  (try `stn dispatch --help`)
  [2]

A timepoint named in other capitals is suggested as it is written, however short its name.

  $ stn explain data/lecture-abcd.json a B
  stn: error: no timepoint "a" (did you mean A?)
  [2]
