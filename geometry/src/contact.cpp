#include <poinsot/geometry/contact.h>
#include <poinsot/geometry/error.h>

#include <cmath>

namespace poinsot {
namespace {

template <class Contact>
void validate_any(const Contact& contact, const std::string& where) {
  if (!contact.point.allFinite()) throw Error(where + ": point has a coordinate that is not finite");
  if (!contact.normal.allFinite()) throw Error(where + ": normal has a coordinate that is not finite");
  if ((contact.normal.array() == 0.0).all()) throw Error(where + ": normal is zero");
  if (!std::isfinite(contact.mu)) throw Error(where + ": mu is not finite");
  if (contact.mu < 0.0) throw Error(where + ": mu is negative");
}

template <class Contact>
bool is_valid_any(const Contact& contact) {
  return contact.point.allFinite() && contact.normal.allFinite() && !(contact.normal.array() == 0.0).all() &&
         std::isfinite(contact.mu) && contact.mu >= 0.0;
}

}  // namespace

bool is_valid_contact(const Contact_2& contact) { return is_valid_any(contact); }
bool is_valid_contact(const Contact_3& contact) {
  return is_valid_any(contact) &&
         (contact.model != Contact_model::soft || (std::isfinite(contact.torsion) && contact.torsion > 0.0));
}

void validate_contact(const Contact_2& contact, const std::string& where) { validate_any(contact, where); }
void validate_contact(const Contact_3& contact, const std::string& where) {
  validate_any(contact, where);
  if (contact.model == Contact_model::soft && !(std::isfinite(contact.torsion) && contact.torsion > 0.0))
    throw Error(where + ": a soft contact needs a finite torsion > 0 (a length)");
}

std::string_view contact_model_name(Contact_model model) {
  return model == Contact_model::soft ? "soft" : "hard";
}

}  // namespace poinsot
