// grid::Network: the positive-sequence network in per unit on the system base, built once from a
// CaseSpec. Every unit conversion of the network data (MW -> pu, transformer own base -> system
// base, per-km -> totals, parallel circuits) happens in build_network and nowhere else. The power
// flow and the phasor dynamic network model both read this structure.
#pragma once

#include <Eigen/SparseCore>
#include <complex>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/case_spec.hpp"

namespace tcsim::grid {

using cplx = std::complex<double>;
using SparseYbus = Eigen::SparseMatrix<cplx>;  // column-major (CSC)

// Bad network data found while building (zero impedance, unknown bus, two slacks, ...).
// The message starts with "file:line:col: path: " when the spec carries a location.
class NetworkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Bus {
  std::string id;
  double v_base_kv = 0;     // nominal line-line voltage
  double v_start_pu = 1.0;  // power-flow start values (ignored under flat start)
  double angle_start_rad = 0.0;
};

// Two-port branch. Primitive admittances relate the branch-end currents flowing *into* the
// branch to the bus voltages (pu, system base):
//   [I_from]   [y_ff  y_ft] [V_from]
//   [I_to  ] = [y_tf  y_tt] [V_to  ]
// Line (pi, n identical circuits): y = n/(r + jx), b = n*b_total:
//   y_ff = y_tt = y + jb/2,  y_ft = y_tf = -y.
// Transformer: ideal ratio a = t∠φ : 1 on the from side, series admittance y on the to side
// (the standard model, e.g. MATPOWER manual §3.2):
//   y_ff = y/t²,  y_ft = -y/conj(a),  y_tf = -y/a,  y_tt = y.
// With φ ≠ 0 the branch is not reciprocal (y_ft ≠ y_tf).
// TCSC module: a series reactance, in the power flow -j kB_ref X_C (capacitive), no charging;
// its dynamic model replaces the fixed admittance (tcsc/tcsc_phasor.hpp).
// Zero-sequence data (grid/sequence_network.hpp uses it): series admittance and charging of the
// line, leakage and winding connections of the transformer.
enum class Winding { GroundedWye, Wye, Delta };

struct Branch {
  enum class Kind { Line, Transformer, Tcsc };
  std::string id;
  Kind kind = Kind::Line;
  int from = -1, to = -1;  // bus indices
  cplx y_series{};         // all circuits together
  double b_shunt = 0;      // total line charging, all circuits (0 for transformers)
  double tap = 1.0;        // off-nominal ratio t (1 for lines)
  double phase_rad = 0.0;  // phase shift φ of the from side (0 for lines)
  long circuits = 1;
  bool in_service = true;
  cplx y_ff{}, y_ft{}, y_tf{}, y_tt{};
  cplx y0_series{};        // zero sequence, all circuits together
  double b0_shunt = 0;     // zero-sequence charging, all circuits (lines)
  Winding from_winding = Winding::GroundedWye, to_winding = Winding::GroundedWye;
  double length_km = 0;    // 0 = not given (lines given by totals)
};

// Constant-impedance shunt: admittance at 1 pu voltage; q_mvar > 0 (capacitive) gives b > 0.
struct Shunt {
  std::string id;
  int bus = -1;
  cplx y{};   // g + jb, pu; absorbs S = |V|² conj(y)
  cplx y0{};  // zero-sequence admittance (grounded-wye bank: y; otherwise 0)
};

// Load at its power-flow operating point (the power flow treats it as constant power; the
// dynamic models derive their ZIP parts from the spec kept here).
struct Load {
  std::string id;
  int bus = -1;
  cplx s{};  // p + jq, pu, consumed (inductive q > 0)
  io::ZipSpec p_model, q_model;
  double v_threshold_pu = 0.7;
  double v_hysteresis_pu = 0.02;
};

struct Generator {
  std::string id;
  int bus = -1;
  double p_pu = 0;  // scheduled (not used at the slack generator)
  double v_set_pu = 1.0;
  bool slack = false;
  double angle_rad = 0.0;  // slack angle
  double q_min_pu = -1e7, q_max_pu = 1e7;
  // Sequence impedances of the machine, system base (absent without machine data; z0 also when
  // the neutral is ungrounded).
  std::optional<cplx> z2, z0;
};

struct Network {
  double s_base_mva = 100;
  double f_hz = 60;
  std::vector<Bus> buses;
  std::vector<Branch> branches;  // lines, then transformers, then TCSCs (each in case order)
  std::vector<Shunt> shunts;
  std::vector<Load> loads;
  std::vector<Generator> generators;
  std::unordered_map<std::string, int> bus_index, branch_index, generator_index;

  int bus(const std::string& id) const;  // index of a bus id; throws NetworkError if unknown
  int branch(const std::string& id) const;
  int slack_generator() const;  // index into generators

  // Bus admittance matrix from the in-service branches and the shunts (loads excluded). Built
  // from the current state, so toggling Branch::in_service and calling it again is valid.
  // Every diagonal entry is present in the sparsity pattern, even for an isolated bus.
  SparseYbus ybus() const;
};

Network build_network(const io::CaseSpec& spec);

// Recompute y_ff..y_tt of one branch from its series admittance, charging, tap and phase.
void update_primitives(Branch& br);

}  // namespace tcsim::grid
