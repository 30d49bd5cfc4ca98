#pragma once
/// \file planar_grasp_validation.h (private)
/// Input checks shared by the planar baselines: a `Grasp_2` built by hand (not through
/// `make_grasp`) gets the same one-line `Error` messages.

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/grasp.h>

#include <cmath>
#include <string>

namespace poinsot::detail {

/// throws `Error` ("<method>: contact 2: normal is zero") when the grasp has no contact, a
/// contact is invalid (`validate_contact`), the origin is not finite or `r_max` is not a
/// finite positive number.
inline void validate_planar_grasp(const Grasp_2& grasp, const std::string& method) {
  if (grasp.contacts.empty()) throw Error(method + ": grasp has no contacts");
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i)
    validate_contact(grasp.contacts[i], method + ": contact " + std::to_string(i));
  if (!grasp.origin.allFinite()) throw Error(method + ": origin has a coordinate that is not finite");
  if (!(std::isfinite(grasp.r_max) && grasp.r_max > 0.0)) throw Error(method + ": r_max must be finite and positive");
}

}  // namespace poinsot::detail
