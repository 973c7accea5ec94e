#include "run/ply_writer.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstdint>
#include <cstring>

#include "io/atomic_file.hpp"

namespace omtscan {

namespace {

static_assert(std::endian::native == std::endian::little,
              "PLY writer assumes a little-endian host");

template <class T>
void put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

void put3(std::string& s, const Vec3& v) {
  put(s, static_cast<float>(v.x));
  put(s, static_cast<float>(v.y));
  put(s, static_cast<float>(v.z));
}

std::string header(std::size_t vertices, bool normals, bool quality, std::size_t faces) {
  std::string h = fmt::format(
      "ply\nformat binary_little_endian 1.0\ncomment omtscan reconstruction\n"
      "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
      vertices);
  if (normals) h += "property float nx\nproperty float ny\nproperty float nz\n";
  if (quality) h += "property float quality\n";
  if (faces) h += fmt::format("element face {}\nproperty list uchar int vertex_indices\n", faces);
  return h + "end_header\n";
}

}  // namespace

std::string ply_bytes(const SurfaceMesh& mesh) {
  const bool normals = mesh.normals.size() == mesh.vertices.size();
  std::string s = header(mesh.vertices.size(), normals, false, mesh.triangles.size());
  s.reserve(s.size() + mesh.vertices.size() * 24 + mesh.triangles.size() * 13);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    put3(s, mesh.vertices[i]);
    if (normals) put3(s, mesh.normals[i]);
  }
  for (const auto& t : mesh.triangles) {
    put(s, std::uint8_t{3});
    for (std::uint32_t v : t) put(s, static_cast<std::int32_t>(v));
  }
  return s;
}

std::string ply_bytes(std::span<const SurfacePoint> points) {
  std::string s = header(points.size(), true, true, 0);
  s.reserve(s.size() + points.size() * 28);
  for (const SurfacePoint& p : points) {
    put3(s, p.position);
    put3(s, p.normal);
    put(s, p.weight);
  }
  return s;
}

std::string ply_bytes(std::span<const Vec3> points) {
  std::string s = header(points.size(), false, false, 0);
  s.reserve(s.size() + points.size() * 12);
  for (const Vec3& p : points) put3(s, p);
  return s;
}

void write_ply(const std::filesystem::path& path, const SurfaceMesh& mesh) {
  write_file_atomic(path, ply_bytes(mesh));
}
void write_ply(const std::filesystem::path& path, std::span<const SurfacePoint> points) {
  write_file_atomic(path, ply_bytes(points));
}
void write_ply(const std::filesystem::path& path, std::span<const Vec3> points) {
  write_file_atomic(path, ply_bytes(points));
}

}  // namespace omtscan
