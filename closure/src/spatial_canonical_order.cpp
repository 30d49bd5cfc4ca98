// The canonical contact order of a spatial grasp (SPEC 3): `Q1` as a function of the contact
// set.
#include <poinsot/closure/spatial.h>

#include <algorithm>
#include <tuple>
#include <vector>

namespace poinsot {

std::vector<std::size_t> canonical_contact_permutation(const std::vector<Contact_3>& contacts) {
  auto key = [&](std::size_t i) {
    const Contact_3& c = contacts[i];
    return std::tuple(c.point.x(), c.point.y(), c.point.z(), c.normal.x(), c.normal.y(), c.normal.z(), c.mu, c.model,
                      c.torsion);
  };
  std::vector<std::size_t> order(contacts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  return order;
}

Grasp_3 canonical_contact_order(Grasp_3 grasp) {
  const std::vector<Contact_3> contacts = std::move(grasp.contacts);
  grasp.contacts.clear();
  for (std::size_t i : canonical_contact_permutation(contacts)) grasp.contacts.push_back(contacts[i]);
  return grasp;
}

}  // namespace poinsot
