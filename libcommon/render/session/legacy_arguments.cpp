#include "render/session/legacy_arguments.hpp"

#include <map>

namespace ibl::render {

std::vector<std::string> rewriteLegacyArguments(int argc, char** argv) {
  static const std::map<std::string, std::string> aliases{
      {"-rendering", "--mode"},  {"-ibl", "--ibl"},       {"-resolution", "--resolution"}, {"-export", "--export"},
      {"-samples", "--samples"}, {"-passes", "--passes"}, {"-theta", "--theta"},           {"-phi", "--phi"}};
  std::vector<std::string> out;
  bool positionalOnly = false;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (i > 0 && !positionalOnly) {
      if (a == "--") {
        positionalOnly = true;
      } else {
        const auto eq = a.find('=');
        const auto it = aliases.find(a.substr(0, eq));
        if (it != aliases.end()) a = it->second + (eq == std::string::npos ? "" : a.substr(eq));
      }
    }
    out.push_back(a);
  }
  return out;
}

}  // namespace ibl::render
