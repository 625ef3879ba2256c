#pragma once
// The processes of one `mpirun` (docs/cluster.md): their rank and count, a broadcast, and the
// agreement on an error, so that a failure on one rank ends every rank with the same one-line
// error. mtac calls MPI only when it was built with MPI (-DMTAC_MPI=auto|on finds OpenMPI) and
// launched by mpirun; otherwise this is one process of rank 0 and every call is trivial.

#include <string>

namespace mtac::mpi {

// main() calls Init first and Finalize last (also on errors).
void Init(int* argc, char*** argv);
void Finalize();

int Rank();
int Size();

// Every rank passes its own error ("" for none); every rank gets back the error of the lowest
// failing rank, or "" when none failed. A collective: every rank must call it.
std::string AgreeOnError(const std::string& error);
// `value` of rank `root` on every rank. A collective.
int Broadcast(int value, int root = 0);

}  // namespace mtac::mpi
