#pragma once
// A line-by-line syntax check of OBJ text before tinyobjloader reads it:
// tinyobjloader is lenient (a bad number reads as 0, an unknown line is
// skipped), and brdf-render refuses what it cannot take at face value.
#include <string>
#include <string_view>

namespace ibl::mesh {

// "" when every line is a comment, blank, or a known statement with
// well-formed finite numbers; else "line N: what is wrong".
std::string objSyntaxProblem(std::string_view text);

}  // namespace ibl::mesh
