"""cost.tech_nm and the trace's power per window (issue 25, item 4).

At cost.tech_nm 28 the summary prints Viitanen et al.'s 5.9 mm2 per standard
subtree builder and names the rule; against the 65 nm run of the same build
the area and the leakage scale by (28/65)^2, the FP and buffer energy by the
rule's energy factor, and the DRAM's energy not at all. bandwidth.csv's power
columns: a channel's DRAM power is its standby plus energy in proportion to
its bytes; the logic's is its leakage outside the builds and the build's
average power (the JSON's FP, buffer and leakage energy over its time) inside.

Usage: cli_tech_power.py BVHSIM WORKDIR
"""
import csv
import json
import os
import re
import subprocess
import sys


def expect(cond, msg):
    if not cond:
        sys.exit("FAIL: " + msg)


def run(bvhsim, work, name, nm):
    cfg = os.path.join(work, name + "_config.json")
    with open(cfg, "w") as f:
        json.dump({"cost": {"tech_nm": nm}}, f)
    path, trace = os.path.join(work, name + ".json"), os.path.join(work, name + "_trace")
    p = subprocess.run([bvhsim, "default", "--config", cfg, "--fidelity", "transaction", "--no-sweep",
                        "--no-traversal", "--json", path, "--trace", trace], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{name}: exit {p.returncode}\n{p.stdout}{p.stderr}")
    with open(path) as f:
        return p.stdout, json.load(f)["hardware"][0]["cost"], trace


def close(a, b, rel=1e-9):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


def main():
    bvhsim, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    out65, c65, _ = run(bvhsim, work, "nm65", 65)
    out28, c28, trace = run(bvhsim, work, "nm28", 28)

    m = re.search(r"area \(28 nm\) +([0-9.]+) mm2: \d+ x ([0-9.]+) per subtree builder", out28)
    expect(m, f"no 'area (28 nm) ... per subtree builder' row in:\n{out28}")
    expect(m.group(2) in ("5.90", "5.92", "5.91", "5.89"), f"{m.group(2)} mm2 per subtree builder, not 5.9")
    expect(re.search(r"technology +28 nm: area x \(28/65\)\^2 = 0\.186 \(Viitanen", out28),
           f"the summary does not name the rule:\n{out28}")
    expect("DRAM energy, leakage per mm2 and the clock not scaled" in out28, "what does not scale is not said")
    expect(re.search(r"area \(65 nm\) ", out65) and re.search(r"technology +65 nm: area x \(65/65\)\^2 = 1\.000", out65),
           f"the 65 nm run's rows:\n{out65}")

    t = c28["technology"]
    expect(t["tech_nm"] == 28 and c65["technology"]["tech_nm"] == 65, "JSON technology.tech_nm")
    area = (28 / 65) ** 2
    expect(close(t["area_factor"], area), f"area factor {t['area_factor']}")
    a65, a28 = c65["area_mm2"], c28["area_mm2"]
    expect(close(a28["total"], a65["total"] * area) and
           close(a28["subtree_builder"]["total"], a65["subtree_builder"]["total"] * area), "area not x (28/65)^2")
    e65, e28 = c65["energy_mj"], c28["energy_mj"]
    expect(close(e28["fp"], e65["fp"] * t["energy_factor"]), f"FP {e28['fp']} vs {e65['fp']}")
    expect(close(e28["primitive_buffers"], e65["primitive_buffers"] * t["energy_factor"]), "buffer energy")
    expect(close(e28["leakage"], e65["leakage"] * area), "leakage not with the area")
    expect(close(e28["dram"]["total"], e65["dram"]["total"]), "the DRAM's energy scaled")
    expect(e28["total"] < e65["total"], "28 nm costs no less")

    # Power per window.
    with open(os.path.join(trace, "bandwidth.csv")) as f:
        rows = list(csv.DictReader(f))
    expect(rows and "dram_power_W" in rows[0] and "logic_power_W" in rows[0], "no power columns")
    idle = {float(r["dram_power_W"]) for r in rows if int(r["read_bytes"]) + int(r["write_bytes"]) == 0}
    expect(len(idle) == 1 and min(idle) > 0, f"an idle channel's power is its standby, once: {sorted(idle)[:5]}")
    standby = idle.pop()
    # (9 significant digits: to a few nW of about 1 W, so windows of at least 1000 bytes)
    per_byte = {(float(r["dram_power_W"]) - standby) / int(r["read_bytes"])
                for r in rows if int(r["read_bytes"]) >= 1000 and int(r["write_bytes"]) == 0}
    expect(per_byte and max(per_byte) - min(per_byte) <= 1e-4 * max(per_byte),
           f"read-only windows' power not in proportion to their bytes: {sorted(per_byte)[:3]}")
    logic = [float(r["logic_power_W"]) for r in rows]
    seconds = c28["seconds"]
    leak_w, build_w = e28["leakage"] * 1e-3 / seconds, (e28["fp"] + e28["primitive_buffers"] + e28["leakage"]) * 1e-3 / seconds
    expect(close(min(logic), leak_w, 1e-6), f"outside a build the logic leaks only: {min(logic)} vs {leak_w} W")
    expect(close(max(logic), build_w, 1e-6), f"inside, the build's average: {max(logic)} vs {build_w} W")
    expect(all(leak_w * (1 - 1e-6) <= x <= build_w * (1 + 1e-6) for x in logic), "a window's logic power out of range")
    # The estimate level prices its area at the same node (it was priced at 65 nm whatever cost.tech_nm said).
    cfg = os.path.join(work, "nm28_config.json")
    est_path = os.path.join(work, "nm28_estimate.json")
    p = subprocess.run([bvhsim, "default", "--config", cfg, "--fidelity", "estimate", "--no-sweep", "--no-traversal",
                        "--json", est_path], capture_output=True, text=True)
    expect(p.returncode == 0, f"estimate level at 28 nm: exit {p.returncode}\n{p.stderr}")
    with open(est_path) as f:
        est = json.load(f)["hardware"][0]["cost"]
    expect(est["technology"]["tech_nm"] == 28, f"the estimate level's technology: {est['technology']}")
    expect(close(est["area_mm2"]["total"], c28["area_mm2"]["total"]),
           f"the estimate level's area {est['area_mm2']['total']} mm2, the simulated level's {c28['area_mm2']['total']}")
    print(f"ok: {m.group(2)} mm2 per subtree builder at 28 nm; standby {standby:.3f} W per channel; "
          f"logic {leak_w:.4f}..{build_w:.4f} W")


if __name__ == "__main__":
    main()
