#!/usr/bin/python3
"""scripts/plot_sweep.py on hostile folders: each is refused with one line on
stderr and exit code 2 (or, for names that are only odd, drawn), never a
traceback, never a hang.

    /usr/bin/python3 harness/tests/test_plot_sweep_hostile.py SCRIPT WORKDIR

Each case builds its folder under WORKDIR and runs SCRIPT on it with a time
limit and a memory limit (a script that reads /dev/zero to the end must fail
the test, not exhaust the machine). The folders hold a metric catalogue of
their own, so no clusterlab is needed. Exits 77 (ctest's skip) when
matplotlib is missing.
"""

import json
import os
import resource
import shutil
import subprocess
import sys
import unittest

SCRIPT, WORKDIR = sys.argv[1], sys.argv[2]
TIMEOUT = 60
MEMORY = 4 << 30
# The size limits of plot_sweep.py (MAX_POINTS_BYTES, MAX_JSON_BYTES): a file one byte longer is refused.
POINTS_LIMIT = 256 << 20
JSON_LIMIT = 64 << 20

CATALOGUE = {"schema_version": 1, "metrics": [
    {"name": "visits_per_ao_ray", "label": "cluster visits per AO ray", "unit": "boxes entered by Embree per ray",
     "better": "lower"},
    {"name": "cluster_count", "label": "cluster count", "unit": "clusters", "better": "neither"}]}


def point(u, o, scene="grid", method="clusterlib", value=None):
    return {"scene": scene, "method": method, "schema_version": 1,
            "config": {"max_size": 128, "min_size": 32, "cost_underfill": u, "cost_overlap": o},
            "visits_per_ao_ray": 1.0 + u + 2 * o if value is None else value, "cluster_count": 1000}


def good_points():
    return [point(u, o) for u in (0.0, 0.1, 0.5) for o in (0.0, 0.1, 0.3)]


def lines(points):
    return "".join(json.dumps(p) + "\n" for p in points).encode("utf-8")


def write(folder, name, data):
    with open(os.path.join(folder, name), "wb") as file:
        file.write(data)


def sparse(folder, name, size):
    """A file of `size` bytes that takes no disk: a hole."""
    with open(os.path.join(folder, name), "wb") as file:
        file.truncate(size)


def fifo(folder, name):
    os.mkfifo(os.path.join(folder, name))


def directory(folder, name):
    os.mkdir(os.path.join(folder, name))


def dev_zero(folder, name):
    os.symlink("/dev/zero", os.path.join(folder, name))


def json_text(text):
    return lambda folder, name: write(folder, name, text.encode("utf-8"))


def raw(data):
    return lambda folder, name: write(folder, name, data)


DEEP = "[" * 200000
LONG_INTEGER = "7" * 5000
# 10**400 as the metric of the second point.
HUGE_METRIC = lines([point(0.0, 0.0), point(0.1, 0.0, value="HUGE")]).replace(b'"HUGE"', b"1" + b"0" * 400)


def list_knob():
    points = good_points()
    points[2]["config"]["cost_overlap"] = [0.1, 0.3]
    return lines(points)


def nan_knob():
    points = good_points()
    points[1]["config"]["cost_underfill"] = float("nan")
    return lines(points)


def missing_knob():
    points = good_points()
    del points[3]["config"]["cost_overlap"]
    return lines(points)


def no_config():
    points = good_points()
    del points[4]["config"]
    return lines(points)


def grid(values):
    """An L of `values` values per knob: the row knob at its first value for
    every column value and the other way round, so that neither knob fixes the
    other and the heatmap is values by values."""
    knob = [i / values for i in range(values)]
    return lines([point(u, 0.0) for u in knob] + [point(0.0, o) for o in knob[1:]])


def many_knobs():
    """Eleven knobs that each vary (one point per knob at 1, the others at 0)."""
    knobs = [f"k{i}" for i in range(11)]
    points = [{"scene": "s", "method": "clusterlib", "config": {k: 0 for k in knobs}, "visits_per_ao_ray": 1.0}]
    for i, k in enumerate(knobs):
        points.append({"scene": "s", "method": "clusterlib", "config": {j: int(j == k) for j in knobs},
                       "visits_per_ao_ray": 2.0 + i})
    return lines(points)


