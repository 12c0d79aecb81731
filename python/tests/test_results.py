"""clusterlab.read and read_clusters over the command's folders, and the
per-cluster tables' sums against run.json's means."""

import json
import math
import os
import subprocess
import sys

import pytest

import clusterlab
from conftest import SMALL, SOURCE_DIR, run

SCENE = ["--scene", "terrain", "--triangles", "20000"]


@pytest.fixture(scope="module")
def run_folder(command, tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "run"
    run(command, "run", *SCENE, "--method", "clusterlib,morton,flat", "--ao-samples", "2", "--out", str(out), *SMALL)
    return out


def test_read_of_a_run_is_its_run_csv(run_folder):
    table = clusterlab.read(run_folder)
    assert list(table["method"]) == ["clusterlib", "morton", "flat"]
    for column in ("scene", "config.cost_overlap", "config.max_size", "pierced_per_primary_ray",
                   "visits_per_ao_ray", "cost_ratio_primary", "build.top_seconds"):
        assert column in table.columns, column
    record = json.loads((run_folder / "run.json").read_text())
    for row, method in zip(table.itertuples(), record["methods"]):
        if method["method"] == "flat":  # no clusters: null in run.json, empty in run.csv
            assert method["pierced_per_primary_ray"] is None and math.isnan(row.pierced_per_primary_ray)
        else:
            assert row.pierced_per_primary_ray == method["pierced_per_primary_ray"]


def test_cluster_tables_add_up_to_the_run(run_folder):
    record = json.loads((run_folder / "run.json").read_text())
    scene = record["scene"]
    settings = record["settings"]
    pixels = settings["width"] * settings["height"]
    cameras = settings["cameras"]
    primary_rays = pixels * len(cameras)
    hits = sum(round(camera["hit_fraction"] * pixels) for camera in cameras)
    ao_rays = hits * settings["ao_samples"]
    for method in record["methods"]:
        if method["method"] == "flat":
            with pytest.raises(ValueError, match="no table of method 'flat'"):
                clusterlab.read_clusters(run_folder, "flat")
            continue
        table = clusterlab.read_clusters(run_folder, method["method"])
        assert list(table["cluster"]) == list(range(method["cluster_count"]))
        assert table["triangles"].sum() == scene["triangles"]
        assert (table["vertices"] <= 3 * table["triangles"]).all()
        assert (table[["min_x", "min_y", "min_z"]].to_numpy() <= table[["max_x", "max_y", "max_z"]].to_numpy()).all()
        assert table["primary_pierced"].sum() == round(method["pierced_per_primary_ray"] * primary_rays)
        assert table["ao_pierced"].sum() == round(method["pierced_per_ao_ray"] * ao_rays)
        assert table["primary_visits"].sum() == round(method["visits_per_primary_ray"] * primary_rays)
        assert table["ao_visits"].sum() == round(method["visits_per_ao_ray"] * ao_rays)
        assert table["ao_pierced"].sum() > 0


def test_read_of_a_sweep_is_its_points_csv(command, tmp_path):
    out = tmp_path / "sweep"
    run(command, "sweep", *SCENE, "--method", "clusterlib", "--overlap", "0.1,1", "--underfill", "0,0.1",
        "--views", "1", "--ao-samples", "1", "--out", str(out), *SMALL)
    table = clusterlab.read(out)
    assert len(table) == 4
    assert sorted(zip(table["config.cost_underfill"].round(6), table["config.cost_overlap"].round(6))) == \
        [(0.0, 0.1), (0.0, 1.0), (0.1, 0.1), (0.1, 1.0)]
    assert list(table.columns) == list(clusterlab.read(out).columns)
    sweep = json.loads((out / "sweep.json").read_text())
    assert sweep["status"] == "complete"
    sweep["status"] = "running"
    (out / "sweep.json").write_text(json.dumps(sweep))
    with pytest.raises(ValueError, match="not complete"):
        clusterlab.read(out)


def test_read_of_a_tune_is_its_points(command, tmp_path):
    out = tmp_path / "tune"
    run(command, "tune", *SCENE, "--budget", "3", "--views", "1", "--ao-samples", "1", "--out", str(out), *SMALL)
    table = clusterlab.read(out)
    lines = (out / "points.jsonl").read_text().splitlines()
    assert len(table) == len(lines) >= 3
    assert "config.cost_overlap" in table.columns and "cost_ratio_ao" in table.columns


def test_read_refuses_what_is_not_a_results_folder(tmp_path):
    with pytest.raises(ValueError, match="not a clusterlab results folder"):
        clusterlab.read(tmp_path)
    (tmp_path / "run.json").write_text("{}")
    with pytest.raises(ValueError, match="run.csv is missing"):
        clusterlab.read(tmp_path)


def test_read_clu_reads_back_clu_bytes(tmp_path):
    positions, triangles, _ = clusterlab.load_scene("terrain", triangles=3_000)
    clusters = clusterlab.cluster(positions, triangles)
    path = tmp_path / "a.clu"
    path.write_bytes(clusterlab.clu_bytes(clusters))
    back = clusterlab.read_clu(path)
    assert (back.ranges == clusters.ranges).all() and (back.items == clusters.items).all()
    path.write_bytes(clusterlab.clu_bytes(clusters)[:-1])
    with pytest.raises(ValueError, match="header says"):
        clusterlab.read_clu(path)


def test_read_clu_never_reads_what_is_not_a_file(tmp_path):
    import signal
    fifo = tmp_path / "f.clu"
    os.mkfifo(fifo)

    def hung(signum, frame):
        raise AssertionError("read_clu blocked on a FIFO")
    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(10)  # a hang becomes a failure, not a stuck test
    try:
        with pytest.raises(OSError, match="not a regular file"):
            clusterlab.read_clu(fifo)  # blocked in open() before the fix
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    with pytest.raises(OSError, match="not a regular file"):
        clusterlab.read_clu("/dev/zero")  # would read until memory runs out
    claims = tmp_path / "big.clu"
    claims.write_bytes(b"CLU1" + (1 << 28).to_bytes(4, "little") + (0).to_bytes(4, "little"))
    with pytest.raises(ValueError, match="header says 268435456 clusters"):
        clusterlab.read_clu(claims)


def test_clu_bytes_refuses_what_it_would_misstate():
    import numpy
    good = clusterlab.Clusters(numpy.array([[0, 2]], dtype=numpy.uint32), numpy.array([1, 0], dtype=numpy.uint32))
    assert len(clusterlab.clu_bytes(good)) == 12 + 8 + 8
    with pytest.raises(ValueError, match=r"ranges must have shape \(n, 2\)"):
        clusterlab.clu_bytes(clusterlab.Clusters(numpy.zeros((2, 3), dtype=numpy.uint32), good.items))
    with pytest.raises(TypeError, match="ranges must be an integer array"):
        clusterlab.clu_bytes(clusterlab.Clusters(numpy.array([[0.0, 2.5]]), good.items))
    with pytest.raises(ValueError, match="items must lie in 0 to 2"):
        clusterlab.clu_bytes(clusterlab.Clusters(good.ranges, numpy.array([0, 1 << 33], dtype=numpy.int64)))
    with pytest.raises(ValueError, match="items must lie in 0 to 2"):
        clusterlab.clu_bytes(clusterlab.Clusters(good.ranges, numpy.array([0, -1])))


def test_the_documented_example_runs(command, tmp_path):
    out = tmp_path / "sweep"
    run(command, "sweep", *SCENE, "--method", "clusterlib", "--overlap", "0,0.5,1", "--underfill", "0,0.5",
        "--views", "1", "--ao-samples", "2", "--out", str(out), *SMALL)
    example = os.path.join(SOURCE_DIR, "python", "examples", "cluster_and_plot.py")
    picture = tmp_path / "overlap.png"
    done = subprocess.run([sys.executable, example, str(out), str(picture)], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    assert "cost_overlap 0.1: " in done.stdout and "cost_overlap 1.0: " in done.stdout
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
