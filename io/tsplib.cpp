#include "io/tsplib.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/file_text.hpp"
#include "core/text.hpp"

namespace omtscan {

namespace {

// Coordinates beyond this magnitude are refused so that every distance stays an exact integer in
// a double (TSPLIB data are far smaller).
constexpr double kMaxTsplibCoordinate = 1e12;

struct Line {
  int number = 0;         // 1-based
  std::string_view text;  // without the line break and surrounding blanks
};

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view raw = text.substr(0, nl);
    lines.push_back({++number, trim(raw)});
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return lines;
}

std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < s.size() && !(s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::optional<long long> parse_int(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long long v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<double> parse_real(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

bool looks_numeric(std::string_view s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '-' ||
                        s.front() == '+' || s.front() == '.');
}

std::string printable(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 60))
    out += (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) ? '?' : c;
  if (s.size() > 60) out += "...";
  return out;
}

// "KEY : value", "KEY: value", "KEY value" or a bare "KEY": the key ends at the first ':' or blank.
std::pair<std::string, std::string_view> split_key(std::string_view line) {
  const std::size_t cut = line.find_first_of(": \t");
  if (cut == std::string_view::npos) return {std::string(line), {}};
  std::string_view rest = trim(line.substr(cut));
  if (!rest.empty() && rest.front() == ':') rest = trim(rest.substr(1));
  return {std::string(line.substr(0, cut)), rest};
}

// The first word of a value ("TSP" of "TSP (M. Hofmeister)").
std::string_view first_word(std::string_view value) {
  const auto t = tokens(value);
  return t.empty() ? std::string_view() : t[0];
}

class Parser {
 public:
  Parser(std::string_view text, std::string source)
      : source_(std::move(source)), lines_(split_lines(text)) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError({source_, line, 0}, what);
  }
  int last_line() const { return lines_.empty() ? 1 : lines_.back().number; }

  const std::string& source() const { return source_; }
  std::vector<Line>& lines() { return lines_; }

 private:
  std::string source_;
  std::vector<Line> lines_;
};

int parse_dimension(const Parser& ps, const Line& line, std::string_view value) {
  const auto v = parse_int(value);
  if (!v || *v < 1)
    ps.fail(line.number,
            fmt::format("DIMENSION must be a positive integer, got '{}'", printable(value)));
  if (*v > kTsplibMaxDimension) {
    ps.fail(line.number,
            fmt::format("DIMENSION {} exceeds the supported maximum {}", *v, kTsplibMaxDimension));
  }
  return static_cast<int>(*v);
}

std::optional<TsplibWeightType> weight_type_of(std::string_view name) {
  if (name == "EUC_2D") return TsplibWeightType::kEuc2d;
  if (name == "CEIL_2D") return TsplibWeightType::kCeil2d;
  if (name == "MAN_2D") return TsplibWeightType::kMan2d;
  if (name == "MAX_2D") return TsplibWeightType::kMax2d;
  if (name == "ATT") return TsplibWeightType::kAtt;
  if (name == "GEO") return TsplibWeightType::kGeo;
  if (name == "EXPLICIT") return TsplibWeightType::kExplicit;
  return std::nullopt;
}

constexpr const char* kSupportedWeightTypes = "EUC_2D, CEIL_2D, MAN_2D, MAX_2D, ATT, GEO, EXPLICIT";
constexpr const char* kSupportedFormats =
    "FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW, UPPER_COL, LOWER_COL, "
    "UPPER_DIAG_COL, "
    "LOWER_DIAG_COL";

