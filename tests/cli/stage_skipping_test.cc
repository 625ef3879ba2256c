// Stage skipping end to end through the CLI: a second run of terrain -> train-expert -> evaluate
// is a no-op; regenerating an input with the same meaning keeps everything downstream up to date;
// changing one YAML key re-runs exactly that stage and the stages downstream of it.

#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include "cli/cli_run.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;

struct Pipeline {
  mtac::testing::TempDir dir{"cli_stage_skipping"};
  Pipeline() {
    mtac::testing::WriteTinyTerrainConfigs(dir.path());
    mtac::testing::WriteText(dir / "expert.yaml",
                             "name: tiny\nenv: {terrain: {file: artifacts/terrain/t.h5}}\n");
    mtac::testing::WriteTinySweep(dir / "sweep.yaml", "artifacts/policies/tiny.h5",
                                  "{time_budget_factor: 0.05}");
  }
  // Runs one stage command in the pipeline folder; returns its stdout (fails the test on error).
  std::string Run(const std::string& args) const {
    const std::string command = "cd " + dir.path().string() + " && " + MTAC_BINARY + " " + args +
                                " >" + (dir / "stdout").string() + " 2>" +
                                (dir / "stderr").string();
    const int status = std::system(command.c_str());
    INFO(args << "\n" << mtac::testing::ReadText(dir / "stderr"));
    REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
    return mtac::testing::ReadText(dir / "stdout");
  }
  std::string Terrain(const std::string& extra = "") const {
    return Run("terrain --config terrain.yaml --out artifacts/terrain/t.h5 --no-picture " + extra);
  }
  std::string Rows() const {
    return Run("terrain --config rows.yaml --out artifacts/terrain/rows.h5 --no-picture");
  }
  std::string Train(const std::string& extra = "") const {
    return Run("train-expert --config expert.yaml --profile smoke --quiet " + extra);
  }
  std::string Evaluate() const {
    return Run("evaluate --config sweep.yaml --out artifacts/eval/tiny.h5 --quiet");
  }
  std::string Report() const {
    return Run("report --in artifacts/eval/tiny.h5 --out reports/tiny");
  }
  void Chain() const {  // every stage once
    Terrain();
    Rows();
    Train();
    Evaluate();
    Report();
  }
};

bool UpToDate(const std::string& out) { return out.find("is up to date") != std::string::npos; }

}  // namespace

TEST_CASE("a second run of the chain is a no-op", "[cli][skipping]") {
  Pipeline p;
  CHECK_FALSE(UpToDate(p.Terrain()));
  CHECK_FALSE(UpToDate(p.Rows()));
  CHECK_FALSE(UpToDate(p.Train()));
  CHECK_FALSE(UpToDate(p.Evaluate()));
  CHECK_FALSE(UpToDate(p.Report()));
  const auto written = fs::last_write_time(p.dir / "artifacts/policies/tiny.h5");
  CHECK(UpToDate(p.Terrain()));
  CHECK(UpToDate(p.Rows()));
  CHECK(UpToDate(p.Train()));
  CHECK(UpToDate(p.Evaluate()));
  CHECK(UpToDate(p.Report()));
  CHECK(fs::last_write_time(p.dir / "artifacts/policies/tiny.h5") == written);
  // --force runs a stage although it is up to date.
  CHECK_FALSE(UpToDate(p.Train("--force")));
}

TEST_CASE("changing one key re-runs that stage and what is downstream, nothing else",
          "[cli][skipping]") {
  Pipeline p;
  p.Terrain();
  p.Rows();
  p.Train();
  p.Evaluate();
  // Regenerating the terrain with the same config gives a new file (new time stamps) with the
  // same meaning: the policy trained on it stays up to date.
  CHECK_FALSE(UpToDate(p.Terrain("--force")));
  CHECK(UpToDate(p.Train()));
  CHECK(UpToDate(p.Evaluate()));
  // A training key: train-expert and evaluate re-run, the terrain does not.
  CHECK_FALSE(UpToDate(p.Train("--set ppo.entropy_coef=0.02")));
  CHECK(UpToDate(p.Terrain()));
  CHECK(UpToDate(p.Rows()));
  CHECK_FALSE(UpToDate(p.Evaluate()));
  CHECK(UpToDate(p.Evaluate()));
  p.Report();
  // A terrain key: the terrain, the policy trained on it and the evaluation re-run.
  CHECK_FALSE(UpToDate(p.Terrain("--set seed=5")));
  CHECK_FALSE(UpToDate(p.Train("--set ppo.entropy_coef=0.02")));
  CHECK_FALSE(UpToDate(p.Evaluate()));
  CHECK_FALSE(UpToDate(p.Report()));
}

