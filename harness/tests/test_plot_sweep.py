#!/usr/bin/python3
"""Tests of scripts/plot_sweep.py on synthetic points whose best point is known.

    /usr/bin/python3 harness/tests/test_plot_sweep.py SCRIPT WORKDIR CLUSTERLAB

Every synthetic folder gets the metric catalogue of CLUSTERLAB (`clusterlab
metrics --json`), as a sweep or tune folder has it.

Exits 77 (ctest's skip) when matplotlib is missing.
"""

import json
import os
import shutil
import subprocess
import sys
import unittest

SCRIPT, WORKDIR, CLUSTERLAB = sys.argv[1], sys.argv[2], sys.argv[3]
CATALOGUE = os.path.join(WORKDIR, "metrics.json")
UNDERFILL = [0.0, 0.1, 0.25, 0.5, 1.0]
OVERLAP = [0.0, 0.1, 0.3, 1.0]
# The synthetic metric's minimum sits at one grid point, away from the grid's edges and from its first cell.
BEST = (0.25, 0.3)


def synthetic(u, o):
    return 1.0 + (u - BEST[0]) ** 2 + 2.0 * (o - BEST[1]) ** 2


def point(scene, method, config, metric, clusters):
    return {"scene": scene, "method": method, "config": config, "schema_version": 1, "visits_per_ao_ray": metric,
            "pierced_per_ao_ray": None if metric is None else metric * 0.5, "cluster_count": clusters}


def write_points(folder, points, extra_lines=()):
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    with open(os.path.join(folder, "points.jsonl"), "w", encoding="utf-8") as file:
        for p in points:
            file.write(json.dumps(p) + "\n")
        for line in extra_lines:
            file.write(line + "\n")
    shutil.copy(CATALOGUE, os.path.join(folder, "metrics.json"))


def run(folder, *arguments):
    # The synthetic points carry visits_per_ao_ray; the default metric
    # (cost_ratio_ao) is tested on its own.
    if "--metric" not in arguments and "--default-metric" not in arguments:
        arguments = ("--metric", "visits_per_ao_ray") + arguments
    arguments = tuple(a for a in arguments if a != "--default-metric")
    return subprocess.run([sys.executable, SCRIPT, folder, *arguments], capture_output=True, text=True, timeout=300)


def sizes(extra):
    return {"max_size": 128, "min_size": 32, **extra}


def grid_points():
    points = []
    # The cross product written column-major and shuffled by a fixed stride, so that
    # a cell placed by line order instead of by value would be caught.
    order = [(u, o) for o in OVERLAP for u in UNDERFILL]
    order = [order[(7 * i) % len(order)] for i in range(len(order))]
    assert len(set(order)) == len(UNDERFILL) * len(OVERLAP)
    for u, o in order:
        clusters = 1000 + int(100 * u) - int(50 * o)
        points.append(point("grid", "clusterlib", sizes({"cost_underfill": u, "cost_overlap": o}), synthetic(u, o),
                            clusters))
    points.append(point("grid", "morton", {"max_size": 128}, 1.9, 900))
    points.append(point("grid", "index", {"max_size": 128}, 2.5, 900))
    points.append(point("grid", "flat", {}, None, None))
    return points


def line_points():
    points = [point("line", "clusterlib", sizes({"cost_underfill": u, "cost_overlap": 0.1}), synthetic(u, 0.1), 1000)
              for u in UNDERFILL]
    points.append(point("line", "morton", {"max_size": 128}, 1.5, 990))
    points.append(point("line", "morton", {"max_size": 64}, 1.2, 1980))
    return points