// Reads `dimension` coordinate lines "id x y" starting after line index `i`; returns the index of
// the last line consumed.
std::size_t read_coords(const Parser& ps, const std::vector<Line>& lines, std::size_t i,
                        int dimension, const char* section, std::vector<Point2>& coords) {
  coords.assign(static_cast<std::size_t>(dimension), Point2{});
  std::vector<char> seen(static_cast<std::size_t>(dimension), 0);
  int count = 0;
  const int header_line = lines[i].number;
  while (count < dimension) {
    ++i;
    if (i >= lines.size()) {
      ps.fail(lines.back().number, fmt::format("{} (line {}) ends after {} of DIMENSION {} nodes",
                                               section, header_line, count, dimension));
    }
    const Line& l = lines[i];
    if (l.text.empty()) continue;
    const auto t = tokens(l.text);
    if (!looks_numeric(t[0])) {
      ps.fail(l.number, fmt::format("{} (line {}) has {} of DIMENSION {} nodes before '{}'",
                                    section, header_line, count, dimension, printable(t[0])));
    }
    if (t.size() != 3) {
      ps.fail(l.number, fmt::format("expected 'node x y' (3 numbers), got {} fields", t.size()));
    }
    const auto id = parse_int(t[0]);
    if (!id) ps.fail(l.number, fmt::format("node number '{}' is not an integer", printable(t[0])));
    if (*id < 1 || *id > dimension)
      ps.fail(l.number, fmt::format("node {} outside 1..{}", *id, dimension));
    const auto x = parse_real(t[1]), y = parse_real(t[2]);
    if (!x || !y) ps.fail(l.number, fmt::format("coordinates of node {} are not numbers", *id));
    if (!std::isfinite(*x) || !std::isfinite(*y) || std::abs(*x) > kMaxTsplibCoordinate ||
        std::abs(*y) > kMaxTsplibCoordinate) {
      ps.fail(l.number, fmt::format("coordinates of node {} must be finite and within +-{:g}", *id,
                                    kMaxTsplibCoordinate));
    }
    if (seen[*id - 1]) ps.fail(l.number, fmt::format("node {} appears twice in {}", *id, section));
    seen[*id - 1] = 1;
    coords[*id - 1] = {*x, *y};
    ++count;
  }
  return i;
}

// Number of weights a format lists for n nodes, and where weight k goes.
struct ExplicitLayout {
  bool full = false;
  bool upper = false;     // row-wise upper triangle (lower triangle for false)
  bool diagonal = false;  // includes the diagonal
};

std::optional<ExplicitLayout> layout_of(std::string_view format) {
  // A column-wise triangle of a symmetric matrix is the row-wise opposite triangle.
  if (format == "FULL_MATRIX") return ExplicitLayout{true, false, true};
  if (format == "UPPER_ROW" || format == "LOWER_COL") return ExplicitLayout{false, true, false};
  if (format == "LOWER_ROW" || format == "UPPER_COL") return ExplicitLayout{false, false, false};
  if (format == "UPPER_DIAG_ROW" || format == "LOWER_DIAG_COL")
    return ExplicitLayout{false, true, true};
  if (format == "LOWER_DIAG_ROW" || format == "UPPER_DIAG_COL")
    return ExplicitLayout{false, false, true};
  return std::nullopt;
}

// The (row, col) cells of the matrix in listing order.
std::vector<std::pair<int, int>> explicit_cells(const ExplicitLayout& lay, int n) {
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < n; ++i) {
    if (lay.full) {
      for (int j = 0; j < n; ++j) cells.emplace_back(i, j);
    } else if (lay.upper) {
      for (int j = lay.diagonal ? i : i + 1; j < n; ++j) cells.emplace_back(i, j);
    } else {
      for (int j = 0; j < (lay.diagonal ? i + 1 : i); ++j) cells.emplace_back(i, j);
    }
  }
  return cells;
}