# (case, file it damages, how, what the one line must hold besides the file's name)
REFUSED = [
    ("points not UTF-8", "points.jsonl", raw(lines(good_points()[:1]) + b'{"scene": "\xff\xfe"}\n'),
     "points.jsonl:2: not UTF-8"),
    ("points binary", "points.jsonl", raw(b"\x7fELF\x02\x01\x01\x00\x00\x00\x00\x00\n\x00\x3e\x00"),
     "points.jsonl:1: a NUL byte"),
    ("points nested 200000 deep", "points.jsonl", json_text(DEEP + "\n"), "points.jsonl:1: not JSON"),
    ("points 5000-digit integer", "points.jsonl", json_text('{"scene": "grid", "n": ' + LONG_INTEGER + "}\n"),
     "points.jsonl:1: an integer of 5000 digits"),
    ("points metric 10**400", "points.jsonl", raw(HUGE_METRIC), "points.jsonl:2: an integer of 401 digits"),
    ("points metric 1e999", "points.jsonl",
     raw(lines(good_points()).replace(b'"visits_per_ao_ray": 1.0,', b'"visits_per_ao_ray": 1e999,')),
     "points.jsonl:1: the number 1e999"),
    ("points knob a list", "points.jsonl", raw(list_knob()), "points.jsonl:3: config.cost_overlap is a list"),
    ("points knob NaN", "points.jsonl", raw(nan_knob()), "points.jsonl:2: config.cost_underfill is nan"),
    ("points knob missing", "points.jsonl", raw(missing_knob()),
     "points.jsonl:4: no config.cost_overlap, unlike line 1"),
    ("points without config", "points.jsonl", raw(no_config()), "points.jsonl:5: a point needs"),
    ("points grid of 500 values", "points.jsonl", raw(grid(500)), "has 500 values, more than the 50 a heatmap"),
    ("points grid of 1000 values", "points.jsonl", raw(grid(1000)), "has 1000 values, more than the 50 a heatmap"),
    ("points 11 knobs varying", "points.jsonl", raw(many_knobs()), "11 knobs vary, more than the 10"),
    ("points a FIFO", "points.jsonl", fifo, "a FIFO, not a regular file"),
    ("points a directory", "points.jsonl", directory, "a directory, not a regular file"),
    ("points /dev/zero", "points.jsonl", dev_zero, "a character device, not a regular file"),
    ("points too large", "points.jsonl", lambda f, n: sparse(f, n, POINTS_LIMIT + 1),
     f"{POINTS_LIMIT + 1} bytes, more than the {POINTS_LIMIT}"),
    ("metrics not UTF-8", "metrics.json", raw(b'{"metrics": ["\xc3\x28"]}'), "metrics.json: not UTF-8"),
    ("metrics binary", "metrics.json", raw(b"\x89PNG\r\n\x1a\n\x00\x00"), "metrics.json: a NUL byte"),
    ("metrics nested 200000 deep", "metrics.json", json_text(DEEP), "metrics.json: not JSON"),
    ("metrics 5000-digit integer", "metrics.json", json_text('{"metrics": [], "n": ' + LONG_INTEGER + "}"),
     "metrics.json: an integer of 5000 digits"),
    ("metrics label a list", "metrics.json",
     json_text('{"metrics": [{"name": "visits_per_ao_ray", "label": [[["x"]]]}]}'),
     "metrics.json: the label of metric visits_per_ao_ray is not a string"),
    ("metrics a FIFO", "metrics.json", fifo, "a FIFO, not a regular file"),
    ("metrics a directory", "metrics.json", directory, "a directory, not a regular file"),
    ("metrics /dev/zero", "metrics.json", dev_zero, "a character device, not a regular file"),
    ("metrics too large", "metrics.json", lambda f, n: sparse(f, n, JSON_LIMIT + 1),
     f"{JSON_LIMIT + 1} bytes, more than the {JSON_LIMIT}"),
    ("sweep.json a FIFO", "sweep.json", fifo, "a FIFO, not a regular file"),
    ("sweep.json /dev/zero", "sweep.json", dev_zero, "a character device, not a regular file"),
    ("sweep.json nested 200000 deep", "sweep.json", json_text('{"metric": ' + DEEP), "sweep.json: not JSON"),
    ("tune.json a FIFO", "tune.json", fifo, "a FIFO, not a regular file"),
    ("tune.json nested 200000 deep", "tune.json", json_text(DEEP), "tune.json: not JSON"),
    ("tune.json 5000-digit integer", "tune.json", json_text('{"metric": ' + LONG_INTEGER + "}"),
     "tune.json: an integer of 5000 digits"),
    ("tune.json default knob a list", "tune.json",
     json_text('{"default": {"config": {"cost_overlap": [0.1]}}}'),
     "tune.json: default.config.cost_overlap is a list"),
]

