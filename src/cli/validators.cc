#include "cli/validators.h"

#include <cmath>
#include <string>

namespace mtac::cli {

CLI::Validator FiniteNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value))
          return "expected a finite number, got '" + text + "'";
        return "";
      },
      "FINITE");
}

}  // namespace mtac::cli