std::size_t read_weights(const Parser& ps, const std::vector<Line>& lines, std::size_t i, int n,
                         const ExplicitLayout& lay, std::vector<double>& w) {
  const long long expected =
      lay.full ? 1LL * n * n : (lay.diagonal ? 1LL * n * (n + 1) / 2 : 1LL * n * (n - 1) / 2);
  // Every weight takes at least two bytes of text; refuse before allocating for an impossible
  // count.
  std::size_t remaining = 0;
  for (std::size_t k = i + 1; k < lines.size(); ++k) remaining += lines[k].text.size() + 1;
  const int header_line = lines[i].number;
  if (static_cast<unsigned long long>(expected) > remaining) {
    ps.fail(lines.back().number,
            fmt::format("EDGE_WEIGHT_SECTION (line {}) cannot hold the {} weights of a {} "
                        "matrix of DIMENSION {}",
                        header_line, expected, lay.full ? "full" : "triangular", n));
  }
  const auto cells = explicit_cells(lay, n);
  w.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);
  std::vector<char> set(lay.full ? w.size() : 0, 0);
  long long count = 0;
  while (count < expected) {
    ++i;
    if (i >= lines.size()) {
      ps.fail(lines.back().number,
              fmt::format("EDGE_WEIGHT_SECTION (line {}) ends after {} of {} weights", header_line,
                          count, expected));
    }
    const Line& l = lines[i];
    const auto t = tokens(l.text);
    if (!t.empty() && !looks_numeric(t[0])) {
      ps.fail(l.number,
              fmt::format("EDGE_WEIGHT_SECTION (line {}) has {} of {} weights before '{}'",
                          header_line, count, expected, printable(t[0])));
    }
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (count == expected)
        ps.fail(l.number, fmt::format("more than the {} weights expected", expected));
      const auto v = parse_real(t[k]);
      if (!v || !std::isfinite(*v) || *v < 0 || *v > kMaxTsplibCoordinate) {
        ps.fail(l.number, fmt::format("weight '{}' must be a finite number in [0, {:g}]",
                                      printable(t[k]), kMaxTsplibCoordinate));
      }
      const auto [r, c] = cells[static_cast<std::size_t>(count)];
      const std::size_t rc = static_cast<std::size_t>(r) * n + c,
                        cr = static_cast<std::size_t>(c) * n + r;
      if (r != c) {
        if (lay.full && set[cr] && w[cr] != *v) {
          ps.fail(l.number,
                  fmt::format("FULL_MATRIX is not symmetric: ({}, {}) = {} but ({}, {}) = {}",
                              r + 1, c + 1, *v, c + 1, r + 1, w[cr]));
        }
        w[rc] = w[cr] = *v;
        if (lay.full) set[rc] = 1;
      }
      ++count;
    }
  }
  return i;
}

// Skips a section of numbers that ends with -1 (FIXED_EDGES_SECTION, a TOUR_SECTION in a .tsp).
std::size_t skip_to_minus_one(const std::vector<Line>& lines, std::size_t i) {
  while (++i < lines.size()) {
    const auto t = tokens(lines[i].text);
    if (!t.empty() && !looks_numeric(t[0])) return i - 1;
    for (auto tok : t) {
      if (tok == "-1") return i;
    }
  }
  return lines.size() - 1;
}

double nint(double x) {
  return std::floor(x + 0.5);
}

// TSPLIB95 GEO: x = latitude, y = longitude in DDD.MM (degrees, minutes), radians via PI
// = 3.141592.
void geo_radians(Point2 p, double& lat, double& lon) {
  constexpr double kPiTsplib = 3.141592;
  const double deg_x = std::trunc(p.x), deg_y = std::trunc(p.y);
  lat = kPiTsplib * (deg_x + 5.0 * (p.x - deg_x) / 3.0) / 180.0;
  lon = kPiTsplib * (deg_y + 5.0 * (p.y - deg_y) / 3.0) / 180.0;
}

std::string read_whole_file(const std::filesystem::path& file) {
  return read_file_text(file, "text file");
}

}  // namespace

