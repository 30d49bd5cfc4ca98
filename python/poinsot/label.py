"""Batch labelling of a directory of meshes on Dask distributed (issue 14).

    python3 -m poinsot.label MESH_DIR OUT_DIR [--scheduler ADDRESS] [--workers 2] ...

For every mesh file under MESH_DIR: contact candidates (``poinsot.contacts``: points, normals,
triangles, FC_Test_1 verdicts and ``Q1``, Ferrari-Canny ``r_ball`` on the best) and, with
``--hand``, robot-hand grasps (``poinsot.grasp``), written to ``OUT_DIR/<mesh>.npz``; then
``OUT_DIR/index.json`` lists every mesh with its status ("done" with counts, or "failed" with
the one-line error). Without ``--scheduler`` the meshes run on an embedded ``LocalCluster``
(``--workers`` processes of one thread each); with it, on that scheduler's workers (many
machines: start ``dask-scheduler`` and ``dask-worker ADDRESS`` with ``poinsot`` importable).
``--serial`` runs in this process without Dask (the reference the tests compare with).

Resumable: a mesh whose NPZ exists is done (the NPZ is written to a temporary name and renamed,
so it is whole) and is skipped; the index is rewritten after each mesh. A mesh that fails is
recorded and does not stop the others; it is tried again only with ``--retry-failed``. A worker
that dies mid-mesh loses nothing: the scheduler gives its mesh to another worker. The labels do
not depend on the scheduling: each mesh's candidates come from its seed alone.

Exit status: 0 when every mesh is labelled, 3 when some failed (listed in the index), 2 for
bad usage.
"""

import argparse
import json
import os
import sys
import tempfile
import time

import numpy as np

#: file extensions read as meshes (assimp's formats that poinsot reads)
MESH_EXTENSIONS = {".obj", ".stl", ".ply", ".off", ".glb", ".gltf", ".3ds", ".dae", ".fbx", ".x", ".ac", ".ase",
                   ".lwo", ".ms3d", ".nff", ".q3o", ".raw", ".smd", ".xgl", ".zgl", ".3mf", ".amf", ".irrmesh"}

INDEX_NAME = "index.json"
INDEX_FORMAT = "poinsot-label-index/1"


def find_meshes(mesh_dir):
    """returns the mesh files under mesh_dir as sorted paths relative to it."""
    found = []
    for root, _, files in os.walk(mesh_dir):
        for name in files:
            if os.path.splitext(name)[1].lower() in MESH_EXTENSIONS:
                found.append(os.path.relpath(os.path.join(root, name), mesh_dir))
    return sorted(found)


def output_name(relative):
    """returns the NPZ file name of a mesh (its relative path, separators as '__')."""
    return relative.replace(os.sep, "__").replace("/", "__") + ".npz"


def atomic_write_bytes(path, write):
    """writes a file through a temporary file in the same directory and a rename (whole or
    absent, never half-written)."""
    directory = os.path.dirname(path) or "."
    handle, temporary = tempfile.mkstemp(prefix=".partial-", dir=directory)
    try:
        with os.fdopen(handle, "wb") as stream:
            write(stream)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def label_mesh(mesh_path, out_path, options):
    """labels one mesh and writes its NPZ; returns its index record. Runs on a worker. A bad
    mesh (or any poinsot error) gives a "failed" record with the one-line message."""
    import poinsot

    started = time.perf_counter()
    record = {"mesh": options["relative"], "file": os.path.basename(out_path)}
    try:
        found = poinsot.contacts(mesh_path, kind=options["kind"], count=options["count"], mu=options["mu"],
                                 seed=options["seed"], threads=options["threads"], edges=options["edges"],
                                 hull_count=options["hull_count"])
        arrays = {key: found[key] for key in ("points", "normals", "triangles", "trial", "closure", "q1",
                                              "hull_closure", "r_ball_l1", "volume")}
        arrays["origin"] = found["mesh"]["origin"]
        arrays["r_max"] = np.float64(found["mesh"]["r_max"])
        record.update(status="done", triangles=found["mesh"]["triangles"], trials=found["trials"],
                      candidates=int(len(found["closure"])), force_closure=int(found["force_closure"]))
        if options.get("hand"):
            planned = poinsot.grasp(mesh_path, hand=options["hand"], postures=options["postures"],
                                    seed=options["seed"], threads=options["threads"], units=options["units"])
            grasps = planned["grasps"]
            counts = [len(g["points"]) for g in grasps]
            arrays["hand_offsets"] = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
            arrays["hand_points"] = np.concatenate([g["points"] for g in grasps]) if grasps else np.zeros((0, 3))
            arrays["hand_normals"] = np.concatenate([g["normals"] for g in grasps]) if grasps else np.zeros((0, 3))
            arrays["hand_q1"] = np.array([g["quality"].get("q1", np.nan) for g in grasps], dtype=np.float64)
            arrays["hand_r_ball_l1"] = np.array([g["quality"].get("r_ball_l1", np.nan) for g in grasps],
                                                dtype=np.float64)
            arrays["hand_palm"] = np.array([g["palm"] for g in grasps]).reshape(len(grasps), 4, 4)
            record["hand_grasps"] = len(grasps)
    except (ValueError, RuntimeError) as error:
        record.update(status="failed", error=str(error))
        record["seconds"] = time.perf_counter() - started
        return record
    record["seconds"] = time.perf_counter() - started
    arrays["record"] = np.array(json.dumps({k: v for k, v in record.items() if k != "seconds"}))
    atomic_write_bytes(out_path, lambda stream: np.savez_compressed(stream, **arrays))
    return record


def read_index(out_dir):
    path = os.path.join(out_dir, INDEX_NAME)
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as stream:
        return json.load(stream)


