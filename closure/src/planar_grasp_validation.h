#pragma once
/// \file planar_grasp_validation.h (private)
/// Input checks shared by the planar methods: a `Grasp_2` built by hand (not through
/// `make_grasp`) gets the same one-line `Error` messages.

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/grasp.h>

#include <cmath>
#include <string>
#include <string_view>

namespace poinsot::detail {

/// throws `Error` ("<method>: contact 2: normal is zero") when the grasp has no contact, a
/// contact is invalid (`validate_contact`), the origin is not finite or `r_max` is not a
/// finite positive number. Builds no message for a valid grasp (hot loops call it per grasp).
inline void validate_planar_grasp(const Grasp_2& grasp, const std::string_view method) {
  if (grasp.contacts.empty()) throw Error(std::string(method) + ": grasp has no contacts");
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
    const Contact_2& contact = grasp.contacts[i];
    const bool valid = contact.point.allFinite() && contact.normal.allFinite() && !(contact.normal.array() == 0.0).all() &&
                       std::isfinite(contact.mu) && contact.mu >= 0.0;
    if (!valid) validate_contact(contact, std::string(method) + ": contact " + std::to_string(i));  // throws
  }
  if (!grasp.origin.allFinite())
    throw Error(std::string(method) + ": origin has a coordinate that is not finite");
  if (!(std::isfinite(grasp.r_max) && grasp.r_max > 0.0))
    throw Error(std::string(method) + ": r_max must be finite and positive");
}

}  // namespace poinsot::detail
