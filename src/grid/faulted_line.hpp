// A line with a fault point along it (disturbance line_fault). One circuit of the line is split
// at fraction d of its length from the from end into two series sections, from -> node and
// node -> to, through an internal bus (the fault node, where a BusFault connects); the other
// circuits of a multi-circuit line stay whole. The faulted circuit's charging stays at the
// line's ends as in its own pi model (jB/2 at each end), so with the fault off the split line
// is exactly the original line (the internal node carries no shunt and reduces away), and the
// power flow and the pre-fault run are unchanged. split_line() gives the sections, used both by
// the positive-sequence component below and, through with_split(), by the sequence networks.
//
// FaultedLine replaces the line's PhasorBranch: same id and kind, so branch_trip opens all its
// sections together, and the same signals line.<id>.p_mw, q_mvar, p_to_mw, q_to_mvar, i_pu,
// measured at the line's from and to ends (all circuits together, the charging included). While
// open, the dead internal node is held at 0 V by a unit conductance (it has no other connection).
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/schedule.hpp"
#include "grid/network.hpp"
#include "grid/phasor_branch.hpp"

namespace tcsim::grid {

struct LineSplit {
  int branch = -1;      // index of the line in Network::branches
  double fraction = 0;  // 0 < d < 1 from the from end
  Branch healthy;       // the other circuits (circuits - 1), unchanged; unused when single-circuit
  bool has_healthy = false;
  Branch near, far;     // the faulted circuit: from -> node, node -> to (series only)
  cplx y_end{}, y0_end{};  // its charging at each end: j B/2, j B0/2
};

// Throws NetworkError unless `branch` is a line and 0 < fraction < 1.
LineSplit split_line(const Network& net, int branch, double fraction);

// The network with the fault node as an extra bus `node_id` (the last bus) and the line replaced
// by its sections; for building the sequence networks of a line fault.
Network with_split(const Network& net, const LineSplit& s, const std::string& node_id);

class FaultedLine : public engine::Block<FaultedLine, 6, 6> {
 public:
  FaultedLine(const Network& net, const LineSplit& s, std::string node_id);
  std::string kind() const override { return "line"; }
  void declare(engine::Layout&) override {}
  void connect(const engine::Layout& l) override;
  void initialise(double /*t0*/, double*, double*) override {}

  void add_switching(double t, bool closed) { switching_.add(t, closed); }
  double next_event_time(double t) const override { return switching_.next_after(t); }
  bool on_time_event(double t, double* y, double* yp) override;
  bool closed() const { return closed_; }

  // Local variables: V_from, V_node, V_to (re, im each); equations: their current balances.
  template <class S>
  void eval(double, const S* x, const S*, S* f) const {
    if (!closed_) {
      f[2] += x[2];
      f[3] += x[3];
      return;
    }
    S i[4];
    auto add = [&](const Branch& b, int p, int q) {  // two-port between local buses p and q
      const S v[4] = {x[2 * p], x[2 * p + 1], x[2 * q], x[2 * q + 1]};
      PhasorBranch::currents(b, v, i);
      f[2 * p] += i[0];
      f[2 * p + 1] += i[1];
      f[2 * q] += i[2];
      f[2 * q + 1] += i[3];
    };
    add(split_.near, 0, 1);
    add(split_.far, 1, 2);
    if (split_.has_healthy) add(split_.healthy, 0, 2);
    const cplx y = split_.y_end;
    for (int p : {0, 2}) {
      f[2 * p] += y.real() * x[2 * p] - y.imag() * x[2 * p + 1];
      f[2 * p + 1] += y.real() * x[2 * p + 1] + y.imag() * x[2 * p];
    }
  }

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override {
    picked_signals(t, y, yp, nullptr, out);
  }
  void picked_signals(double t, const double* y, const double* yp, const char* picked, double* out) const override;

 private:
  LineSplit split_;
  std::string from_id_, node_id_, to_id_;
  double s_base_mva_;
  bool closed_;
  engine::Schedule<bool> switching_;
};

}  // namespace tcsim::grid
