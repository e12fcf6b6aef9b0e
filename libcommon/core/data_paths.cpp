#include "core/data_paths.hpp"

#include <cstdlib>

#include "core/error.hpp"

namespace ibl {

namespace fs = std::filesystem;

fs::path executablePath() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw ToolError("/proc/self/exe", "cannot locate the running executable: " + ec.message());
  return exe;
}

fs::path dataDir() {
  if (const char* env = std::getenv("BRDFIBL_DATA_DIR"); env && *env) {
    fs::path dir(env);
    if (!fs::is_directory(dir)) throw ToolError(dir.string(), "BRDFIBL_DATA_DIR does not name a folder");
    return dir;
  }
  fs::path dir = executablePath().parent_path().parent_path() / "share" / "brdf-ibl";
  if (!fs::is_directory(dir))
    throw ToolError(dir.string(), "data folder not found next to the executable; set BRDFIBL_DATA_DIR");
  return dir;
}

fs::path dataPath(const fs::path& relative) {
  fs::path p = dataDir() / relative;
  if (!fs::exists(p)) throw ToolError(p.string(), "data file not found");
  return p;
}

}  // namespace ibl
