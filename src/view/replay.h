#pragma once
// One trial as the replay page shows it (docs/report.md, "Replays"): the robot's collision shapes
// and, per recorded frame, every body's pose, computed here with mtac's own kinematics from the
// recorded base pose and joint angles (the page does no robotics); foot contacts, commands,
// measured velocities and the active expert; the terrain around the course as the collision
// surface the robot felt (the trimesh with its vertical risers, or the plain heightfield grid).

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/robot_model.h"
#include "terrain/heightfield.h"

namespace mtac::view {

struct ReplayShape {
  bool capsule = false;  // else a sphere; capsules lie along the shape frame's z
  double radius_m = 0.0;
  double length_m = 0.0;         // between the cap centres
  std::array<double, 7> X_BS{};  // in its body: position, quaternion w, x, y, z
  int body = 0;
  int foot = -1;  // the foot index of a foot's contact sphere, else -1
};

// The terrain patch under the course: the heightfield's vertices and the collision mesh's
// vertex shifts (cells, -1..1; all 0 for the bilinear surface), x-major.
struct ReplayTerrain {
  int nx = 0;
  int ny = 0;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double cell_size_m = 0.1;
  std::vector<float> height_m;
  std::vector<int8_t> shift_x, shift_y;
};

struct Replay {
  std::string title;    // policy label and cell
  std::string outcome;  // finished, fell, stuck, left_course, timed_out, sim_failure
  double dt_s = 0.0;    // between frames
  int num_frames = 0;
  std::vector<std::string> body_names;
  std::vector<std::string> foot_names;
  std::vector<std::string> expert_names;
  std::vector<ReplayShape> shapes;
  std::vector<float> X_GB;            // frames x bodies x 7: p_GB_G, then q_GB (w, x, y, z)
  std::vector<uint8_t> foot_contact;  // frames x feet
  std::vector<float> command;         // frames x 3: v_x, v_y (m/s), yaw rate (rad/s)
  std::vector<float> v_GB_B;          // frames x 3
  std::vector<int8_t> active_expert;  // frames; -1 for a single policy
  // A perceptive policy's height scan per frame (frames x scan_points x 3: world x, y and the
  // measured height, env::MeasureHeights); empty for a blind one.
  int scan_points = 0;
  std::vector<float> scan_G;
  ReplayTerrain terrain;
  double start_x_m = 0.0, finish_x_m = 0.0, y_min_m = 0.0, y_max_m = 0.0;  // the course
};

// Poses (bodies x 7, as Replay::X_GB) of every body for a base pose and joint angles in DOF
// order (the model's joint_names).
std::vector<double> BodyPoses(const sim::RobotModel& model, const Eigen::Vector3d& p_GB_G,
                              const Eigen::Quaterniond& q_GB,
                              const std::vector<double>& joint_pos_rad);

// The patch [x0, x1] x [y0, y1] (m, G; clamped to the field) of `field` as the surface of
// `contact` (its terrain_surface: the trimesh's vertex shifts, or none for bilinear).
ReplayTerrain TerrainPatch(const terrain::Heightfield& field, const sim::ContactConfig& contact,
                           double x0, double x1, double y0, double y1);

// The collision shapes of `model`, feet marked.
std::vector<ReplayShape> RobotShapes(const sim::RobotModel& model);

// Which trial to show when none is given by index: the first in file order of the policy named
// `policy` (a name of /policies/name; empty: any), on `terrain_type` (empty: any) whose outcome is
// `outcome` ("finished", "fell", ...; "failed" for any but finished; empty: any).
struct TrialFilter {
  std::string policy;
  std::string terrain_type;
  std::string outcome;
};
// The matching row of /trials; a one-line error naming the file and what it has when none does.
int64_t FindTrial(const std::filesystem::path& evaluation, const TrialFilter& filter);

// Episode `episode` of a `mtac play` rollout file (schema mtac.rollout), until its episode ended
// (the first step not alive, kept); the terrain is the file's recorded terrain input, or a flat
// patch under the path on the plane. There is no course: the start and finish lines mark where the
// base began and ended.
Replay ReadPlayReplay(const std::filesystem::path& rollout, int64_t episode);

// Trial `trial` (a row of /trials) of an evaluation file; reads the trial's policy file (for the
// robot and its terrain surface) and terrain file. Errors are one line naming the file.
Replay ReadEvaluationReplay(const std::filesystem::path& evaluation, int64_t trial);

}  // namespace mtac::view
