#include "stages/env_state_gather.h"

#include <unistd.h>

#include <fstream>
#include <iterator>
#include <memory>

#include "core/error.h"
#include "core/mpi_world.h"

namespace mtac::stages {
namespace {

std::filesystem::path TempFile(const std::string& what, int rank) {
  return std::filesystem::temp_directory_path() /
         ("mtac_" + what + "_" + std::to_string(::getpid()) + "_rank" + std::to_string(rank) +
          ".h5");
}

}  // namespace

void GatheredEnvState::Gather(const env::LocomotionEnv& env, const std::string& group) {
  Clear();
  const std::filesystem::path mine = TempFile("env_block", mpi::Rank());
  {
    h5::Writer writer(mine);
    env.SaveState(writer, group);
    writer.Commit();
  }
  std::string bytes;
  {
    std::ifstream in(mine, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    ThrowUnless(in.good() || in.eof(), mine.string() + ": cannot read back the state just saved");
  }
  std::error_code ignored;
  std::filesystem::remove(mine, ignored);
  const std::vector<std::string> parts = mpi::GatherToRoot(bytes);
  for (size_t r = 0; r < parts.size(); ++r) {
    blocks_.push_back(TempFile("env_blocks", static_cast<int>(r)));
    std::ofstream out(blocks_.back(), std::ios::binary | std::ios::trunc);
    out.write(parts[r].data(), static_cast<std::streamsize>(parts[r].size()));
    out.close();
    ThrowUnless(out.good(), blocks_.back().string() + ": cannot write a rank's state");
  }
}

void GatheredEnvState::Write(h5::Writer& out, const std::string& group) const {
  ThrowUnless(!blocks_.empty(), "environment state: nothing gathered");
  std::vector<std::unique_ptr<h5::Reader>> readers;
  std::vector<const h5::Reader*> blocks;
  for (const auto& path : blocks_) {
    readers.push_back(std::make_unique<h5::Reader>(path));
    blocks.push_back(readers.back().get());
  }
  env::LocomotionEnv::MergeBlockStates(blocks, group, out);
}

void GatheredEnvState::Clear() {
  std::error_code ignored;
  for (const auto& path : blocks_) std::filesystem::remove(path, ignored);
  blocks_.clear();
}

}  // namespace mtac::stages
