// `mtac view` end to end on a tiny evaluation: the page it writes loads in headless Chromium
// without a script error, its first frame shows terrain and robot, and later in the playback the
// robot's pixels have moved the way the recorded base moved along x (the side camera looks at +y,
// so +x is to the right). Bad input (another schema, a trial out of range, an unknown policy) is
// one clear line. Chromium is installed by scripts/install_deps.sh. The tiny policy barely walks,
// so the test first adds a drift of 3 m along x to the recorded base positions (HDF5 C API, not
// mtac's writer): the page must show what the file records. A perceptive policy's page carries
// its height scan (187 points per frame) and plays.
#include <hdf5.h>
#include <png.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_run.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};

Image ReadPng(const fs::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&image, path.c_str()) != 0);
  image.format = PNG_FORMAT_RGBA;
  Image out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  REQUIRE(png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr) != 0);
  return out;
}

// The robot's body is drawn red (web/replay.js); the terrain in blues to tans.
bool RobotPixel(const unsigned char* p) { return p[0] > 120 && p[1] < 90 && p[2] < 90; }
bool TerrainPixel(const unsigned char* p) {
  return !RobotPixel(p) && !(p[0] > 235 && p[1] > 235 && p[2] > 230);  // not the background
}

struct Counts {
  double robot_share = 0.0, terrain_share = 0.0, robot_mean_x = 0.0;
};

Counts Count(const Image& img) {
  Counts c;
  long robot = 0, terrain = 0;
  double sum_x = 0.0;
  const int top = 80;  // below the control bar
  for (int y = top; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* p = img.rgba.data() + 4 * (static_cast<size_t>(y) * img.width + x);
      if (RobotPixel(p)) {
        ++robot;
        sum_x += x;
      } else if (TerrainPixel(p)) {
        ++terrain;
      }
    }
  const double n = static_cast<double>(img.width) * (img.height - top);
  c.robot_share = robot / n;
  c.terrain_share = terrain / n;
  c.robot_mean_x = robot ? sum_x / robot : 0.0;
  return c;
}

