#include "hrl/load_policy_driver.h"

#include <string>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "hrl/high_policy_file.h"
#include "hrl/mtac_policy_driver.h"
#include "policy/policy_file.h"
#include "policy/single_policy_driver.h"

namespace mtac::hrl {

std::unique_ptr<policy::PolicyDriver> LoadPolicyDriver(const std::filesystem::path& path,
                                                       int num_robots) {
  std::string schema;
  {
    const h5::Reader reader(path);
    if (!reader.HasAttribute("/", "schema"))
      throw Error(path.string() + ": not an mtac artifact (no 'schema' attribute)");
    schema = reader.GetStringAttribute("/", "schema");
  }
  if (schema == policy::kPolicySchema)
    return std::make_unique<policy::SinglePolicyDriver>(policy::LoadPolicy(path), num_robots);
  if (schema == kHighPolicySchema)
    return std::make_unique<MtacPolicyDriver>(LoadHighPolicy(path), num_robots);
  throw Error(path.string() + ": schema '" + schema + "' is not a policy (expected '" +
              policy::kPolicySchema + "' or '" + kHighPolicySchema + "')");
}

}  // namespace mtac::hrl
