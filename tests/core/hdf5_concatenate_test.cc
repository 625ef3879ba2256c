// h5::ConcatenateDatasets and h5::FileBytes / OpenedBytes (data-parallel checkpoints,
// docs/cluster.md): arrays joined along their first axis in part order, scalars from the first
// part, the element types kept; mismatched parts are one-line errors naming file and dataset.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <vector>

#include "core/error.h"
#include "core/hdf5_bytes.h"
#include "core/hdf5_concatenate.h"
#include "core/hdf5_file.h"
#include "test_util.h"

using mtac::h5::Reader;
using mtac::h5::Writer;

namespace {

std::string Part(int first, int rows, bool int_type = false, int width = 2) {
  return mtac::h5::FileBytes([&](Writer& w) {
    w.WriteScalar("/g/step", int64_t{17});
    std::vector<double> m;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < width; ++c) m.push_back(10.0 * (first + r) + c);
    w.WriteArray("/g/sub/m", m.data(), {static_cast<hsize_t>(rows), static_cast<hsize_t>(width)});
    if (int_type)
      w.WriteArray("/g/v", std::vector<int32_t>(rows, first));
    else
      w.WriteArray("/g/v", std::vector<uint8_t>(rows, static_cast<uint8_t>(first)));
  });
}

}  // namespace

TEST_CASE("datasets of several parts are concatenated along their first axis", "[core][hdf5]") {
  mtac::testing::TempDir dir("hdf5_concatenate");
  const mtac::h5::OpenedBytes parts({Part(0, 2), Part(2, 3)});
  REQUIRE(parts.readers().size() == 2);
  CHECK(parts.readers()[0]->ListDatasets("/g") ==
        std::vector<std::string>{"/g/step", "/g/sub/m", "/g/v"});
  CHECK(parts.readers()[0]->ElementType("/g/v") == "uint8");
  CHECK(parts.readers()[0]->ElementType("/g/step") == "int64");
  {
    Writer w(dir / "all.h5");
    mtac::h5::ConcatenateDatasets(parts.readers(), "/g", w);
    w.Commit();
  }
  // Read back with h5dump, not with the module that wrote it.
  const std::string dump = dir.path().string() + "/dump.txt";
  REQUIRE(std::system(("h5dump -d /g/sub/m -d /g/v -d /g/step '" + (dir / "all.h5").string() +
                       "' > '" + dump + "'")
                          .c_str()) == 0);
  const std::string text = mtac::testing::ReadText(dump);
  CHECK(text.find("SIMPLE { ( 5, 2 ) / ( 5, 2 ) }") != std::string::npos);
  CHECK(text.find("(4,0): 40, 41") != std::string::npos);
  CHECK(text.find("H5T_STD_U8LE") != std::string::npos);
  CHECK(text.find("(0): 0, 0, 2, 2, 2") != std::string::npos);
  CHECK(text.find("SCALAR") != std::string::npos);
  CHECK(text.find("17") != std::string::npos);
}

TEST_CASE("parts that do not match are refused with the file and dataset", "[core][hdf5]") {
  mtac::testing::TempDir dir("hdf5_concatenate_bad");
  SECTION("another element type") {
    const mtac::h5::OpenedBytes parts({Part(0, 2), Part(2, 3, /*int_type=*/true)});
    Writer w(dir / "x.h5");
    CHECK_THROWS_WITH(mtac::h5::ConcatenateDatasets(parts.readers(), "/g", w),
                      Catch::Contains("/g/v: its type differs from that in"));
  }
  SECTION("another row width") {
    const mtac::h5::OpenedBytes parts({Part(0, 2), Part(2, 3, false, 3)});
    Writer w(dir / "x.h5");
    CHECK_THROWS_WITH(mtac::h5::ConcatenateDatasets(parts.readers(), "/g", w),
                      Catch::Contains("/g/sub/m: its shape differs from that in"));
  }
  SECTION("a missing group") {
    const mtac::h5::OpenedBytes parts({Part(0, 2)});
    Writer w(dir / "x.h5");
    CHECK_THROWS_WITH(mtac::h5::ConcatenateDatasets(parts.readers(), "/none", w),
                      Catch::Contains("missing group /none"));
  }
}