// Adds dx_m * s / (S - 1) to the x of sample s of /rollouts/p_GB_G (S x 3 floats).
void AddDriftAlongX(const fs::path& file, double dx_m) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const hid_t d = H5Dopen2(f, "/rollouts/p_GB_G", H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  std::vector<float> p(dims[0] * dims[1]);
  REQUIRE(H5Dread(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) >= 0);
  for (hsize_t s = 0; s < dims[0]; ++s)
    p[s * 3] += static_cast<float>(dx_m * s / std::max<hsize_t>(1, dims[0] - 1));
  REQUIRE(H5Dwrite(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) >= 0);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

std::string Chromium(const fs::path& dir, const std::string& args) {
  const fs::path out = dir / "chromium.out";
  const std::string command =
      "cd '" + dir.string() +
      "' && timeout 120 chromium --headless --no-sandbox --disable-dev-shm-usage "
      "--enable-unsafe-swiftshader --use-angle=swiftshader "
      "--virtual-time-budget=5000 " +
      args + " > chromium.out 2> chromium.err";
  INFO(command);
  REQUIRE(std::system(command.c_str()) == 0);
  return mtac::testing::ReadText(out);
}

TEST_CASE("mtac view writes a replay that a browser plays", "[cli][view]") {
  REQUIRE(std::system("command -v chromium > /dev/null") == 0);  // scripts/install_deps.sh
  mtac::testing::TempDir dir("cli_view");
  const auto run = [&](const std::string& args) { return mtac::testing::RunMtac(dir, args); };
  const auto must = [&](const std::string& args) {
    const auto r = run(args);
    INFO(args << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
  };
  mtac::testing::WriteTinyTerrainConfigs(dir.path());
  mtac::testing::WriteText(dir / "a.yaml",
                           "name: a\nenv: {terrain: {file: artifacts/terrain/t.h5}}\n");
  mtac::testing::WriteTinySweep(dir / "sweep.yaml", "artifacts/policies/a.h5",
                                "{time_budget_factor: 0.2, rollout_stride_steps: 1}");
  must("terrain --config terrain.yaml --out artifacts/terrain/t.h5 --no-picture");
  must("terrain --config rows.yaml --out artifacts/terrain/rows.h5 --no-picture");
  must("train-expert --quiet --profile smoke --config a.yaml");
  must("evaluate --quiet --config sweep.yaml --out artifacts/eval/tiny.h5");
  AddDriftAlongX(dir / "artifacts/eval/tiny.h5", 3.0);
  must("view --rollout artifacts/eval/tiny.h5 --trial 0 --out replay.html");
  REQUIRE(fs::file_size(dir / "replay.html") > 500000);  // three.js is inside

  SECTION("the page loads without a script error") {
    const std::string dom =
        Chromium(dir.path(), "--dump-dom 'file://" + (dir / "replay.html").string() + "#t=0'");
    CHECK(dom.find("data-ready=\"1\"") != std::string::npos);
    const size_t at = dom.find("<div id=\"errors\">");
    REQUIRE(at != std::string::npos);
    CHECK(dom.compare(at, 23, "<div id=\"errors\"></div>") == 0);
  }
  SECTION("the first frame shows terrain and robot, and the robot moves as recorded") {
    // The recorded base displacement along x over the trial (h5dump: an independent reader).
    const std::string dump_command =
        "cd '" + dir.path().string() +
        "' && h5dump -d /rollouts/p_GB_G -y -w 0 artifacts/eval/tiny.h5 > p.txt";
    REQUIRE(std::system(dump_command.c_str()) == 0);
    std::vector<double> values;
    {
      std::string text = mtac::testing::ReadText(dir / "p.txt");
      text = text.substr(text.find("DATA {") + 6);
      for (char& ch : text)
        if (ch == ',') ch = ' ';
      std::istringstream in(text);
      for (double v; in >> v;) values.push_back(v);
    }
    REQUIRE(values.size() >= 6);
    const double dx_m = values[values.size() - 3] - values[0];
    const int last_frame = static_cast<int>(values.size() / 3) - 1;
    const auto shot = [&](const std::string& name, double t_s) {
      Chromium(dir.path(), "--window-size=900,500 --screenshot=" + name + " 'file://" +
                               (dir / "replay.html").string() +
                               "#camera=side&t=" + std::to_string(t_s) + "'");
      return Count(ReadPng(dir / name));
    };
    const Counts first = shot("first.png", 0.0);
    CHECK(first.terrain_share > 0.05);
    CHECK(first.robot_share > 1e-4);
    const Counts last = shot("last.png", 0.02 * last_frame);  // 50 Hz samples with stride 1
    CHECK(last.robot_share > 1e-4);
    INFO("recorded dx " << dx_m << " m, robot pixels from x " << first.robot_mean_x << " to "
                        << last.robot_mean_x);
    REQUIRE(dx_m > 2.5);  // the drift added above, and what the policy walked
    CHECK((last.robot_mean_x - first.robot_mean_x) * dx_m > 0.0);
  }
  SECTION("a play rollout replays too") {
    must(
        "play --policy artifacts/policies/a.h5 --terrain artifacts/terrain/t.h5 --episodes 2 "
        "--duration 2 --out play.h5");
    must("view --rollout play.h5 --trial 1 --out play.html");
    const std::string dom =
        Chromium(dir.path(), "--dump-dom 'file://" + (dir / "play.html").string() + "#t=0'");
    CHECK(dom.find("data-ready=\"1\"") != std::string::npos);
    CHECK(dom.find("<div id=\"errors\"></div>") != std::string::npos);
    const auto r = run("view --rollout play.h5 --trial 2 --out x.html");
    CHECK(r.err.find("episode 2 is out of range: the file has 2 episodes") != std::string::npos);
  }
  SECTION("a perceptive policy's page draws its height scan") {
    mtac::testing::WriteText(dir / "b.yaml",
                             "name: b\nenv: {terrain: {file: artifacts/terrain/t.h5}, "
                             "observations: {measure_heights: true}}\n");
    mtac::testing::WriteTinySweep(dir / "sweep_b.yaml", "artifacts/policies/b.h5",
                                  "{time_budget_factor: 0.2, rollout_stride_steps: 1}");
    must("train-expert --quiet --profile smoke --config b.yaml");
    must("evaluate --quiet --config sweep_b.yaml --out artifacts/eval/tiny_b.h5");
    must("view --rollout artifacts/eval/tiny_b.h5 --trial 0 --out seeing.html");
    const std::string page = mtac::testing::ReadText(dir / "seeing.html");
    CHECK(page.find("\"scan_points\": 187") != std::string::npos);
    CHECK(mtac::testing::ReadText(dir / "replay.html").find("\"scan_points\": 0") !=
          std::string::npos);
    const std::string dom =
        Chromium(dir.path(), "--dump-dom 'file://" + (dir / "seeing.html").string() + "#t=0.5'");
    CHECK(dom.find("data-ready=\"1\"") != std::string::npos);
    CHECK(dom.find("<div id=\"errors\"></div>") != std::string::npos);
  }
  SECTION("bad input is one line") {
    auto r = run("view --rollout artifacts/policies/a.h5 --out x.html");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("schema is 'mtac.policy', expected 'mtac.evaluation' (mtac evaluate) or "
                     "'mtac.rollout' (mtac play)") != std::string::npos);
    r = run("view --rollout artifacts/eval/tiny.h5 --trial 3 --out x.html");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("trial 3 is out of range: the file has 1 trials") != std::string::npos);
    r = run("view --rollout artifacts/eval/tiny.h5 --policy q --out x.html");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("no policy named 'q' (the file has p)") != std::string::npos);
    CHECK(mtac::testing::Lines(r.err) == 1);
    CHECK(!fs::exists(dir / "x.html"));
  }
}

}  // namespace
