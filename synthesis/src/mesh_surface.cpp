#include <poinsot/geometry/error.h>
#include <poinsot/geometry/friction_cone.h>
#include <poinsot/synthesis/mesh_surface.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace poinsot {

std::string_view surface_normals_name(Surface_normals normals) {
  return normals == Surface_normals::flat ? "flat" : "interpolated";
}

Area_sampler::Area_sampler(const Triangle_mesh& mesh, std::vector<std::uint32_t> triangles)
    : m_mesh(&mesh), m_triangles(std::move(triangles)) {
  const std::size_t count = m_triangles.empty() ? mesh.size() : m_triangles.size();
  m_cumulative.reserve(count);
  double total = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t t = m_triangles.empty() ? k : m_triangles[k];
    if (t >= mesh.size()) throw Error("area sampler: triangle " + std::to_string(t) + " is not in the mesh");
    total += 0.5 * triangle_normal(mesh, t).norm();
    m_cumulative.push_back(total);
  }
  if (!(total > 0.0) || !std::isfinite(total)) throw Error("the surface to sample has no triangle of positive area");
}

Surface_point Area_sampler::sample(Random& random) const {
  const double target = random.uniform() * m_cumulative.back();
  auto it = std::upper_bound(m_cumulative.begin(), m_cumulative.end(), target);
  if (it == m_cumulative.end()) --it;
  const std::size_t k = static_cast<std::size_t>(it - m_cumulative.begin());
  double u = random.uniform(), v = random.uniform();
  if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
  return {static_cast<std::uint32_t>(m_triangles.empty() ? k : m_triangles[k]), u, v};
}

Surface_point barycentric_in_triangle(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c,
                                      std::uint32_t triangle) {
  const Vector3 e1 = b - a, e2 = c - a, d = p - a;
  const double a11 = e1.dot(e1), a12 = e1.dot(e2), a22 = e2.dot(e2);
  const double b1 = e1.dot(d), b2 = e2.dot(d);
  const double det = a11 * a22 - a12 * a12;
  double u = 0.0, v = 0.0;
  if (det > 0.0) {
    u = (a22 * b1 - a12 * b2) / det;
    v = (a11 * b2 - a12 * b1) / det;
  }
  u = std::max(0.0, u);
  v = std::max(0.0, v);
  if (u + v > 1.0) {
    const double sum = u + v;
    u /= sum;
    v /= sum;
  }
  return {triangle, u, v};
}

namespace {

/// the outward unit normal of the sphere through `v` and its ring, when they lie on one.
std::optional<Vector3> ring_sphere_normal(const Vector3& v, const std::vector<Vector3>& ring) {
  if (ring.size() < 3) return std::nullopt;
  // |q_k - c'|^2 = |c'|^2 with q_k = p_k - v, c' = centre - v:  2 q_k . c' = |q_k|^2
  Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  double scale = 0.0;
  for (const Vector3& p : ring) {
    const Vector3 q = p - v;
    normal_matrix += 4.0 * q * q.transpose();
    right += 2.0 * q * q.squaredNorm();
    scale = std::max(scale, q.norm());
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(normal_matrix);
  const Eigen::Vector3d values = eigen.eigenvalues();
  if (!(values[0] > 1e-8 * values[2])) return std::nullopt;  // a flat ring: no unique sphere
  const Vector3 centre = normal_matrix.ldlt().solve(right);
  const double radius = centre.norm();
  if (!(radius > 0.0) || !std::isfinite(radius) || radius > 1e6 * scale) return std::nullopt;
  for (const Vector3& p : ring)
    if (std::abs((p - v - centre).norm() - radius) > 1e-6 * radius) return std::nullopt;
  return Vector3(-centre / radius);  // from the centre to v
}

}  // namespace

std::vector<Vector3> compute_vertex_normals(const Triangle_mesh& mesh) {
  const std::size_t n = mesh.vertices.size();
  std::vector<Vector3> area_weighted(n, Vector3::Zero());
  std::vector<std::vector<std::uint32_t>> neighbours(n);
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    const Vector3 normal = triangle_normal(mesh, t);
    const Mesh_triangle& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      area_weighted[tri[k]] += normal;
      neighbours[tri[k]].push_back(tri[(k + 1) % 3]);
      neighbours[tri[k]].push_back(tri[(k + 2) % 3]);
    }
  }
  std::vector<Vector3> normals(n, Vector3::Zero());
  std::vector<Vector3> ring;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::uint32_t>& around = neighbours[i];
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    const double length = area_weighted[i].norm();
    if (!(length > 0.0)) continue;
    const Vector3 mean = area_weighted[i] / length;
    ring.clear();
    for (std::uint32_t j : around) ring.push_back(mesh.vertices[j]);
    const std::optional<Vector3> radial = ring_sphere_normal(mesh.vertices[i], ring);
    // the sphere's radial direction, turned to the side the faces face
    normals[i] = radial ? (radial->dot(mean) >= 0.0 ? *radial : Vector3(-*radial)) : mean;
    std::vector<std::uint32_t>().swap(around);
  }
  return normals;
}

