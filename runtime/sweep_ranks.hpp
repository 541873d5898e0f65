// The processes of one `mpirun -n N idapbc sweep ...`: each rank computes
// its share of the runs and rank 0 gathers the rows and writes the files, so
// that N ranks write what one process writes. Without mpirun (or without
// MPI at build time) a group of one.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace idapbc::runtime {

class RankGroup {
 public:
  virtual ~RankGroup() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  /// Rank 0 gets every rank's text, in rank order; the others get nothing.
  virtual std::vector<std::string> gather(const std::string& mine) { return {mine}; }
  /// Every rank gets rank 0's `value`.
  virtual bool broadcast(bool value) { return value; }
};

/// The MPI world when this process was started by mpirun or srun (it
/// initializes MPI and finalizes it when the group goes), else a group of
/// one. Throws UserError when started by mpirun with more than one rank but
/// built without MPI.
std::unique_ptr<RankGroup> rank_group_from_environment();

}  // namespace idapbc::runtime
