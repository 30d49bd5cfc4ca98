#pragma once
/// \file grasp_problem_difference.h
/// Comparing two grasp problems bit for bit (the fast and the reference JSON readers must
/// agree): used by tests/io/grasp_json_fast_test.cpp and the fuzz target fuzz/grasp_json_fuzz.cpp.

#include <poinsot/io/grasp_json.h>

#include <cstring>
#include <string>

namespace poinsot {

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <class Vector>
bool same_vector(const Vector& a, const Vector& b) {
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

/// describes the first difference between two problems, or returns "".
inline std::string problem_difference(const Grasp_problem& a, const Grasp_problem& b) {
  if (a.line != b.line) return "line";
  if (a.name != b.name) return "name";
  if (a.dimension() != b.dimension()) return "dimension";
  if (a.dimension() == 2) {
    const Planar_problem &p = a.planar(), &q = b.planar();
    if (p.polygon.has_value() != q.polygon.has_value()) return "polygon";
    if (p.polygon) {
      if (p.polygon->size() != q.polygon->size()) return "polygon size";
      for (std::size_t i = 0; i < p.polygon->size(); ++i)
        if (!same_vector(p.polygon->vertex(i), q.polygon->vertex(i))) return "polygon vertex";
    }
    if (!same_vector(p.grasp.origin, q.grasp.origin)) return "origin";
    if (!same_bits(p.grasp.r_max, q.grasp.r_max)) return "r_max";
    if (p.grasp.contacts.size() != q.grasp.contacts.size()) return "contact count";
    for (std::size_t i = 0; i < p.grasp.contacts.size(); ++i) {
      const Contact_2 &c = p.grasp.contacts[i], &d = q.grasp.contacts[i];
      if (!same_vector(c.point, d.point) || !same_vector(c.normal, d.normal) || !same_bits(c.mu, d.mu))
        return "contact " + std::to_string(i);
    }
  } else {
    const Spatial_problem &p = a.spatial(), &q = b.spatial();
    if (p.cone.edges != q.cone.edges || !same_bits(p.cone.phase, q.cone.phase)) return "cone";
    if (!same_vector(p.grasp.origin, q.grasp.origin)) return "origin";
    if (!same_bits(p.grasp.r_max, q.grasp.r_max)) return "r_max";
    if (p.grasp.contacts.size() != q.grasp.contacts.size()) return "contact count";
    for (std::size_t i = 0; i < p.grasp.contacts.size(); ++i) {
      const Contact_3 &c = p.grasp.contacts[i], &d = q.grasp.contacts[i];
      if (!same_vector(c.point, d.point) || !same_vector(c.normal, d.normal) || !same_bits(c.mu, d.mu) ||
          c.model != d.model || !same_bits(c.torsion, d.torsion))
        return "contact " + std::to_string(i);
    }
  }
  return "";
}

}  // namespace poinsot
