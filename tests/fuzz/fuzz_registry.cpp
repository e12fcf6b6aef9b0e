#include "fuzz_target.hpp"

namespace ibl::fuzz {

std::map<std::string, Harness>& registry() {
  static std::map<std::string, Harness> harnesses;
  return harnesses;
}

}  // namespace ibl::fuzz
