#include "process_group.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>

#ifdef AUVNAV_WITH_MPI
#include <mpi.h>
#endif

namespace auvnav::apps {
namespace {

// Whether an MPI launcher started us: Open MPI's mpirun, or a PMI/PMIx starter such as srun.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

ProcessGroup::ProcessGroup([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef AUVNAV_WITH_MPI
  if (!launched_by_mpi()) return;
  MPI_Init(&argc, &argv);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  if (launched_by_mpi())
    std::fprintf(stderr,
                 "auvnav: started by an MPI launcher, but built without MPI "
                 "(AUVNAV_WITH_MPI=OFF): every process will run the whole job alone\n");
#endif
}

ProcessGroup::~ProcessGroup() {
#ifdef AUVNAV_WITH_MPI
  if (mpi_) MPI_Finalize();
#endif
}

bool ProcessGroup::built_with_mpi() {
#ifdef AUVNAV_WITH_MPI
  return true;
#else
  return false;
#endif
}

void ProcessGroup::barrier() const {
#ifdef AUVNAV_WITH_MPI
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

bool ProcessGroup::all(bool ok) const {
#ifdef AUVNAV_WITH_MPI
  if (mpi_) {
    int mine = ok ? 1 : 0, every = 0;
    MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return every == 1;
  }
#endif
  return ok;
}

double ProcessGroup::max(double value) const {
#ifdef AUVNAV_WITH_MPI
  if (mpi_) {
    double most = value;
    MPI_Allreduce(&value, &most, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return most;
  }
#endif
  return value;
}

std::string part_name(int k, int n) {
  char name[64];
  std::snprintf(name, sizeof name, "part-%04d-of-%04d", k, n);
  return name;
}

bool run_parts(const ProcessGroup& group, int parts, bool resume,
               const std::function<bool(int)>& complete, const std::function<void(int)>& run,
               const std::string& what, const std::string& kept_in) {
  bool ok = true;
  for (int k = group.rank(); k < parts; k += group.size()) {
    try {
      if (resume && complete(k)) {
        std::printf("[rank %d] %s %s: already complete, kept\n", group.rank(), what.c_str(),
                    part_name(k, parts).c_str());
        continue;
      }
      run(k);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "auvnav: [rank %d] %s %s failed: %s\n", group.rank(), what.c_str(),
                   part_name(k, parts).c_str(), e.what());
      ok = false;
    }
  }
  std::fflush(stdout);
  const bool all_done = group.all(ok);
  if (!all_done && group.rank() == 0)
    std::fprintf(stderr,
                 "auvnav: %s: some parts failed; the completed ones are kept in %s, re-run with "
                 "--resume to do only the rest\n",
                 what.c_str(), kept_in.c_str());
  return all_done;
}

}  // namespace auvnav::apps
