#!/usr/bin/env python3
"""The monitor service without systemd (docs/monitor.md §As a service).

Reads ExecStart, the Environment= defaults and the restart rules from packaging/systemd/binnacle-monitor.service
and the variables from packaging/etc/monitor.conf, overrides a few for the test (a temporary record holding a
vessel and its adjustment made with binnacle's own commands, a free UDP port, a temporary state file), expands
ExecStart as systemd does, and runs that command line under a supervisor of its own that restarts it as
Restart=on-failure would. A simulated voyage (tests/service/voyage.json) is sent to it over loopback UDP; once
observations are in the state file the monitor is killed with SIGKILL mid-feed; the supervisor restarts it; the
rest of the feed is sent; SIGTERM. Then: exit 0 on SIGTERM, the restarted run resumed exactly the observations
written before the kill, those are byte for byte the uninterrupted run's, the state holds every observation,
the final estimate agrees with an uninterrupted run of the same feed within what the lost window allows, and
the record holds the stored actualization. With systemd-analyze on the machine, the unit is verified too.

Usage: test_service.py BINNACLE SOURCE_DIR
"""
import json
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

BINNACLE, SOURCE = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
UNIT = os.path.join(SOURCE, "packaging/systemd/binnacle-monitor.service")
CONF = os.path.join(SOURCE, "packaging/etc/monitor.conf")
VOYAGE = os.path.join(SOURCE, "tests/service/voyage.json")
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, timeout=60, **kw)


# --- The unit and the configuration, read as systemd reads them -------------------------------------------
def unit_settings(path):
    """[Service] settings: name -> list of values (in order)."""
    out, section = {}, None
    for raw in open(path, encoding="utf-8"):
        line = raw.strip()
        if not line or line.startswith(("#", ";")):
            continue
        if line.startswith("["):
            section = line.strip("[]")
            continue
        name, _, value = line.partition("=")
        out.setdefault((section, name.strip()), []).append(value.strip())
    return out


def env_assignment(text):
    """NAME=VALUE of Environment= (the whole may be in double quotes) or of an EnvironmentFile line."""
    text = text.strip()
    if text.startswith('"') and text.endswith('"'):
        text = text[1:-1]
    name, _, value = text.partition("=")
    if len(value) >= 2 and value[0] == value[-1] and value[0] in "\"'":
        value = value[1:-1]
    return name, value


def expand_exec(line, env):
    """systemd's expansion: a word that is exactly $NAME becomes the value split at white space (zero or more
    words); ${NAME} anywhere in a word is replaced by the exact value, the word staying one argument."""
    args = []
    for word in shlex.split(line):
        m = re.fullmatch(r"\$([A-Za-z_][A-Za-z0-9_]*)", word)
        if m:
            args.extend(env.get(m.group(1), "").split())
            continue
        args.append(re.sub(r"\$\{([A-Za-z_][A-Za-z0-9_]*)\}", lambda g: env.get(g.group(1), ""), word))
    return args


settings = unit_settings(UNIT)
svc = lambda name: settings.get(("Service", name), [])
env = dict(env_assignment(v) for v in svc("Environment"))
check(svc("EnvironmentFile") == ["/etc/binnacle/monitor.conf"], "EnvironmentFile=/etc/binnacle/monitor.conf")
# The configuration's commented lines show the unit's defaults; its uncommented ones override them.
conf_defaults, conf_set = {}, {}
for raw in open(CONF, encoding="utf-8"):
    line = raw.strip()
    m = re.fullmatch(r"#\s*(BINNACLE_[A-Z_]+)=(.*)", line)
    if m:
        conf_defaults.setdefault(m.group(1), env_assignment(line[1:].strip())[1])
    elif line and not line.startswith("#"):
        name, value = env_assignment(line)
        conf_set[name] = value
for name in ("BINNACLE_SOURCE", "BINNACLE_RECORD", "BINNACLE_STATE", "BINNACLE_OUTPUT", "BINNACLE_OPTIONS"):
    check(conf_defaults.get(name) == env.get(name),
          f"monitor.conf's commented {name} is the unit's default ({conf_defaults.get(name)!r} vs {env.get(name)!r})")
