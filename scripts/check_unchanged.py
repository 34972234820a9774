#!/usr/bin/env python3
"""Prove that a change left the hardware model's behaviour alone.

  check_unchanged.py record BVHSIM OUT.json [--scenes-dir DIR] [--only NAME ...]
  check_unchanged.py compare BASE.json NEW.json
  check_unchanged.py golden BVHSIM SCENE FILE [--update [--args "OPTIONS"]] [--config C] [--scenes-dir DIR]

`record` runs one bvhsim binary on every shared scene (DIR/*.glb, by default
../shared/scenes relative to the repository) and every built-in scene, at the
transaction and the detailed level in one run (`--fidelity both`, which also
checks that the two levels build the same tree), and writes per scene and
level: the build cycles, the DRAM bytes read and written, every integer
counter of the level's JSON block (the channels' commands, the upper and
subtree builders' counts, the cost model's operation counts), and a SHA-256 of
the tree (`--tree-out`). The traversal runs on the scenes below
TRAVERSAL_MAX_TRIANGLES (its hits, reads and cycles are recorded too); the
bigger ones use `--no-traversal` to keep the whole record to minutes. The
sweep tree is skipped (`--no-sweep`): it is not the model.

`golden` is the golden-statistics test (ctest GoldenStatistics.*, files in
tests/golden/): it runs SCENE at the detailed level alone (`--fidelity
detailed`, the reference level, which no knob but the hardware's may move)
and compares every integer of its report (cycles, DRAM bytes per channel and
initiator, the DDR commands, every unit counter, the traversal's counts) and
the tree's digest with FILE, exiting 1 with one line per difference.
The run's other options (`--no-traversal` on big scenes, an animation's
frames) are kept in FILE. `--update` writes FILE instead: a change that moves a golden statistic
updates the file in the same commit and says why in its message.

`compare` exits 0 when the two records are equal, else 1 with one line per
scene, level and field that differs (or a scene missing on one side; with
`--common` only the scenes both hold are compared, for a quick record of a few
scenes made with `--only` against a whole one).
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SCENES_DIR = os.path.normpath(os.path.join(REPO, "..", "shared", "scenes"))

# Above this many triangles the traversal stub (a few seconds of brute-force
# checks on the biggest scenes) is left out; the build is what a model change
# moves. 150k keeps the traversal on 23 of the 28 shared scenes.
TRAVERSAL_MAX_TRIANGLES = 150_000

# Floats in the level block (activities, energies, host times) are derived from
# the integer counters or are the host's own time; only integers are compared.
IGNORED_KEYS = {"host_seconds"}


def builtin_scenes(bvhsim):
    out = subprocess.run([bvhsim, "--list-scenes"], check=True, capture_output=True, text=True).stdout
    # A parametrised generator (`scan:N`) is not one scene; its fixed sizes are listed on their own.
    return [line.split()[0] for line in out.splitlines() if line.strip() and ":" not in line.split()[0]]


def integer_leaves(value, path, into):
    """Flatten every integer leaf (not bool) of a JSON value into path -> int."""
    if isinstance(value, dict):
        for key in sorted(value):
            if key not in IGNORED_KEYS:
                integer_leaves(value[key], f"{path}.{key}" if path else key, into)
    elif isinstance(value, list):
        for index, item in enumerate(value):
            integer_leaves(item, f"{path}[{index}]", into)
    elif isinstance(value, int) and not isinstance(value, bool):
        into[path] = value
    elif isinstance(value, str) and path.endswith("fidelity"):
        into[path] = value
    return into


def run_scene(bvhsim, scene, workdir, traversal):
    json_path = os.path.join(workdir, "run.json")
    tree_path = os.path.join(workdir, "tree.json")
    args = [bvhsim, scene, "--fidelity", "both", "--no-sweep", "--json", json_path, "--tree-out", tree_path]
    started = time.monotonic()
    first = subprocess.run(args if traversal else args + ["--no-traversal"], capture_output=True, text=True)
    seconds = time.monotonic() - started
    record = {"exit_code": first.returncode, "host_seconds": round(seconds, 2)}
    if first.returncode != 0:
        record["stderr"] = first.stderr.strip().splitlines()[-1:] if first.stderr else []
        return record
    with open(json_path) as f:
        report = json.load(f)
    with open(tree_path, "rb") as f:
        record["tree_sha256"] = hashlib.sha256(f.read()).hexdigest()
    record["triangles"] = report.get("triangles")
    record["levels"] = {}
    for level in report.get("hardware", []):
        record["levels"][level["fidelity"]] = {
            "cycles": level["cycles"],
            "dram_bytes_read": level["dram"]["bytes_read"],
            "dram_bytes_written": level["dram"]["bytes_written"],
            "counters": integer_leaves(level, "", {}),
        }
    if report.get("traversal"):
        record["traversal"] = integer_leaves(report["traversal"], "", {})
    return record


def load_manifest_sizes(scenes_dir):
    """Triangles per shared scene, from the folder's MANIFEST.tsv."""
    sizes = {}
    manifest = os.path.join(scenes_dir, "MANIFEST.tsv")
    if os.path.exists(manifest):
        with open(manifest) as f:
            next(f, None)
            for line in f:
                fields = line.rstrip("\n").split("\t")
                if len(fields) >= 2 and fields[1].isdigit():
                    sizes[os.path.join(scenes_dir, fields[0])] = int(fields[1])
    return sizes


