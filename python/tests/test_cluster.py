"""clusterlab.cluster and cluster_boxes: the command's clusters, clear
errors, and the same result whatever the threads."""

import numpy
import pytest

import clusterlab
from conftest import SMALL, run, shared_scene


def export(command, tmp_path, scene, *knobs):
    out = tmp_path / "clu"
    run(command, "run", "--scene", scene, "--method", "clusterlib", "--export-clusters", str(out),
        "--out", str(tmp_path / "run"), "--views", "1", "--ao-samples", "0", *SMALL, *knobs)
    return (out / "clusterlib.clu").read_bytes()


def test_equals_the_command_export_on_a_shared_scene(command, tmp_path):
    scene = shared_scene("bunny")
    positions, triangles, name = clusterlab.load_scene(scene)
    assert name == "bunny"
    ours = clusterlab.clu_bytes(clusterlab.cluster(positions, triangles))
    assert ours == export(command, tmp_path, scene)


@pytest.mark.parametrize("knobs,options", [
    (dict(min_size=16, max_size=64, cost_underfill=0.5, cost_overlap=1.0),
     ["--min-size", "16", "--max-size", "64", "--underfill", "0.5", "--overlap", "1"]),
    (dict(adjacency="edges", max_vertices=64, cost_underfill_vertices=0.2),
     ["--adjacency", "edges", "--max-vertices", "64", "--underfill-vertices", "0.2"]),
    (dict(presplit=2000), ["--presplit", "2000"]),
])
def test_equals_the_command_export_with_knobs(command, tmp_path, knobs, options):
    positions, triangles, _ = clusterlab.load_scene("city", triangles=20_000)
    ours = clusterlab.clu_bytes(clusterlab.cluster(positions, triangles, **knobs))
    assert ours == export(command, tmp_path, "city", "--triangles", "20000", *options)


def test_the_same_clusters_whatever_the_threads():
    positions, triangles, _ = clusterlab.load_scene("foliage", triangles=30_000)
    results = [clusterlab.cluster(positions, triangles, threads=n) for n in (0, 1, 2)]
    for other in results[1:]:
        assert numpy.array_equal(results[0].ranges, other.ranges)
        assert numpy.array_equal(results[0].items, other.items)


def test_a_clustering_covers_every_triangle_within_its_sizes():
    positions, triangles, _ = clusterlab.load_scene("terrain", triangles=10_000)
    clusters = clusterlab.cluster(positions, triangles, min_size=20, max_size=40)
    assert clusters.ranges.dtype == numpy.uint32 and clusters.items.dtype == numpy.uint32
    assert numpy.array_equal(numpy.sort(clusters.items), numpy.arange(len(triangles)))
    sizes = clusters.ranges[:, 1]
    assert sizes.max() <= 40 and (sizes < 20).sum() <= 1
    assert numpy.array_equal(clusters.ranges[1:, 0], numpy.cumsum(sizes)[:-1])


def test_other_integer_dtypes_give_the_same_clusters():
    positions, triangles, _ = clusterlab.load_scene("terrain", triangles=5_000)
    reference = clusterlab.cluster(positions, triangles)
    for dtype in (numpy.int32, numpy.int64, numpy.uint64, numpy.uint16):
        if triangles.max() > numpy.iinfo(dtype).max:
            continue
        other = clusterlab.cluster(positions, triangles.astype(dtype))
        assert numpy.array_equal(reference.items, other.items), dtype
    strided = numpy.zeros((len(triangles), 6), numpy.uint32)
    strided[:, ::2] = triangles
    assert numpy.array_equal(reference.items, clusterlab.cluster(positions, strided[:, ::2]).items)


def test_boxes_of_triangles_cluster_as_the_triangles_do():
    positions, triangles, _ = clusterlab.load_scene("spheres", triangles=20_000)
    corners = positions[triangles]
    boxes = numpy.stack([corners.min(axis=1), corners.max(axis=1)], axis=1)
    centroids = ((boxes[:, 0] + boxes[:, 1]) * numpy.float32(0.5)).astype(numpy.float32)
    by_boxes = clusterlab.cluster_boxes(boxes, centroids)
    by_triangles = clusterlab.cluster(positions, triangles)
    assert numpy.array_equal(by_boxes.items, by_triangles.items)
    flat = clusterlab.cluster_boxes(numpy.ascontiguousarray(boxes.reshape(-1, 6)), centroids)
    assert numpy.array_equal(flat.ranges, by_boxes.ranges)


