#!/usr/bin/env python3
"""The resy Python module, tested against mathematics (ctest runs this with PYTHONPATH set)."""
import os
import sys
import tempfile

import numpy as np

import resy


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


def reversed_half(triangles, seed):
    rng = np.random.default_rng(seed)
    t = triangles.copy()
    flip = rng.random(len(t)) < 0.5
    t[flip] = t[flip][:, [0, 2, 1]]
    return t


def main():
    check(isinstance(resy.__version__, str) and resy.__version__.count(".") == 2, "version " + resy.__version__)
    check("klein-figure8" in resy.shape_names(), "shape names")

    # Topology of a Klein bottle stored with a random half of its triangles reversed.
    points, triangles = resy.generate("klein-figure8", 16)
    check(points.shape[1] == 3 and triangles.shape[1] == 3, "arrays of shape (V,3) and (F,3)")
    for seed in (1, 2):
        report = resy.topology_report(points, reversed_half(triangles, seed))
        check(report["euler_characteristic"] == 0 and report["orientable"] is False
              and report["classification"] == "Klein bottle", "Klein bottle whatever the stored orders (seed %d)" % seed)
        check(len(points) - report["edges"] + len(triangles) == 0, "V - E + F = 0")

    # Poincare-Hopf: index numerators sum to N chi exactly, on the Klein bottle and on Boy's surface.
    for shape, chi in (("klein-figure8", 0), ("boy", 1)):
        p, t = resy.generate(shape, 16)
        for n in (2, 4):
            field = resy.smoothest_field(p, reversed_half(t, 3), n=n)
            total = sum(s["index_numerator"] for s in field["singularities"])
            check(total == field["index_sum"] == n * chi, "%s N=%d: sum of numerators %d = N chi = %d" % (shape, n, total, n * chi))
            d = field["directions"]
            lengths = np.linalg.norm(d, axis=1)
            check(np.all(np.abs(lengths - 1) < 1e-9), "%s N=%d: unit directions" % (shape, n))

    # The normalized field on a Klein bottle whose smoothest field is localized: no near-zero vertex
    # left, and Poincare-Hopf still holds.
    p, t = resy.generate("klein-bottle", 16)
    smooth = resy.smoothest_field(p, t)
    normalized = resy.smoothest_field(p, t, normalization_iterations=3)
    check(smooth["near_zero_fraction"] > 0.05, "the smoothest field of the Klein bottle is localized (%.3f)" % smooth["near_zero_fraction"])
    check(normalized["near_zero_fraction"] == 0 and normalized["normalization_iterations"] == 3, "the normalized field has no near-zero vertex")
    check(normalized["index_sum"] == 0, "normalized field: index sum 0 = 4 chi")
    try:
        resy.smoothest_field(p, t, normalization_iterations=-1)
        check(False, "a negative normalization count raises")
    except ValueError:
        check(True, "a negative normalization count raises ValueError")

    # A designed singular element of index +1/4 on a sphere: the indices still sum to 4 chi = 8.
    p, t = resy.generate("sphere", 12)
    designed = resy.designed_field(p, t, [{"vertex": 0, "index_numerator": 1}], n=4)
    check(designed["index_sum"] == 8, "designed field on a sphere: index sum 8")

    # Orientation: a torus stored with half its triangles reversed gets a seam-free section.
    p, t = resy.generate("torus", 12)
    oriented = resy.orient(p, reversed_half(t, 5))
    check(oriented["seam_edges_before"] > 0 and oriented["seam_edges_after"] == 0, "orient removes every seam of a torus")
    check(resy.topology_report(p, oriented["triangles"])["seam_edges"] == 0, "the reoriented torus has no seam as stored")

    # A picture: both side colours on a one-sided surface.
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "klein.png")
        field = resy.smoothest_field(points, triangles)
        picture = resy.render(points, triangles, path, width=200, height=160, singularities=field["singularities"])
        with open(path, "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", "a PNG is written")
        check(picture["width"] == 200 and 0 < picture["front_fraction"] < 1, "both side colours appear")

    # Bad input raises resy.Error with the library's error name.
    try:
        resy.topology_report(points, np.array([[0, 1, len(points)]]))
        check(False, "an index out of range raises")
    except resy.Error as e:
        check("ERROR_INDEX_OUT_OF_RANGE" in str(e), "an index out of range raises resy.Error")
    try:
        resy.read_soup("/nonexistent/mesh.off")
        check(False, "a missing file raises")
    except resy.Error as e:
        check("ERROR_CANNOT_OPEN_FILE" in str(e), "a missing file raises resy.Error")
    print("ALL CHECKS PASSED")


if __name__ == "__main__":
    main()
