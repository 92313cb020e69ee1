// The MPI calls of `tcsim batch` (app::MpiComm, app/batch_mpi.hpp), built as the module
// tcsim_mpi.so that app::MpiWorld loads only when the process was started by mpirun: the only
// code linked against Open MPI.
#include <mpi.h>

#include <stdexcept>

#include "app/batch_mpi.hpp"

namespace {

class OpenMpiComm final : public tcsim::app::MpiComm {
 public:
  OpenMpiComm() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      int provided = 0;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Init_thread failed");
      owns_ = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~OpenMpiComm() override {
    if (owns_) MPI_Finalize();
  }

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::vector<std::string> gather(const std::string& mine) const override {
    int n = static_cast<int>(mine.size());
    std::vector<int> sizes(rank_ == 0 ? size_ : 0), offsets(sizes.size());
    MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string all;
    if (rank_ == 0) {
      int total = 0;
      for (int r = 0; r < size_; ++r) offsets[r] = total, total += sizes[r];
      all.resize(static_cast<std::size_t>(total));
    }
    MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (int r = 0; r < static_cast<int>(sizes.size()); ++r)
      out.push_back(all.substr(offsets[r], sizes[r]));
    return out;
  }

  int max_all(int value) const override {
    int out = value;
    MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
  }

 private:
  int rank_ = 0, size_ = 1;
  bool owns_ = false;  // MPI was started here (not by the embedding process)
};

}  // namespace

extern "C" __attribute__((visibility("default"))) tcsim::app::MpiComm* tcsim_mpi_open() {
  return new OpenMpiComm();
}
