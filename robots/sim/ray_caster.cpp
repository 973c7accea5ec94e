#include "robots/sim/ray_caster.hpp"

#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <string>

#include "core/error.hpp"

namespace omtscan::sim {
namespace {

// Packets shorter than N are padded with inactive lanes (valid = 0).
constexpr int kActive = -1;
constexpr int kInactive = 0;

bool active(const Ray& r) {
  return r.max_distance >= 0.0;
}

float far_of(const Ray& r) {
  return std::isfinite(r.max_distance) ? static_cast<float>(r.max_distance)
                                       : std::numeric_limits<float>::infinity();
}

void set_ray(RTCRay& out, const Ray& r) {
  out.org_x = static_cast<float>(r.origin.x);
  out.org_y = static_cast<float>(r.origin.y);
  out.org_z = static_cast<float>(r.origin.z);
  out.dir_x = static_cast<float>(r.direction.x);
  out.dir_y = static_cast<float>(r.direction.y);
  out.dir_z = static_cast<float>(r.direction.z);
  out.tnear = 0.0f;
  out.tfar = far_of(r);
  out.time = 0.0f;
  out.mask = 0xFFFFFFFFu;
  out.id = 0;
  out.flags = 0;
}

template <int N, class Packet>
void fill_packet(Packet& p, std::array<int, N>& valid, std::span<const Ray> rays) {
  for (int i = 0; i < N; ++i) {
    const bool on = i < static_cast<int>(rays.size()) && active(rays[i]);
    valid[i] = on ? kActive : kInactive;
    const Ray r = on ? rays[i] : Ray{{0, 0, 0}, {1, 0, 0}, 0.0};
    p.ray.org_x[i] = static_cast<float>(r.origin.x);
    p.ray.org_y[i] = static_cast<float>(r.origin.y);
    p.ray.org_z[i] = static_cast<float>(r.origin.z);
    p.ray.dir_x[i] = static_cast<float>(r.direction.x);
    p.ray.dir_y[i] = static_cast<float>(r.direction.y);
    p.ray.dir_z[i] = static_cast<float>(r.direction.z);
    p.ray.tnear[i] = 0.0f;
    p.ray.tfar[i] = far_of(r);
    p.ray.time[i] = 0.0f;
    p.ray.mask[i] = 0xFFFFFFFFu;
    p.ray.id[i] = static_cast<unsigned>(i);
    p.ray.flags[i] = 0;
    p.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    p.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
  }
}

template <int N, class Packet>
void read_packet(const Packet& p, std::span<RayHit> hits) {
  for (int i = 0; i < N && i < static_cast<int>(hits.size()); ++i) {
    if (p.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID) {
      hits[i] = {static_cast<double>(p.ray.tfar[i]), p.hit.primID[i]};
    } else {
      hits[i] = {};
    }
  }
}

// ---- clipping a triangle to a height band and measuring its footprint in the plane ----------

struct Polygon {
  std::array<Vec3, 6> v{};
  int n = 0;
};

Polygon clip_z(const Polygon& in, double z, bool keep_above) {
  Polygon out;
  for (int i = 0; i < in.n; ++i) {
    const Vec3& a = in.v[i];
    const Vec3& b = in.v[(i + 1) % in.n];
    const double da = keep_above ? a.z - z : z - a.z;
    const double db = keep_above ? b.z - z : z - b.z;
    if (da >= 0.0) out.v[out.n++] = a;
    if ((da >= 0.0) != (db >= 0.0)) {
      const double t = da / (da - db);
      out.v[out.n++] = a + (b - a) * t;
    }
  }
  return out;
}

double segment_distance_2d(Point2 p, Point2 a, Point2 b) {
  const Point2 ab = b - a;
  const double len2 = ab.squared_norm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * t);
}

// Distance in the plane from p to a convex (possibly degenerate) polygon; 0 inside.
double polygon_distance_2d(Point2 p, const Polygon& poly) {
  std::array<Point2, 6> q{};
  for (int i = 0; i < poly.n; ++i) q[i] = {poly.v[i].x, poly.v[i].y};
  if (poly.n == 1) return distance(p, q[0]);
  double area2 = 0.0;
  for (int i = 0; i < poly.n; ++i) area2 += q[i].cross(q[(i + 1) % poly.n]);
  double best = std::numeric_limits<double>::infinity();
  bool inside = std::abs(area2) > 1e-14;
  for (int i = 0; i < poly.n; ++i) {
    const Point2 a = q[i], b = q[(i + 1) % poly.n];
    best = std::min(best, segment_distance_2d(p, a, b));
    if (inside && (b - a).cross(p - a) * area2 < 0.0) inside = false;
  }
  return inside ? 0.0 : best;
}

// Margin for Embree's culling in single precision: the query point and the vertices are rounded
// to float (relative 6e-8), so a sphere must be a few ulps of the coordinates larger.
double float_slack(const Vec3& p) {
  const double m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), 1.0});
  return 1e-6 * m;
}

}  // namespace

