#include "hand_shape_samples.h"

#include <poinsot/geometry/ray_scene.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <type_traits>
#include <variant>

namespace poinsot::detail {
namespace {

constexpr double golden_angle = 2.399963229728653;  // pi (3 - sqrt 5)

int cells(double length, double spacing) { return std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9))); }

/// Samples in the shape frame.
class Sample_builder {
 public:
  void add(const Vector3& p, const Vector3& n, bool feature) { samples.push_back({p, n.normalized(), feature}); }
  std::vector<Shape_sample> samples;
};

void sample_box(const Box_shape& box, double spacing, Sample_builder& out) {
  const Vector3& h = box.half_extents;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = cells(2.0 * h[u], spacing), nv = cells(2.0 * h[v], spacing);
    for (int sign : {-1, 1}) {
      Vector3 normal = Vector3::Zero();
      normal[axis] = sign;
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
          Vector3 p;
          p[axis] = sign * h[axis];
          p[u] = -h[u] + (i + 0.5) * 2.0 * h[u] / nu;
          p[v] = -h[v] + (j + 0.5) * 2.0 * h[v] / nv;
          out.add(p, normal, false);
        }
    }
    // the four edges along `axis`
    const int n = cells(2.0 * h[axis], spacing);
    for (int su : {-1, 1})
      for (int sv : {-1, 1}) {
        Vector3 normal = Vector3::Zero();
        normal[u] = su;
        normal[v] = sv;
        for (int i = 0; i < n; ++i) {
          Vector3 p;
          p[axis] = -h[axis] + (i + 0.5) * 2.0 * h[axis] / n;
          p[u] = su * h[u];
          p[v] = sv * h[v];
          out.add(p, normal, true);
        }
      }
  }
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3 s((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
    out.add(s.cwiseProduct(h), s, true);
  }
}

/// Fibonacci points on the sphere of `radius` about `centre`, restricted to `sign * x >= 0` when
/// `sign != 0` (a capsule cap), one per `spacing^2` of area.
void sample_sphere_cap(const Vector3& centre, double radius, int sign, double spacing, Sample_builder& out) {
  const double area = (sign == 0 ? 4.0 : 2.0) * M_PI * radius * radius;
  const int count = std::max(sign == 0 ? 8 : 4, static_cast<int>(std::ceil(area / (spacing * spacing))));
  for (int i = 0; i < count; ++i) {
    // x uniform in [-1, 1] (or [0, 1] for a cap) is area-uniform on the sphere (Archimedes)
    const double x = sign == 0 ? 1.0 - (2.0 * i + 1.0) / count : sign * (i + 0.5) / count;
    const double ring = std::sqrt(std::max(0.0, 1.0 - x * x));
    const double phi = i * golden_angle;
    const Vector3 n(x, ring * std::cos(phi), ring * std::sin(phi));
    out.add(centre + radius * n, n, false);
  }
  if (sign != 0) out.add(centre + Vector3(sign * radius, 0, 0), Vector3(sign, 0, 0), true);  // the pole
}

/// the side of a cylinder of axis x, `|x| <= half_length`: a grid of cell centres
void sample_cylinder_side(double radius, double half_length, double spacing, Sample_builder& out) {
  if (half_length <= 0.0) return;
  const int n_angle = std::max(6, cells(2.0 * M_PI * radius, spacing));
  const int n_axial = cells(2.0 * half_length, spacing);
  for (int i = 0; i < n_axial; ++i) {
    const double x = -half_length + (i + 0.5) * 2.0 * half_length / n_axial;
    for (int j = 0; j < n_angle; ++j) {
      const double phi = (j + 0.5) * 2.0 * M_PI / n_angle;
      const Vector3 n(0.0, std::cos(phi), std::sin(phi));
      out.add(Vector3(x, 0, 0) + radius * n, n, false);
    }
  }
}

