#include "robots/sim/scene_mesh_loader.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>

#include "core/error.hpp"
#include "core/param.hpp"
#include "core/text.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/obj_reader.hpp"
#include "robots/sim/ply_reader.hpp"

namespace omtscan {

namespace {

constexpr int kMaxNodeDepth = 256;

std::string extension_of(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  if (!e.empty() && e[0] == '.') e.erase(0, 1);
  return to_lower(e);
}

Affine3 to_affine(const aiMatrix4x4& m) {
  Affine3 a;
  a.linear = {m.a1, m.a2, m.a3, m.b1, m.b2, m.b3, m.c1, m.c2, m.c3};
  a.translation = {m.a4, m.b4, m.c4};
  return a;
}

unsigned import_flags() {
  return aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
         aiProcess_ValidateDataStructure;
}

void configure(Assimp::Importer& imp) {
  // Gazebo ignores COLLADA's up_axis; so do we (the caller picks the up axis).
  imp.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Points and lines carry no surface.
  imp.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
}

struct Collector {
  const aiScene* scene;
  const std::string& submesh;
  TriangleMesh out;
  bool matched_any = false;

  void mesh(const aiMesh* m, const Affine3& xf) {
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      out.vertices.push_back(xf.apply({p.x, p.y, p.z}));
    }
    const bool flip = xf.determinant() < 0;
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::array<std::uint32_t, 3> t{base + face.mIndices[0], base + face.mIndices[1],
                                     base + face.mIndices[2]};
      if (face.mIndices[0] >= m->mNumVertices || face.mIndices[1] >= m->mNumVertices ||
          face.mIndices[2] >= m->mNumVertices) {
        continue;
      }
      if (flip) std::swap(t[1], t[2]);
      out.triangles.push_back(t);
    }
  }

  void node(const aiNode* n, const Affine3& parent, int depth, bool selected) {
    if (depth > kMaxNodeDepth) return;
    const Affine3 xf = parent * to_affine(n->mTransformation);
    const bool node_selected = selected || (!submesh.empty() && submesh == n->mName.C_Str());
    for (unsigned i = 0; i < n->mNumMeshes; ++i) {
      if (n->mMeshes[i] >= scene->mNumMeshes) continue;
      const aiMesh* m = scene->mMeshes[n->mMeshes[i]];
      const bool take = submesh.empty() || node_selected || submesh == m->mName.C_Str();
      if (!take) continue;
      matched_any = true;
      mesh(m, xf);
    }
    for (unsigned c = 0; c < n->mNumChildren; ++c)
      node(n->mChildren[c], xf, depth + 1, node_selected);
  }
};

// Up axis, scale and sanity checks, the same for every format.
TriangleMesh finish(TriangleMesh mesh, std::string_view ext, const MeshImportOptions& o,
                    const std::string& name) {
  const bool y_up =
      o.up == UpAxis::kY || (o.up == UpAxis::kAuto && (ext == "gltf" || ext == "glb"));
  Affine3 xf = Affine3::scale({o.scale, o.scale, o.scale});
  if (y_up) {
    Affine3 r;
    r.linear = {1, 0, 0, 0, 0, -1, 0, 1, 0};  // (x, y, z) -> (x, -z, y)
    xf = xf * r;
  }
  transform_mesh(mesh, xf);
  mesh.labels.resize(mesh.triangles.size(), SurfaceLabel::kUnknown);
  // Non-finite corners are an error: they would poison every later stage.
  std::size_t bad = 0;
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t) {
      const Vec3& p = mesh.vertices[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        ++bad;
        break;
      }
    }
  if (bad > 0)
    throw InputError({name}, fmt::format("{} triangles have non-finite coordinates", bad));
  if (mesh.triangles.empty()) throw InputError({name}, "mesh has no triangles");
  return mesh;
}

void check_scale(const MeshImportOptions& o) {
  if (!(o.scale > 0) || !std::isfinite(o.scale))
    throw InvalidArgument("mesh import: scale must be positive");
}

