// gl-info: which OpenGL context the toolchain gets on this machine, and
// whether its driver truncates long shader loops (see gl/loop_probe.hpp).
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/tool_main.hpp"
#include "gl/context.hpp"
#include "gl/loop_probe.hpp"
#include "gl/split_passes.hpp"

namespace {

// Minimal JSON string escaping: driver strings are plain ASCII in practice.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  const std::string tool = "gl-info";
  CLI::App app{
      "Creates the headless OpenGL 4.1 core context the other tools use and prints its\n"
      "platform, version, renderer and vendor, then runs a shader loop of --iterations\n"
      "iterations to show whether the driver silently stops long loops (llvmpipe stops\n"
      "them at 65535). BRDFIBL_GL_PLATFORM=surfaceless|device|glfw forces a platform."};
  ibl::configureApp(app, tool);
  bool json = false;
  int iterations = 100000;
  app.add_flag("--json", json, "print one JSON object instead of text");
  app.add_option("--iterations", iterations, "loop length for the probe (default 100000)")
      ->check(ibl::between(1, 16000000));
  if (auto code = ibl::parseCommandLine(app, argc, argv)) return *code;

  return ibl::runGuarded(tool, [&] {
    const ibl::gl::Context context;
    const ibl::gl::ContextInfo& info = context.info();
    const ibl::gl::LoopProbeResult probe = ibl::gl::probeLoopLimit(iterations);
    const std::string gl = std::to_string(info.major) + "." + std::to_string(info.minor);
    if (json) {
      std::cout << "{\"platform\": " << quoted(ibl::gl::platformName(info.platform)) << ", \"gl\": " << quoted(gl)
                << ", \"version\": " << quoted(info.version) << ", \"glsl\": " << quoted(info.glslVersion)
                << ", \"renderer\": " << quoted(info.renderer) << ", \"vendor\": " << quoted(info.vendor)
                << ", \"details\": " << quoted(info.details) << ", \"loop_probe\": {\"requested\": " << probe.requested
                << ", \"reached\": " << probe.reached << ", \"reached_second_loop\": " << probe.reachedSecond
                << ", \"truncated\": " << (probe.truncated() ? "true" : "false")
                << "}, \"iteration_budget\": " << ibl::gl::kDefaultIterationBudget << "}\n";
    } else {
      std::cout << "platform:   " << ibl::gl::platformName(info.platform) << " (" << info.details << ")\n"
                << "OpenGL:     " << gl << " (" << info.version << ")\n"
                << "GLSL:       " << info.glslVersion << "\n"
                << "renderer:   " << info.renderer << "\n"
                << "vendor:     " << info.vendor << "\n"
                << "loop probe: " << probe.requested << " iterations requested, first loop ran " << probe.reached
                << ", second loop ran " << probe.reachedSecond << (probe.truncated() ? " (TRUNCATED)" : " (exact)")
                << "\n"
                << "per-draw iteration budget used by split passes: " << ibl::gl::kDefaultIterationBudget << "\n";
    }
    return 0;
  });
}
