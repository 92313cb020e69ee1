// Phasor-network branch (pi line or transformer) from its primitive admittances
// (grid::Branch): I_from = y_ff V_from + y_ft V_to, I_to = y_tf V_from + y_tt V_to, both flowing
// into the branch, i.e. drawn from their buses. A breaker opens or closes both ends together at a
// commanded instant (timed events; trip and reclose).
#pragma once

#include <complex>
#include <vector>

#include "engine/block.hpp"
#include "engine/schedule.hpp"
#include "grid/network.hpp"

namespace tcsim::grid {

// The recorded end quantities of a two-port series element, S = V conj(I) with I drawn from the
// bus into it (power entering at each end), MW/Mvar: out = [p_mw, q_mvar, p_to_mw, q_to_mvar, i_pu]
// from v = [V_from re, im, V_to re, im] and i = [I_from re, im, I_to re, im]; only those `picked`
// asks for (engine::signal_picked; nullptr: all), each end's power only when one of its two is
// asked for, |I| only when i_pu is.
inline const char* const kBranchSignals[] = {".p_mw", ".q_mvar", ".p_to_mw", ".q_to_mvar", ".i_pu"};
void branch_end_signals(const double* v, const double* i, double s_base_mva, const char* picked, double* out);

class PhasorBranch : public engine::Block<PhasorBranch, 4, 4> {
 public:
  PhasorBranch(const Branch& br, std::string from_id, std::string to_id, double s_base_mva);
  std::string kind() const override { return branch_.kind == Branch::Kind::Line ? "line" : "xfmr"; }
  void declare(engine::Layout&) override {}
  void connect(const engine::Layout& l) override;
  void initialise(double /*t0*/, double*, double*) override {}

  // Breaker commands: closed = false opens the branch at t.
  void add_switching(double t, bool closed) { switching_.add(t, closed); }
  double next_event_time(double t) const override;
  bool on_time_event(double t, double* y, double* yp) override;
  bool closed() const { return closed_; }

  template <class S>
  void eval(double, const S* x, const S*, S* f) const {
    if (closed_) currents(branch_, x, f);
  }

  // Branch-end currents [I_from re, im, I_to re, im] drawn from the buses, for bus voltages
  // v = [V_from re, im, V_to re, im]; complex products written out in real arithmetic (AD scalars
  // do not mix with std::complex).
  template <class S>
  static void currents(const Branch& b, const S* v, S* i) {
    end_current(b.y_ff, b.y_ft, v, i);
    end_current(b.y_tf, b.y_tt, v, i + 2);
  }
  // One end's current [re, im], y_v_from V_from + y_v_to V_to: (y_ff, y_ft) at the from end,
  // (y_tf, y_tt) at the to end.
  template <class S>
  static void end_current(std::complex<double> y_v_from, std::complex<double> y_v_to, const S* v, S* i) {
    const S &vfr = v[0], &vfi = v[1], &vtr = v[2], &vti = v[3];
    i[0] = y_v_from.real() * vfr - y_v_from.imag() * vfi + y_v_to.real() * vtr - y_v_to.imag() * vti;
    i[1] = y_v_from.real() * vfi + y_v_from.imag() * vfr + y_v_to.real() * vti + y_v_to.imag() * vtr;
  }
  const Branch& data() const { return branch_; }
  const std::string& from_bus() const { return from_id_; }
  const std::string& to_bus() const { return to_id_; }

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override {
    picked_signals(t, y, yp, nullptr, out);
  }
  void picked_signals(double t, const double* y, const double* yp, const char* picked, double* out) const override;

 private:
  Branch branch_;
  std::string from_id_, to_id_;
  double s_base_mva_;
  bool closed_;
  engine::Schedule<bool> switching_;  // breaker commands: closed or not
};

}  // namespace tcsim::grid
