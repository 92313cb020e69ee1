#include "app/batch_mpi.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#ifdef TCSIM_WITH_MPI
#include <dlfcn.h>
#endif

namespace tcsim::app {

#ifdef TCSIM_WITH_MPI

namespace {

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

std::string module_path() {
  if (const char* p = std::getenv("TCSIM_MPI_MODULE"); p && *p) return p;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return (ec ? std::filesystem::path("tcsim_mpi.so") : exe.parent_path() / "tcsim_mpi.so").string();
}

}  // namespace

MpiWorld::MpiWorld() {
  if (!launched_by_mpirun()) return;
  const std::string path = module_path();
  // RTLD_GLOBAL: Open MPI's own plugins, which it dlopen()s at MPI_Init, resolve their symbols
  // against libmpi and open-pal loaded here. The module stays loaded for the process's life.
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!module)
    throw std::runtime_error(fmt::format("running over MPI (started by mpirun) needs the MPI module {}: {}",
                                         path, dlerror()));
  const auto entry = reinterpret_cast<MpiModuleEntry>(dlsym(module, kMpiModuleEntry));
  if (!entry) throw std::runtime_error(fmt::format("{}: no {}: {}", path, kMpiModuleEntry, dlerror()));
  comm_.reset(entry());
  rank_ = comm_->rank();
  size_ = comm_->size();
}

#else  // a world of one rank

MpiWorld::MpiWorld() = default;

#endif

MpiWorld::~MpiWorld() = default;

std::vector<std::string> MpiWorld::gather(const std::string& mine) const {
  return comm_ ? comm_->gather(mine) : std::vector<std::string>{mine};
}

int MpiWorld::max_all(int value) const {
  return comm_ ? comm_->max_all(value) : value;
}

}  // namespace tcsim::app
