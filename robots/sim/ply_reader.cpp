#include "robots/sim/ply_reader.hpp"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/text.hpp"

namespace omtscan {

namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 20;
constexpr std::uint64_t kMaxPolygon = 1 << 16;

enum class Type : std::uint8_t { kI8, kU8, kI16, kU16, kI32, kU32, kF32, kF64 };
enum class Format { kAscii, kLittle, kBig };

int size_of(Type t) {
  switch (t) {
    case Type::kI8:
    case Type::kU8:
      return 1;
    case Type::kI16:
    case Type::kU16:
      return 2;
    case Type::kI32:
    case Type::kU32:
    case Type::kF32:
      return 4;
    case Type::kF64:
      return 8;
  }
  return 1;
}

bool is_float(Type t) {
  return t == Type::kF32 || t == Type::kF64;
}

std::optional<Type> parse_type(std::string_view s) {
  if (s == "char" || s == "int8") return Type::kI8;
  if (s == "uchar" || s == "uint8") return Type::kU8;
  if (s == "short" || s == "int16") return Type::kI16;
  if (s == "ushort" || s == "uint16") return Type::kU16;
  if (s == "int" || s == "int32") return Type::kI32;
  if (s == "uint" || s == "uint32") return Type::kU32;
  if (s == "float" || s == "float32") return Type::kF32;
  if (s == "double" || s == "float64") return Type::kF64;
  return std::nullopt;
}

struct Property {
  std::string name;
  bool list = false;
  Type count_type = Type::kU8;
  Type type = Type::kF32;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  int line = 0;
  std::vector<Property> props;
};

bool isspace_byte(std::uint8_t c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Values from the data section, in file order, whatever the encoding.
class Values {
 public:
  Values(std::span<const std::uint8_t> data, Format f, std::string_view name)
      : data_(data), format_(f), name_(name) {}

  double next(Type t, const char* what) {
    return format_ == Format::kAscii ? next_ascii(t, what) : next_binary(t, what);
  }
  std::size_t remaining() const { return data_.size() - pos_; }

  [[noreturn]] void fail(const std::string& msg) const {
    throw InputError({std::string(name_)}, msg);
  }

 private:
  double next_binary(Type t, const char* what) {
    const auto n = static_cast<std::size_t>(size_of(t));
    if (remaining() < n) fail(fmt::format("data ends inside {}", what));
    std::uint8_t b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    const bool swap = (format_ == Format::kBig) != (std::endian::native == std::endian::big);
    if (swap)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::kI8:
        return static_cast<std::int8_t>(b[0]);
      case Type::kU8:
        return b[0];
      case Type::kI16: {
        std::int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Type::kU16: {
        std::uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Type::kI32: {
        std::int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::kU32: {
        std::uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::kF32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::kF64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0;
  }

  double next_ascii(Type t, const char* what) {
    while (pos_ < data_.size() && isspace_byte(data_[pos_])) ++pos_;
    if (pos_ >= data_.size()) fail(fmt::format("data ends inside {}", what));
    const char* first = reinterpret_cast<const char*>(data_.data() + pos_);
    std::size_t len = 0;
    while (pos_ + len < data_.size() && !isspace_byte(data_[pos_ + len])) ++len;
    double v = 0;
    const auto [p, ec] = std::from_chars(first, first + len, v);
    if (ec != std::errc() || p != first + len) {
      fail(fmt::format("'{}' in {} is not a number",
                       std::string_view(first, std::min<std::size_t>(len, 40)), what));
    }
    if (!is_float(t) && v != std::floor(v))
      fail(fmt::format("{} must be an integer, got {}", what, v));
    pos_ += len;
    return v;
  }

  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
  Format format_;
  std::string_view name_;
};

}  // namespace

TriangleMesh read_ply(std::span<const std::uint8_t> data, std::string_view name) {
  const std::string file(name);
  // ---- header ----
  std::vector<Element> elements;
  std::optional<Format> format;
  std::size_t pos = 0;
  int line_no = 0;
  bool ended = false;
  while (!ended) {
    if (pos >= data.size()) throw InputError({file, line_no}, "PLY header has no end_header");
    if (pos > kMaxHeaderBytes) throw InputError({file, line_no}, "PLY header longer than 1 MiB");
    std::size_t end = pos;
    while (end < data.size() && data[end] != '\n') ++end;
    std::string_view line(reinterpret_cast<const char*>(data.data() + pos), end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    const SourceLocation where{file, line_no};
    const auto tok = split_blanks(line);
    if (line_no == 1) {
      if (tok.size() != 1 || tok[0] != "ply")
        throw InputError(where, "not a PLY file (first line must be 'ply')");
      continue;
    }
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (tok.size() != 3 || (tok[2] != "1.0" && tok[2] != "1"))
        throw InputError(where, "expected 'format TYPE 1.0'");
      if (tok[1] == "ascii")
        format = Format::kAscii;
      else if (tok[1] == "binary_little_endian")
        format = Format::kLittle;
      else if (tok[1] == "binary_big_endian")
        format = Format::kBig;
      else
        throw InputError(where, "unknown PLY format '" + std::string(tok[1]) + "'");
    } else if (key == "element") {
      std::uint64_t n = 0;
      if (tok.size() != 3 || std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(), n).ptr !=
                                 tok[2].data() + tok[2].size()) {
        throw InputError(where, "expected 'element NAME COUNT'");
      }
      elements.push_back({std::string(tok[1]), n, line_no, {}});
    } else if (key == "property") {
      if (elements.empty()) throw InputError(where, "property before any element");
      Property p;
      if (tok.size() == 5 && tok[1] == "list") {
        const auto c = parse_type(tok[2]), v = parse_type(tok[3]);
        if (!c || !v || is_float(*c)) throw InputError(where, "bad list property types");
        p = {std::string(tok[4]), true, *c, *v};
      } else if (tok.size() == 3) {
        const auto t = parse_type(tok[1]);
        if (!t) throw InputError(where, "unknown property type '" + std::string(tok[1]) + "'");
        p = {std::string(tok[2]), false, Type::kU8, *t};
      } else {
        throw InputError(where,
                         "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      elements.back().props.push_back(std::move(p));
    } else if (key == "end_header") {
      ended = true;
    } else {
      throw InputError(where, "unknown PLY header line '" + std::string(line.substr(0, 60)) + "'");
    }
  }
  if (!format) throw InputError({file, line_no}, "PLY header has no format line");
  const std::span<const std::uint8_t> body =
      pos <= data.size() ? data.subspan(pos) : std::span<const std::uint8_t>{};
  Values values(body, *format, file);

  // ---- data ----
  TriangleMesh mesh;
  bool have_vertices = false, have_faces = false;
  for (const Element& e : elements) {
    const SourceLocation where{file, e.line};
    // Every instance needs at least this many bytes (binary) or characters (ASCII).
    std::uint64_t min_size = 0;
    for (const Property& p : e.props)
      min_size += *format == Format::kAscii
                      ? 2
                      : static_cast<std::uint64_t>(size_of(p.list ? p.count_type : p.type));
    if (min_size == 0 && e.count > 0)
      throw InputError(where, "element '" + e.name + "' has no properties");
    if (min_size > 0 && e.count > values.remaining() / min_size) {
      throw InputError(
          where, fmt::format("element '{}' declares {} instances but the data holds at most {}",
                             e.name, e.count, values.remaining() / min_size));
    }
    const bool vertex = e.name == "vertex", face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, iv = -1, il = -1;
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      const Property& p = e.props[k];
      const int kk = static_cast<int>(k);
      if (vertex && !p.list && p.name == "x") ix = kk;
      if (vertex && !p.list && p.name == "y") iy = kk;
      if (vertex && !p.list && p.name == "z") iz = kk;
      if (face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) iv = kk;
      if (face && !p.list && p.name == "label") il = kk;
    }
    if (vertex) {
      if (ix < 0 || iy < 0 || iz < 0)
        throw InputError(where, "element 'vertex' needs properties x, y and z");
      if (have_vertices) throw InputError(where, "a second 'vertex' element");
      have_vertices = true;
      mesh.vertices.reserve(e.count);
    }
    if (face) {
      if (iv < 0) throw InputError(where, "element 'face' needs a list property vertex_indices");
      if (!have_vertices) throw InputError(where, "element 'face' before element 'vertex'");
      have_faces = true;
      mesh.triangles.reserve(e.count);
      mesh.labels.reserve(e.count);
    }
    const std::string what = "element '" + e.name + "'";
    std::vector<std::uint32_t> poly;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      Vec3 v{};
      SurfaceLabel label = SurfaceLabel::kUnknown;
      poly.clear();
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const Property& p = e.props[k];
        const int kk = static_cast<int>(k);
        if (p.list) {
          const double n = values.next(p.count_type, what.c_str());
          if (n < 0 || n > static_cast<double>(kMaxPolygon)) {
            throw InputError(
                where, fmt::format("{} instance {}: list length {} out of range", what, i, n));
          }
          for (std::uint64_t j = 0; j < static_cast<std::uint64_t>(n); ++j) {
            const double x = values.next(p.type, what.c_str());
            if (kk != iv) continue;
            if (!(x >= 0 && x < static_cast<double>(mesh.vertices.size()))) {
              throw InputError(
                  where, fmt::format("face {} uses vertex {} of {}", i, x, mesh.vertices.size()));
            }
            poly.push_back(static_cast<std::uint32_t>(x));
          }
        } else {
          const double x = values.next(p.type, what.c_str());
          if (kk == ix)
            v.x = x;
          else if (kk == iy)
            v.y = x;
          else if (kk == iz)
            v.z = x;
          else if (kk == il && x >= 0 && x <= static_cast<double>(SurfaceLabel::kDoor) &&
                   x == std::floor(x)) {
            label = static_cast<SurfaceLabel>(static_cast<int>(x));
          }
        }
      }
      if (vertex) mesh.vertices.push_back(v);
      if (face) {
        for (std::size_t j = 1; j + 1 < poly.size(); ++j) {
          mesh.triangles.push_back({poly[0], poly[j], poly[j + 1]});
          mesh.labels.push_back(label);
        }
      }
    }
  }
  if (!have_faces)
    throw InputError({file}, "PLY has no 'face' element (point clouds are not scenes)");
  return mesh;
}

}  // namespace omtscan
