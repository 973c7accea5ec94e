#include "robots/sim/scene_procedural.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "robots/sim/mesh_builder.hpp"
#include "robots/sim/scene_plan.hpp"

namespace omtscan {

namespace {

// Portable draws: only the engine's raw 64-bit words are used (mt19937_64 is specified exactly).
class Draw {
 public:
  explicit Draw(Rng rng) : rng_(std::move(rng)) {}
  double unit() { return static_cast<double>(rng_.engine()() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return hi > lo ? lo + (hi - lo) * unit() : lo; }
  int integer(int lo, int hi) {
    if (hi <= lo) return lo;
    return lo + static_cast<int>(rng_.engine()() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return unit() < p; }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (int i = static_cast<int>(v.size()) - 1; i > 0; --i) std::swap(v[i], v[integer(0, i)]);
  }

 private:
  Rng rng_;
};

// ---- partition ----------------------------------------------------------------------------------

struct Node {
  bool leaf = true;
  bool split_x = false;   // the dividing wall is a line of constant x
  double fraction = 0.5;  // of the free extent (minus the wall) going to the first child
  int child[2] = {-1, -1};
};

int build_tree(std::vector<Node>& nodes, double w, double h, const ApartmentOptions& o, Draw& d,
               int depth) {
  const int id = static_cast<int>(nodes.size());
  nodes.push_back({});
  const double t = o.wall_thickness, m = o.min_room_side;
  const bool can_x = w - t >= 2 * m, can_y = h - t >= 2 * m;
  const double room_target = d.uniform(9.0, 20.0);
  if (w * h <= room_target || (!can_x && !can_y) || depth >= 12) return id;
  bool split_x = (w >= h) ? can_x : !can_y;
  if (can_x && can_y && d.chance(0.2)) split_x = !split_x;
  const double extent = (split_x ? w : h) - t;
  const double lo = std::max(0.3, m / extent), hi = std::min(0.7, 1.0 - m / extent);
  const double f = lo < hi ? d.uniform(lo, hi) : 0.5;
  const double a = f * extent, b = extent - a;
  const int c0 =
      split_x ? build_tree(nodes, a, h, o, d, depth + 1) : build_tree(nodes, w, a, o, d, depth + 1);
  const int c1 =
      split_x ? build_tree(nodes, b, h, o, d, depth + 1) : build_tree(nodes, w, b, o, d, depth + 1);
  nodes[id] = {false, split_x, f, {c0, c1}};
  return id;
}

struct Wall {
  bool vertical = false;  // constant x (runs along y)
  double c0 = 0, c1 = 0;  // across the wall (thickness)
  double lo = 0, hi = 0;  // along the wall
  bool butt_ends = true;  // the ends touch other walls (hidden faces)
  std::vector<std::pair<double, double>> openings;
};

void layout(const std::vector<Node>& nodes, int id, Rect2 r, double t, std::vector<Rect2>& leaves,
            std::vector<Wall>& walls) {
  const Node& n = nodes[static_cast<std::size_t>(id)];
  if (n.leaf) {
    leaves.push_back(r);
    return;
  }
  if (n.split_x) {
    const double xa = r.x0 + n.fraction * (r.width() - t);
    walls.push_back({true, xa, xa + t, r.y0, r.y1, true, {}});
    layout(nodes, n.child[0], {r.x0, r.y0, xa, r.y1}, t, leaves, walls);
    layout(nodes, n.child[1], {xa + t, r.y0, r.x1, r.y1}, t, leaves, walls);
  } else {
    const double ya = r.y0 + n.fraction * (r.height() - t);
    walls.push_back({false, ya, ya + t, r.x0, r.x1, true, {}});
    layout(nodes, n.child[0], {r.x0, r.y0, r.x1, ya}, t, leaves, walls);
    layout(nodes, n.child[1], {r.x0, ya + t, r.x1, r.y1}, t, leaves, walls);
  }
}

double leaves_area(const std::vector<Rect2>& leaves) {
  double s = 0;
  for (const auto& r : leaves) s += r.area();
  return s;
}

// ---- doors --------------------------------------------------------------------------------------

struct Adjacency {
  int wall = -1, a = -1, b = -1;
  double lo = 0, hi = 0;  // shared stretch along the wall
};

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

std::vector<Adjacency> adjacencies(const std::vector<Rect2>& rooms, const std::vector<Wall>& walls,
                                   double min_shared) {
  constexpr double eps = 1e-7;
  std::vector<Adjacency> out;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      const Rect2& a = rooms[i];
      const double a_side = wall.vertical ? a.x1 : a.y1;
      if (std::abs(a_side - wall.c0) > eps) continue;
      for (std::size_t j = 0; j < rooms.size(); ++j) {
        const Rect2& b = rooms[j];
        const double b_side = wall.vertical ? b.x0 : b.y0;
        if (std::abs(b_side - wall.c1) > eps) continue;
        const double lo =
            std::max({wall.lo, wall.vertical ? a.y0 : a.x0, wall.vertical ? b.y0 : b.x0});
        const double hi =
            std::min({wall.hi, wall.vertical ? a.y1 : a.x1, wall.vertical ? b.y1 : b.x1});
        if (hi - lo >= min_shared)
          out.push_back({static_cast<int>(w), static_cast<int>(i), static_cast<int>(j), lo, hi});
      }
    }
  }
  return out;
}

// ---- walls, floor, ceiling ----------------------------------------------------------------------

void emit_wall(TriangleMesh& mesh, Wall wall, const ApartmentOptions& o) {
  std::sort(wall.openings.begin(), wall.openings.end());
  const std::uint8_t end_lo = wall.vertical ? kFaceMinY : kFaceMinX;
  const std::uint8_t end_hi = wall.vertical ? kFaceMaxY : kFaceMaxX;
  const std::uint8_t sides = wall.vertical ? (kFaceMinX | kFaceMaxX) : (kFaceMinY | kFaceMaxY);
  auto box = [&](double a0, double a1, double z0, double z1, std::uint8_t faces,
                 SurfaceLabel label) {
    const Vec3 lo = wall.vertical ? Vec3{wall.c0, a0, z0} : Vec3{a0, wall.c0, z0};
    const Vec3 hi = wall.vertical ? Vec3{wall.c1, a1, z1} : Vec3{a1, wall.c1, z1};
    append_box(mesh, lo, hi, label, Affine3::identity(), BoxOptions{faces, 0.0});
  };
  double s = wall.lo;
  auto openings = wall.openings;
  openings.emplace_back(wall.hi, wall.hi);  // sentinel
  for (const auto& [o0, o1] : openings) {
    if (o0 - s > 1e-9) {
      std::uint8_t faces = sides;
      const bool lo_is_end = std::abs(s - wall.lo) < 1e-9;
      const bool hi_is_end = std::abs(o0 - wall.hi) < 1e-9;
      if (!lo_is_end || !wall.butt_ends) faces |= end_lo;
      if (!hi_is_end || !wall.butt_ends) faces |= end_hi;
      box(s, o0, 0.0, o.wall_height, faces, SurfaceLabel::kWall);
    }
    if (o1 > o0) {
      box(o0, o1, o.door_height, o.wall_height, static_cast<std::uint8_t>(sides | kFaceMinZ),
          SurfaceLabel::kWall);
      if (wall.vertical) {
        append_horizontal_rect(mesh, wall.c0, o0, wall.c1, o1, 0.0, true, SurfaceLabel::kFloor);
      } else {
        append_horizontal_rect(mesh, o0, wall.c0, o1, wall.c1, 0.0, true, SurfaceLabel::kFloor);
      }
    }
    s = std::max(s, o1);
  }
}

// ---- furniture ----------------------------------------------------------------------------------

struct Part {
  Vec3 lo, hi;
};

// A piece in its own frame: x along the wall in [0, w], y away from the wall in [0, d], z up.
struct Piece {
  std::string kind;
  double w = 0, d = 0;
  std::vector<Part> parts;
};

Piece solid(std::string kind, double w, double d, double h) {
  return {std::move(kind), w, d, {{{0, 0, 0}, {w, d, h}}}};
}

Piece table(std::string kind, double w, double d, double h) {
  const double l = 0.05, top = 0.04;
  Piece p{std::move(kind), w, d, {{{0, 0, h - top}, {w, d, h}}}};
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {w - l, 0.0}, {0.0, d - l}, {w - l, d - l}})
    p.parts.push_back({{x, y, 0}, {x + l, y + l, h - top}});
  return p;
}

