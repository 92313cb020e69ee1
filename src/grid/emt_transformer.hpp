// Three-phase two-winding transformer (EMT): three single-phase ideal transformers with the
// leakage R-L per phase, the windings connected grounded wye (yn), ungrounded wye (y) or delta
// (d) on each side, and the off-nominal tap t on the from side, as the phasor model's
// (network.hpp: ideal t:1 on the from side, the leakage on the to side; magnetising branch
// neglected, as in the phasor model).
//
// Winding voltages u = W v from the node voltages v (pu of each side's rated peak phase voltage,
// so a winding at rated voltage is 1 pu whatever its connection):
//   yn: W = I;  y: W = I - 1 1ᵀ/3 (no zero-sequence path: the floating neutral takes the
//   zero-sequence voltage);  d: W = D/sqrt(3) with D the delta's phase-to-phase difference.
// Leakage current i (pu, to-winding side, flowing from the from side to the to side):
//
//   (X/omega_b) di/dt + R i = W_f v_from / t - W_t v_to
//   from bus KCL: + W_fᵀ i / t          to bus KCL: - W_tᵀ i
//
// (power balance: W_fᵀ and W_tᵀ carry the winding currents back to the phases).
//
// Delta orientation and the phase shift (IEC 60076-1 clock notation: the clock number is the
// lag of the low-voltage winding's phasor behind the high-voltage one's, in 30-degree steps).
// D_ab (u_a = v_a - v_b) gives u = e^{+j30°} v in the positive sequence, D_ac (u_a = v_a - v_c)
// e^{-j30°}. So with the delta on the LV side, D_ab makes the LV side lag by 30°: YNd1; D_ac:
// YNd11. With the delta on the HV side, D_ac gives Dyn1 and D_ab Dyn11. Clock 1 (LV lags HV by
// 30°) is the ANSI/IEEE C57.12.00 standard angular displacement for wye-delta and delta-wye
// banks; clock 11 is the usual IEC step-up. The shift is the from side's lead over the to side,
// the sign of io::TransformerSpec::phase_deg: YNd1 with the from side HV is +30°.
#pragma once

#include <complex>
#include <string>

#include "grid/emt_linear.hpp"
#include "grid/network.hpp"

namespace tcsim::grid {

enum class DeltaOrientation { Ab, Ac };

struct EmtTransformerData {
  std::complex<double> z;  // leakage, system base, on the to side
  double tap = 1.0;
  Winding from_winding = Winding::GroundedWye, to_winding = Winding::GroundedWye;
  DeltaOrientation from_delta = DeltaOrientation::Ab, to_delta = DeltaOrientation::Ab;
  // Damping resistor R_p = damping_r_over_x X in parallel with the leakage, each phase (0: none;
  // emt_network_params.hpp).
  double damping_r_over_x = 0;
  double damping_g() const { return damping_r_over_x > 0 ? 1.0 / (damping_r_over_x * z.imag()) : 0.0; }
};

// Winding matrix W of a connection, and its positive-sequence gain (u = w v).
Mat3 winding_matrix(Winding w, DeltaOrientation d);
std::complex<double> winding_gain(Winding w, DeltaOrientation d);
// The delta orientation that gives IEC clock number `clock` (1 or 11) for a delta on a side that
// is (hv) or is not the high-voltage side.
DeltaOrientation delta_for_clock(int clock, bool delta_is_hv);

class EmtTransformer : public EmtLinear {
 public:
  EmtTransformer(std::string id, std::string from, std::string to, const EmtTransformerData& d,
                 double omega_b, double s_base_mva, double v_to_kv);
  std::string kind() const override { return "xfmr"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  void initialise(double t0, double* y, double* yp) override;
  void set_initial_voltages(std::complex<double> v_from, std::complex<double> v_to) {
    v_from0_ = v_from, v_to0_ = v_to;
  }
  // Phase shift of the from side's voltage over the to side's at no load, rad.
  double phase_shift_rad() const;
  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

 private:
  std::string from_, to_;
  EmtTransformerData data_;
  double omega_, s_base_, i_base_to_ka_;
  std::complex<double> v_from0_, v_to0_;
  Phases i_{}, vf_{}, vt_{};
  Mat3 wf_, wt_;
};

}  // namespace tcsim::grid
