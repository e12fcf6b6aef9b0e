#include "image/oiio_plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "core/address_space.hpp"
#include "core/data_paths.hpp"
#include "core/error.hpp"

namespace ibl {

namespace {

std::filesystem::path pluginPath() {
  if (const char* env = std::getenv("BRDFIBL_PLUGIN_DIR"); env && *env)
    return std::filesystem::path(env) / "brdfibl_oiio.so";
  return executablePath().parent_path().parent_path() / "lib" / "brdf-ibl" / "brdfibl_oiio.so";
}

// What OpenImageIO needs beside the pixels, each time it is used: a thread per core (its
// pool, and log4cplus's as it loads) and room for a file's header. It cannot run short
// of it safely: it aborts on worker threads and inside noexcept calls.
std::size_t workingAddressSpace() {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return (std::size_t(192) << 20) + 2 * cores * threadStackBytes();
}

// What loading the plug-in maps: OpenImageIO and its libraries, about 430 MB of address
// space on Debian 12 (measured), and then its working room.
std::size_t pluginAddressSpace() {
  return (std::size_t(448) << 20) + workingAddressSpace();
}

}  // namespace

const OiioPlugin& oiioPlugin(const std::filesystem::path& neededFor) {
  static std::once_flag once;
  static const OiioPlugin* plugin = nullptr;
  static std::string failure;
  static bool outOfMemory = false;
  std::call_once(once, [] {
    const std::filesystem::path path = pluginPath();
    if (!addressSpaceAvailable(pluginAddressSpace())) {
      outOfMemory = true;
      failure = addressSpaceShortage("loading the OpenImageIO plug-in", pluginAddressSpace());
      return;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: lives as long as the process
    if (!handle) {
      const char* said = dlerror();
      const std::string err = said ? said : "";
      // The loader cannot map a library when the address space runs out mid-way.
      outOfMemory = err.find("failed to map segment") != std::string::npos ||
                    err.find("Cannot allocate memory") != std::string::npos;
      failure =
          (outOfMemory ? "out of memory loading the OpenImageIO plug-in " : "cannot load the OpenImageIO plug-in ") +
          path.string() + ": " + (err.empty() ? "unknown error" : err);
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
  if (!plugin) throw ToolError(neededFor.string(), (outOfMemory ? "" : "this format needs OpenImageIO: ") + failure);
  if (!addressSpaceAvailable(workingAddressSpace()))
    throw ToolError(neededFor.string(), addressSpaceShortage("OpenImageIO", workingAddressSpace()));
  return *plugin;
}

}  // namespace ibl
