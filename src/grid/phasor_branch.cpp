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

void branch_end_signals(std::complex<double> vf, std::complex<double> vt, std::complex<double> i_from,
                        std::complex<double> i_to, double s_base_mva, const char* picked, double* out) {
  using engine::signal_picked;
  if (signal_picked(picked, 0) || signal_picked(picked, 1)) {
    const auto sf = vf * std::conj(i_from) * s_base_mva;
    out[0] = sf.real();
    out[1] = sf.imag();
  }
  if (signal_picked(picked, 2) || signal_picked(picked, 3)) {
    const auto st = vt * std::conj(i_to) * s_base_mva;
    out[2] = st.real();
    out[3] = st.imag();
  }
  if (signal_picked(picked, 4)) out[4] = std::abs(i_from);
}

void PhasorBranch::signal_names(std::vector<std::string>& names) const {
  for (const char* q : kBranchSignals) names.push_back(name() + q);
}

void PhasorBranch::picked_signals(double t, const double* y, const double* yp, const char* picked,
                                  double* out) const {
  std::array<double, 4> x, f{};
  for (int j = 0; j < 4; ++j) x[j] = y[var_[j]];
  eval(t, x.data(), yp, f.data());
  branch_end_signals({x[0], x[1]}, {x[2], x[3]}, {f[0], f[1]}, {f[2], f[3]}, s_base_mva_, picked, out);
}

}  // namespace tcsim::grid
