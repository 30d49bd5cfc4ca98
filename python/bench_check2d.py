#!/usr/bin/env python3
"""`poinsot.check2d` on 10^6 grasps in one call against `poinsot check2d --brief` on the same
grasps as JSON Lines, side by side (issue 14's target: at most 0.5 us per grasp and at least
10 times the command's throughput).

    PYTHONPATH=build/release/python python3 python/bench_check2d.py [--grasps 1000000]
        [--contacts 4] [--rounds 3] [--binary build/release/apps/poinsot]

The grasps are SPEC 5's seeded ellipse grasps (rx = 2, ry = 1, mu = 0.364). Each round times,
in turn, the module with every core, the module on one thread, and the command (wall time of
the process: reading, deciding and printing, as a labelling pipeline pays it); the table
has the median of the rounds. The module's and the command's verdicts and Q_G are compared on
every grasp.
"""

import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

import poinsot

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--grasps", type=int, default=1_000_000)
parser.add_argument("--contacts", type=int, default=4)
parser.add_argument("--rounds", type=int, default=3)
parser.add_argument("--binary", default=os.path.join(os.path.dirname(__file__), "..", "build", "release", "apps", "poinsot"))
arguments = parser.parse_args()

n, k, mu = arguments.grasps, arguments.contacts, 0.364
angles = np.random.default_rng(1).uniform(0.0, 2.0 * np.pi, size=(n, k))
points = np.stack([2.0 * np.cos(angles), np.sin(angles)], axis=-1)
normals = -np.stack([np.cos(angles) / 2.0, np.sin(angles)], axis=-1)

with tempfile.TemporaryDirectory() as directory:
    path = os.path.join(directory, "grasps.jsonl")
    with open(path, "w", encoding="ascii") as stream:
        for p, q in zip(points.tolist(), normals.tolist()):
            stream.write(json.dumps({"dimension": 2, "mu": mu,
                                     "contacts": [{"point": a, "normal": b} for a, b in zip(p, q)]}) + "\n")
    size = os.path.getsize(path)
    module_all, module_one, command = [], [], []
    for _ in range(arguments.rounds):
        started = time.perf_counter()
        answers = poinsot.check2d(points, normals, mu)
        module_all.append(time.perf_counter() - started)
        started = time.perf_counter()
        poinsot.check2d(points, normals, mu, threads=1)
        module_one.append(time.perf_counter() - started)
        started = time.perf_counter()
        done = subprocess.run([arguments.binary, "check2d", "--brief", path], capture_output=True, text=True, check=True)
        command.append(time.perf_counter() - started)

lines = [json.loads(line) for line in done.stdout.splitlines()]
codes = np.array([poinsot.CLOSURE_CODES[line["closure"]] for line in lines], dtype=np.int8)
q_g = np.array([line["quality"].get("q_g", np.nan) for line in lines])
agree = np.array_equal(codes, answers["closure"]) and np.array_equal(q_g, answers["q_g"], equal_nan=True)

median = statistics.median
per = lambda seconds: 1e6 * median(seconds) / n  # noqa: E731
print(f"{n} grasps of {k} contacts (JSON Lines {size / 1e6:.0f} MB), {arguments.rounds} rounds, "
      f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}; "
      f"FC {100 * np.mean(answers['closure'] == poinsot.FORCE_CLOSURE):.2f} %, module and command agree: {agree}")
print("| | seconds | us per grasp | command / this |")
print("|---|---|---|---|")
for name, seconds in (("poinsot.check2d, all cores", module_all), ("poinsot.check2d, threads=1", module_one),
                      ("poinsot check2d --brief FILE", command)):
    print(f"| {name} | {median(seconds):.3f} | {per(seconds):.3f} | {median(command) / median(seconds):.1f} |")
