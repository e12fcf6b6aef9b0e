#include "brdf/brdf_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/file_bytes.hpp"

namespace ibl::brdf {

namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw ToolError("", file + ":" + std::to_string(line) + ": " + what);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\f\v");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\f\v");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string t; in >> t;) {
    if (t[0] == '#') break;  // a trailing comment
    out.push_back(t);
  }
  return out;
}

// Strict: the whole token is a finite decimal number ("1", "-0.5", "1e-4", ".5", "+2").
std::optional<float> parseNumber(std::string token) {
  if (!token.empty() && token[0] == '+') token.erase(0, 1);
  if (token.empty() || token[0] == '+') return std::nullopt;
  float v = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, v, std::chars_format::general);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string formatFloat(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

class Parser {
 public:
  Parser(std::string name, const std::string& text) : name_(std::move(name)) {
    std::string line;
    std::istringstream in(text);
    while (std::getline(in, line)) lines_.push_back(line);
  }

  BrdfFile parse() {
    BrdfFile file;
    file.displayName = name_;
    if (lines_.empty()) fail(name_, 1, "empty file; the first line must be 'analytic'");
    std::string first = lines_[0];
    if (first.rfind("\xEF\xBB\xBF", 0) == 0) first.erase(0, 3);  // UTF-8 byte-order mark
    if (trim(first) != "analytic")
      fail(name_, 1, "the first line must be 'analytic' (found '" + trim(first).substr(0, 40) + "')");
    std::map<std::string, int> blockLines;
    for (std::size_t i = 1; i < lines_.size(); ++i) {
      const int lineNo = static_cast<int>(i) + 1;
      const std::string t = trim(lines_[i]);
      if (t.empty() || t[0] == '#') continue;
      const auto words = tokens(t);
      if (words[0] == "::end") fail(name_, lineNo, "'" + t + "' without a matching ::begin");
      if (words[0] != "::begin")
        fail(name_, lineNo,
             "unexpected text outside a block (expected ::begin parameters, shader, sampling or isFunc, or a # "
             "comment)");
      if (words.size() != 2) fail(name_, lineNo, "expected '::begin NAME'");
      const std::string kind = words[1];
      if (kind != "parameters" && kind != "shader" && kind != "sampling" && kind != "isFunc")
        fail(name_, lineNo, "unknown block '" + kind + "' (expected parameters, shader, sampling or isFunc)");
      if (auto it = blockLines.find(kind); it != blockLines.end())
        fail(name_, lineNo,
             "second ::begin " + kind + " block (the first is at line " + std::to_string(it->second) + ")");
      blockLines[kind] = lineNo;
      i = kind == "parameters" ? parseParameters(i, file) : parseCode(i, kind, file);
    }
    return file;
  }

 private:
  // Returns the index of the block's ::end line.
  std::size_t findEnd(std::size_t begin, const std::string& kind, bool code) {
    for (std::size_t i = begin + 1; i < lines_.size(); ++i) {
      const std::string t = trim(lines_[i]);
      if (t.rfind("::", 0) != 0) continue;
      const auto words = tokens(t);
      const int lineNo = static_cast<int>(i) + 1;
      if (words[0] == "::begin")
        fail(name_, lineNo,
             "'" + t + "' inside the " + kind + " block opened at line " + std::to_string(begin + 1) +
                 " (blocks do not nest)");
      if (words[0] == "::end") {
        if (words.size() == 2 && words[1] == kind) return i;
        fail(name_, lineNo,
             "'" + t + "' does not close the " + kind + " block opened at line " + std::to_string(begin + 1) +
                 " (expected '::end " + kind + "')");
      }
      if (!code) fail(name_, lineNo, "unknown directive '" + t + "'");
    }
    fail(name_, static_cast<int>(begin) + 1, "::begin " + kind + " is never closed (no '::end " + kind + "')");
  }

  std::size_t parseCode(std::size_t begin, const std::string& kind, BrdfFile& file) {
    const std::size_t end = findEnd(begin, kind, true);
    CodeBlock block{kind, static_cast<int>(begin) + 2, ""};
    for (std::size_t i = begin + 1; i < end; ++i) block.text += lines_[i] + "\n";
    file.blocks.push_back(std::move(block));
    return end;
  }

  float number(const std::string& token, int lineNo, const std::string& what) {
    const auto v = parseNumber(token);
    if (!v) fail(name_, lineNo, "malformed number '" + token + "' for " + what);
    return *v;
  }

  std::size_t parseParameters(std::size_t begin, BrdfFile& file) {
    const std::size_t end = findEnd(begin, "parameters", false);
    for (std::size_t i = begin + 1; i < end; ++i) {
      const int lineNo = static_cast<int>(i) + 1;
      const std::string t = trim(lines_[i]);
      if (t.empty() || t[0] == '#') continue;
      const auto w = tokens(t);
      Parameter p;
      p.line = lineNo;
      if (w[0] == "float") {
        if (w.size() != 5) fail(name_, lineNo, "expected 'float NAME MIN MAX DEFAULT'");
        p.type = ParamType::Float;
      } else if (w[0] == "bool") {
        if (w.size() != 3) fail(name_, lineNo, "expected 'bool NAME 0|1'");
        p.type = ParamType::Bool;
      } else if (w[0] == "color") {
        if (w.size() != 5) fail(name_, lineNo, "expected 'color NAME R G B'");
        p.type = ParamType::Color;
      } else {
        fail(name_, lineNo, "unknown parameter type '" + w[0] + "' (expected float, bool or color)");
      }
      p.name = w.size() > 1 ? w[1] : "";
      if (!isIdentifier(p.name)) fail(name_, lineNo, "parameter name '" + p.name + "' is not a GLSL identifier");
      if (p.name.rfind("gl_", 0) == 0 || p.name.rfind("ibl_", 0) == 0 || p.name.find("__") != std::string::npos)
        fail(name_, lineNo, "parameter name '" + p.name + "' is reserved (gl_ and ibl_ prefixes, double underscores)");
      if (const Parameter* prev = file.find(p.name))
        fail(name_, lineNo,
             "duplicate parameter '" + p.name + "' (first defined at line " + std::to_string(prev->line) + ")");
      const std::string what = "parameter '" + p.name + "'";
      if (p.type == ParamType::Float) {
        p.min = number(w[2], lineNo, what + " (min)");
        p.max = number(w[3], lineNo, what + " (max)");
        p.defaults[0] = number(w[4], lineNo, what + " (default)");
        if (p.min > p.max) fail(name_, lineNo, what + ": min " + w[2] + " is greater than max " + w[3]);
        if (p.defaults[0] < p.min || p.defaults[0] > p.max)
          fail(name_, lineNo, what + ": default " + w[4] + " is outside [" + w[2] + ", " + w[3] + "]");
      } else if (p.type == ParamType::Bool) {
        if (w[2] != "0" && w[2] != "1") fail(name_, lineNo, what + ": a bool is 0 or 1 (found '" + w[2] + "')");
        p.defaults[0] = w[2] == "1" ? 1.0f : 0.0f;
      } else {
        for (int c = 0; c < 3; ++c) p.defaults[c] = number(w[2 + c], lineNo, what + " (colour component)");
      }
      p.value = p.defaults;
      file.parameters.push_back(std::move(p));
    }
    return end;
  }

  std::string name_;
  std::vector<std::string> lines_;
};

}  // namespace

