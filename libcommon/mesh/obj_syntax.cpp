#include "mesh/obj_syntax.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace ibl::mesh {

namespace {

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool isNumber(std::string_view t) {
  const std::string s(t);
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

// tinyobjloader's own number reader takes "nan" and "inf" for 0: they are caught here.
bool isFinite(std::string_view t) {
  return std::isfinite(std::strtod(std::string(t).c_str(), nullptr));
}

bool isIndex(std::string_view t) {
  int v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size() && v != 0;
}

// v, v/vt, v//vn or v/vt/vn.
bool isFaceVertex(std::string_view t) {
  const auto a = t.find('/');
  if (a == std::string_view::npos) return isIndex(t);
  const auto b = t.find('/', a + 1);
  if (!isIndex(t.substr(0, a))) return false;
  if (b == std::string_view::npos) return isIndex(t.substr(a + 1));
  const auto vt = t.substr(a + 1, b - a - 1);
  return (vt.empty() || isIndex(vt)) && isIndex(t.substr(b + 1));
}

std::string numbersProblem(const std::vector<std::string_view>& tk, std::size_t least, std::size_t most) {
  if (tk.size() - 1 < least || tk.size() - 1 > most)
    return "'" + std::string(tk[0]) + "' takes " + std::to_string(least) + ".." + std::to_string(most) +
           " numbers, got " + std::to_string(tk.size() - 1);
  for (std::size_t k = 1; k < tk.size(); ++k)
    if (!isNumber(tk[k]))
      return "'" + std::string(tk[k]) + "' is not a number";
    else if (!isFinite(tk[k]))
      return "'" + std::string(tk[k]) + "' is not finite (NaN or infinite)";
  return "";
}

std::string lineProblem(std::string_view line) {
  const auto tk = tokens(line);
  if (tk.empty() || tk[0][0] == '#') return "";
  const std::string_view key = tk[0];
  if (key == "v") return numbersProblem(tk, 3, 7);  // x y z [w] or x y z r g b
  if (key == "vn") return numbersProblem(tk, 3, 3);
  if (key == "vt") return numbersProblem(tk, 1, 3);
  if (key == "f") {
    if (tk.size() < 4) return "a face needs at least 3 vertices";
    for (std::size_t k = 1; k < tk.size(); ++k)
      if (!isFaceVertex(tk[k])) return "'" + std::string(tk[k]) + "' is not a face vertex (v, v/vt, v//vn, v/vt/vn)";
    return "";
  }
  for (const char* known : {"o", "g", "s", "usemtl", "mtllib", "l", "p"})
    if (key == known) return "";
  return "unknown statement '" + std::string(key) + "'";
}

}  // namespace

std::string objSyntaxProblem(std::string_view text) {
  std::size_t lineNumber = 0, at = 0;
  while (at <= text.size()) {
    ++lineNumber;
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string problem = lineProblem(text.substr(at, end - at));
    if (!problem.empty()) return "line " + std::to_string(lineNumber) + ": " + problem;
    if (end == text.size()) break;
    at = end + 1;
  }
  return "";
}

}  // namespace ibl::mesh
