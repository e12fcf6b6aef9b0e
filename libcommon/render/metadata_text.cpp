#include "render/metadata_text.hpp"

#include <sstream>

namespace ibl::render {

std::string metadataNumber(double value) {
  std::ostringstream s;
  s.precision(9);
  s << value;
  return s.str();
}

}  // namespace ibl::render
