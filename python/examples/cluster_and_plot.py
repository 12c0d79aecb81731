#!/usr/bin/python3
"""An example of the clusterlab module (doc/python.md), run by its tests.

1. A mesh made with numpy (a wavy height field) is clustered twice, with
   the default knobs and with a high overlap cost, and the cluster sizes
   and box areas compared.
2. A sweep's points are read into pandas and one metric plotted against
   cost_overlap, one line per cost_underfill.

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/cluster_and_plot.py SWEEP_FOLDER OUT.png
"""

import sys

import numpy

import clusterlab


def height_field(n):
    """(n + 1)^2 vertices on a wavy surface, 2 n^2 triangles."""
    x, z = numpy.meshgrid(numpy.linspace(0, 10, n + 1), numpy.linspace(0, 10, n + 1))
    y = numpy.sin(x) * numpy.cos(0.7 * z)
    positions = numpy.stack([x, y, z], axis=-1).reshape(-1, 3).astype(numpy.float32)
    corner = (numpy.arange(n)[None, :] + (n + 1) * numpy.arange(n)[:, None]).ravel()
    triangles = numpy.concatenate([
        numpy.stack([corner, corner + n + 1, corner + 1], axis=1),
        numpy.stack([corner + 1, corner + n + 1, corner + n + 2], axis=1)]).astype(numpy.uint32)
    return positions, triangles


def box_areas(positions, triangles, clusters):
    """Surface area of each cluster's box."""
    corners = positions[triangles[clusters.items]]            # per item, its 3 vertices
    starts = clusters.ranges[:, 0]
    low = numpy.minimum.reduceat(corners.min(axis=1), starts)  # clusters are consecutive runs of items
    high = numpy.maximum.reduceat(corners.max(axis=1), starts)
    size = high - low
    return 2 * (size[:, 0] * size[:, 1] + size[:, 1] * size[:, 2] + size[:, 2] * size[:, 0])


def main(sweep_folder, picture):
    positions, triangles = height_field(200)
    for overlap in (0.1, 1.0):
        clusters = clusterlab.cluster(positions, triangles, min_size=32, max_size=128, cost_overlap=overlap)
        sizes = clusters.ranges[:, 1]
        print(f"cost_overlap {overlap}: {len(sizes)} clusters of {sizes.mean():.1f} triangles "
              f"(min {sizes.min()}, max {sizes.max()}), "
              f"total box area {box_areas(positions, triangles, clusters).sum():.0f}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    points = clusterlab.read(sweep_folder)
    points = points[points["method"] == "clusterlib"]
    figure, axes = plt.subplots(figsize=(5, 3.5))
    for underfill, group in points.groupby("config.cost_underfill"):
        group = group.sort_values("config.cost_overlap")
        axes.plot(group["config.cost_overlap"], group["cost_ratio_ao"], marker="o",
                  label=f"cost_underfill {underfill:g}")
    axes.set_xlabel("cost_overlap")
    axes.set_ylabel("modelled AO cost, two-level / flat")
    axes.set_title(f"{points['scene'].iloc[0]}, {len(points)} points (lower is better)")
    axes.legend()
    figure.tight_layout()
    figure.savefig(picture, dpi=120)
    print(f"wrote {picture}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
