#pragma once
// What brdf-render writes: the EXR (linear RGBA, metadata brdfibl:*), the PNG
// (the EXR exposed by 2^EV and sRGB-encoded) and, with --variance, the
// per-pixel variance of the mean as <name>.variance.exr.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace ibl::render {

// PATH without an extension: PATH.exr and PATH.png; with .exr or .png: that file only.
// ToolError for another extension.
std::vector<std::filesystem::path> exportFiles(const std::filesystem::path& exportPath);

// exportFiles, each declared as an output of the run for `owner` (core/output_guard: not an
// input, not another BRDF's file), with PATH.variance.exr and the mode's companions (their
// suffixes: PATH.mis-allocation.exr) when variance; ToolError (usage) for --variance without
// an EXR to write it beside.
std::vector<std::filesystem::path> declareExportFiles(const std::filesystem::path& exportPath, bool variance,
                                                      const std::string& owner,
                                                      const std::vector<std::string>& companions = {});

// The sRGB transfer function of a linear value, clamped to [0, 1] first.
float srgbEncode(float linear);

// RGBA, each colour value times 2^exposure and sRGB-encoded, alpha kept: ready for an 8-bit writer.
Image toneMapped(const Image& linear, double exposureEv);

// Writes the files of exportFiles (atomically each); variance, when not null, next to the EXR
// with the companions (suffix, image: the colour's metadata under the image's own).
void writeRenderOutputs(const std::filesystem::path& exportPath, const Image& colour, const Image* variance,
                        double exposureEv, const std::map<std::string, Image>& companions = {});

}  // namespace ibl::render