double tsplib_distance(TsplibWeightType type, Point2 a, Point2 b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  switch (type) {
    case TsplibWeightType::kEuc2d:
      return nint(std::sqrt(dx * dx + dy * dy));
    case TsplibWeightType::kCeil2d:
      return std::ceil(std::sqrt(dx * dx + dy * dy));
    case TsplibWeightType::kMan2d:
      return nint(std::abs(dx) + std::abs(dy));
    case TsplibWeightType::kMax2d:
      return std::max(nint(std::abs(dx)), nint(std::abs(dy)));
    case TsplibWeightType::kAtt: {
      const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
      const double t = nint(r);
      return t < r ? t + 1.0 : t;
    }
    case TsplibWeightType::kGeo: {
      constexpr double kRrr = 6378.388;
      double lat_a, lon_a, lat_b, lon_b;
      geo_radians(a, lat_a, lon_a);
      geo_radians(b, lat_b, lon_b);
      const double q1 = std::cos(lon_a - lon_b);
      const double q2 = std::cos(lat_a - lat_b);
      const double q3 = std::cos(lat_a + lat_b);
      // Clamped only against rounding just outside [-1, 1], where acos would give NaN.
      const double c = std::clamp(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0);
      return std::floor(kRrr * std::acos(c) + 1.0);
    }
    case TsplibWeightType::kExplicit:
      break;
  }
  throw InvalidArgument("tsplib_distance: EXPLICIT instances have no coordinate rule");
}

double TsplibInstance::distance(int i, int j) const {
  if (i == j) return 0.0;
  if (weight_type == TsplibWeightType::kExplicit) {
    return explicit_weights[static_cast<std::size_t>(i) * static_cast<std::size_t>(dimension) + j];
  }
  return tsplib_distance(weight_type, coords[i], coords[j]);
}

DistanceMatrix TsplibInstance::distance_matrix() const {
  if (weight_type == TsplibWeightType::kExplicit)
    return DistanceMatrix(static_cast<std::size_t>(dimension), explicit_weights);
  return DistanceMatrix::from_function(static_cast<std::size_t>(dimension),
                                       [this](std::size_t i, std::size_t j) {
                                         return tsplib_distance(weight_type, coords[i], coords[j]);
                                       });
}

