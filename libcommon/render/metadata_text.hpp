#pragma once
// How a number is written into a render's EXR metadata: 9 significant digits,
// the same in every key any part of the renderer writes.
#include <string>

namespace ibl::render {

std::string metadataNumber(double value);

}  // namespace ibl::render