env.update(conf_set)
check(svc("Restart") == ["on-failure"], "Restart=on-failure")
prevent = {int(x) for v in svc("RestartPreventExitStatus") for x in v.split()}
check(prevent == {2}, "RestartPreventExitStatus=2 (bad configuration is not restarted)")
timeout_stop = float(svc("TimeoutStopSec")[0]) if svc("TimeoutStopSec") else 90
check(svc("DynamicUser") == ["yes"] and svc("StateDirectory") == ["binnacle"], "DynamicUser=yes, StateDirectory=binnacle")
exec_start = svc("ExecStart")
check(len(exec_start) == 1, "one ExecStart")

tmp = tempfile.mkdtemp(prefix="binnacle_service_test_")
try:
    # --- systemd-analyze verify, when the machine has it ------------------------------------------------
    analyze = shutil.which("systemd-analyze")
    if analyze:
        # The same unit with the build's binnacle and this configuration (the installed paths do not exist here).
        unit_dir = os.path.join(tmp, "unit")
        os.mkdir(unit_dir)
        text = open(UNIT, encoding="utf-8").read()
        text = text.replace("/usr/bin/binnacle", BINNACLE).replace("/etc/binnacle/monitor.conf", CONF)
        copy = os.path.join(unit_dir, "binnacle-monitor.service")
        open(copy, "w", encoding="utf-8").write(text)
        v = run([analyze, "verify", "--man=no", copy])
        check(v.returncode == 0 and v.stderr.strip() == "", f"systemd-analyze verify: rc {v.returncode}, {v.stderr.strip()!r}")
        s = run([analyze, "security", "--offline=yes", copy])
        m = re.search(r"Overall exposure level for \S+: ([0-9.]+)", s.stdout + s.stderr)
        if m:
            check(float(m.group(1)) <= 2.0, f"systemd-analyze security: exposure {m.group(1)} (at most 2.0)")
    else:
        print("skip  systemd-analyze is not on this machine: the unit is not verified", flush=True)

    # --- The test's overrides: a record with a vessel and its adjustment, a free port, a state file -----------
    record = os.path.join(tmp, "binnacle.db")
    for cmd in (["vessel", "add", "--name", "Example", "--imo", "9074729"],
                ["compass", "add", "--vessel", "9074729"],
                ["swing", "record", os.path.join(SOURCE, "examples/swing.csv"), "--vessel", "9074729", "--date", "2026-05-01"]):
        r = run([BINNACLE, *cmd, "--db", record])
        if r.returncode != 0:
            sys.exit(f"{cmd}: {r.stderr}")
    reference_record = os.path.join(tmp, "reference.db")
    shutil.copy(record, reference_record)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    state = os.path.join(tmp, "monitor-state.jsonl")
    env.update(BINNACLE_SOURCE=f"udp://127.0.0.1:{port}", BINNACLE_RECORD=record, BINNACLE_VESSEL="9074729",
               BINNACLE_STATE=state)
    env["BINNACLE_OPTIONS"] = env.get("BINNACLE_OPTIONS", "") + " --json"  # the report as JSON, to read it
    argv = expand_exec(exec_start[0], env)
    check(argv[0] == "/usr/bin/binnacle", "ExecStart runs /usr/bin/binnacle")
    argv[0] = BINNACLE
    print("      " + shlex.join(argv), flush=True)
    check("--store" in argv and "--state" in argv and "--vessel=9074729" in argv, "ExecStart: --vessel, --store, --state")

    # --- The feed, and the uninterrupted run of it ----------------------------------------------------------
    log = os.path.join(tmp, "voyage.nmea")
    r = run([BINNACLE, "simulate", "--nmea", VOYAGE, "-o", log])
    if r.returncode != 0:
        sys.exit(r.stderr)
    lines = open(log, encoding="ascii").read().splitlines(keepends=True)
    reference_state = os.path.join(tmp, "reference-state.jsonl")
    ref = run([BINNACLE, "nmea", log, "--record", reference_record, "--vessel", "9074729", "--state", reference_state, "--json"])
    reference = json.loads(ref.stdout)
    reference_obs = open(reference_state, encoding="utf-8").read().splitlines()[1:]
    # One datagram per second of feed (the lines of one time stamp), as a multiplexer sends them.
    groups = []
    for line in lines:
        if groups and groups[-1][0] == line[:24]:
            groups[-1][1].append(line)
        else:
            groups.append((line[:24], [line]))
    datagrams = ["".join(g[1]).replace("\n", "\r\n").encode("ascii") for g in groups]

    # --- The supervisor: Restart=on-failure ----------------------------------------------------------------
    class Supervisor:
        def __init__(self):
            self.runs, self.stopping, self.lock = [], False, threading.Lock()
            self.done = threading.Event()
            self.start()
            threading.Thread(target=self.watch, daemon=True).start()

        def start(self):
            n = len(self.runs)
            out = open(os.path.join(tmp, f"run{n}.out"), "w")
            err = open(os.path.join(tmp, f"run{n}.err"), "w")
            p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out, stderr=err, cwd=tmp)
            self.runs.append({"proc": p, "out": out.name, "err": err.name, "rc": None})

        def watch(self):
            while True:
                current = self.runs[-1]
                rc = current["proc"].wait()
                current["rc"] = rc
                # systemd's on-failure: a non-zero exit (but not RestartPreventExitStatus) or a signal other than
                # the clean ones (SIGHUP, SIGINT, SIGTERM, SIGPIPE) restarts; exit 0 does not.
                failed = (rc > 0 and rc not in prevent) or (rc < 0 and -rc not in (1, 2, 13, 15))
                if self.stopping or not failed:
                    self.done.set()
                    return
                time.sleep(0.2)  # RestartSec, shortened for the test
                self.start()

        def stop(self):
            self.stopping = True
            self.runs[-1]["proc"].send_signal(signal.SIGTERM)
            return self.done.wait(timeout_stop)

    def listening(pid):
        """The process holds a UDP socket bound to the port (/proc/net/udp, socket inodes of its fds)."""
        inodes = set()
        for line in open("/proc/net/udp").read().splitlines()[1:]:
            f = line.split()
            if int(f[1].split(":")[1], 16) == port:
                inodes.add(f[9])
        try:
            for fd in os.listdir(f"/proc/{pid}/fd"):
                target = os.readlink(f"/proc/{pid}/fd/{fd}")
                if target.startswith("socket:[") and target[8:-1] in inodes:
                    return True
        except FileNotFoundError:
            return False
        return False

    def wait_listening(proc, what):
        deadline = time.time() + 10
        while time.time() < deadline:
            if proc.poll() is not None:
                return False
            if listening(proc.pid):
                return True
            time.sleep(0.02)
        return False

    def state_observations():
        try:
            return max(0, sum(1 for line in open(state, encoding="utf-8") if line.endswith("\n")) - 1)
        except FileNotFoundError:
            return 0

    sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)

    def send(batch):
        for i, d in enumerate(batch):
            sender.sendto(d, ("127.0.0.1", port))
            if i % 20 == 19:
                time.sleep(0.002)  # paced: about 10 000 datagrams a second, which loopback takes whole

    started = time.time()
    sup = Supervisor()
    check(wait_listening(sup.runs[0]["proc"], "first"), "the monitor listens on the UDP port")
    # The first part: until 15 observations are in the state file, then 30 s more of feed (a window in progress).
    i = 0
    while i < len(datagrams) and state_observations() < 15:
        send(datagrams[i:i + 60])
        i += 60
        time.sleep(0.05)
    send(datagrams[i:i + 30])
    i += 30
    time.sleep(0.5)  # everything sent is in
    before_kill = open(state, encoding="utf-8").read()
    kept_before = before_kill.splitlines()[1:]
    first = sup.runs[0]["proc"]
    first.send_signal(signal.SIGKILL)
    deadline = time.time() + 10
    while len(sup.runs) < 2 and time.time() < deadline:
        time.sleep(0.02)
    check(first.wait() == -signal.SIGKILL, "the first run was killed by SIGKILL")
    check(len(sup.runs) == 2, "the supervisor restarted the monitor")
    check(wait_listening(sup.runs[1]["proc"], "second"), "the restarted monitor listens on the UDP port")
    rest = datagrams[i:]
    send(rest)
    time.sleep(0.5)
    stopped = sup.stop()
    second = sup.runs[1]
    elapsed = time.time() - started
    check(stopped and second["rc"] == 0, f"SIGTERM: exit {second['rc']} (0), within TimeoutStopSec {timeout_stop:g} s")
    check(len(sup.runs) == 2, "no restart after the clean stop")
    err = open(second["err"], encoding="utf-8").read()
    out = open(second["out"], encoding="utf-8").read()
    # The report: the periodic one-line reports, then the final one.
    docs, pos, dec = [], 0, json.JSONDecoder()
    while pos < len(out):
        while pos < len(out) and out[pos].isspace():
            pos += 1
        if pos >= len(out):
            break
        doc, pos = dec.raw_decode(out, pos)
        docs.append(doc)
    check(len(docs) >= 1 and "estimate" in docs[-1], "the report printed at SIGTERM")
    report = docs[-1]

    n_before = len(kept_before)
    check(n_before >= 15, f"{n_before} observations in the state file at the kill")
    check(report["state"]["resumed"] == n_before, f"resumed {report['state']['resumed']} observations (the {n_before} written before the kill)")
    check(f"resumed {n_before} observations" in err, "the resume said on stderr: " + err.strip().splitlines()[0] if err.strip() else "(nothing)")
    check(kept_before == reference_obs[:n_before],
          "the observations before the kill are byte for byte the uninterrupted run's")
    final_state = open(state, encoding="utf-8").read().splitlines()
    check(final_state[0] == before_kill.splitlines()[0] and final_state[1:n_before + 1] == kept_before,
          "the state file kept its header and those observations")
    check(len(final_state) - 1 == report["counts"]["observations"],
          f"the state holds every observation ({len(final_state) - 1}, the report counts {report['counts']['observations']})")
    sent_after = sum(len(g[1]) for g in groups[i:])
    check(report["feed"]["lines"] == sent_after, f"loopback dropped nothing: {report['feed']['lines']} of {sent_after} lines")

    # The estimate against the uninterrupted run's. The interrupted run lacks the window in progress at the kill
    # (and any other the restart broke), and its later windows start at the restart's first pair instead of the
    # uninterrupted run's boundaries: averages of the same samples cut elsewhere. Dropping m of N observations of
    # scatter σ moves B (and C) by a quantity of standard deviation SE·√(m/(N−m)); re-cutting the windows moves
    # each later observation by at most its own part of the scatter that does not average out, about σ/√(samples)
    # per window, worth no more than one more lost observation. So: |ΔB| ≤ 4·SE_B·√((m+1)/(N−m−1)), with
    # m = N_reference − N_interrupted (at least 1).
    est, ref_est = report["single_course"], reference["single_course"]
    n_ref, n_int = reference["counts"]["observations"], report["counts"]["observations"]
    m = max(1, n_ref - n_int)
    for c in ("B", "C"):
        se = ref_est["std_errors"][c]
        tol = 4 * se * ((m + 1) / (n_ref - m - 1)) ** 0.5
        diff = abs(est["coefficients"][c] - ref_est["coefficients"][c])
        check(diff <= tol, f"{c}: {est['coefficients'][c]:.4f}° against the uninterrupted run's {ref_est['coefficients'][c]:.4f}°: "
                           f"{diff:.4f}° within {tol:.4f}° (SE {se:.4f}°, {n_int} of {n_ref} observations)")

    # The record holds the stored actualization (the killed run stored nothing).
    check(isinstance(report.get("stored_actualization"), int), "the report names the stored actualization")
    h = json.loads(run([BINNACLE, "history", "--vessel", "9074729", "--db", record, "--json"]).stdout)
    acts = [e for c in h["compasses"] for e in c["history"] if e["type"] == "actualization"]
    check(len(acts) == 1 and acts[0]["id"] == report["stored_actualization"]
          and abs(acts[0]["B"] - est["coefficients"]["B"]) < 1e-9 and abs(acts[0]["C"] - est["coefficients"]["C"]) < 1e-9,
          f"the record holds the one actualization stored, with the final B and C ({len(acts)} in the record)")
    check(elapsed < 60, f"the feed, the kill, the restart and the stop took {elapsed:.1f} s")
finally:
    shutil.rmtree(tmp, ignore_errors=True)

if failures:
    print(f"{len(failures)} check(s) failed", flush=True)
    sys.exit(1)
print("all checks passed")
