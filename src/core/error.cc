#include "core/error.h"

namespace mtac {

void ThrowUnless(bool condition, const std::string& message) {
  if (!condition) throw Error(message);
}

}  // namespace mtac
