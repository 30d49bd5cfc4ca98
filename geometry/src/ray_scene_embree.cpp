/// Embree 3 backend of Ray_scene. Facts about Debian's Embree 3.13.5 this file relies on
/// (measured, see issue 5): ray masks are compiled in, so every ray carries mask 0xFFFFFFFF;
/// the robust scene flag is needed for rays aimed at vertices; a shared vertex buffer needs
/// one float of padding after the last vertex; tracing threads run with flush-to-zero and
/// denormals-are-zero (set and restored around each call).

#include "ray_scene_backend.h"

#include <embree3/rtcore.h>
#include <xmmintrin.h>

#include <poinsot/geometry/error.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace poinsot::detail {
namespace {

thread_local std::string t_embree_error;

void embree_error_callback(void*, RTCError code, const char* message) {
  t_embree_error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : "");
}

void throw_pending_embree_error() {
  if (t_embree_error.empty()) return;
  std::string message = std::move(t_embree_error);
  t_embree_error.clear();
  throw std::runtime_error(message);
}

RTCDevice shared_device() {
  static RTCDevice device = [] {
    RTCDevice created = rtcNewDevice(nullptr);
    if (!created) throw std::runtime_error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(created, embree_error_callback, nullptr);
    return created;
  }();
  return device;
}

/// Sets flush-to-zero and denormals-are-zero for its lifetime (Embree's requirement for
/// tracing threads), restoring the caller's floating-point mode afterwards.
class Flush_denormals_guard {
 public:
  Flush_denormals_guard() : m_saved(_mm_getcsr()) { _mm_setcsr(m_saved | 0x8040u); }
  ~Flush_denormals_guard() { _mm_setcsr(m_saved); }
  Flush_denormals_guard(const Flush_denormals_guard&) = delete;
  Flush_denormals_guard& operator=(const Flush_denormals_guard&) = delete;

 private:
  unsigned int m_saved;
};

constexpr unsigned all_mask_bits = 0xFFFFFFFFu;

float to_float_far(double t) {
  if (t >= static_cast<double>(std::numeric_limits<float>::max())) return std::numeric_limits<float>::infinity();
  return static_cast<float>(t);
}

void fill_ray(const Ray& ray, RTCRay& out) {
  out.org_x = static_cast<float>(ray.origin.x());
  out.org_y = static_cast<float>(ray.origin.y());
  out.org_z = static_cast<float>(ray.origin.z());
  out.dir_x = static_cast<float>(ray.direction.x());
  out.dir_y = static_cast<float>(ray.direction.y());
  out.dir_z = static_cast<float>(ray.direction.z());
  out.tnear = static_cast<float>(ray.t_near);
  out.tfar = to_float_far(ray.t_far);
  out.time = 0.0f;
  out.mask = all_mask_bits;
  out.id = 0;
  out.flags = 0;
}

class Embree_engine final : public Ray_backend_engine {
 public:
  ~Embree_engine() override {
    if (m_scene) rtcReleaseScene(m_scene);
  }

