#include "grid/faulted_line.hpp"

#include <fmt/format.h>

#include <array>

#include "grid/phasor_branch.hpp"
#include "grid/phasor_bus.hpp"

namespace tcsim::grid {

LineSplit split_line(const Network& net, int branch, double fraction) {
  if (branch < 0 || branch >= static_cast<int>(net.branches.size()))
    throw NetworkError(fmt::format("no branch index {}", branch));
  const Branch& line = net.branches[branch];
  if (line.kind != Branch::Kind::Line) throw NetworkError(fmt::format("'{}' is not a line", line.id));
  if (!(fraction > 0 && fraction < 1))
    throw NetworkError(fmt::format("fault point on '{}' must lie strictly inside the line", line.id));
  LineSplit s;
  s.branch = branch;
  s.fraction = fraction;
  const double n = static_cast<double>(line.circuits);
  // One circuit: series admittances y/d and y/(1-d) (impedance proportional to length).
  const cplx y1 = line.y_series / n, y0 = line.y0_series / n;
  auto section = [&](const char* suffix, int from, int to, double share) {
    Branch b = line;
    b.id = line.id + suffix;
    b.from = from, b.to = to, b.circuits = 1;
    b.y_series = y1 / share, b.y0_series = y0 / share;
    b.b_shunt = 0, b.b0_shunt = 0;
    b.length_km = line.length_km * share;
    update_primitives(b);
    return b;
  };
  const int node = static_cast<int>(net.buses.size());  // the fault node's index in with_split()
  s.near = section("@near", line.from, node, fraction);
  s.far = section("@far", node, line.to, 1.0 - fraction);
  s.y_end = {0.0, line.b_shunt / n / 2};
  s.y0_end = {0.0, line.b0_shunt / n / 2};
  if (line.circuits > 1) {
    s.has_healthy = true;
    s.healthy = line;
    const double k = (n - 1) / n;
    s.healthy.circuits = line.circuits - 1;
    s.healthy.y_series *= k, s.healthy.y0_series *= k;
    s.healthy.b_shunt *= k, s.healthy.b0_shunt *= k;
    update_primitives(s.healthy);
  }
  return s;
}

Network with_split(const Network& net, const LineSplit& s, const std::string& node_id) {
  Network out = net;
  const Branch& line = net.branches[s.branch];
  out.bus_index.emplace(node_id, static_cast<int>(out.buses.size()));
  out.buses.push_back({node_id, net.buses[line.from].v_base_kv, 1.0, 0.0});
  if (s.has_healthy) {
    out.branches[s.branch] = s.healthy;
  } else {
    out.branches[s.branch].in_service = false;  // keeps the other indices valid
  }
  for (const Branch* b : {&s.near, &s.far}) {
    out.branch_index.emplace(b->id, static_cast<int>(out.branches.size()));
    out.branches.push_back(*b);
    out.branches.back().in_service = line.in_service;
  }
  for (int end : {line.from, line.to})
    out.shunts.push_back({line.id + "@charging", end, s.y_end, s.y0_end});
  return out;
}

FaultedLine::FaultedLine(const Network& net, const LineSplit& s, std::string node_id)
    : Block(net.branches[s.branch].id), split_(s), from_id_(net.buses[net.branches[s.branch].from].id),
      node_id_(std::move(node_id)), to_id_(net.buses[net.branches[s.branch].to].id),
      s_base_mva_(net.s_base_mva), closed_(net.branches[s.branch].in_service) {}

void FaultedLine::connect(const engine::Layout& l) {
  const std::string* ids[3] = {&from_id_, &node_id_, &to_id_};
  for (int p = 0; p < 3; ++p) {
    var_[2 * p] = l.require(bus_vr(*ids[p]), name());
    var_[2 * p + 1] = l.require(bus_vi(*ids[p]), name());
  }
  eq_ = var_;
}

bool FaultedLine::on_time_event(double t, double*, double*) {
  const bool before = closed_;
  switching_.apply_at(t, [&](bool closed) { closed_ = closed; });
  return closed_ != before;
}

void FaultedLine::signal_names(std::vector<std::string>& names) const {
  for (const char* q : kBranchSignals) names.push_back(name() + q);
}

void FaultedLine::picked_signals(double t, const double* y, const double* yp, const char* picked,
                                 double* out) const {
  std::array<double, 6> x, f{};
  for (int j = 0; j < 6; ++j) x[j] = y[var_[j]];
  eval(t, x.data(), yp, f.data());
  if (!closed_) f = {};  // the dead node's holding conductance is no line flow
  const double v_ends[4] = {x[0], x[1], x[4], x[5]}, i_ends[4] = {f[0], f[1], f[4], f[5]};
  branch_end_signals(v_ends, i_ends, s_base_mva_, picked, out);
}

}  // namespace tcsim::grid
