#pragma once
/// \file contact.h
/// Point contacts with Coulomb friction (SPEC 1).

#include <poinsot/geometry/types.h>

#include <span>
#include <string>

namespace poinsot {

/// A planar contact: a boundary point and the inward normal (the direction the finger or
/// locator pushes; any non-zero length), with friction coefficient `mu >= 0` (`mu = 0` is a
/// frictionless locator).
struct Contact_2 {
  Vector2 point = Vector2::Zero();
  Vector2 normal = Vector2::UnitY();
  double mu = 0.0;
};

/// A spatial contact: boundary point, inward normal (any non-zero length), friction `mu >= 0`.
struct Contact_3 {
  Vector3 point = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();
  double mu = 0.0;
};

/// checks a contact and throws `Error` naming `where` ("contact 2") when a coordinate is
/// not finite, the normal is zero, or `mu` is negative or not finite.
void validate_contact(const Contact_2& contact, const std::string& where);
void validate_contact(const Contact_3& contact, const std::string& where);

}  // namespace poinsot
