#!/usr/bin/python3
"""Design-space sweep of bvhsim on Dask: one bvhsim process per point, one CSV table.

Usage: scripts/sweep.py GRID.json [--set KEY=V1,V2 ...] [--scenes A,B] [--fidelity F]
                        [--out TABLE.csv] [--scheduler ADDRESS] [--workers N] [--fresh] [--retry-failed]

A grid (JSON) names bvhsim configuration keys (`bvhsim --print-config`) with
lists of values:

    {"scenes": ["cloth", "stanford_dragon_871k.glb"],   built-in names, or files in
                                                          scenes_dir, or paths with a '/'
     "scenes_dir": "../scenes",                          paths in a grid (scenes_dir, out,
     "out": "results/mine.csv",                          a scene's) are relative to the
                                                          grid file's folder
     "fidelity": "transaction",                          or a list
     "sweep_reference": false,                           true: build the sweep tree (SAH % of sweep)
     "base": {"traversal.enabled": false},               fixed keys for every point
     "grid": {"subtree.threads": [2, 8]},                every combination ...
     "zip":  {"upper.subtree_builders": [1, 2, 4],       ... times these, varied together
              "upper.ram_pairs": [1, 2, 4]}}

`--set KEY=V1,V2` adds a key to "grid" (or replaces it wherever it was).
Every point runs `bvhsim SCENE --config POINT.json --json REPORT.json` on a Dask
worker (a LocalCluster of one worker per core, or `--scheduler ADDRESS`). The
JSON report is the record: each finished point is appended to TABLE.records.jsonl
in one write and fsync, and TABLE.csv is rewritten from the records (under a
temporary name, then renamed), so the table is whole at any moment. A point
is known by a key made from its scene and configuration; a rerun skips the
points already in the records, so an interrupted sweep is completed by running
the same command again. A failed point gets a row with its exit code and message.

Two-stage sweeps (issue 24): `--fidelity estimate` screens the grid with the
estimate level (no simulation); `--refine K` then reruns, per scene, the K
points nearest the Pareto front of build time (ms) against area (mm^2) at the
transaction level (Pareto layers in order: the front, then the front of the
rest, ...; within a layer the fastest first) into TABLE.refine.csv, and writes
the estimate's error on each of them to TABLE.refine-errors.csv (and prints
the worst and the median).

Exit codes: 0 every point done and ok, 1 some point failed or could not be run
(the table and the messages say which), 2 bad grid or arguments, 130 interrupted.
Set BVHSIM_SWEEP_RUN_LOG=FILE to make each worker append "start KEY" and
"end KEY EXIT" lines for every bvhsim run (the tests count runs with it).
"""
import argparse
import contextlib
import csv
import fcntl
import glob
import hashlib
import io
import itertools
import json
import logging
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import bvhsim_common  # noqa: E402

DEFAULT_BVHSIM = os.path.join(ROOT, "build", "platform", "bvhsim")
# Installed (PREFIX/share/bvhsim/scripts/sweep.py): the bvhsim of PREFIX/bin.
_INSTALLED_BVHSIM = os.path.normpath(os.path.join(ROOT, "..", "..", "bin", "bvhsim"))
if not os.path.exists(DEFAULT_BVHSIM) and os.path.exists(_INSTALLED_BVHSIM):
    DEFAULT_BVHSIM = _INSTALLED_BVHSIM
DEFAULT_SCENES_DIR = bvhsim_common.SCENES_DIR
GRID_KEYS = {"description", "scenes", "scenes_dir", "fidelity", "sweep_reference", "base", "grid", "zip", "out"}
# A bvhsim killed by one of these was interrupted (Ctrl-C, a stopping worker):
# the point is not recorded, so the next run does it again.
INTERRUPT_SIGNALS = {signal.SIGINT, signal.SIGTERM, signal.SIGHUP}
# How often a running sweep rewrites its table (seconds); the records file takes every point at once.
TABLE_EVERY_S = 2.0
RESULT_COLUMNS = ["triangles", "cycles", "ms", "mb_read", "mb_written", "mb_total", "footprint_mb",
                  "sah_percent_of_sweep", "host_seconds"]


class GridError(Exception):
    pass


# --- the grid ---------------------------------------------------------------------

def flatten(obj, prefix=""):
    """{"a": {"b": 1}} -> {"a.b": 1}; lists and scalars are leaves."""
    out = {}
    for k, v in obj.items():
        path = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict):
            out.update(flatten(v, path))
        else:
            out[path] = v
    return out


def nest(flat):
    out = {}
    for path, v in flat.items():
        *parents, leaf = path.split(".")
        d = out
        for p in parents:
            d = d.setdefault(p, {})
        d[leaf] = v
    return out


def parse_value(text):
    """A --set value: JSON when it parses (4, 2.5, true, "x"), else the bare string."""
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def as_list(v, where):
    v = v if isinstance(v, list) else [v]
    if not v:
        raise GridError(f"{where}: an empty list of values")
    return v