def cluster_error(call):
    with pytest.raises(clusterlab.ClusterError) as raised:
        call()
    assert str(raised.value) == "clusterlib: " + raised.value.code
    return raised.value.code


def test_clusterlib_refusals_raise_cluster_error_with_their_code():
    positions, triangles, _ = clusterlab.load_scene("terrain", triangles=2_000)
    assert cluster_error(lambda: clusterlab.cluster(positions, triangles, min_size=200, max_size=100)) \
        == "NVCLUSTER_ERROR_INVALID_CONFIG_CLUSTER_SIZES"
    assert cluster_error(lambda: clusterlab.cluster(positions, triangles, cost_overlap=-1.0)) \
        == "NVCLUSTER_ERROR_INVALID_COST"
    broken = positions.copy()
    broken[triangles[7, 1], 2] = numpy.nan
    assert cluster_error(lambda: clusterlab.cluster(broken, triangles)) == "NVCLUSTER_ERROR_NON_FINITE_INPUT"
    boxes = numpy.zeros((4, 2, 3), numpy.float32)
    boxes[2, 0, 1] = 1.0  # min above max
    assert cluster_error(lambda: clusterlab.cluster_boxes(boxes, numpy.zeros((4, 3), numpy.float32))) \
        == "NVCLUSTER_ERROR_INVERTED_BOUNDING_BOX"
    assert issubclass(clusterlab.ClusterError, RuntimeError)


def test_wrong_arrays_raise_type_or_value_errors():
    positions, triangles, _ = clusterlab.load_scene("terrain", triangles=2_000)
    cases = [
        (TypeError, "float32", lambda: clusterlab.cluster(positions.astype(numpy.float64), triangles)),
        (TypeError, "numpy array, not list", lambda: clusterlab.cluster(positions.tolist(), triangles)),
        (ValueError, r"shape \(n, 3\)", lambda: clusterlab.cluster(positions[:, :2].copy(), triangles)),
        (ValueError, r"shape \(n, 3\)", lambda: clusterlab.cluster(positions.ravel(), triangles)),
        (ValueError, "C-contiguous", lambda: clusterlab.cluster(numpy.asfortranarray(positions), triangles)),
        (TypeError, "integer", lambda: clusterlab.cluster(positions, triangles.astype(numpy.float32))),
        (ValueError, r"shape \(m, 3\)", lambda: clusterlab.cluster(positions, triangles[:, :2])),
        (ValueError, r"triangles\[0\] names vertex -1", lambda: clusterlab.cluster(positions, triangles.astype(numpy.int64) - 1)),
        (ValueError, "names vertex", lambda: clusterlab.cluster(positions[:10].copy(), triangles)),
        (ValueError, "names vertex", lambda: clusterlab.cluster(positions, triangles.astype(numpy.uint64) + 2**40)),
        (ValueError, "adjacency", lambda: clusterlab.cluster(positions, triangles, adjacency="faces")),
        (ValueError, "min_size", lambda: clusterlab.cluster(positions, triangles, min_size=-1)),
        (ValueError, "threads", lambda: clusterlab.cluster(positions, triangles, threads=-2)),
        (ValueError, "centroids", lambda: clusterlab.cluster_boxes(numpy.zeros((3, 6), numpy.float32),
                                                                  numpy.zeros((4, 3), numpy.float32))),
        (ValueError, r"\(n, 2, 3\)", lambda: clusterlab.cluster_boxes(numpy.zeros((3, 3, 2), numpy.float32),
                                                                     numpy.zeros((3, 3), numpy.float32))),
        (ValueError, "no built-in scene or file", lambda: clusterlab.load_scene("/nonexistent/scene.glb")),
    ]
    for error, message, call in cases:
        with pytest.raises(error, match=message):
            call()


def test_empty_input_gives_no_clusters():
    clusters = clusterlab.cluster(numpy.zeros((0, 3), numpy.float32), numpy.zeros((0, 3), numpy.uint32))
    assert clusters.ranges.shape == (0, 2) and clusters.items.shape == (0,)


def test_results_own_their_memory():
    positions, triangles, _ = clusterlab.load_scene("terrain", triangles=2_000)
    items = clusterlab.cluster(positions, triangles).items
    del positions, triangles
    assert numpy.array_equal(numpy.sort(items), numpy.arange(len(items)))
