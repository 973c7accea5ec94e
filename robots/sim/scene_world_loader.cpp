#include "robots/sim/scene_world_loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <ignition/math/Pose3.hh>
#include <map>
#include <mutex>
#include <sdf/Box.hh>
#include <sdf/Capsule.hh>
#include <sdf/Collision.hh>
#include <sdf/Console.hh>
#include <sdf/Cylinder.hh>
#include <sdf/Element.hh>
#include <sdf/Ellipsoid.hh>
#include <sdf/Error.hh>
#include <sdf/Geometry.hh>
#include <sdf/Link.hh>
#include <sdf/Mesh.hh>
#include <sdf/Model.hh>
#include <sdf/Param.hh>
#include <sdf/ParserConfig.hh>
#include <sdf/Plane.hh>
#include <sdf/Root.hh>
#include <sdf/SDFImpl.hh>
#include <sdf/SemanticPose.hh>
#include <sdf/Sphere.hh>
#include <sdf/Visual.hh>
#include <sdf/World.hh>
#include <sdf/parser.hh>
#include <set>

#include "core/error.hpp"
#include "core/file_text.hpp"
#include "core/log.hpp"
#include "core/text.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_mesh_loader.hpp"

namespace omtscan {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxModelDepth = 64;

bool is_remote(std::string_view uri) {
  return starts_with_ci(uri, "http://") || starts_with_ci(uri, "https://");
}

Affine3 to_affine(const ignition::math::Pose3d& p) {
  Affine3 a = Affine3::rotation_quaternion(p.Rot().W(), p.Rot().X(), p.Rot().Y(), p.Rot().Z());
  a.translation = {p.Pos().X(), p.Pos().Y(), p.Pos().Z()};
  return a;
}

// The pose in its default parent frame (model in parent model / world, link in model, visual in
// link); the raw pose when the frame graph cannot resolve it (then relative_to is ignored).
Affine3 pose_of(const sdf::SemanticPose& sp, const ignition::math::Pose3d& raw) {
  ignition::math::Pose3d p;
  if (sp.Resolve(p).empty()) return to_affine(p);
  return to_affine(raw);
}

// Collects warnings, merging repeats ("... (x3)"), and logs them once at the end.
class Warnings {
 public:
  void add(std::string msg) {
    if (counts_[msg]++ == 0) order_.push_back(std::move(msg));
  }
  void flush(WorldLoadReport& report) {
    for (const auto& m : order_) {
      const int n = counts_[m];
      std::string line = n > 1 ? fmt::format("{} (x{})", m, n) : m;
      log::warn("{}", line);
      report.warnings.push_back(std::move(line));
    }
    order_.clear();
    counts_.clear();
  }

