// The MPI side of `tcsim batch`: which rank this process is and how rank 0 collects the others'
// rows. MPI is used only when the process was started by an MPI launcher (mpirun/mpiexec set
// OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK); otherwise, or built without TCSIM_WITH_MPI, this
// is a world of one rank. The MPI calls live in a module, tcsim_mpi.so beside the executable
// (src/mpi/batch_mpi_module.cpp; TCSIM_MPI_MODULE names another), that MpiWorld loads then:
// tcsim itself links no MPI library, so no other command pays Open MPI's load at process start.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace tcsim::app {

// What the module implements: a started MPI world (MPI_Init_thread(FUNNELED) in its constructor,
// MPI_Finalize in its destructor; only the thread that made it talks MPI).
class MpiComm {
 public:
  virtual ~MpiComm() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual std::vector<std::string> gather(const std::string& mine) const = 0;
  virtual int max_all(int value) const = 0;
};
// The module's entry point, extern "C" so dlsym finds it by this name; throws std::runtime_error
// if MPI does not start.
inline constexpr const char* kMpiModuleEntry = "tcsim_mpi_open";
using MpiModuleEntry = MpiComm* (*)();

class MpiWorld {
 public:
  // Under mpirun: loads the module and starts MPI; throws std::runtime_error naming the module
  // if it cannot be loaded.
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool active() const { return comm_ != nullptr; }
  // Rank 0 receives every rank's text, in rank order; the other ranks get an empty list.
  std::vector<std::string> gather(const std::string& mine) const;
  // The largest of every rank's value, on every rank (exit codes).
  int max_all(int value) const;

 private:
  int rank_ = 0, size_ = 1;
  std::unique_ptr<MpiComm> comm_;
};

}  // namespace tcsim::app
