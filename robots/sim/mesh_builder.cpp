#include "robots/sim/mesh_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace omtscan {

// ---- Affine3 ------------------------------------------------------------------------------------

Affine3 Affine3::translate(Vec3 t) {
  Affine3 a;
  a.translation = t;
  return a;
}

Affine3 Affine3::scale(Vec3 s) {
  Affine3 a;
  a.linear = {s.x, 0, 0, 0, s.y, 0, 0, 0, s.z};
  return a;
}

Affine3 Affine3::rotate_z(double yaw) {
  Affine3 a;
  const double c = std::cos(yaw), s = std::sin(yaw);
  a.linear = {c, -s, 0, s, c, 0, 0, 0, 1};
  return a;
}

Affine3 Affine3::rotation_quaternion(double w, double x, double y, double z) {
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  Affine3 a;
  if (!(n > 0) || !std::isfinite(n)) return a;
  w /= n;
  x /= n;
  y /= n;
  z /= n;
  a.linear = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
              2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
              2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
  return a;
}

Affine3 Affine3::rotation_rpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Affine3 a;
  a.linear = {cy * cp,
              cy * sp * sr - sy * cr,
              cy * sp * cr + sy * sr,
              sy * cp,
              sy * sp * sr + cy * cr,
              sy * sp * cr - cy * sr,
              -sp,
              cp * sr,
              cp * cr};
  return a;
}

Affine3 Affine3::pose(Vec3 t, double roll, double pitch, double yaw) {
  Affine3 a = rotation_rpy(roll, pitch, yaw);
  a.translation = t;
  return a;
}

Vec3 Affine3::apply_linear(Vec3 v) const {
  const auto& m = linear;
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
          m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

Vec3 Affine3::apply(Vec3 p) const {
  return apply_linear(p) + translation;
}

Affine3 Affine3::operator*(const Affine3& o) const {
  Affine3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += linear[3 * i + k] * o.linear[3 * k + j];
      r.linear[3 * i + j] = s;
    }
  r.translation = apply(o.translation);
  return r;
}

double Affine3::determinant() const {
  const auto& m = linear;
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
         m[2] * (m[3] * m[7] - m[4] * m[6]);
}

// ---- primitives ---------------------------------------------------------------------------------

namespace {

std::uint32_t add_vertex(TriangleMesh& mesh, Vec3 p) {
  mesh.vertices.push_back(p);
  return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

void add_triangle(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                  SurfaceLabel label) {
  mesh.triangles.push_back({a, b, c});
  mesh.labels.push_back(label);
}

// A planar grid of nu x nv quads over the parallelogram origin + s*u + t*v, s,t in [0,1], facing
// along u x v. Vertices are transformed by xf; winding is flipped when xf mirrors.
void append_grid(TriangleMesh& mesh, Vec3 origin, Vec3 u, Vec3 v, int nu, int nv,
                 SurfaceLabel label, const Affine3& xf) {
  const bool flip = xf.determinant() < 0;
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      mesh.vertices.push_back(
          xf.apply(origin + u * (static_cast<double>(i) / nu) + v * (static_cast<double>(j) / nv)));
    }
  auto id = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (flip) {
        add_triangle(mesh, a, c, b, label);
        add_triangle(mesh, a, d, c, label);
      } else {
        add_triangle(mesh, a, b, c, label);
        add_triangle(mesh, a, c, d, label);
      }
    }
}

int subdivisions(double length, double max_edge) {
  if (!(max_edge > 0)) return 1;
  return std::clamp(static_cast<int>(std::ceil(length / max_edge - 1e-9)), 1, 1000);
}

void check_positive(double v, const char* what) {
  if (!(v > 0) || !std::isfinite(v))
    throw InvalidArgument(std::string(what) + " must be positive and finite");
}

}  // namespace

void append_box(TriangleMesh& mesh, Vec3 lo, Vec3 hi, SurfaceLabel label, const Affine3& xf,
                const BoxOptions& options) {
  if (!(hi.x >= lo.x && hi.y >= lo.y && hi.z >= lo.z)) throw InvalidArgument("append_box: hi < lo");
  const Vec3 d = hi - lo;
  const double e = options.max_edge_m;
  const int nx = subdivisions(d.x, e), ny = subdivisions(d.y, e), nz = subdivisions(d.z, e);
  const Vec3 ex{d.x, 0, 0}, ey{0, d.y, 0}, ez{0, 0, d.z};
  const std::uint8_t f = options.faces;
  // Each face as origin + span vectors ordered so that u x v points outwards.
  if (f & kFaceMinX) append_grid(mesh, lo, ez, ey, nz, ny, label, xf);
  if (f & kFaceMaxX) append_grid(mesh, lo + ex, ey, ez, ny, nz, label, xf);
  if (f & kFaceMinY) append_grid(mesh, lo, ex, ez, nx, nz, label, xf);
  if (f & kFaceMaxY) append_grid(mesh, lo + ey, ez, ex, nz, nx, label, xf);
  if (f & kFaceMinZ) append_grid(mesh, lo, ey, ex, ny, nx, label, xf);
  if (f & kFaceMaxZ) append_grid(mesh, lo + ez, ex, ey, nx, ny, label, xf);
}

