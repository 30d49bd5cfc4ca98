#include <poinsot/geometry/error.h>
#include <poinsot/geometry/grasp.h>

#include <cmath>
#include <string>

namespace poinsot {
namespace {

void validate_r_max(std::optional<double> r_max) {
  if (r_max && !(std::isfinite(*r_max) && *r_max > 0.0))
    throw Error("r_max must be finite and positive");
}

/// the centroid as a running mean, which cannot overflow for finite points (a plain sum of
/// three points near 1e308 would)
template <class Vector, class Contact>
Vector contact_centroid(const std::vector<Contact>& contacts) {
  Vector mean = Vector::Zero();
  for (std::size_t k = 0; k < contacts.size(); ++k) mean += (contacts[k].point - mean) / static_cast<double>(k + 1);
  return mean;
}

/// |a - b| without overflow or underflow in the squares (Eigen's stableNorm); the difference
/// is halved first when it overflows (points near +-1e308)
template <class Vector>
double distance(const Vector& a, const Vector& b) {
  const Vector d = a - b;
  if (d.allFinite()) return d.stableNorm();
  return 2.0 * (0.5 * a - 0.5 * b).stableNorm();
}

template <class Vector, class Contact>
double largest_distance(const std::vector<Contact>& contacts, const Vector& origin) {
  double largest = 0.0;
  for (const Contact& contact : contacts) largest = std::max(largest, distance(contact.point, origin));
  if (!std::isfinite(largest)) throw Error("the contacts are more than 1.8e308 apart: r_max overflows (rescale the problem)");
  return largest > 0.0 ? largest : 1.0;
}

}  // namespace

namespace {

template <class Grasp>
void validate_any_grasp(const Grasp& grasp, std::string_view method) {
  // (The prefix only for a message: hot loops validate every grasp.)
  const auto prefix = [method] { return method.empty() ? std::string() : std::string(method) + ": "; };
  if (grasp.contacts.empty()) throw Error(prefix() + "grasp has no contacts");
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i)
    if (!is_valid_contact(grasp.contacts[i])) validate_contact(grasp.contacts[i], prefix() + "contact " + std::to_string(i));
  if (!grasp.origin.allFinite()) throw Error(prefix() + "origin has a coordinate that is not finite");
  if (!(std::isfinite(grasp.r_max) && grasp.r_max > 0.0)) throw Error(prefix() + "r_max must be finite and positive");
}

}  // namespace

void validate_grasp(const Grasp_2& grasp, std::string_view method) { validate_any_grasp(grasp, method); }
void validate_grasp(const Grasp_3& grasp, std::string_view method) { validate_any_grasp(grasp, method); }

Grasp_2 make_grasp(std::vector<Contact_2> contacts, const Polygon_2* object,
                   std::optional<Vector2> origin, std::optional<double> r_max) {
  if (contacts.empty()) throw Error("grasp has no contacts");
  for (std::size_t i = 0; i < contacts.size(); ++i)  // the message is made only for a bad contact
    if (!is_valid_contact(contacts[i])) validate_contact(contacts[i], "contact " + std::to_string(i));
  if (origin && !origin->allFinite()) throw Error("origin has a coordinate that is not finite");
  validate_r_max(r_max);
  if (object) {
    const double tolerance = 1e-9 * object->size_scale();
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const double distance = object->distance_to_boundary(contacts[i].point);
      if (distance > tolerance)
        throw Error("contact " + std::to_string(i) + ": point is off the polygon boundary by " +
                    std::to_string(distance));
    }
  }
  Grasp_2 grasp;
  grasp.origin = origin ? *origin : object ? object->centroid() : contact_centroid<Vector2>(contacts);
  grasp.r_max = r_max      ? *r_max
                : object   ? object->max_distance_from(grasp.origin)
                           : largest_distance(contacts, grasp.origin);
  grasp.contacts = std::move(contacts);
  return grasp;
}

Grasp_3 make_grasp(std::vector<Contact_3> contacts, std::optional<Vector3> origin,
                   std::optional<double> r_max) {
  if (contacts.empty()) throw Error("grasp has no contacts");
  for (std::size_t i = 0; i < contacts.size(); ++i)  // the message is made only for a bad contact
    if (!is_valid_contact(contacts[i])) validate_contact(contacts[i], "contact " + std::to_string(i));
  if (origin && !origin->allFinite()) throw Error("origin has a coordinate that is not finite");
  validate_r_max(r_max);
  Grasp_3 grasp;
  grasp.origin = origin ? *origin : contact_centroid<Vector3>(contacts);
  grasp.r_max = r_max ? *r_max : largest_distance(contacts, grasp.origin);
  grasp.contacts = std::move(contacts);
  return grasp;
}

}  // namespace poinsot
