// PLY output of reconstructions (binary little-endian): the TSDF mesh (vertices with normals,
// triangles) and surface point clouds. The scanner returns the data; files are written here.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "core/vec3.hpp"
#include "scanner/mapping/tsdf.hpp"

namespace omtscan {

/// The bytes of a PLY file: float x y z nx ny nz per vertex, uchar-int faces.
std::string ply_bytes(const SurfaceMesh& mesh);
/// Points with normals and weight (property float quality).
std::string ply_bytes(std::span<const SurfacePoint> points);
/// Bare points.
std::string ply_bytes(std::span<const Vec3> points);

/// Write atomically (temp file + rename); throws Error on failure.
void write_ply(const std::filesystem::path& path, const SurfaceMesh& mesh);
void write_ply(const std::filesystem::path& path, std::span<const SurfacePoint> points);
void write_ply(const std::filesystem::path& path, std::span<const Vec3> points);

}  // namespace omtscan
