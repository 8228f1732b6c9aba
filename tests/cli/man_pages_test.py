#!/usr/bin/env python3
"""The man pages the build wrote (build/man/man1/*.1.gz) against the program itself (issue 17, item 2).

Usage: man_pages_test.py BINNACLE MAN_DIR

- one page per command of `binnacle options --json`, and binnacle.1, and no other;
- `groff -man -ww -z` prints nothing for any of them (no warnings, no preconv: the pages are ASCII);
- each page rendered to text (groff -Tutf8, col -bx) holds, whitespace-normalised, every option's
  names and description from the table, and every example line that `binnacle CMD --help` prints
  (the program's own text, read here from --help, not from the generator), and the version of
  `binnacle --version` on its header;
- binnacle.1 holds every command with its description, the examples of `binnacle --help`, and the
  ENVIRONMENT variables the program reads.
Prints each failure; exits 1 if any.
"""
import gzip
import json
import os
import re
import subprocess
import sys

binnacle, man_dir = sys.argv[1], sys.argv[2]
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def run(args, **kw):
    env = dict(os.environ, LC_ALL="C.UTF-8", COLUMNS="80")
    return subprocess.run(args, capture_output=True, text=True, env=env, **kw)


def norm(text):
    return " ".join(text.split())


table = json.loads(run([binnacle, "options", "--json"]).stdout)
version = run([binnacle, "--version"]).stdout.split()[1]

expected = {"binnacle.1.gz"} | {"binnacle-" + c["command"].replace(" ", "-") + ".1.gz" for c in table}
present = set(os.listdir(man_dir))
for name in sorted(expected - present):
    fail(f"no page {name}")
for name in sorted(present - expected):
    fail(f"a page for no command: {name}")
if len(expected) < 40:
    fail(f"only {len(expected)} pages expected: is the option table complete?")


def examples_of_help(words):
    """The lines after "Examples:" in `binnacle WORDS --help`."""
    out = run([binnacle, *words, "--help"]).stdout
    if "\nExamples:\n" not in out:
        return []
    return [l for l in out.split("\nExamples:\n", 1)[1].splitlines() if l.strip()]


def render(name):
    roff = gzip.open(os.path.join(man_dir, name)).read()
    try:
        roff.decode("ascii")
    except UnicodeDecodeError:
        fail(f"{name}: not ASCII")
    warn = subprocess.run(["groff", "-man", "-ww", "-z"], input=roff, capture_output=True)
    if warn.stdout or warn.stderr:
        fail(f"{name}: groff -ww -z printed: {(warn.stdout + warn.stderr).decode(errors='replace')[:400]}")
    text = subprocess.run(["groff", "-man", "-Tutf8", "-rLL=100n"], input=roff, capture_output=True).stdout
    plain = subprocess.run(["col", "-bx"], input=text, capture_output=True).stdout.decode()
    if f"binnacle {version}" not in plain:
        fail(f"{name}: the version {version} is not on the page")
    if not re.search(r"^\.TH .*\"binnacle " + re.escape(version) + '"', roff.decode(errors="replace"), re.M):
        fail(f"{name}: .TH does not carry binnacle {version}")
    return norm(plain)


for c in table:
    name = "binnacle-" + c["command"].replace(" ", "-") + ".1.gz"
    if name not in present:
        continue
    text = render(name)
    if norm(c["description"]) not in text:
        fail(f"{name}: no description {c['description']!r}")
    for o in c["options"]:
        names = [o["name"]] if o["positional"] else ["-" + s for s in o["short"]] + ["--" + l for l in o["long"]]
        for n in names:
            if not re.search(r"(^|\s)" + re.escape(n) + r"(,|\s|$)", text):
                fail(f"{name}: no option {n}")
        if norm(o["description"]) not in text:
            fail(f"{name}: {o['name']}: no description {o['description']!r}")
        if o["type"] and not o["flag"] and norm(o["type"]) not in text:
            fail(f"{name}: {o['name']}: no type {o['type']!r}")
    help_examples = examples_of_help(c["command"].split())
    for line in help_examples:
        if norm(line) not in text:
            fail(f"{name}: no example line {line!r} of binnacle {c['command']} --help")
    for word in ("EXAMPLES" if help_examples else "NAME", "SYNOPSIS", "DESCRIPTION", "OPTIONS", "EXIT STATUS",
                 "SEE ALSO"):
        if word not in text:
            fail(f"{name}: no section {word}")
    if c["subcommands"]:
        for sub in (x for x in table if x["command"].startswith(c["command"] + " ")):
            page = "binnacle-" + sub["command"].replace(" ", "-")
            if page + "(1)" not in text.replace(" (1)", "(1)"):
                fail(f"{name}: does not name the page {page}(1)")

if "binnacle.1.gz" in present:
    text = render("binnacle.1.gz")
    for c in table:
        if norm(c["command"] + " " + c["description"]) not in text:
            fail(f"binnacle.1: no command {c['command']!r} with its description")
    for line in examples_of_help([]):
        if norm(line) not in text:
            fail(f"binnacle.1: no example line {line!r} of binnacle --help")
    for word in ("--version", "BINNACLE_DB", "BINNACLE_DATA", "XDG_DATA_HOME", "ENVIRONMENT", "FILES",
                 "EXIT STATUS", "~/.local/share/binnacle/binnacle.db"):
        if word not in text:
            fail(f"binnacle.1: no {word}")

print(f"{len(present)} pages checked, {len(failures)} failures")
sys.exit(1 if failures else 0)
