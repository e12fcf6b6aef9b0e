#pragma once
// Loads the OpenImageIO plug-in on first use (see oiio_plugin_api.hpp):
// $BRDFIBL_PLUGIN_DIR, else <executable>/../lib/brdf-ibl/.
#include <filesystem>

#include "image/oiio_plugin_api.hpp"

namespace ibl {

// Throws ToolError(file, ...) naming the file that needed it when the plug-in cannot be loaded.
const OiioPlugin& oiioPlugin(const std::filesystem::path& neededFor);

}  // namespace ibl
