#pragma once
// The seed program's single-dash long options (-rendering -ibl -resolution
// -export -samples -passes -theta -phi), rewritten to brdf-render's own before
// CLI11 parses (CLI11 reads `-ibl` as the short flags -i -b -l). `-rendering`
// is the seed's name of --mode.
#include <string>
#include <vector>

namespace ibl::render {

std::vector<std::string> rewriteLegacyArguments(int argc, char** argv);

}  // namespace ibl::render