def golden_record(bvhsim, scene, config, extra, described=None):
    """The detailed level's statistics of one scene, flat: path -> value.
    `described`, a dict, receives the report's "hardware_statistics" block
    (bvhsim's registry of its statistics: path -> unit, kind, description)."""
    with tempfile.TemporaryDirectory(prefix="golden.") as workdir:
        json_path = os.path.join(workdir, "run.json")
        tree_path = os.path.join(workdir, "tree.json")
        args = [bvhsim, scene, "--fidelity", "detailed", "--no-sweep", "--json", json_path,
                "--tree-out", tree_path]
        if config:
            args += ["--config", config]
        args += extra
        run = subprocess.run(args, capture_output=True, text=True,
                             env=dict(os.environ, BVHSIM_PROGRESS="0"))
        if run.returncode != 0:
            sys.exit(f"check_unchanged: {scene}: bvhsim exited {run.returncode}: {run.stderr.strip()[-500:]}")
        with open(json_path) as f:
            report = json.load(f)
        with open(tree_path, "rb") as f:
            flat = {"tree_sha256": hashlib.sha256(f.read()).hexdigest(), "triangles": report.get("triangles")}
    if described is not None:
        described.update(report.get("hardware_statistics") or {})
    levels = report.get("hardware", [])
    if len(levels) != 1 or levels[0].get("fidelity") != "detailed":
        sys.exit(f"check_unchanged: {scene}: expected one detailed level in the report")
    for key, value in integer_leaves(levels[0], "", {}).items():
        if not key.startswith("config."):  # the configuration is the input, not a statistic
            flat[key] = value
    for key, value in integer_leaves(report.get("traversal") or {}, "", {}).items():
        flat[f"traversal.{key}"] = value
    return flat


def difference_line(scene, key, want, got, about, file):
    """One differing statistic, with its unit and description when bvhsim's
    registry has them; one the file lacks but the registry describes is a new
    statistic (the file is updated in the commit that adds it), not a moved one."""
    line = f"{scene}: {key}: {want} -> {got}"
    if about:
        line += f" {about.get('unit')} ({about.get('description')})"
        if want is None:
            line += f"; a new statistic, not yet in {os.path.basename(file)}"
    return line


def golden(args):
    bvhsim = os.path.abspath(args.bvhsim)
    scene = args.scene
    if not os.path.exists(scene) and os.path.exists(os.path.join(args.scenes_dir, scene)):
        scene = os.path.join(args.scenes_dir, scene)
    if args.update:
        extra = args.args.split() if args.args else []
    else:
        with open(args.file) as f:
            kept = json.load(f)
        extra = kept.get("args", [])
    described = {}
    got = golden_record(bvhsim, scene, args.config, extra, described)
    if args.update:
        tmp = args.file + ".tmp"
        with open(tmp, "w") as f:
            json.dump({"format": "bvhsim-golden-1", "scene": args.scene, "args": extra, "statistics": got},
                      f, indent=1, sort_keys=True)
            f.write("\n")
        os.replace(tmp, args.file)
        print(f"check_unchanged: {args.file}: {len(got)} statistics of {args.scene} written")
        return 0
    want = kept["statistics"]
    differences = [difference_line(args.scene, key, want.get(key), got.get(key), described.get(key), args.file)
                   for key in sorted(set(want) | set(got)) if want.get(key) != got.get(key)]
    for line in differences[: args.max_lines]:
        print(line)
    if args.expect_difference:
        # The test that the check can fail: a changed configuration must be seen.
        print(f"check_unchanged: {args.scene}: {len(differences)} statistics differ, as expected"
              if differences else f"check_unchanged: {args.scene}: no statistic moved, though one should have")
        return 0 if differences else 1
    if differences:
        print(f"check_unchanged: {len(differences)} of {len(want)} golden statistics of {args.scene} differ "
              f"(a change that moves them updates {os.path.relpath(args.file, REPO)} with --update "
              "and says why in its commit message)")
        return 1
    print(f"check_unchanged: {args.scene}: all {len(want)} golden statistics equal")
    return 0


