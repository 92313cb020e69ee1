// Three-phase EMT line: n cascaded coupled pi sections (a transposed line), built from the
// positive- and zero-sequence series impedance and charging of the whole line.
//
// Phase-domain matrices of a balanced, transposed line (e.g. Anderson, Analysis of Faulted Power
// Systems, ch. 4; Dommel, EMTP Theory Book, §4.1): self Zs = (Z0 + 2 Z1)/3, mutual
// Zm = (Z0 - Z1)/3, and the same for the capacitance matrix from B1 and B0. Per section k
// (k = 1..n, nodes 0 = from bus ... n = to bus):
//
//   (L/n) di_k/dt + (R/n) i_k = v_{k-1} - v_k          series current i_k, own state
//   node k (0 < k < n):  (C/n) dv_k/dt + i_{k+1} - i_k = 0   own internal node
//   from bus: + i_1 + (C/2n) dv_0/dt       to bus: - i_n + (C/2n) dv_n/dt
//
// with L = X/omega_b and C = B/omega_b (pu on the system base, all circuits together).
//
// Why n sections and which n (the `sections` option, emt_network_params.hpp): one nominal pi is
// the phasor model's line exactly; n sections converge, as 1/n², to the distributed-parameter
// line (the equivalent pi, Z sinh(gl)/gl), and a chain of sections has spurious natural
// frequencies near f0 / theta_s, theta_s = sqrt(X B)/n the electrical length of one section at
// the fundamental. The default keeps theta_s <= 0.1 rad (about 6 degrees, 80 km at 60 Hz): the
// chain rings above 600 Hz, far from the 0-5 Hz electromechanical band and from the fundamental
// and DC components that decide a fault current; the cascade's fundamental-frequency equivalent
// differs from the distributed line's by O(theta²/n²) (tests/grid/test_emt_line.cpp measures it).
//
// A fixed series capacitor (emt_series_cap.hpp) may sit in series with one section's currents
// (the middle one); the line only needs its reactance to solve its initial state.
//
// Breaker (branch_trip, branch_close, reclose): at the trip command each phase of each end opens
// at its own current zero (root event on the end section's series current), like EmtFault's
// clearing; a close command closes every open phase at its instant (no pole scatter). An open
// phase's voltage equation becomes (L_pp/n) di/dt + (R_pp/n) i = 0, which holds the current at the
// exact zero the event wrote (the valve design rule, docs/design.md §3: no variable changes its
// role). The breaker sits between the end's half-section capacitance and the series branch, so
// that capacitance stays on the bus (a lumped approximation: the phasor trip removes the line's
// charging too); the internal nodes of a chain keep their trapped charge, which a reclose meets
// as it is (no trapped-charge drain modelled). A line with a series capacitor cannot trip yet
// (the capacitor would keep driving the open section).
//
// Damping resistor (option, EmtLineData::damping_r_over_x): a conductance g between the two
// nodes of each section, in each phase (not coupled: the same g in every sequence), in parallel
// with the section's R-L branch: F[node k] += g (v_k - v_k+1), F[node k+1] -= g (v_k - v_k+1).
// It opens with its section's breaker (it is on the line side of it). abcd() includes it, so the
// power flow of the EMT network has it and the start is exact.
//
// RC snubber (option, EmtLineData::snubber_r_over_x): per section and phase, a resistor R_s in
// series with a capacitor C_s across the series branch, the capacitor voltage u its own state,
// tau = R_s C_s = 1 / (snubber_corner_pu omega_0):
//   tau u' = (v_k - v_k+1) - u          (the snubber's current is i_s = (v_k - v_k+1 - u) / R_s)
//   F[node k] += i_s, F[node k+1] -= i_s
// An open breaker disconnects it (i_s = 0, u holds: tau u' = 0); abcd() includes it.
//
// Zero-sequence data: the case's r0/x0/b0 if given, else the defaults of io::LineSpec (X0 = 3 X1,
// R0 = 3 R1, B0 = 0.6 B1). A line without charging (B1 = 0) is one series R-L section.
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "engine/schedule.hpp"
#include "grid/emt_linear.hpp"

