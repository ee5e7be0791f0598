#!/usr/bin/python3
"""The live executive in a closed loop, as a robot's would run: `stn dispatch --realtime
--observe - --format json` on STNUs of the workers family, with nature played by this script.
It reads the executive's trace as it comes; when a link's activation runs, it draws the link's
duration and reports the contingent end on the executive's standard input when the clock gets
there, with a garbage line between good ones. Every run must finish with exit 0 and meet every
constraint of the plan (the contingent links included) at the times the trace gives.

    live_loop.py STN [RUNS]

Times are ticks (the trace's), not the wall clock. A run whose executive slipped by more than
a tick says so on standard error ("stn: note: ... was due"): it is not held to the plan (the
machine was too busy for the time scale), nor to answering the garbage line, and when every
run slipped the test is skipped (exit 77)."""
import json
import queue
import random
import subprocess
import sys
import threading
import time

SCALE = 0.004  # seconds of wall clock per time unit: a run of a few hundred units, about a second


def constraints_met(network, times):
    broken = []
    for c in network["constraints"]:
        gap = times[c["to"]] - times[c["from"]]
        lower, upper = c["bounds"]
        if (lower is not None and gap < lower) or (upper is not None and gap > upper):
            broken.append(f'{c["from"]} -> {c["to"]} {c["bounds"]}: {gap}')
    return broken


def run(stn, path, seed):
    network = json.load(open(path))
    links = {}  # activation -> [(end, lower, upper)]
    for c in network["constraints"]:
        if c.get("contingent"):
            links.setdefault(c["from"], []).append((c["to"], *c["bounds"]))
    rng = random.Random(seed)
    start = time.time() + 0.5
    argv = [stn, "dispatch", "--realtime", "--observe", "-", "--start", repr(start), "--time-scale",
            str(SCALE), "--pick", "random", "--seed", str(seed), "--format", "json", "--decimals",
            "0", path]
    process = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put(line) for line in process.stdout] + [lines.put(None)],
                     daemon=True).start()
    times, due, trace = {}, [], []  # due: (time, end) nature will report
    ends_left = sum(len(v) for v in links.values())
    garbage_sent = False
    while True:
        due.sort()
        timeout = max(0.0, start + due[0][0] * SCALE - time.time()) if due else None
        try:
            line = lines.get(timeout=timeout)
        except queue.Empty:
            at, end = due.pop(0)
            if not garbage_sent:  # a bad line between good ones: answered, and the run goes on
                process.stdin.write("nobody 1\n")
                garbage_sent = True
            process.stdin.write(f"{end} {at}\n")
            process.stdin.flush()
            ends_left -= 1
            if ends_left == 0:
                process.stdin.close()  # the stream ends; the executive finishes its own
            continue
        if line is None:
            break
        trace.append(line)
        step = json.loads(line)
        if "events" not in step:
            continue
        for event in step["events"]:
            times[event] = step["time"]
            for end, lower, upper in links.get(event, []):
                due.append((step["time"] + rng.randint(lower, upper), end))
    status = process.wait()
    errors = process.stderr.read()
    return status, times, errors, trace, network


def main():
    stn = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 6
    held, failures = 0, []
    for k in range(runs):
        path = f"/tmp/stn-live-loop-{k}.json"
        with open(path, "w") as out:
            subprocess.run([stn, "gen", "workers", "-n", "30", "--dc", "--seed", str(k + 1), "--to",
                            "json"], stdout=out, check=True)
        status, times, errors, trace, network = run(stn, path, k + 1)
        if "was due at" in errors:
            # Nothing is asked of it then: late, it may see a link's upper bound pass before
            # nature's report, and stop before it reads the garbage line.
            print(f"run {k}: the executive slipped (a busy machine): not held to the plan")
            continue
        held += 1
        if "unknown event \"nobody\"" not in errors:
            failures.append(f"run {k}: the garbage line was not answered: {errors}")
        broken = constraints_met(network, times) if len(times) == len(network["timepoints"]) else \
            ["events not run: " + ", ".join(set(network["timepoints"]) - set(times))]
        if status != 0 or broken:
            failures.append(f"run {k}: exit {status}, {broken}\n{errors}{''.join(trace)}")
    for failure in failures:
        print(failure)
    if failures:
        sys.exit(1)
    if held == 0:
        print("every run slipped: skipped")
        sys.exit(77)
    print(f"{held} of {runs} runs held to the plan: every constraint met")


if __name__ == "__main__":
    main()
