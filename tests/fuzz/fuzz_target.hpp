#pragma once
// One fuzz harness: a function that feeds bytes to a reader of outside input.
// Any exception other than ToolError (the readers' "bad input" answer), any
// sanitizer report and any failed invariant (FUZZ_CHECK) is a finding.
//
// BRDFIBL_FUZZ_TARGET(name, function) makes the function the entry point
// LLVMFuzzerTestOneInput in a libFuzzer build (BRDFIBL_LIBFUZZER, one harness
// per binary), and registers it under `name` for the replay test of the
// normal build, which runs it on tests/fuzz/corpus/<name>/ and
// tests/fuzz/regressions/<name>/.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace ibl::fuzz {

using Harness = void (*)(const std::uint8_t* data, std::size_t size);

// Every harness linked into this binary, by name.
std::map<std::string, Harness>& registry();

struct Registration {
  Registration(const char* name, Harness harness) { registry()[name] = harness; }
};

// A broken invariant: abort, so libFuzzer records the input (and the replay test fails loudly).
[[noreturn]] inline void invariantFailed(const char* what, const char* file, int line) {
  std::fprintf(stderr, "fuzz invariant failed: %s (%s:%d)\n", what, file, line);
  std::abort();
}

}  // namespace ibl::fuzz

#define FUZZ_CHECK(condition) ((condition) ? void(0) : ::ibl::fuzz::invariantFailed(#condition, __FILE__, __LINE__))

#ifdef BRDFIBL_LIBFUZZER
#define BRDFIBL_FUZZ_TARGET(name, function)                                           \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    function(data, size);                                                             \
    return 0;                                                                         \
  }
#else
#define BRDFIBL_FUZZ_TARGET(name, function) \
  static const ::ibl::fuzz::Registration registration_##function(name, function);
#endif
