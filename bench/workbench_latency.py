#!/usr/bin/env python3
"""Latency of the workbench's API (binnacle serve) from a client on loopback.

Usage: bench/workbench_latency.py BINNACLE_EXE [N]
Starts `binnacle serve --port 0` on a fresh record, sends N requests (default 100) of each kind over one
keep-alive connection, and prints the median and 90th percentile in milliseconds, beside the time of the
same command run directly (no HTTP) for comparison. docs/performance.md has the figures.
"""
import http.client
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

exe = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 100
here = os.path.dirname(os.path.abspath(__file__))
csv = open(os.path.join(here, "..", "examples", "swing.csv")).read()
table = "0.29,1.02,-1.13,1.28,0.35"

with tempfile.TemporaryDirectory() as tmp:
    server = subprocess.Popen([exe, "serve", "--port", "0", "--quiet", "--db", os.path.join(tmp, "r.db")],
                              stderr=subprocess.PIPE, text=True)
    try:
        line = server.stderr.readline()
        port = int(re.search(r"listening on http://[^/]+:(\d+)/", line).group(1))
        def over_http(path, body):
            # A fresh connection: the server drops idle ones after 2 s (its short keep-alive).
            conn = http.client.HTTPConnection("127.0.0.1", port)
            times = []
            for _ in range(n):
                t = time.perf_counter()
                conn.request("POST", path, json.dumps(body), {"Content-Type": "application/json"})
                r = conn.getresponse()
                r.read()
                times.append(1000 * (time.perf_counter() - t))
                assert r.status == 200, (path, r.status)
            return times

        def direct(args, stdin=None):
            times = []
            for _ in range(n):
                t = time.perf_counter()
                subprocess.run([exe] + args, input=stdin, capture_output=True, text=True, check=True)
                times.append(1000 * (time.perf_counter() - t))
            return times

        def show(name, times):
            times.sort()
            print(f"{name:48s} median {statistics.median(times):6.1f} ms   90th {times[int(0.9 * len(times))]:6.1f} ms")

        show("POST /api/analyze (examples/swing.csv)", over_http("/api/analyze", {"stdin": csv}))
        show("  binnacle analyze - --json, directly", direct(["analyze", "-", "--json"], csv))
        show("POST /api/table (every 10°)", over_http("/api/table", {"coefficients": table, "step": 10}))
        show("  binnacle table --json, directly", direct(["table", "--coefficients", table, "--step", "10", "--json"]))
        show("POST /api/actualize", over_http("/api/actualize", {
            "course": "045", "deviation": "2.9E", "hk-ratio": 0.951, "lambda": 0.922, "coefficients": table,
            "m-delta": 0.5, "m-hk": 0.01, "m-h": 0.01, "m-lambda": 0.01}))
        show("  binnacle --version, directly (start-up alone)", direct(["--version"]))
    finally:
        server.terminate()
        server.wait(timeout=10)
