/// The `poinsot` Python module's C++ part (`poinsot._poinsot`, re-exported by
/// python/poinsot/__init__.py): batch force-closure checks on NumPy arrays and the mesh and
/// synthesis functions, each a thin layer over the library calls the `poinsot` commands make.
/// The project's `Error` (bad input) becomes `ValueError` with the same one-line message;
/// `Solver_failure` (a solver failing on valid input, the commands' exit status 1) becomes
/// `RuntimeError`.

#include "conversions.h"

#include <poinsot/geometry/error.h>
#include <poinsot/io/mesh_io.h>

#include <cmath>
#include <filesystem>

namespace poinsot::python {

std::int8_t closure_code(Closure closure) {
  switch (closure) {
    case Closure::not_in_equilibrium: return 0;
    case Closure::marginal: return 1;
    case Closure::force_closure: return 2;
  }
  return 0;
}

py::array_t<double> nan_array(const std::vector<py::ssize_t>& shape) {
  py::array_t<double> array(shape);
  double* data = array.mutable_data();
  for (py::ssize_t i = 0; i < array.size(); ++i) data[i] = NAN;
  return array;
}

namespace {

template <class Vector>
py::array_t<double> vectors_array(const std::vector<Vector>& vectors) {
  py::array_t<double> array({static_cast<py::ssize_t>(vectors.size()), static_cast<py::ssize_t>(Vector::RowsAtCompileTime)});
  auto view = array.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < vectors.size(); ++i)
    for (int j = 0; j < Vector::RowsAtCompileTime; ++j) view(static_cast<py::ssize_t>(i), j) = vectors[i][j];
  return array;
}

template <class Vector>
py::array_t<double> vector_array(const Vector& vector) {
  py::array_t<double> array(static_cast<py::ssize_t>(vector.size()));
  for (py::ssize_t j = 0; j < array.size(); ++j) array.mutable_at(j) = vector[j];
  return array;
}

}  // namespace

py::object certificate_object(const Certificate& certificate) {
  if (const auto* planar = std::get_if<Planar_force_certificate>(&certificate)) {
    py::dict result;
    result["kind"] = planar->unresisted_wrench ? "unresisted_wrench" : "forces_through_origin";
    result["forces"] = vectors_array(planar->forces);
    result["wrench"] = planar->unresisted_wrench ? py::object(vector_array(*planar->unresisted_wrench)) : py::none();
    return result;
  }
  auto wrenches = [](const auto& held) {
    py::dict result;
    result["kind"] = held.unresisted_wrench ? "unresisted_wrench" : "spanning_wrenches";
    result["wrenches"] = vectors_array(held.spanning);
    result["wrench"] = held.unresisted_wrench ? py::object(vector_array(*held.unresisted_wrench)) : py::none();
    return result;
  };
  if (const auto* held = std::get_if<Planar_wrench_certificate>(&certificate)) return wrenches(*held);
  if (const auto* held = std::get_if<Spatial_wrench_certificate>(&certificate)) return wrenches(*held);
  return py::none();
}

py::dict quality_dict(const Quality& quality) {
  py::dict result;
  for_each_measured(quality, [&](const char* key, double value) { result[key] = value; });
  return result;
}

Loaded_mesh mesh_argument(const py::object& mesh, const py::object& faces, double scale, bool check_self_intersections) {
  if (!(std::isfinite(scale) && scale > 0.0)) throw Error("scale must be finite and > 0");
  Mesh_load_options options;
  options.scale = scale;
  options.check_self_intersections = check_self_intersections;
  if (faces.is_none()) {
    if (!py::isinstance<py::str>(mesh) && !py::hasattr(mesh, "__fspath__"))
      throw Error("mesh: give a file path, or vertices[V, 3] with faces[F, 3]");
    const std::string path = py::str(py::module_::import("os").attr("fspath")(mesh));
    py::gil_scoped_release release;
    return load_mesh(path, options);
  }
  const Double_array vertices = Double_array::ensure(mesh);
  const Index_array triangles = Index_array::ensure(faces);
  if (!vertices || vertices.ndim() != 2 || vertices.shape(1) != 3) throw Error("vertices: expected an array of shape (V, 3)");
  if (!triangles || triangles.ndim() != 2 || triangles.shape(1) != 3) throw Error("faces: expected an array of shape (F, 3)");
  Triangle_mesh built;
  auto v = vertices.unchecked<2>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i) built.vertices.emplace_back(scale * v(i, 0), scale * v(i, 1), scale * v(i, 2));
  auto f = triangles.unchecked<2>();
  for (py::ssize_t i = 0; i < f.shape(0); ++i) {
    Mesh_triangle triangle;
    for (int j = 0; j < 3; ++j) {
      if (f(i, j) < 0 || f(i, j) >= v.shape(0))
        throw Error("faces[" + std::to_string(i) + "]: vertex index " + std::to_string(f(i, j)) + " is not in 0.." +
                    std::to_string(v.shape(0) - 1));
      triangle[j] = static_cast<std::uint32_t>(f(i, j));
    }
    built.triangles.push_back(triangle);
  }
  py::gil_scoped_release release;
  return prepare_mesh(std::move(built), options, "mesh");
}

std::int64_t file_face(const Loaded_mesh& loaded, std::uint32_t triangle) {
  if (triangle >= loaded.source_triangle.size() || loaded.source_triangle[triangle] == UINT32_MAX) return -1;
  return loaded.source_triangle[triangle];
}

}  // namespace poinsot::python

PYBIND11_MODULE(_poinsot, module) {
  using namespace poinsot::python;
  module.doc() = "poinsot: exact force closure, contact generation and grasp synthesis (C++ core)";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const poinsot::Solver_failure& failure) {
      PyErr_SetString(PyExc_RuntimeError, failure.what());
    } catch (const poinsot::Error& bad_input) {
      PyErr_SetString(PyExc_ValueError, bad_input.what());
    }
  });
  module.attr("NOT_IN_EQUILIBRIUM") = 0;
  module.attr("MARGINAL") = 1;
  module.attr("FORCE_CLOSURE") = 2;
  module.attr("BAD") = -1;
  register_batch_checks(module);
  register_synthesis(module);
}