namespace {

std::vector<Surface_crease> find_creases(const Triangle_mesh& mesh) {
  struct Edge_use {
    std::uint32_t a, b, triangle;
  };
  std::vector<Edge_use> uses;
  uses.reserve(3 * mesh.size());
  for (std::uint32_t t = 0; t < mesh.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), t});
    }
  std::sort(uses.begin(), uses.end(), [](const Edge_use& x, const Edge_use& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.triangle < y.triangle;
  });
  const double one_degree = std::cos(std::numbers::pi / 180.0);
  std::vector<Surface_crease> creases;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    double angle = std::numbers::pi;
    if (j - i == 2) {
      const Vector3 n1 = triangle_normal(mesh, uses[i].triangle), n2 = triangle_normal(mesh, uses[i + 1].triangle);
      const double lengths = n1.norm() * n2.norm();
      if (lengths > 0.0) {
        const double cosine = std::clamp(n1.dot(n2) / lengths, -1.0, 1.0);
        angle = cosine >= one_degree ? 0.0 : std::acos(cosine);
      }
    }
    if (angle > 0.0) creases.push_back({mesh.vertices[uses[i].a], mesh.vertices[uses[i].b], angle});
    i = j;
  }
  return creases;
}

}  // namespace

Mesh_surface::Mesh_surface(const Triangle_mesh& mesh, Surface_normals normals)
    : m_mesh(&mesh), m_normals(normals), m_sampler(mesh) {
  m_diagonal = std::max(bounding_box(mesh).diagonal(), 1e-300);
  m_scene = std::make_unique<Ray_scene>(Ray_backend::embree);
  m_scene->add_mesh(mesh);
  m_scene->commit();
  if (normals == Surface_normals::interpolated) m_vertex_normals = compute_vertex_normals(mesh);
  m_creases = find_creases(mesh);
}

Mesh_surface::~Mesh_surface() = default;
Mesh_surface::Mesh_surface(Mesh_surface&&) noexcept = default;
Mesh_surface& Mesh_surface::operator=(Mesh_surface&&) noexcept = default;

Vector3 Mesh_surface::triangle_inward_normal(std::uint32_t triangle) const {
  const Vector3 normal = triangle_normal(*m_mesh, triangle);
  const double length = normal.norm();
  return length > 0.0 ? Vector3(-normal / length) : Vector3::Zero();
}

Vector3 Mesh_surface::inward_normal(const Surface_point& where) const {
  if (m_normals == Surface_normals::flat) return triangle_inward_normal(where.triangle);
  const Mesh_triangle& t = m_mesh->triangles[where.triangle];
  const Vector3 mixed = (1.0 - where.u - where.v) * m_vertex_normals[t[0]] + where.u * m_vertex_normals[t[1]] +
                        where.v * m_vertex_normals[t[2]];
  const double length = mixed.norm();
  // opposite vertex normals cancelling (a knife edge): the face's own normal
  return length > 1e-12 ? Vector3(-mixed / length) : triangle_inward_normal(where.triangle);
}

Surface_location Mesh_surface::at(const Surface_point& where) const {
  Surface_location location;
  location.where = where;
  location.where.u = std::clamp(where.u, 0.0, 1.0);
  location.where.v = std::clamp(where.v, 0.0, 1.0 - location.where.u);
  const auto [a, b, c] = m_mesh->corners(where.triangle);
  location.point = (1.0 - location.where.u - location.where.v) * a + location.where.u * b + location.where.v * c;
  location.normal = inward_normal(location.where);
  return location;
}

Surface_location Mesh_surface::sample(Random& random) const { return at(m_sampler.sample(random)); }

Surface_location Mesh_surface::closest(const Vector3& point, double max_distance,
                                       const Surface_location& fallback) const {
  const std::optional<Closest_point> found = m_scene->closest_point(point, max_distance);
  if (!found) return fallback;
  const auto [a, b, c] = m_mesh->corners(found->triangle);
  return at(barycentric_in_triangle(found->point, a, b, c, found->triangle));
}

Surface_location Mesh_surface::step(const Surface_location& from, double length, Random& random) const {
  Vector3 normal = triangle_inward_normal(from.where.triangle);
  if (normal.isZero()) normal = from.normal;
  const std::array<Vector3, 2> frame = tangent_frame(normal);
  const double angle = 2.0 * std::numbers::pi * random.uniform();
  const Vector3 direction = std::cos(angle) * frame[0] + std::sin(angle) * frame[1];
  const Vector3 target = from.point + length * direction;
  // the start point is `length` away, so the nearest surface point is within that radius
  const Surface_location reached = closest(target, length * (1.0 + 1e-9) + 1e-12 * m_diagonal, from);
  // Past a convex edge the target's nearest point is the edge itself: the rest of the step
  // turns around the edge (half along the step, half inward), so that it reaches the next
  // face instead of sticking to the edge.
  const double rest = (target - reached.point).norm();
  const bool on_edge = reached.where.u <= 0.0 || reached.where.v <= 0.0 || reached.where.u + reached.where.v >= 1.0;
  if (!on_edge || !(rest > 1e-9 * length)) return reached;
  const Vector3 turned = (direction + normal).normalized();
  return closest(reached.point + rest * turned, rest * (1.0 + 1e-9) + 1e-12 * m_diagonal, reached);
}

}  // namespace poinsot
