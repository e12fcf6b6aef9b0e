#pragma once
// Seeing a render converge and never losing it (docs/brdf-render.md):
// --checkpoint-every N writes the image reached every N passes to
// PATH.checkpoint.exr (atomically, marked incomplete), --preview shows each
// pass in a window, and SIGINT/SIGTERM (core/interrupt) stop the render after
// the pass in flight, whose image then goes to the checkpoint file too.
// The final names (PATH.exr, PATH.png) only ever hold a complete render, so
// Make never takes a stopped one for finished; the checkpoint is removed once
// the final files are in place.
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "image/image.hpp"
#include "render/accumulation.hpp"
#include "render/render_run.hpp"

namespace ibl::render {

class PreviewWindow;

struct ConvergenceOptions {
  int checkpointEvery = 0;  // passes between checkpoints; 0: none
  bool preview = false;
  bool previewHold = false;
};

// PATH.checkpoint.exr: the export path with its extension (if .exr or .png) replaced.
std::filesystem::path checkpointPath(const std::filesystem::path& exportPath);

// brdfibl:complete "true", brdfibl:passesPlanned.
void markComplete(std::map<std::string, std::string>& metadata, int passesPlanned);
// brdfibl:complete "false", brdfibl:passesPlanned, brdfibl:incomplete (why: "checkpoint", "interrupted by SIGINT").
void markIncomplete(std::map<std::string, std::string>& metadata, int passesPlanned, const std::string& why);

// One render's watcher: call afterPass from the pass observer.
class ConvergenceWatch {
 public:
  // The output image (colour, with metadata) of an accumulation after passesDone passes and seconds.
  using ImageOf = std::function<Image(const Accumulation&, int passesDone, double renderSeconds)>;

  // preview: null without --preview. exposureEv: the PNG's, for the preview. passesPlanned 0:
  // not known in advance (convolution --passes auto; checkpoints may then repeat the final image).
  ConvergenceWatch(const ConvergenceOptions& options, std::filesystem::path exportPath, int passesPlanned,
                   Background background, double exposureEv, ImageOf imageOf, PreviewWindow* preview);

  // Checkpoint when due, preview; false when SIGINT/SIGTERM asks the render to stop.
  bool afterPass(const PassProgress& progress);
  // The image the render stopped at, to the checkpoint file, marked interrupted by signal.
  void writeInterrupted(Image colour, int signal) const;
  // After the final files are written: the checkpoint is stale, remove it.
  void finished() const;

  const std::filesystem::path& checkpoint() const { return checkpoint_; }

 private:
  ConvergenceOptions options_;
  std::filesystem::path checkpoint_;
  int passesPlanned_;
  Background background_;
  double exposureEv_;
  ImageOf imageOf_;
  PreviewWindow* preview_;
};

}  // namespace ibl::render
