#!/usr/bin/env python3
"""Writes one planar grasp problem (the JSON that `poinsot check2d` reads) with many contacts,
for measuring check2d on large inputs (e.g. `/usr/bin/time -v poinsot check2d grasp.json`).

  scripts/planar_grasp.py --contacts 1000 > grasp.json
  scripts/planar_grasp.py --contacts 10000 --shape rectangle --mu 0 | poinsot check2d -

Shapes: ellipse (SPEC 5: rx = 2, ry = 1, inward normals, o at the centre), rectangle (4 x 2,
axis-aligned normals: parallel faces, as fixtures have) and disc (unit circle: every line of a
frictionless contact passes through o). Contacts at seeded uniformly random positions.
"""

import argparse
import json
import math
import random
import sys


def ellipse(rng):
    t = rng.uniform(0.0, 2.0 * math.pi)
    nx, ny = -math.cos(t), -2.0 * math.sin(t)
    length = math.hypot(nx, ny)
    return [2.0 * math.cos(t), math.sin(t)], [nx / length, ny / length]


def rectangle(rng):
    s = rng.uniform(0.0, 12.0)
    if s < 4.0:
        return [-2.0 + s, -1.0], [0.0, 1.0]
    if s < 6.0:
        return [2.0, -1.0 + (s - 4.0)], [-1.0, 0.0]
    if s < 10.0:
        return [2.0 - (s - 6.0), 1.0], [0.0, -1.0]
    return [-2.0, 1.0 - (s - 10.0)], [1.0, 0.0]


def disc(rng):
    t = rng.uniform(0.0, 2.0 * math.pi)
    return [math.cos(t), math.sin(t)], [-math.cos(t), -math.sin(t)]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--contacts", type=int, required=True, help="number of contacts (at least 2)")
    parser.add_argument("--shape", choices=["ellipse", "rectangle", "disc"], default="ellipse")
    parser.add_argument("--mu", type=float, default=math.tan(math.radians(20.0)), help="friction (default tan 20 deg)")
    parser.add_argument("--seed", type=int, default=1)
    arguments = parser.parse_args()
    if arguments.contacts < 2:
        parser.error("--contacts must be at least 2")
    rng = random.Random(arguments.seed)
    place = {"ellipse": ellipse, "rectangle": rectangle, "disc": disc}[arguments.shape]
    contacts = []
    for _ in range(arguments.contacts):
        point, normal = place(rng)
        contacts.append({"point": point, "normal": normal})
    problem = {
        "dimension": 2,
        "name": f"{arguments.shape}, {arguments.contacts} contacts, seed {arguments.seed}",
        "mu": arguments.mu,
        "origin": [0.0, 0.0],
        "contacts": contacts,
    }
    json.dump(problem, sys.stdout, separators=(",", ":"))
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
