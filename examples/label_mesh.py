#!/usr/bin/env python3
"""Labels a mesh with poinsot and plots the result (issue 14's example).

    PYTHONPATH=build/release/python python3 examples/label_mesh.py [MESH] [--out PICTURE.png]

Generates three-ray contact candidates on the mesh (default: assimp's Wuson.off test model,
Debian assimp-testmodels), decides each with the exact FC_Test_1, and draws two panels: the
mesh with the three best force-closure grasps (contact points and inward normals) and the
distribution of log10 Q1 over the force-closure candidates (smaller is better), with the share of
force-closure candidates. Also prints one line per drawn grasp.
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

import poinsot  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("mesh", nargs="?", default="/usr/share/assimp/models/OFF/Wuson.off")
parser.add_argument("--out", default="docs/label_mesh.png")
parser.add_argument("--count", type=int, default=5000)
parser.add_argument("--mu", type=float, default=0.5)
arguments = parser.parse_args()

labels = poinsot.contacts(arguments.mesh, count=arguments.count, mu=arguments.mu, seed=1)
fc = labels["closure"] == poinsot.FORCE_CLOSURE
print(f"{arguments.mesh}: {len(fc)} candidates, {fc.sum()} force closure ({100 * fc.mean():.1f} %)")

# the mesh as poinsot used it (welded, oriented), for drawing
mesh = poinsot.load_mesh(arguments.mesh)
vertices, faces = mesh["vertices"], mesh["faces"]

figure = plt.figure(figsize=(9.0, 4.2), dpi=80)
axes = figure.add_subplot(1, 2, 1, projection="3d")
axes.add_collection3d(Poly3DCollection(vertices[faces], facecolor="#d0d0d8", edgecolor="#9090a0", linewidth=0.1,
                                       alpha=0.35))
low, high = vertices.min(axis=0), vertices.max(axis=0)
centre, half = (low + high) / 2, 0.55 * (high - low).max() / 2
for set_limits, c in zip((axes.set_xlim, axes.set_ylim, axes.set_zlim), centre):
    set_limits(c - half, c + half)
size = labels["mesh"]["r_max"]
colours = ["#d62728", "#1f77b4", "#2ca02c"]
for rank, (points, normals, q1) in enumerate(zip(labels["points"][fc][:3], labels["normals"][fc][:3],
                                                 labels["q1"][fc][:3])):
    axes.scatter(*points.T, color=colours[rank], s=30, depthshade=False, label=f"#{rank + 1}: Q1 = {q1:.3f}")
    axes.quiver(*(points - 0.3 * size * normals).T, *normals.T, length=0.3 * size, color=colours[rank])
    print(f"grasp {rank + 1}: Q1 {q1:.4f}, contacts {np.round(points, 3).tolist()}")
axes.set_title(f"{os.path.basename(arguments.mesh)}: best force-closure grasps", fontsize=10)
axes.legend(fontsize=8, loc="upper left")
axes.set_axis_off()

histogram = figure.add_subplot(1, 2, 2)
histogram.hist(np.log10(labels["q1"][fc]), bins=40, color="#1f77b4")
histogram.set_xlabel("log10 Q1 of the force-closure candidates (smaller is better)")
histogram.set_ylabel("candidates")
histogram.set_title(f"{fc.sum()} of {len(fc)} candidates force closure, mu = {arguments.mu}", fontsize=10)
figure.tight_layout()
figure.savefig(arguments.out)
print(f"wrote {arguments.out}")
