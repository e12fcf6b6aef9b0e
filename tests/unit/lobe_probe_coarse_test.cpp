// The lobe probe's coarse first look (LobeProbe::upTo with a face size): every
// band it settles at 64^2 samples must get the K, and wherever K > 1 the radius
// and floor, that the full 256^2 probe gives, for lobes from lambert to a near
// mirror and at face sizes from 8 to 512.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "brdf/compiled_brdf.hpp"
#include "core/data_paths.hpp"
#include "gl_test_context.hpp"
#include "render/brdf_loading.hpp"
#include "render/convolution/convolution_definition.hpp"
#include "render/convolution/lobe_probe.hpp"

using namespace ibl;
using namespace ibl::render;

namespace {

struct Case {
  std::string file;
  std::vector<std::string> params;
};

}  // namespace

TEST(LobeProbeCoarse, GivesTheFullProbesDefinitionAtEveryFaceSize) {
  test::glContext();
  const std::vector<Case> cases = {{"lambert.brdf", {}},          {"ggx.brdf", {"alpha=0.5"}},
                                   {"ggx.brdf", {"alpha=0.3"}},   {"ggx.brdf", {"alpha=0.1"}},
                                   {"ggx.brdf", {"alpha=0.01"}},  {"ward_xy.brdf", {"alpha_x=0.3", "alpha_y=0.05"}},
                                   {"ward.brdf", {"alpha=0.01"}}, {"oren_nayar.brdf", {}}};
  int coarseBands = 0, fineBands = 0;
  for (const Case& c : cases) {
    const brdf::CompiledBrdf b = loadRenderBrdf(dataPath("brdfs/" + c.file).string(), c.params);
    const LobeWidth full = measureLobeWidth(b);
    for (const int face : {8, 32, 64, 128, 256, 512}) {
      LobeProbe probe(b);
      const LobeWidth& coarse = probe.upTo(90, face);
      const ConvolutionDefinition want = autoDefinition(full, face, 90), got = autoDefinition(coarse, face, 90);
      const std::string what = c.file + (c.params.empty() ? "" : " " + c.params[0]) + " F=" + std::to_string(face);
      EXPECT_EQ(definitionText(got), definitionText(want)) << what;
      for (std::size_t band = 0; band < kProbeViews; ++band) {
        if (want.cells[band] == 1) {
          ++coarseBands;
          continue;
        }
        ++fineBands;
        EXPECT_EQ(got.radii[band], want.radii[band]) << what << " band " << band;
        EXPECT_EQ(got.floors[band], want.floors[band]) << what << " band " << band;
        EXPECT_EQ(got.testCells[band], want.testCells[band]) << what << " band " << band;
      }
    }
  }
  // Both kinds of band occur: the test sees K = 1 decided coarse and K > 1 taken from the full probe.
  EXPECT_GT(coarseBands, 20);
  EXPECT_GT(fineBands, 20);
}
