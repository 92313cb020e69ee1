// Measurement transducer of a damping controller's input (controllers[].transducer, type lag):
//
//   T y_meas' = x_in − y_meas,     y_meas(t0) = x_in(t0)
//
// the first-order lag 1/(1 + sT) of a power or speed transducer (IEEE Std 421.5-2005 §8.1,
// PSS1A's T6; PSS/E ST2CUT's T1/T2). The controller reads y_meas instead of the measured
// variable. It is the same block in both formulations: in EMT its input is the instantaneous
// three-phase power (grid/emt_branch_meter.hpp), whose valve harmonics it attenuates by
// |1/(1 + jωT)|; in phasor mode the fundamental-frequency power (grid/branch_meter.hpp), which
// it only delays, so the two formulations stay comparable when both use the same T.
//
// Owns ctrl.<id>.y_meas (differential, in the unit of the input, its tolerance rtol·|y_meas|
// like the meter's), reads `input_var`. init_rank 3: after the meters (1) and the input sum (2),
// before the controllers (4); starts at the measured value with zero derivative, so t0 is a
// steady state of the lag (or at the value start_at() gives).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/block.hpp"

namespace tcsim::control {

class Transducer : public engine::Block<Transducer, 2, 1> {
 public:
  enum Local { Y, IN };

  // Throws std::invalid_argument unless T_s > 0.
  Transducer(std::string controller_id, double T_s, std::string input_var);
  std::string kind() const override { return "ctrl"; }
  // The variable the controller reads.
  static std::string output(const std::string& controller_id) {
    return "ctrl." + controller_id + ".y_meas";
  }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 3; }
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  // ctrl.<id>.y_meas.
  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  double time_constant() const { return T_; }
  // Starts y_meas at y0 instead of the input's value at t0 (y_meas' then follows the lag's
  // equation): in EMT the fundamental-frequency value of a line flow, the power flow's P, since
  // the instantaneous power at t0 carries the periodic start's ripple (three-area A: 224.9 MW
  // per circuit at t0 against a cycle mean of 228.0), which the lag would otherwise start from
  // and the controller take as its reference.
  void start_at(double y0) { y_start_ = y0; }

 private:
  double T_;
  std::string input_var_;
  std::optional<double> y_start_;
};

}  // namespace tcsim::control
