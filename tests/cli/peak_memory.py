#!/usr/bin/env python3
"""peak_memory.py MB COMMAND...: runs COMMAND, passes its output and exit status through, and
says whether its peak resident memory stayed under MB megabytes."""
import resource
import subprocess
import sys

limit = int(sys.argv[1])
status = subprocess.run(sys.argv[2:]).returncode
peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # Linux: kilobytes
sys.stdout.flush()
print(f"peak memory under {limit} MB" if peak < limit else f"peak memory {peak:.0f} MB, over {limit} MB")
sys.exit(status)
