// rank_group_from_environment: MPI when idapbc is built with it
// (IDAPBC_HAVE_MPI, CMake's find_package(MPI)), and the process was started
// by an MPI launcher.
#include <fmt/format.h>

#include <cstdlib>
#include <string>

#include "sweep_ranks.hpp"
#include "user_error.hpp"

#ifdef IDAPBC_HAVE_MPI
#include <mpi.h>
#endif

namespace idapbc::runtime {

namespace {

// The launcher's world size, from the variables Open MPI, MPICH/Hydra and
// Slurm's PMI set; 0 when none is set (not started by a launcher).
int launcher_world_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* value = std::getenv(name)) return std::atoi(value);
  if (std::getenv("PMIX_RANK")) return 1;
  return 0;
}

#ifdef IDAPBC_HAVE_MPI
class MpiGroup : public RankGroup {
 public:
  MpiGroup() {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiGroup() override { MPI_Finalize(); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::vector<std::string> gather(const std::string& mine) override {
    int length = static_cast<int>(mine.size());
    std::vector<int> lengths(static_cast<std::size_t>(size_));
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(static_cast<std::size_t>(size_), 0);
    std::string all;
    if (rank_ == 0) {
      long total = 0;
      for (int r = 0; r < size_; ++r) {
        offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
        total += lengths[static_cast<std::size_t>(r)];
      }
      all.resize(static_cast<std::size_t>(total));
    }
    MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
                0, MPI_COMM_WORLD);
    if (rank_ != 0) return {};
    std::vector<std::string> parts;
    for (int r = 0; r < size_; ++r)
      parts.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                                 static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)])));
    return parts;
  }

  bool broadcast(bool value) override {
    int v = value ? 1 : 0;
    MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return v != 0;
  }

 private:
  int rank_ = 0, size_ = 1;
};
#endif

}  // namespace

std::unique_ptr<RankGroup> rank_group_from_environment() {
  const int world = launcher_world_size();
#ifdef IDAPBC_HAVE_MPI
  if (world > 0) return std::make_unique<MpiGroup>();
#else
  if (world > 1)
    throw UserError(fmt::format(
        "started by an MPI launcher with {} ranks, but this idapbc is built without MPI "
        "(install libopenmpi-dev and rebuild); use --shard K/N and `idapbc sweep merge` instead",
        world));
#endif
  return std::make_unique<RankGroup>();
}

}  // namespace idapbc::runtime
