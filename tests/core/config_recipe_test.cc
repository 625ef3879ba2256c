// The recorded config recipe (--profile, --set) round-trips through HDF5, files without one read
// as nullopt, and reports describe it in one line.

#include "core/config_recipe.h"

#include <catch2/catch.hpp>

#include "test_util.h"

using namespace mtac;

TEST_CASE("A config recipe round-trips, with no, one or several overrides", "[core][recipe]") {
  testing::TempDir dir("config_recipe");
  for (const ConfigRecipe& recipe :
       {ConfigRecipe{"", {}}, ConfigRecipe{"quick", {"train.max_iterations=2000"}},
        ConfigRecipe{"configs/profiles/paper.yaml", {"seed=2", "env.num_envs=8"}},
        ConfigRecipe{"quick", {"", "name=a\nb", "name=\"quoted\", [x]", ""}}}) {
    const auto path = dir / "a.h5";
    {
      h5::Writer w(path);
      WriteConfigRecipe(w, recipe);
      w.Commit();
    }
    const auto read = ReadConfigRecipe(h5::Reader(path));
    REQUIRE(read.has_value());
    CHECK(read->profile == recipe.profile);
    CHECK(read->overrides == recipe.overrides);
  }
  CHECK(DescribeConfigRecipe({"", {}}) == "none");
  CHECK(DescribeConfigRecipe({"quick", {"train.max_iterations=2000", "seed=2"}}) ==
        "quick, --set train.max_iterations=2000, --set seed=2");
  const auto old = dir / "old.h5";
  {
    h5::Writer w(old);
    w.SetAttribute("/", "name", "written before recipes");
    w.Commit();
  }
  CHECK_FALSE(ReadConfigRecipe(h5::Reader(old)).has_value());
}
