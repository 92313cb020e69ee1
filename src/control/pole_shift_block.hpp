// The adaptive pole-shift controller (control/pole_shift.hpp, paper §II) as an engine component:
// a sampled task with zero-order hold (docs/design.md §2 "Sampled tasks", §6).
//
// Samples are timed events at t_k = k·Ts (k integer, computed as k * Ts so no drift accumulates).
// At each sample: y = input_scale·(x_in − x_in0), u = controller.step(y, 0) — reference 0, i.e.
// the controller regulates the deviation, as the paper does for the tie-line power. Between
// samples the output is held: ctrl.<id>.u is an algebraic variable with residual u − u_held.
// on_time_event reports a change of equations only when u_held actually changed, so an
// unchanged output (e.g. sitting on a limit) costs no solver restart.
//
// k = 0 is the initial steady state: u = 0 and the controller's histories at rest (y = u = 0),
// which is what a freshly reset PoleShiftController assumes; the first sample runs at t = Ts.
// (Sampling in initialise would move u, and with it the actuator, off the power-flow point the
// components initialised at.)
//
// The case seed is written into the config's PRBS seed (PoleShiftConfig::seed), so dither is
// reproducible bit for bit. Signals hold their values from the last sample: ctrl.<id>.u,
// .alpha, .a1..a<na>, .b1..b<nb> (θ̂), .y. The sample path does not touch the heap.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/pole_shift.hpp"
#include "engine/component.hpp"

namespace tcsim::control {

class PoleShiftBlock : public engine::Component {
 public:
  PoleShiftBlock(std::string id, const PoleShiftConfig& cfg, std::string input_var, double input_scale,
                 std::uint64_t seed);
  std::string kind() const override { return "ctrl"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  void pattern(std::vector<std::pair<int, int>>& entries) const override;
  void residual(double t, const double* y, const double* yp, double* F) const override;
  void jacobian(double t, const double* y, const double* yp, double a, double b,
                double* values) const override;
  int init_rank() const override { return 4; }  // after the meters, input sum and transducer
  void initialise(double t0, double* y, double* yp) override;

  double next_event_time(double t) const override;
  bool on_time_event(double t, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  const PoleShiftController& controller() const { return ctrl_; }
  double u_held() const { return u_held_; }
  double input0() const { return x_in0_; }
  long samples() const { return n_samples_; }  // samples taken since initialise
  double last_sample_time() const { return t_last_; }
  double sample_time(long k) const { return static_cast<double>(k) * Ts_; }

 private:
  PoleShiftController ctrl_;
  std::string input_var_;
  double scale_;
  double Ts_;
  int u_ = -1, in_ = -1;  // global indices
  double x_in0_ = 0, u_held_ = 0, y_last_ = 0, t_last_ = 0;
  long k_next_ = 1;  // index of the next sample
  long n_samples_ = 0;
};

}  // namespace tcsim::control