void sample_cylinder(const Cylinder_shape& cylinder, double spacing, Sample_builder& out) {
  const double r = cylinder.radius, l = cylinder.half_length;
  sample_cylinder_side(r, l, spacing, out);
  const int n_disc = std::max(4, static_cast<int>(std::ceil(M_PI * r * r / (spacing * spacing))));
  const int n_rim = std::max(6, cells(2.0 * M_PI * r, spacing));
  for (int sign : {-1, 1}) {
    for (int i = 0; i < n_disc; ++i) {  // Vogel's spiral: area-uniform on the disc
      const double rho = r * std::sqrt((i + 0.5) / n_disc);
      const double phi = i * golden_angle;
      out.add(Vector3(sign * l, rho * std::cos(phi), rho * std::sin(phi)), Vector3(sign, 0, 0), false);
    }
    for (int j = 0; j < n_rim; ++j) {
      const double phi = (j + 0.5) * 2.0 * M_PI / n_rim;
      const Vector3 radial(0.0, std::cos(phi), std::sin(phi));
      out.add(Vector3(sign * l, 0, 0) + r * radial, Vector3(sign, 0, 0) + radial, true);
    }
  }
}

void sample_mesh(const Triangle_mesh& mesh, double spacing, Sample_builder& out) {
  std::vector<Vector3> vertex_normal(mesh.vertices.size(), Vector3::Zero());
  std::vector<bool> used(mesh.vertices.size(), false);
  std::map<std::pair<std::uint32_t, std::uint32_t>, Vector3> edges;  // ordered: deterministic
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    const auto [a, b, c] = mesh.corners(t);
    const Vector3 n = triangle_normal(mesh, t);
    const double area2 = n.norm();
    if (!(area2 > 0.0)) continue;
    const Vector3 unit = n / area2;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int k = cells(longest, spacing);
    for (int i = 1; i < k; ++i)
      for (int j = 1; i + j < k; ++j) {
        const double u = static_cast<double>(i) / k, v = static_cast<double>(j) / k;
        out.add((1.0 - u - v) * a + u * b + v * c, unit, false);
      }
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t p = mesh.triangles[t][e], q = mesh.triangles[t][(e + 1) % 3];
      edges[{std::min(p, q), std::max(p, q)}] += unit;
      vertex_normal[p] += unit;
      used[p] = true;
    }
  }
  for (const auto& [edge, normal] : edges) {
    const Vector3& a = mesh.vertices[edge.first];
    const Vector3& b = mesh.vertices[edge.second];
    const int k = cells((b - a).norm(), spacing);
    for (int i = 1; i < k; ++i) out.add(a + (static_cast<double>(i) / k) * (b - a), normal, true);
  }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (used[v]) out.add(mesh.vertices[v], vertex_normal[v].norm() > 0.0 ? vertex_normal[v] : Vector3::UnitZ(), true);
}

// ---- segment entry ---------------------------------------------------------------------------

/// the interval of `t` on the line `p + t d` inside the slab `|x_axis| <= h`
bool slab(double p, double d, double h, double& t0, double& t1) {
  if (std::abs(d) < 1e-300) return std::abs(p) <= h;
  double a = (-h - p) / d, b = (h - p) / d;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

/// the interval inside the infinite cylinder of axis x and radius r
bool infinite_cylinder(const Vector3& p, const Vector3& d, double r, double& t0, double& t1) {
  const double a = d.y() * d.y() + d.z() * d.z();
  const double b = p.y() * d.y() + p.z() * d.z();
  const double c = p.y() * p.y() + p.z() * p.z() - r * r;
  if (a < 1e-300) return c <= 0.0;
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  t0 = std::max(t0, (-b - root) / a);
  t1 = std::min(t1, (-b + root) / a);
  return t0 <= t1;
}

bool ball(const Vector3& p, const Vector3& d, const Vector3& centre, double r, double& t0, double& t1) {
  const Vector3 m = p - centre;
  const double a = d.squaredNorm();
  const double b = m.dot(d);
  const double c = m.squaredNorm() - r * r;
  if (a < 1e-300) return c <= 0.0;
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  t0 = std::max(t0, (-b - root) / a);
  t1 = std::min(t1, (-b + root) / a);
  return t0 <= t1;
}

/// the entry parameter of a convex piece whose inside interval along the line is [t0, t1]:
/// nothing when the segment misses it, starts inside it or reaches it after t = 1
std::optional<double> entry(bool hit, double t0, double t1) {
  if (!hit || t1 < 0.0 || t0 > 1.0 || t0 < 0.0) return std::nullopt;
  return t0;
}

constexpr double infinity = std::numeric_limits<double>::infinity();

}  // namespace

