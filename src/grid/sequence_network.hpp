// Negative- and zero-sequence networks of a grid::Network and their Thevenin impedances at a
// fault point, for unbalanced faults in the positive-sequence (RMS) formulation: the method of
// PSS/E and PowerFactory RMS, where the negative- and zero-sequence networks are reduced to Z2,
// Z0 at the fault point once, at build time, and only the positive-sequence network is simulated
// (Kundur §13.4; Grainger & Stevenson, Power System Analysis, ch. 11-12).
//
// Elements (all on the system base):
//   negative sequence: branches as in the positive sequence with the phase shift reversed (which
//     leaves the impedance seen at any bus unchanged); machines Ra + jX2 to ground; loads as the
//     constant admittance conj(S)/|V|² of their power-flow point; shunts unchanged.
//   zero sequence: lines with their zero-sequence series impedance and charging; transformers by
//     winding connection (yn-yn series leakage, yn-d leakage to ground on the yn side and open on
//     the d side, otherwise open); machines Ra + j(X0 + 3Xn) only with a grounded neutral;
//     grounded-wye shunts; no loads (ungrounded).
// The 30° shift of delta-wye transformers is not represented in the phasor network; it does not
// change impedance magnitudes at the fault point.
#pragma once

#include <optional>
#include <vector>

#include "grid/network.hpp"

namespace tcsim::grid {

struct SequenceNetwork {
  SparseYbus y;                 // bus admittance matrix of this sequence
  std::vector<char> to_ground;  // bus has an element to the reference (source, load, shunt, charging)
};

// `v` are the power-flow bus voltages (for the loads' admittances), in Network::buses order.
SequenceNetwork negative_sequence_network(const Network& net, const Eigen::VectorXcd& v);
SequenceNetwork zero_sequence_network(const Network& net);

// Driving-point impedance Z_kk at `bus`: solves Y z = e_k on the bus's island with a sparse LU.
// Empty when the island has no element to ground, i.e. no path for this sequence's current (a
// bus behind a delta winding in the zero sequence).
std::optional<cplx> thevenin_impedance(const SequenceNetwork& seq, int bus);

}  // namespace tcsim::grid
