#pragma once
/// \file contact.h
/// Point contacts with Coulomb friction (SPEC 1).

#include <poinsot/geometry/types.h>

#include <span>
#include <string>
#include <string_view>

namespace poinsot {

/// A planar contact: a boundary point and the inward normal (the direction the finger or
/// locator pushes; any non-zero length), with friction coefficient `mu >= 0` (`mu = 0` is a
/// frictionless locator).
struct Contact_2 {
  Vector2 point = Vector2::Zero();
  Vector2 normal = Vector2::UnitY();
  double mu = 0.0;
};

/// The contact model of a spatial contact (SPEC 9).
enum class Contact_model {
  hard,  ///< point contact with Coulomb friction: forces in the friction cone only
  /// soft finger: also resists torsion about the normal, `|tau_n| <= torsion * f_n`
  /// (the linear model of Dex-Net's soft fingers; GraspIt linearises an ellipsoid instead)
  soft,
};

/// returns "hard" or "soft".
std::string_view contact_model_name(Contact_model model);

/// A spatial contact: boundary point, inward normal (any non-zero length), friction `mu >= 0`,
/// and the contact model. A soft contact resists a torque about its normal up to `torsion`
/// times its normal force: `torsion` is a length in the grasp's units (for a pad, about the
/// radius of the contact patch times the torsional friction coefficient); it is ignored by
/// hard contacts.
struct Contact_3 {
  Vector3 point = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();
  double mu = 0.0;
  Contact_model model = Contact_model::hard;
  double torsion = 0.0;  ///< `gamma` of SPEC 9 (soft contacts only), a length, > 0
};

/// returns the contact's unit normal for any finite non-zero normal, however long or short
/// (1e-300, 5e-324 and 1e300 give the unit normal's direction): the normal is scaled by its
/// largest coordinate before normalising (Eigen's `stableNormalized`), so its squared length
/// neither underflows nor overflows. Floating point (one rounding per coordinate).
[[nodiscard]] inline Vector2 unit_normal(const Contact_2& contact) { return contact.normal.stableNormalized(); }
[[nodiscard]] inline Vector3 unit_normal(const Contact_3& contact) { return contact.normal.stableNormalized(); }

/// checks a contact and throws `Error` naming `where` ("contact 2") when a coordinate is
/// not finite, the normal is zero, or `mu` is negative or not finite; a spatial soft contact
/// also needs a finite `torsion > 0`.
void validate_contact(const Contact_2& contact, const std::string& where);
void validate_contact(const Contact_3& contact, const std::string& where);

/// returns whether `validate_contact` would accept the contact, without building a message
/// (hot loops check every grasp).
[[nodiscard]] bool is_valid_contact(const Contact_2& contact);
[[nodiscard]] bool is_valid_contact(const Contact_3& contact);

}  // namespace poinsot