def load_grid(path, sets, scenes, fidelity, config_keys):
    """The grid file with the command line's overrides, checked against the config keys."""
    try:
        with open(path) as f:
            g = json.load(f)
    except OSError as e:
        raise GridError(f"{path}: cannot open ({e.strerror})")
    except json.JSONDecodeError as e:
        raise GridError(f"{path}: not JSON ({e})")
    if not isinstance(g, dict):
        raise GridError(f"{path}: expected an object")
    for k in g:
        if k not in GRID_KEYS:
            raise GridError(f"{path}: {k}: unknown grid key (expected one of {', '.join(sorted(GRID_KEYS))})")
    base = flatten(g.get("base", {})) if isinstance(g.get("base", {}), dict) else None
    if base is None:
        raise GridError(f"{path}: base: expected an object")
    for part in ("grid", "zip"):
        if not isinstance(g.get(part, {}), dict):
            raise GridError(f"{path}: {part}: expected an object of key: [values]")
    grid = {k: as_list(v, f"{path}: grid.{k}") for k, v in g.get("grid", {}).items()}
    zipped = {k: as_list(v, f"{path}: zip.{k}") for k, v in g.get("zip", {}).items()}
    for spec in sets:
        key, sep, values = spec.partition("=")
        if not sep or not key or not values:
            raise GridError(f"--set {spec}: expected KEY=V1,V2,...")
        for d in (base, grid, zipped):
            d.pop(key, None)
        grid[key] = [parse_value(v) for v in values.split(",")]
    if fidelity is not None:
        g["fidelity"] = fidelity.split(",")
    if "fidelity" in g:
        for d in (base, grid, zipped):
            if "fidelity" in d:
                raise GridError(f"{path}: fidelity is given both at the top and in {d is base and 'base' or 'grid/zip'}")
        grid["fidelity"] = as_list(g["fidelity"], f"{path}: fidelity")
    if scenes is not None:
        g["scenes"] = scenes.split(",")
    scene_list = as_list(g.get("scenes", ["default"]), f"{path}: scenes")
    for i, sc in enumerate(scene_list):
        if not isinstance(sc, str) or not sc:
            raise GridError(f"{path}: scenes[{i}]: {json.dumps(sc)}: expected a scene name or path (a string)")
    lengths = {len(v) for v in zipped.values()}
    if len(lengths) > 1:
        raise GridError(f"{path}: zip: the lists must be as long as each other (" +
                        ", ".join(f"{k}: {len(v)}" for k, v in zipped.items()) + ")")
    for where, keys in (("base", base), ("grid", grid), ("zip", zipped)):
        for k in keys:
            if k not in config_keys:
                raise GridError(f"{path}: {where}.{k}: not a bvhsim configuration key (bvhsim --print-config lists them)")
    for k in grid:
        if k in zipped:
            raise GridError(f"{path}: {k} is both in grid and in zip")
    sweep_reference = g.get("sweep_reference", True)
    if not isinstance(sweep_reference, bool):
        raise GridError(f"{path}: sweep_reference: expected true or false")
    axes = {"base": base, "grid": grid, "zip": zipped}
    return g, scene_list, axes, sweep_reference


def points_of(scene_list, axes, sweep_reference):
    """Every point in grid order: scene, then the grid keys, then the zip."""
    grid, zipped = axes["grid"], axes["zip"]
    zip_rows = [dict(zip(zipped, vals)) for vals in zip(*zipped.values())] if zipped else [{}]
    for scene in scene_list:
        for vals in itertools.product(*grid.values()):
            for z in zip_rows:
                cfg = dict(axes["base"])
                cfg.update(dict(zip(grid, vals)))
                cfg.update(z)
                yield {"scene": scene, "config": cfg, "sweep_reference": sweep_reference,
                       "key": point_key(scene, cfg, sweep_reference)}


def point_key(scene, cfg, sweep_reference):
    """Stable across runs and orders: a hash of the scene and the sorted configuration."""
    text = json.dumps({"scene": scene, "config": cfg, "sweep_reference": sweep_reference}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:16]


def scene_argument(scene, scenes_dir, base=None):
    """The one rule of scripts/bvhsim_common.py: a path (a '/'; a grid's
    relative to the grid file's folder), a .glb/.gltf name in scenes_dir, or a
    built-in name passed as it is."""
    return bvhsim_common.scene_argument(scene, scenes_dir, base)


# --- one point, on a worker ---------------------------------------------------------

POINT_PREFIX = "bvhsim-point-"
DASK_PREFIX = "bvhsim-sweep-dask-"
OWNER_FILE = "owner"


def process_identity(pid):
    """(pid, start time) of a live process, None when there is none: a pid
    alone may be reused by the time a folder is looked at again."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return (pid, f.read().rsplit(")", 1)[1].split()[19])
    except (OSError, IndexError):
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return None
        except PermissionError:
            pass
        return (pid, "?")


def make_owned_dir(prefix, parent=None):
    """A temporary folder with an owner file naming this process, so that a
    later run can tell a folder left by a killed process from a live one's."""
    d = tempfile.mkdtemp(prefix=prefix, dir=parent)
    me = process_identity(os.getpid())
    with open(os.path.join(d, OWNER_FILE), "w") as f:
        f.write(f"{me[0]} {me[1]}\n")
    return d


def clean_stale_dirs(prefix, parent=None):
    """Removes the folders `prefix`* in the temporary folder whose owner process
    is gone (a SIGKILLed sweep or worker leaves them); returns how many."""
    parent = parent or tempfile.gettempdir()
    removed = 0
    for d in glob.glob(os.path.join(glob.escape(parent), glob.escape(prefix) + "*")):
        try:
            with open(os.path.join(d, OWNER_FILE)) as f:
                pid, start = f.read().split()
            pid = int(pid)
        except (OSError, ValueError):
            continue  # not one of ours, or still being made
        alive = process_identity(pid)
        if alive is None or (start != "?" and alive[1] != "?" and alive[1] != start):
            shutil.rmtree(d, ignore_errors=True)
            removed += 1
    return removed


