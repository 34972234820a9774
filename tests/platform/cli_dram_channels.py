"""--dram-channels all|used (issue 21, item 3): which DRAM channels the energy
prices. The default (all) charges every channel's background, idle ones
included; `used` only the channels the build used. The total energy of a
`used` run is the figure an `all` run states beside its total ("pricing only
the N channels the build used X mJ"), the JSON's
energy_by_dram_channels.used.total, and the summary's `priced` row says which
pricing it is.

Usage: cli_dram_channels.py BVHSIM WORKDIR
"""
import json
import os
import re
import subprocess
import sys


def run(bvhsim, work, name, *extra):
    path = os.path.join(work, name + ".json")
    p = subprocess.run([bvhsim, "default", "--fidelity", "transaction", "--no-sweep", "--no-traversal", "--json", path,
                        *extra], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{name}: exit {p.returncode}\n{p.stdout}{p.stderr}")
    with open(path) as f:
        return p.stdout, json.load(f)["hardware"][0]["cost"]


def expect(cond, msg):
    if not cond:
        sys.exit("FAIL: " + msg)


def main():
    bvhsim, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    out_all, all_ = run(bvhsim, work, "all")
    out_used, used = run(bvhsim, work, "used", "--dram-channels", "used")
    _, default = run(bvhsim, work, "default_is_all", "--dram-channels", "all")

    p_all, p_used = all_["priced"], used["priced"]
    expect(p_all["dram_channels"] == "all" and p_used["dram_channels"] == "used",
           f"priced.dram_channels: {p_all['dram_channels']}, {p_used['dram_channels']}")
    total, n_used = p_all["dram_channels_total"], p_all["dram_channels_used"]
    expect(total == 4 and 0 < n_used < total,
           f"R 2 has 4 channels, some idle on the default scene: {n_used} of {total} used")
    expect(p_all["dram_channels_priced"] == total and p_used["dram_channels_priced"] == n_used,
           f"channels priced: {p_all['dram_channels_priced']}, {p_used['dram_channels_priced']}")

    # The summary says which.
    for out, n, how in ((out_all, total, "all, used or not"), (out_used, n_used, "those the build used")):
        want = rf"priced +R 2, S [12], P 4, T 8[^;\n]*; DRAM: {n} of {total} channels \({re.escape(how)}\)"
        expect(re.search(want, out), f"no '{want}' in:\n{out}")

    # The total changes as the `all` run states, and only by the idle channels' DRAM energy.
    e_all, e_used = all_["energy_mj"], used["energy_mj"]
    expect(e_used["total"] < e_all["total"], f"used {e_used['total']} mJ is not below all {e_all['total']} mJ")
    expect(abs(e_used["total"] - all_["energy_by_dram_channels"]["used"]["total"]) < 1e-9,
           f"used total {e_used['total']} != the all run's energy_by_dram_channels.used {all_['energy_by_dram_channels']}")
    expect(abs(e_all["total"] - used["energy_by_dram_channels"]["all"]["total"]) < 1e-9,
           "the used run's energy_by_dram_channels.all is not the all run's total")
    # An idle channel has no accesses: what it costs is its background and refresh.
    idle = e_all["dram"]["total"] - e_used["dram"]["total"]
    expect(e_all["dram"]["background"] > e_used["dram"]["background"], "the background did not fall")
    for part in ("activate", "read", "write"):
        expect(e_all["dram"][part] == e_used["dram"][part], f"DRAM {part} energy changed: it is the used channels'")
    expect(idle > 0 and abs((e_all["total"] - e_used["total"]) - idle) < 1e-9,
           f"the totals differ by {e_all['total'] - e_used['total']} mJ, the DRAM by {idle} mJ")
    m = re.search(r"pricing only the (\d+) channels the build used ([0-9.]+) mJ", out_all)
    expect(m and int(m.group(1)) == n_used, f"the all run's summary states no used-channels total:\n{out_all}")
    m2 = re.search(r"energy per build +([0-9.]+) mJ", out_used)
    expect(m2 and m2.group(1) == m.group(2), f"used run's total {m2 and m2.group(1)} != the stated {m.group(2)}")
    m3 = re.search(r"pricing all (\d+) channels ([0-9.]+) mJ", out_used)
    m4 = re.search(r"energy per build +([0-9.]+) mJ", out_all)
    expect(m3 and int(m3.group(1)) == total and m3.group(2) == m4.group(1),
           f"the used run's summary does not state the all total {m4 and m4.group(1)}:\n{out_used}")
    expect(default["energy_mj"]["total"] == e_all["total"], "--dram-channels all is not the default")

    # Refused: another value, and the option where nothing is priced.
    bad = subprocess.run([bvhsim, "--dram-channels", "some"], capture_output=True, text=True)
    expect(bad.returncode != 0 and "--dram-channels" in bad.stderr + bad.stdout, f"'some' accepted: {bad.stderr}")
    ref = subprocess.run([bvhsim, "--builder", "reference", "--dram-channels", "used"], capture_output=True, text=True)
    expect(ref.returncode == 1 and "--dram-channels needs --builder hw" in ref.stderr, f"reference: {ref.stderr}")
    print(f"ok: all {e_all['total']:.4f} mJ ({total} channels), used {e_used['total']:.4f} mJ ({n_used} channels)")


if __name__ == "__main__":
    main()