Piece make_piece(const std::string& kind, Draw& d) {
  if (kind == "bed") {
    const double w = d.uniform(1.4, 1.8), len = d.uniform(1.95, 2.1), head = 0.08;
    return {kind,
            w,
            len,
            {{{0, 0, 0}, {w, head, d.uniform(0.9, 1.1)}}, {{0, head, 0}, {w, len, 0.55}}}};
  }
  if (kind == "nightstand") return solid(kind, 0.45, 0.4, 0.55);
  if (kind == "wardrobe") return solid(kind, d.uniform(1.0, 2.0), 0.6, d.uniform(2.0, 2.2));
  if (kind == "shelf") return solid(kind, d.uniform(0.8, 1.6), 0.35, d.uniform(1.7, 2.1));
  if (kind == "cabinet")
    return solid(kind, d.uniform(0.6, 1.2), d.uniform(0.45, 0.6), d.uniform(0.8, 0.95));
  if (kind == "counter") return solid(kind, d.uniform(1.8, 3.0), 0.6, 0.9);
  if (kind == "tv_cabinet") return solid(kind, d.uniform(1.2, 1.8), 0.45, 0.55);
  if (kind == "crate")
    return solid(kind, d.uniform(0.4, 0.7), d.uniform(0.4, 0.7), d.uniform(0.3, 0.8));
  if (kind == "desk") return table(kind, d.uniform(1.0, 1.6), d.uniform(0.6, 0.8), 0.74);
  if (kind == "dining_table") return table(kind, d.uniform(1.2, 1.8), d.uniform(0.8, 1.0), 0.75);
  if (kind == "coffee_table") return table(kind, d.uniform(0.9, 1.2), d.uniform(0.5, 0.7), 0.45);
  if (kind == "chair") {
    const double s = 0.45;
    Piece p = table(kind, s, s, 0.46);
    p.parts.push_back({{0, 0, 0.46}, {s, 0.05, 0.9}});  // back rest
    return p;
  }
  if (kind == "sofa") {
    const double w = d.uniform(1.8, 2.4), dd = d.uniform(0.85, 0.95), back = 0.2, arm = 0.15;
    return {kind,
            w,
            dd,
            {{{0, 0, 0}, {w, back, 0.85}},
             {{0, back, 0}, {w, dd, 0.45}},
             {{0, back, 0.45}, {arm, dd, 0.65}},
             {{w - arm, back, 0.45}, {w, dd, 0.65}}}};
  }
  throw InvalidArgument("apartment: unknown furniture kind " + kind);
}

