#include "core/mpi_world.h"

#include <cstdlib>
#include <vector>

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

int Rank() { return g_rank; }

int Size() { return g_size; }

std::string AgreeOnError(const std::string& error) {
#ifdef MTAC_HAVE_MPI
  if (g_active) {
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

int Broadcast(int value, int root) {
#ifdef MTAC_HAVE_MPI
  if (g_active) MPI_Bcast(&value, 1, MPI_INT, root, MPI_COMM_WORLD);
#else
  (void)root;
#endif
  return value;
}

}  // namespace mtac::mpi