def record(args):
    bvhsim = os.path.abspath(args.bvhsim)
    if not os.access(bvhsim, os.X_OK):
        sys.exit(f"check_unchanged: {args.bvhsim}: not an executable bvhsim binary")
    scenes_dir = os.path.abspath(args.scenes_dir)
    if not os.path.isdir(scenes_dir):
        sys.exit(f"check_unchanged: {args.scenes_dir}: no such scene folder")
    sizes = load_manifest_sizes(scenes_dir)
    shared = sorted(os.path.join(scenes_dir, n) for n in os.listdir(scenes_dir) if n.endswith(".glb"))
    # Built-in scenes over the limit by their documented size (--list-scenes).
    big_builtins = {"room", "scan-1m"}
    scenes = shared + builtin_scenes(bvhsim)
    if args.only:
        scenes = [s for s in scenes if os.path.basename(s) in args.only or s in args.only]
    results = {}
    total_started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="check_unchanged.") as workdir:
        for index, scene in enumerate(scenes, 1):
            name = os.path.basename(scene)
            big = sizes.get(scene, 0) > TRAVERSAL_MAX_TRIANGLES or scene in big_builtins
            results[name] = run_scene(bvhsim, scene, workdir, traversal=not big)
            r = results[name]
            status = "ok" if r["exit_code"] == 0 else f"exit {r['exit_code']}"
            print(f"[{index}/{len(scenes)}] {name}: {status}, {r['host_seconds']} s", file=sys.stderr, flush=True)
    out = {"format": "bvhsim-unchanged-1", "bvhsim": bvhsim,
           "seconds": round(time.monotonic() - total_started, 1), "scenes": results}
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(out, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, args.out)
    print(f"check_unchanged: {len(results)} scenes in {out['seconds']} s -> {args.out}", file=sys.stderr)
    return 0


def flatten_scene(record_of_scene):
    flat = {"exit_code": record_of_scene.get("exit_code"), "tree_sha256": record_of_scene.get("tree_sha256")}
    for level, values in record_of_scene.get("levels", {}).items():
        for key, value in values.items():
            if key == "counters":
                for ckey, cvalue in value.items():
                    flat[f"{level}.{ckey}"] = cvalue
            else:
                flat[f"{level}.{key}"] = value
    for key, value in record_of_scene.get("traversal", {}).items():
        flat[f"traversal.{key}"] = value
    return flat


def compare(args):
    with open(args.base) as f:
        base = json.load(f)["scenes"]
    with open(args.new) as f:
        new = json.load(f)["scenes"]
    differences = []
    levels_compared = 0
    scenes = sorted(set(base) & set(new)) if args.common else sorted(set(base) | set(new))
    for scene in scenes:
        if scene not in new or scene not in base:
            differences.append(f"{scene}: only in {'base' if scene in base else 'new'}")
            continue
        a, b = flatten_scene(base[scene]), flatten_scene(new[scene])
        levels_compared += len(base[scene].get("levels", {}))
        for key in sorted(set(a) | set(b)):
            if a.get(key) != b.get(key):
                differences.append(f"{scene}: {key}: {a.get(key)} -> {b.get(key)}")
    shown = differences[: args.max_lines]
    for line in shown:
        print(line)
    if len(differences) > len(shown):
        print(f"... and {len(differences) - len(shown)} more")
    scenes = len(scenes)
    if differences:
        print(f"check_unchanged: {len(differences)} differences over {scenes} scenes")
        return 1
    print(f"check_unchanged: {scenes} scenes, {levels_compared} scene-levels: all equal "
          "(tree digests, cycles, DRAM bytes, every integer counter)")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    rec = sub.add_parser("record", help="run BVHSIM on every scene and write OUT")
    rec.add_argument("bvhsim")
    rec.add_argument("out")
    rec.add_argument("--scenes-dir", default=DEFAULT_SCENES_DIR)
    rec.add_argument("--only", nargs="*", help="scene names (file name or built-in) to restrict to")
    cmp = sub.add_parser("compare", help="compare two records; non-zero exit on any difference")
    cmp.add_argument("base")
    cmp.add_argument("new")
    cmp.add_argument("--max-lines", type=int, default=200)
    cmp.add_argument("--common", action="store_true",
                     help="compare only the scenes both records hold (a quick record made with --only)")
    gold = sub.add_parser("golden", help="the detailed level of SCENE against the golden FILE (or --update it)")
    gold.add_argument("bvhsim")
    gold.add_argument("scene")
    gold.add_argument("file")
    gold.add_argument("--update", action="store_true", help="write FILE from this run")
    gold.add_argument("--config", help="a configuration file for the run (a test that must see a difference)")
    gold.add_argument("--args", help="with --update: more bvhsim options, kept in FILE (e.g. '--no-traversal')")
    gold.add_argument("--scenes-dir", default=DEFAULT_SCENES_DIR)
    gold.add_argument("--max-lines", type=int, default=40)
    gold.add_argument("--expect-difference", action="store_true",
                      help="succeed only if some statistic differs (with --config: the check can fail)")
    args = parser.parse_args()
    return {"record": record, "compare": compare, "golden": golden}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
