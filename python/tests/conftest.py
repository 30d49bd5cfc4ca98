"""Shared fixtures of the Python tests: the `poinsot` executable the results are compared
with (POINSOT_BINARY, set by ctest), and small meshes written for each test."""

import json
import os
import subprocess

import numpy as np
import pytest

ASSIMP_MODELS = "/usr/share/assimp/models"


@pytest.fixture(scope="session")
def binary():
    path = os.environ.get("POINSOT_BINARY")
    if not path or not os.path.exists(path):
        pytest.fail("POINSOT_BINARY must name the poinsot executable (ctest sets it)")
    return path


def run_cli(binary, *arguments, check=True):
    """runs the poinsot executable; returns (exit status, stdout, stderr)."""
    done = subprocess.run([binary, *map(str, arguments)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"poinsot {' '.join(map(str, arguments))} exited {done.returncode}: {done.stderr}")
    return done.returncode, done.stdout, done.stderr


def json_lines(text):
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def write_off(path, vertices, faces):
    with open(path, "w", encoding="ascii") as stream:
        stream.write(f"OFF\n{len(vertices)} {len(faces)} 0\n")
        for v in vertices:
            stream.write(" ".join(repr(float(x)) for x in v) + "\n")
        for f in faces:
            stream.write("3 " + " ".join(str(int(i)) for i in f) + "\n")


def box_mesh(half=(1.0, 1.0, 1.0)):
    """a closed box: 8 vertices, 12 outward triangles."""
    hx, hy, hz = half
    vertices = np.array([[x, y, z] for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)], dtype=float)
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return vertices, faces


@pytest.fixture
def box_file(tmp_path):
    # coordinates exact in single precision: assimp reads OFF files in floats
    vertices, faces = box_mesh((1.0, 0.75, 0.5))
    path = tmp_path / "box.off"
    write_off(path, vertices, faces)
    return path, vertices, faces