class PlotSweep(unittest.TestCase):

    def test_the_default_metric_is_the_tunes_objective(self):
        folder = os.path.join(WORKDIR, "default_metric")
        write_points(folder, grid_points())  # they carry visits_per_ao_ray only
        result = run(folder, "--default-metric")
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("has the metric 'cost_ratio_ao'", result.stderr)

    def test_heatmap_cells_hold_their_grid_points(self):
        folder = os.path.join(WORKDIR, "grid")
        write_points(folder, grid_points())
        result = run(folder)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            plots = json.load(file)
        self.assertEqual(plots["metric"], "visits_per_ao_ray")
        self.assertEqual(plots["label"], "cluster visits per AO ray")
        heatmaps = [p for p in plots["plots"] if p["kind"] == "heatmap"]
        self.assertEqual(len(heatmaps), 1)
        heatmap = heatmaps[0]
        self.assertEqual((heatmap["scene"], heatmap["method"]), ("grid", "clusterlib"))
        self.assertEqual((heatmap["row_knob"], heatmap["column_knob"]), ("cost_underfill", "cost_overlap"))
        self.assertEqual(heatmap["rows"], UNDERFILL)
        self.assertEqual(heatmap["columns"], OVERLAP)
        for r, u in enumerate(UNDERFILL):
            for c, o in enumerate(OVERLAP):
                self.assertAlmostEqual(heatmap["cells"][r][c], synthetic(u, o), places=12, msg=f"cell {u}, {o}")
        best = heatmap["best"]
        self.assertEqual((UNDERFILL[best["row"]], OVERLAP[best["column"]]), BEST)
        self.assertAlmostEqual(best["value"], 1.0)
        for picture in plots["plots"]:
            with open(os.path.join(folder, picture["file"]), "rb") as png:
                self.assertEqual(png.read(8), b"\x89PNG\r\n\x1a\n", picture["file"])
        pareto = [p for p in plots["plots"] if p["kind"] == "pareto"]
        self.assertEqual(len(pareto), 1)
        self.assertEqual(pareto[0]["points"], len(UNDERFILL) * len(OVERLAP) + 2)  # flat has no clusters

    def test_pareto_front_is_the_non_dominated_points(self):
        folder = os.path.join(WORKDIR, "grid_front")
        points = grid_points()
        write_points(folder, points)
        self.assertEqual(run(folder).returncode, 0)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            front = [p for p in json.load(file)["plots"] if p["kind"] == "pareto"][0]["front"]
        measured = [(p["cluster_count"], p["visits_per_ao_ray"]) for p in points if p["cluster_count"] is not None]
        expected = sorted({pair for pair in measured
                           if not any(o[0] <= pair[0] and o[1] <= pair[1] and o != pair for o in measured)})
        self.assertEqual(sorted((p["cluster_count"], p["value"]) for p in front), expected)

    def test_pareto_marks_the_default_and_the_best(self):
        folder = os.path.join(WORKDIR, "grid_marks")
        write_points(folder, grid_points())
        self.assertEqual(run(folder).returncode, 0)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            marked = [p for p in json.load(file)["plots"] if p["kind"] == "pareto"][0]["marked"]
        self.assertEqual((marked["default"]["config"]["cost_underfill"], marked["default"]["config"]["cost_overlap"]),
                         (0.1, 0.1))
        self.assertAlmostEqual(marked["default"]["value"], synthetic(0.1, 0.1))
        self.assertEqual((marked["best"]["config"]["cost_underfill"], marked["best"]["config"]["cost_overlap"]), BEST)
        # A tune folder names its own default.
        with open(os.path.join(folder, "tune.json"), "w", encoding="utf-8") as file:
            json.dump({"default": {"config": sizes({"cost_underfill": 0.5, "cost_overlap": 1.0})}}, file)
        self.assertEqual(run(folder).returncode, 0)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            marked = [p for p in json.load(file)["plots"] if p["kind"] == "pareto"][0]["marked"]
        self.assertEqual(marked["default"]["config"]["cost_underfill"], 0.5)

    def test_scatter_sets_the_counts_against_the_median_time(self):
        folder = os.path.join(WORKDIR, "scatter")
        points = grid_points()
        for i, p in enumerate(points):
            if p["method"] == "flat":
                continue
            p["cost_ratio_ao"] = 1.0 + 0.01 * i
            # Three repeats of the throughput ratio: the time ratio is their inverse.
            p["spread"] = {"ao_ratio": {"samples": [0.5, 0.8, 0.625]}}
        points[0].pop("spread")
        points[0]["ao_ratio"] = 0.25  # one timing only: no bar
        write_points(folder, points)
        result = run(folder)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            scatter = [p for p in json.load(file)["plots"] if p["kind"] == "scatter"]
        self.assertEqual(len(scatter), 1)
        self.assertEqual(scatter[0]["methods"], ["clusterlib", "index", "morton"])
        panels = {(p["ray"], p["metric"]): p["points"] for p in scatter[0]["panels"]}
        self.assertEqual(set(panels), {("ao", "cost_ratio_ao"), ("ao", "pierced_per_ao_ray"),
                                       ("ao", "visits_per_ao_ray")})
        cost = panels[("ao", "cost_ratio_ao")]
        self.assertEqual(len(cost), len(points) - 1)  # flat is not a point of its own
        first = [v for v in cost if v["x"] == 1.0][0]
        self.assertEqual((first["median"], first["min"], first["max"]), (4.0, 4.0, 4.0))
        other = [v for v in cost if v["x"] == 1.01][0]
        self.assertAlmostEqual(other["median"], 1.6)
        self.assertAlmostEqual(other["min"], 1.25)
        self.assertAlmostEqual(other["max"], 2.0)
        # Untimed points draw no scatter.
        write_points(folder, grid_points())
        self.assertEqual(run(folder).returncode, 0)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            self.assertFalse([p for p in json.load(file)["plots"] if p["kind"] == "scatter"])

    def test_one_knob_is_a_line_with_the_baselines_at_the_same_size(self):
        folder = os.path.join(WORKDIR, "line")
        write_points(folder, line_points())
        result = run(folder, "--metric", "pierced_per_ao_ray")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            plots = json.load(file)
        lines = [p for p in plots["plots"] if p["kind"] == "line" and p["method"] == "clusterlib"]
        self.assertEqual(len(lines), 1)
        self.assertEqual(lines[0]["knob"], "cost_underfill")
        self.assertEqual(lines[0]["x"], UNDERFILL)
        self.assertEqual(lines[0]["y"], [synthetic(u, 0.1) * 0.5 for u in UNDERFILL])
        self.assertEqual(lines[0]["x"][lines[0]["best"]["index"]], 0.25)
        # Only the morton point at max_size 128 matches the line's sizes.
        self.assertEqual([(b["method"], b["value"]) for b in lines[0]["baselines"]], [("morton", 0.75)])
        self.assertFalse([p for p in plots["plots"] if p["kind"] == "heatmap"])
        # morton ran at two sizes: its own line over max_size.
        morton = [p for p in plots["plots"] if p["kind"] == "line" and p["method"] == "morton"]
        self.assertEqual([(m["knob"], m["x"], m["y"]) for m in morton], [("max_size", [64, 128], [0.6, 0.75])])

    def test_knobs_that_move_together_are_one_knob(self):
        # min_size a quarter of max_size, as tune --tune-sizes makes them: one line over max_size, no heatmap.
        folder = os.path.join(WORKDIR, "tied")
        write_points(folder, [point("tied", "clusterlib", {"min_size": m // 4, "max_size": m, "cost_underfill": 0.1},
                                    float(m), 10 * m) for m in (32, 64, 128, 256)])
        self.assertEqual(run(folder).returncode, 0)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            plots = json.load(file)["plots"]
        self.assertEqual([(p["kind"], p.get("knob")) for p in plots], [("line", "max_size"), ("pareto", None)])

    def test_metric_of_sweep_json_is_the_default(self):
        folder = os.path.join(WORKDIR, "sweep_metric")
        write_points(folder, line_points())
        with open(os.path.join(folder, "sweep.json"), "w", encoding="utf-8") as file:
            json.dump({"metric": "cluster_count"}, file)
        self.assertEqual(run(folder, "--default-metric").returncode, 0)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            self.assertEqual(json.load(file)["metric"], "cluster_count")

    def test_bad_input_is_one_line_and_exit_2(self):
        folder = os.path.join(WORKDIR, "damaged")
        write_points(folder, line_points(), ['{"scene": "line", "method": "clu'])
        result = run(folder)
        self.assertEqual(result.returncode, 2)
        self.assertRegex(result.stderr, r"^plot_sweep: .*points.jsonl:8: not JSON .*\n$")
        result = run(os.path.join(WORKDIR, "no-such-folder"))
        self.assertEqual((result.returncode, result.stderr.count("\n")), (2, 1))
        write_points(folder, line_points())
        result = run(folder, "--metric", "no_such_metric")
        self.assertEqual(result.returncode, 2)
        self.assertIn("no point of", result.stderr)

    def test_labels_come_from_the_catalogue(self):
        folder = os.path.join(WORKDIR, "catalogue")
        write_points(folder, line_points())
        self.assertEqual(run(folder, "--metric", "pierced_per_ao_ray").returncode, 0)
        with open(os.path.join(folder, "plots.json"), encoding="utf-8") as file:
            plots = json.load(file)
        with open(CATALOGUE, encoding="utf-8") as file:
            entry = [m for m in json.load(file)["metrics"] if m["name"] == "pierced_per_ao_ray"][0]
        self.assertEqual((plots["label"], plots["unit"], plots["better"]), (entry["label"], entry["unit"], "min"))
        os.remove(os.path.join(folder, "metrics.json"))
        result = run(folder)
        self.assertEqual((result.returncode, result.stderr.count("\n")), (2, 1))
        self.assertIn("no metric catalogue", result.stderr)


if __name__ == "__main__":
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("test_plot_sweep: skipped, matplotlib is missing (Debian's python3-matplotlib)")
        sys.exit(77)
    os.makedirs(WORKDIR, exist_ok=True)
    with open(CATALOGUE, "w", encoding="utf-8") as catalogue:
        subprocess.run([CLUSTERLAB, "metrics", "--json"], stdout=catalogue, check=True, timeout=60)
    unittest.main(argv=[sys.argv[0]])
