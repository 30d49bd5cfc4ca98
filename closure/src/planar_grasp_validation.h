#pragma once
/// \file planar_grasp_validation.h (private)
/// Input checks of the planar methods: the project's one grasp validation (`validate_grasp`,
/// geometry/grasp.h), prefixed by the method's name.

#include <poinsot/geometry/grasp.h>

#include <string_view>

namespace poinsot::detail {

/// throws `Error` ("<method>: contact 2: normal is zero") when the grasp has no contact, a
/// contact is invalid (`validate_contact`), the origin is not finite or `r_max` is not a
/// finite positive number. Builds no message for a valid grasp (hot loops call it per grasp).
inline void validate_planar_grasp(const Grasp_2& grasp, std::string_view method) { validate_grasp(grasp, method); }

}  // namespace poinsot::detail
