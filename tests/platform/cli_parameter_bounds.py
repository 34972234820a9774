"""Issue 23 item 2: the CLI and the configuration reader refuse the same
values with the same words, the range of the key's row in
models/parameters/parameters.def (bvhsim --print-parameters). For every key with
an option and a range, a value just outside each bound, given once as the
option and once in a --config file, exits 2 both times with one message,
"KEY = V (OPTION): must be in [LO, HI]"; the bound itself is accepted both ways
where no other key limits it. A bound at the edge of the option's type (0 of an
unsigned, 2^32 - 1) has no value beyond it to try: the type refuses it first.

Usage: cli_parameter_bounds.py BVHSIM WORKDIR
"""
import json
import os
import re
import subprocess
import sys

U32_MAX = 4294967295
# Bounds another key lowers in the standard configuration (run_config.cpp's
# "ranges that depend on another key"): the bound alone is refused there.
TIED = {("build.max_leaf", "hi"), ("subtree.buffer_capacity", "lo"), ("upper.handoff_threshold", "hi"),
        ("upper.prim_record_bytes", "hi")}
# Options refused without another (cli/options.cpp's conflicts): given with it.
NEEDS = {"--trace-window": ["--trace"]}


def nest(key, value):
    out = d = {}
    *head, last = key.split(".")
    for k in head:
        d = d.setdefault(k, {})
    d[last] = value
    return out


def outside(row, side):
    lo, hi = row["range"]
    if row["type"] in ("whole", "whole64"):
        v = lo - 1 if side == "lo" else hi + 1
        return None if v < 0 or (row["type"] == "whole" and v > U32_MAX) else v
    b = lo if side == "lo" else hi
    step = max(abs(b), 1e-6) * 1e-3
    return b - step if side == "lo" else b + step


def main():
    bvhsim, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    rows = json.loads(subprocess.run([bvhsim, "--print-parameters"], capture_output=True, text=True,
                                     check=True).stdout)
    env = dict(os.environ, SC_COPYRIGHT_MESSAGE="DISABLE")

    def run(*args):
        return subprocess.run([bvhsim, *args, "--print-config"], capture_output=True, text=True, env=env,
                              timeout=60)

    def both(row, value):
        cfg = os.path.join(work, "v.json")
        with open(cfg, "w") as f:
            json.dump(nest(row["key"], value), f)
        extra = [a for o in NEEDS.get(row["option"], []) for a in (o, os.path.join(work, "dir"))]
        return (run(row["option"], repr(value) if isinstance(value, float) else str(value), *extra),
                run("--config", cfg, *extra))

    tried = 0
    failures = []
    for row in rows:
        if not row["option"] or row["range"] is None:
            continue
        for side in ("lo", "hi"):
            v = outside(row, side)
            if v is None:
                continue
            tried += 1
            cli, conf = both(row, v)
            pattern = rf"{re.escape(row['key'])} = \S+ \({re.escape(row['option'])}\): must be in \[[^]]+\]"
            m_cli, m_conf = re.search(pattern, cli.stderr), re.search(pattern, conf.stderr)
            if cli.returncode != 2 or conf.returncode != 2 or not m_cli or not m_conf:
                failures.append(f"{row['key']} = {v}: option exit {cli.returncode} ({cli.stderr.strip()}), "
                                f"--config exit {conf.returncode} ({conf.stderr.strip()})")
                continue
            if m_cli.group(0) != m_conf.group(0):
                failures.append(f"{row['key']} = {v}: the option says '{m_cli.group(0)}', "
                                f"--config '{m_conf.group(0)}'")
            lo, hi = row["range"]
            said = m_cli.group(0).rsplit("must be in ", 1)[1]
            if not said.startswith("[") or (isinstance(lo, int) and said != f"[{lo}, {hi}]"):
                failures.append(f"{row['key']}: the message's range {said} is not the table's [{lo}, {hi}]")
            # The bound itself is accepted, as an option and in a file.
            if (row["key"], side) in TIED:
                continue
            b = lo if side == "lo" else hi
            for p, how in zip(both(row, b), ("the option", "--config")):
                if p.returncode != 0:
                    failures.append(f"{row['key']} = {b} (its bound) refused by {how}: {p.stderr.strip()}")
    if tried < 20:
        failures.append(f"only {tried} values tried: the table lost its options or ranges")
    for f in failures:
        print("FAIL:", f)
    print(f"{tried} values just outside a bound, each refused alike by the option and --config")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
