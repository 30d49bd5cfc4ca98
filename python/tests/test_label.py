"""`python3 -m poinsot.label` on assimp's test models (Debian assimp-testmodels): a 2-worker
LocalCluster gives the serial run's labels, a worker killed mid-run loses no mesh, a bad mesh
is reported without stopping the others, and a second run skips what is done."""

import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from conftest import ASSIMP_MODELS

# small closed and open models in several formats, and one file assimp cannot read
MODELS = ["OBJ/box.obj", "OFF/Cube.off", "PLY/cube.ply", "PLY/cube_binary.ply", "STL/Spider_binary.stl",
          "OBJ/spider.obj", "3DS/RotatingCube.3DS", "OFF/invalid.off"]
LABEL = [sys.executable, "-m", "poinsot.label"]
COUNT = "1500"  # trials per mesh: enough work per mesh that a worker is killed with meshes in flight


@pytest.fixture(scope="module")
def mesh_dir(tmp_path_factory):
    directory = tmp_path_factory.mktemp("meshes")
    for model in MODELS:
        source = os.path.join(ASSIMP_MODELS, model)
        if not os.path.exists(source):
            pytest.fail(f"assimp-testmodels is not installed: {source} is missing")
        target = directory / model.replace("/", "_")
        shutil.copy(source, target)
        if model.endswith(".obj") and os.path.exists(source[:-4] + ".mtl"):
            shutil.copy(source[:-4] + ".mtl", directory / (os.path.basename(source)[:-4] + ".mtl"))
    return directory


def label(mesh_dir, out_dir, *options):
    done = subprocess.run([*LABEL, str(mesh_dir), str(out_dir), "--count", COUNT, *options], capture_output=True,
                          text=True, timeout=300)
    return done.returncode, done.stderr


def labels(out_dir):
    with open(os.path.join(out_dir, "index.json"), encoding="utf-8") as stream:
        index = json.load(stream)
    arrays = {}
    for name, record in index["meshes"].items():
        if record["status"] == "done":
            with np.load(os.path.join(out_dir, record["file"])) as stored:
                arrays[name] = {key: stored[key] for key in stored.files if key != "record"}
    return index, arrays


@pytest.fixture(scope="module")
def serial(mesh_dir, tmp_path_factory):
    out_dir = tmp_path_factory.mktemp("serial")
    status, err = label(mesh_dir, out_dir, "--serial")
    assert status == 3, err  # the invalid model fails, the others are labelled
    return labels(out_dir)


def assert_same_labels(first, second):
    assert sorted(first) == sorted(second)
    for name in first:
        assert sorted(first[name]) == sorted(second[name])
        for key in first[name]:
            np.testing.assert_array_equal(first[name][key], second[name][key], err_msg=f"{name} {key}")


def test_bad_mesh_is_reported_and_the_others_labelled(serial):
    index, arrays = serial
    records = index["meshes"]
    assert len(records) == len(MODELS)
    failed = {name: r for name, r in records.items() if r["status"] == "failed"}
    assert list(failed) == ["OFF_invalid.off"]
    # its counts line has two counts: refused by the OFF check before assimp reads it (issue 11)
    assert failed["OFF_invalid.off"]["error"].endswith(
        "OFF_invalid.off: OFF line 2: expected the vertex, face and edge counts (three whole numbers below 2^32): '3 4'")
    assert len(arrays) == len(MODELS) - 1
    cube = arrays["OFF_Cube.off"]
    assert cube["points"].shape[1:] == (3, 3) and len(cube["closure"]) == records["OFF_Cube.off"]["candidates"]
    assert (cube["closure"] == 2).any()  # a cube has force-closure three-ray grasps at mu 0.5


def test_two_worker_cluster_equals_serial(mesh_dir, tmp_path, serial):
    status, err = label(mesh_dir, tmp_path, "--workers", "2")
    assert status == 3, err
    index, arrays = labels(tmp_path)
    assert {n: r["status"] for n, r in index["meshes"].items()} == {n: r["status"] for n, r in serial[0]["meshes"].items()}
    assert_same_labels(arrays, serial[1])
    # resumable: nothing left to do, nothing rewritten
    stamps = {name: os.stat(tmp_path / name).st_mtime_ns for name in os.listdir(tmp_path) if name.endswith(".npz")}
    status, err = label(mesh_dir, tmp_path, "--workers", "2")
    assert status == 3 and f"{len(MODELS)} already labelled or failed, 0 to label" in err
    assert stamps == {name: os.stat(tmp_path / name).st_mtime_ns for name in stamps}


def test_resume_labels_only_the_missing_meshes(mesh_dir, tmp_path, serial):
    status, _ = label(mesh_dir, tmp_path, "--serial")
    os.unlink(tmp_path / "PLY_cube.ply.npz")
    status, err = label(mesh_dir, tmp_path, "--serial")
    assert status == 3 and "1 to label" in err
    assert_same_labels(labels(tmp_path)[1], serial[1])
    status, err = label(mesh_dir, tmp_path, "--serial", "--mu", "0.3")
    assert status != 0 and "other options" in err


def test_killed_worker_loses_no_mesh(mesh_dir, tmp_path, serial):
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        pids = client.run(os.getpid)
        runner = subprocess.Popen([*LABEL, str(mesh_dir), str(tmp_path), "--count", COUNT, "--scheduler",
                                   cluster.scheduler_address], stderr=subprocess.PIPE, text=True)
        # kill one worker as soon as the first mesh is done (others are in flight then)
        deadline = time.monotonic() + 120
        while not any(name.endswith(".npz") for name in os.listdir(tmp_path)) and time.monotonic() < deadline:
            time.sleep(0.02)
        done_before_kill = sum(name.endswith(".npz") for name in os.listdir(tmp_path))
        victim = sorted(pids.values())[0]
        os.kill(victim, signal.SIGKILL)
        _, err = runner.communicate(timeout=300)
    assert runner.returncode == 3, err
    assert done_before_kill < len(MODELS) - 1  # the worker died mid-run
    with pytest.raises(ProcessLookupError):
        os.kill(victim, 0)
    index, arrays = labels(tmp_path)
    assert len(index["meshes"]) == len(MODELS)
    assert_same_labels(arrays, serial[1])


def test_hand_grasps_are_labelled(tmp_path):
    import poinsot
    from conftest import box_mesh, write_off
    meshes = tmp_path / "meshes"
    meshes.mkdir()
    vertices, faces = box_mesh((20.0, 15.0, 25.0))  # mm
    write_off(meshes / "block.off", vertices, faces)
    status, err = label(meshes, tmp_path / "out", "--serial", "--hand", "parallel-jaw", "--postures", "30")
    assert status == 0, err
    index, arrays = labels(tmp_path / "out")
    stored = arrays["block.off"]
    planned = poinsot.grasp(str(meshes / "block.off"), hand="parallel-jaw", postures=30, seed=1, threads=1)
    assert index["meshes"]["block.off"]["hand_grasps"] == len(planned["grasps"]) > 0
    offsets = stored["hand_offsets"]
    for g, grasp in enumerate(planned["grasps"]):
        np.testing.assert_array_equal(stored["hand_points"][offsets[g]:offsets[g + 1]], grasp["points"])
        assert stored["hand_q1"][g] == grasp["quality"]["q1"]
        np.testing.assert_array_equal(stored["hand_palm"][g], grasp["palm"])
