#!/usr/bin/env python3
"""cputime.py RUNS OUT CMD... — the median CPU time (user + system, seconds, 6 decimals) of
RUNS runs of CMD, each its own process, stdout to OUT and stderr to OUT.log, as the kernel
accounts it to the child (wait4's rusage: no wrapper process such as `timeout` or `time` is
counted). Runs taking more than 0.5 s of CPU are repeated 3 times at most. Exits 1 if a run
fails. Used by lib.sh's `timed` when CPU=1: wall times of ~1 ms processes are resolution
and scheduling noise; their CPU time over many runs is not."""
import os
import statistics
import subprocess
import sys


def one(cmd, out):
    with open(out, "wb") as o, open(out + ".log", "wb") as e:
        # no preexec_fn: CPython then starts the child by vfork + exec, so the child's
        # accounted time is the command's (a Python function run in the forked child
        # would add ~1-2 ms to every run); the niceness is inherited from this process
        p = subprocess.Popen(cmd, stdout=o, stderr=e)
        _, status, ru = os.wait4(p.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(1)
    return ru.ru_utime + ru.ru_stime


def main():
    runs, out, cmd = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
    os.nice(10)
    times = [one(cmd, out)]
    while len(times) < (runs if times[0] < 0.5 else min(runs, 3)):
        times.append(one(cmd, out))
    print(f"{statistics.median(times):.6f}")


main()
