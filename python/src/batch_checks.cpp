/// `poinsot.check2d` and `poinsot.check3d`: force closure of N grasps of k contacts each, given
/// as NumPy arrays, in one call. Each grasp is resolved and decided as `poinsot check2d` /
/// `check3d` decide a JSON problem with the same contacts (`make_grasp`: `o` the contact
/// centroid and `r_max` by SPEC 1 unless given; one reusable checker per thread), so the
/// verdicts and qualities are the commands' (tested against them). The GIL is released and the
/// grasps are split over worker threads; each grasp's answer depends on that grasp only, so it is
/// the same on any number of threads (std::thread workers, one checker each). A bad grasp raises `ValueError` with the library's
/// one-line message prefixed by "grasp I: " (the lowest such I, whatever the threads), or with
/// `skip_bad=True` gets the code `BAD` and its message in "errors".

#include "conversions.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>

#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

namespace poinsot::python {
namespace {

/// The quality fields a method can measure (the arrays returned, NaN where a grasp has none).
struct Quality_field {
  const char* name;
  std::optional<double> Quality::*member;
};

std::vector<Quality_field> measured_fields(Method method) {
  switch (method) {
    case Method::geometric: return {{"q_g", &Quality::q_g}};
    case Method::lp: return {{"lp_mean", &Quality::lp_mean}};
    case Method::rayshoot: return {};
    case Method::hull:
      return {{"r_ball_l1", &Quality::r_ball_l1}, {"r_ball_linf", &Quality::r_ball_linf}, {"volume", &Quality::volume}};
    case Method::fc1: return {{"q1", &Quality::q1}, {"m_ball", &Quality::m_ball}};
    case Method::fc2: return {{"q2", &Quality::q2}};
  }
  return {};
}

/// The shapes of a batch: points and normals [N, k, dimension].
struct Batch_shape {
  py::ssize_t grasps = 0, contacts = 0;
};

Batch_shape batch_shape(const Double_array& points, const Double_array& normals, int dimension) {
  const std::string expected = "(N, k, " + std::to_string(dimension) + ")";
  if (points.ndim() != 3 || points.shape(2) != dimension) throw Error("points: expected an array of shape " + expected);
  if (normals.ndim() != 3 || normals.shape(0) != points.shape(0) || normals.shape(1) != points.shape(1) ||
      normals.shape(2) != dimension)
    throw Error("normals: expected the shape of points " + expected);
  if (points.shape(1) < 2) throw Error("points: a grasp needs at least 2 contacts, got k = " + std::to_string(points.shape(1)));
  return {points.shape(0), points.shape(1)};
}

/// A per-contact value given as a scalar, [N], [N, k] or [k]-broadcastable array: returns a
/// function (grasp, contact) -> value.
struct Contact_values {
  Double_array values;
  py::ssize_t grasp_stride = 0, contact_stride = 0;
  double at(py::ssize_t grasp, py::ssize_t contact) const {
    return values.data()[grasp * grasp_stride + contact * contact_stride];
  }
};

Contact_values contact_values(const py::object& given, const Batch_shape& shape, const char* name) {
  Contact_values result{Double_array::ensure(given)};
  if (!result.values) throw Error(std::string(name) + ": expected a number or an array");
  const auto& v = result.values;
  if (v.ndim() == 0) return result;
  if (v.ndim() == 1 && v.shape(0) == shape.grasps) return result.grasp_stride = 1, result;
  if (v.ndim() == 2 && v.shape(0) == shape.grasps && v.shape(1) == shape.contacts)
    return result.grasp_stride = shape.contacts, result.contact_stride = 1, result;
  throw Error(std::string(name) + ": expected a number, an array of shape (N,) or (N, k)");
}

/// An optional per-grasp vector (the origin o): None, [d] or [N, d].
struct Grasp_vectors {
  Double_array values;
  py::ssize_t stride = 0;
  bool given = false;
};

Grasp_vectors grasp_vectors(const py::object& given, const Batch_shape& shape, int dimension, const char* name) {
  Grasp_vectors result;
  if (given.is_none()) return result;
  result.values = Double_array::ensure(given);
  result.given = true;
  const auto& v = result.values;
  if (v && v.ndim() == 1 && v.shape(0) == dimension) return result;
  if (v && v.ndim() == 2 && v.shape(0) == shape.grasps && v.shape(1) == dimension) return result.stride = dimension, result;
  throw Error(std::string(name) + ": expected None, an array of shape (" + std::to_string(dimension) + ",) or (N, " +
              std::to_string(dimension) + ")");
}

/// throws the `Error` the JSON reader throws for this contact ("contacts[1]: normal is zero", the
/// element named as in a problem file) when it is invalid; builds no message otherwise.
template <class Contact>
void reject_bad_contact(const Contact& contact, py::ssize_t index) {
  if (!is_valid_contact(contact)) validate_contact(contact, "contacts[" + std::to_string(index) + "]");
}

/// The outcome of a batch: codes, exactness, qualities, optionally certificates and errors.
struct Batch_answers {
  std::vector<std::int8_t> closure;
  std::vector<std::uint8_t> exact;
  std::vector<std::vector<double>> qualities;  ///< one column per measured field
  std::vector<Certificate> certificates;       ///< when requested
  std::map<py::ssize_t, std::string> errors;   ///< bad grasps (index, message)
  std::exception_ptr failure;                  ///< the lowest-index solver failure
  py::ssize_t failure_index = std::numeric_limits<py::ssize_t>::max();
};

/// decides grasps 0..N-1 with `decide(grasp, checker) -> Verdict` on `threads` threads (0: every
/// core), the GIL released.
template <class Checker>
Batch_answers run_batch(py::ssize_t count, Method method, bool certificates, int threads,
                        const std::function<Checker()>& make_checker,
                        const std::function<Verdict(py::ssize_t, Checker&)>& decide) {
  const std::vector<Quality_field> fields = measured_fields(method);
  Batch_answers answers;
  answers.closure.assign(static_cast<std::size_t>(count), closure_code_bad);
  answers.exact.assign(static_cast<std::size_t>(count), 0);
  answers.qualities.assign(fields.size(), std::vector<double>(static_cast<std::size_t>(count), NAN));
  if (certificates) answers.certificates.resize(static_cast<std::size_t>(count));
  std::mutex errors_lock;
  {
    py::gil_scoped_release release;
    // Workers take blocks of grasps from a shared counter; each owns its checker from start
    // to end on its own thread (GLPK's environment is thread-local: a checker must be made
    // and destroyed on the thread that uses it, which TBB's thread-local storage does not
    // guarantee).
    constexpr py::ssize_t block = 512;
    std::atomic<py::ssize_t> next{0};
    auto work = [&] {
      Checker checker = make_checker();
      for (py::ssize_t begin; (begin = next.fetch_add(block)) < count;) {
        for (py::ssize_t i = begin, end = std::min(count, begin + block); i < end; ++i) {
          try {
            Verdict verdict = decide(i, checker);
            const auto at = static_cast<std::size_t>(i);
            answers.closure[at] = closure_code(verdict.closure);
            answers.exact[at] = verdict.exact;
            for (std::size_t f = 0; f < fields.size(); ++f) {
              const std::optional<double>& value = verdict.quality.*fields[f].member;
              if (value && std::isfinite(*value)) answers.qualities[f][at] = *value;
            }
            if (certificates) answers.certificates[at] = std::move(verdict.certificate);
          } catch (const Solver_failure&) {
            std::lock_guard guard(errors_lock);
            if (i < answers.failure_index) answers.failure_index = i, answers.failure = std::current_exception();
          } catch (const Error& error) {
            std::lock_guard guard(errors_lock);
            answers.errors.emplace(i, error.what());
          }
        }
      }
    };
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const py::ssize_t workers =
        std::max<py::ssize_t>(1, std::min<py::ssize_t>(threads > 0 ? threads : hardware, (count + block - 1) / block));
    std::vector<std::thread> pool;
    for (py::ssize_t w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (std::thread& thread : pool) thread.join();
  }
  return answers;
}

py::dict answers_dict(Batch_answers& answers, Method method, bool certificates, bool skip_bad) {
  if (answers.failure &&
      (answers.errors.empty() || skip_bad || answers.failure_index < answers.errors.begin()->first)) {
    try {
      std::rethrow_exception(answers.failure);
    } catch (const Error& failure) {
      throw Solver_failure("grasp " + std::to_string(answers.failure_index) + ": " + failure.what());
    }
  }
  if (!answers.errors.empty() && !skip_bad) {
    const auto& [index, message] = *answers.errors.begin();
    throw Error("grasp " + std::to_string(index) + ": " + message);
  }
  py::dict result;
  result["closure"] = py::array_t<std::int8_t>(static_cast<py::ssize_t>(answers.closure.size()), answers.closure.data());
  py::array_t<bool> exact(static_cast<py::ssize_t>(answers.exact.size()));
  for (std::size_t i = 0; i < answers.exact.size(); ++i) exact.mutable_at(static_cast<py::ssize_t>(i)) = answers.exact[i] != 0;
  result["exact"] = exact;
  const std::vector<Quality_field> fields = measured_fields(method);
  for (std::size_t f = 0; f < fields.size(); ++f)
    result[fields[f].name] = py::array_t<double>(static_cast<py::ssize_t>(answers.qualities[f].size()), answers.qualities[f].data());
  result["method"] = std::string(method_name(method));
  if (certificates) {
    py::list list;
    for (const Certificate& certificate : answers.certificates) list.append(certificate_object(certificate));
    result["certificates"] = list;
  }
  if (skip_bad) {
    py::dict errors;
    for (const auto& [index, message] : answers.errors) errors[py::int_(index)] = "grasp " + std::to_string(index) + ": " + message;
    result["errors"] = errors;
  }
  return result;
}

/// The planar checkers of one thread, made for the method asked.
struct Planar_checkers {
  std::optional<Geometric_checker> geometric;
  std::optional<Planar_lp_checker> lp;
  std::optional<Planar_ray_shooting_checker> ray;
};

py::dict check2d(const Double_array& points, const Double_array& normals, const py::object& mu, const std::string& method_text,
                 const py::object& origin, const py::object& r_max, double w1, double w2, const std::string& lp_rule,
                 bool exact, bool quality, bool certificates, bool skip_bad, int threads) {
  const std::optional<Method> method = method_from_name(method_text);
  if (!method || (*method != Method::geometric && *method != Method::lp && *method != Method::rayshoot && *method != Method::hull))
    throw Error("method: '" + method_text + "' is not geometric, lp, rayshoot or hull");
  if (lp_rule != "3.2" && lp_rule != "3.3") throw Error("lp_rule: '" + lp_rule + "' is not 3.2 or 3.3");
  if (!std::isfinite(w1) || !std::isfinite(w2)) throw Error("--w1 and --w2 must be finite");
  if (threads < 0) throw Error("threads must be >= 0");
  const Batch_shape shape = batch_shape(points, normals, 2);
  const Contact_values friction = contact_values(mu, shape, "mu");
  const Grasp_vectors origins = grasp_vectors(origin, shape, 2, "origin");
  const bool has_r_max = !r_max.is_none();
  const Contact_values scales = has_r_max ? contact_values(r_max, {shape.grasps, 1}, "r_max") : Contact_values{};
  if (has_r_max && scales.values.ndim() > 1) throw Error("r_max: expected None, a number or an array of shape (N,)");

  // The options `poinsot check2d` uses (apps/check2d.cpp); Q_G's polygon is never kept here.
  Geometric_options geometric_options;
  geometric_options.w1 = w1;
  geometric_options.w2 = w2;
  geometric_options.keep_polygon = false;
  geometric_options.compute_quality = quality;  // false: the verdict only (Q_G is most of the cost)
  geometric_options.compute_certificate = certificates;
  Planar_lp_options lp_options;
  lp_options.rule = lp_rule == "3.3" ? Planar_lp_rule::proposition_3_3 : Planar_lp_rule::proposition_3_2;
  lp_options.exact = exact;
  Ray_shooting_options ray_options;
  ray_options.exact = exact;

  const double* p = points.data();
  const double* n = normals.data();
  const Method chosen = *method;
  auto make_checker = [&]() {
    Planar_checkers checkers;
    if (chosen == Method::geometric) checkers.geometric.emplace(geometric_options);
    if (chosen == Method::lp) checkers.lp.emplace(lp_options);
    if (chosen == Method::rayshoot) checkers.ray.emplace(ray_options);
    return checkers;
  };
  auto decide = [&](py::ssize_t i, Planar_checkers& checkers) -> Verdict {
    std::vector<Contact_2> contacts(static_cast<std::size_t>(shape.contacts));
    for (py::ssize_t c = 0; c < shape.contacts; ++c) {
      const py::ssize_t at = (i * shape.contacts + c) * 2;
      contacts[static_cast<std::size_t>(c)] = {{p[at], p[at + 1]}, {n[at], n[at + 1]}, friction.at(i, c)};
      reject_bad_contact(contacts[static_cast<std::size_t>(c)], c);
    }
    std::optional<Vector2> o;
    if (origins.given) {
      const double* v = origins.values.data() + i * origins.stride;
      o = Vector2(v[0], v[1]);
    }
    std::optional<double> scale;
    if (has_r_max) scale = scales.at(i, 0);
    const Grasp_2 grasp = make_grasp(std::move(contacts), nullptr, o, scale);
    switch (chosen) {
      case Method::geometric: return checkers.geometric->check(grasp).verdict;
      case Method::lp: return checkers.lp->check(grasp);
      case Method::rayshoot: return checkers.ray->check(grasp);
      default: return check_hull(grasp);
    }
  };
  Batch_answers answers = run_batch<Planar_checkers>(shape.grasps, chosen, certificates, threads, make_checker, decide);
  return answers_dict(answers, chosen, certificates, skip_bad);
}

py::dict check3d(const Double_array& points, const Double_array& normals, const py::object& mu, const std::string& method_text,
                 long long edges, double phase, const std::string& model_text, const py::object& torsion, const py::object& origin,
                 const py::object& r_max, bool certified, bool certificates, bool skip_bad, int threads) {
  const std::optional<Method> method = method_from_name(method_text);
  if (!method || (*method != Method::fc1 && *method != Method::fc2 && *method != Method::rayshoot && *method != Method::hull))
    throw Error("method: '" + method_text + "' is not fc1, fc2, rayshoot or hull");
  if (edges < 3) throw Error("--edges: a friction pyramid needs at least 3 edges, got " + std::to_string(edges));
  if (edges > 1024) throw Error("--edges: at most 1024 pyramid edges, got " + std::to_string(edges));
  if (!std::isfinite(phase)) throw Error("cone_phase must be finite");
  Contact_model model = Contact_model::hard;
  if (model_text == "soft") model = Contact_model::soft;
  else if (model_text != "hard") throw Error("model: '" + model_text + "' is not hard or soft");
  if (threads < 0) throw Error("threads must be >= 0");
  const Batch_shape shape = batch_shape(points, normals, 3);
  const Contact_values friction = contact_values(mu, shape, "mu");
  const Contact_values torsions = contact_values(torsion, shape, "torsion");
  const Grasp_vectors origins = grasp_vectors(origin, shape, 3, "origin");
  const bool has_r_max = !r_max.is_none();
  const Contact_values scales = has_r_max ? contact_values(r_max, {shape.grasps, 1}, "r_max") : Contact_values{};
  if (has_r_max && scales.values.ndim() > 1) throw Error("r_max: expected None, a number or an array of shape (N,)");

  // The options `poinsot check3d` uses (apps/check3d.cpp).
  Spatial_options options;
  options.certified = certified;
  options.certificate = certificates;
  options.cone.edges = static_cast<int>(edges);  // (in [3, 1024], checked above)
  options.cone.phase = phase;
  const double* p = points.data();
  const double* n = normals.data();
  const Method chosen = *method;
  auto make_checker = [&]() { return Spatial_checker(options); };
  auto decide = [&](py::ssize_t i, Spatial_checker& checker) -> Verdict {
    std::vector<Contact_3> contacts(static_cast<std::size_t>(shape.contacts));
    for (py::ssize_t c = 0; c < shape.contacts; ++c) {
      const py::ssize_t at = (i * shape.contacts + c) * 3;
      Contact_3& contact = contacts[static_cast<std::size_t>(c)];
      contact.point = {p[at], p[at + 1], p[at + 2]};
      contact.normal = {n[at], n[at + 1], n[at + 2]};
      contact.mu = friction.at(i, c);
      contact.model = model;
      if (model == Contact_model::soft) contact.torsion = torsions.at(i, c);
      reject_bad_contact(contact, c);
    }
    std::optional<Vector3> o;
    if (origins.given) {
      const double* v = origins.values.data() + i * origins.stride;
      o = Vector3(v[0], v[1], v[2]);
    }
    std::optional<double> scale;
    if (has_r_max) scale = scales.at(i, 0);
    return checker.check(make_grasp(std::move(contacts), o, scale), chosen);
  };
  Batch_answers answers = run_batch<Spatial_checker>(shape.grasps, chosen, certificates, threads, make_checker, decide);
  return answers_dict(answers, chosen, certificates, skip_bad);
}

}  // namespace

void register_batch_checks(py::module_& module) {
  using namespace pybind11::literals;
  module.def("check2d", &check2d, "points"_a, "normals"_a, "mu"_a, "method"_a = "geometric", "origin"_a = py::none(),
             "r_max"_a = py::none(), "w1"_a = 1.0, "w2"_a = 1.0, "lp_rule"_a = "3.2", "exact"_a = false,
             "quality"_a = true, "certificates"_a = false, "skip_bad"_a = false, "threads"_a = 0,
             R"(Planar force closure of N grasps of k contacts: points[N, k, 2], inward normals[N, k, 2], mu a
number or [N] or [N, k]; method geometric (exact, Q_G), lp, rayshoot or hull. origin None (the
contact centroid), [2] or [N, 2]; r_max None (SPEC 1), a number or [N]. Returns a dict: "closure"
int8[N] (FORCE_CLOSURE 2, MARGINAL 1, NOT_IN_EQUILIBRIUM 0, BAD -1), "exact" bool[N], the
method's qualities as float64[N] (NaN where not measured), "certificates" (a list) on request,
"errors" {index: message} with skip_bad. quality=False skips Q_G (geometric: the verdict only).
Releases the GIL; threads 0 uses every core.)");
  module.def("check3d", &check3d, "points"_a, "normals"_a, "mu"_a, "method"_a = "fc1", "edges"_a = 12, "phase"_a = 0.0,
             "model"_a = "hard", "torsion"_a = 0.0, "origin"_a = py::none(), "r_max"_a = py::none(),
             "certified"_a = true, "certificates"_a = false, "skip_bad"_a = false, "threads"_a = 0,
             R"(Spatial force closure of N grasps of k contacts: points[N, k, 3], inward normals[N, k, 3], mu a
number or [N] or [N, k]; method fc1 (Q1), fc2 (Q2), rayshoot or hull (Qhull r_ball); edges m of
the friction pyramid and its phase; model hard or soft with torsion (a number or [N] or [N, k],
> 0 for soft); certified False gives the floating-point verdicts of `check3d --float`. Returns
the dict of check2d.)");
}

}  // namespace poinsot::python
