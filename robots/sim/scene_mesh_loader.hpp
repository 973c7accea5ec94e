// Mesh files: OBJ and PLY (omtscan's own readers) and, through assimp, DAE (any case, e.g.
// ".DAE"), GLB/GLTF and STL. Node transforms are applied, units are the file's (COLLADA <unit> is
// honoured), and the up axis is chosen by the caller: COLLADA's declared up_axis is ignored, as
// Gazebo does, because real files (the Turtlebot3 arena) declare Y_UP while their nodes already
// place them z-up.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "robots/sim/scene.hpp"

namespace omtscan {

enum class UpAxis { kAuto, kY, kZ };

/// "auto", "y", "z"; throws UnknownNameError otherwise.
UpAxis parse_up_axis(std::string_view name);

struct MeshImportOptions {
  double scale = 1.0;           // uniform, applied after the up-axis rotation
  UpAxis up = UpAxis::kAuto;    // auto: glTF/GLB are y-up (their specification), others z-up
  std::string submesh;          // only the meshes (or nodes) with this name, when not empty
  bool center_submesh = false;  // move the chosen submesh's bounds centre to the origin
};

/// Extensions (lower case, no dot) the loader accepts.
const std::vector<std::string>& mesh_file_extensions();
bool is_mesh_file(const std::filesystem::path& path);

/// The triangles of a mesh file: labels kUnknown, except where the file carries omtscan's labels
/// (a PLY "label" face property, OBJ groups named after labels, as mesh_file_bytes writes them).
/// PLY and OBJ go through omtscan's own strict readers (ply_reader.hpp, obj_reader.hpp), the rest
/// through assimp. Throws InputError naming the file when it is missing, unreadable, of an
/// unsupported type, or has no triangles.
TriangleMesh import_mesh_file(const std::filesystem::path& path,
                              const MeshImportOptions& options = {});

/// The same from bytes in memory; `extension` (e.g. "ply", "obj") picks the format and `name`
/// is used in error messages. References to other files (materials) resolve to nothing.
TriangleMesh import_mesh_memory(std::span<const std::uint8_t> data, std::string_view extension,
                                const MeshImportOptions& options = {},
                                std::string_view name = "<memory>");

/// The floor height: the lowest height with a large up-facing horizontal area (at least 0.5 m^2
/// and 30% of the largest such area), area-weighted; nullopt when there is none.
std::optional<double> detect_floor_height(const TriangleMesh& mesh);

struct MeshSceneOptions {
  MeshImportOptions import;
  std::optional<double> floor_z;  // given, or detected (falling back to the lowest vertex)
};

/// A scene from a mesh file: floor found or given, unknown labels set by orientation.
/// Start points are left empty (load_scene chooses them).
Scene load_mesh_scene(const std::filesystem::path& path, const MeshSceneOptions& options = {});

/// A mesh as file bytes: "ply" is binary little-endian PLY with a per-face uchar "label"
/// (SurfaceLabel), "obj" is Wavefront OBJ with one group per label. Throws InvalidArgument for
/// another extension. (Writing the file atomically is the caller's job.)
std::string mesh_file_bytes(const TriangleMesh& mesh, std::string_view extension);

}  // namespace omtscan
