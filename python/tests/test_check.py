"""check2d and check3d on arrays agree with `poinsot check2d/check3d --brief` on the same
grasps written as JSON Lines, decide known grasps, are the same on any thread count, and map
bad input to ValueError with the command's message."""

import json

import numpy as np
import pytest

import poinsot
from conftest import json_lines, run_cli


def ellipse_grasps(count, contacts, seed, rx=2.0, ry=1.0):
    """seeded grasps on an ellipse (SPEC 5): contact points at random angles, inward normals."""
    angles = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, size=(count, contacts))
    points = np.stack([rx * np.cos(angles), ry * np.sin(angles)], axis=-1)
    normals = -np.stack([np.cos(angles) / rx, np.sin(angles) / ry], axis=-1)
    return points, normals


def sphere_grasps(count, contacts, seed):
    directions = np.random.default_rng(seed).normal(size=(count, contacts, 3))
    directions /= np.linalg.norm(directions, axis=-1, keepdims=True)
    return directions, -directions


def write_problems(path, points, normals, mu, dimension, extra=None):
    with open(path, "w", encoding="ascii") as stream:
        for grasp_points, grasp_normals in zip(points, normals):
            problem = {"dimension": dimension, "mu": mu,
                       "contacts": [{"point": p.tolist(), "normal": n.tolist()}
                                    for p, n in zip(grasp_points, grasp_normals)]}
            problem.update(extra or {})
            stream.write(json.dumps(problem) + "\n")


def cli_answers(binary, path, command, method, *options):
    _, out, _ = run_cli(binary, command, path, "--brief", "--method", method, *options)
    return json_lines(out)


# The planar hull's r_ball_linf (Qhull on the Minkowski sum) differs between runs of the
# same grasp in its last bits (seen: 0.01070463472187951 against 0.010704634721879458), in the
# command as in the module: it is compared to 1e-12, every other field exactly.
NOT_REPRODUCIBLE = {"r_ball_linf": 1e-12}


def assert_same(answers, cli, fields):
    assert len(cli) == len(answers["closure"])
    for i, line in enumerate(cli):
        assert poinsot.CLOSURE_NAMES[int(answers["closure"][i])] == line["closure"], i
        for field in fields:
            value = answers[field][i]
            if field in line["quality"]:
                expected = line["quality"][field]
                if field in NOT_REPRODUCIBLE:
                    expected = pytest.approx(expected, rel=NOT_REPRODUCIBLE[field], abs=0)
                assert value == expected, (i, field)  # the same double
            else:
                assert np.isnan(value), (i, field)


@pytest.mark.parametrize("method,fields", [("geometric", ["q_g"]), ("lp", ["lp_mean"]), ("rayshoot", []),
                                           ("hull", ["r_ball_l1", "r_ball_linf", "volume"])])
def test_check2d_equals_cli(binary, tmp_path, method, fields):
    points, normals = ellipse_grasps(300, 4, seed=5)
    path = tmp_path / "grasps.jsonl"
    write_problems(path, points, normals, 0.364, 2)
    answers = poinsot.check2d(points, normals, 0.364, method=method)
    assert answers["method"] == method
    assert_same(answers, cli_answers(binary, path, "check2d", method), fields)
    codes = set(answers["closure"].tolist())
    assert poinsot.FORCE_CLOSURE in codes and poinsot.NOT_IN_EQUILIBRIUM in codes


@pytest.mark.parametrize("method,fields", [("fc1", ["q1", "m_ball"]), ("fc2", ["q2"]), ("rayshoot", []),
                                           ("hull", ["r_ball_l1", "r_ball_linf", "volume"])])
def test_check3d_equals_cli(binary, tmp_path, method, fields):
    points, normals = sphere_grasps(120, 3, seed=7)
    path = tmp_path / "grasps.jsonl"
    write_problems(path, points, normals, 0.5, 3, {"cone_edges": 8})
    answers = poinsot.check3d(points, normals, 0.5, method=method, edges=8)
    assert_same(answers, cli_answers(binary, path, "check3d", method), fields)
    assert poinsot.FORCE_CLOSURE in set(answers["closure"].tolist())


