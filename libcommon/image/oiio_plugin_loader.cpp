#include "image/oiio_plugin_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>

#include "core/data_paths.hpp"
#include "core/error.hpp"

namespace ibl {

namespace {

std::filesystem::path pluginPath() {
  if (const char* env = std::getenv("BRDFIBL_PLUGIN_DIR"); env && *env)
    return std::filesystem::path(env) / "brdfibl_oiio.so";
  return executablePath().parent_path().parent_path() / "lib" / "brdf-ibl" / "brdfibl_oiio.so";
}

}  // namespace

const OiioPlugin& oiioPlugin(const std::filesystem::path& neededFor) {
  static std::once_flag once;
  static const OiioPlugin* plugin = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    const std::filesystem::path path = pluginPath();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: lives as long as the process
    if (!handle) {
      const char* err = dlerror();
      failure = "cannot load the OpenImageIO plug-in " + path.string() + ": " + (err ? err : "unknown error");
      return;
    }
    auto entry = reinterpret_cast<const OiioPlugin* (*)()>(dlsym(handle, kOiioPluginEntry));
    const OiioPlugin* candidate = entry ? entry() : nullptr;
    if (!candidate || candidate->abiVersion != kOiioPluginAbi) {
      failure = path.string() + " is not this build's OpenImageIO plug-in (rebuild it)";
      return;
    }
    plugin = candidate;
  });
  if (!plugin) throw ToolError(neededFor.string(), "this format needs OpenImageIO: " + failure);
  return *plugin;
}

}  // namespace ibl