std::vector<Shape_sample> sample_shape(const Hand_shape& shape, double spacing, double sag, double cluster_size,
                                       std::vector<Sample_cluster>& clusters) {
  Sample_builder builder;
  // curved surfaces: finer, so that the surface stands out between samples by at most `sag`
  auto curved = [&](double radius) { return std::min(spacing, std::sqrt(8.0 * radius * sag)); };
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) {
          sample_box(s, spacing, builder);
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          sample_cylinder_side(s.radius, s.half_length, curved(s.radius), builder);
          sample_sphere_cap(Vector3(s.half_length, 0, 0), s.radius, 1, curved(s.radius), builder);
          sample_sphere_cap(Vector3(-s.half_length, 0, 0), s.radius, -1, curved(s.radius), builder);
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          sample_cylinder(s, curved(s.radius), builder);
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          sample_sphere_cap(Vector3::Zero(), s.radius, 0, curved(s.radius), builder);
        } else {
          sample_mesh(*s.mesh, spacing, builder);
        }
      },
      shape.geometry);
  // to the link frame
  std::vector<Shape_sample> samples = std::move(builder.samples);
  for (Shape_sample& s : samples) {
    s.point = shape.pose * s.point;
    s.normal = shape.pose.linear() * s.normal;
  }
  // clusters: cubes of side `cluster_size` in the link frame, in order of first appearance
  std::map<std::array<long long, 3>, std::size_t> cell_index;
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    std::array<long long, 3> key;
    for (int k = 0; k < 3; ++k) key[k] = static_cast<long long>(std::floor(samples[i].point[k] / cluster_size));
    auto [it, inserted] = cell_index.emplace(key, members.size());
    if (inserted) members.emplace_back();
    members[it->second].push_back(i);
  }
  std::vector<Shape_sample> ordered;
  ordered.reserve(samples.size());
  clusters.clear();
  for (const std::vector<std::size_t>& group : members) {
    Sample_cluster cluster;
    cluster.begin = ordered.size();
    Vector3 low = Vector3::Constant(infinity), high = Vector3::Constant(-infinity);
    for (std::size_t i : group) {
      ordered.push_back(samples[i]);
      low = low.cwiseMin(samples[i].point);
      high = high.cwiseMax(samples[i].point);
    }
    cluster.end = ordered.size();
    cluster.centre = 0.5 * (low + high);
    for (std::size_t i = cluster.begin; i < cluster.end; ++i)
      cluster.radius = std::max(cluster.radius, (ordered[i].point - cluster.centre).norm());
    clusters.push_back(cluster);
  }
  return ordered;
}

void bounding_sphere(const Shape_geometry& geometry, Vector3& centre, double& radius) {
  centre = Vector3::Zero();
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) {
          radius = s.half_extents.norm();
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          radius = s.half_length + s.radius;
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          radius = std::hypot(s.half_length, s.radius);
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          radius = s.radius;
        } else {
          const Box_3 box = bounding_box(*s.mesh);
          centre = 0.5 * (box.min + box.max);
          radius = 0.0;
          for (const Vector3& v : s.mesh->vertices) radius = std::max(radius, (v - centre).norm());
        }
      },
      geometry);
}

double inner_radius(const Shape_geometry& geometry) {
  return std::visit(
      [](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) return s.half_extents.minCoeff();
        else if constexpr (std::is_same_v<S, Capsule_shape>) return s.radius;
        else if constexpr (std::is_same_v<S, Cylinder_shape>) return std::min(s.radius, s.half_length);
        else if constexpr (std::is_same_v<S, Sphere_shape>) return s.radius;
        else return 0.0;
      },
      geometry);
}

double point_distance(const Shape_geometry& geometry, const Ray_scene* mesh_rays, const Vector3& p, Vector3& nearest) {
  return std::visit(
      [&](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) {
          nearest = p.cwiseMax(-s.half_extents).cwiseMin(s.half_extents);
          return (p - nearest).norm();
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          const double r = p.norm();
          if (r <= s.radius) {
            nearest = p;
            return 0.0;
          }
          nearest = (s.radius / r) * p;
          return r - s.radius;
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          const Vector3 axis(std::clamp(p.x(), -s.half_length, s.half_length), 0, 0);
          const double r = (p - axis).norm();
          if (r <= s.radius) {
            nearest = p;
            return 0.0;
          }
          nearest = axis + (s.radius / r) * (p - axis);
          return r - s.radius;
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          const double radial = std::hypot(p.y(), p.z());
          const double x = std::clamp(p.x(), -s.half_length, s.half_length);
          const double scale = radial > s.radius ? s.radius / radial : 1.0;
          nearest = Vector3(x, scale * p.y(), scale * p.z());
          return (p - nearest).norm();
        } else {
          if (!mesh_rays) return infinity;
          const std::optional<Closest_point> c = mesh_rays->closest_point(p);
          if (!c) return infinity;
          nearest = c->point;
          return c->distance;
        }
      },
      geometry);
}

