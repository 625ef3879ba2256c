#include "rl/checkpoint.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/rng_io.h"
#include "rl/activation.h"

namespace mtac::rl {

namespace {

std::string Join(const std::vector<int64_t>& values) {
  std::ostringstream out;
  out << "[";
  for (size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  out << "]";
  return out.str();
}

std::vector<int64_t> LayerSizes(const Mlp& mlp) {
  std::vector<int64_t> sizes;
  for (int s : mlp.shape().layer_sizes()) sizes.push_back(s);
  return sizes;
}

const char* ActivationName(Activation activation) {
  return kActivationNames[static_cast<int>(activation)];
}

void WriteTensors(h5::Writer& writer, const std::string& prefix, const ActorCritic& model,
                  const float* flat) {
  for (const ParameterTensor& tensor : model.tensors()) {
    std::vector<hsize_t> dims(tensor.dims.begin(), tensor.dims.end());
    writer.WriteArray(prefix + tensor.name, flat + tensor.offset, dims);
  }
}

// Reads an array and checks its dims, naming the file and dataset on a mismatch.
template <class T>
h5::Array<T> ReadChecked(const h5::Reader& reader, const std::string& name,
                         const std::vector<uint64_t>& dims) {
  h5::Array<T> array = reader.ReadArray<T>(name);
  const std::vector<uint64_t> got(array.dims.begin(), array.dims.end());
  if (got != dims) {
    std::vector<int64_t> expected(dims.begin(), dims.end()), actual(got.begin(), got.end());
    throw Error(reader.path().string() + ": " + name + ": expected shape " + Join(expected) +
                ", got " + Join(actual));
  }
  return array;
}

void ReadTensors(const h5::Reader& reader, const std::string& prefix, const ActorCritic& model,
                 float* flat) {
  for (const ParameterTensor& tensor : model.tensors()) {
    const h5::Array<float> array = ReadChecked<float>(reader, prefix + tensor.name, tensor.dims);
    for (size_t k = 0; k < array.size(); ++k)
      if (!std::isfinite(array.data[k]))
        throw Error(reader.path().string() + ": " + prefix + tensor.name + "[" + std::to_string(k) +
                    "] is " + std::to_string(array.data[k]) +
                    ": the stored learner state is unusable (a diverged run or a damaged file)");
    std::copy(array.data.begin(), array.data.end(), flat + tensor.offset);
  }
}

void CheckNetwork(const h5::Reader& reader, const std::string& group, const Mlp& mlp) {
  const std::vector<int64_t> expected = LayerSizes(mlp);
  const std::vector<int64_t> stored = reader.ReadArray<int64_t>(group + "/layer_sizes").data;
  if (stored != expected)
    throw Error(reader.path().string() + ": " + group + "/layer_sizes: checkpoint network is " +
                Join(stored) + ", the configured network is " + Join(expected));
  const std::string activation = reader.ReadString(group + "/activation");
  const std::string configured = ActivationName(mlp.shape().activation);
  if (activation != configured)
    throw Error(reader.path().string() + ": " + group + "/activation: checkpoint has '" +
                activation + "', the configured network has '" + configured + "'");
}

h5::Reader OpenCheckpoint(const std::filesystem::path& path, const ActorCritic& model) {
  h5::Reader reader = h5::Reader::OpenArtifact(path, kCheckpointSchema, kCheckpointSchemaVersion);
  CheckNetwork(reader, "/actor", model.actor());
  CheckNetwork(reader, "/critic", model.critic());
  return reader;
}

}  // namespace

void WriteLearnerState(const OnPolicyRunner& runner, h5::Writer& writer) {
  WriteLearnerState(runner.ppo(), runner.iteration(), writer);
  runner.episode_stats().Save(writer, "/progress/episodes");
}

void WriteLearnerState(const Ppo& ppo, int64_t iteration, h5::Writer& writer) {
  const ActorCritic& model = ppo.model();
  writer.WriteArray("/actor/layer_sizes", LayerSizes(model.actor()));
  writer.WriteString("/actor/activation", ActivationName(model.actor().shape().activation));
  writer.WriteArray("/critic/layer_sizes", LayerSizes(model.critic()));
  writer.WriteString("/critic/activation", ActivationName(model.critic().shape().activation));
  WriteTensors(writer, "/", model, model.params());
  WriteTensors(writer, "/optimizer/exp_avg/", model, ppo.optimizer().exp_avg());
  WriteTensors(writer, "/optimizer/exp_avg_sq/", model, ppo.optimizer().exp_avg_sq());
  writer.WriteScalar("/optimizer/step", ppo.optimizer().step());
  writer.WriteScalar("/optimizer/learning_rate", ppo.learning_rate());
  WriteRng(writer, "/rng/minibatch_permutation", ppo.permutation_rng());
  writer.WriteScalar("/rng/num_action_noise_streams", static_cast<int64_t>(ppo.num_shards()));
  for (int s = 0; s < ppo.num_shards(); ++s)
    WriteRng(writer, "/rng/action_noise_" + std::to_string(s), ppo.action_noise_rng(s));
  writer.WriteScalar("/progress/iteration", iteration);
}

void SaveCheckpoint(const OnPolicyRunner& runner, const std::filesystem::path& path,
                    ArtifactHeader header) {
  h5::Writer writer(path);
  header.schema = kCheckpointSchema;
  header.schema_version = kCheckpointSchemaVersion;
  WriteProvenance(writer, header);
  WriteLearnerState(runner, writer);
  writer.Commit();
}

void LoadCheckpoint(const std::filesystem::path& path, OnPolicyRunner& runner) {
  const h5::Reader reader = OpenCheckpoint(path, runner.ppo().model());
  ReadLearnerState(reader, runner);
}

void ReadLearnerState(const h5::Reader& reader, OnPolicyRunner& runner) {
  int64_t iteration = 0;
  ReadLearnerState(reader, runner.ppo(), iteration);
  runner.set_iteration(iteration);
  // Files before 2026-12-18 have no episode statistics: they restart from none.
  if (reader.Has("/progress/episodes/running_return"))
    runner.episode_stats().Load(reader, "/progress/episodes");
  else
    runner.episode_stats().ResetRunning();
}

void ReadLearnerState(const h5::Reader& reader, Ppo& ppo, int64_t& iteration_out) {
  ActorCritic& model = ppo.model();
  const std::filesystem::path& path = reader.path();
  CheckNetwork(reader, "/actor", model.actor());
  CheckNetwork(reader, "/critic", model.critic());
  const auto streams = reader.ReadScalar<int64_t>("/rng/num_action_noise_streams");
  if (streams != ppo.num_shards())
    throw Error(path.string() + ": /rng/num_action_noise_streams: checkpoint has " +
                std::to_string(streams) + ", the configured num_work_shards is " +
                std::to_string(ppo.num_shards()));
  // Read everything before changing the learner, so a failure leaves it untouched.
  ActorCritic params(model.shape());
  Adam optimizer(model.flat_size());
  ReadTensors(reader, "/", model, params.params());
  ReadTensors(reader, "/optimizer/exp_avg/", model, optimizer.exp_avg());
  ReadTensors(reader, "/optimizer/exp_avg_sq/", model, optimizer.exp_avg_sq());
  optimizer.set_step(reader.ReadScalar<int64_t>("/optimizer/step"));
  const double learning_rate = reader.ReadScalar<double>("/optimizer/learning_rate");
  Rng permutation_rng;
  ReadRng(reader, "/rng/minibatch_permutation", permutation_rng);
  std::vector<Rng> noise(ppo.num_shards());
  for (int s = 0; s < ppo.num_shards(); ++s)
    ReadRng(reader, "/rng/action_noise_" + std::to_string(s), noise[s]);
  const int64_t iteration = reader.ReadScalar<int64_t>("/progress/iteration");

  std::copy_n(params.params(), model.flat_size(), model.params());
  std::copy_n(optimizer.exp_avg(), model.flat_size(), ppo.optimizer().exp_avg());
  std::copy_n(optimizer.exp_avg_sq(), model.flat_size(), ppo.optimizer().exp_avg_sq());
  ppo.optimizer().set_step(optimizer.step());
  ppo.set_learning_rate(learning_rate);
  ppo.permutation_rng() = permutation_rng;
  for (int s = 0; s < ppo.num_shards(); ++s) ppo.action_noise_rng(s) = noise[s];
  iteration_out = iteration;
}

void LoadPolicyParameters(const std::filesystem::path& path, ActorCritic& model) {
  const h5::Reader reader = OpenCheckpoint(path, model);
  ReadPolicyParameters(reader, model);
}

void ReadPolicyParameters(const h5::Reader& reader, ActorCritic& model) {
  CheckNetwork(reader, "/actor", model.actor());
  CheckNetwork(reader, "/critic", model.critic());
  ActorCritic params(model.shape());
  ReadTensors(reader, "/", model, params.params());
  std::copy_n(params.params(), model.flat_size(), model.params());
}

}  // namespace mtac::rl