def child_dies_with_this_thread():
    """The command prefix (and preexec_fn) that makes a child get SIGKILL when
    the thread that starts it dies (PR_SET_PDEATHSIG): a SIGKILLed worker takes
    its bvhsim with it. setpriv (util-linux) sets it before exec, with no Python
    code in the forked child; without setpriv a preexec_fn calls prctl."""
    setpriv = shutil.which("setpriv")
    if setpriv:
        return [setpriv, "--pdeathsig", "KILL", "--"], None
    import ctypes
    libc = ctypes.CDLL(None, use_errno=True)
    parent = os.getpid()

    def preexec():
        libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
        if os.getppid() != parent:  # the worker died before prctl
            os._exit(137)

    return [], preexec


def run_point(task):
    """Runs bvhsim for one point on whatever machine the worker is; stdlib only."""
    import json as j
    import os as o
    import socket
    import subprocess as sp
    import time as t

    log = o.environ.get("BVHSIM_SWEEP_RUN_LOG")

    def mark(line):
        if log:
            fd = o.open(log, o.O_WRONLY | o.O_APPEND | o.O_CREAT, 0o644)
            try:
                o.write(fd, (line + "\n").encode())
            finally:
                o.close(fd)

    clean_stale_dirs(POINT_PREFIX)  # left on this machine by a killed worker
    mark(f"start {task['key']}")
    tmp = make_owned_dir(POINT_PREFIX)
    try:
        cfg_path, out_path = o.path.join(tmp, "point.json"), o.path.join(tmp, "report.json")
        with open(cfg_path, "w") as f:
            j.dump(task["config"], f)
        cmd = [task["bvhsim"], task["scene_arg"], "--config", cfg_path, "--json", out_path]
        if not task["sweep_reference"]:
            cmd.append("--no-sweep")
        prefix, preexec = child_dies_with_this_thread()
        t0 = t.monotonic()
        p = sp.run(prefix + cmd, stdout=sp.DEVNULL, stderr=sp.PIPE, text=True, preexec_fn=preexec)
        seconds = t.monotonic() - t0
        report = None
        if p.returncode == 0:
            with open(out_path) as f:
                report = j.load(f)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    mark(f"end {task['key']} {p.returncode}")
    # The temporary file's name means nothing after the run; the key is named instead.
    lines = [ln.replace(cfg_path, "point " + task["key"]) for ln in p.stderr.splitlines() if ln.strip()]
    return {"exit_code": p.returncode, "message": lines[-1] if lines else "", "host_seconds": seconds,
            "report": report, "worker": socket.gethostname()}


# --- records and the table ------------------------------------------------------------

# A record's fields (Records.append writes them all) and their types; a line
# with a field missing, of another type or unknown is not a record.
RECORD_FIELDS = {"key": str, "scene": str, "config": dict, "sweep_reference": bool, "status": str,
                 "exit_code": int, "message": str, "host_seconds": (int, float), "worker": str,
                 "bvhsim_digest": str, "finished_at": str, "report": (dict, type(None))}


def record_problem(rec):
    """Why a parsed records line is not a whole record, or None."""
    if not isinstance(rec, dict):
        return "not a JSON object"
    missing = [k for k in RECORD_FIELDS if k not in rec]
    if missing:
        return "no " + ", ".join(missing)
    unknown = sorted(k for k in rec if k not in RECORD_FIELDS)
    if unknown:
        return "unknown field(s) " + ", ".join(unknown)
    for k, t in RECORD_FIELDS.items():
        if not isinstance(rec[k], t) or (t is int and isinstance(rec[k], bool)):
            return f"{k}: {json.dumps(rec[k])[:40]} is of the wrong type"
    if rec["status"] not in ("ok", "failed"):
        return f"status: {json.dumps(rec['status'])[:40]}: expected \"ok\" or \"failed\""
    if rec["status"] == "ok" and rec["report"] is None:
        return "an ok point without its report"
    return None


class Records:
    """TABLE.records.jsonl: one JSON line per finished point, appended with one
    write and an fsync, so a line is either whole or absent after a crash.
    TABLE.lock (never replaced, unlike the records) keeps a second sweep off the
    same table."""

    def __init__(self, path, lock_path, fresh=False):
        self.path = path
        self.by_key = {}
        self.order = []
        self.lock_fd = os.open(lock_path, os.O_WRONLY | os.O_CREAT, 0o644)
        try:
            fcntl.flock(self.lock_fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(self.lock_fd)
            raise GridError(f"{path}: another sweep is writing this table")
        if fresh and os.path.exists(path):
            os.unlink(path)
        if os.path.exists(path):
            with open(path, "rb") as f:
                data = f.read()
            good, dropped = [], []
            for n, line in enumerate(data.split(b"\n"), 1):
                if not line.strip():
                    continue
                try:
                    rec = json.loads(line)
                except (json.JSONDecodeError, UnicodeDecodeError):
                    dropped.append(f"line {n}: not whole JSON (cut by a crash?)")
                    continue
                problem = record_problem(rec)
                if problem:
                    dropped.append(f"line {n}: {problem}")
                    continue
                good.append(line)
                self._add(rec)
            if dropped or (data and not data.endswith(b"\n")):
                # A line cut by a crash, or one that is not a whole record: keep
                # the whole ones, written anew; the dropped points run again.
                print(f"sweep: {path}: dropped {len(dropped)} unreadable or incomplete line(s)" +
                      "".join(f"\n  {d}" for d in dropped[:5]) +
                      (f"\n  and {len(dropped) - 5} more" if len(dropped) > 5 else ""), file=sys.stderr)
                atomic_write(path, b"".join(ln + b"\n" for ln in good))
        self.fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)

    def _add(self, rec):
        if rec["key"] not in self.by_key:
            self.order.append(rec["key"])
        self.by_key[rec["key"]] = rec  # the latest record of a point wins (--retry-failed)

    def append(self, rec):
        data = (json.dumps(rec, sort_keys=True) + "\n").encode()
        if os.write(self.fd, data) != len(data):
            raise OSError(f"{self.path}: short write")
        os.fsync(self.fd)
        self._add(rec)

    def close(self):
        os.close(self.fd)
        os.close(self.lock_fd)