struct RayCaster::Impl {
  TriangleMesh mesh;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::mutex error_mutex;
  std::string first_error;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  static void on_error(void* self, RTCError code, const char* str) {
    auto* impl = static_cast<Impl*>(self);
    std::lock_guard lock(impl->error_mutex);
    if (impl->first_error.empty()) {
      impl->first_error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                          (str ? str : "(no message)");
    }
  }
  void check(const char* what) {
    std::lock_guard lock(error_mutex);
    if (!first_error.empty()) throw Error(std::string("RayCaster: ") + what + ": " + first_error);
  }

  Vec3 vertex(std::uint32_t tri, int k) const { return mesh.vertices[mesh.triangles[tri][k]]; }
};

RayCaster::RayCaster(const TriangleMesh& mesh, RayCasterOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!mesh.labels.empty() && mesh.labels.size() != mesh.triangles.size()) {
    throw InvalidArgument("RayCaster: mesh.labels has " + std::to_string(mesh.labels.size()) +
                          " entries for " + std::to_string(mesh.triangles.size()) + " triangles");
  }
  const auto nv = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (auto i : mesh.triangles[t]) {
      if (i >= nv) {
        throw InvalidArgument("RayCaster: mesh.triangles[" + std::to_string(t) +
                              "] refers to vertex " + std::to_string(i) + " of " +
                              std::to_string(nv));
      }
    }
  }
  for (std::size_t i = 0; i < nv; ++i) {
    const Vec3& v = mesh.vertices[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      throw InvalidArgument("RayCaster: mesh.vertices[" + std::to_string(i) + "] is not finite");
    }
  }
  impl_->mesh = mesh;

  impl_->device = rtcNewDevice("verbose=0");
  if (!impl_->device) throw Error("RayCaster: cannot create an Embree device");
  rtcSetDeviceErrorFunction(impl_->device, &Impl::on_error, impl_.get());
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, options.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  if (!mesh.triangles.empty()) {
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    impl_->check("allocating buffers");
    for (std::size_t i = 0; i < nv; ++i) {
      vb[3 * i + 0] = static_cast<float>(mesh.vertices[i].x);
      vb[3 * i + 1] = static_cast<float>(mesh.vertices[i].y);
      vb[3 * i + 2] = static_cast<float>(mesh.vertices[i].z);
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) ib[3 * t + k] = mesh.triangles[t][k];
    }
    rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(impl_->scene, geom, 0);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  impl_->check("building the BVH");
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

std::size_t RayCaster::triangle_count() const {
  return impl_->mesh.triangles.size();
}
const TriangleMesh& RayCaster::mesh() const {
  return impl_->mesh;
}

RayHit RayCaster::cast(const Ray& ray) const {
  if (!active(ray)) return {};
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  set_ray(rh.ray, ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  return {static_cast<double>(rh.ray.tfar), rh.hit.primID};
}

void RayCaster::cast(std::span<const Ray> rays, std::span<RayHit> hits, RayQueryMode mode) const {
  if (hits.size() != rays.size()) {
    throw InvalidArgument("RayCaster::cast: hits.size() must equal rays.size()");
  }
  // A whole image or sweep in chunks on every core (each ray is cast alone or in the same
  // packets as in one pass: the same hits); a few rays in one go.
  constexpr std::size_t kChunk = 1024;  // a multiple of every packet and stream chunk size
  if (rays.size() < 2 * kChunk) {
    cast_chunk(rays, hits, mode);
    return;
  }
  const std::size_t chunks = (rays.size() + kChunk - 1) / kChunk;
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    const std::size_t i = c * kChunk, m = std::min(kChunk, rays.size() - i);
    cast_chunk(rays.subspan(i, m), hits.subspan(i, m), mode);
  });
}