 private:
  std::map<std::string, int> counts_;
  std::vector<std::string> order_;
};

struct Resolved {
  fs::path path;
  bool case_mismatch = false;
};

// root / rel, matching each missing component case-insensitively (first match in sorted order).
std::optional<Resolved> resolve_ci(const fs::path& root, const fs::path& rel) {
  std::error_code ec;
  fs::path cur = root;
  bool mismatch = false;
  for (const fs::path& part : rel) {
    const std::string s = part.string();
    if (s.empty() || s == "." || s == "/") continue;
    if (s == "..") {
      cur = cur.parent_path();
      continue;
    }
    const fs::path exact = cur / part;
    if (fs::exists(exact, ec)) {
      cur = exact;
      continue;
    }
    if (!fs::is_directory(cur, ec)) return std::nullopt;
    const std::string want = to_lower(s);
    std::optional<fs::path> hit;
    for (fs::directory_iterator it(cur, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path candidate = it->path();
      if (to_lower(candidate.filename().string()) == want && (!hit || candidate < *hit))
        hit = candidate;
    }
    if (!hit) return std::nullopt;
    cur = *hit;
    mismatch = true;
  }
  if (!fs::exists(cur, ec)) return std::nullopt;
  return Resolved{cur, mismatch};
}

struct PlaneItem {
  Affine3 xf;
  Vec3 normal;
  double sx = 0, sy = 0;
};

struct ModelGeometry {
  std::string name;
  TriangleMesh mesh;
  std::vector<PlaneItem> planes;
  bool empty() const { return mesh.empty() && planes.empty(); }
};

class WorldReader {
 public:
  WorldReader(fs::path world_dir, const WorldLoadOptions& options, WorldLoadReport& report)
      : world_dir_(std::move(world_dir)), options_(options), report_(report) {
    for (const auto& p : options.model_paths) model_roots_.push_back(p);
    model_roots_.push_back(world_dir_ / "models");
    model_roots_.push_back(world_dir_.parent_path() / "models");
    model_roots_.push_back(world_dir_);
    model_roots_.push_back(world_dir_.parent_path());
    if (options.use_environment_paths) {
      for (const char* var : {"GAZEBO_MODEL_PATH", "GZ_SIM_RESOURCE_PATH", "SDF_PATH"}) {
        const char* v = std::getenv(var);
        if (!v) continue;
        std::string s(v);
        std::size_t start = 0;
        while (start <= s.size()) {
          const std::size_t end = std::min(s.find(':', start), s.size());
          if (end > start) model_roots_.emplace_back(s.substr(start, end - start));
          start = end + 1;
        }
      }
    }
  }

  Warnings& warnings() { return warn_; }

  std::optional<Resolved> resolve(const std::string& raw, const fs::path& referrer_dir) {
    const std::string uri(trim(raw));
    if (uri.empty() || is_remote(uri)) return std::nullopt;
    std::optional<Resolved> r;
    if (starts_with_ci(uri, "model://")) {
      const fs::path rest = fs::path(uri.substr(8)).relative_path();
      for (const auto& root : model_roots_)
        if ((r = resolve_ci(root, rest))) break;
    } else {
      const bool file_scheme = starts_with_ci(uri, "file://");
      if (!file_scheme && uri.find("://") != std::string::npos) return std::nullopt;
      const fs::path p(file_scheme ? uri.substr(7) : uri);
      if (p.is_absolute()) {
        r = resolve_ci(p.root_path(), p.relative_path());
      } else {
        for (const fs::path& root : {referrer_dir, world_dir_, world_dir_.parent_path()})
          if (!root.empty() && (r = resolve_ci(root, p))) break;
      }
    }
    if (r && r->case_mismatch && case_reported_.insert(r->path.string()).second) {
      ++report_.case_mismatches;
      warn_.add(fmt::format("'{}' matched '{}' only ignoring case", uri, r->path.string()));
    }
    return r;
  }

  // For libsdformat's <include> lookups.
  std::string find_include(const std::string& uri) {
    if (is_remote(uri)) return "";
    const auto r = resolve(uri, world_dir_);
    return r ? r->path.string() : "";
  }

  void walk_model(const sdf::Model& m, const Affine3& parent, ModelGeometry& out, int depth) {
    if (depth > kMaxModelDepth) {
      warn_.add(fmt::format("model '{}': nesting deeper than {} levels ignored", m.Name(),
                            kMaxModelDepth));
      return;
    }
    const Affine3 mxf = parent * pose_of(m.SemanticPose(), m.RawPose());
    for (std::uint64_t i = 0; i < m.LinkCount(); ++i) {
      const sdf::Link* link = m.LinkByIndex(i);
      if (!link) continue;
      const Affine3 lxf = mxf * pose_of(link->SemanticPose(), link->RawPose());
      emit_link(*link, lxf, m.Name(), out);
    }
    for (std::uint64_t i = 0; i < m.ModelCount(); ++i)
      if (const sdf::Model* nested = m.ModelByIndex(i)) walk_model(*nested, mxf, out, depth + 1);
  }

 private:
  void emit_link(const sdf::Link& link, const Affine3& lxf, const std::string& model,
                 ModelGeometry& out) {
    const std::string where = fmt::format("model '{}' link '{}'", model, link.Name());
    auto emit_collisions = [&](const std::string& only) {
      for (std::uint64_t c = 0; c < link.CollisionCount(); ++c) {
        const sdf::Collision* col = link.CollisionByIndex(c);
        if (!col || (!only.empty() && col->Name() != only)) continue;
        bool missing = false;
        emit_geometry(col->Geom(), lxf * pose_of(col->SemanticPose(), col->RawPose()), where, out,
                      missing);
      }
    };
    if (options_.use_collision) {
      emit_collisions("");
      return;
    }
    std::vector<std::string> failed;
    for (std::uint64_t v = 0; v < link.VisualCount(); ++v) {
      const sdf::Visual* vis = link.VisualByIndex(v);
      if (!vis) continue;
      bool missing = false;
      emit_geometry(vis->Geom(), lxf * pose_of(vis->SemanticPose(), vis->RawPose()), where, out,
                    missing);
      if (missing) failed.push_back(vis->Name());
    }
    if (failed.empty()) return;
    if (failed.size() == link.VisualCount() && link.CollisionCount() > 0) {
      ++report_.collision_fallbacks;
      warn_.add(fmt::format("{}: visual mesh missing, using its collision geometry", where));
      emit_collisions("");
      return;
    }
    for (const std::string& name : failed) {
      std::string alt = name;
      if (const auto k = to_lower(alt).find("visual"); k != std::string::npos)
        alt.replace(k, 6, "collision");
      const std::string pick = link.CollisionNameExists(name)  ? name
                               : link.CollisionNameExists(alt) ? alt
                                                               : "";
      if (pick.empty()) {
        warn_.add(fmt::format("{}: visual '{}' has a missing mesh and no matching collision", where,
                              name));
        continue;
      }
      ++report_.collision_fallbacks;
      warn_.add(
          fmt::format("{}: visual '{}' mesh missing, using collision '{}'", where, name, pick));
      emit_collisions(pick);
    }
  }

  void emit_geometry(const sdf::Geometry* g, const Affine3& xf, const std::string& where,
                     ModelGeometry& out, bool& missing) {
    if (!g) return;
    try {
      switch (g->Type()) {
        case sdf::GeometryType::BOX: {
          const auto s = g->BoxShape()->Size();
          const Vec3 h{s.X() / 2, s.Y() / 2, s.Z() / 2};
          if (!(h.x > 0 && h.y > 0 && h.z > 0) || !std::isfinite(h.x + h.y + h.z)) {
            throw InvalidArgument("box size must be positive and finite");
          }
          append_box(out.mesh, h * -1.0, h, SurfaceLabel::kUnknown, xf);
          return;
        }
        case sdf::GeometryType::CYLINDER:
          append_cylinder(out.mesh, g->CylinderShape()->Radius(), g->CylinderShape()->Length(),
                          SurfaceLabel::kUnknown, xf);
          return;
        case sdf::GeometryType::SPHERE:
          append_sphere(out.mesh, g->SphereShape()->Radius(), SurfaceLabel::kUnknown, xf);
          return;
        case sdf::GeometryType::CAPSULE: {
          const double r = g->CapsuleShape()->Radius(), l = g->CapsuleShape()->Length();
          append_cylinder(out.mesh, r, l, SurfaceLabel::kUnknown, xf);
          append_sphere(out.mesh, r, SurfaceLabel::kUnknown,
                        xf * Affine3::translate({0, 0, l / 2}));
          append_sphere(out.mesh, r, SurfaceLabel::kUnknown,
                        xf * Affine3::translate({0, 0, -l / 2}));
          return;
        }
        case sdf::GeometryType::ELLIPSOID: {
          const auto r = g->EllipsoidShape()->Radii();
          if (!(r.X() > 0 && r.Y() > 0 && r.Z() > 0) || !std::isfinite(r.X() + r.Y() + r.Z())) {
            throw InvalidArgument("ellipsoid radii must be positive and finite");
          }
          append_sphere(out.mesh, 1.0, SurfaceLabel::kUnknown,
                        xf * Affine3::scale({r.X(), r.Y(), r.Z()}));
          return;
        }
        case sdf::GeometryType::PLANE: {
          const auto n = g->PlaneShape()->Normal();
          const auto s = g->PlaneShape()->Size();
          if (!(s.X() > 0 && s.Y() > 0) || !std::isfinite(s.X() + s.Y())) {
            throw InvalidArgument("plane size must be positive and finite");
          }
          out.planes.push_back({xf, {n.X(), n.Y(), n.Z()}, s.X(), s.Y()});
          return;
        }
        case sdf::GeometryType::MESH:
          emit_mesh(*g->MeshShape(), xf, where, out, missing);
          return;
        default:
          warn_.add(fmt::format("{}: unsupported geometry type {} skipped", where,
                                static_cast<int>(g->Type())));
          return;
      }
    } catch (const InvalidArgument& e) {
      warn_.add(fmt::format("{}: bad geometry skipped: {}", where, e.what()));
    }
  }

  void emit_mesh(const sdf::Mesh& m, const Affine3& xf, const std::string& where,
                 ModelGeometry& out, bool& missing) {
    const std::string uri(trim(m.Uri()));
    if (is_remote(uri)) {
      warn_.add(fmt::format("{}: remote mesh '{}' skipped", where, uri));
      missing = true;
      return;
    }
    const fs::path referrer =
        m.FilePath().empty() ? world_dir_ : fs::path(m.FilePath()).parent_path();
    const auto r = resolve(uri, referrer);
    if (!r) {
      ++report_.missing_meshes;
      warn_.add(fmt::format("{}: mesh '{}' not found", where, uri));
      missing = true;
      return;
    }
    const std::string key =
        r->path.string() + "|" + m.Submesh() + "|" + (m.CenterSubmesh() ? "c" : "");
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      MeshImportOptions io;
      io.submesh = m.Submesh();
      io.center_submesh = m.CenterSubmesh();
      std::optional<TriangleMesh> loaded;
      try {
        loaded = import_mesh_file(r->path, io);
      } catch (const InputError& e) {
        warn_.add(fmt::format("{}: {}", where, e.what()));
      }
      it = cache_.emplace(key, std::move(loaded)).first;
    }
    if (!it->second) {
      ++report_.missing_meshes;
      missing = true;
      return;
    }
    const auto s = m.Scale();
    if (!(std::isfinite(s.X()) && std::isfinite(s.Y()) && std::isfinite(s.Z())) ||
        s.X() * s.Y() * s.Z() == 0) {
      warn_.add(fmt::format("{}: mesh '{}' has a degenerate scale, skipped", where, uri));
      return;
    }
    append_mesh(out.mesh, *it->second, xf * Affine3::scale({s.X(), s.Y(), s.Z()}));
  }

  fs::path world_dir_;
  const WorldLoadOptions& options_;
  WorldLoadReport& report_;
  std::vector<fs::path> model_roots_;
  Warnings warn_;
  std::map<std::string, std::optional<TriangleMesh>> cache_;
  std::set<std::string> case_reported_;
};

Vec3 center_of(const ModelGeometry& g) {
  if (!g.mesh.empty()) {
    const Bounds3 b = mesh_bounds(g.mesh);
    return (b.lo + b.hi) * 0.5;
  }
  return g.planes.front().xf.translation;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Drops models far outside the bulk: beyond max(k * 1.4826 * MAD, d_min) from the median on any
// axis.
void drop_outliers(std::vector<ModelGeometry>& items, const WorldLoadOptions& o, Warnings& warn,
                   WorldLoadReport& report) {
  if (items.size() < 4) return;
  std::vector<Vec3> c;
  for (const auto& g : items) c.push_back(center_of(g));
  double med[3], lim[3];
  for (int a = 0; a < 3; ++a) {
    std::vector<double> v, dev;
    for (const Vec3& p : c) v.push_back(a == 0 ? p.x : a == 1 ? p.y : p.z);
    med[a] = median(v);
    for (double x : v) dev.push_back(std::abs(x - med[a]));
    lim[a] = std::max(o.outlier_mad_factor * 1.4826 * median(dev), o.outlier_min_distance_m);
  }
  std::vector<ModelGeometry> kept;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Vec3& p = c[i];
    const double d[3] = {std::abs(p.x - med[0]), std::abs(p.y - med[1]), std::abs(p.z - med[2])};
    if (d[0] > lim[0] || d[1] > lim[1] || d[2] > lim[2] || !std::isfinite(d[0] + d[1] + d[2])) {
      ++report.dropped_models;
      warn.add(fmt::format(
          "model '{}' at ({:.1f}, {:.1f}, {:.1f}) is far outside the scene (median "
          "({:.1f}, {:.1f}, {:.1f}), limits {:.1f} / {:.1f} / {:.1f} m): dropped",
          items[i].name, p.x, p.y, p.z, med[0], med[1], med[2], lim[0], lim[1], lim[2]));
      continue;
    }
    kept.push_back(std::move(items[i]));
  }
  items = std::move(kept);
}

// Planes larger than the rest of the scene (ground planes) are cut to its footprint + 1 m.
void emit_planes(const std::vector<ModelGeometry>& items, TriangleMesh& mesh, Warnings& warn) {
  const bool have_bulk = !mesh.empty();
  const Bounds3 bulk = mesh_bounds(mesh);
  for (const auto& g : items)
    for (const PlaneItem& p : g.planes) {
      const Vec3 n = p.xf.apply_linear(p.normal).normalized();
      const Vec3 c = p.xf.translation;
      const double bulk_area = (bulk.hi.x - bulk.lo.x + 2) * (bulk.hi.y - bulk.lo.y + 2);
      if (have_bulk && std::abs(n.z) > 0.99 && p.sx * p.sy > bulk_area) {
        const double x0 = std::max(c.x - p.sx / 2, bulk.lo.x - 1),
                     x1 = std::min(c.x + p.sx / 2, bulk.hi.x + 1);
        const double y0 = std::max(c.y - p.sy / 2, bulk.lo.y - 1),
                     y1 = std::min(c.y + p.sy / 2, bulk.hi.y + 1);
        if (x1 > x0 && y1 > y0)
          append_horizontal_rect(mesh, x0, y0, x1, y1, c.z, n.z > 0, SurfaceLabel::kUnknown);
        continue;
      }
      if (p.sx > 1000 || p.sy > 1000) {
        warn.add(
            fmt::format("model '{}': plane of {} x {} m skipped (too large)", g.name, p.sx, p.sy));
        continue;
      }
      append_plane(mesh, p.normal, p.sx, p.sy, SurfaceLabel::kUnknown, p.xf);
    }
}

std::string error_where(const sdf::Error& e) {
  std::string s = e.FilePath() ? *e.FilePath() : "";
  if (e.LineNumber()) s += fmt::format(":{}", *e.LineNumber());
  return s;
}

std::string uri_in_message(const std::string& msg) {
  const auto a = msg.find("uri[");
  if (a == std::string::npos) return "";
  const auto b = msg.find(']', a);
  return b == std::string::npos ? msg.substr(a + 4) : msg.substr(a + 4, b - a - 4);
}

// libsdformat's console and parser config are process-wide; one load at a time.
std::mutex& sdf_mutex() {
  static std::mutex m;
  return m;
}

// What is wrong with a text that cannot be an SDF document, before libsdformat sees it: it says
// "Unable to read file" of an empty or truncated file and hands a non-SDF root to its URDF parser,
// which prints to stderr. "" when the text may be SDF.
std::string sdf_text_problem(std::string_view t) {
  if (t.starts_with("\xEF\xBB\xBF")) t.remove_prefix(3);
  const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  const auto skip_ws = [&] {
    while (!t.empty() && ws(t.front())) t.remove_prefix(1);
  };
  skip_ws();
  if (t.empty()) return "empty: no SDF document";
  if (t.front() != '<') return "not XML: the text does not start with '<'";
  // Prolog: declarations, comments, a doctype.
  while (t.starts_with("<?") || t.starts_with("<!")) {
    const std::string_view end = t.starts_with("<?") ? "?>" : t.starts_with("<!--") ? "-->" : ">";
    const auto e = t.find(end);
    if (e == std::string_view::npos) return "truncated XML: the prolog does not end";
    t.remove_prefix(e + end.size());
    skip_ws();
  }
  if (t.empty()) return "no root element: not an SDF document";
  if (t.front() != '<') return "not XML: text before the root element";
  std::size_t n = 1;
  while (n < t.size() && !ws(t[n]) && t[n] != '>' && t[n] != '/') ++n;
  const std::string_view root = t.substr(1, n - 1);
  if (root != "sdf")
    return fmt::format("not an SDF document: the root element is <{}>, expected <sdf>",
                       root.substr(0, 40));
  while (!t.empty() && ws(t.back())) t.remove_suffix(1);
  const bool self_closed = t.ends_with("/>") && t.find('>') == t.size() - 1;
  if (!self_closed && (!t.ends_with(">") || t.rfind("</sdf") == std::string_view::npos))
    return "truncated or not well-formed XML: no closing </sdf>";
  return {};
}

// libsdformat builds its description of the format (the embedded spec, about 40 ms of XML parsing)
// for every document it reads. It is the same every time: it is built once, and each document gets
// a root element that shares its element descriptions (reading clones a description only where
// the document uses it, and never changes one). Called under sdf_mutex().
sdf::SDFPtr fresh_document() {
  static const sdf::SDFPtr spec = [] {
    auto s = std::make_shared<sdf::SDF>();
    sdf::init(s);
    return s;
  }();
  const sdf::ElementPtr& proto = spec->Root();
  auto root = std::make_shared<sdf::Element>();
  root->SetName(proto->GetName());
  root->SetRequired(proto->GetRequired());
  root->SetCopyChildren(proto->GetCopyChildren());
  for (const sdf::ParamPtr& a : proto->GetAttributes())
    root->AddAttribute(a->GetKey(), a->GetTypeName(), a->GetDefaultAsString(), a->GetRequired(),
                       a->GetDescription());
  for (std::size_t i = 0; i < proto->GetElementDescriptionCount(); ++i)
    root->AddElementDescription(proto->GetElementDescription(static_cast<unsigned>(i)));
  auto doc = std::make_shared<sdf::SDF>();
  doc->Root(root);
  return doc;
}

// What Root::Load(file) and Root::LoadSdfString do, on a copy of the cached description.
sdf::Errors read_document(sdf::Root& root, const sdf::ParserConfig& config,
                          const std::function<bool(sdf::SDFPtr, sdf::Errors&)>& read,
                          const std::string& what) {
  sdf::Errors errors;
  const sdf::SDFPtr doc = fresh_document();
  if (!read(doc, errors)) {
    errors.push_back({sdf::ErrorCode::FILE_READ, "Unable to read " + what});
    return errors;
  }
  const sdf::Errors more = root.Load(doc, config);
  errors.insert(errors.end(), more.begin(), more.end());
  return errors;
}

Scene load_impl(const std::function<sdf::Errors(sdf::Root&, const sdf::ParserConfig&)>& load,
                const fs::path& base_dir, const std::string& name, const WorldLoadOptions& options,
                WorldLoadReport* report_out) {
  WorldLoadReport local;
  WorldLoadReport& report = report_out ? *report_out : local;
  report = {};
  WorldReader reader(base_dir, options, report);
  Warnings& warn = reader.warnings();

  sdf::Root root;
  sdf::Errors errors;
  {
    std::lock_guard lock(sdf_mutex());
    sdf::Console::Instance()->SetQuiet(true);
    sdf::ParserConfig config;
    config.SetFindCallback([&](const std::string& uri) { return reader.find_include(uri); });
    try {
      errors = load(root, config);
    } catch (const std::exception& e) {  // libsdformat's own assertions and parse exceptions
      throw InputError({name}, std::string("cannot read SDF: ") + e.what());
    }
  }
  const sdf::World* world = root.WorldCount() > 0 ? root.WorldByIndex(0) : nullptr;
  const sdf::Model* top_model = root.Model();
  if (!world && !top_model) {
    SourceLocation where{name};
    std::string what = "no <world> or <model> in the SDF";
    if (!errors.empty()) {
      if (errors.front().FilePath() && !errors.front().FilePath()->empty())
        where.file = *errors.front().FilePath();
      if (errors.front().LineNumber()) where.line = *errors.front().LineNumber();
      what = "cannot read SDF: " + std::string(trim(errors.front().Message()));
    }
    throw InputError(where, what);
  }
  for (const sdf::Error& e : errors) {
    const std::string msg(trim(e.Message()));
    if (e.Code() == sdf::ErrorCode::URI_LOOKUP) {
      const std::string uri = uri_in_message(msg);
      if (is_remote(uri)) {
        ++report.remote_includes;
        warn.add(fmt::format("remote include '{}' skipped ({})", uri, error_where(e)));
      } else {
        ++report.missing_models;
        warn.add(fmt::format("model '{}' not found, skipped ({})", uri.empty() ? msg : uri,
                             error_where(e)));
      }
      continue;
    }
    // The DOM exists, so libsdformat's summary "Failed to load a world." says nothing more.
    if (msg.starts_with("Failed to load a world")) continue;
    const std::string where = error_where(e);
    warn.add(where.empty() ? "sdformat: " + msg : fmt::format("sdformat: {} ({})", msg, where));
  }

  std::vector<ModelGeometry> items;
  auto take = [&](const sdf::Model& m) {
    ModelGeometry g;
    g.name = m.Name();
    reader.walk_model(m, Affine3::identity(), g, 0);
    if (g.empty()) return;
    bool finite = true;
    for (const Vec3& p : g.mesh.vertices)
      finite = finite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    for (const PlaneItem& p : g.planes)
      finite =
          finite && std::isfinite(p.xf.apply({0, 0, 0}).norm()) && std::isfinite(p.normal.norm());
    if (!finite) {
      warn.add(fmt::format("model '{}' has non-finite poses or sizes: skipped", g.name));
      return;
    }
    items.push_back(std::move(g));
  };
  if (world) {
    if (root.WorldCount() > 1)
      warn.add(fmt::format("{} worlds in the file; only the first is used", root.WorldCount()));
    for (std::uint64_t i = 0; i < world->ModelCount(); ++i)
      if (const sdf::Model* m = world->ModelByIndex(i)) take(*m);
  } else {
    take(*top_model);
  }
  drop_outliers(items, options, warn, report);
  report.models = static_cast<int>(items.size());

  Scene scene;
  scene.name = name;
  for (const auto& g : items) append_mesh(scene.mesh, g.mesh);
  emit_planes(items, scene.mesh, warn);
  warn.flush(report);
  if (scene.mesh.empty()) {
    throw InputError(
        {name}, fmt::format("no geometry to load ({} warnings{})", report.warnings.size(),
                            report.warnings.empty() ? "" : ", first: " + report.warnings.front()));
  }
  try {
    validate_mesh(scene.mesh);
  } catch (const InvalidArgument& e) {
    throw InputError({name}, e.what());
  }
  if (options.floor_z) {
    scene.floor_z = *options.floor_z;
  } else {
    // Gazebo's ground is z = 0; a floor model close to it gives the exact height.
    const auto f = detect_floor_height(scene.mesh);
    scene.floor_z = (f && std::abs(*f) <= 0.5) ? *f : 0.0;
  }
  label_by_orientation(scene.mesh, scene.floor_z);
  return scene;
}

}  // namespace