class Interrupts:
    """SIGINT and SIGTERM stop the sweep, but never between a record and the
    CSV rewritten from it (only SIGKILL can come between them)."""

    def __init__(self):
        self.critical = False
        self.pending = None

    def install(self):
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, self.handle)

    def handle(self, signum, frame):
        if self.critical:
            self.pending = signum
        else:
            raise Stop()

    @contextlib.contextmanager
    def deferred(self):
        self.critical = True
        try:
            yield
        finally:
            self.critical = False
            if self.pending is not None:
                self.pending = None
                raise Stop()


def atomic_write(path, data):
    """Write under a temporary name in the same folder, fsync, rename."""
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=os.path.basename(path) + ".", suffix=".tmp", dir=d)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)  # as an ordinary file, not mkstemp's 0600
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    dfd = os.open(d, os.O_RDONLY)
    try:
        os.fsync(dfd)
    finally:
        os.close(dfd)


# Area and energy columns: (column, path in the first hardware level's "cost"
# block of bvhsim's JSON report, platform/report/cost_report.cpp).
COST_COLUMNS = [("area_total_mm2", ("area_mm2", "total")),
                ("area_subtree_builder_mm2", ("area_mm2", "subtree_builder", "total")),
                ("area_upper_builder_mm2", ("area_mm2", "upper_builder", "total")),
                ("energy_total_mj", ("energy_mj", "total")),
                ("energy_fp_mj", ("energy_mj", "fp")),
                ("energy_primitive_buffers_mj", ("energy_mj", "primitive_buffers")),
                ("energy_dram_mj", ("energy_mj", "dram", "total")),
                ("energy_dram_background_mj", ("energy_mj", "dram", "background")),
                ("energy_leakage_mj", ("energy_mj", "leakage")),
                ("energy_without_dram_background_mj", ("energy_mj", "total_without_dram_background")),
                # Only the DRAM channels the build used charged (bvhsim prices all by default).
                ("energy_used_channels_total_mj", ("energy_by_dram_channels", "used", "total"))]


def extra_figures(report):
    """The area and energy columns of a bvhsim report (hardware[0].cost); none
    for a report without them (--builder reference)."""
    out = {}
    hw = report.get("hardware")
    cost = hw[0].get("cost") if isinstance(hw, list) and hw and isinstance(hw[0], dict) else None
    if not isinstance(cost, dict):
        return out
    for column, path in COST_COLUMNS:
        node = cost
        for k in path:
            node = node.get(k) if isinstance(node, dict) else None
        if isinstance(node, (int, float)) and not isinstance(node, bool):
            out[column] = node
    return out


# Statistic columns: every counter of the report's "hardware_statistics" block
# (bvhsim's registry of its statistics, models/results/hw_report_stats.def), of
# the first hardware level, named STAT_PREFIX + its JSON path; a statistic
# added to bvhsim becomes a column without a change here.
STAT_PREFIX = "stat."


def statistic_figures(report):
    out = {}
    hw = report.get("hardware")
    stats = report.get("hardware_statistics")
    if not (isinstance(hw, list) and hw and isinstance(hw[0], dict) and isinstance(stats, dict)):
        return out
    for path, about in stats.items():
        if not isinstance(about, dict) or about.get("kind") != "counter":
            continue
        node = hw[0]
        for k in path.split("."):
            node = node.get(k) if isinstance(node, dict) else None
        if isinstance(node, int) and not isinstance(node, bool):  # null: not estimated
            out[STAT_PREFIX + path] = node
    return out


def row_of(rec, defaults):
    """One CSV row: the point's whole configuration, its status and its figures."""
    row = {"point": rec["key"], "scene": rec["scene"], "status": rec["status"], "exit_code": rec["exit_code"],
           "message": rec.get("message", "")}
    cfg = dict(defaults)
    cfg.update(rec["config"])
    row.update({k: json.dumps(v) if isinstance(v, bool) else v for k, v in cfg.items()})  # true/false as in JSON
    rep = rec.get("report") or {}
    row["host_seconds"] = round(rec["host_seconds"], 3)
    row["triangles"] = rep.get("triangles", "")
    if "sah_percent_of_sweep" in rep:
        row["sah_percent_of_sweep"] = rep["sah_percent_of_sweep"]
    hw = rep.get("hardware")
    if isinstance(hw, list) and hw:
        h = hw[0]
        dram = h.get("dram", {})
        row["cycles"] = h.get("cycles", "")
        row["ms"] = h.get("milliseconds", "")
        if "bytes_read" in dram:
            row["mb_read"] = dram["bytes_read"] / 1e6
            row["mb_written"] = dram["bytes_written"] / 1e6
            row["mb_total"] = (dram["bytes_read"] + dram["bytes_written"]) / 1e6
        if dram.get("footprint_bytes") is not None:  # null: not estimated (--fidelity estimate)
            row["footprint_mb"] = dram["footprint_bytes"] / 1e6
    row.update(extra_figures(rep))
    row.update(statistic_figures(rep))
    return row


