#pragma once
/// \file conversions.h
/// The Python module's shared conversions (python/src/*.cpp): NumPy arrays in and out, verdicts
/// and certificates as Python objects, closure codes. The binding layer is thin: every
/// decision is the C++ libraries' (the same calls the `poinsot` commands make).

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/mesh_repair.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace poinsot::python {

namespace py = pybind11;

/// A float64 C-contiguous array (converted from any numeric array on the way in).
using Double_array = py::array_t<double, py::array::c_style | py::array::forcecast>;
/// An integer array for triangle indices.
using Index_array = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

/// The closure codes of the verdict arrays (`poinsot.FORCE_CLOSURE` ...): ordered from worst to
/// best, `bad` for a grasp reported instead of decided (`skip_bad=True`).
constexpr std::int8_t closure_code_bad = -1;
[[nodiscard]] std::int8_t closure_code(Closure closure);

/// returns a new float64 array of `shape` filled with NaN.
[[nodiscard]] py::array_t<double> nan_array(const std::vector<py::ssize_t>& shape);

/// returns the certificate as a dict ({"kind": ..., arrays}); None for `std::monostate`.
[[nodiscard]] py::object certificate_object(const Certificate& certificate);

/// returns the measured qualities of a verdict as a dict of floats (finite fields only, as the
/// JSON output lists them).
[[nodiscard]] py::dict quality_dict(const Quality& quality);

/// returns the mesh given as a file path (loaded by io's `load_mesh`, as the commands do) or as
/// (vertices[V,3], faces[F,3]) arrays (validated and repaired by `prepare_mesh`, as a loaded file
/// is). Throws `Error` for bad arrays.
[[nodiscard]] Loaded_mesh mesh_argument(const py::object& mesh, const py::object& faces, double scale,
                                        bool check_self_intersections);

/// returns the file's own face number of triangle `triangle` of a loaded mesh, -1 when unknown
/// (what `poinsot contacts` prints as "triangle", null there).
[[nodiscard]] std::int64_t file_face(const Loaded_mesh& loaded, std::uint32_t triangle);

/// registers the batch force-closure checks (check2d, check3d).
void register_batch_checks(py::module_& module);
/// registers the mesh functions (contacts, synth3d, grasp) and synth2d.
void register_synthesis(py::module_& module);

}  // namespace poinsot::python
