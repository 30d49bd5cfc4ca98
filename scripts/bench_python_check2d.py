#!/usr/bin/env python3
"""`poinsot.check2d` on 10^6 grasps in one call against `poinsot check2d --brief` on the same
grasps as JSON Lines, side by side (issue 14's target: at most 0.5 us per grasp and at least
10 times the command's throughput).

    PYTHONPATH=build/release/python python3 scripts/bench_python_check2d.py [--grasps 1000000]
        [--contacts 4] [--rounds 3] [--binary build/release/apps/poinsot]

The grasps are SPEC 5's seeded ellipse grasps (rx = 2, ry = 1, mu = 0.364). Each round times,
in turn, the module with every core (default: with Q_G), on one thread, without Q_G, and the
command (the process: reading, deciding and printing, as a labelling pipeline pays it); the
table has the median of the rounds, wall time and CPU time (all threads, and the child
process), so that a loaded machine shows in the wall figures and less in the CPU ones. The module's and the command's verdicts and Q_G are compared on
every grasp.
"""

import argparse
import json
import os
import resource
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
ROWS = ["poinsot.check2d, all cores", "poinsot.check2d, threads=1", "poinsot.check2d quality=False, all cores",
        "poinsot check2d --brief FILE"]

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
    rows = {name: ([], []) for name in ROWS}  # (wall seconds, CPU seconds) per round

    def timed(name, call):
        wall, cpu = time.perf_counter(), time.process_time()
        children = resource.getrusage(resource.RUSAGE_CHILDREN)
        result = call()
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        rows[name][0].append(time.perf_counter() - wall)
        rows[name][1].append(time.process_time() - cpu + after.ru_utime - children.ru_utime +
                             after.ru_stime - children.ru_stime)
        return result

    for _ in range(arguments.rounds):
        answers = timed(ROWS[0], lambda: poinsot.check2d(points, normals, mu))
        timed(ROWS[1], lambda: poinsot.check2d(points, normals, mu, threads=1))
        timed(ROWS[2], lambda: poinsot.check2d(points, normals, mu, quality=False))
        done = timed(ROWS[3], lambda: subprocess.run([arguments.binary, "check2d", "--brief", path],
                                                     capture_output=True, text=True, check=True))

lines = [json.loads(line) for line in done.stdout.splitlines()]
codes = np.array([poinsot.CLOSURE_CODES[line["closure"]] for line in lines], dtype=np.int8)
q_g = np.array([line["quality"].get("q_g", np.nan) for line in lines])
agree = np.array_equal(codes, answers["closure"]) and np.array_equal(q_g, answers["q_g"], equal_nan=True)

median = statistics.median
print(f"{n} grasps of {k} contacts (JSON Lines {size / 1e6:.0f} MB), {arguments.rounds} rounds, "
      f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}; "
      f"FC {100 * np.mean(answers['closure'] == poinsot.FORCE_CLOSURE):.2f} %, module and command agree: {agree}")
print("| | wall s | wall us per grasp | command wall / this | CPU us per grasp | command CPU / this |")
print("|---|---|---|---|---|---|")
command_wall, command_cpu = (median(times) for times in rows[ROWS[3]])
for name in ROWS:
    wall, cpu = (median(times) for times in rows[name])
    print(f"| {name} | {wall:.3f} | {1e6 * wall / n:.3f} | {command_wall / wall:.1f} | {1e6 * cpu / n:.3f} | "
          f"{command_cpu / cpu:.1f} |")
