#include "core/error.h"

namespace tarn {

std::string Error::message() const {
  std::string out;
  for (const std::string* part : {&file, &place, &reason}) {
    if (part->empty()) continue;
    if (!out.empty()) out += ": ";
    out += *part;
  }
  return out;
}

}  // namespace tarn
