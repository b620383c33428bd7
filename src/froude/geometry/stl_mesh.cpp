#include "froude/geometry/stl_mesh.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "froude/io/input_error.hpp"

namespace froude {
namespace {

// Merges vertices with bit-identical coordinates (after turning -0 into +0).
class VertexMerger {
public:
  explicit VertexMerger(TriangleMesh& m) : m_(m) {}
  std::uint32_t add(std::array<double, 3> p) {
    for (double& c : p) c += 0.0;
    Key k;
    std::memcpy(k.bits, p.data(), sizeof k.bits);
    const auto [it, inserted] = index_.try_emplace(k, std::uint32_t(m_.vertices.size()));
    if (inserted) m_.vertices.push_back(p);
    return it->second;
  }
  void triangle(const std::array<std::uint32_t, 3>& t) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++m_.degenerate_dropped;
    else m_.triangles.push_back(t);
  }

private:
  struct Key {
    std::uint64_t bits[3];
    bool operator==(const Key& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9e3779b97f4a7c15ULL;
      for (auto b : k.bits) h = (h ^ b) * 0x100000001b3ULL;
      return std::size_t(h ^ (h >> 32));
    }
  };
  TriangleMesh& m_;
  std::unordered_map<Key, std::uint32_t, Hash> index_;
};

constexpr std::size_t kBinaryHeader = 84, kBinaryTriangle = 50;

bool looks_binary(std::string_view b) {
  if (b.size() < kBinaryHeader) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, b.data() + 80, 4);
  return b.size() == kBinaryHeader + kBinaryTriangle * std::size_t(n);
}

TriangleMesh parse_binary(std::string_view b, const std::string& label) {
  TriangleMesh m;
  m.binary = true;
  VertexMerger merge(m);
  const std::size_t n = (b.size() - kBinaryHeader) / kBinaryTriangle;
  for (std::size_t t = 0; t < n; ++t) {
    const char* rec = b.data() + kBinaryHeader + t * kBinaryTriangle + 12; // skip the normal
    std::array<std::uint32_t, 3> tri{};
    for (int v = 0; v < 3; ++v) {
      float c[3];
      std::memcpy(c, rec + 12 * v, 12);
      if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
        throw InputError(fmt::format("{}: triangle {}: vertex {} has a non-finite coordinate", label, t + 1, v + 1));
      tri[v] = merge.add({double(c[0]), double(c[1]), double(c[2])});
    }
    merge.triangle(tri);
  }
  return m;
}

// Whitespace-separated words of an ASCII STL, with their line numbers.
class Words {
public:
  Words(std::string_view text, const std::string& label) : s_(text), label_(label) {}
  bool done() {
    skip_space();
    return pos_ >= s_.size();
  }
  std::string_view next(const char* expected) {
    if (done()) {
      line_ = word_line_; // the end of the file is reported at the last line with a word
      fail(fmt::format("expected {}, got the end of the file", expected));
    }
    word_line_ = line_;
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !is_space(s_[pos_])) ++pos_;
    return s_.substr(start, pos_ - start);
  }
  void expect(std::string_view word) {
    const std::string_view w = next(fmt::format("'{}'", word).c_str());
    if (w != word) fail(fmt::format("expected '{}', got '{}'", word, shorten(w)));
  }
  double number(const char* what) {
    const std::string_view w = next(what);
    double v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v))
      fail(fmt::format("expected {} (a finite number), got '{}'", what, shorten(w)));
    return v;
  }
  void skip_line() {
    while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
  }
  [[noreturn]] void fail(const std::string& msg) const {
    throw InputError(fmt::format("{}:{}: {}", label_, line_, msg));
  }
  // A word as quoted in a message: at most 40 characters, control bytes shown as '?'.
  static std::string shorten(std::string_view w) {
    std::string s(w.substr(0, 40));
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    return w.size() > 40 ? s + "..." : s;
  }

private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view s_;
  const std::string& label_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t word_line_ = 1;
};

TriangleMesh parse_ascii(std::string_view text, const std::string& label) {
  TriangleMesh m;
  VertexMerger merge(m);
  Words w(text, label);
  // One or more "solid NAME ... endsolid NAME" blocks (the names are free text to the line end).
  while (!w.done()) {
    w.expect("solid");
    w.skip_line();
    for (;;) {
      const std::string_view word = w.next("'facet' or 'endsolid'");
      if (word == "endsolid") {
        w.skip_line();
        break;
      }
      if (word != "facet") w.fail(fmt::format("expected 'facet' or 'endsolid', got '{}'", Words::shorten(word)));
      w.expect("normal");
      for (const char* c : {"the normal's x", "the normal's y", "the normal's z"}) w.number(c);
      w.expect("outer");
      w.expect("loop");
      std::array<std::uint32_t, 3> tri{};
      for (int v = 0; v < 3; ++v) {
        w.expect("vertex");
        std::array<double, 3> p{};
        p[0] = w.number("a vertex x");
        p[1] = w.number("a vertex y");
        p[2] = w.number("a vertex z");
        tri[v] = merge.add(p);
      }
      w.expect("endloop");
      w.expect("endfacet");
      merge.triangle(tri);
    }
  }
  return m;
}

} // namespace

