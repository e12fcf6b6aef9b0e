#pragma once
// What brdf-render does around each render (docs/brdf-render.md): its
// options, the mesh and the environment loaded once, the GL context and
// preview, then per BRDF the render with its progress bar, error log,
// checkpoints and interruption, the EXR/PNG outputs with their metadata, and
// the stats built from the run record.
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "brdf/compiled_brdf.hpp"
#include "cli/step_timer.hpp"
#include "gl/context.hpp"
#include "mesh/triangle_mesh.hpp"
#include "render/modes/render_mode.hpp"
#include "render/render_run.hpp"
#include "render/render_settings.hpp"
#include "render/renderer.hpp"
#include "render/session/convergence.hpp"
#include "render/session/error_log.hpp"
#include "render/session/preview_window.hpp"
#include "render/session/render_environment.hpp"
#include "render/session/render_stats.hpp"

namespace CLI {
class App;
}

namespace ibl::render {

// Every option of brdf-render but its BRDF files, as given and (after readSessionOptions) read.
struct SessionOptions {
  RenderSettings settings;
  ModeOptionText modeText;  // the mode units' own options
  std::string mode = "mis", ibl, cdf, resolution = "512", passes, background = "env", camera = "ortho";
  std::string sampler = "random";
  std::string exportPath;
  std::vector<std::string> params;
  double exposure = 0, timeBudget = 0;
  std::string reference, errorLog, errorLogSchedule = "every", statsPath;
  bool quiet = false, variance = false, sanitize = false;
  std::string measuredSampling = "cosine", measuredCache;
  ConvergenceOptions converge;
};

void addSessionOptions(CLI::App& app, SessionOptions& options);
// After the parse: the settings read and checked, before any file is read (usage errors).
void readSessionOptions(const CLI::App& app, SessionOptions& options, std::size_t brdfCount);

class RenderSession {
 public:
  // Reads --error-log's reference, loads the BRDFs (refusing a bad export path before any
  // work), the mesh and the environment, opens the GL context (and the preview window).
  // app: the parsed command line, for the options refused once the BRDFs are known (--measured-sampling).
  RenderSession(std::string tool, const CLI::App& app, const SessionOptions& options,
                const std::vector<std::string>& brdfPaths, std::chrono::steady_clock::time_point start);
  std::size_t brdfCount() const { return brdfs_.size(); }
  // Renders BRDF k and writes its outputs. 0, or the exit code of an interrupting signal
  // (its image then goes to the checkpoint file, and nothing else is written).
  int render(std::size_t k);
  // The stats file, and the preview held open with --preview-hold.
  void finish();

 private:
  RunFacts factsOf(const Resolved& out, double renderSeconds, const RenderRun* finished) const;
  RenderEnvironment loadEnvironment();

  std::string tool_;
  const SessionOptions& options_;
  const RenderSettings& settings_;
  const RenderMode& mode_;
  std::chrono::steady_clock::time_point start_;
  StepTimer steps_;  // --verbose: the load steps' times
  std::optional<ErrorLog> log_;
  std::vector<brdf::CompiledBrdf> brdfs_;
  std::vector<std::filesystem::path> exports_;
  std::optional<mesh::TriangleMesh> mesh_;
  std::filesystem::path iblPath_;
  RenderEnvironment env_;
  gl::Context context_;
  std::optional<PreviewWindow> preview_;
  std::optional<Renderer> renderer_;
  std::vector<RenderStats> stats_;
};

}  // namespace ibl::render
