#pragma once
// A BRDF Explorer `.brdf` file in memory: its parameters and its GLSL blocks,
// each block remembering the line it starts on so driver errors map back.
// The format and where we differ from upstream: docs/brdf-format.md.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ibl::brdf {

enum class ParamType { Float, Bool, Color };

struct Parameter {
  ParamType type = ParamType::Float;
  std::string name;
  int line = 0;                     // line of its definition in the .brdf file
  float min = 0, max = 1;           // Float only
  std::array<float, 3> defaults{};  // Float: [0]; Bool: [0] is 0 or 1; Color: r, g, b
  std::array<float, 3> value{};     // what the shader gets: the default or a --param override
};

// One `::begin X` ... `::end X` block of GLSL.
struct CodeBlock {
  std::string kind;   // "shader", "sampling" or "isFunc"
  int firstLine = 0;  // file line of the block's first code line
  std::string text;
};

struct BrdfFile {
  std::string displayName;  // the path as given: what messages call the file
  std::vector<Parameter> parameters;
  std::vector<CodeBlock> blocks;  // in file order

  const Parameter* find(const std::string& name) const;
  Parameter* find(const std::string& name);
  // The blocks compiled into shaders: "shader" and "sampling" (isFunc is kept, not compiled).
  std::vector<const CodeBlock*> compiledBlocks() const;
};

// Parses text; every bad input throws ToolError("", "name:line: what is wrong").
BrdfFile parseBrdfText(const std::string& displayName, const std::string& text);
// The file's bytes, or a ToolError naming it.
std::string readBrdfBytes(const std::string& path);

// Applies `name=value` (a float, 0/1/true/false, or r,g,b); errors name the
// parameter's line, or the file when there is no such parameter.
void applyOverride(BrdfFile& file, const std::string& assignment);

std::string typeName(ParamType type);

}  // namespace ibl::brdf
