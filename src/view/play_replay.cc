// view::ReadPlayReplay: a `mtac play` episode as a replay (view/replay.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "hrl/load_policy_driver.h"
#include "terrain/terrain_file.h"
#include "view/replay.h"

namespace mtac::view {

Replay ReadPlayReplay(const std::filesystem::path& rollout, int64_t episode) {
  const h5::Reader reader = h5::Reader::OpenArtifact(rollout, "mtac.rollout", 1);
  const std::string file = rollout.string();
  const Provenance provenance = ReadProvenance(reader);
  if (provenance.input_paths.empty()) throw Error(file + ": records no policy input");
  const auto p = reader.ReadArray<double>("/rollout/p_GB_G");
  if (p.dims.size() != 3 || p.dims[2] != 3)
    throw Error(file + ": /rollout/p_GB_G is not (steps x episodes x 3)");
  const int64_t steps = static_cast<int64_t>(p.dims[0]), episodes = static_cast<int64_t>(p.dims[1]);
  if (episode < 0 || episode >= episodes)
    throw Error(file + ": episode " + std::to_string(episode) + " is out of range: the file has " +
                std::to_string(episodes) + " episodes (0 to " + std::to_string(episodes - 1) + ")");
  const auto driver = hrl::LoadPolicyDriver(provenance.input_paths[0], 1);
  const sim::SimConfig sim = driver->low_level_config().sim;
  const sim::RobotModel model = sim::LoadRobotModel(sim);
  const size_t dofs = model.num_dofs(), feet = model.num_feet();
  const auto q = reader.ReadArray<double>("/rollout/q_GB_wxyz").data;
  const auto joints = reader.ReadArray<double>("/rollout/joint_pos_rad").data;
  const auto contact = reader.ReadArray<uint8_t>("/rollout/foot_contact").data;
  const auto command = reader.ReadArray<double>("/rollout/command").data;
  const auto v = reader.ReadArray<double>("/rollout/v_GB_B").data;
  const auto alive = reader.ReadArray<uint8_t>("/rollout/alive").data;
  const size_t n = static_cast<size_t>(steps * episodes);
  if (q.size() != 4 * n || joints.size() != dofs * n || contact.size() != feet * n ||
      command.size() != 3 * n || v.size() != 3 * n || alive.size() != n)
    throw Error(file + ": the /rollout datasets do not match (steps x episodes) of p_GB_G");
  std::vector<int32_t> expert;
  if (reader.Has("/rollout/active_expert"))
    expert = reader.ReadArray<int32_t>("/rollout/active_expert").data;

  Replay r;
  int64_t frames = 0;
  while (frames < steps && alive[frames * episodes + episode]) ++frames;
  frames = std::min(steps, frames + 1);  // the step that ended the episode
  r.num_frames = static_cast<int>(frames);
  const auto time = reader.ReadArray<double>("/rollout/time_s").data;
  r.dt_s = time.size() > 1 ? time[1] - time[0] : sim.dt_s * sim.decimation;
  const auto command0 = reader.GetDoublesAttribute("/", "command");
  char title[256];
  std::snprintf(title, sizeof(title), "%s, play episode %lld, command (%.2f, %.2f, %.2f)",
                provenance.input_paths[0].c_str(), static_cast<long long>(episode),
                command0.size() > 0 ? command0[0] : 0.0, command0.size() > 1 ? command0[1] : 0.0,
                command0.size() > 2 ? command0[2] : 0.0);
  r.title = title;
  r.outcome = frames < steps ? "fell" : "ran to the end";
  for (const auto& body : model.description.bodies) r.body_names.push_back(body.name);
  r.foot_names = model.config.foot_links;
  if (reader.HasAttribute("/", "expert_names"))
    r.expert_names = reader.GetStringsAttribute("/", "expert_names");
  r.shapes = RobotShapes(model);
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  std::vector<double> angles(dofs);
  for (int64_t t = 0; t < frames; ++t) {
    const size_t k = static_cast<size_t>(t * episodes + episode);
    const Eigen::Vector3d p_GB_G(p.data[3 * k], p.data[3 * k + 1], p.data[3 * k + 2]);
    const Eigen::Quaterniond q_GB(q[4 * k], q[4 * k + 1], q[4 * k + 2], q[4 * k + 3]);
    for (size_t j = 0; j < dofs; ++j) angles[j] = joints[dofs * k + j];
    for (double x : BodyPoses(model, p_GB_G, q_GB, angles)) r.X_GB.push_back(static_cast<float>(x));
    for (size_t f = 0; f < feet; ++f) r.foot_contact.push_back(contact[feet * k + f]);
    for (int c = 0; c < 3; ++c) {
      r.command.push_back(static_cast<float>(command[3 * k + c]));
      r.v_GB_B.push_back(static_cast<float>(v[3 * k + c]));
    }
    r.active_expert.push_back(static_cast<int8_t>(expert.empty() ? -1 : expert[k]));
    x_min = std::min(x_min, p_GB_G.x());
    x_max = std::max(x_max, p_GB_G.x());
    y_min = std::min(y_min, p_GB_G.y());
    y_max = std::max(y_max, p_GB_G.y());
  }
  const size_t first = static_cast<size_t>(episode) * 3, last = (frames - 1) * episodes * 3 + first;
  r.start_x_m = p.data[first];
  r.finish_x_m = p.data[last];
  r.y_min_m = y_min - 1.0;
  r.y_max_m = y_max + 1.0;
  if (provenance.input_paths.size() > 1) {
    const terrain::TerrainMap map = terrain::ReadTerrainFile(provenance.input_paths[1]);
    r.terrain = TerrainPatch(map.heightfield, sim.contact, x_min - 3.0, x_max + 3.0, y_min - 3.0,
                             y_max + 3.0);
  } else {  // the plane: a flat patch under the path
    terrain::Heightfield plane;
    plane.cell_size_m = 0.5;
    plane.origin_x_m = std::floor(x_min) - 3.0;
    plane.origin_y_m = std::floor(y_min) - 3.0;
    plane.nx = static_cast<int>((x_max - plane.origin_x_m + 3.0) / plane.cell_size_m) + 2;
    plane.ny = static_cast<int>((y_max - plane.origin_y_m + 3.0) / plane.cell_size_m) + 2;
    plane.height_m.assign(static_cast<size_t>(plane.nx) * plane.ny, 0.0f);
    sim::ContactConfig flat = sim.contact;
    flat.terrain_surface = "bilinear";
    r.terrain = TerrainPatch(plane, flat, -1e300, 1e300, -1e300, 1e300);
  }
  return r;
}

}  // namespace mtac::view