void RayCaster::cast_chunk(std::span<const Ray> rays, std::span<RayHit> hits,
                           RayQueryMode mode) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const std::size_t n = rays.size();
  switch (mode) {
    case RayQueryMode::kSingle:
      for (std::size_t i = 0; i < n; ++i) hits[i] = cast(rays[i]);
      break;
    case RayQueryMode::kPacket4:
      for (std::size_t i = 0; i < n; i += 4) {
        RTCRayHit4 p;
        alignas(16) std::array<int, 4> valid{};
        const std::size_t m = std::min<std::size_t>(4, n - i);
        fill_packet<4>(p, valid, rays.subspan(i, m));
        rtcIntersect4(valid.data(), impl_->scene, &ctx, &p);
        read_packet<4>(p, hits.subspan(i, m));
      }
      break;
    case RayQueryMode::kPacket8:
      for (std::size_t i = 0; i < n; i += 8) {
        RTCRayHit8 p;
        alignas(32) std::array<int, 8> valid{};
        const std::size_t m = std::min<std::size_t>(8, n - i);
        fill_packet<8>(p, valid, rays.subspan(i, m));
        rtcIntersect8(valid.data(), impl_->scene, &ctx, &p);
        read_packet<8>(p, hits.subspan(i, m));
      }
      break;
    case RayQueryMode::kPacket16:
      for (std::size_t i = 0; i < n; i += 16) {
        RTCRayHit16 p;
        alignas(64) std::array<int, 16> valid{};
        const std::size_t m = std::min<std::size_t>(16, n - i);
        fill_packet<16>(p, valid, rays.subspan(i, m));
        rtcIntersect16(valid.data(), impl_->scene, &ctx, &p);
        read_packet<16>(p, hits.subspan(i, m));
      }
      break;
    case RayQueryMode::kStream: {
      constexpr std::size_t kChunk = 256;
      std::array<RTCRayHit, kChunk> buf;
      for (std::size_t i = 0; i < n; i += kChunk) {
        const std::size_t m = std::min(kChunk, n - i);
        for (std::size_t k = 0; k < m; ++k) {
          const Ray& r = rays[i + k];
          set_ray(buf[k].ray, active(r) ? r : Ray{{0, 0, 0}, {1, 0, 0}, 0.0});
          if (!active(r)) buf[k].ray.tfar = -1.0f;  // Embree skips rays with tnear > tfar
          buf[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
          buf[k].hit.primID = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect1M(impl_->scene, &ctx, buf.data(), static_cast<unsigned>(m), sizeof(RTCRayHit));
        for (std::size_t k = 0; k < m; ++k) {
          hits[i + k] = buf[k].hit.geomID != RTC_INVALID_GEOMETRY_ID
                            ? RayHit{static_cast<double>(buf[k].ray.tfar), buf[k].hit.primID}
                            : RayHit{};
        }
      }
      break;
    }
  }
}

bool RayCaster::visible(const Vec3& a, const Vec3& b) const {
  const Vec3 d = b - a;
  const double len = d.norm();
  if (len < 2e-4) return true;
  const double margin = 1e-4 / len;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  set_ray(r, Ray{a, d, 1.0 - margin});
  r.tnear = static_cast<float>(margin);
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar >= 0.0f;  // Embree sets tfar = -inf on occlusion
}

// ---- point queries ---------------------------------------------------------------------------

std::optional<SurfacePoint> RayCaster::nearest(const Vec3& p, double max_distance) const {
  if (impl_->mesh.triangles.empty()) return std::nullopt;
  struct Data {
    const Impl* impl;
    Vec3 p;
    double slack;
    SurfacePoint best;
  } data{impl_.get(), p, float_slack(p), {}};
  data.best.distance = max_distance;
  RTCPointQuery q;
  q.x = static_cast<float>(p.x);
  q.y = static_cast<float>(p.y);
  q.z = static_cast<float>(p.z);
  q.time = 0.0f;
  q.radius = std::isfinite(max_distance) ? static_cast<float>(max_distance + data.slack)
                                         : std::numeric_limits<float>::infinity();
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  auto callback = [](RTCPointQueryFunctionArguments* args) -> bool {
    auto* d = static_cast<Data*>(args->userPtr);
    const std::uint32_t t = args->primID;
    const Vec3 c = closest_point_on_triangle(d->p, d->impl->vertex(t, 0), d->impl->vertex(t, 1),
                                             d->impl->vertex(t, 2));
    const double dist = (c - d->p).norm();
    if (dist < d->best.distance || (d->best.triangle == kNoTriangle && dist <= d->best.distance)) {
      d->best = {c, dist, t};
      // Shrink the search sphere, with slack for Embree's single-precision query point and
      // bounds.
      const auto r = static_cast<float>(dist + d->slack);
      if (r < args->query->radius) {
        args->query->radius = r;
        return true;
      }
    }
    return false;
  };
  rtcPointQuery(impl_->scene, &q, &ctx, callback, &data);
  if (data.best.triangle == kNoTriangle) return std::nullopt;
  return data.best;
}

double RayCaster::horizontal_clearance(Point2 centre, double z_lo, double z_hi,
                                       double max_distance) const {
  if (!(z_hi >= z_lo)) throw InvalidArgument("RayCaster::horizontal_clearance: z_hi < z_lo");
  if (!(max_distance > 0.0) || !std::isfinite(max_distance)) {
    throw InvalidArgument("RayCaster::horizontal_clearance: max_distance must be finite and > 0");
  }
  if (impl_->mesh.triangles.empty()) return max_distance;
  struct Data {
    const Impl* impl;
    Point2 c;
    double z_lo, z_hi, half_h;
    double slack;
    double best;
  } data{impl_.get(),
         centre,
         z_lo,
         z_hi,
         0.5 * (z_hi - z_lo),
         float_slack({centre.x, centre.y, 0.5 * (z_lo + z_hi)}),
         max_distance};
  // A footprint within horizontal distance d of c lies within sqrt(d^2 + (h/2)^2) of the band's
  // middle point, so that sphere bounds the search (shrunk as closer footprints turn up).
  RTCPointQuery q;
  q.x = static_cast<float>(centre.x);
  q.y = static_cast<float>(centre.y);
  q.z = static_cast<float>(0.5 * (z_lo + z_hi));
  q.time = 0.0f;
  q.radius = static_cast<float>(std::hypot(max_distance, data.half_h) + data.slack);
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  auto callback = [](RTCPointQueryFunctionArguments* args) -> bool {
    auto* d = static_cast<Data*>(args->userPtr);
    if (d->best <= 0.0) return false;
    const std::uint32_t t = args->primID;
    Polygon poly;
    poly.n = 3;
    for (int k = 0; k < 3; ++k) poly.v[k] = d->impl->vertex(t, k);
    poly = clip_z(poly, d->z_lo, true);
    if (poly.n == 0) return false;
    poly = clip_z(poly, d->z_hi, false);
    if (poly.n == 0) return false;
    const double dist = polygon_distance_2d(d->c, poly);
    if (dist < d->best) {
      d->best = dist;
      const auto r = static_cast<float>(std::hypot(dist, d->half_h) + d->slack);
      if (r < args->query->radius) {
        args->query->radius = r;
        return true;
      }
    }
    return false;
  };
  rtcPointQuery(impl_->scene, &q, &ctx, callback, &data);
  return data.best;
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    return den != 0.0 ? a + ab * (d1 / den) : a;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    return den != 0.0 ? a + ac * (d2 / den) : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den != 0.0 ? b + (c - b) * ((d4 - d3) / den) : b;
  }
  const double sum = va + vb + vc;
  if (sum == 0.0) return a;  // degenerate triangle
  const double v = vb / sum, w = vc / sum;
  return a + ab * v + ac * w;
}

}  // namespace omtscan::sim
