#pragma once
// The project's error type. Every user-facing failure (bad config, bad input file, bad option) is
// an mtac::Error whose what() is one line naming the file, key or value and what was expected.
// The CLI prints it as "mtac: error: <message>" and exits with status 1.

#include <stdexcept>
#include <string>

namespace mtac {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Throws mtac::Error(message) unless `condition` holds. For checks of user input, not invariants.
void ThrowUnless(bool condition, const std::string& message);

}  // namespace mtac