TEST_CASE("a finished run is extended by resuming when its budget grows", "[cli][skipping]") {
  Pipeline p;
  p.Terrain();
  p.Train();  // smoke: 2 iterations
  const std::string out = p.Train("--set train.max_iterations=3");
  CHECK(out.find("unfinished run of this config; resuming") != std::string::npos);
  CHECK(out.find("at iteration 3") != std::string::npos);
}

TEST_CASE("a finished run is extended under a schedule that changes only later iterations",
          "[cli][skipping]") {
  Pipeline p;
  p.Terrain();
  p.Train();  // smoke: 2 iterations, the reward clip throughout
  const std::string out =
      p.Train("--set train.max_iterations=3 --set only_positive_rewards_until_iteration=2");
  CHECK(out.find("is a run this config continues") != std::string::npos);
  CHECK(out.find("at iteration 3") != std::string::npos);
  // A schedule that changes a trained iteration is another experiment: trained from scratch,
  // saying why.
  const std::string again =
      p.Train("--set train.max_iterations=4 --set only_positive_rewards_until_iteration=1");
  CHECK(again.find("resuming") == std::string::npos);
  CHECK(again.find("is not continued (only_positive_rewards_until_iteration changes the clip of "
                   "iteration 2") != std::string::npos);
  CHECK(again.find("at iteration 4") != std::string::npos);
}

TEST_CASE("a report's conclusion heads its README and editing it re-runs only the report",
          "[cli][skipping][report]") {
  Pipeline p;
  p.Chain();
  const std::string plain = mtac::testing::ReadText(p.dir / "reports/tiny/README.md");
  CHECK(plain.find("## Conclusion") == std::string::npos);
  mtac::testing::WriteText(p.dir / "conclusion.md", "The tiny policy **finishes nothing**.\n");
  const std::string with =
      "report --in artifacts/eval/tiny.h5 --out reports/tiny --conclusion "
      "conclusion.md";
  CHECK_FALSE(UpToDate(p.Run(with)));
  const std::string readme = mtac::testing::ReadText(p.dir / "reports/tiny/README.md");
  const size_t conclusion = readme.find("## Conclusion\n");
  REQUIRE(conclusion != std::string::npos);
  CHECK(readme.find("The tiny policy **finishes nothing**.", conclusion) <
        readme.find("## Tables"));
  CHECK(UpToDate(p.Run(with)));
  CHECK(UpToDate(p.Evaluate()));
  mtac::testing::WriteText(p.dir / "conclusion.md", "Revised.\n");
  CHECK_FALSE(UpToDate(p.Run(with)));
  CHECK(mtac::testing::ReadText(p.dir / "reports/tiny/README.md").find("Revised.") !=
        std::string::npos);
  // Without it again: the report is made again, with no conclusion.
  CHECK_FALSE(UpToDate(p.Report()));
  CHECK(mtac::testing::ReadText(p.dir / "reports/tiny/README.md").find("## Conclusion") ==
        std::string::npos);
}

TEST_CASE("an up-to-date report whose replay pages are missing gets the pages and nothing else",
          "[cli][skipping][report]") {
  Pipeline p;
  p.Chain();
  const fs::path replays = p.dir / "reports/tiny/replays";
  REQUIRE(fs::is_directory(replays));
  std::vector<fs::path> pages;
  for (const auto& entry : fs::directory_iterator(replays)) pages.push_back(entry.path());
  REQUIRE_FALSE(pages.empty());
  const std::string page = mtac::testing::ReadText(pages.front());
  const std::string readme = mtac::testing::ReadText(p.dir / "reports/tiny/README.md");
  const auto readme_time = fs::last_write_time(p.dir / "reports/tiny/README.md");
  fs::remove_all(replays);  // as in a fresh clone: replays are not committed
  const std::string out = p.Report();
  CHECK(out.find("is up to date; wrote its " + std::to_string(pages.size()) +
                 " missing replay pages") != std::string::npos);
  CHECK(mtac::testing::ReadText(pages.front()) == page);
  CHECK(mtac::testing::ReadText(p.dir / "reports/tiny/README.md") == readme);
  CHECK(fs::last_write_time(p.dir / "reports/tiny/README.md") == readme_time);
  CHECK(UpToDate(p.Report()));
}