void append_cylinder(TriangleMesh& mesh, double radius, double length, SurfaceLabel label,
                     const Affine3& xf, int segments) {
  check_positive(radius, "cylinder radius");
  check_positive(length, "cylinder length");
  segments = std::max(segments, 3);
  const bool flip = xf.determinant() < 0;
  const double h = length / 2;
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int i = 0; i < segments; ++i) {
    const double a = kTwoPi * i / segments;
    const double x = radius * std::cos(a), y = radius * std::sin(a);
    mesh.vertices.push_back(xf.apply({x, y, -h}));
    mesh.vertices.push_back(xf.apply({x, y, h}));
  }
  const std::uint32_t bottom = add_vertex(mesh, xf.apply({0, 0, -h}));
  const std::uint32_t top = add_vertex(mesh, xf.apply({0, 0, h}));
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (flip) std::swap(b, c);
    add_triangle(mesh, a, b, c, label);
  };
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const std::uint32_t b0 = base + 2 * i, t0 = b0 + 1, b1 = base + 2 * j, t1 = b1 + 1;
    tri(b0, b1, t1);
    tri(b0, t1, t0);
    tri(bottom, b1, b0);
    tri(top, t0, t1);
  }
}

void append_sphere(TriangleMesh& mesh, double radius, SurfaceLabel label, const Affine3& xf,
                   int rings, int segments) {
  check_positive(radius, "sphere radius");
  rings = std::max(rings, 2);
  segments = std::max(segments, 3);
  const bool flip = xf.determinant() < 0;
  const std::uint32_t south = add_vertex(mesh, xf.apply({0, 0, -radius}));
  const auto ring0 = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int r = 1; r < rings; ++r) {
    const double phi = -kPi / 2 + kPi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double th = kTwoPi * s / segments;
      mesh.vertices.push_back(
          xf.apply({radius * std::cos(phi) * std::cos(th), radius * std::cos(phi) * std::sin(th),
                    radius * std::sin(phi)}));
    }
  }
  const std::uint32_t north = add_vertex(mesh, xf.apply({0, 0, radius}));
  auto id = [&](int r, int s) {
    return ring0 + static_cast<std::uint32_t>((r - 1) * segments + s % segments);
  };
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (flip) std::swap(b, c);
    add_triangle(mesh, a, b, c, label);
  };
  for (int s = 0; s < segments; ++s) {
    tri(south, id(1, s + 1), id(1, s));
    tri(north, id(rings - 1, s), id(rings - 1, s + 1));
    for (int r = 1; r < rings - 1; ++r) {
      tri(id(r, s), id(r, s + 1), id(r + 1, s + 1));
      tri(id(r, s), id(r + 1, s + 1), id(r + 1, s));
    }
  }
}

void append_plane(TriangleMesh& mesh, Vec3 normal, double sx, double sy, SurfaceLabel label,
                  const Affine3& xf) {
  check_positive(sx, "plane size x");
  check_positive(sy, "plane size y");
  const Vec3 n = normal.normalized();
  if (n.squared_norm() == 0) throw InvalidArgument("plane normal must be nonzero");
  // A tangent basis (u, v, n) right-handed; u follows x when the plane is horizontal.
  const Vec3 ref = std::abs(n.z) > 0.9 ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
  const Vec3 v = n.cross(ref).normalized();
  const Vec3 u = v.cross(n);
  const Vec3 uu = u * sx, vv = v * sy;
  append_grid(mesh, (uu + vv) * -0.5, uu, vv, 1, 1, label, xf);
}

void append_quad(TriangleMesh& mesh, Vec3 a, Vec3 b, Vec3 c, Vec3 d, SurfaceLabel label) {
  const std::uint32_t ia = add_vertex(mesh, a), ib = add_vertex(mesh, b), ic = add_vertex(mesh, c),
                      id = add_vertex(mesh, d);
  add_triangle(mesh, ia, ib, ic, label);
  add_triangle(mesh, ia, ic, id, label);
}

