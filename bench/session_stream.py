#!/usr/bin/python3
"""The "session" rows of scripts/bench: `stn session` on a stream of requests.

    session_stream.py STN CACHE [--quick]

A random consistent network (n = 10,000, m = 50,000; --quick: 1,000 and 5,000), then 100,000
requests (--quick: 10,000): 60% adds of random constraints (one in ten drawn away from the
hidden schedule, so that some conflict), 20% removes of earlier adds, 10% bounds, 10% push or
pop. Prints table rows: the whole session as a process (requests a second), each op's median
and 99th percentile from `--timings` (the request parsed and answered, JSON included), and the
ratio to a full `stn check` per added constraint (check's own time, from `stn info`, without
reading the file). With STN_DELTA_STN pointing at unified-planning's delta_stn.py, the same
adds (consistent ones only: DeltaSTN cannot refuse one) also run through its
DeltaSimpleTemporalNetwork in-process, beside `stn session` on those adds alone.
"""
import importlib.util
import json
import os
import random
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path


def stream(schedule, names, count, seed):
    """The requests, and the adds among them that the hidden schedule satisfies. Removes take
    constraints added by the stream and still there (pops undo adds and removes alike)."""
    rng = random.Random(seed)
    lines, kept = [], []
    alive, log, marks = [], [], []  # removable ids; what to undo at a pop; where each push was
    for k in range(count):
        roll = rng.random()
        if roll < 0.6 or not alive:
            a, b = rng.choice(names), rng.choice(names)
            d = schedule[b] - schedule[a]
            if rng.random() < 0.1:
                low = d + 1 + rng.randrange(5)
                bounds = [low, low + rng.randrange(10)]  # away from the hidden schedule
            else:
                bounds = [d - rng.randrange(50), d + rng.randrange(50)]
                kept.append((f"s{k}", a, b, bounds))
                alive.append(f"s{k}")
                log.append(None)
            lines.append({"op": "add", "id": f"s{k}", "from": a, "to": b, "bounds": bounds})
        elif roll < 0.8:
            i = rng.randrange(len(alive))
            victim = alive[i]
            alive[i] = alive[-1]
            alive.pop()
            log.append((i, victim))
            lines.append({"op": "remove", "id": victim})
        elif roll < 0.9:
            lines.append({"op": "bound", "from": rng.choice(names), "to": rng.choice(names)})
        elif not marks or rng.random() < 0.5:
            lines.append({"op": "push"})
            marks.append(len(log))
        else:
            lines.append({"op": "pop"})
            while len(log) > marks[-1]:
                undo = log.pop()
                if undo is None:
                    alive.pop()
                else:
                    i, victim = undo
                    if i == len(alive):
                        alive.append(victim)
                    else:
                        alive.append(alive[i])
                        alive[i] = victim
            marks.pop()
    return lines, kept


def plain(lines):
    """The stream in the words of stn_session_latency (bench/session_latency.cpp)."""
    words = []
    for r in lines:
        if r["op"] == "add":
            words.append(f"add {r['id']} {r['from']} {r['to']} {r['bounds'][0]} {r['bounds'][1]}")
        elif r["op"] == "remove":
            words.append(f"remove {r['id']}")
        elif r["op"] == "bound":
            words.append(f"bound {r['from']} {r['to']}")
        else:
            words.append(r["op"])
    return "".join(w + "\n" for w in words)


def timings(stderr):
    """{op: (median us, p99 us)} from `stn session --timings`."""
    found = {}
    for m in re.finditer(r"timings: (\S+) (\d+) requests, median ([\d.]+) us, 99th percentile ([\d.]+) us", stderr):
        found[m.group(1)] = (int(m.group(2)), float(m.group(3)), float(m.group(4)))
    return found


def run_session(stn, network, requests):
    started = time.perf_counter()
    done = subprocess.run([stn, "session", "--timings", str(network)], input=requests, capture_output=True, text=True)
    seconds = time.perf_counter() - started
    if done.returncode != 0:
        sys.exit(f"stn session failed: {done.stderr}")
    answers = [json.loads(line) for line in done.stdout.splitlines()]
    return seconds, answers, timings(done.stderr)


