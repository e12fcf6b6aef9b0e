#pragma once
// Measured data as a CompiledBrdf: the table's lookup (shaders/measured/) takes
// the place of the user's BRDF function, and the table reaches the GPU through
// CompiledBrdf::uploadTextures, so every render mode and --check work unchanged.
#include <string>

#include "brdf/compiled_brdf.hpp"

namespace ibl::measured {

enum class MeasuredSampling { Cosine, Tabulated };
MeasuredSampling parseMeasuredSampling(const std::string& name);  // cosine | tabulated, else ToolError

struct MeasuredOptions {
  MeasuredSampling sampling = MeasuredSampling::Cosine;
  std::string samplingCache;  // tabulated: the cache file ("" = next to the data, <file>.sampling)
};

// .binary (MERL) or .dat (MIT CSAIL anisotropic)
bool isMeasuredPath(const std::string& path);

// Reads and checks the file; reports missing entries on stderr unless quiet.
brdf::CompiledBrdf loadMeasuredBrdf(const std::string& path, const MeasuredOptions& options = {}, bool quiet = true);

}  // namespace ibl::measured