TsplibInstance parse_tsplib(std::string_view text, const std::string& source) {
  Parser ps(text, source);
  auto& lines = ps.lines();
  TsplibInstance inst;
  inst.source = source;
  bool have_dimension = false, have_type = false, have_coords = false, have_weights = false;
  int type_line = 0;
  std::optional<ExplicitLayout> layout;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& line = lines[i];
    if (line.text.empty()) continue;
    if (looks_numeric(line.text)) {
      ps.fail(
          line.number,
          fmt::format("unexpected data '{}' outside a section (a section with more entries than "
                      "DIMENSION?)",
                      printable(line.text)));
    }
    auto [key, value] = split_key(line.text);
    if (key == "EOF") break;
    if (key == "NAME") {
      inst.name = std::string(value);
    } else if (key == "COMMENT") {
      if (!inst.comment.empty()) inst.comment += " ";
      inst.comment += std::string(value);
    } else if (key == "TYPE") {
      if (first_word(value) != "TSP") {
        ps.fail(line.number,
                fmt::format("TYPE '{}' is not supported (symmetric TSP only)", printable(value)));
      }
    } else if (key == "DIMENSION") {
      if (have_dimension) ps.fail(line.number, "DIMENSION given twice");
      inst.dimension = parse_dimension(ps, line, value);
      have_dimension = true;
    } else if (key == "EDGE_WEIGHT_TYPE") {
      const auto t = weight_type_of(value);
      if (!t) {
        ps.fail(line.number, fmt::format("unknown EDGE_WEIGHT_TYPE '{}' (supported: {})",
                                         printable(value), kSupportedWeightTypes));
      }
      inst.weight_type = *t;
      inst.weight_type_name = std::string(value);
      have_type = true;
      type_line = line.number;
    } else if (key == "EDGE_WEIGHT_FORMAT") {
      layout = layout_of(value);
      if (value == "FUNCTION") {
        layout.reset();  // weights come from the coordinates; nothing to lay out
      } else if (!layout) {
        ps.fail(line.number, fmt::format("unknown EDGE_WEIGHT_FORMAT '{}' (supported: {})",
                                         printable(value), kSupportedFormats));
      }
      inst.weight_format = std::string(value);
    } else if (key == "NODE_COORD_TYPE" || key == "DISPLAY_DATA_TYPE" ||
               key == "EDGE_DATA_FORMAT") {
      if (key == "NODE_COORD_TYPE" && value != "TWOD_COORDS") {
        ps.fail(line.number, fmt::format("NODE_COORD_TYPE '{}' is not supported (TWOD_COORDS only)",
                                         printable(value)));
      }
    } else if (key == "NODE_COORD_SECTION" || key == "DISPLAY_DATA_SECTION") {
      if (!have_dimension)
        ps.fail(line.number, fmt::format("{} before DIMENSION (missing DIMENSION)", key));
      if (key == "NODE_COORD_SECTION" && have_coords)
        ps.fail(line.number, "NODE_COORD_SECTION given twice");
      const bool node_coords = key == "NODE_COORD_SECTION";
      std::vector<Point2> coords;
      i = read_coords(ps, lines, i, inst.dimension,
                      node_coords ? "NODE_COORD_SECTION" : "DISPLAY_DATA_SECTION", coords);
      if (node_coords || !have_coords) inst.coords = std::move(coords);
      if (node_coords) have_coords = true;
    } else if (key == "EDGE_WEIGHT_SECTION") {
      if (!have_dimension)
        ps.fail(line.number, "EDGE_WEIGHT_SECTION before DIMENSION (missing DIMENSION)");
      if (!have_type || inst.weight_type != TsplibWeightType::kExplicit) {
        ps.fail(line.number, "EDGE_WEIGHT_SECTION needs EDGE_WEIGHT_TYPE: EXPLICIT before it");
      }
      if (!layout)
        ps.fail(line.number, "EDGE_WEIGHT_SECTION needs an EDGE_WEIGHT_FORMAT before it");
      if (have_weights) ps.fail(line.number, "EDGE_WEIGHT_SECTION given twice");
      i = read_weights(ps, lines, i, inst.dimension, *layout, inst.explicit_weights);
      have_weights = true;
    } else if (key == "FIXED_EDGES_SECTION" || key == "TOUR_SECTION") {
      i = skip_to_minus_one(lines, i);
    } else {
      ps.fail(line.number, fmt::format("unknown keyword '{}'", printable(key)));
    }
  }
  const int end = ps.last_line();
  if (!have_dimension) ps.fail(end, "missing DIMENSION");
  if (!have_type) ps.fail(end, "missing EDGE_WEIGHT_TYPE");
  if (inst.weight_type == TsplibWeightType::kExplicit) {
    if (!have_weights) ps.fail(end, "missing EDGE_WEIGHT_SECTION (EDGE_WEIGHT_TYPE: EXPLICIT)");
  } else if (!have_coords) {
    ps.fail(end, fmt::format("missing NODE_COORD_SECTION (EDGE_WEIGHT_TYPE: {} on line {})",
                             inst.weight_type_name, type_line));
  }
  return inst;
}

TsplibInstance read_tsplib(const std::filesystem::path& file) {
  return parse_tsplib(read_whole_file(file), file.string());
}

