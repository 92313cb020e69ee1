// Three-phase bus fault through an impedance, on at t_on and cleared at t_off (timed events, so
// the solver lands on both instants exactly; nothing is ramped). While on, the fault draws
// I = V / Z_f from the bus.
#pragma once

#include <complex>

#include "engine/block.hpp"

namespace tcsim::grid {

class BusFault : public engine::Block<BusFault, 2, 2> {
 public:
  BusFault(std::string id, std::string bus, std::complex<double> z_pu, double t_on, double t_off)
      : Block(std::move(id)), bus_(std::move(bus)), y_(1.0 / z_pu), t_on_(t_on), t_off_(t_off) {}
  std::string kind() const override { return "fault"; }
  void declare(engine::Layout&) override {}
  void connect(const engine::Layout& l) override;
  void initialise(double*, double*) override { on_ = false; }
  double next_event_time(double t) const override {
    if (t < t_on_) return t_on_;
    if (t < t_off_) return t_off_;
    return engine::kNever;
  }
  bool on_time_event(double t, double*, double*) override {
    const bool before = on_;
    if (t == t_on_) on_ = true;
    if (t == t_off_) on_ = false;
    return on_ != before;
  }
  template <class S>
  void eval(double, const S* x, const S*, S* f) const {
    if (!on_) return;
    f[0] = y_.real() * x[0] - y_.imag() * x[1];
    f[1] = y_.real() * x[1] + y_.imag() * x[0];
  }
  bool on() const { return on_; }

 private:
  std::string bus_;
  std::complex<double> y_;
  double t_on_, t_off_;
  bool on_ = false;
};

}  // namespace tcsim::grid
