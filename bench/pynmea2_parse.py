#!/usr/bin/python3
"""Parses an NMEA 0183 log with pynmea2 and prints sentences per second.

The other half of bench/nmea_vs_pynmea2: the same file that Binnacle's parser is timed on
(bench/bench_nmea.cpp's mixed log, written by binnacle_nmea_log). Debian's /usr/bin/python3 with
Debian's python3-nmea2 (scripts/setup installs it); a pyenv or venv python3 on PATH does not see it.

Two measurements, each the best of --repeat runs (wall time, time.perf_counter), timing the split into
lines and the parsing, after the file has been read into memory:

  parse   pynmea2.parse(line, check=True) for every line: the regular expression, the checksum
          (required and verified, as Binnacle's parser does by default), the talker and the sentence
          class. pynmea2 converts fields lazily, so this is the least it does for a line.
  fields  the same, then every field of the sentence read as its value (getattr on each name in
          msg.fields, which converts to float, Decimal, int or datetime as pynmea2 declares), which is
          what Binnacle's parser does for every line.

One "sentence" is one line of the file, parsed or refused, as in the C++ benchmark (items_per_second).
Lines pynmea2 refuses (it has no THS, for one) are counted by exception type and reported.

Output: a human-readable report, then machine-readable lines `NAME=VALUE` for the shell script.
"""

import argparse
import collections
import platform
import sys
import time

import pynmea2


def run(text, read_fields):
    """Splits and parses `text` once; returns (seconds, lines, parsed, refusals by exception name)."""
    refused = collections.Counter()
    parsed = 0
    start = time.perf_counter()
    lines = text.splitlines()
    for line in lines:
        try:
            msg = pynmea2.parse(line, check=True)
            if read_fields:
                for field in msg.fields:
                    getattr(msg, field[1])
            parsed += 1
        except pynmea2.ParseError as error:
            refused[type(error).__name__] += 1
    return time.perf_counter() - start, len(lines), parsed, refused


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("file", help="the NMEA log (one sentence a line, CR LF or LF)")
    ap.add_argument("--repeat", type=int, default=3, help="runs of each measurement; the best counts (default 3)")
    args = ap.parse_args()
    if args.repeat < 1:
        ap.error(f"--repeat {args.repeat}: must be at least 1")
    try:
        with open(args.file, "r", encoding="ascii", newline="") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as error:
        sys.exit(f"pynmea2_parse.py: cannot read the NMEA log '{args.file}': {error}")

    version = getattr(pynmea2, "__version__", None) or getattr(pynmea2, "version", "?")
    print(f"pynmea2 {version} on Python {platform.python_version()}, {args.file}")
    results = {}
    for mode, read_fields in (("parse", False), ("fields", True)):
        best = None
        for _ in range(args.repeat):
            seconds, lines, parsed, refused = run(text, read_fields)
            if best is None or seconds < best[0]:
                best = (seconds, lines, parsed, refused)
        seconds, lines, parsed, refused = best
        rate = lines / seconds
        results[mode] = rate
        why = ", ".join(f"{n} {name}" for name, n in sorted(refused.items())) or "none"
        print(f"  {mode:6s}: {lines} lines in {seconds:.3f} s (best of {args.repeat}) = {rate:,.0f} sentences/s;"
              f" parsed {parsed}, refused {lines - parsed} ({why})")
    print(f"pynmea2_parse_sentences_per_second={results['parse']:.0f}")
    print(f"pynmea2_fields_sentences_per_second={results['fields']:.0f}")


if __name__ == "__main__":
    main()
