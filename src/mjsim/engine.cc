#include "mjsim/engine.h"

#include "core/error.h"
#include "mjsim/mjcf.h"

namespace mtac::mjsim {

Engine ParseEngine(const std::string& name, const std::string& where) {
  if (name == "simbody") return Engine::kSimbody;
  if (name == "mujoco") return Engine::kMujoco;
  throw Error(where + ": expected engine simbody or mujoco, got '" + name + "'");
}

sim::ExternalPhysicsFactory PhysicsFactory(Engine engine, const MujocoPhysicsOptions& options) {
  if (engine == Engine::kSimbody) return {};
  return [options](std::shared_ptr<const sim::RobotModel> model, const sim::TerrainSurface& surface,
                   int num_robots) -> std::unique_ptr<sim::ExternalPhysics> {
    return std::make_unique<MujocoPhysics>(std::move(model), surface, num_robots, options);
  };
}

std::string EngineIdentity(Engine engine) {
  return engine == Engine::kMujoco ? MujocoIdentity() : std::string();
}

}  // namespace mtac::mjsim