TriangleMesh parse_stl(std::string_view bytes, const std::string& label) {
  TriangleMesh m;
  if (looks_binary(bytes)) {
    m = parse_binary(bytes, label);
  } else {
    std::size_t i = 0;
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    if (bytes.substr(i, 5) != "solid")
      throw InputError(fmt::format("{}: not an STL file: neither binary (84 + 50 x N bytes, N given at byte 80) nor "
                                   "ASCII (starting with 'solid')",
                                   label));
    m = parse_ascii(bytes, label);
  }
  if (m.triangles.empty()) throw InputError(fmt::format("{}: the mesh has no (non-degenerate) triangles", label));
  return m;
}

TriangleMesh read_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read the STL file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot read the STL file", path));
  const std::string bytes = ss.str();
  return parse_stl(bytes, path);
}

MeshProperties mesh_properties(const TriangleMesh& m) {
  MeshProperties p;
  for (int a = 0; a < 3; ++a) { p.lo[a] = INFINITY; p.hi[a] = -INFINITY; }
  for (const auto& v : m.vertices)
    for (int a = 0; a < 3; ++a) { p.lo[a] = std::min(p.lo[a], v[a]); p.hi[a] = std::max(p.hi[a], v[a]); }
  // Edge use: key (lo, hi) vertex indices -> uses walking lo->hi and hi->lo.
  std::unordered_map<std::uint64_t, std::array<std::uint32_t, 2>> edges;
  edges.reserve(m.triangles.size() * 2);
  double c[3] = {0, 0, 0};
  double s2[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}; // second moment about the origin
  for (const auto& t : m.triangles) {
    const auto& a = m.vertices[t[0]];
    const auto& b = m.vertices[t[1]];
    const auto& d = m.vertices[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    p.area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    // Signed volume of the tetrahedron (origin, a, b, d) and its centroid (divergence theorem).
    const double v6 = a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
                      a[2] * (b[0] * d[1] - b[1] * d[0]);
    p.volume += v6 / 6.0;
    for (int k = 0; k < 3; ++k) c[k] += v6 / 6.0 * (a[k] + b[k] + d[k]) / 4.0;
    // Tetrahedron (0, a, b, d): integral x x^T dV = det / 120 (a a^T + b b^T + d d^T + s s^T), s = a + b + d.
    const double sum[3] = {a[0] + b[0] + d[0], a[1] + b[1] + d[1], a[2] + b[2] + d[2]};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        s2[i][j] += v6 / 120.0 * (a[i] * a[j] + b[i] * b[j] + d[i] * d[j] + sum[i] * sum[j]);
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t i = t[e], j = t[(e + 1) % 3];
      const std::uint64_t key = (std::uint64_t(std::min(i, j)) << 32) | std::max(i, j);
      ++edges[key][i < j ? 0 : 1];
    }
  }
  for (const auto& [key, use] : edges) {
    const std::uint32_t total = use[0] + use[1];
    if (total == 1) ++p.boundary_edges;
    else if (total > 2) ++p.non_manifold_edges;
    else if (use[0] != 1) ++p.flipped_edges;
  }
  if (p.volume != 0)
    for (int k = 0; k < 3; ++k) p.centroid[k] = c[k] / p.volume;
  // Parallel-axis shift to the centroid.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.second_moment[i][j] = s2[i][j] - p.volume * p.centroid[i] * p.centroid[j];
  return p;
}

MassProperties mass_properties(const MeshProperties& p, double density) {
  MassProperties mp;
  const double v = std::fabs(p.volume), sign = p.volume < 0 ? -1.0 : 1.0; // inward normals: same body
  mp.mass = density * v;
  for (int k = 0; k < 3; ++k) mp.cog[k] = p.centroid[k];
  const double trace = p.second_moment[0][0] + p.second_moment[1][1] + p.second_moment[2][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      mp.inertia[i][j] = sign * density * ((i == j ? trace : 0.0) - p.second_moment[i][j]);
  return mp;
}

} // namespace froude