Vector3 surface_normal(const Shape_geometry& geometry, const Vector3& p) {
  return std::visit(
      [&](const auto& s) -> Vector3 {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) {
          int axis = 0;
          double best = -infinity;
          for (int k = 0; k < 3; ++k) {
            const double closeness = std::abs(p[k]) - s.half_extents[k];  // 0 on that face
            if (closeness > best) {
              best = closeness;
              axis = k;
            }
          }
          Vector3 n = Vector3::Zero();
          n[axis] = p[axis] >= 0.0 ? 1.0 : -1.0;
          return n;
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          return p.norm() > 0.0 ? Vector3(p.normalized()) : Vector3::UnitZ();
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          const Vector3 radial = p - Vector3(std::clamp(p.x(), -s.half_length, s.half_length), 0, 0);
          return radial.norm() > 0.0 ? Vector3(radial.normalized()) : Vector3::UnitY();
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          const double radial = std::hypot(p.y(), p.z());
          if (std::abs(p.x()) - s.half_length > radial - s.radius) return Vector3(p.x() >= 0.0 ? 1.0 : -1.0, 0, 0);
          return radial > 0.0 ? Vector3(0, p.y() / radial, p.z() / radial) : Vector3::UnitY();
        } else {
          return Vector3::Zero();
        }
      },
      geometry);
}

std::optional<double> segment_entry(const Shape_geometry& geometry, const Ray_scene* mesh_rays, const Vector3& p0,
                                    const Vector3& p1) {
  const Vector3 d = p1 - p0;
  return std::visit(
      [&](const auto& s) -> std::optional<double> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) {
          double t0 = -infinity, t1 = infinity;
          bool hit = true;
          for (int k = 0; k < 3 && hit; ++k) hit = slab(p0[k], d[k], s.half_extents[k], t0, t1);
          return entry(hit, t0, t1);
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          double t0 = -infinity, t1 = infinity;
          const bool hit = ball(p0, d, Vector3::Zero(), s.radius, t0, t1);
          return entry(hit, t0, t1);
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          double t0 = -infinity, t1 = infinity;
          const bool hit = slab(p0.x(), d.x(), s.half_length, t0, t1) && infinite_cylinder(p0, d, s.radius, t0, t1);
          return entry(hit, t0, t1);
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          // the union of a finite cylinder and two balls: the earliest entry, unless p0 is inside
          const double x = std::clamp(p0.x(), -s.half_length, s.half_length);
          if ((p0 - Vector3(x, 0, 0)).squaredNorm() <= s.radius * s.radius) return std::nullopt;
          std::optional<double> best;
          auto consider = [&](bool hit, double t0, double t1) {
            if (auto t = entry(hit, t0, t1); t && (!best || *t < *best)) best = t;
          };
          if (s.half_length > 0.0) {
            double t0 = -infinity, t1 = infinity;
            const bool hit = slab(p0.x(), d.x(), s.half_length, t0, t1) && infinite_cylinder(p0, d, s.radius, t0, t1);
            consider(hit, t0, t1);
          }
          for (int sign : {-1, 1}) {
            double t0 = -infinity, t1 = infinity;
            const bool hit = ball(p0, d, Vector3(sign * s.half_length, 0, 0), s.radius, t0, t1);
            consider(hit, t0, t1);
          }
          return best;
        } else {
          if (!mesh_rays || d.squaredNorm() < 1e-300) return std::nullopt;
          const std::optional<Ray_hit> hit = mesh_rays->first_hit(Ray{p0, d, 0.0, 1.0});
          if (!hit || hit->normal.dot(d) >= 0.0) return std::nullopt;  // a miss, or leaving: p0 was inside
          return hit->t;
        }
      },
      geometry);
}

}  // namespace poinsot::detail
