#include "grid/emt_transformer.hpp"

#include <fmt/format.h>

#include <array>

#include <stdexcept>

namespace tcsim::grid {

Mat3 winding_matrix(Winding w, DeltaOrientation d) {
  Mat3 m = Mat3::Identity();
  switch (w) {
    case Winding::GroundedWye:
      break;
    case Winding::Wye:
      m -= Mat3::Constant(1.0 / 3.0);
      break;
    case Winding::Delta: {
      // Row p: v_p minus the next phase (ab: b after a) or the previous one (ac: c before a).
      m *= 1.0 / std::sqrt(3.0);
      for (int p = 0; p < 3; ++p)
        m(p, d == DeltaOrientation::Ab ? (p + 1) % 3 : (p + 2) % 3) = -1.0 / std::sqrt(3.0);
      break;
    }
  }
  return m;
}

std::complex<double> winding_gain(Winding w, DeltaOrientation d) {
  if (w != Winding::Delta) return 1.0;
  return std::polar(1.0, (d == DeltaOrientation::Ab ? 1.0 : -1.0) * std::numbers::pi / 6);
}

DeltaOrientation delta_for_clock(int clock, bool delta_is_hv) {
  if (clock != 1 && clock != 11)
    throw std::invalid_argument(fmt::format("delta clock must be 1 or 11, got {}", clock));
  // LV delta: Ab makes it lag (clock 1). HV delta: Ab makes the LV wye lead (clock 11).
  const bool ab = (clock == 1) != delta_is_hv;
  return ab ? DeltaOrientation::Ab : DeltaOrientation::Ac;
}

EmtTransformer::EmtTransformer(std::string id, std::string from, std::string to,
                               const EmtTransformerData& d, double omega_b,
                               double s_base_mva, double v_to_kv)
    : EmtLinear(std::move(id)),
      from_(std::move(from)),
      to_(std::move(to)),
      data_(d),
      omega_(omega_b),
      s_base_(s_base_mva),
      i_base_to_ka_(peak_current_ka(s_base_mva, v_to_kv)),
      wf_(winding_matrix(d.from_winding, d.from_delta)),
      wt_(winding_matrix(d.to_winding, d.to_delta)) {
  if (!(d.z.imag() > 0) || d.z.real() < 0)
    throw std::invalid_argument(
        fmt::format("transformer '{}': the EMT model needs a positive leakage reactance, got {}",
                    this->id(), d.z.imag()));
  if (!(d.tap > 0))
    throw std::invalid_argument(fmt::format("transformer '{}': tap must be > 0", this->id()));
}

double EmtTransformer::phase_shift_rad() const {
  return std::arg(winding_gain(data_.to_winding, data_.to_delta)) -
         std::arg(winding_gain(data_.from_winding, data_.from_delta));
}

void EmtTransformer::declare(engine::Layout& l) {
  i_ = declare_phases(l, "i", engine::VarType::Differential);
}

void EmtTransformer::connect(const engine::Layout& l) {
  vf_ = require_bus(l, from_);
  vt_ = require_bus(l, to_);
  const Mat3 zero = Mat3::Zero(), one = Mat3::Identity();
  terms_.clear();
  add3(i_, i_, one * data_.z.real(), one * (data_.z.imag() / omega_));
  add3(i_, vf_, -wf_ / data_.tap, zero);
  add3(i_, vt_, wt_, zero);
  add3(vf_, i_, wf_.transpose() / data_.tap, zero);
  add3(vt_, i_, -wt_.transpose(), zero);
  // The damping resistor across the leakage, in the winding coordinates the leakage sees:
  // i_p = g (W_f v_f / t - W_t v_t), leaving the from node through W_fᵀ/t, entering the to node.
  if (const double g = data_.damping_g(); g > 0) {
    const Mat3 a = wf_ / data_.tap, b = wt_;
    add3(vf_, vf_, g * a.transpose() * a, zero);
    add3(vf_, vt_, -g * a.transpose() * b, zero);
    add3(vt_, vf_, -g * b.transpose() * a, zero);
    add3(vt_, vt_, g * b.transpose() * b, zero);
  }
}

void EmtTransformer::initialise(double t0, double* y, double* yp) {
  const auto uf = winding_gain(data_.from_winding, data_.from_delta) * v_from0_;
  const auto ut = winding_gain(data_.to_winding, data_.to_delta) * v_to0_;
  const auto i = (uf / data_.tap - ut) / data_.z;
  for (int p = 0; p < 3; ++p) {
    y[i_[p]] = instantaneous(i, omega_, t0, p);
    yp[i_[p]] = instantaneous_dot(i, omega_, t0, p);
  }
}

void EmtTransformer::signal_names(std::vector<std::string>& names) const {
  // Winding currents on the to side (= the to-side phase currents for a wye winding).
  for (int p = 0; p < 3; ++p) names.push_back(name() + ".i" + kPhaseNames[p] + "_ka");
  names.push_back(name() + ".p_mw");
}

void EmtTransformer::signals(double, const double* y, const double*, double* out) const {
  double p_from = 0;
  // Winding currents: the leakage's plus the damping resistor's, g (W_f v_f / t - W_t v_t).
  const double g = data_.damping_g();
  std::array<double, 3> iw{};
  for (int p = 0; p < 3; ++p) {
    iw[p] = y[i_[p]];
    for (int j = 0; g > 0 && j < 3; ++j)
      iw[p] += g * (wf_(p, j) * y[vf_[j]] / data_.tap - wt_(p, j) * y[vt_[j]]);
    out[p] = iw[p] * i_base_to_ka_;
  }
  // Power entering at the from side: v_fromᵀ W_fᵀ i / t.
  for (int p = 0; p < 3; ++p)
    for (int j = 0; j < 3; ++j) p_from += y[vf_[p]] * wf_(j, p) * iw[j] / data_.tap;
  out[3] = 2.0 / 3.0 * s_base_ * p_from;
}

}  // namespace tcsim::grid