TriangleMesh convert(const aiScene* scene, std::string_view ext, const MeshImportOptions& o,
                     const std::string& name) {
  Collector c{scene, o.submesh, {}, false};
  if (scene->mRootNode) c.node(scene->mRootNode, Affine3::identity(), 0, false);
  if (!o.submesh.empty() && !c.matched_any) {
    throw InputError({name}, "submesh '" + o.submesh + "' not found in the mesh");
  }
  TriangleMesh mesh = std::move(c.out);
  if (!o.submesh.empty() && o.center_submesh && !mesh.empty()) {
    const Bounds3 b = mesh_bounds(mesh);
    transform_mesh(mesh, Affine3::translate((b.lo + b.hi) * -0.5));
  }
  mesh.labels.assign(mesh.triangles.size(), SurfaceLabel::kUnknown);
  return finish(std::move(mesh), ext, o, name);
}

// PLY and OBJ go through omtscan's own strict readers (assimp 5.2 hangs or crashes on some
// malformed files of both); the rest through assimp.
bool own_reader(std::string_view ext) {
  return ext == "ply" || ext == "obj";
}

TriangleMesh read_own(std::span<const std::uint8_t> data, std::string_view ext,
                      const MeshImportOptions& o, const std::string& name) {
  TriangleMesh mesh;
  if (ext == "ply") {
    if (!o.submesh.empty())
      throw InputError({name}, "PLY files have no submeshes ('" + o.submesh + "' asked for)");
    mesh = read_ply(data, name);
  } else {
    mesh = read_obj(data, name, o.submesh);
    if (!o.submesh.empty() && o.center_submesh && !mesh.empty()) {
      const Bounds3 b = mesh_bounds(mesh);
      transform_mesh(mesh, Affine3::translate((b.lo + b.hi) * -0.5));
    }
  }
  return finish(std::move(mesh), ext, o, name);
}

void check_extension(const std::string& ext, const std::string& name) {
  const auto& ok = mesh_file_extensions();
  if (std::find(ok.begin(), ok.end(), ext) == ok.end()) {
    throw InputError({name}, "unsupported mesh type '" + ext + "'; supported: " + join_names(ok));
  }
}

}  // namespace

UpAxis parse_up_axis(std::string_view name) {
  if (name == "auto") return UpAxis::kAuto;
  if (name == "y") return UpAxis::kY;
  if (name == "z") return UpAxis::kZ;
  throw UnknownNameError("unknown up axis '" + std::string(name) + "'; valid: auto, y, z");
}

const std::vector<std::string>& mesh_file_extensions() {
  static const std::vector<std::string> k{"dae", "glb", "gltf", "obj", "ply", "stl"};
  return k;
}

bool is_mesh_file(const std::filesystem::path& path) {
  const std::string e = extension_of(path);
  const auto& ok = mesh_file_extensions();
  return std::find(ok.begin(), ok.end(), e) != ok.end();
}

TriangleMesh import_mesh_file(const std::filesystem::path& path, const MeshImportOptions& options) {
  const std::string name = path.string();
  const std::string ext = extension_of(path);
  check_extension(ext, name);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError({name}, "is a directory, not a mesh file");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError({name}, "mesh file not found");
  check_scale(options);
  if (own_reader(ext)) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError({name}, "cannot read mesh file");
    return read_own(bytes, ext, options, name);
  }
  Assimp::Importer imp;
  configure(imp);
  const aiScene* scene = imp.ReadFile(name, import_flags());
  if (!scene) throw InputError({name}, std::string("cannot read mesh: ") + imp.GetErrorString());
  return convert(scene, ext, options, name);
}

TriangleMesh import_mesh_memory(std::span<const std::uint8_t> data, std::string_view extension,
                                const MeshImportOptions& options, std::string_view name) {
  const std::string ext = to_lower(extension);
  check_extension(ext, std::string(name));
  if (data.empty()) throw InputError({std::string(name)}, "mesh data is empty");
  check_scale(options);
  if (own_reader(ext)) return read_own(data, ext, options, std::string(name));
  Assimp::Importer imp;
  configure(imp);
  const aiScene* scene =
      imp.ReadFileFromMemory(data.data(), data.size(), import_flags(), ext.c_str());
  if (!scene)
    throw InputError({std::string(name)}, std::string("cannot read mesh: ") + imp.GetErrorString());
  return convert(scene, ext, options, std::string(name));
}

