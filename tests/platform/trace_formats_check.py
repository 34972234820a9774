#!/usr/bin/python3
"""cli.trace_dram_simulator_formats: `bvhsim --trace DIR` writes, per DRAM
channel, a DRAMSys trace-player file (dram_channel_C.stl) and a Ramulator 2
LoadStoreTrace (ramulator_channel_C.trace). Both are parsed here by their own
formats' rules (DRAMSys's StlPlayer: '#' comments, "cycle: [(length)] read|write
hex-address"; Ramulator 2's LoadStoreTrace: exactly "LD|ST address" per line),
and every request of transactions.csv must be in them: the same count per
channel, in the same order, with the same request cycle, length, address and
direction (Ramulator's format has no times or lengths). The .stl header must
state the DRAM clock of the run's configuration, and the times of
transactions.csv and bandwidth.csv must be DRAM cycles at that clock (run with
scaled_down.json too, whose builder clock is not the DRAM's).

usage: trace_formats_check.py BVHSIM WORKDIR [BVHSIM OPTIONS...]
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys

STL_LINE = re.compile(r"^(\d+):\s+\((\d+)\)\s+(read|write)\s+0x([0-9a-fA-F]+)$")


def fail(msg):
    sys.exit(f"trace_formats_check: {msg}")


def main():
    bvhsim, work, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    trace = os.path.join(work, "trace")
    env = dict(os.environ, SC_COPYRIGHT_MESSAGE="DISABLE", BVHSIM_PROGRESS="0")
    run = subprocess.run([bvhsim] + extra + ["--fidelity", "transaction", "--no-sweep", "--camera-rays", "8",
                          "--random-rays", "64", "--trace", trace], capture_output=True, text=True, env=env)
    if run.returncode != 0:
        fail(f"bvhsim --trace failed ({run.returncode}): {run.stderr}")
    config = json.loads(subprocess.run([bvhsim] + extra + ["--print-config"], capture_output=True, text=True,
                                       env=env, check=True).stdout)
    channels = 2 * config["upper"]["ram_pairs"]
    mhz = 1e3 / config["dram"]["clock_period_ns"]

    with open(os.path.join(trace, "transactions.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail("transactions.csv holds no transaction")
    # Times: DRAM cycles at the DRAM clock (picoseconds, exact).
    period_ps = round(config["dram"]["clock_period_ns"] * 1000)
    for r in rows:
        if round(float(r["start_ns"]) * 1000) != int(r["start_cycle"]) * period_ps:
            fail(f"transactions.csv: start_ns {r['start_ns']} is not start_cycle {r['start_cycle']} DRAM cycles")
    with open(os.path.join(trace, "bandwidth.csv")) as f:
        for w in csv.DictReader(f):
            if round(float(w["window_start_ns"]) * 1000) != int(w["window_start_cycle"]) * period_ps:
                fail(f"bandwidth.csv: window_start_ns {w['window_start_ns']} is not window_start_cycle "
                     f"{w['window_start_cycle']} DRAM cycles")
    by_channel = {c: [r for r in rows if int(r["channel"]) == c] for c in range(channels)}
    if sum(len(v) for v in by_channel.values()) != len(rows):
        fail("transactions.csv names a channel the configuration does not have")
    names = {f for f in os.listdir(trace) if f.endswith((".stl", ".trace"))}
    expected = {f"dram_channel_{c}.stl" for c in range(channels)} | {f"ramulator_channel_{c}.trace"
                                                                      for c in range(channels)}
    if names != expected:
        fail(f"the trace folder holds {sorted(names)}, expected {sorted(expected)}")

    checked = 0
    for c in range(channels):
        csv_rows = by_channel[c]
        with open(os.path.join(trace, f"dram_channel_{c}.stl")) as f:
            lines = f.read().splitlines()
        header = [l for l in lines if l.startswith("#")]
        clock = [l for l in header if "clkMhz" in l]
        if not clock or not re.search(r'"clkMhz": %g\b' % mhz, clock[0]) or \
                not re.search(r"period %g ns" % config["dram"]["clock_period_ns"], clock[0]):
            fail(f"dram_channel_{c}.stl: the header does not state the DRAM clock "
                 f"({config['dram']['clock_period_ns']} ns, {mhz:g} MHz): {header}")
        stl = []
        for n, line in enumerate(lines, 1):
            if len(line) <= 1 or line.startswith("#"):  # StlPlayer skips these
                continue
            m = STL_LINE.match(line)
            if not m:
                fail(f"dram_channel_{c}.stl line {n}: not an STL request: {line!r}")
            stl.append((int(m[1]), int(m[2]), m[3], int(m[4], 16)))
        with open(os.path.join(trace, f"ramulator_channel_{c}.trace")) as f:
            ram = []
            for n, line in enumerate(f.read().splitlines(), 1):
                tokens = line.split(" ")
                if len(tokens) != 2 or tokens[0] not in ("LD", "ST") or not tokens[1].startswith("0x"):
                    fail(f"ramulator_channel_{c}.trace line {n}: not a LoadStoreTrace line: {line!r}")
                ram.append((tokens[0], int(tokens[1], 16)))
        if len(stl) != len(csv_rows) or len(ram) != len(csv_rows):
            fail(f"channel {c}: {len(csv_rows)} requests in transactions.csv, {len(stl)} in the .stl, "
                 f"{len(ram)} in the Ramulator trace")
        for i, r in enumerate(csv_rows):
            want = (int(r["request_cycle"]), int(r["bytes"]), "write" if r["op"] == "W" else "read",
                    int(r["address"], 16))
            if stl[i] != want:
                fail(f"channel {c} request {i}: transactions.csv {want}, .stl {stl[i]}")
            if ram[i] != ("ST" if r["op"] == "W" else "LD", want[3]):
                fail(f"channel {c} request {i}: transactions.csv {want}, Ramulator {ram[i]}")
            checked += 1
    used = sum(1 for c in range(channels) if by_channel[c])
    if used < 2 or not any(r["op"] == "W" for r in rows) or not any(r["op"] == "R" for r in rows):
        fail(f"the run exercised too little: {used} channels used, reads and writes {set(r['op'] for r in rows)}")
    print(f"ok: {checked} requests on {used} of {channels} channels in both formats")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
