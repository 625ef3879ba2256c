// The first difference between two YAML documents: nested keys, sequence entries, absent keys.

#include "core/yaml_difference.h"

#include <catch2/catch.hpp>

using mtac::FirstYamlDifference;

TEST_CASE("The first YAML difference names its key path and both values", "[core][yaml]") {
  CHECK(FirstYamlDifference("a: 1\nb: {c: 2}\n", "a: 1\nb: {c: 2}\n").path.empty());
  const auto nested = FirstYamlDifference("a: 1\nb: {c: 2, d: 3}\n", "a: 1\nb: {c: 2, d: 4}\n");
  CHECK(nested.path == "b.d");
  CHECK(nested.a == "3");
  CHECK(nested.b == "4");
  const auto entry =
      FirstYamlDifference("s: [{t: x, v: 1}, {t: y, v: 2}]\n", "s: [{t: x, v: 1}, {t: y, v: 5}]\n");
  CHECK(entry.path == "s[1].v");
  const auto longer = FirstYamlDifference("s: [1]\n", "s: [1, 2]\n");
  CHECK(longer.path == "s[1]");
  CHECK(longer.a == "(absent)");
  CHECK(longer.b == "2");
  const auto only_b = FirstYamlDifference("a: 1\n", "a: 1\nz: {k: 1}\n");
  CHECK(only_b.path == "z");
  CHECK(only_b.a == "(absent)");
  CHECK(only_b.b == "{k: 1}");
}