std::optional<double> detect_floor_height(const TriangleMesh& mesh) {
  constexpr double kBin = 0.02;
  std::map<long long, std::pair<double, double>> bins;  // bin -> (area, area * z)
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (triangle_normal(mesh, t).z < 0.95) continue;
    const auto& tri = mesh.triangles[t];
    const double z =
        (mesh.vertices[tri[0]].z + mesh.vertices[tri[1]].z + mesh.vertices[tri[2]].z) / 3;
    const double a = triangle_area(mesh, t);
    auto& b = bins[static_cast<long long>(std::floor(z / kBin))];
    b.first += a;
    b.second += a * z;
  }
  if (bins.empty()) return std::nullopt;
  // Sum each bin with its neighbours so a slightly uneven floor counts as one.
  auto window = [&](long long k) {
    std::pair<double, double> s{0, 0};
    for (long long j = k - 1; j <= k + 1; ++j)
      if (auto it = bins.find(j); it != bins.end()) {
        s.first += it->second.first;
        s.second += it->second.second;
      }
    return s;
  };
  double largest = 0;
  for (const auto& [k, _] : bins) largest = std::max(largest, window(k).first);
  const double need = std::max(0.5, 0.3 * largest);
  for (const auto& [k, _] : bins) {
    const auto s = window(k);
    if (s.first >= need) return s.second / s.first;
  }
  return std::nullopt;
}

Scene load_mesh_scene(const std::filesystem::path& path, const MeshSceneOptions& options) {
  Scene s;
  s.name = path.string();
  s.mesh = import_mesh_file(path, options.import);
  if (options.floor_z) {
    s.floor_z = *options.floor_z;
  } else if (const auto f = detect_floor_height(s.mesh)) {
    s.floor_z = *f;
  } else {
    s.floor_z = mesh_bounds(s.mesh).lo.z;
  }
  label_by_orientation(s.mesh, s.floor_z);
  return s;
}

std::string mesh_file_bytes(const TriangleMesh& mesh, std::string_view extension) {
  const std::string ext = to_lower(extension);
  std::string out;
  if (ext == "ply") {
    out +=
        "ply\nformat binary_little_endian 1.0\ncomment omtscan scene mesh; label: 0 unknown 1 wall "
        "2 floor 3 ceiling 4 furniture 5 door\n";
    out += fmt::format("element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
                       mesh.vertices.size());
    out += fmt::format(
        "element face {}\nproperty list uchar uint vertex_indices\nproperty uchar "
        "label\nend_header\n",
        mesh.triangles.size());
    auto put_u32 = [&](std::uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
    };
    auto put_f32 = [&](double d) {
      const float f = static_cast<float>(d);
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      put_u32(u);
    };
    for (const Vec3& p : mesh.vertices) {
      put_f32(p.x);
      put_f32(p.y);
      put_f32(p.z);
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      out.push_back(3);
      for (std::uint32_t i : mesh.triangles[t]) put_u32(i);
      out.push_back(
          static_cast<char>(t < mesh.labels.size() ? mesh.labels[t] : SurfaceLabel::kUnknown));
    }
    return out;
  }
  if (ext == "obj") {
    out += "# omtscan scene mesh: one group per surface label\n";
    for (const Vec3& p : mesh.vertices)
      out += fmt::format("v {:.9g} {:.9g} {:.9g}\n", p.x, p.y, p.z);
    for (int l = 0; l <= static_cast<int>(SurfaceLabel::kDoor); ++l) {
      bool header = false;
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto label = t < mesh.labels.size() ? mesh.labels[t] : SurfaceLabel::kUnknown;
        if (static_cast<int>(label) != l) continue;
        if (!header) {
          out += fmt::format("g {}\n", label_name(label));
          header = true;
        }
        const auto& tri = mesh.triangles[t];
        out += fmt::format("f {} {} {}\n", tri[0] + 1, tri[1] + 1, tri[2] + 1);
      }
    }
    return out;
  }
  throw InvalidArgument("mesh export: unsupported type '" + ext + "'; supported: obj, ply");
}

}  // namespace omtscan
