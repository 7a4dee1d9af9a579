// The processes of one job: the ranks of an MPI launch (mpirun, srun), or this process alone.
// MPI is an optional component of the build (AUVNAV_WITH_MPI); without it, or when the process
// was not started by an MPI launcher, the group is one process and every call is trivial, so the
// same commands run unchanged on a laptop and on a cluster. No MPI type appears in this header.
#pragma once

#include <functional>
#include <string>

namespace auvnav::apps {

class ProcessGroup {
 public:
  // Joins the MPI job when launched by one; otherwise a group of one, without touching MPI.
  ProcessGroup(int& argc, char**& argv);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool uses_mpi() const { return mpi_; }
  static bool built_with_mpi();

  void barrier() const;
  // True on every rank if and only if `ok` on every rank.
  bool all(bool ok) const;
  // Wall time (s) the slowest rank reports, on every rank.
  double max(double value) const;

 private:
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
};

// Parts 0..parts-1 of a job spread over the group: part k runs on rank k % size. With `resume`,
// parts for which `complete(k)` holds are skipped. A part that throws is reported with its rank
// and message and the others go on. Returns, on every rank, whether every part is now complete;
// when not, rank 0 says that the completed parts are kept in `kept_in` for a --resume.
bool run_parts(const ProcessGroup& group, int parts, bool resume,
               const std::function<bool(int)>& complete, const std::function<void(int)>& run,
               const std::string& what, const std::string& kept_in);

// "part-0003-of-0008": the name of part k of n in a parts folder.
std::string part_name(int k, int n);

}  // namespace auvnav::apps
