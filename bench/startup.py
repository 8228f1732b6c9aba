#!/usr/bin/env python3
"""Start-up time of the binnacle program: the median wall time of whole runs, beside /bin/true.

Usage: bench/startup.py BUILD_DIR [N]
Runs each command N times (default 300; output to /dev/null, interleaved round by round so that a change
of the machine's load hits every command alike) with posix_spawn and waitpid, and prints the median and
90th percentile of the wall time in milliseconds. /bin/true is the floor: what the spawn and the kernel's
exec cost by themselves. docs/performance.md has the figures and the command line.
"""
import os
import statistics
import sys
import time

build = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 300
here = os.path.dirname(os.path.abspath(__file__))
swing = os.path.join(here, "..", "examples", "swing.csv")
exe = os.path.join(build, "binnacle")
commands = [
    ("/bin/true", ["/bin/true"]),
    ("binnacle --version", [exe, "--version"]),
    ("binnacle table --coefficients 0.3,1,-1.1,1.3,0.4 --json", [exe, "table", "--coefficients", "0.3,1,-1.1,1.3,0.4", "--json"]),
    ("binnacle analyze examples/swing.csv --json", [exe, "analyze", swing, "--json"]),
    ("binnacle --help (runs binnacle-full)", [exe, "--help"]),
]
devnull = os.open(os.devnull, os.O_RDWR)
times = {name: [] for name, _ in commands}
for _ in range(n):
    for name, argv in commands:
        t = time.perf_counter()
        pid = os.posix_spawn(argv[0], argv, os.environ,
                             file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 0), (os.POSIX_SPAWN_DUP2, devnull, 1),
                                           (os.POSIX_SPAWN_DUP2, devnull, 2)])
        _, status = os.waitpid(pid, 0)
        times[name].append(1000 * (time.perf_counter() - t))
        if status != 0:
            sys.exit(f"{name}: exit status {status}")
for name, _ in commands:
    ts = sorted(times[name])
    print(f"{name:58s} median {statistics.median(ts):6.2f} ms   90th {ts[int(0.9 * len(ts))]:6.2f} ms")
