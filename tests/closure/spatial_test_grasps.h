#pragma once
// Grasps shared by the spatial closure tests (SPEC 5).

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/grasp.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace poinsot::testing {

/// One spatial method, by name, for tests that run every method on the same grasp.
struct Method_case {
  std::string name;
  std::function<Verdict(Spatial_checker&, const Grasp_3&)> run;
};

/// returns FC_Test_1, FC_Test_2, ray shooting and the Qhull hull.
inline std::vector<Method_case> every_method() {
  return {{"fc1", [](Spatial_checker& c, const Grasp_3& g) { return c.fc1(g); }},
          {"fc2", [](Spatial_checker& c, const Grasp_3& g) { return c.fc2(g); }},
          {"rayshoot", [](Spatial_checker& c, const Grasp_3& g) { return c.ray_shooting(g); }},
          {"hull", [](Spatial_checker& c, const Grasp_3& g) { return c.hull(g); }}};
}

/// Liu's four contacts (SPEC 5, thesis lines 1290-1300) with friction `mu`.
inline Grasp_3 liu_grasp(double mu) {
  const Vector3 points[4] = {{2, 0, 0}, {0, 1.5, 0}, {0, 0, 2}, {1.2, -2, 0}};
  const Vector3 normals[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}};
  std::vector<Contact_3> contacts;
  for (int i = 0; i < 4; ++i) contacts.push_back({points[i], normals[i], mu});
  return make_grasp(contacts);
}

/// A contact on the ellipsoid `R = 2, r = 1` (SPEC 5) at `(phi, theta)`, inward normal.
inline Contact_3 ellipsoid_contact(double phi, double theta, double mu, double R = 2.0, double r = 1.0) {
  Contact_3 contact;
  contact.point = {R * std::cos(phi) * std::cos(theta), R * std::cos(phi) * std::sin(theta), r * std::sin(phi)};
  contact.normal = -Vector3(r * std::cos(phi) * std::cos(theta), r * std::cos(phi) * std::sin(theta), R * std::sin(phi))
                        .normalized();
  contact.mu = mu;
  return contact;
}

/// A seeded random ellipsoid grasp: `n` contacts at uniform `phi in [-pi/2, pi/2]`,
/// `theta in [0, 2 pi)`, origin at the ellipsoid's centre, `r_max = R`.
inline Grasp_3 random_ellipsoid_grasp(std::mt19937_64& random, int n, double mu) {
  std::uniform_real_distribution<double> phi(-M_PI / 2, M_PI / 2), theta(0.0, 2 * M_PI);
  std::vector<Contact_3> contacts;
  for (int i = 0; i < n; ++i) contacts.push_back(ellipsoid_contact(phi(random), theta(random), mu));
  return make_grasp(contacts, Vector3::Zero(), 2.0);
}

}  // namespace poinsot::testing
