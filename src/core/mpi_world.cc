#include "core/mpi_world.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#ifdef MTAC_HAVE_MPI
// The C API only (OpenMPI's and MPICH's C++ bindings are deprecated and need libmpi_cxx).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace mtac::mpi {
namespace {
bool g_active = false;       // MPI_Init was called
int g_rank = 0, g_size = 1;  // of MPI_COMM_WORLD, read once by Init
double g_communication_s = 0.0;
double g_received_bytes = 0.0;  // from other ranks

// Adds the wall time of its scope to g_communication_s.
class CommunicationTimer {
 public:
  CommunicationTimer() : start_(std::chrono::steady_clock::now()) {}
  ~CommunicationTimer() {
    g_communication_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

#ifdef MTAC_HAVE_MPI
int CheckedCount(int64_t n) {
  if (n < 0 || n > std::numeric_limits<int>::max())
    throw std::length_error("mpi: a message of " + std::to_string(n) +
                            " elements is beyond MPI's int counts");
  return static_cast<int>(n);
}

// Counts and displacements of an Allgatherv whose parts have `counts` elements.
void Displacements(const std::vector<int>& counts, std::vector<int>& displs) {
  displs.assign(counts.size(), 0);
  int64_t at = 0;
  for (size_t r = 0; r < counts.size(); ++r) {
    displs[r] = CheckedCount(at);
    at += counts[r];
  }
  CheckedCount(at);
}

template <class T>
std::vector<T> AllGatherTyped(const std::vector<T>& mine, MPI_Datatype type) {
  if (!g_active) return mine;
  const CommunicationTimer timer;
  int count = CheckedCount(static_cast<int64_t>(mine.size()));
  std::vector<int> counts(g_size), displs;
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  Displacements(counts, displs);
  std::vector<T> all(static_cast<size_t>(displs.back()) + counts.back());
  g_received_bytes += static_cast<double>(sizeof(T) * (all.size() - mine.size()));
  MPI_Allgatherv(mine.data(), count, type, all.data(), counts.data(), displs.data(), type,
                 MPI_COMM_WORLD);
  return all;
}

// Elements [first, first + count) of slice `j` when `length` elements are cut into `n` slices.
void Slice(int64_t length, int j, int n, int64_t& first, int64_t& count) {
  first = length * j / n;
  count = length * (j + 1) / n - first;
}
#endif

}  // namespace

void Init(int* argc, char*** argv) {
#ifdef MTAC_HAVE_MPI
  // Only under a launcher: outside mpirun one process needs no MPI (and OpenMPI's singleton
  // start would look for a daemon).
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK")) {
    MPI_Init(argc, argv);
    g_active = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  }
#else
  (void)argc;
  (void)argv;
#endif
}

void Finalize() {
#ifdef MTAC_HAVE_MPI
  if (g_active) MPI_Finalize();
  g_active = false;
  g_rank = 0;
  g_size = 1;
#endif
}

void Abort(int code) {
#ifdef MTAC_HAVE_MPI
  if (g_active) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::_Exit(code);
}

int Rank() { return g_rank; }

int Size() { return g_size; }

std::string AgreeOnError(const std::string& error) {
#ifdef MTAC_HAVE_MPI
  if (g_active) {
    const CommunicationTimer timer;
    const int size = Size();
    int mine = error.empty() ? size : Rank();
    int first = size;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (first == size) return "";
    int length = static_cast<int>(error.size());
    MPI_Bcast(&length, 1, MPI_INT, first, MPI_COMM_WORLD);
    std::vector<char> text(error.begin(), error.end());
    text.resize(length);
    MPI_Bcast(text.data(), length, MPI_CHAR, first, MPI_COMM_WORLD);
    const std::string message(text.begin(), text.end());
    return Rank() == first ? error : message + " (rank " + std::to_string(first) + ")";
  }
#endif
  return error;
}

void RunAgreed(const std::function<void()>& work) {
  std::string error;
  try {
    work();
  } catch (const std::exception& e) {
    error = e.what();
    if (error.empty()) error = "unknown error";
  }
  const std::string first = AgreeOnError(error);
  if (!first.empty()) throw AgreedError(first);
}

int Broadcast(int value, int root) {
#ifdef MTAC_HAVE_MPI
  if (g_active) {
    const CommunicationTimer timer;
    MPI_Bcast(&value, 1, MPI_INT, root, MPI_COMM_WORLD);
  }
#else
  (void)root;
#endif
  return value;
}

bool AnyTrue(bool value) {
#ifdef MTAC_HAVE_MPI
  if (g_active) {
    const CommunicationTimer timer;
    int mine = value ? 1 : 0, any = 0;
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return any != 0;
  }
#endif
  return value;
}

int FirstRankDiffering(const std::string& value) {
#ifdef MTAC_HAVE_MPI
  if (g_active) {
    const CommunicationTimer timer;
    int length = static_cast<int>(value.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string root = value;
    root.resize(static_cast<size_t>(length));
    MPI_Bcast(root.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
    int mine = root == value ? g_size : g_rank, first = g_size;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return first == g_size ? -1 : first;
  }
#else
  (void)value;
#endif
  return -1;
}

std::vector<double> AllGather(const std::vector<double>& mine) {
#ifdef MTAC_HAVE_MPI
  return AllGatherTyped(mine, MPI_DOUBLE);
#else
  return mine;
#endif
}

std::vector<int64_t> AllGather(const std::vector<int64_t>& mine) {
#ifdef MTAC_HAVE_MPI
  return AllGatherTyped(mine, MPI_INT64_T);
#else
  return mine;
#endif
}

std::vector<uint64_t> AllGather(const std::vector<uint64_t>& mine) {
#ifdef MTAC_HAVE_MPI
  return AllGatherTyped(mine, MPI_UINT64_T);
#else
  return mine;
#endif
}

void AllGatherInPlace(float* all, const std::vector<int64_t>& counts) {
#ifdef MTAC_HAVE_MPI
  if (!g_active) return;
  const CommunicationTimer timer;
  std::vector<int> c(counts.size()), displs;
  for (size_t r = 0; r < counts.size(); ++r) c[r] = CheckedCount(counts[r]);
  Displacements(c, displs);
  g_received_bytes += 4.0 * (static_cast<double>(displs.back()) + c.back() - c[g_rank]);
  MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_FLOAT, all, c.data(), displs.data(), MPI_FLOAT,
                 MPI_COMM_WORLD);
#else
  (void)all;
  (void)counts;
#endif
}

std::vector<std::string> GatherToRoot(const std::string& mine) {
#ifdef MTAC_HAVE_MPI
  if (g_active) {
    const CommunicationTimer timer;
    int count = CheckedCount(static_cast<int64_t>(mine.size()));
    std::vector<int> counts(g_size), displs;
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<char> all;
    if (g_rank == 0) {
      Displacements(counts, displs);
      all.resize(static_cast<size_t>(displs.back()) + counts.back());
    }
    MPI_Gatherv(mine.data(), count, MPI_CHAR, all.data(), counts.data(), displs.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    std::vector<std::string> parts;
    if (g_rank == 0)
      for (int r = 0; r < g_size; ++r)
        parts.emplace_back(all.data() + displs[r], static_cast<size_t>(counts[r]));
    return parts;
  }
#endif
  return {mine};
}

void OrderedSum(const std::vector<const float*>& local, const std::vector<int>& num_local,
                int64_t length, float* sum) {
  std::fill(sum, sum + length, 0.0f);
  if (!g_active) {
    for (const float* b : local)
      for (int64_t k = 0; k < length; ++k) sum[k] += b[k];
    return;
  }
#ifndef MTAC_HAVE_MPI
  (void)num_local;
#else
  const CommunicationTimer timer;
  const int n = g_size, me = g_rank;
  if (static_cast<int>(num_local.size()) != n || num_local[me] != static_cast<int>(local.size()))
    throw std::invalid_argument("mpi::OrderedSum: num_local does not match the ranks");
  // 1. Rank j receives slice j of every buffer: sent in rank order, each rank's in its order.
  std::vector<int> send_counts(n), send_displs, recv_counts(n), recv_displs;
  int64_t my_first, my_count;
  Slice(length, me, n, my_first, my_count);
  // Kept between calls: the learner sums every minibatch's gradient.
  static std::vector<float> send, recv;
  send.clear();
  for (int j = 0; j < n; ++j) {
    int64_t first, count;
    Slice(length, j, n, first, count);
    send_counts[j] = CheckedCount(count * static_cast<int64_t>(local.size()));
    for (const float* b : local) send.insert(send.end(), b + first, b + first + count);
    recv_counts[j] = CheckedCount(my_count * num_local[j]);
  }
  Displacements(send_counts, send_displs);
  Displacements(recv_counts, recv_displs);
  recv.resize(static_cast<size_t>(recv_displs.back()) + recv_counts.back());
  g_received_bytes += 4.0 * static_cast<double>(recv.size() - recv_counts[me]);
  g_received_bytes += 4.0 * static_cast<double>(length - my_count);
  MPI_Alltoallv(send.data(), send_counts.data(), send_displs.data(), MPI_FLOAT, recv.data(),
                recv_counts.data(), recv_displs.data(), MPI_FLOAT, MPI_COMM_WORLD);
  // 2. This rank's slice, summed buffer by buffer in the global order.
  float* mine = sum + my_first;
  if (my_count > 0)
    for (size_t at = 0; at < recv.size(); at += static_cast<size_t>(my_count))
      for (int64_t k = 0; k < my_count; ++k) mine[k] += recv[at + static_cast<size_t>(k)];
  // 3. Every rank's slice to every rank.
  std::vector<int> slice_counts(n), slice_displs;
  for (int j = 0; j < n; ++j) {
    int64_t first, count;
    Slice(length, j, n, first, count);
    slice_counts[j] = CheckedCount(count);
  }
  Displacements(slice_counts, slice_displs);
  MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_FLOAT, sum, slice_counts.data(), slice_displs.data(),
                 MPI_FLOAT, MPI_COMM_WORLD);
#endif
}

double CommunicationSeconds() { return g_communication_s; }

double CommunicationBytes() { return g_received_bytes; }

}  // namespace mtac::mpi