struct Wish {
  std::string kind;
  bool at_wall = true;
};

std::vector<Wish> furniture_wishes(const std::string& room_kind, double area, double density,
                                   Draw& d) {
  std::vector<Wish> w;
  if (room_kind == "living") {
    w = {{"sofa"}, {"tv_cabinet"}, {"shelf"}, {"coffee_table", false}};
    if (area > 18) w.push_back({"shelf"});
    if (area > 24) w.push_back({"cabinet"});
  } else if (room_kind == "bedroom") {
    w = {{"bed"}, {"nightstand"}, {"wardrobe"}};
    if (d.chance(0.5)) w.push_back({"nightstand"});
    if (area > 12) w.push_back({"desk"});
  } else if (room_kind == "kitchen") {
    w = {{"counter"}, {"cabinet"}, {"dining_table", false}, {"chair", false}, {"chair", false}};
  } else if (room_kind == "office") {
    w = {{"desk"}, {"chair", false}, {"shelf"}, {"shelf"}, {"cabinet"}};
  } else {  // bath / storage
    w = {{"cabinet"}};
    if (area > 5) w.push_back({"shelf"});
  }
  const auto want = static_cast<std::size_t>(std::lround(density * static_cast<double>(w.size())));
  if (want < w.size()) {
    w.resize(want);
  } else {
    static const char* kExtras[] = {"shelf", "cabinet", "crate", "chair", "crate"};
    while (w.size() < want) {
      const int k = d.integer(0, 4);
      w.push_back({kExtras[k], k < 2});
    }
  }
  return w;
}

// A quarter turn k * 90 deg, exact (no trigonometry round-off in vertex coordinates).
Affine3 quarter_turn(int k, Point2 at) {
  static constexpr double kC[4] = {1, 0, -1, 0}, kS[4] = {0, 1, 0, -1};
  const double c = kC[k & 3], s = kS[k & 3];
  Affine3 a;
  a.linear = {c, -s, 0, s, c, 0, 0, 0, 1};
  a.translation = {at.x, at.y, 0};
  return a;
}

