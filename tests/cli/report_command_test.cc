// The `mtac report` command: for bad input a one-line error naming the file or key, exit status
// 1 and no report folder.

#include <catch2/catch.hpp>

#include <string>

#include "cli/cli_run.h"
#include "test_util.h"

namespace {

using mtac::testing::RunResult;

RunResult RunReport(const mtac::testing::TempDir& dir, const std::string& args) {
  return mtac::testing::RunMtac(std::filesystem::current_path(), "report " + args, dir.path());
}

}  // namespace

TEST_CASE("mtac report: bad input is a one-line error and writes nothing", "[cli][report]") {
  mtac::testing::TempDir dir("report_command");
  const std::string paper = std::string(MTAC_SOURCE_DIR) + "/configs/paper_results.yaml";
  const std::string out = (dir / "report").string();

  RunResult r =
      RunReport(dir, "--in " + (dir / "none.h5").string() + " --out " + out + " --paper " + paper);
  CHECK(r.exit_code == 1);
  CHECK(r.err == "mtac: error: " + (dir / "none.h5").string() + ": file not found\n");
  CHECK_FALSE(std::filesystem::exists(out));

  mtac::testing::WriteText(dir / "paper.yaml", "results:\n  - {tabel: 1}\n");
  r = RunReport(dir, "--in " + (dir / "none.h5").string() + " --out " + out + " --paper " +
                         (dir / "paper.yaml").string());
  CHECK(r.exit_code == 1);
  CHECK(r.err == "mtac: error: " + (dir / "paper.yaml").string() +
                     ": results[0].tabel: unknown key (known keys here: completion_rate, "
                     "difficulty_scale, policy_label, table, terrain_type, velocity_mps)\n");
  CHECK_FALSE(std::filesystem::exists(out));

  r = RunReport(dir, "--out " + out);  // --in is required
  CHECK(r.exit_code != 0);
  CHECK_FALSE(std::filesystem::exists(out));
}
