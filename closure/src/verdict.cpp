#include <poinsot/closure/verdict.h>

namespace poinsot {

std::string_view method_name(Method method) {
  switch (method) {
    case Method::geometric: return "geometric";
    case Method::lp: return "lp";
    case Method::rayshoot: return "rayshoot";
    case Method::hull: return "hull";
    case Method::fc1: return "fc1";
    case Method::fc2: return "fc2";
  }
  return "unknown";
}

std::optional<Method> method_from_name(std::string_view name) {
  for (Method method : {Method::geometric, Method::lp, Method::rayshoot, Method::hull, Method::fc1, Method::fc2})
    if (method_name(method) == name) return method;
  return std::nullopt;
}

std::string_view closure_name(Closure closure) {
  switch (closure) {
    case Closure::force_closure: return "force_closure";
    case Closure::marginal: return "marginal";
    case Closure::not_in_equilibrium: return "not_in_equilibrium";
  }
  return "unknown";
}

}  // namespace poinsot
