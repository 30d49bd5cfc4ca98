"""contacts, synth2d, synth3d and grasp give the commands' answers for the same inputs and
seeds; meshes given as arrays give the answers of the same mesh as a file; bad meshes and bad
arguments raise ValueError with the commands' messages."""

import json
import os

import numpy as np
import pytest

import poinsot
from conftest import box_mesh, json_lines, run_cli, write_off


def test_contacts_equal_cli(binary, box_file):
    path, _, _ = box_file
    found = poinsot.contacts(path, count=300, seed=4, threads=2)
    _, out, _ = run_cli(binary, "contacts", path, "--count", 300, "--seed", 4, "--threads", 1)
    lines = json_lines(out)
    assert len(lines) == len(found["closure"]) > 0
    for i, line in enumerate(lines):
        assert line["trial"] == found["trial"][i]
        assert poinsot.CLOSURE_NAMES[int(found["closure"][i])] == line["closure"]
        assert line.get("q1", np.nan) == pytest.approx(found["q1"][i], nan_ok=True, rel=0, abs=0)
        if "r_ball_l1" in line:
            assert line["r_ball_l1"] == found["r_ball_l1"][i]
        else:
            assert np.isnan(found["r_ball_l1"][i])
        for c, contact in enumerate(line["contacts"]):
            assert contact["point"] == found["points"][i, c].tolist()
            assert contact["normal"] == found["normals"][i, c].tolist()
            assert contact["triangle"] == found["triangles"][i, c]
    assert found["force_closure"] == sum(line["closure"] == "force_closure" for line in lines)


def test_contacts_on_arrays_equal_the_file(box_file):
    path, vertices, faces = box_file
    from_file = poinsot.contacts(path, count=200, seed=9)
    from_arrays = poinsot.contacts(vertices, faces=faces, count=200, seed=9)
    for key in ("points", "normals", "closure", "q1", "trial", "triangles"):
        np.testing.assert_array_equal(from_file[key], from_arrays[key])


def test_bad_meshes_raise_value_error(binary, tmp_path):
    broken = tmp_path / "broken.off"
    broken.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    with pytest.raises(ValueError) as raised:
        poinsot.contacts(broken)
    status, _, err = run_cli(binary, "contacts", broken, check=False)
    assert status == 2
    assert err.strip().endswith(str(raised.value))
    vertices, faces = box_mesh()
    faces[3, 1] = 8
    with pytest.raises(ValueError, match=r"faces\[3\]: vertex index 8 is not in 0..7"):
        poinsot.contacts(vertices, faces=faces)
    with pytest.raises(ValueError, match="--kind: 'two-ray' is not three-ray, four-ray or antipodal"):
        poinsot.contacts(vertices, faces=box_mesh()[1], kind="two-ray")


def test_synth2d_equals_cli(binary):
    ours = poinsot.synth2d(ellipse=(2.0, 1.0), contacts=3, seed=3, steps=20, top=2)
    _, out, _ = run_cli(binary, "synth2d", "--ellipse", "2,1", "--contacts", 3, "--seed", 3, "--steps", 20, "--top", 2)
    theirs = json.loads(out)
    assert ours["feasible"] == theirs["feasible"] is True
    assert len(ours["layouts"]) == len(theirs["layouts"])
    for mine, cli in zip(ours["layouts"], theirs["layouts"]):
        assert mine["s"] == cli["s"]
        assert mine["objective"] == cli["objective"]
        assert mine["qualities"] == cli["qualities"]
        assert mine["points"].tolist() == [c["point"] for c in cli["contacts"]]


def test_synth2d_on_a_polygon_array_equals_the_file(binary, tmp_path):
    square = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]
    path = tmp_path / "square.json"
    path.write_text(json.dumps({"polygon": square}))
    ours = poinsot.synth2d(np.array(square), contacts=3, seed=2, steps=15)
    _, out, _ = run_cli(binary, "synth2d", path, "--contacts", 3, "--seed", 2, "--steps", 15)
    assert [layout["s"] for layout in ours["layouts"]] == [layout["s"] for layout in json.loads(out)["layouts"]]
    with pytest.raises(ValueError, match="--clamps: clamps are fixture roles, give --fixture"):
        poinsot.synth2d(np.array(square), clamps=1)


def test_synth3d_equals_cli(binary, box_file):
    path, _, _ = box_file
    ours = poinsot.synth3d(path, seed=5, steps=8, chains=2, threads=2)
    _, out, _ = run_cli(binary, "synth3d", path, "--seed", 5, "--steps", 8, "--chains", 2, "--threads", 1)
    theirs = json.loads(out)
    assert ours["feasible"] == theirs["feasible"]
    for mine, cli in zip(ours["layouts"], theirs["layouts"]):
        assert mine["objective"] == cli["objective"]
        assert mine["points"].tolist() == [c["point"] for c in cli["contacts"]]
        assert mine["triangles"] == [c["triangle"] for c in cli["contacts"]]


def test_grasp_equals_cli(binary, tmp_path):
    vertices, faces = box_mesh((20.0, 15.0, 25.0))  # mm
    path = tmp_path / "block.off"
    write_off(path, vertices, faces)
    ours = poinsot.grasp(path, hand="parallel-jaw", postures=40, top=3, seed=2, threads=2)
    status, out, _ = run_cli(binary, "grasp", path, "--hand", "parallel-jaw", "--postures", 40, "--top", 3,
                             "--seed", 2, "--threads", 1, check=False)
    assert status in (0, 3)
    theirs = json.loads(out)
    assert len(ours["grasps"]) == len(theirs["grasps"])
    assert ours["summary"]["postures"] == theirs["summary"]["postures"]
    for mine, cli in zip(ours["grasps"], theirs["grasps"]):
        assert mine["closure"] == cli["closure"]
        assert mine["quality"] == cli["quality"]
        assert mine["points"].tolist() == [c["point"] for c in cli["problem"]["contacts"]]
    with pytest.raises(ValueError, match="--units: 'inch' is not mm, cm or m"):
        poinsot.grasp(path, units="inch")