const Parameter* BrdfFile::find(const std::string& name) const {
  for (const Parameter& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

Parameter* BrdfFile::find(const std::string& name) {
  return const_cast<Parameter*>(static_cast<const BrdfFile*>(this)->find(name));
}

std::vector<const CodeBlock*> BrdfFile::compiledBlocks() const {
  std::vector<const CodeBlock*> out;
  for (const CodeBlock& b : blocks)
    if (b.kind != "isFunc") out.push_back(&b);
  return out;
}

std::string typeName(ParamType type) {
  switch (type) {
    case ParamType::Float:
      return "float";
    case ParamType::Bool:
      return "bool";
    case ParamType::Color:
      return "color";
  }
  return "?";
}

BrdfFile parseBrdfText(const std::string& displayName, const std::string& text) {
  if (text.find('\0') != std::string::npos) {
    const auto before = text.substr(0, text.find('\0'));
    fail(displayName, 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n')),
         "NUL byte: not a text file");
  }
  return Parser(displayName, text).parse();
}

std::string readBrdfBytes(const std::string& path) {
  return std::string(FileBytes(path, "BRDF file").view());
}

namespace {

void applyOverrideOrThrow(BrdfFile& file, const std::string& assignment) {
  const std::string opt = "--param " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw ToolError(file.displayName, opt + ": expected name=value");
  const std::string name = trim(assignment.substr(0, eq)), text = trim(assignment.substr(eq + 1));
  Parameter* p = file.find(name);
  if (!p) {
    std::string known;
    for (const Parameter& q : file.parameters) known += (known.empty() ? "" : ", ") + q.name;
    throw ToolError(file.displayName,
                    opt + ": no parameter '" + name + "' (parameters: " + (known.empty() ? "none" : known) + ")");
  }
  const int line = p->line;
  if (p->type == ParamType::Float) {
    const auto v = parseNumber(text);
    if (!v) fail(file.displayName, line, opt + ": malformed number '" + text + "'");
    if (*v < p->min || *v > p->max)
      fail(file.displayName, line,
           opt + ": outside the range [" + formatFloat(p->min) + ", " + formatFloat(p->max) + "] of '" + name + "'");
    p->value[0] = *v;
  } else if (p->type == ParamType::Bool) {
    if (text == "1" || text == "true")
      p->value[0] = 1;
    else if (text == "0" || text == "false")
      p->value[0] = 0;
    else
      fail(file.displayName, line, opt + ": a bool is 0, 1, true or false");
  } else {
    std::array<float, 3> c{};
    std::istringstream in(text);
    std::string part;
    int n = 0;
    while (std::getline(in, part, ',')) {
      const auto v = parseNumber(trim(part));
      if (n >= 3 || !v) fail(file.displayName, line, opt + ": a colour is r,g,b (three numbers)");
      c[n++] = *v;
    }
    if (n != 3) fail(file.displayName, line, opt + ": a colour is r,g,b (three numbers)");
    p->value = c;
  }
}

}  // namespace

void applyOverride(BrdfFile& file, const std::string& assignment) {
  try {
    applyOverrideOrThrow(file, assignment);
  } catch (const ToolError& e) {
    throw ToolError(e.file(), e.what(), kExitUsage);  // a bad --param is a bad command line
  }
}

}  // namespace ibl::brdf
