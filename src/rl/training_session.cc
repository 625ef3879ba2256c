#include "rl/training_session.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "core/mpi_world.h"

namespace mtac::rl {

std::string ClockText(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buffer;
}

std::filesystem::path CsvLogPathFor(const std::filesystem::path& policy) {
  std::filesystem::path csv = policy;
  csv.replace_extension();
  csv += "_log.csv";
  return csv;
}

TrainingSession::TrainingSession(std::vector<std::string> columns, TrainingSessionOptions options,
                                 std::chrono::steady_clock::time_point start)
    : log_(std::move(columns)), options_(std::move(options)), start_(start) {
  column("wall_time_s");  // every log has it: the progress line and resume read it
}

size_t TrainingSession::column(const std::string& name) const {
  const auto& columns = log_.columns();
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw Error("training log: no column '" + name + "'");
  return static_cast<size_t>(it - columns.begin());
}

void TrainingSession::Resume(const h5::Reader& reader, int64_t iteration,
                             const std::function<bool(const std::string&)>& added_later) {
  log_.Read(reader, "/log", added_later);
  log_.Truncate(static_cast<size_t>(iteration));
  if (log_.num_rows() > 0) wall_offset_s_ = log_.column("wall_time_s").back();
}

double TrainingSession::wall_time_s() const {
  return wall_offset_s_ +
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

TrainingOutcome TrainingSession::Run(const TrainingSteps& steps) {
  const auto save = [&](bool complete) {
    if (steps.prepare_save) steps.prepare_save();
    if (!options_.write_files) return;
    h5::Writer writer(options_.out);
    steps.save(writer, complete);
    log_.Write(writer, "/log");
    writer.Commit();
    log_.WriteCsv(CsvLogPathFor(options_.out));
  };
  TrainingOutcome outcome;
  const size_t wall_column = column("wall_time_s");
  const int64_t first = steps.iteration();
  const auto session_start = std::chrono::steady_clock::now();
  while (steps.iteration() < options_.max_iterations) {
    std::vector<double> row = steps.run_iteration();
    const int64_t done = steps.iteration();
    if (steps.model)
      if (const std::string bad = NonFiniteParameter(*steps.model); !bad.empty())
        throw Error(options_.out.string() + ": training diverged at iteration " +
                    std::to_string(done) + " (" + bad +
                    "); nothing of that iteration is saved, the file keeps its last checkpoint "
                    "if it has one");
    log_.Append(row);
    const bool last = done >= options_.max_iterations;
    const bool stop = mpi::AnyTrue(options_.stop && options_.stop->load());
    if (!options_.quiet && options_.write_files) {
      const double session =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start).count();
      const double per_iteration = session / static_cast<double>(done - first);
      std::printf(
          "%s | %s elapsed, ETA %s\n", steps.progress(row).c_str(),
          ClockText(row[wall_column]).c_str(),
          ClockText(per_iteration * static_cast<double>(options_.max_iterations - done)).c_str());
      std::fflush(stdout);
    }
    outcome.last_row = std::move(row);
    if (last || stop || done % options_.save_interval == 0) save(last);
    if (stop && !last) {
      outcome.interrupted = true;
      break;
    }
  }
  outcome.iterations_done = steps.iteration();
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return outcome;
}

}  // namespace mtac::rl
