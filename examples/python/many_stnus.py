"""many_stnus.py [COUNT]: a job-shop-like loop: draw many STNUs, check each on a pool of threads
(stn releases the GIL while it works), and count the controllable ones."""

import concurrent.futures
import sys

import stn

count = int(sys.argv[1]) if len(sys.argv) > 1 else 200
networks = [stn.generate("workers", n=60, seed=seed) for seed in range(1, count + 1)]
with concurrent.futures.ThreadPoolExecutor() as pool:
    answers = list(pool.map(stn.check, networks))
controllable = sum(answer["controllable"] for answer in answers)
print(f"{controllable} of {count} drawn STNUs are dynamically controllable")