Rect2 footprint(const Piece& p, const Affine3& xf) {
  const Vec3 a = xf.apply({0, 0, 0}), b = xf.apply({p.w, p.d, 0});
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

TriangleMesh piece_mesh(const Piece& p, const Affine3& xf) {
  TriangleMesh m;
  for (const Part& part : p.parts) {
    // Parts resting on the floor hide their bottom face.
    const std::uint8_t faces = part.lo.z <= 1e-9 ? static_cast<std::uint8_t>(kAllFaces & ~kFaceMinZ)
                                                 : static_cast<std::uint8_t>(kAllFaces);
    append_box(m, part.lo, part.hi, SurfaceLabel::kFurniture, xf, BoxOptions{faces, 0.0});
  }
  return m;
}

class Furnisher {
 public:
  Furnisher(Scene& scene, const std::vector<ApartmentRoom>& rooms, std::vector<Rect2> keep_out,
            const ApartmentOptions& o)
      : scene_(scene), rooms_(rooms), keep_out_(std::move(keep_out)), o_(o) {
    PlanOptions po;
    po.robot_radius = o.robot_radius;
    plan_ = rasterize_plan(scene_, po);
  }

  // One piece of free space, reaching into every room, at the robot's radius and at one plan
  // cell more: the slack keeps the rooms connected under other rasterisations of the same mesh
  // (float coordinates in an exported file, another map's cell convention).
  bool connected(const ScenePlan& plan) const {
    const Grid2D<double> clearance = floor_clearance(plan);
    for (const double r : {o_.robot_radius, o_.robot_radius + plan.occupied.resolution()}) {
      const TraversableGrid free = robot_free_space(clearance, r);
      if (count_components(free) != 1) return false;
      for (const auto& room : rooms_) {
        bool any = false;
        const GridGeometry& g = free.geometry();
        const Cell lo = g.world_to_cell({room.rect.x0, room.rect.y0}),
                   hi = g.world_to_cell({room.rect.x1, room.rect.y1});
        for (int iy = std::max(lo.iy, 0); iy <= std::min(hi.iy, g.height - 1) && !any; ++iy)
          for (int ix = std::max(lo.ix, 0); ix <= std::min(hi.ix, g.width - 1) && !any; ++ix)
            any = free[Cell{ix, iy}] != 0;
        if (!any) return false;
      }
    }
    return true;
  }
  bool base_connected() const { return connected(plan_); }

  // Tries to put the piece in the room; true when placed.
  bool place(const Piece& p, const Rect2& room, bool at_wall, Draw& d, std::vector<Rect2>& placed) {
    for (int attempt = 0; attempt < 16; ++attempt) {
      Affine3 xf;
      if (at_wall) {
        const int side =
            d.integer(0, 3);  // 0 bottom, 1 right, 2 top, 3 left (the wall the back touches)
        const double len = (side % 2 == 0) ? room.width() : room.height();
        if (p.w > len - 0.04) continue;
        const double s = d.uniform(0.02, len - p.w - 0.02);
        const Point2 at = side == 0   ? Point2{room.x0 + s, room.y0}
                          : side == 1 ? Point2{room.x1, room.y0 + s}
                          : side == 2 ? Point2{room.x1 - s, room.y1}
                                      : Point2{room.x0, room.y1 - s};
        xf = quarter_turn(side, at);
      } else {
        const int k = d.integer(0, 3);
        const bool swap = k % 2 == 1;
        const double fw = swap ? p.d : p.w, fd = swap ? p.w : p.d;
        const double margin = 0.6;
        if (fw > room.width() - 2 * margin || fd > room.height() - 2 * margin) continue;
        const double x = d.uniform(room.x0 + margin, room.x1 - margin - fw);
        const double y = d.uniform(room.y0 + margin, room.y1 - margin - fd);
        // Turned piece: anchor so that its footprint starts at (x, y).
        const Affine3 r = quarter_turn(k, {0, 0});
        const Rect2 f0 = footprint(p, r);
        xf = quarter_turn(k, {x - f0.x0, y - f0.y0});
      }
      const Rect2 f = footprint(p, xf);
      if (f.x0 < room.x0 - 1e-9 || f.y0 < room.y0 - 1e-9 || f.x1 > room.x1 + 1e-9 ||
          f.y1 > room.y1 + 1e-9)
        continue;
      bool clash = false;
      for (const Rect2& q : placed) clash = clash || f.overlaps(q, 0.02);
      for (const Rect2& q : keep_out_) clash = clash || f.overlaps(q);
      if (clash) continue;
      const TriangleMesh m = piece_mesh(p, xf);
      ScenePlan trial = plan_;
      add_to_plan(trial, m, scene_.floor_z);
      if (!connected(trial)) continue;
      plan_ = std::move(trial);
      append_mesh(scene_.mesh, m);
      placed.push_back(f);
      return true;
    }
    return false;
  }

  const ScenePlan& plan() const { return plan_; }

 private:
  Scene& scene_;
  const std::vector<ApartmentRoom>& rooms_;
  std::vector<Rect2> keep_out_;
  const ApartmentOptions& o_;
  ScenePlan plan_;
};

void check_options(double area, const ApartmentOptions& o) {
  if (!(area >= kApartmentMinArea && area <= kApartmentMaxArea)) {
    throw InvalidArgument(fmt::format("apartment: area {} m^2 outside [{}, {}]", area,
                                      kApartmentMinArea, kApartmentMaxArea));
  }
  if (!(o.wall_thickness > 0 && o.wall_thickness < 0.5))
    throw InvalidArgument("apartment: wall_thickness in (0, 0.5)");
  if (!(o.wall_height > o.door_height && o.door_height > 0.5))
    throw InvalidArgument("apartment: need wall_height > door_height > 0.5");
  if (!(o.door_width >= 2 * (o.robot_radius + 0.1) + 0.3 && o.door_width < o.min_room_side - 0.2)) {
    throw InvalidArgument("apartment: door_width must leave robot clearance and fit a room side");
  }
  if (!(o.min_room_side >= 1.5 && o.min_room_side <= 6))
    throw InvalidArgument("apartment: min_room_side in [1.5, 6]");
  if (!(o.furniture_density >= 0 && o.furniture_density <= 4))
    throw InvalidArgument("apartment: furniture_density in [0, 4]");
  if (!(o.loop_probability >= 0 && o.loop_probability <= 1))
    throw InvalidArgument("apartment: loop_probability in [0, 1]");
  if (!(o.robot_radius > 0 && o.robot_radius < 0.5))
    throw InvalidArgument("apartment: robot_radius in (0, 0.5)");
}

// One attempt; nullopt-like empty layout (no rooms) when the furniture-free apartment is not
// connected (cannot happen by construction, but an attempt with another stream is cheap).
ApartmentLayout attempt(Rng rng, double target, const ApartmentOptions& o) {
  Draw d(rng.split("layout"));
  const double t = o.wall_thickness;
  const double aspect = d.uniform(1.0, 1.6);
  double w = std::sqrt(target * aspect * 1.06), h = target * 1.06 / w;
  std::vector<Node> nodes;
  build_tree(nodes, w, h, o, d, 0);

  // Scale the footprint so the rooms' floor (footprint minus inner walls) meets the target.
  std::vector<Rect2> leaves;
  std::vector<Wall> walls;
  for (int it = 0; it < 8; ++it) {
    leaves.clear();
    walls.clear();
    layout(nodes, 0, {0, 0, w, h}, t, leaves, walls);
    const double s = std::sqrt(target / leaves_area(leaves));
    w *= s;
    h *= s;
  }
  leaves.clear();
  walls.clear();
  layout(nodes, 0, {0, 0, w, h}, t, leaves, walls);

  ApartmentLayout out;
  out.target_area_m2 = target;
  out.floor_area_m2 = leaves_area(leaves);

  // Room kinds: the largest is the living room, then bedrooms, a kitchen; small rooms are baths.
  std::vector<int> order(leaves.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return leaves[a].area() > leaves[b].area(); });
  std::vector<std::string> kinds(leaves.size(), "bedroom");
  for (std::size_t r = 0; r < order.size(); ++r) {
    const auto i = static_cast<std::size_t>(order[r]);
    if (r == 0)
      kinds[i] = "living";
    else if (leaves[i].area() < 7.0)
      kinds[i] = "bath";
    else if (r == 3 || (r == 1 && order.size() == 2))
      kinds[i] = "kitchen";
    else if (r >= 4 && d.chance(0.4))
      kinds[i] = "office";
  }
  for (std::size_t i = 0; i < leaves.size(); ++i) out.rooms.push_back({leaves[i], kinds[i]});

  // Doors: a random spanning tree over the adjacency graph, plus a few loops.
  const double margin = 0.1;
  std::vector<Adjacency> adj = adjacencies(leaves, walls, o.door_width + 2 * margin);
  d.shuffle(adj);
  std::vector<int> parent(leaves.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::pair<Adjacency, bool>> chosen;
  std::vector<Adjacency> spare;
  for (const Adjacency& a : adj) {
    const int ra = find_root(parent, a.a), rb = find_root(parent, a.b);
    if (ra != rb) {
      parent[static_cast<std::size_t>(ra)] = rb;
      chosen.emplace_back(a, false);
    } else {
      spare.push_back(a);
    }
  }
  const int max_loops = std::max(1, static_cast<int>(leaves.size()) / 4);
  int loops = 0;
  for (const Adjacency& a : spare) {
    if (loops >= max_loops) break;
    // One door per room pair.
    bool dup = false;
    for (const auto& [c, _] : chosen)
      dup = dup ||
            (std::min(c.a, c.b) == std::min(a.a, a.b) && std::max(c.a, c.b) == std::max(a.a, a.b));
    if (dup || !d.chance(o.loop_probability)) continue;
    chosen.emplace_back(a, true);
    ++loops;
  }
  int roots = 0;
  for (std::size_t i = 0; i < parent.size(); ++i)
    roots += find_root(parent, static_cast<int>(i)) == static_cast<int>(i);
  if (roots != 1) return {};

  std::vector<Rect2> keep_out;
  for (const auto& [a, loop] : chosen) {
    const double half = o.door_width / 2;
    const double c = d.uniform(a.lo + margin + half, a.hi - margin - half);
    Wall& wall = walls[static_cast<std::size_t>(a.wall)];
    wall.openings.emplace_back(c - half, c + half);
    const double mid = (wall.c0 + wall.c1) / 2;
    ApartmentDoor door;
    door.center = wall.vertical ? Point2{mid, c} : Point2{c, mid};
    door.wall_along_x = !wall.vertical;
    door.room_a = a.a;
    door.room_b = a.b;
    door.loop = loop;
    out.doors.push_back(door);
    const double reach = 0.9, side = half + 0.15;
    keep_out.push_back(wall.vertical ? Rect2{wall.c0 - reach, c - side, wall.c1 + reach, c + side}
                                     : Rect2{c - side, wall.c0 - reach, c + side, wall.c1 + reach});
  }

  // Geometry: walls (outer ones enclose the footprint), floors and ceilings per room.
  walls.push_back({false, -t, 0, -t, w + t, false, {}});
  walls.push_back({false, h, h + t, -t, w + t, false, {}});
  walls.push_back({true, -t, 0, 0, h, true, {}});
  walls.push_back({true, w, w + t, 0, h, true, {}});
  Scene& scene = out.scene;
  for (const Wall& wall : walls) emit_wall(scene.mesh, wall, o);
  for (const auto& room : out.rooms) {
    const Rect2& r = room.rect;
    append_horizontal_rect(scene.mesh, r.x0, r.y0, r.x1, r.y1, 0.0, true, SurfaceLabel::kFloor);
    append_horizontal_rect(scene.mesh, r.x0, r.y0, r.x1, r.y1, o.wall_height, false,
                           SurfaceLabel::kCeiling);
  }
  scene.floor_z = 0.0;

  // Furniture, room by room, biggest pieces first; a piece that would cut off free floor is
  // skipped.
  Furnisher furnisher(scene, out.rooms, keep_out, o);
  if (!furnisher.base_connected()) return {};
  Draw fd(rng.split("furniture"));
  for (const auto& room : out.rooms) {
    for (const Wish& wish :
         furniture_wishes(room.kind, room.rect.area(), o.furniture_density, fd)) {
      const Piece p = make_piece(wish.kind, fd);
      furnisher.place(p, room.rect, wish.at_wall, fd, out.furniture);
    }
  }
  scene.start_points = choose_start_points(furnisher.plan());
  return out;
}

}  // namespace

ApartmentLayout generate_apartment(std::uint64_t seed, double target_area_m2,
                                   const ApartmentOptions& options) {
  check_options(target_area_m2, options);
  const Rng root = Rng(seed).split("apartment");
  for (int k = 0; k < 16; ++k) {
    ApartmentLayout l =
        attempt(root.split("attempt " + std::to_string(k)), target_area_m2, options);
    if (l.rooms.empty()) continue;
    l.scene.name = fmt::format("apartment:{}:{}", seed, target_area_m2);
    return l;
  }
  throw Error(
      fmt::format("apartment: no connected layout for seed {} area {}", seed, target_area_m2));
}

Scene apartment(std::uint64_t seed, double target_area_m2, const ApartmentOptions& options) {
  return generate_apartment(seed, target_area_m2, options).scene;
}

}  // namespace omtscan
