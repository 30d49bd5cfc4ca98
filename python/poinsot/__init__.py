"""poinsot: exact force closure, contact generation and grasp synthesis on NumPy arrays.

The functions are the C++ libraries' (the extension ``poinsot._poinsot``), called as the
``poinsot`` commands call them, so that the same inputs give the same answers:

* ``check2d(points[N,k,2], normals[N,k,2], mu, method="geometric")`` and
  ``check3d(points[N,k,3], normals[N,k,3], mu, method="fc1", edges=12, model="hard")``: force
  closure of N grasps in one call (GIL released, threads inside), returning a dict of arrays:
  ``closure`` (codes ``FORCE_CLOSURE``, ``MARGINAL``, ``NOT_IN_EQUILIBRIUM``; ``BAD`` with
  ``skip_bad=True``), ``exact`` and the method's qualities (NaN where not measured);
  ``certificates=True`` adds the certificates.
* ``contacts(mesh, ...)``, ``synth2d(...)``, ``synth3d(mesh, ...)``, ``grasp(mesh, hand=...)``:
  meshes as a file path or as ``(vertices, faces=...)`` arrays.
* ``python3 -m poinsot.label MESH_DIR OUT_DIR``: batch labelling of a mesh directory on Dask.

Bad input raises ``ValueError`` with the commands' one-line message; a solver failing on valid
input raises ``RuntimeError``.
"""

from ._poinsot import (BAD, FORCE_CLOSURE, MARGINAL, NOT_IN_EQUILIBRIUM, check2d, check3d, contacts, grasp,
                       load_mesh, synth2d, synth3d)

#: closure code -> the name the commands print ("force_closure", ...)
CLOSURE_NAMES = {FORCE_CLOSURE: "force_closure", MARGINAL: "marginal", NOT_IN_EQUILIBRIUM: "not_in_equilibrium",
                 BAD: "bad"}

#: closure name -> code
CLOSURE_CODES = {name: code for code, name in CLOSURE_NAMES.items()}

__all__ = ["check2d", "check3d", "contacts", "synth2d", "synth3d", "grasp", "load_mesh", "FORCE_CLOSURE", "MARGINAL",
           "NOT_IN_EQUILIBRIUM", "BAD", "CLOSURE_NAMES", "CLOSURE_CODES"]
