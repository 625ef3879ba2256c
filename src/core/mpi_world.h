#pragma once
// The processes of one `mpirun` (docs/cluster.md): their rank and count, and the few collectives
// mtac needs: the agreement on an error, so that a failure on one rank ends every rank with the
// same one-line error; gathers in rank order; and a sum whose order of additions is fixed, so that
// data-parallel training gives the numbers one process gives. mtac calls MPI only when it was
// built with MPI (-DMTAC_MPI=auto|on finds OpenMPI) and launched by mpirun; otherwise this is one
// process of rank 0 and every call is trivial.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"

namespace mtac::mpi {

// main() calls Init first and Finalize last (also on errors).
void Init(int* argc, char*** argv);
void Finalize();
// Ends every rank at once with `code` (a failure in the middle of a collective loop, where the
// other ranks could not learn of it otherwise). Without MPI: this process exits with `code`.
[[noreturn]] void Abort(int code);

int Rank();
int Size();

// Every rank passes its own error ("" for none); every rank gets back the error of the lowest
// failing rank, or "" when none failed. A collective: every rank must call it.
std::string AgreeOnError(const std::string& error);
// The error RunAgreed throws on every rank. Any other exception under mpirun reached one rank
// only, and the others cannot learn of it: such a failure ends the run with Abort.
class AgreedError : public Error {
 public:
  using Error::Error;
};
// Runs `work` on every rank and agrees on its failure: when it threw on any rank, every rank
// throws AgreedError with the lowest failing rank's message (AgreeOnError). A collective.
void RunAgreed(const std::function<void()>& work);
// `value` of rank `root` on every rank. A collective.
int Broadcast(int value, int root = 0);
// Whether `value` is true on any rank. A collective.
bool AnyTrue(bool value);
// The lowest rank whose `value` differs from rank 0's, or -1 when all agree. A collective.
int FirstRankDiffering(const std::string& value);

// Every rank's `mine`, concatenated in rank order, on every rank (MPI_Allgatherv). Collectives.
std::vector<double> AllGather(const std::vector<double>& mine);
std::vector<int64_t> AllGather(const std::vector<int64_t>& mine);
std::vector<uint64_t> AllGather(const std::vector<uint64_t>& mine);
// The same in place: `all` holds every rank's part, rank r's at counts[0] + ... + counts[r - 1]
// with counts[r] elements; each rank's own part is already there and the others are filled in.
void AllGatherInPlace(float* all, const std::vector<int64_t>& counts);
// Every rank's bytes on rank 0, in rank order (one string per rank); empty elsewhere.
std::vector<std::string> GatherToRoot(const std::string& mine);

// sum[k] = ((0 + b_0[k]) + b_1[k]) + ... over the buffers of every rank in rank order (each
// rank's `local` buffers in their order), on every rank: the additions one process makes when it
// sums the same buffers in a loop, whatever the rank count. Traffic per rank is about
// 2 x length floats (a reduce-scatter by Alltoallv, each rank summing one slice, then an
// Allgatherv). `num_local` is the same list on every rank: how many buffers each rank has.
void OrderedSum(const std::vector<const float*>& local, const std::vector<int>& num_local,
                int64_t length, float* sum);

// Seconds spent in the collectives above since the start, and the bytes this rank received from
// the others in them (for the benchmarks).
double CommunicationSeconds();
double CommunicationBytes();

}  // namespace mtac::mpi
