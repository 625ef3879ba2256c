#include "core/rng_io.h"

#include <algorithm>

#include "core/error.h"

namespace mtac {

void WriteRng(h5::Writer& writer, const std::string& group, const Rng& rng) {
  const Rng::State& state = rng.state();
  writer.WriteArray(group + "/state", state.data(), {4});
  writer.WriteScalar(group + "/has_cached_normal", static_cast<uint8_t>(rng.has_cached_normal()));
  writer.WriteScalar(group + "/cached_normal", rng.cached_normal());
}

void ReadRng(const h5::Reader& reader, const std::string& group, Rng& rng) {
  const h5::Array<uint64_t> state = reader.ReadArray<uint64_t>(group + "/state");
  if (state.dims != std::vector<hsize_t>{4}) {
    std::string got;
    for (hsize_t d : state.dims) got += (got.empty() ? "" : ", ") + std::to_string(d);
    throw Error(reader.path().string() + ": " + group + "/state: expected shape [4], got [" + got +
                "]");
  }
  rng.set_state({state.data[0], state.data[1], state.data[2], state.data[3]});
  rng.set_cached_normal(reader.ReadScalar<uint8_t>(group + "/has_cached_normal") != 0,
                        reader.ReadScalar<double>(group + "/cached_normal"));
}

void WriteRngs(h5::Writer& writer, const std::string& group, const std::vector<const Rng*>& rngs) {
  const size_t n = rngs.size();
  std::vector<uint64_t> state(n * 4);
  std::vector<uint8_t> has(n);
  std::vector<double> cached(n);
  for (size_t i = 0; i < n; ++i) {
    std::copy(rngs[i]->state().begin(), rngs[i]->state().end(), state.begin() + i * 4);
    has[i] = rngs[i]->has_cached_normal();
    cached[i] = rngs[i]->cached_normal();
  }
  writer.WriteArray(group + "/state", state.data(), {n, 4});
  writer.WriteArray(group + "/has_cached_normal", has);
  writer.WriteArray(group + "/cached_normal", cached);
}

void ReadRngs(const h5::Reader& reader, const std::string& group, const std::vector<Rng*>& rngs) {
  const auto state = reader.ReadArray<uint64_t>(group + "/state").data;
  const auto has = reader.ReadArray<uint8_t>(group + "/has_cached_normal").data;
  const auto cached = reader.ReadArray<double>(group + "/cached_normal").data;
  if (state.size() != rngs.size() * 4 || has.size() != rngs.size() || cached.size() != rngs.size())
    throw Error(reader.path().string() + ": " + group + ": robot count differs from the config");
  for (size_t i = 0; i < rngs.size(); ++i) {
    rngs[i]->set_state({state[i * 4], state[i * 4 + 1], state[i * 4 + 2], state[i * 4 + 3]});
    rngs[i]->set_cached_normal(has[i] != 0, cached[i]);
  }
}

}  // namespace mtac