def test_check3d_soft_contacts_equal_cli(binary, tmp_path):
    points, normals = sphere_grasps(60, 2, seed=3)
    path = tmp_path / "soft.jsonl"
    write_problems(path, points, normals, 0.5, 3, {"model": "soft", "torsion": 0.05})
    answers = poinsot.check3d(points, normals, 0.5, model="soft", torsion=0.05)
    assert_same(answers, cli_answers(binary, path, "check3d", "fc1"), ["q1"])


def test_known_planar_answers():
    # two antipodal fingers: force closure with friction, marginal (balanced) without
    points = np.array([[[-1.0, 0.0], [1.0, 0.0]]] * 2)
    normals = np.array([[[1.0, 0.0], [-1.0, 0.0]]] * 2)
    answers = poinsot.check2d(points, normals, np.array([0.5, 0.0]), certificates=True)
    assert answers["closure"].tolist() == [poinsot.FORCE_CLOSURE, poinsot.MARGINAL]
    assert answers["exact"].all()
    assert answers["certificates"][0]["kind"] == "forces_through_origin"
    assert len(answers["certificates"][0]["forces"]) >= 3
    assert answers["certificates"][1]["kind"] == "unresisted_wrench"


def test_same_answers_on_any_thread_count():
    points, normals = ellipse_grasps(5000, 3, seed=11)
    one = poinsot.check2d(points, normals, 0.364, threads=1)
    two = poinsot.check2d(points, normals, 0.364, threads=2)
    np.testing.assert_array_equal(one["closure"], two["closure"])
    np.testing.assert_array_equal(one["q_g"], two["q_g"])


def test_bad_grasp_message_matches_cli(binary, tmp_path):
    points, normals = ellipse_grasps(10, 3, seed=2)
    normals[6, 1] = 0.0  # grasp 6, contact 1: a zero normal
    normals[8, 0] = 0.0
    with pytest.raises(ValueError) as raised:
        poinsot.check2d(points, normals, 0.364)
    message = str(raised.value)
    assert message.startswith("grasp 6: ")
    path = tmp_path / "bad.jsonl"
    write_problems(path, points, normals, 0.364, 2)
    status, out, err = run_cli(binary, "check2d", path, check=False)
    assert status == 2 and out == ""
    # the command: "poinsot: error: FILE: line 7: contacts[1]: normal is zero"; the module
    # names the grasp instead of the file and line, the rest is the same
    assert err.strip() == f"poinsot: error: {path}: line 7: " + message[len("grasp 6: "):]


def test_skip_bad_reports_each_bad_grasp():
    points, normals = ellipse_grasps(10, 3, seed=2)
    normals[4, 2] = np.nan
    answers = poinsot.check2d(points, normals, 0.364, skip_bad=True)
    assert answers["closure"][4] == poinsot.BAD
    assert list(answers["errors"]) == [4] and answers["errors"][4].startswith("grasp 4: ")
    good = poinsot.check2d(np.delete(points, 4, 0), np.delete(normals, 4, 0), 0.364)
    np.testing.assert_array_equal(np.delete(answers["closure"], 4), good["closure"])


@pytest.mark.parametrize("call,message", [
    (lambda: poinsot.check2d(np.zeros((2, 3, 3)), np.zeros((2, 3, 3)), 0.5), "points: expected an array of shape (N, k, 2)"),
    (lambda: poinsot.check2d(np.zeros((2, 3, 2)), np.ones((2, 3, 2)), 0.5, method="fc1"), "method: 'fc1' is not"),
    (lambda: poinsot.check3d(np.zeros((2, 3, 3)), np.ones((2, 3, 3)), 0.5, edges=2),
     "--edges: a friction pyramid needs at least 3 edges, got 2"),
    (lambda: poinsot.check3d(np.zeros((2, 3, 3)), np.ones((2, 3, 3)), 0.5, edges=10**12),
     "--edges: at most 1024 pyramid edges, got 1000000000000"),
    (lambda: poinsot.check3d(np.zeros((2, 3, 3)), np.ones((2, 3, 3)), 0.5, model="sticky"), "model: 'sticky'"),
    (lambda: poinsot.check2d(np.zeros((2, 3, 2)), np.ones((2, 3, 2)), np.ones(5)), "mu: expected"),
])
def test_bad_arguments_raise_value_error(call, message):
    with pytest.raises(ValueError, match=None) as raised:
        call()
    assert message in str(raised.value)
