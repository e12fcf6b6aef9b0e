#pragma once
// Where the project's data (shaders/, envmaps/, brdfs/, calibration/) lives at run time:
// $BRDFIBL_DATA_DIR if set, else <folder of the executable>/../share/brdf-ibl.
// Never the working directory, so tools run from anywhere (Make, batch jobs).
#include <filesystem>

namespace ibl {

std::filesystem::path executablePath();
std::filesystem::path dataDir();
std::filesystem::path dataPath(const std::filesystem::path& relative);

}  // namespace ibl