bool is_world_file(const fs::path& path) {
  const std::string e = to_lower(path.extension().string());
  return e == ".world" || e == ".sdf";
}

Scene load_world_scene(const fs::path& path, const WorldLoadOptions& options,
                       WorldLoadReport* report) {
  const std::string text = read_file_text(path, "world file");
  if (const std::string why = sdf_text_problem(text); !why.empty())
    throw InputError({path.string()}, "cannot read SDF: " + why);
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  return load_impl(
      [&](sdf::Root& r, const sdf::ParserConfig& c) {
        return read_document(
            r, c,
            [&](sdf::SDFPtr doc, sdf::Errors& e) { return sdf::readFile(abs.string(), c, doc, e); },
            "file " + abs.string());
      },
      abs.parent_path(), path.string(), options, report);
}

Scene load_world_string(std::string_view sdf, const fs::path& base_dir,
                        const WorldLoadOptions& options, WorldLoadReport* report,
                        std::string_view name) {
  const std::string text(sdf);
  if (const std::string why = sdf_text_problem(text); !why.empty())
    throw InputError({std::string(name)}, "cannot read SDF: " + why);
  return load_impl(
      [&](sdf::Root& r, const sdf::ParserConfig& c) {
        return read_document(
            r, c, [&](sdf::SDFPtr doc, sdf::Errors& e) { return sdf::readString(text, c, doc, e); },
            "SDF string");
      },
      base_dir, std::string(name), options, report);
}

}  // namespace omtscan
