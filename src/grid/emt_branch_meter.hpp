// Branch power of an EMT line as an engine variable, line.<id>.p, so that a controller takes a
// tie-line flow as input in either formulation (the phasor counterpart is branch_meter.hpp):
//
//   p = (2/3) sum_k v_k i_k        (pu, system base; emt_linear.hpp: p_MW = (2/3) S_base sum v i)
//
// the instantaneous three-phase power entering the line at its from end, v_k the from node's
// phase voltages and i_k the series current of the line's first pi section (through the
// breaker: 0 while the line is open, as the phasor meter's 0). The half section's charging is on
// the bus side of the breaker and left out: its power (d/dt of the stored energy (1/2) vᵀ C v)
// is zero in a periodic steady state, so the meter reads the phasor P there.
//
// Balanced fundamental-frequency waveforms give a constant p equal to the phasor P. Under
// unbalance, with positive- and negative-sequence peak phasors V1, I1, V2, I2,
//   p(t) = Re(V1 I1* + V2 I2*) + Re((V1 I2 + V2 I1) e^{j 2 ω t})  (+ the zero-sequence 2 v0 i0):
// a ripple at twice the fundamental on top of the sequence powers. A controller that reads it
// filters it through its own washout and lead-lags; the phasor meter has no ripple (it sees the
// positive sequence only, and the RMS fault model has no negative-sequence network flow).
// A faulted line (line_fault) is split into sections; the meter then sums every section
// that starts at the line's from end.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/block.hpp"

namespace tcsim::grid {

class EmtBranchPowerMeter : public engine::Block<EmtBranchPowerMeter, 10, 1> {
 public:
  // `currents`: one or two triplets of series-current variable names (a, b, c) leaving the from
  // bus into the line (one per parallel part of a split line).
  EmtBranchPowerMeter(std::string line_id, std::string from_bus,
                      std::vector<std::array<std::string, 3>> currents);
  std::string kind() const override { return "line"; }
  void declare(engine::Layout& l) override { declare_own(l, {{"p", engine::VarType::Algebraic}}); }
  int init_rank() const override { return 1; }  // after the network holds its initial state
  void connect(const engine::Layout& l) override;
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double, const S* x, const S*, S* f) const {
    S p = S(0.0);
    for (int k = 0; k < 3; ++k) p += x[1 + k] * (x[4 + k] + weight2_ * x[7 + k]);
    f[0] = x[0] - (2.0 / 3.0) * p;
  }

 private:
  std::string from_;
  std::vector<std::array<std::string, 3>> currents_;
  double weight2_ = 0.0;  // 1 when a second part exists (its ports otherwise repeat the first)
};

}  // namespace tcsim::grid