def write_index(out_dir, index):
    text = json.dumps(index, indent=1, sort_keys=True).encode("utf-8") + b"\n"
    atomic_write_bytes(os.path.join(out_dir, INDEX_NAME), lambda stream: stream.write(text))


def labelling_options(arguments):
    """the options that decide the labels (an OUT_DIR keeps one set)."""
    options = {"kind": arguments.kind, "count": arguments.count, "mu": arguments.mu, "seed": arguments.seed,
               "edges": arguments.edges, "hull_count": arguments.hull_count}
    if arguments.hand:
        options.update(hand=arguments.hand, postures=arguments.postures, units=arguments.units)
    return options


def parse_arguments(argv):
    parser = argparse.ArgumentParser(prog="python3 -m poinsot.label", description=__doc__.split("\n\n")[0])
    parser.add_argument("mesh_dir", help="directory of mesh files (searched recursively)")
    parser.add_argument("out_dir", help="output directory: one NPZ per mesh and index.json")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler (default: an embedded LocalCluster)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    parser.add_argument("--serial", action="store_true", help="no Dask: label the meshes one by one in this process")
    parser.add_argument("--retry-failed", action="store_true", help="label again the meshes recorded as failed")
    parser.add_argument("--kind", default="three-ray", choices=["three-ray", "four-ray", "antipodal"])
    parser.add_argument("--count", type=int, default=1000, help="contact trials per mesh (default 1000)")
    parser.add_argument("--mu", type=float, default=0.5, help="friction coefficient (default 0.5)")
    parser.add_argument("--seed", type=int, default=1, help="random seed of every mesh (default 1)")
    parser.add_argument("--edges", type=int, default=12, help="friction pyramid edges (default 12)")
    parser.add_argument("--hull-count", type=int, default=10, help="candidates given r_ball (default 10)")
    parser.add_argument("--threads", type=int, default=1, help="threads per mesh (default 1: one per Dask thread)")
    parser.add_argument("--hand", help="also plan grasps of this hand (a built-in name or a hand file)")
    parser.add_argument("--postures", type=int, default=0, help="hand postures per mesh (default: the hand's)")
    parser.add_argument("--units", default="mm", choices=["mm", "cm", "m"], help="mesh units for --hand")
    arguments = parser.parse_args(argv)
    if arguments.count < 1 or arguments.workers < 1 or arguments.threads < 0:
        parser.error("--count and --workers must be positive, --threads >= 0")
    if not os.path.isdir(arguments.mesh_dir):
        parser.error(f"{arguments.mesh_dir}: not a directory")
    return arguments


def run(arguments, log=sys.stderr):
    """labels the meshes; returns the index."""
    os.makedirs(arguments.out_dir, exist_ok=True)
    options = labelling_options(arguments)
    index = read_index(arguments.out_dir) or {"format": INDEX_FORMAT, "options": options, "meshes": {}}
    if index.get("options") != options:
        raise SystemExit(f"poinsot.label: {arguments.out_dir} holds labels made with other options "
                         f"({json.dumps(index.get('options'))}); give another OUT_DIR")
    meshes = find_meshes(arguments.mesh_dir)
    todo = []
    for relative in meshes:
        out_path = os.path.join(arguments.out_dir, output_name(relative))
        previous = index["meshes"].get(relative)
        if os.path.exists(out_path):
            if not previous or previous.get("status") != "done":
                # written by a worker before the last run stopped: its record is in the NPZ
                with np.load(out_path) as stored:
                    index["meshes"][relative] = json.loads(str(stored["record"]))
            continue
        if previous and previous.get("status") == "failed" and not arguments.retry_failed:
            continue
        task_options = dict(options, relative=relative, threads=arguments.threads)
        todo.append((os.path.join(arguments.mesh_dir, relative), out_path, task_options))
    print(f"poinsot.label: {len(meshes)} meshes, {len(meshes) - len(todo)} already labelled or failed, "
          f"{len(todo)} to label", file=log)
    started = time.perf_counter()

    def finished(record):
        index["meshes"][record["mesh"]] = record
        write_index(arguments.out_dir, index)
        state = record["status"] if record["status"] == "done" else "failed: " + record["error"]
        print(f"poinsot.label: {record['mesh']}: {state}", file=log)

    if arguments.serial:
        for task in todo:
            finished(label_mesh(*task))
    elif todo:
        from distributed import Client, LocalCluster, as_completed
        cluster = None
        if arguments.scheduler:
            client = Client(arguments.scheduler)
        else:
            cluster = LocalCluster(n_workers=arguments.workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        try:
            futures = {client.submit(label_mesh, *task, pure=False): task[2]["relative"] for task in todo}
            for future in as_completed(futures):
                try:
                    record = future.result()
                except Exception as error:  # the scheduler gave up (e.g. the mesh killed every worker it ran on)
                    record = {"mesh": futures[future], "status": "failed", "error": f"{type(error).__name__}: {error}"}
                finished(record)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    write_index(arguments.out_dir, index)
    seconds = time.perf_counter() - started
    records = [index["meshes"][m] for m in meshes if m in index["meshes"]]
    failed = sum(r["status"] == "failed" for r in records)
    rate = 60.0 * len(todo) / seconds if seconds > 0 and todo else 0.0
    print(f"poinsot.label: {len(records) - failed} labelled, {failed} failed; {len(todo)} meshes in {seconds:.1f} s "
          f"({rate:.1f} meshes/minute)", file=log)
    return index


def main(argv=None):
    arguments = parse_arguments(sys.argv[1:] if argv is None else argv)
    index = run(arguments)
    failed = any(record["status"] == "failed" for record in index["meshes"].values())
    return 3 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
