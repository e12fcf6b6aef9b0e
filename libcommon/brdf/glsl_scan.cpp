#include "brdf/glsl_scan.hpp"

#include <cctype>

namespace ibl::brdf {

namespace {

struct Token {
  std::string text;
  int line;
};

bool identStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool identChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Tokens of one block (identifiers, numbers, single punctuation); #define names go straight to `names`.
std::vector<Token> tokenize(const CodeBlock& block, GlobalScan& scan) {
  std::vector<Token> out;
  const std::string& s = block.text;
  int line = block.firstLine;
  bool lineStart = true;
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '\n') {
      ++line, ++i, lineStart = true;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
      continue;
    }
    if (s.compare(i, 2, "/*") == 0) {
      const auto end = s.find("*/", i + 2);
      const std::size_t stop = end == std::string::npos ? s.size() : end + 2;
      for (; i < stop; ++i) line += s[i] == '\n';
      continue;
    }
    if (c == '#' && lineStart) {  // a preprocessor line, with backslash continuations
      std::size_t e = i;
      while (e < s.size() && !(s[e] == '\n' && s[e - 1] != '\\')) ++e;
      const std::string directive = s.substr(i + 1, e - i - 1);
      std::size_t p = directive.find_first_not_of(" \t");
      if (p != std::string::npos && directive.compare(p, 6, "define") == 0) {
        p = directive.find_first_not_of(" \t", p + 6);
        std::size_t q = p;
        while (q < directive.size() && identChar(directive[q])) ++q;
        if (p != std::string::npos && q > p) scan.names.emplace(directive.substr(p, q - p), line);
      }
      for (; i < e; ++i) line += s[i] == '\n';
      continue;
    }
    lineStart = false;
    std::size_t e = i + 1;
    if (identStart(c))
      while (e < s.size() && identChar(s[e])) ++e;
    else if (std::isdigit(static_cast<unsigned char>(c)))
      while (e < s.size() && (identChar(s[e]) || s[e] == '.')) ++e;
    out.push_back({s.substr(i, e - i), line});
    i = e;
  }
  return out;
}

bool isQualifierOrType(const std::string& t) {
  static const char* words[] = {"const", "uniform", "float", "int",     "uint", "bool", "double",
                                "vec2",  "vec3",    "vec4",  "mat2",    "mat3", "mat4", "ivec2",
                                "ivec3", "ivec4",   "highp", "mediump", "lowp"};
  for (const char* w : words)
    if (t == w) return true;
  return false;
}

}  // namespace

GlobalScan scanGlobals(const BrdfFile& file) {
  GlobalScan scan;
  for (const CodeBlock* block : file.compiledBlocks()) {
    const std::vector<Token> toks = tokenize(*block, scan);
    // The '(' each ')' closes (npos when none), found in one pass: searching backwards
    // from every body's ')' instead made `)) {}` repeated quadratic (30 s for 1 MB).
    std::vector<std::size_t> opening(toks.size(), std::string::npos), open;
    for (std::size_t i = 0; i < toks.size(); ++i) {
      if (toks[i].text == "(") open.push_back(i);
      if (toks[i].text == ")" && !open.empty()) opening[i] = open.back(), open.pop_back();
    }
    int braces = 0, parens = 0;
    bool inDeclaration = false;  // after a type at global scope, until ';' or a function body
    for (std::size_t i = 0; i < toks.size(); ++i) {
      const std::string& t = toks[i].text;
      if (t == "{") {
        if (braces == 0 && parens == 0 && i > 0 && toks[i - 1].text == ")") {
          // A function body: `name (` before the matching parenthesis.
          const std::size_t j = opening[i - 1];
          if (j != std::string::npos && j > 0 && identStart(toks[j - 1].text[0]))
            scan.functions.emplace(toks[j - 1].text, toks[j - 1].line);
        }
        ++braces, inDeclaration = false;
      } else if (t == "}") {
        braces = braces > 0 ? braces - 1 : 0;
      } else if (t == "(") {
        ++parens;
      } else if (t == ")") {
        parens = parens > 0 ? parens - 1 : 0;
      } else if (braces == 0 && parens == 0) {
        if (t == ";") {
          inDeclaration = false;
        } else if (isQualifierOrType(t)) {
          inDeclaration = true;
        } else if (inDeclaration && identStart(t[0]) && i + 1 < toks.size()) {
          // `type NAME =`, `type NAME;`, `type NAME,` or `type NAME[`, and `, NAME` later in the list.
          const std::string& next = toks[i + 1].text;
          const std::string& prev = toks[i - 1].text;
          if ((isQualifierOrType(prev) || prev == ",") && (next == "=" || next == ";" || next == "," || next == "["))
            scan.names.emplace(t, toks[i].line);
        }
      }
    }
  }
  return scan;
}

}  // namespace ibl::brdf