void append_horizontal_rect(TriangleMesh& mesh, double x0, double y0, double x1, double y1,
                            double z, bool facing_up, SurfaceLabel label) {
  if (facing_up) {
    append_quad(mesh, {x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}, label);
  } else {
    append_quad(mesh, {x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}, label);
  }
}

// ---- whole meshes -------------------------------------------------------------------------------

void append_mesh(TriangleMesh& dst, const TriangleMesh& src, const Affine3& xf) {
  const auto base = static_cast<std::uint32_t>(dst.vertices.size());
  const bool flip = xf.determinant() < 0;
  dst.vertices.reserve(dst.vertices.size() + src.vertices.size());
  for (const Vec3& p : src.vertices) dst.vertices.push_back(xf.apply(p));
  dst.triangles.reserve(dst.triangles.size() + src.triangles.size());
  for (const auto& t : src.triangles) {
    if (flip) {
      dst.triangles.push_back({base + t[0], base + t[2], base + t[1]});
    } else {
      dst.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
  }
  dst.labels.insert(dst.labels.end(), src.labels.begin(), src.labels.end());
  dst.labels.resize(dst.triangles.size(), SurfaceLabel::kUnknown);
}

void transform_mesh(TriangleMesh& mesh, const Affine3& xf) {
  for (Vec3& p : mesh.vertices) p = xf.apply(p);
  if (xf.determinant() < 0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

TriangleMesh merge_meshes(std::span<const TriangleMesh> parts) {
  TriangleMesh out;
  for (const auto& p : parts) append_mesh(out, p);
  return out;
}

Bounds3 mesh_bounds(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return {};
  constexpr double inf = std::numeric_limits<double>::infinity();
  Bounds3 b{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t) {
      const Vec3& p = mesh.vertices[i];
      b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), std::min(b.lo.z, p.z)};
      b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), std::max(b.hi.z, p.z)};
    }
  return b;
}

Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  const Vec3& a = mesh.vertices[tri[0]];
  return (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a).normalized();
}

double triangle_area(const TriangleMesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  const Vec3& a = mesh.vertices[tri[0]];
  return 0.5 * (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a).norm();
}

double total_area(const TriangleMesh& mesh) {
  double s = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) s += triangle_area(mesh, t);
  return s;
}

std::array<double, 6> area_by_label(const TriangleMesh& mesh) {
  std::array<double, 6> out{};
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto l =
        static_cast<std::size_t>(t < mesh.labels.size() ? mesh.labels[t] : SurfaceLabel::kUnknown);
    if (l < out.size()) out[l] += triangle_area(mesh, t);
  }
  return out;
}

const char* label_name(SurfaceLabel label) {
  switch (label) {
    case SurfaceLabel::kUnknown:
      return "unknown";
    case SurfaceLabel::kWall:
      return "wall";
    case SurfaceLabel::kFloor:
      return "floor";
    case SurfaceLabel::kCeiling:
      return "ceiling";
    case SurfaceLabel::kFurniture:
      return "furniture";
    case SurfaceLabel::kDoor:
      return "door";
  }
  return "unknown";
}

void label_by_orientation(TriangleMesh& mesh, double floor_z) {
  mesh.labels.resize(mesh.triangles.size(), SurfaceLabel::kUnknown);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.labels[t] != SurfaceLabel::kUnknown) continue;
    const Vec3 n = triangle_normal(mesh, t);
    const auto& tri = mesh.triangles[t];
    const double z =
        (mesh.vertices[tri[0]].z + mesh.vertices[tri[1]].z + mesh.vertices[tri[2]].z) / 3;
    if (n.z > 0.9 && std::abs(z - floor_z) < 0.05) {
      mesh.labels[t] = SurfaceLabel::kFloor;
    } else if (n.z < -0.9 && z > floor_z + 1.8) {
      mesh.labels[t] = SurfaceLabel::kCeiling;
    } else if (std::abs(n.z) < 0.2) {
      mesh.labels[t] = SurfaceLabel::kWall;
    } else {
      mesh.labels[t] = SurfaceLabel::kFurniture;
    }
  }
}

void validate_mesh(const TriangleMesh& mesh) {
  if (mesh.labels.size() != mesh.triangles.size()) {
    throw InvalidArgument("mesh: " + std::to_string(mesh.labels.size()) + " labels for " +
                          std::to_string(mesh.triangles.size()) + " triangles");
  }
  const std::size_t n = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t i : mesh.triangles[t])
      if (i >= n) {
        throw InvalidArgument("mesh: triangle " + std::to_string(t) + " uses vertex " +
                              std::to_string(i) + " of " + std::to_string(n));
      }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.vertices[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw InvalidArgument("mesh: vertex " + std::to_string(i) + " is not finite");
    }
  }
}

}  // namespace omtscan
