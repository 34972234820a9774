"""What every script in scripts/ shares: how a scene is named, where the
paper's figures and the stand-in scenes are, and a progress line on stderr.

Scenes, in every script (sweep.py, bench_dram.py, calibrate.py, cost_tables.py,
bench_speed.py, fidelity_table.py, paper_tables.py):
  - a name with a '/' is a path (relative to the working directory, or for a
    grid's scenes to the grid file's folder);
  - a .glb/.gltf name without a '/' is a file in the scenes folder
    (../shared/scenes beside the clone, or the script's --scenes/--scenes-dir);
  - anything else is a built-in scene name (bvhsim --list-scenes), passed on
    as it is.
"""
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(ROOT, "..", "shared")
SCENES_DIR = os.path.join(SHARED, "scenes")
PAPER_FIGURES = os.path.join(SHARED, "paper", "paper_figures.json")
# The one map of the paper's scenes to ours (also compiled into bvhsim: platform/CMakeLists.txt).
STANDINS = os.path.join(ROOT, "platform", "report", "paper_standins.json")


def is_scene_file_name(scene):
    return "/" not in scene and scene.lower().endswith((".glb", ".gltf"))


def scene_argument(scene, scenes_dir=None, base=None):
    """What to give bvhsim for `scene` (the rule in the module's docstring)."""
    if not isinstance(scene, str) or not scene:
        raise ValueError(f"{scene!r}: expected a scene name or path (a non-empty string)")
    if "/" in scene:
        return os.path.abspath(os.path.join(base, scene) if base else scene)
    if is_scene_file_name(scene):
        return os.path.abspath(os.path.join(scenes_dir or SCENES_DIR, scene))
    return scene


def missing_scene(arg):
    """An error message when `arg` (from scene_argument) names a file that is not there."""
    if arg.startswith("/") and not os.path.isfile(arg):
        return f"{arg} does not exist" if not os.path.exists(arg) else f"{arg} is not a file"
    return None


def load_json(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path}: cannot read {what} ({e.strerror})")
    except json.JSONDecodeError as e:
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path}: {what} is not JSON ({e})")


def load_paper():
    """../shared/paper/paper_figures.json: the paper's figures, typed in once."""
    return load_json(PAPER_FIGURES, "the paper's figures (../shared/paper beside the clone)")


def standins():
    """[{"paper": "Dragon", "scene": "stanford_dragon_871k.glb", "same_model": true}, ...] in table order."""
    return load_json(STANDINS, "the stand-in scene map")["standins"]


def standin_map():
    return {s["paper"]: s["scene"] for s in standins()}


def paper_label(name, paper):
    """'Dragon (871k)': the paper's scene with its triangle count from Table 1, where it has one."""
    t = paper["table1_build"]["scenes"].get(name, {}).get("triangles_text")
    return f"{name} ({t})" if t else name


class ProgressLine:
    """A progress line on stderr: redrawn in place on a terminal, one line per
    step otherwise (a log keeps them all). Steps of a known total show `k/N`."""

    def __init__(self, prog, total=None, stream=None):
        self.prog, self.total, self.done = prog, total, 0
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty()
        self.t0 = time.monotonic()

    def step(self, what):
        """One step done (or started): `what` names it."""
        self.done += 1
        count = f"{self.done}/{self.total}" if self.total else f"{self.done}"
        msg = f"{self.prog}: {count} {what} ({time.monotonic() - self.t0:.0f} s)"
        self.stream.write(("\r\x1b[K" + msg) if self.tty else msg + "\n")
        self.stream.flush()

    def finish(self):
        if self.tty:
            self.stream.write("\r\x1b[K")
        self.stream.write(f"{self.prog}: {self.done} run(s) in {time.monotonic() - self.t0:.0f} s\n")
        self.stream.flush()


def print_parameters(build, who):
    """Every configuration key as bvhsim describes it (bvhsim --print-parameters,
    made from models/parameters/parameters.def): a list of objects with key,
    value, option, type, range, range_reason, kind and source. Exits naming
    `who` (the script) when the program cannot be run or fails."""
    exe = os.path.join(build, "platform", "bvhsim")
    try:
        r = subprocess.run([exe, "--print-parameters"], capture_output=True, text=True, timeout=60)
    except OSError as e:
        sys.exit(f"{who}: {exe}: cannot run ({e.strerror}); build it first or give --build DIR")
    if r.returncode != 0:
        sys.exit(f"{who}: {exe} --print-parameters failed ({r.returncode}): {r.stderr.strip()}")
    return json.loads(r.stdout)


def write_generated(text, out_file, out_dir, check, remedy):
    """A file of docs/generated/ (its path `out_file`): with `check`, 0 if it
    holds `text` and 1 (saying `remedy`) if not; with `out_dir`, written into
    that folder under the same name; else printed. Returns the exit code."""
    if check:
        with open(out_file) as f:
            if f.read() != text:
                print(f"{out_file} {remedy}")
                return 1
        return 0
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)
        with open(os.path.join(out_dir, os.path.basename(out_file)), "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0
