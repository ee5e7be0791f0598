"""verdict_and_run.py FILE: what a project that shells out to the CSTNU Tool's jar twice (once
for the verdict, grepping "is dynamic controllable!", once for "Final schedule: [...]") does in
two calls of stn, in-process: is the STNU dynamically controllable, and one execution of it with
nature's durations drawn at random."""

import sys

import stn

network = stn.read(sys.argv[1] if len(sys.argv) > 1 else "data/formats/rovers.stnu")
verdict = stn.check(network)
print("dynamically controllable:", verdict["controllable"])
if verdict["controllable"]:
    run = stn.simulate(network, nature="random", seed=7)
    print("final schedule:", {name: str(time) for name, time in run["schedule"].items()})
else:
    print("why not: a cycle of weight", verdict["cycle"]["sum"])
