#include "grid/emt_branch_meter.hpp"

#include <stdexcept>

#include "grid/emt_linear.hpp"

namespace tcsim::grid {

EmtBranchPowerMeter::EmtBranchPowerMeter(std::string line_id, std::string from_bus,
                                         std::vector<std::array<std::string, 3>> currents)
    : Block(std::move(line_id)), from_(std::move(from_bus)), currents_(std::move(currents)) {
  if (currents_.empty() || currents_.size() > 2)
    throw std::invalid_argument("line." + id() + ": the EMT power meter takes one or two parts");
  weight2_ = currents_.size() == 2 ? 1.0 : 0.0;
}

void EmtBranchPowerMeter::connect(const engine::Layout& l) {
  for (int p = 0; p < 3; ++p) {
    var_[1 + p] = l.require(emt_bus_var(from_, p), name());
    var_[4 + p] = l.require(currents_[0][p], name());
    var_[7 + p] = l.require(currents_.back()[p], name());
  }
}

void EmtBranchPowerMeter::initialise(double /*t0*/, double* y, double* yp) {
  // The network holds its initial state (rank 0): evaluate the measurement there.
  y[var_[0]] = 0.0;
  double x[10], f[1] = {0.0};
  for (int j = 0; j < 10; ++j) x[j] = y[var_[j]];
  eval(0.0, x, yp, f);
  y[var_[0]] = -f[0];
  yp[var_[0]] = 0.0;
}

}  // namespace tcsim::grid