LONG_SCENE = "s" * 10000
# Names that are only odd: drawn, file names short, labels escaped ("$" would start matplotlib's mathtext).
DRAWN = [
    ("scene of 10000 characters", [point(u, o, scene=LONG_SCENE) for u in (0.0, 0.5) for o in (0.0, 0.1)] +
     [point(u, 0.1, scene=LONG_SCENE, method="m" * 5000) for u in (0.0, 0.5)]),
    ("scene of mathtext and control characters", [point(u, o, scene="$\\frac{$ a\nb\x00c")
                                                 for u in (0.0, 0.5) for o in (0.0, 0.1)]),
]


def limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def run(folder):
    """(exit code, stderr) of SCRIPT on `folder`; (None, why) when it overran the time limit."""
    try:
        result = subprocess.run([sys.executable, SCRIPT, folder, "--quiet", "--metric", "visits_per_ao_ray"],
                                capture_output=True, timeout=TIMEOUT,
                                preexec_fn=limit_memory, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return None, f"still running after {TIMEOUT} s"
    return result.returncode, result.stderr.decode("utf-8", "backslashreplace")


def fresh_folder(name):
    folder = os.path.join(WORKDIR, name.replace(" ", "_").replace("/", "_"))
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    write(folder, "points.jsonl", lines(good_points()))
    write(folder, "metrics.json", json.dumps(CATALOGUE).encode("utf-8"))
    return folder


class Hostile(unittest.TestCase):

    def test_good_folder_is_drawn(self):
        # The base every case damages is itself fine.
        code, stderr = run(fresh_folder("good"))
        self.assertEqual((code, stderr), (0, ""))

    def test_refused_with_one_line_and_exit_2(self):
        for case, name, damage, fragment in REFUSED:
            with self.subTest(case):
                folder = fresh_folder(case)
                if os.path.lexists(os.path.join(folder, name)):
                    os.remove(os.path.join(folder, name))
                damage(folder, name)
                code, stderr = run(folder)
                self.assertNotIn("Traceback", stderr)
                self.assertEqual(code, 2, stderr[-2000:])
                self.assertEqual(len(stderr.splitlines()), 1, stderr[-2000:])
                self.assertTrue(stderr.endswith("\n") and stderr.strip(), stderr)
                self.assertIn(name, stderr)
                self.assertIn(fragment, stderr)
                self.assertLess(len(stderr), 600, "a message line of bounded length")

    def test_unwritable_output_is_exit_4(self):
        # An output that cannot be written (here a FIFO as plots.json, as a
        # full disk would) is exit 4, which clusterlab turns into a failed
        # sweep or tune; unusable input (exit 2) only skips the pictures.
        folder = fresh_folder("plots.json a FIFO")
        fifo(folder, "plots.json")
        code, stderr = run(folder)
        self.assertNotIn("Traceback", stderr)
        self.assertEqual(code, 4, stderr[-2000:])
        self.assertEqual(len(stderr.splitlines()), 1, stderr[-2000:])
        self.assertIn("plots.json: cannot write", stderr)

    def test_odd_names_are_drawn(self):
        for case, points in DRAWN:
            with self.subTest(case):
                folder = fresh_folder(case)
                write(folder, "points.jsonl", lines(points))
                code, stderr = run(folder)
                self.assertEqual((code, stderr), (0, ""))
                with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
                    plots = json.load(file)["plots"]
                self.assertEqual({p["kind"] for p in plots}, {"heatmap", "line", "pareto"} if "10000" in case else
                                 {"heatmap", "pareto"})
                self.assertEqual({p["scene"] for p in plots}, {points[0]["scene"]})
                for picture in plots:
                    self.assertLessEqual(len(picture["file"].encode("utf-8")), 255)
                    with open(os.path.join(folder, picture["file"]), "rb") as png:
                        self.assertEqual(png.read(8), b"\x89PNG\r\n\x1a\n", picture["file"])


if __name__ == "__main__":
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("test_plot_sweep_hostile: skipped, matplotlib is missing (Debian's python3-matplotlib)")
        sys.exit(77)
    os.makedirs(WORKDIR, exist_ok=True)
    unittest.main(argv=[sys.argv[0]])