def write_table(path, records, keys_in_order, defaults):
    """TABLE.csv from every record: this grid's points in grid order, then any
    older points of the same table (an earlier, different grid)."""
    seen = set()
    order = []
    for k in keys_in_order + records.order:
        if k in records.by_key and k not in seen:
            seen.add(k)
            order.append(k)
    rows = [row_of(records.by_key[k], defaults) for k in order]
    extras = sorted({c for r in rows for c in r} - set(RESULT_COLUMNS) - set(defaults) -
                    {"point", "scene", "status", "exit_code", "message"})
    extra_cfg = [c for c in extras if not c.startswith(("area", "energy", STAT_PREFIX))]
    figures = [c for c in extras if c not in extra_cfg]
    columns = (["point", "scene", "status", "exit_code", "message"] + list(defaults) + extra_cfg +
               RESULT_COLUMNS + figures)
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, restval="", lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow(r)
    atomic_write(path, buf.getvalue().encode())


# --- progress ---------------------------------------------------------------------------

def fmt_seconds(s):
    s = int(round(s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s" if s >= 60 else f"{s}s"


class Progress:
    """A bar redrawn in place on a terminal; one line per finished point otherwise."""

    def __init__(self, total, earlier, stream=sys.stderr):
        self.total, self.earlier = total, earlier
        self.done = earlier
        self.failed = self.lost = self.running = 0
        self.stream = stream
        self.tty = stream.isatty()
        self.start = time.monotonic()
        self.last_bar = ""
        self.scene_seconds = {}
        self.workers = 0
        self.pending_scenes = lambda: []

    def eta(self):
        """Scenes differ by orders of magnitude, so the time left is each pending
        point's scene's mean host time so far (the mean over all scenes for a scene
        not seen yet), over the workers."""
        if not self.scene_seconds or self.workers < 1:
            return "?"
        all_s = [x for v in self.scene_seconds.values() for x in v]
        overall = sum(all_s) / len(all_s)
        mean = {k: sum(v) / len(v) for k, v in self.scene_seconds.items()}
        work = sum(mean.get(sc, overall) for sc in self.pending_scenes())
        return fmt_seconds(work / self.workers)

    def seen(self, scene, seconds):
        self.scene_seconds.setdefault(scene, []).append(seconds)

    def line(self):
        running = min(self.running, self.total - self.done)
        return (f"{self.done}/{self.total} done, {self.failed} failed, {running} running"
                + (f", {self.lost} lost" if self.lost else "") + f", ETA {self.eta()}")

    def draw(self):
        if not self.tty:
            return
        width = shutil.get_terminal_size((100, 20)).columns
        text = self.line()
        bar_w = max(10, min(40, width - len(text) - 4))
        filled = int(bar_w * self.done / max(1, self.total))
        bar = "\r[" + "#" * filled + "." * (bar_w - filled) + "] " + text + "\x1b[K"
        if bar != self.last_bar:
            self.stream.write(bar)
            self.stream.flush()
            self.last_bar = bar

    def say(self, text):
        if self.tty:
            self.stream.write("\r\x1b[K" + text + "\n")
            self.last_bar = ""
            self.draw()
        else:
            self.stream.write(f"sweep: [{self.line()}] {text}\n")
            self.stream.flush()

    def end(self):
        if self.tty:
            self.stream.write("\r\x1b[K")
        lost = f", {self.lost} lost" if self.lost else ""
        self.stream.write(f"sweep: {self.done}/{self.total} done, {self.failed} failed{lost} "
                          f"in {fmt_seconds(time.monotonic() - self.start)}\n")
        self.stream.flush()


def describe(point, varied):
    parts = [point["scene"]] + [f"{k.split('.')[-1]}={point['config'][k]}" for k in varied if k in point["config"]]
    return " ".join(parts)


# --- main ---------------------------------------------------------------------------------

def config_defaults(bvhsim):
    try:
        p = subprocess.run([bvhsim, "--print-config"], capture_output=True, text=True)
    except OSError as e:
        raise GridError(f"{bvhsim}: cannot run ({e.strerror}); build it first (see the README)")
    if p.returncode != 0:
        raise GridError(f"{bvhsim} --print-config failed: {p.stderr.strip()}")
    return flatten(json.loads(p.stdout))


def file_digest(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:16]


class QuietOnInterrupt:
    """A worker plugin for the LocalCluster: Ctrl-C reaches the whole process
    group; the worker's bvhsim stops on it (the handler is not inherited), the
    worker itself lives on until the client closes the cluster, without a traceback."""

    name = "bvhsim-sweep-quiet-on-interrupt"

    def setup(self, worker):
        try:
            signal.signal(signal.SIGINT, lambda signum, frame: None)
        except ValueError:  # not the worker's main thread: leave Python's default
            pass


def start_client(a):
    """A Dask client: the given scheduler, or a LocalCluster of one worker per core."""
    import dask
    from distributed import Client, LocalCluster

    if a.scheduler:
        return Client(a.scheduler, timeout="30s"), None
    # One bvhsim per worker at a time, so a worker takes a point only when it is
    # free (the scheduler's queue, not the worker's, holds the rest).
    dask.config.set({"distributed.scheduler.worker-saturation": 1.0, "temporary-directory": a.dask_dir})
    # The scheduler's HTTP server on a free port: several sweeps (or users) on one machine.
    cluster = LocalCluster(n_workers=a.workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                           dashboard_address=":0", silence_logs=logging.ERROR)
    client = Client(cluster)
    client.register_worker_plugin(QuietOnInterrupt())
    return client, cluster


# --- --refine: the second stage -------------------------------------------------------

def pareto_layers(items, objectives):
    """`items` in Pareto layers (every objective minimised): the non-dominated
    ones, then those of the rest, ...; each layer sorted by its first objective."""
    rest = list(items)
    layers = []
    while rest:
        vals = [objectives(x) for x in rest]
        front = [x for i, x in enumerate(rest)
                 if not any(all(b <= a for a, b in zip(vals[i], vals[j])) and vals[j] != vals[i]
                            for j in range(len(rest)))]
        front.sort(key=lambda x: objectives(x))
        layers.append(front)
        ids = {id(x) for x in front}
        rest = [x for x in rest if id(x) not in ids]
    return layers


def nearest_front(rows, k):
    """The k rows nearest the Pareto front of (ms, area_total_mm2)."""
    out = []
    for layer in pareto_layers(rows, lambda r: (r["ms"], r["area_total_mm2"])):
        out.extend(layer[:k - len(out)])
        if len(out) >= k:
            break
    return out


def percent(x, ref):
    return 100.0 * (x - ref) / ref if ref else 0.0


def refine(a, bvhsim, table, records, points, defaults, scenes_dir, scenes_base):
    """Reruns the --refine points at the transaction level; returns the exit code."""
    rows_of = {}
    for p in points:
        rec = records.by_key.get(p["key"])
        if rec is None or rec["status"] != "ok":
            continue
        row = row_of(rec, defaults)
        if isinstance(row.get("ms"), (int, float)) and isinstance(row.get("area_total_mm2"), (int, float)):
            rows_of.setdefault(p["scene"], []).append((row, p))
    refine_table = os.path.splitext(table)[0] + ".refine.csv"
    chosen = []
    work = make_owned_dir("bvhsim-refine-")
    try:
        for scene, rows in rows_of.items():
            picked = nearest_front([r for r, _ in rows], a.refine)
            by_id = {id(r): p for r, p in rows}
            pts = [by_id[id(r)] for r in picked]
            chosen.extend(pts)
            keys = sorted({k for p in pts for k in p["config"]} - {"fidelity"})
            grid = {"scenes": [scene_argument(scene, scenes_dir, scenes_base)], "fidelity": "transaction",
                    "sweep_reference": pts[0]["sweep_reference"],
                    "zip": {k: [p["config"].get(k, defaults.get(k)) for p in pts] for k in keys}}
            grid_path = os.path.join(work, "refine.json")
            with open(grid_path, "w") as f:
                json.dump(grid, f)
            cmd = [sys.executable, os.path.abspath(__file__), grid_path, "--out", refine_table, "--bvhsim", bvhsim]
            if a.scheduler:
                cmd += ["--scheduler", a.scheduler]
            if a.workers:
                cmd += ["--workers", str(a.workers)]
            print(f"sweep: --refine {a.refine}: {len(pts)} point(s) of {scene} at the transaction level",
                  file=sys.stderr)
            rc = subprocess.run(cmd).returncode
            if rc == 130:
                return 130
    finally:
        shutil.rmtree(work, ignore_errors=True)
    refined = {}
    with open(os.path.splitext(refine_table)[0] + ".records.jsonl") as f:
        for line in f:
            rec = json.loads(line)
            if rec.get("status") == "ok":
                cfg = {k: v for k, v in rec["config"].items() if k != "fidelity"}
                refined[json.dumps({"scene": os.path.basename(rec["scene"]), "config": cfg}, sort_keys=True)] = rec
    out, missing = [], 0
    for p in chosen:
        cfg = {k: v for k, v in p["config"].items() if k != "fidelity"}
        name = os.path.basename(scene_argument(p["scene"], scenes_dir, scenes_base))
        t = refined.get(json.dumps({"scene": name, "config": cfg}, sort_keys=True))
        if t is None:
            missing += 1
            continue
        e, tr = row_of(records.by_key[p["key"]], defaults), row_of(t, defaults)
        out.append({"point": p["key"], "scene": p["scene"], "transaction_point": t["key"],
                    "estimate_cycles": e["cycles"], "transaction_cycles": tr["cycles"],
                    "cycle_error_percent": round(percent(e["cycles"], tr["cycles"]), 3),
                    "estimate_mb": round(e["mb_total"], 4), "transaction_mb": round(tr["mb_total"], 4),
                    "bytes_error_percent": round(percent(e["mb_total"], tr["mb_total"]), 3),
                    "estimate_host_seconds": e["host_seconds"], "transaction_host_seconds": tr["host_seconds"],
                    **{k: v for k, v in cfg.items()}})
    errors_path = os.path.splitext(table)[0] + ".refine-errors.csv"
    buf = io.StringIO()
    columns = list(dict.fromkeys(c for r in out for c in r)) or ["point"]
    w = csv.DictWriter(buf, fieldnames=columns, restval="", lineterminator="\n")
    w.writeheader()
    for r in out:
        w.writerow(r)
    atomic_write(errors_path, buf.getvalue().encode())
    if out:
        cyc = sorted(abs(r["cycle_error_percent"]) for r in out)
        byt = sorted(abs(r["bytes_error_percent"]) for r in out)
        print(f"sweep: the estimate on {len(out)} refined point(s): cycles |error| median {cyc[len(cyc) // 2]:.2f} %, "
              f"worst {cyc[-1]:.2f} %; bytes |error| median {byt[len(byt) // 2]:.3f} %, worst {byt[-1]:.3f} % "
              f"({errors_path})", file=sys.stderr)
    if missing:
        print(f"sweep: --refine: {missing} point(s) have no transaction-level result (see {refine_table})",
              file=sys.stderr)
        return 1
    return 0


class Stop(BaseException):
    """Ctrl-C or SIGTERM: a BaseException, like KeyboardInterrupt, so that no
    `except Exception` on the way takes it for a failed point."""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("grid", help="the grid, JSON (platform/configs/sweeps/ has examples)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=V1,V2", help="vary KEY over these values")
    ap.add_argument("--scenes", help="comma-separated scenes, replacing the grid's")
    ap.add_argument("--scenes-dir", help="where .glb/.gltf scene names are looked up (default ../shared/scenes)")
    ap.add_argument("--fidelity", help="transaction, detailed, both or estimate (comma-separated for several)")
    ap.add_argument("--refine", type=int, metavar="K",
                    help="after an estimate screen: rerun the K points nearest each scene's Pareto front (ms, area) "
                         "at the transaction level and report the estimate's error on them")
    ap.add_argument("--out", help="the CSV table (default: the grid's \"out\", else build/sweeps/GRID.csv)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786)")
    ap.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    ap.add_argument("--bvhsim", default=DEFAULT_BVHSIM, help="the bvhsim binary, at this path on every worker")
    ap.add_argument("--fresh", action="store_true", help="discard the table and its records first")
    ap.add_argument("--retry-failed", action="store_true", help="run again the points recorded as failed")
    ap.add_argument("--dry-run", action="store_true", help="list the points and exit")
    a = ap.parse_args()
    if a.workers is not None and a.workers < 1:
        ap.error(f"--workers {a.workers}: must be at least 1")
    if a.refine is not None and a.refine < 1:
        ap.error(f"--refine {a.refine}: must be at least 1")

    try:
        bvhsim = os.path.abspath(a.bvhsim)
        defaults = config_defaults(bvhsim)
        g, scene_list, axes, sweep_reference = load_grid(a.grid, a.set, a.scenes, a.fidelity, set(defaults))
        # Paths in a grid (out, scenes_dir, a scene with a '/') are relative to the
        # grid file's folder; those on the command line to the working directory.
        grid_dir = os.path.dirname(os.path.abspath(a.grid))
        for k in ("out", "scenes_dir"):
            if k in g and (not isinstance(g[k], str) or not g[k]):
                raise GridError(f"{a.grid}: {k}: {json.dumps(g[k])}: expected a path (a string)")
        scenes_dir = (os.path.abspath(a.scenes_dir) if a.scenes_dir else
                      os.path.join(grid_dir, g["scenes_dir"]) if "scenes_dir" in g else DEFAULT_SCENES_DIR)
        scenes_base = None if a.scenes is not None else grid_dir
        for s in scene_list:
            arg = scene_argument(s, scenes_dir, scenes_base)
            problem = bvhsim_common.missing_scene(arg)
            if problem:
                raise GridError(f"{a.grid}: scene {s}: {problem}")
        table = os.path.abspath(a.out) if a.out else (
            os.path.join(grid_dir, g["out"]) if "out" in g else
            os.path.join(ROOT, "build", "sweeps", os.path.splitext(os.path.basename(a.grid))[0] + ".csv"))
        where = "--out" if a.out else f"{a.grid}: out" if "out" in g else "the table"
        if os.path.isdir(table) or table.endswith(os.sep):
            raise GridError(f"{where} {table}: is a folder; give the table's file name (TABLE.csv)")
        if os.path.exists(table) and not os.path.isfile(table):
            raise GridError(f"{where} {table}: not a regular file")
        if os.path.exists(os.path.dirname(table)) and not os.path.isdir(os.path.dirname(table)):
            raise GridError(f"{where} {table}: {os.path.dirname(table)} is not a folder")
    except GridError as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 2
    points = list(points_of(scene_list, axes, sweep_reference))
    if a.refine is not None and any(p["config"].get("fidelity", defaults.get("fidelity")) != "estimate" for p in points):
        print(f"sweep: --refine {a.refine}: needs a screen at the estimate level (--fidelity estimate)", file=sys.stderr)
        return 2
    varied = [k for k in list(axes["grid"]) + list(axes["zip"]) if k != "fidelity" or len(axes["grid"][k]) > 1]
    if len({p["key"] for p in points}) != len(points):
        print(f"sweep: {a.grid}: the grid lists some points twice", file=sys.stderr)
        return 2
    if a.dry_run:
        for p in points:
            print(p["key"], describe(p, varied))
        return 0

    records_path = os.path.splitext(table)[0] + ".records.jsonl"
    try:
        os.makedirs(os.path.dirname(table), exist_ok=True)
    except OSError as e:
        print(f"sweep: {table}: cannot make its folder ({e.strerror})", file=sys.stderr)
        return 2
    try:
        records = Records(records_path, os.path.splitext(table)[0] + ".lock", fresh=a.fresh)
    except GridError as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 2
    for stale in glob.glob(glob.escape(table) + ".*.tmp"):  # left by a sweep killed while renaming
        os.unlink(stale)
    digest = file_digest(bvhsim)
    keys = [p["key"] for p in points]
    write_table(table, records, keys, defaults)

    def is_done(p):
        r = records.by_key.get(p["key"])
        return r is not None and not (a.retry_failed and r["status"] != "ok")

    todo = [p for p in points if not is_done(p)]
    other_build = sum(1 for k in keys if k in records.by_key and records.by_key[k].get("bvhsim_digest") != digest)
    if other_build:
        print(f"sweep: {other_build} recorded point(s) were made by another bvhsim build; --fresh makes them anew",
              file=sys.stderr)
    progress = Progress(len(points), len(points) - len(todo))
    progress.failed = sum(1 for k in keys if k in records.by_key and records.by_key[k]["status"] != "ok"
                          and not a.retry_failed)
    print(f"sweep: {len(points)} points, {len(points) - len(todo)} already in {table}", file=sys.stderr)
    if not todo:
        progress.end()
        if progress.failed:
            return 1
        return refine(a, bvhsim, table, records, points, defaults, scenes_dir, scenes_base) if a.refine else 0

    interrupts = Interrupts()
    interrupts.install()
    client = cluster = None
    # Folders a SIGKILLed sweep or worker left on this machine (their owner is gone).
    stale = clean_stale_dirs(POINT_PREFIX) + clean_stale_dirs(DASK_PREFIX)
    if stale:
        print(f"sweep: removed {stale} temporary folder(s) left by a killed sweep or worker", file=sys.stderr)
    a.dask_dir = make_owned_dir(DASK_PREFIX)  # the workers' own space, not one shared in /tmp
    interrupted = False
    shown_errors = 0
    try:
        client, cluster = start_client(a)
        from distributed import as_completed

        progress.start = time.monotonic()  # the ETA counts from the first submission, not the cluster's start

        # One map, not a submit per point: 6,480 submits one by one took minutes
        # before the first result was read (issue 24's screen).
        tasks = [{"key": p["key"], "bvhsim": bvhsim, "scene_arg": scene_argument(p["scene"], scenes_dir, scenes_base),
                  "config": nest(p["config"]), "sweep_reference": p["sweep_reference"]} for p in todo]
        futures = dict(zip(client.map(run_point, tasks, key=[f"bvhsim-point-{p['key']}" for p in todo], pure=False),
                           todo))
        ac = as_completed(list(futures))
        nthreads = sum(client.nthreads().values()) or 1
        progress.workers = nthreads
        progress.pending_scenes = lambda: [q["scene"] for q in futures.values()]
        for k in keys:  # host times of earlier runs inform the estimate from the start
            r = records.by_key.get(k)
            if r is not None and r["status"] == "ok":
                progress.seen(r["scene"], r["host_seconds"])
        last_poll = last_table = 0.0
        while not ac.is_empty():
            batch = ac.next_batch(block=False) if ac.has_ready() else []
            for fut in batch:
                p = futures.pop(fut)
                try:
                    res = fut.result()
                except Exception as e:  # the worker died or could not run the point: not a result
                    progress.lost += 1
                    if shown_errors < 5:
                        progress.say(f"lost {describe(p, varied)}: {type(e).__name__}: {e}".rstrip(": "))
                        shown_errors += 1
                    continue
                if res["exit_code"] < 0 and -res["exit_code"] in INTERRUPT_SIGNALS:
                    progress.lost += 1
                    continue
                ok = res["exit_code"] == 0
                rec = {"key": p["key"], "scene": p["scene"], "config": p["config"],
                       "sweep_reference": p["sweep_reference"], "status": "ok" if ok else "failed",
                       "exit_code": res["exit_code"], "message": "" if ok else res["message"],
                       "host_seconds": res["host_seconds"], "worker": res["worker"], "bvhsim_digest": digest,
                       "finished_at": time.strftime("%Y-%m-%dT%H:%M:%S"), "report": res["report"]}
                with interrupts.deferred():
                    records.append(rec)
                    progress.done += 1
                    # The records file takes every point as it comes; the table, which is
                    # rebuilt whole, at most every TABLE_EVERY_S and at the end (rewritten
                    # per point, a 6,480-point screen spent its time writing tables).
                    if time.monotonic() - last_table >= TABLE_EVERY_S:
                        write_table(table, records, keys, defaults)
                        last_table = time.monotonic()
                progress.seen(p["scene"], res["host_seconds"])
                if ok:
                    h = (res["report"].get("hardware") or [{}])[0]
                    if not progress.tty:
                        progress.say(f"ok {describe(p, varied)}: {h.get('milliseconds', float('nan')):.3f} ms "
                                     f"({res['host_seconds']:.1f} s)")
                else:
                    progress.failed += 1
                    progress.say(f"failed {describe(p, varied)} (exit {res['exit_code']}): {res['message']}")
            progress.running = min(progress.running, len(futures))
            now = time.monotonic()
            if now - last_poll > 1.0:
                mine = {f.key for f in futures}
                try:
                    busy = sum(1 for ks in client.processing().values() for k in ks if k in mine)
                except Exception:
                    busy = min(len(futures), nthreads)
                progress.running = min(busy, nthreads, len(futures))
                last_poll = now
            progress.draw()
            if not batch:
                time.sleep(0.1)
        progress.running = 0
    except (KeyboardInterrupt, Stop):
        interrupted = True
    finally:
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C must not cut the clean-up short
        try:  # the table with every point recorded, interrupted or not
            write_table(table, records, keys, defaults)
        except OSError as e:
            print(f"sweep: {table}: cannot write the table ({e.strerror}); the records keep every point",
                  file=sys.stderr)
        records.close()
        if client is not None:
            try:
                client.close(timeout=10)
                if cluster is not None:
                    cluster.close(timeout=10)
            except Exception:
                pass
        shutil.rmtree(a.dask_dir, ignore_errors=True)
    if interrupted:
        if progress.tty:
            sys.stderr.write("\r\x1b[K")
        recorded = sum(1 for k in keys if k in records.by_key)  # what a rerun will find
        print(f"sweep: interrupted; {recorded} of {len(points)} points are in {table} "
              f"(run the same command again to complete it)", file=sys.stderr)
        return 130
    progress.end()
    print(f"sweep: table {table}", file=sys.stderr)
    if progress.failed or progress.lost:
        return 1
    return refine(a, bvhsim, table, records, points, defaults, scenes_dir, scenes_base) if a.refine else 0


if __name__ == "__main__":
    sys.exit(main())
