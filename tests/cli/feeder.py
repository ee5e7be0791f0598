#!/usr/bin/python3
"""Writes observation lines into a FIFO on a schedule, for the live executive's tests:

    feeder.py FIFO START SCALE 'TIME:LINE'...

START is when time 0 is (seconds since 1970, as `stn dispatch --start` takes it), SCALE the
seconds per time unit; each LINE is written (and flushed) when the clock reaches its TIME,
in order. The FIFO is closed at the end: the stream ends."""
import sys
import time


def main():
    fifo, start, scale = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    with open(fifo, "w") as out:
        for item in sys.argv[4:]:
            at, line = item.split(":", 1)
            time.sleep(max(0.0, start + float(at) * scale - time.time()))
            out.write(line + "\n")
            out.flush()


if __name__ == "__main__":
    main()
