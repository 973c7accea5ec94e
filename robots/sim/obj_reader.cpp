#include "robots/sim/obj_reader.hpp"

#include <fmt/format.h>

#include <charconv>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/text.hpp"

namespace omtscan {

namespace {

std::optional<SurfaceLabel> label_named(std::string_view s) {
  static constexpr std::pair<std::string_view, SurfaceLabel> kNames[] = {
      {"unknown", SurfaceLabel::kUnknown},     {"wall", SurfaceLabel::kWall},
      {"floor", SurfaceLabel::kFloor},         {"ceiling", SurfaceLabel::kCeiling},
      {"furniture", SurfaceLabel::kFurniture}, {"door", SurfaceLabel::kDoor}};
  for (const auto& [n, l] : kNames)
    if (n == s) return l;
  return std::nullopt;
}

}  // namespace

TriangleMesh read_obj(std::span<const std::uint8_t> data, std::string_view name,
                      std::string_view submesh) {
  const std::string file(name);
  const std::string_view text(reinterpret_cast<const char*>(data.data()), data.size());
  TriangleMesh mesh;
  struct Face {
    std::int64_t a, b, c;  // 0-based, checked once all vertices are known
    SurfaceLabel label;
    int line;
  };
  std::vector<Face> faces;
  SurfaceLabel label = SurfaceLabel::kUnknown;
  bool selected = submesh.empty();
  std::vector<std::int64_t> poly;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const auto tok = split_blanks(line);
    if (tok.empty()) continue;
    const SourceLocation where{file, line_no};
    if (tok[0] == "v") {
      if (tok.size() < 4 || tok.size() > 7) throw InputError(where, "expected 'v X Y Z'");
      double c[3];
      for (int k = 0; k < 3; ++k) {
        const std::string_view t = tok[static_cast<std::size_t>(k) + 1];
        const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), c[k]);
        if (ec != std::errc() || p != t.data() + t.size()) {
          throw InputError(where,
                           fmt::format("vertex coordinate '{}' is not a number", t.substr(0, 40)));
        }
      }
      mesh.vertices.push_back({c[0], c[1], c[2]});
    } else if (tok[0] == "f") {
      if (tok.size() < 4) throw InputError(where, "a face needs at least three vertices");
      poly.clear();
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view t = tok[k].substr(0, tok[k].find('/'));
        std::int64_t i = 0;
        const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), i);
        if (t.empty() || ec != std::errc() || p != t.data() + t.size() || i == 0) {
          throw InputError(
              where, fmt::format("face vertex '{}' is not a vertex index", tok[k].substr(0, 40)));
        }
        // Negative indices count back from the last vertex so far.
        const std::int64_t n = static_cast<std::int64_t>(mesh.vertices.size());
        const std::int64_t idx = i > 0 ? i - 1 : n + i;
        if (idx < 0)
          throw InputError(where, fmt::format("face vertex {} refers before the first vertex", i));
        poly.push_back(idx);
      }
      if (!selected) continue;
      for (std::size_t j = 1; j + 1 < poly.size(); ++j)
        faces.push_back({poly[0], poly[j], poly[j + 1], label, line_no});
    } else if (tok[0] == "g" || tok[0] == "o") {
      const std::string_view group = tok.size() > 1 ? tok[1] : std::string_view{};
      label = label_named(group).value_or(SurfaceLabel::kUnknown);
      if (!submesh.empty()) selected = group == submesh;
    }
    // Everything else (vt, vn, vp, usemtl, mtllib, s, l, p, curves) has no surface to keep.
  }
  const auto n = static_cast<std::int64_t>(mesh.vertices.size());
  mesh.triangles.reserve(faces.size());
  mesh.labels.reserve(faces.size());
  for (const Face& f : faces) {
    for (std::int64_t i : {f.a, f.b, f.c})
      if (i >= n)
        throw InputError({file, f.line}, fmt::format("face uses vertex {} of {}", i + 1, n));
    mesh.triangles.push_back({static_cast<std::uint32_t>(f.a), static_cast<std::uint32_t>(f.b),
                              static_cast<std::uint32_t>(f.c)});
    mesh.labels.push_back(f.label);
  }
  if (!submesh.empty() && mesh.triangles.empty()) {
    throw InputError({file}, "no faces under 'o' or 'g' named '" + std::string(submesh) + "'");
  }
  return mesh;
}

}  // namespace omtscan
