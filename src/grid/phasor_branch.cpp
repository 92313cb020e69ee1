#include "grid/phasor_branch.hpp"

#include "grid/phasor_bus.hpp"

namespace tcsim::grid {

PhasorBranch::PhasorBranch(const Branch& br, std::string from_id, std::string to_id, double s_base_mva)
    : Block(br.id), branch_(br), from_id_(std::move(from_id)), to_id_(std::move(to_id)),
      s_base_mva_(s_base_mva), closed_(br.in_service) {}

void PhasorBranch::connect(const engine::Layout& l) {
  var_[0] = l.require(bus_vr(from_id_), name());
  var_[1] = l.require(bus_vi(from_id_), name());
  var_[2] = l.require(bus_vr(to_id_), name());
  var_[3] = l.require(bus_vi(to_id_), name());
  eq_ = var_;
}

double PhasorBranch::next_event_time(double t) const { return switching_.next_after(t); }

bool PhasorBranch::on_time_event(double t, double*, double*) {
  const bool before = closed_;
  switching_.apply_at(t, [&](bool closed) { closed_ = closed; });
  return closed_ != before;
}

void branch_end_signals(const double* v, const double* i, double s_base_mva, const char* picked, double* out) {
  using engine::signal_picked;
  const std::complex<double> i_from(i[0], i[1]);
  if (signal_picked(picked, 0) || signal_picked(picked, 1)) {
    const auto sf = std::complex<double>(v[0], v[1]) * std::conj(i_from) * s_base_mva;
    out[0] = sf.real();
    out[1] = sf.imag();
  }
  if (signal_picked(picked, 2) || signal_picked(picked, 3)) {
    const auto st = std::complex<double>(v[2], v[3]) * std::conj(std::complex<double>(i[2], i[3])) * s_base_mva;
    out[2] = st.real();
    out[3] = st.imag();
  }
  if (signal_picked(picked, 4)) out[4] = std::abs(i_from);
}

void PhasorBranch::signal_names(std::vector<std::string>& names) const {
  for (const char* q : kBranchSignals) names.push_back(name() + q);
}

void PhasorBranch::picked_signals(double, const double* y, const double*, const char* picked,
                                  double* out) const {
  using engine::signal_picked;
  std::array<double, 4> x, f{};
  for (int j = 0; j < 4; ++j) x[j] = y[var_[j]];
  // eval()'s currents, each end's only where its signals are asked for (zero while open).
  if (closed_ && (signal_picked(picked, 0) || signal_picked(picked, 1) || signal_picked(picked, 4)))
    end_current(branch_.y_ff, branch_.y_ft, x.data(), f.data());
  if (closed_ && (signal_picked(picked, 2) || signal_picked(picked, 3)))
    end_current(branch_.y_tf, branch_.y_tt, x.data(), f.data() + 2);
  branch_end_signals(x.data(), f.data(), s_base_mva_, picked, out);
}

}  // namespace tcsim::grid