namespace tcsim::grid {

struct EmtLineData {
  std::complex<double> z1, z0;  // series impedance of the whole line, all circuits, pu
  double b1 = 0, b0 = 0;        // total charging, all circuits, pu
  int sections = 1;
  double series_cap_x_pu = 0;  // fixed series capacitor in the middle section (0: none)
  // Damping resistor R_p = damping_r_over_x X1 / n in parallel with each section's series
  // branch, every phase (0: none; emt_network_params.hpp explains why and what it costs).
  double damping_r_over_x = 0;
  // Its conductance per phase, pu: 1 / R_p of one section.
  double damping_g() const {
    return damping_r_over_x > 0 ? sections / (damping_r_over_x * z1.imag()) : 0.0;
  }
  // RC snubber (0: none) across each section's series branch, every phase: R_s =
  // snubber_r_over_x X1 / n in series with C_s, whose corner 1 / (R_s C_s) is snubber_corner_pu
  // times the fundamental (emt_network_params.hpp explains why and what it costs).
  double snubber_r_over_x = 0, snubber_corner_pu = 10;
  bool has_snubber() const { return snubber_r_over_x > 0; }
  // 1 / R_s of one section, pu.
  double snubber_g() const {
    return has_snubber() ? sections / (snubber_r_over_x * z1.imag()) : 0.0;
  }
  // Admittance per phase of the damping in parallel with one section's series branch at the
  // fundamental: g_p + (1 / R_s) j x / (1 + j x), x = f0 / f_corner.
  std::complex<double> damping_y() const {
    const std::complex<double> jx{0.0, has_snubber() ? 1.0 / snubber_corner_pu : 0.0};
    return damping_g() + snubber_g() * jx / (1.0 + jx);
  }
};

class EmtLine : public EmtLinear {
 public:
  EmtLine(std::string id, std::string from, std::string to, const EmtLineData& d, double omega_b,
          double s_base_mva, double v_kv);
  std::string kind() const override { return "line"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  void initialise(double t0, double* y, double* yp) override;
  void set_initial_voltages(std::complex<double> v_from, std::complex<double> v_to) {
    v_from0_ = v_from, v_to0_ = v_to;
  }
  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override {
    picked_signals(t, y, yp, nullptr, out);
  }
  void picked_signals(double t, const double* y, const double* yp, const char* picked, double* out) const override;

  // Breaker commands at t: open (each phase of the chosen ends opens at its own current zero
  // after t) or close (every open phase of those ends closes at t; its current is zero there, so
  // the state is continuous). A line_fault's sections switch only their outer end.
  void add_switching(double t, bool closed, bool from_end = true, bool to_end = true);
  void add_trip(double t) { add_switching(t, false); }
  double next_event_time(double t) const override { return switching_.next_after(t); }
  bool on_time_event(double t, double* y, double* yp) override;
  int num_roots() const override { return 6; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // Instant phase p of end e (0 from, 1 to) opened, NaN while closed.
  double opened_at(int end, int p) const { return opened_at_[end][p]; }

  // The section the series capacitor sits in, and the global indices of its currents.
  int cap_section() const { return data_.sections / 2; }
  const Phases& section_current(int k) const { return i_[k]; }
  const EmtLineData& data() const { return data_; }
  // Positive-sequence ABCD matrix of the chain at the fundamental, [V_from; I_from] =
  // M [V_to; -I_to] with I_from, I_to into the line (nominal-pi sections, the capacitor in its
  // section): its equivalent pi is what the power flow of the EMT network must use.
  static Eigen::Matrix2cd abcd(const EmtLineData& d);
  // Electrical length sqrt(X1 B1) of the whole line at the fundamental, rad.
  static double electrical_length(const EmtLineData& d) {
    return std::sqrt(std::max(0.0, d.z1.imag() * d.b1));
  }

 private:
  std::string from_, to_;
  EmtLineData data_;
  double omega_, s_base_, i_base_ka_;
  std::complex<double> v_from0_, v_to0_;
  std::vector<Phases> i_;     // series currents, one per section
  std::vector<Phases> node_;  // nodes 0..n: from bus, internal nodes, to bus
  Mat3 c_half_;               // C/(2n), for the end currents
  struct Command {
    bool closed;
    std::array<bool, 2> ends;
  };
  engine::Schedule<Command> switching_;
  std::array<bool, 2> opening_{};  // an open command given at this end, phases not all open
  std::array<std::array<bool, 3>, 2> open_{};
  std::array<std::array<double, 3>, 2> opened_at_{};
  std::vector<Term> closed_terms_;  // the terms with every phase closed
  // Per section and phase, the indices in terms_ of the damping resistor's and the snubber's
  // terms, whose g an open breaker zeroes (the snubber's u row keeps only tau u').
  std::vector<std::array<std::vector<int>, 3>> damping_terms_;
  std::vector<Phases> snub_;  // the snubbers' capacitor voltages, per section
  double snubber_tau() const { return 1.0 / (data_.snubber_corner_pu * omega_); }
  int end_section(int end) const { return end == 0 ? 0 : data_.sections - 1; }
  // Phase p of end e's section is open: its own breaker pole, or for one section either end's.
  bool section_open(int end, int p) const {
    return open_[end][p] || (data_.sections == 1 && open_[1 - end][p]);
  }
  void open_phase(int end, int p, double t, double* y, double* yp);
  // Terms of phase p's series-current row at end e: open while that end (or, for one section,
  // either end) is open, else the closed terms.
  void apply_row(int end, int p);
  // From-end and to-end currents into the line (series current plus the half section's charging).
  double end_current(int p, bool to_end, const double* y, const double* yp) const;
};

}  // namespace tcsim::grid
