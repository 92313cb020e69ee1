#include "grid/phasor_shunt.hpp"

#include "grid/phasor_bus.hpp"

namespace tcsim::grid {

void PhasorShunt::connect(const engine::Layout& l) {
  var_[0] = l.require(bus_vr(bus_), name());
  var_[1] = l.require(bus_vi(bus_), name());
  eq_ = var_;
}

}  // namespace tcsim::grid