def main():
    stn, cache = sys.argv[1], Path(sys.argv[2])
    latency = Path(stn).parents[1] / "stn_session_latency"
    quick = "--quick" in sys.argv
    n, m, count = (1000, 5000, 10000) if quick else (10000, 50000, 100000)
    cache.mkdir(parents=True, exist_ok=True)
    network = cache / f"session-random-{n}-{m}.json"
    if not network.exists():
        subprocess.run([stn, "gen", "random", "-n", str(n), "-m", str(m), "--seed", "36", "-o", str(network)], check=True)
    schedule = json.loads(subprocess.run([stn, "schedule", "--format", "json", str(network)], capture_output=True,
                                         text=True, check=True).stdout)["schedule"]
    schedule = {name: int(t) for name, t in schedule.items()}
    names = sorted(schedule)
    lines, kept = stream(schedule, names, count, 36)
    requests = "".join(json.dumps(line) + "\n" for line in lines)
    seconds, answers, ops = run_session(stn, network, requests)
    refused = sum(1 for a in answers if a.get("consistent") is False)
    errors = sum(1 for a in answers if not a["ok"])
    info = json.loads(subprocess.run([stn, "info", "--format", "json", str(network)], capture_output=True,
                                     text=True, check=True).stdout)
    check_us = float(info["consistent"]["seconds"]) * 1e6
    head = f"| session | random n={n} m={m}, {count} requests |"
    rows = [f"{head} whole session | stn session | {seconds:.3f} | {count / seconds:,.0f} requests/s | "
            f"{refused} adds refused, {errors} errors |"]
    for op in ("add", "remove", "bound", "push", "pop"):
        if op in ops:
            number, median, p99 = ops[op]
            rows.append(f"{head} {op} | stn session --timings | | median {median:.2f} us, p99 {p99:.2f} us | {number} requests |")
    if latency.exists():
        words = cache / f"session-stream-{n}-{count}.txt"
        words.write_text(plain(lines))
        library = subprocess.run([str(latency), str(network), str(words)], capture_output=True, text=True, check=True)
        for row in library.stdout.splitlines():
            op, *figures = row.split()
            if op != "refused":
                rows.append(f"{head} {op} | stn::IncrementalNetwork (library, no JSON) | | "
                            f"median {float(figures[1]):.2f} us, p99 {float(figures[2]):.2f} us | {figures[0]} requests |")
    if "add" in ops:
        rows.append(f"{head} add vs full check | stn check per add (in-process, {check_us:,.0f} us) | | "
                    f"{check_us / ops['add'][1]:,.0f}x | |")
    peer = os.environ.get("STN_DELTA_STN")
    if not peer:
        rows.append(f"{head} adds vs DeltaSTN | unified-planning DeltaSTN | | not run (set STN_DELTA_STN to its delta_stn.py) | |")
    else:
        adds = "".join(json.dumps({"op": "add", "id": i, "from": a, "to": b, "bounds": bounds}) + "\n"
                       for i, a, b, bounds in kept)
        _, _, only = run_session(stn, network, adds)
        spec = importlib.util.spec_from_file_location("delta_stn", peer)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        delta = module.DeltaSimpleTemporalNetwork()
        with open(network) as f:
            plan = json.load(f)
        for c in plan["constraints"]:
            lower, upper = c["bounds"]
            delta.insert_interval(c["from"], c["to"], left_bound=lower, right_bound=upper)
        took = []
        for _, a, b, (lower, upper) in kept:
            started = time.perf_counter_ns()
            delta.insert_interval(a, b, left_bound=lower, right_bound=upper)
            took.append(time.perf_counter_ns() - started)
        assert delta.check_stn()
        median = statistics.median(took) / 1000
        ours = only["add"][1]
        rows.append(f"{head} {len(kept)} consistent adds | unified-planning DeltaSTN (Python, in-process) | | "
                    f"median {median:.2f} us | stn {median / ours:.1f}x faster (median {ours:.2f} us) |")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
