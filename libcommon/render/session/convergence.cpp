#include "render/session/convergence.hpp"

#include <system_error>

#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "image/image_io.hpp"
#include "render/session/preview_window.hpp"
#include "render/session/render_output.hpp"

namespace ibl::render {

std::filesystem::path checkpointPath(const std::filesystem::path& exportPath) {
  std::filesystem::path p = exportPath;
  const std::string ext = lowerExtension(p.string());
  if (ext == ".exr" || ext == ".png") p.replace_extension();
  p += ".checkpoint.exr";
  return p;
}

void markComplete(std::map<std::string, std::string>& metadata, int passesPlanned) {
  metadata["brdfibl:complete"] = "true";
  metadata["brdfibl:passesPlanned"] = std::to_string(passesPlanned);
  metadata.erase("brdfibl:incomplete");
}

void markIncomplete(std::map<std::string, std::string>& metadata, int passesPlanned, const std::string& why) {
  metadata["brdfibl:complete"] = "false";
  metadata["brdfibl:passesPlanned"] = passesPlanned > 0 ? std::to_string(passesPlanned) : "auto";
  metadata["brdfibl:incomplete"] = why;
}

ConvergenceWatch::ConvergenceWatch(const ConvergenceOptions& options, std::filesystem::path exportPath,
                                   int passesPlanned, Background background, double exposureEv, ImageOf imageOf,
                                   PreviewWindow* preview)
    : options_(options),
      checkpoint_(checkpointPath(exportPath)),
      passesPlanned_(passesPlanned),
      background_(background),
      exposureEv_(exposureEv),
      imageOf_(std::move(imageOf)),
      preview_(preview) {}

bool ConvergenceWatch::afterPass(const PassProgress& p) {
  const bool stop = pendingInterrupt() != 0;
  // The last pass's image is the final one: no checkpoint of it.
  const bool due = options_.checkpointEvery > 0 && p.passesDone % options_.checkpointEvery == 0 &&
                   (passesPlanned_ == 0 || p.passesDone < passesPlanned_) && !stop;
  if (due || preview_) {
    const Accumulation now = p.read();
    if (due) {
      Image colour = imageOf_(now, p.passesDone, p.seconds);
      markIncomplete(colour.metadata, passesPlanned_, "checkpoint");
      writeImage(checkpoint_, colour);
    }
    if (preview_) preview_->show(toneMapped(resolve(now, background_).colour, exposureEv_));
  }
  return !stop;
}

void ConvergenceWatch::writeInterrupted(Image colour, int signal) const {
  markIncomplete(colour.metadata, passesPlanned_, std::string("interrupted by ") + interruptName(signal));
  writeImage(checkpoint_, colour);
}

void ConvergenceWatch::finished() const {
  std::error_code ec;
  std::filesystem::remove(checkpoint_, ec);  // absent when no checkpoint was written
}

}  // namespace ibl::render
