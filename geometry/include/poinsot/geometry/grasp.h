#pragma once
/// \file grasp.h
/// Grasps: contacts plus the reference point `o` and torque scale `r_max` (SPEC 1).

#include <poinsot/geometry/contact.h>
#include <poinsot/geometry/polygon.h>

#include <optional>
#include <string_view>
#include <vector>

namespace poinsot {

/// A planar grasp ready for the closure tests: every field resolved.
struct Grasp_2 {
  std::vector<Contact_2> contacts;
  Vector2 origin = Vector2::Zero();  ///< reference point `o` (torques are taken about it)
  double r_max = 1.0;                ///< torque scale: lever arms are divided by it
};

/// A spatial grasp ready for the closure tests.
struct Grasp_3 {
  std::vector<Contact_3> contacts;
  Vector3 origin = Vector3::Zero();
  double r_max = 1.0;
};

/// returns the grasp with `o` and `r_max` resolved as SPEC 1 says: `origin` if given, else
/// the polygon's area centroid, else the centroid of the contact points; `r_max` if given,
/// else the largest distance from `o` to the polygon, else to the contacts (1 when that is
/// zero). Validates every contact, `r_max > 0`, and (with a polygon) that each contact lies
/// on the boundary within `1e-9` of the polygon's size; throws `Error` otherwise.
Grasp_2 make_grasp(std::vector<Contact_2> contacts, const Polygon_2* object = nullptr,
                   std::optional<Vector2> origin = std::nullopt,
                   std::optional<double> r_max = std::nullopt);

/// checks a grasp built by hand (not through `make_grasp`): throws `Error` with a one-line
/// message prefixed by `method` ("fc1: contact 2: normal is zero") when it has no contact, a
/// contact fails `validate_contact`, the origin is not finite or `r_max` is not finite and
/// positive. Builds no message for a valid grasp. The one grasp validation of every method.
void validate_grasp(const Grasp_2& grasp, std::string_view method);
void validate_grasp(const Grasp_3& grasp, std::string_view method);

/// returns the spatial grasp with `o` the contact centroid unless given and `r_max` the
/// largest distance from `o` to a contact unless given. Validates every contact.
Grasp_3 make_grasp(std::vector<Contact_3> contacts, std::optional<Vector3> origin = std::nullopt,
                   std::optional<double> r_max = std::nullopt);

}  // namespace poinsot