std::vector<int> parse_tsplib_tour(std::string_view text, const std::string& source,
                                   int expected_dimension) {
  Parser ps(text, source);
  auto& lines = ps.lines();
  int dimension = expected_dimension;
  bool have_section = false;
  std::vector<int> tour;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& line = lines[i];
    if (line.text.empty()) continue;
    auto [key, value] = split_key(line.text);
    if (key == "EOF") break;
    if (key == "NAME" || key == "COMMENT") continue;
    if (key == "TYPE") {
      if (first_word(value) != "TOUR")
        ps.fail(line.number,
                fmt::format("TYPE '{}' is not a tour (expected TOUR)", printable(value)));
    } else if (key == "DIMENSION") {
      const int d = parse_dimension(ps, line, value);
      if (expected_dimension > 0 && d != expected_dimension) {
        ps.fail(line.number, fmt::format("tour DIMENSION {} does not match the instance's {}", d,
                                         expected_dimension));
      }
      dimension = d;
    } else if (key == "TOUR_SECTION") {
      if (have_section) ps.fail(line.number, "TOUR_SECTION given twice");
      have_section = true;
      if (dimension <= 0) ps.fail(line.number, "TOUR_SECTION before DIMENSION (missing DIMENSION)");
      std::vector<int> first_line(static_cast<std::size_t>(dimension),
                                  0);  // where each node appeared
      bool closed = false;
      int last = line.number;
      while (!closed && ++i < lines.size()) {
        const Line& l = lines[i];
        const auto t = tokens(l.text);
        if (t.empty()) continue;
        if (!looks_numeric(t[0])) {
          --i;
          break;
        }
        last = l.number;
        for (auto tok : t) {
          const auto v = parse_int(tok);
          if (!v)
            ps.fail(l.number, fmt::format("tour entry '{}' is not an integer", printable(tok)));
          if (*v == -1) {
            closed = true;
            break;
          }
          if (*v < 1 || *v > dimension)
            ps.fail(l.number, fmt::format("tour node {} outside 1..{}", *v, dimension));
          int& seen = first_line[*v - 1];
          if (seen) {
            ps.fail(
                l.number,
                fmt::format("tour is not a permutation: node {} appears twice (first on line {})",
                            *v, seen));
          }
          seen = l.number;
          tour.push_back(static_cast<int>(*v - 1));
        }
      }
      if (static_cast<int>(tour.size()) != dimension) {
        ps.fail(last, fmt::format("tour is not a permutation: it lists {} of {} nodes", tour.size(),
                                  dimension));
      }
    } else {
      ps.fail(line.number, fmt::format("unknown keyword '{}' in a tour file", printable(key)));
    }
  }
  if (!have_section) ps.fail(ps.last_line(), "missing TOUR_SECTION");
  return tour;
}

std::vector<int> read_tsplib_tour(const std::filesystem::path& file, int expected_dimension) {
  return parse_tsplib_tour(read_whole_file(file), file.string(), expected_dimension);
}

double tsplib_tour_length(const TsplibInstance& instance, std::span<const int> tour) {
  double len = 0.0;
  for (std::size_t k = 0; k < tour.size(); ++k)
    len += instance.distance(tour[k], tour[(k + 1) % tour.size()]);
  return len;
}

std::string format_tsplib_tour(const std::string& name, std::span<const int> tour,
                               const std::string& comment) {
  std::string out = fmt::format("NAME : {}\n", name);
  if (!comment.empty()) out += fmt::format("COMMENT : {}\n", comment);
  out += fmt::format("TYPE : TOUR\nDIMENSION : {}\nTOUR_SECTION\n", tour.size());
  for (int v : tour) out += fmt::format("{}\n", v + 1);
  out += "-1\nEOF\n";
  return out;
}

std::map<std::string, double> parse_optima(std::string_view text, const std::string& source) {
  Parser ps(text, source);
  std::map<std::string, double> out;
  for (const Line& line : ps.lines()) {
    std::string_view s = line.text;
    if (const std::size_t hash = s.find('#'); hash != std::string_view::npos)
      s = trim(s.substr(0, hash));
    if (s.empty()) continue;
    const auto t = tokens(s);
    if (t.size() != 2)
      ps.fail(line.number, fmt::format("expected 'name value', got {} fields", t.size()));
    const auto v = parse_real(t[1]);
    // A tour length of 0 would make every gap 0 %: an optimum is a positive length.
    if (!v || !std::isfinite(*v) || *v <= 0) {
      ps.fail(line.number, fmt::format("optimum '{}' of {} is not a positive number",
                                       printable(t[1]), printable(t[0])));
    }
    out[std::string(t[0])] = *v;
  }
  return out;
}

std::map<std::string, double> read_optima(const std::filesystem::path& file) {
  return parse_optima(read_whole_file(file), file.string());
}

}  // namespace omtscan
