// The three-phase EMT network of a case (docs/design.md §3, "EMT network"): one EmtBus per bus,
// an EmtLine (+ EmtSeriesCap) per line, an EmtTransformer per transformer, EmtShunt, EmtLoad,
// an EmtFault per bus_fault disturbance and, with generators = sources, an EmtSource per
// generator; every node voltage and branch current initialised from the power flow, each phasor
// V = |V| e^{j theta} taken as v_a(t0) = |V| cos(omega_b t0 + theta), b and c at -120°, +120°.
//
// Phase shifts. A wye-delta transformer shifts by ±30° (its clock, EmtNetworkParams); the
// positive-sequence data of a case usually leave it out (phase_deg = 0). The EMT network then
// is the power-flow solution with every bus rotated by a constant angle r_b (the generator side
// of a step-up by ∓30°), r chosen per island so that each transformer's EMT shift psi and its
// phasor shift phi agree: r_from - r_to = psi - phi (0 at the slack's island reference). Flows
// and magnitudes are unchanged; a loop whose shifts do not close is an error naming the
// transformer. A machine attached to a rotated bus must add r_b to its angle (bus_rotation_rad).
//
// Disturbances: bus_fault and line_fault (EmtFault, resistive; a line_fault splits one circuit
// of its line into two chains `<line>@near`, `<line>@far` through a fault node `<line>@<km>` or
// `<line>@<pct>%`, as the phasor builder names it, the other circuits staying one chain `<line>`;
// the power flow of emt_equivalent_network has the same chains), branch_trip / branch_close /
// reclose of lines (each phase opens at its current zero, closes at the command), load_step and
// load_rejection (EmtLoad's switched part). Not available, listed in one error (file:line:
// field: what): transformer and TCSC switching, energising a line out of service at t = 0,
// fault reactance, line faults on series-compensated lines. TCSC modules, like machines
// (generators = external), are the caller's.
//
// TCSC modules are not built here (grid does not include the tcsc layer): the caller adds each
// with tcsc::add_emt_tcsc between its two nodes (tcsc/tcsc_emt_branch.hpp), at the power flow's
// kB_ref X_C. Their nodes are capacitive (the module's capacitor joins them); a TCSC between two
// nodes with no capacitance to ground is an error.
#pragma once

#include <string>
#include <vector>

#include "engine/system.hpp"
#include "grid/emt_network_params.hpp"
#include "grid/network.hpp"
#include "grid/power_flow.hpp"
#include "io/case_spec.hpp"

namespace tcsim::grid {

struct EmtNetworkInfo {
  std::vector<double> bus_rotation_rad;  // per bus (Network order): EMT phasor = PF phasor e^{j r}
  std::vector<bool> bus_capacitive;      // false: the node has the stray conductance
  std::vector<int> line_sections;        // per branch (Network order), 0 for non-lines
  std::vector<std::string> external_generators;  // generators = external: for the caller
};

// The positive-sequence network the EMT network represents at the fundamental: each line's
// branch primitives from its pi-section chain's ABCD (EmtLine::abcd; one section is the nominal
// pi, unchanged), and the stray conductances as shunts. Its power flow is the operating point
// at which the EMT network starts in its periodic steady state; a power flow of the phasor
// network itself differs by the long-line correction of the chains (a few 0.1 % of the flows on
// long lines) and starts a small transient.
Network emt_equivalent_network(const io::CaseSpec& spec, const Network& net,
                               const EmtNetworkParams& params = {});

// `net`: the case's network (build_network); `pf`: the power flow of emt_equivalent_network.
EmtNetworkInfo add_emt_network(const io::CaseSpec& spec, const Network& net,
                               const PowerFlowResult& pf, engine::System& sys,
                               const EmtNetworkParams& params = {});

}  // namespace tcsim::grid
