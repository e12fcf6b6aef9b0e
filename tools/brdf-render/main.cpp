// brdf-render: the unit sphere (or a mesh) lit by an environment map through each
// BRDF, in one of the render modes, written as EXR and PNG (docs/brdf-render.md).
// The options, the loading and each render are render/session's; this is the order.
#include <chrono>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/allow_huge.hpp"
#include "cli/file_options.hpp"
#include "cli/tool_main.hpp"
#include "core/freed_memory.hpp"
#include "core/interrupt.hpp"
#include "render/session/legacy_arguments.hpp"
#include "render/session/render_session.hpp"

int main(int argc, char** argv) {
  namespace r = ibl::render;
  const auto start = std::chrono::steady_clock::now();
  const std::string tool = "brdf-render";
  ibl::keepFreedMemory();  // its probes and passes reuse same-sized buffers (core/freed_memory)
  CLI::App app{
      "Renders the unit sphere lit by an environment map through each BRDF (.brdf or .brdfc),\n"
      "Monte Carlo on the GPU in passes, and writes EXR (with metadata) and PNG.\n"
      "The seed's -rendering -ibl -resolution -export -samples -passes -theta -phi work too."};
  ibl::configureApp(app, tool);
  std::vector<std::string> brdfs;
  ibl::inputFile(app.add_option("brdf", brdfs,
                                "the BRDF files (.brdf, .brdfc, or measured .binary/.dat), rendered one after another")
                     ->required());
  r::SessionOptions options;
  r::addSessionOptions(app, options);
  ibl::addAllowHugeFlag(app);

  std::vector<std::string> rewritten = r::rewriteLegacyArguments(argc, argv);
  std::vector<char*> args;
  for (auto& a : rewritten) args.push_back(a.data());
  if (auto code = ibl::parseCommandLine(app, static_cast<int>(args.size()), args.data())) return *code;

  return ibl::runGuarded(tool, [&] {
    r::readSessionOptions(app, options, brdfs.size());
    const ibl::InterruptGuard interrupts;  // Ctrl-C and SIGTERM stop after the pass in flight
    r::RenderSession session(tool, app, options, brdfs, start);
    for (std::size_t k = 0; k < session.brdfCount(); ++k)
      if (const int code = session.render(k)) return code;
    session.finish();
    return 0;
  });
}