  void build(const std::vector<Triangle_mesh>& meshes) override {
    m_meshes = &meshes;
    RTCDevice device = shared_device();
    m_scene = rtcNewScene(device);
    throw_pending_embree_error();
    rtcSetSceneFlags(m_scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(m_scene, RTC_BUILD_QUALITY_MEDIUM);
    m_vertices.resize(meshes.size());
    for (std::size_t id = 0; id < meshes.size(); ++id) {
      const Triangle_mesh& mesh = meshes[id];
      std::vector<float>& vertices = m_vertices[id];
      vertices.resize(3 * mesh.vertices.size() + 1, 0.0f);  // one float of padding (16-byte loads)
      for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
        m_magnitude = std::max(m_magnitude, mesh.vertices[i].cwiseAbs().maxCoeff());
      }
      RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices.data(), 0,
                                 3 * sizeof(float), mesh.vertices.size());
      rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.triangles.data(), 0,
                                 sizeof(Mesh_triangle), mesh.triangles.size());
      rtcCommitGeometry(geometry);
      rtcAttachGeometryByID(m_scene, geometry, static_cast<unsigned>(id));
      rtcReleaseGeometry(geometry);
      throw_pending_embree_error();
    }
    Flush_denormals_guard guard;
    rtcCommitScene(m_scene);
    throw_pending_embree_error();
  }

  std::optional<Ray_hit> first_hit(const Ray& ray) const override {
    Flush_denormals_guard guard;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit ray_hit;
    fill_ray(ray, ray_hit.ray);
    ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    ray_hit.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_scene, &context, &ray_hit);
    if (ray_hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return make_hit(ray, ray_hit.ray.tfar, ray_hit.hit.Ng_x, ray_hit.hit.Ng_y, ray_hit.hit.Ng_z, ray_hit.hit.geomID,
                    ray_hit.hit.primID, ray_hit.hit.u, ray_hit.hit.v);
  }

  void first_hits(std::span<const Ray> rays, std::span<std::optional<Ray_hit>> hits) const override {
    Flush_denormals_guard guard;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (std::size_t begin = 0; begin < rays.size(); begin += 8) {
      const std::size_t count = std::min<std::size_t>(8, rays.size() - begin);
      alignas(32) int valid[8];
      alignas(32) RTCRayHit8 packet;
      for (std::size_t lane = 0; lane < 8; ++lane) {
        valid[lane] = lane < count ? -1 : 0;
        RTCRay single;
        fill_ray(rays[begin + (lane < count ? lane : 0)], single);
        packet.ray.org_x[lane] = single.org_x;
        packet.ray.org_y[lane] = single.org_y;
        packet.ray.org_z[lane] = single.org_z;
        packet.ray.dir_x[lane] = single.dir_x;
        packet.ray.dir_y[lane] = single.dir_y;
        packet.ray.dir_z[lane] = single.dir_z;
        packet.ray.tnear[lane] = single.tnear;
        packet.ray.tfar[lane] = single.tfar;
        packet.ray.time[lane] = 0.0f;
        packet.ray.mask[lane] = all_mask_bits;
        packet.ray.id[lane] = static_cast<unsigned>(lane);
        packet.ray.flags[lane] = 0;
        packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect8(valid, m_scene, &context, &packet);
      for (std::size_t lane = 0; lane < count; ++lane) {
        if (packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) {
          hits[begin + lane].reset();
          continue;
        }
        hits[begin + lane] = make_hit(rays[begin + lane], packet.ray.tfar[lane], packet.hit.Ng_x[lane],
                                      packet.hit.Ng_y[lane], packet.hit.Ng_z[lane], packet.hit.geomID[lane],
                                      packet.hit.primID[lane], packet.hit.u[lane], packet.hit.v[lane]);
      }
    }
  }

  bool occluded(const Ray& ray) const override {
    Flush_denormals_guard guard;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay single;
    fill_ray(ray, single);
    rtcOccluded1(m_scene, &context, &single);
    return single.tfar == -std::numeric_limits<float>::infinity();
  }

  std::optional<Closest_point> closest_point(const Vector3& point, double max_distance) const override {
    struct Search {
      const std::vector<Triangle_mesh>* meshes;
      Vector3 point;
      std::optional<Closest_point> best;
    } search{m_meshes, point, std::nullopt};
    // a radius that surely contains the scene when no bound is given (the largest
    // coordinate, found at build)
    const double radius =
        std::isfinite(max_distance) ? max_distance : 4.0 * std::max(m_magnitude, point.cwiseAbs().maxCoeff()) + 1.0;
    Flush_denormals_guard guard;
    alignas(16) RTCPointQuery query;
    query.x = static_cast<float>(point.x());
    query.y = static_cast<float>(point.y());
    query.z = static_cast<float>(point.z());
    query.time = 0.0f;
    query.radius = std::nextafter(static_cast<float>(radius), std::numeric_limits<float>::infinity());
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    auto callback = [](RTCPointQueryFunctionArguments* args) -> bool {
      Search& s = *static_cast<Search*>(args->userPtr);
      const Triangle_mesh& mesh = (*s.meshes)[args->geomID];
      const auto [a, b, c] = mesh.corners(args->primID);
      const Vector3 q = closest_point_on_triangle(s.point, a, b, c);
      const double distance = (q - s.point).norm();
      if (s.best && distance >= s.best->distance) return false;
      if (distance > args->query->radius) return false;
      s.best = Closest_point{q, distance, args->geomID, args->primID};
      args->query->radius = std::nextafter(static_cast<float>(distance), std::numeric_limits<float>::infinity());
      return true;
    };
    rtcPointQuery(m_scene, &query, &context, callback, &search);
    if (search.best && search.best->distance > max_distance) return std::nullopt;
    return search.best;
  }

  void raw_first_hit_distances(std::span<const Ray> rays, std::span<double> t) const override {
    Flush_denormals_guard guard;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      RTCRayHit ray_hit;
      fill_ray(rays[i], ray_hit.ray);
      ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(m_scene, &context, &ray_hit);
      t[i] = ray_hit.hit.geomID == RTC_INVALID_GEOMETRY_ID ? std::numeric_limits<double>::infinity()
                                                          : static_cast<double>(ray_hit.ray.tfar);
    }
  }

 private:
  static Ray_hit make_hit(const Ray& ray, float t, float nx, float ny, float nz, unsigned geometry, unsigned triangle,
                          float u, float v) {
    Ray_hit hit;
    hit.t = t;
    hit.point = ray.origin + hit.t * ray.direction;
    // Embree's Ng is (v1 - v0) x (v2 - v0): the normal of the vertex order
    Vector3 normal(nx, ny, nz);
    const double length = normal.norm();
    hit.normal = length > 0.0 ? Vector3(normal / length) : normal;
    hit.geometry = geometry;
    hit.triangle = triangle;
    hit.u = u;
    hit.v = v;
    return hit;
  }

  const std::vector<Triangle_mesh>* m_meshes = nullptr;
  double m_magnitude = 0.0;  ///< the largest absolute vertex coordinate of the scene
  std::vector<std::vector<float>> m_vertices;
  RTCScene m_scene = nullptr;
};

}  // namespace

std::unique_ptr<Ray_backend_engine> make_embree_engine() { return std::make_unique<Embree_engine>(); }

}  // namespace poinsot::detail
