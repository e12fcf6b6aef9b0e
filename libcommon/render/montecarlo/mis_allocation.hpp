#pragma once
// --mis-env-fraction auto: which share of two-sample mis's samples to draw from
// the environment (docs/brdf-render.md, "MIS allocation"). The renderer draws a
// short probe image at each candidate fraction (probeSettings) and keeps the
// fraction whose estimated relative variance times cost per sample is least
// (chooseMisEnvFraction). The costs come from a fixed model (kMisSampleCost), never
// from a timer, so the choice depends on the seed only: the same seed still gives
// the same image.
#include <string>
#include <vector>

#include "render/accumulation.hpp"
#include "render/montecarlo/mis_cost_model.hpp"
#include "render/render_settings.hpp"

namespace ibl::render {

// The fractions tried, in [1/16, 15/16]: at least one sample in 16 from each technique
// keeps MIS's safety net for what the probe did not see (a small bright light, a narrow lobe).
const std::vector<double>& misProbeFractions();

// The probe's settings: at most 64 pixels on the long side, 32 samples (two of each
// technique per pixel at the extreme fractions, so both variances are estimated), one
// pass, two-sample, its own seed.
RenderSettings misProbeSettings(const RenderSettings& settings);

// CONVENTIONS' relMSE expected at the probe's spp: the mean over object pixels and RGB
// of the variance of the mean / (mean^2 + 0.01).
double misProbeRelativeVariance(const Accumulation& accumulation);

struct MisChoice {
  double fraction = 0.5;
  std::vector<double> relativeVariance;  // one per misProbeFractions(), same order
  // "F:relVar ..." for the metadata (brdfibl:misProbe).
  std::string report() const;
};

// The least relative variance x cost.at(F) (the inverse of the efficiency at equal time);
// ties go to the fraction nearest 1/2.
MisChoice chooseMisEnvFraction(const std::vector<double>& relativeVariance, const MisSampleCost& cost);

}  // namespace ibl::render
