#pragma once
/// \file hand_shape_samples.h
/// Private: deterministic surface samples of a hand shape (the origins of the rays cast along
/// the hand's motion), their clusters (the broad phase), and the analytic first entry of a
/// segment into a shape (the rays cast back from the scene's feature points).
///
/// Spacing: every surface point of a box face, a cylinder side, a capsule side or a mesh
/// triangle lies within `spacing / sqrt(2)` of a sample (cell centres of grids of cells at most
/// `spacing` wide); spheres, capsule caps and cylinder caps carry one Fibonacci or Vogel point
/// per `spacing^2` of area. Curved surfaces use a finer spacing (`sample_shape`). Box edges and corners, cylinder rims, capsule poles and mesh edges
/// and vertices are sampled too and flagged as features (never culled by their normal).

#include <poinsot/geometry/hand.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>
#include <vector>

namespace poinsot {
class Ray_scene;
}

namespace poinsot::detail {

/// A surface sample in the link frame.
struct Shape_sample {
  Vector3 point = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();  ///< outward unit normal (an average at features)
  bool feature = false;               ///< on an edge, rim, corner or pole
};

/// A compact group of samples of one shape (link frame): `[begin, end)` in the shape's sample
/// list, within `radius` of `centre`.
struct Sample_cluster {
  std::size_t begin = 0, end = 0;
  Vector3 centre = Vector3::Zero();
  double radius = 0.0;
};

/// returns the samples of `shape` in the link frame (the shape's pose applied), reordered so that
/// each cluster (cubes of side `cluster_size`) is contiguous, and fills `clusters`. Curved
/// surfaces of radius `r` are sampled at `min(spacing, sqrt(8 r sag))`, so that they stand out
/// between samples by at most `sag`.
std::vector<Shape_sample> sample_shape(const Hand_shape& shape, double spacing, double sag, double cluster_size,
                                       std::vector<Sample_cluster>& clusters);

/// returns the centre (shape frame) and radius of a sphere containing the shape.
void bounding_sphere(const Shape_geometry& geometry, Vector3& centre, double& radius);

/// returns the radius of a ball inside the shape around its bounding-sphere centre (0 for a mesh).
double inner_radius(const Shape_geometry& geometry);

/// returns the distance from `p` (shape frame) to the shape, 0 inside, and its nearest point on
/// the shape in `nearest` (shape frame; `p` itself inside). Exact up to rounding for primitives;
/// `mesh_rays` (the mesh shape's scene) gives it for a mesh, whose inside is not detected.
double point_distance(const Shape_geometry& geometry, const Ray_scene* mesh_rays, const Vector3& p, Vector3& nearest);

/// The distance from a point (shape frame) to a primitive shape, as `point_distance` computes it
/// (the same formulas, so the same values), without the variant's dispatch per call or the
/// nearest point: the bound of the many feature points a closing tests against one shape. A
/// mesh shape gives 0 (no bound).
class Primitive_distance {
 public:
  Primitive_distance() = default;  ///< no shape: 0 everywhere
  explicit Primitive_distance(const Shape_geometry& geometry) {
    if (const auto* box = std::get_if<Box_shape>(&geometry)) {
      m_kind = Kind::box;
      m_half = box->half_extents;
    } else if (const auto* capsule = std::get_if<Capsule_shape>(&geometry)) {
      m_kind = Kind::capsule;
      m_radius = capsule->radius;
      m_half_length = capsule->half_length;
    } else if (const auto* cylinder = std::get_if<Cylinder_shape>(&geometry)) {
      m_kind = Kind::cylinder;
      m_radius = cylinder->radius;
      m_half_length = cylinder->half_length;
    } else if (const auto* sphere = std::get_if<Sphere_shape>(&geometry)) {
      m_kind = Kind::sphere;
      m_radius = sphere->radius;
    }
  }
  double operator()(const Vector3& p) const {
    switch (m_kind) {
      case Kind::box:
        return (p - p.cwiseMax(-m_half).cwiseMin(m_half)).norm();
      case Kind::capsule: {
        const double r = (p - Vector3(std::clamp(p.x(), -m_half_length, m_half_length), 0, 0)).norm();
        return r <= m_radius ? 0.0 : r - m_radius;
      }
      case Kind::cylinder: {
        const double radial = std::hypot(p.y(), p.z());
        const double x = std::clamp(p.x(), -m_half_length, m_half_length);
        const double scale = radial > m_radius ? m_radius / radial : 1.0;
        return (p - Vector3(x, scale * p.y(), scale * p.z())).norm();
      }
      case Kind::sphere: {
        const double r = p.norm();
        return r <= m_radius ? 0.0 : r - m_radius;
      }
      case Kind::mesh:
        break;
    }
    return 0.0;
  }

 private:
  enum class Kind { box, capsule, cylinder, sphere, mesh };
  Kind m_kind = Kind::mesh;
  Vector3 m_half = Vector3::Zero();
  double m_radius = 0.0, m_half_length = 0.0;
};

/// returns the outward unit normal of the shape at the surface point `p` (shape frame); for a
/// mesh, zero (unknown).
Vector3 surface_normal(const Shape_geometry& geometry, const Vector3& p);

/// returns the parameter `lambda` in [0, 1] at which the segment `p0 + lambda (p1 - p0)` (shape
/// frame) first enters the shape, or nothing when it does not, or starts inside. `mesh_rays` is
/// the mesh shape's own scene (its frame); unused for primitives.
std::optional<double> segment_entry(const Shape_geometry& geometry, const Ray_scene* mesh_rays, const Vector3& p0,
                                    const Vector3& p1);

}  // namespace poinsot::detail
