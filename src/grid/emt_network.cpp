#include "grid/emt_network.hpp"

#include <fmt/format.h>

#include <cmath>
#include <deque>
#include <map>
#include <numbers>

#include "grid/emt_bus.hpp"
#include "grid/emt_fault.hpp"
#include "grid/emt_line.hpp"
#include "grid/emt_load.hpp"
#include "grid/emt_series_cap.hpp"
#include "grid/emt_shunt.hpp"
#include "grid/emt_source.hpp"
#include "grid/emt_transformer.hpp"
#include "io/input_error.hpp"

namespace tcsim::grid {
namespace {

using cplx = std::complex<double>;

std::string at(const io::SourceLoc& where, const std::string& field) {
  io::SourceLoc w = where;
  if (!field.empty()) w.path += "." + field;
  return w.str() + ": ";
}

// Winding data of a transformer branch with the deltas oriented for the clock.
EmtTransformerData transformer_data(const Network& net, const Branch& br, int clock,
                                    double damping_r_over_x) {
  EmtTransformerData d;
  d.z = 1.0 / br.y_series;
  d.tap = br.tap;
  d.from_winding = br.from_winding;
  d.to_winding = br.to_winding;
  const double kv_from = net.buses[br.from].v_base_kv, kv_to = net.buses[br.to].v_base_kv;
  const bool from_hv = kv_from >= kv_to;  // equal voltages: the from side counts as HV
  d.from_delta = delta_for_clock(clock, from_hv);
  d.to_delta = delta_for_clock(clock, !from_hv);
  d.damping_r_over_x = damping_r_over_x;
  return d;
}

double transformer_shift(const EmtTransformerData& d) {
  return std::arg(winding_gain(d.to_winding, d.to_delta)) -
         std::arg(winding_gain(d.from_winding, d.from_delta));
}

// Sections for a chain of the given data: params.sections, or enough that each stays below
// section_angle_deg; a line without charging in either sequence is one series R-L section.
EmtLineData with_sections(EmtLineData d, const EmtNetworkParams& params) {
  const bool charged = d.b1 > 0 && d.b0 > 0;
  const double theta_max = params.section_angle_deg * std::numbers::pi / 180;
  d.sections =
      !charged ? 1
      : params.sections > 0
          ? static_cast<int>(params.sections)
          : std::max(1, static_cast<int>(std::ceil(EmtLine::electrical_length(d) / theta_max)));
  if (!charged) d.b1 = d.b0 = 0;  // a line with no charging in one sequence: series R-L only
  d.damping_r_over_x = params.damping_r_over_x;
  d.snubber_r_over_x = params.snubber_r_over_x;
  d.snubber_corner_pu = params.snubber_corner_pu;
  return d;
}

// `circuits` of the line's circuits together (all of them by default).
EmtLineData line_data(const io::LineSpec& l, const EmtNetworkParams& params, int circuits = 0) {
  const double n = static_cast<double>(circuits > 0 ? circuits : l.circuits);
  EmtLineData d;
  d.z1 = cplx{l.r_total(), l.x_total()} / n;
  d.z0 = cplx{l.r0_total(), l.x0_total()} / n;
  d.b1 = n * l.b_total();
  d.b0 = n * l.b0_total();
  d.series_cap_x_pu = l.series_capacitor_pct / 100.0 * l.x_total() / n;
  return with_sections(d, params);
}

// A share of one circuit's length (a line_fault's section): series data and charging scale.
EmtLineData circuit_share(const io::LineSpec& l, const EmtNetworkParams& params, double share) {
  EmtLineData d = line_data(l, params, 1);
  d.z1 *= share, d.z0 *= share, d.b1 *= share, d.b0 *= share;
  return with_sections(d, params);
}

// Admittance parameters (y_ff, y_ft = y_tf, y_tt; currents into the two-port) of an ABCD chain,
// [V_f; I_f] = M [V_t; -I_t], det M = 1: I_f = (D V_f - V_t)/B, I_t = (A V_t - V_f)/B.
struct TwoPort {
  cplx ff, ft, tt;
};
TwoPort two_port(const Eigen::Matrix2cd& m) {
  return {m(1, 1) / m(0, 1), -1.0 / m(0, 1), m(0, 0) / m(0, 1)};
}

// A line with a line_fault (one per line): its faulted circuit is two chains, from -> node ->
// to, the other circuits one chain from -> to.
struct FaultedCircuit {
  const io::DisturbanceSpec* d = nullptr;
  double fraction = 0;
  std::string node;
};

std::map<std::string, FaultedCircuit> line_faults(const io::CaseSpec& spec, const Network& net) {
  std::map<std::string, FaultedCircuit> out;
  std::vector<std::string> errors;
  for (const auto& d : spec.disturbances) {
    if (d.type != "line_fault") continue;
    if (d.branch.empty() || !net.branch_index.count(d.branch)) {
      errors.push_back(at(d.where, "branch") + "required: the faulted line");
      continue;
    }
    const Branch& br = net.branches[net.branch(d.branch)];
    if (br.kind != Branch::Kind::Line || !br.in_service) {
      errors.push_back(at(d.where, "branch") +
                       fmt::format("'{}' is not a line in service", d.branch));
      continue;
    }
    if (d.distance_km.has_value() == d.distance_pct.has_value()) {
      errors.push_back(at(d.where, "distance_km") +
                       "give exactly one of distance_km and distance_pct");
      continue;
    }
    FaultedCircuit fc{&d, 0.0, {}};
    if (d.distance_km) {
      if (!(br.length_km > 0) || !(*d.distance_km > 0 && *d.distance_km < br.length_km)) {
        errors.push_back(at(d.where, "distance_km") +
                         fmt::format("must lie inside line '{}' ({} km long)", d.branch,
                                     br.length_km));
        continue;
      }
      fc.fraction = *d.distance_km / br.length_km;
      fc.node = fmt::format("{}@{}", d.branch, *d.distance_km);
    } else {
      fc.fraction = *d.distance_pct / 100.0;
      fc.node = fmt::format("{}@{}%", d.branch, *d.distance_pct);
    }
    if (!(fc.fraction > 0 && fc.fraction < 1)) {
      errors.push_back(at(d.where, "distance_pct") + "must lie strictly inside the line");
      continue;
    }
    if (net.bus_index.count(fc.node)) {
      errors.push_back(at(d.where, "branch") + fmt::format("bus id '{}' already exists", fc.node));
      continue;
    }
    if (!out.emplace(d.branch, fc).second)
      errors.push_back(at(d.where, "branch") +
                       fmt::format("line '{}' already has a line_fault; one fault point per line",
                                   d.branch));
  }
  if (!errors.empty()) throw io::InputError(errors);
  return out;
}

const io::LineSpec& line_spec(const io::CaseSpec& spec, const std::string& id) {
  for (const auto& l : spec.lines)
    if (l.id == id) return l;
  throw NetworkError(fmt::format("line '{}' is not in the case", id));
}

// Nodes with a capacitance to ground in every phase (emt_bus.hpp): the others get the stray.
// A TCSC module's capacitor sits between its two nodes (tcsc/tcsc_emt_branch.hpp): a node
// joined by TCSCs to a capacitive node has a capacitance too, and its voltages are differential.
std::vector<bool> capacitive_buses(const Network& net) {
  std::vector<bool> c(net.buses.size(), false);
  for (const auto& br : net.branches)
    if (br.in_service && br.kind == Branch::Kind::Line && br.b_shunt > 0 && br.b0_shunt > 0)
      c[br.from] = c[br.to] = true;
  for (const auto& sh : net.shunts)
    if (sh.y0 != cplx{} && sh.y.imag() > 0) c[sh.bus] = true;
  for (const auto& ld : net.loads)
    if (ld.s.imag() < 0) c[ld.bus] = true;
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& br : net.branches)
      if (br.in_service && br.kind == Branch::Kind::Tcsc && c[br.from] != c[br.to])
        c[br.from] = c[br.to] = grew = true;
  }
  return c;
}

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

}  // namespace

Network emt_equivalent_network(const io::CaseSpec& spec, const Network& net,
                               const EmtNetworkParams& params) {
  Network eq = net;
  const auto faults = line_faults(spec, net);
  for (auto& br : eq.branches) {
    if (br.kind != Branch::Kind::Line) continue;
    const io::LineSpec& l = line_spec(spec, br.id);
    TwoPort y;
    if (auto it = faults.find(br.id); it != faults.end()) {
      // The faulted circuit's two chains in cascade (the fault node is internal while the fault
      // is off), in parallel with the healthy circuits.
      const double f = it->second.fraction;
      y = two_port(EmtLine::abcd(circuit_share(l, params, f)) *
                   EmtLine::abcd(circuit_share(l, params, 1.0 - f)));
      if (l.circuits > 1) {
        const TwoPort h = two_port(EmtLine::abcd(line_data(l, params, l.circuits - 1)));
        y = {y.ff + h.ff, y.ft + h.ft, y.tt + h.tt};
      }
    } else {
      y = two_port(EmtLine::abcd(line_data(l, params)));
    }
    br.y_ff = y.ff;
    br.y_ft = br.y_tf = y.ft;
    br.y_tt = y.tt;
  }
  // Transformers: the damping resistor in parallel with the leakage, in both sequences.
  if (params.damping_r_over_x > 0)
    for (auto& br : eq.branches) {
      if (br.kind != Branch::Kind::Transformer) continue;
      EmtTransformerData d;
      d.z = 1.0 / br.y_series;
      d.damping_r_over_x = params.damping_r_over_x;
      const double g = d.damping_g();
      br.y_series += g;  // the EMT transformer's g is per phase: the same in every sequence
      br.y0_series += g;
      update_primitives(br);
    }
  const auto cap = capacitive_buses(net);
  for (int b = 0; b < static_cast<int>(net.buses.size()); ++b)
    if (!cap[b])
      eq.shunts.push_back({"stray." + net.buses[b].id, b, cplx{params.stray_g_pu, 0.0}, cplx{}});
  return eq;
}

EmtNetworkInfo add_emt_network(const io::CaseSpec& spec, const Network& net,
                               const PowerFlowResult& pf, engine::System& sys,
                               const EmtNetworkParams& params) {
  const double omega = 2 * std::numbers::pi * net.f_hz, s_base = net.s_base_mva;
  const int clock = params.delta_clock == "11" ? 11 : 1;
  const bool sources = params.generators == "sources";
  const int nb = static_cast<int>(net.buses.size());
  if (net.shunts.size() != spec.shunts.size() ||
      net.branches.size() != spec.lines.size() + spec.transformers.size() + spec.tcscs.size())
    throw NetworkError(
        "add_emt_network: pass the case's own network (build_network), not its EMT equivalent");
  std::vector<std::string> errors;

  // --- what the EMT network does not have yet (TCSC modules are the caller's, as machines are)
  const auto faults = line_faults(spec, net);
  auto is_line = [&](const std::string& id) {
    return net.branch_index.count(id) && net.branches[net.branch(id)].kind == Branch::Kind::Line;
  };
  std::map<std::string, int> load_switchings;
  for (const auto& d : spec.disturbances) {
    if (d.type == "bus_fault" || d.type == "line_fault") {
      if (d.x_pu != 0.0)
        errors.push_back(at(d.where, "x_pu") +
                         "fault reactance is not available in EMT (resistive faults only)");
      if (d.xg_pu != 0.0)
        errors.push_back(at(d.where, "xg_pu") +
                         "fault reactance is not available in EMT (resistive faults only)");
      if (d.duration_s.has_value() == d.duration_cycles.has_value())
        errors.push_back(at(d.where, "duration_s") +
                         "give exactly one of duration_s and duration_cycles");
      if (d.type == "bus_fault" && d.bus.empty())
        errors.push_back(at(d.where, "bus") + "required for a bus_fault disturbance");
      if (d.type == "line_fault" && is_line(d.branch) &&
          line_spec(spec, d.branch).series_capacitor_pct > 0)
        errors.push_back(at(d.where, "branch") +
                         fmt::format("line '{}' is series compensated: a line_fault on it is not "
                                     "available in EMT yet",
                                     d.branch));
    } else if (d.type == "branch_trip" || d.type == "branch_close") {
      if (d.branch.empty()) {
        errors.push_back(at(d.where, "branch") + fmt::format("required for a {} disturbance", d.type));
      } else if (!is_line(d.branch)) {
        errors.push_back(at(d.where, "branch") +
                         fmt::format("'{}' is not a line: only line breakers are available in EMT "
                                     "yet (transformer and TCSC switching are not)",
                                     d.branch));
      } else if (!net.branches[net.branch(d.branch)].in_service) {
        errors.push_back(at(d.where, "branch") +
                         fmt::format("line '{}' is out of service at t = 0: energising a line "
                                     "that is not in the power flow is not available in EMT yet",
                                     d.branch));
      }
      if (d.reclose_after_s && d.type != "branch_trip")
        errors.push_back(at(d.where, "reclose_after_s") + "only applies to branch_trip");
      if (d.reclose_after_s && !(*d.reclose_after_s > 0))
        errors.push_back(at(d.where, "reclose_after_s") + "must be > 0");
    } else if (d.type == "load_step" || d.type == "load_rejection") {
      if (d.load.empty()) errors.push_back(at(d.where, "load") + "required");
      if (++load_switchings[d.load] > 1)
        errors.push_back(at(d.where, "load") +
                         fmt::format("load '{}' already has a load_step or load_rejection: one per "
                                     "load in EMT",
                                     d.load));
    } else if ((d.type == "vref_step" || d.type == "pref_step") && !sources) {
      // the machine's, attached by the caller
    } else {
      errors.push_back(at(d.where, "type") +
                       fmt::format("{} is not available in EMT{}", d.type,
                                   sources && (d.type == "vref_step" || d.type == "pref_step")
                                       ? " with generators as ideal sources"
                                       : " yet"));
    }
  }
  if (params.zip_loads == "refuse")
    for (const auto& l : spec.loads)
      if (l.p_model.z != 1.0 || l.q_model.z != 1.0)
        errors.push_back(at(l.where, "p_model") +
                         fmt::format("load '{}' is not constant impedance, and simulation.emt."
                                     "zip_loads is 'refuse' (EMT loads are constant impedance)",
                                     l.id));
  std::map<std::string, const io::LineSpec*> line_specs;
  for (const auto& l : spec.lines) line_specs[l.id] = &l;
  for (const auto& l : spec.lines)
    if (l.x_total() <= 0)
      errors.push_back(at(l.where, "x_pu") +
                       fmt::format("line '{}': a non-positive series reactance has no EMT line "
                                   "(a series capacitor is series_capacitor_pct)",
                                   l.id));
  if (sources)
    for (const auto& g : net.generators)
      if (!g.z2)
        errors.push_back(
            at(spec.generators[net.generator_index.at(g.id)].where, "machine") +
            fmt::format("generator '{}': the EMT source stand-in needs machine data (Ra, X2)",
                        g.id));

  // --- bus rotations from the winding shifts
  EmtNetworkInfo info;
  info.bus_rotation_rad.assign(nb, 0.0);
  info.line_sections.assign(net.branches.size(), 0);
  {
    std::vector<std::vector<std::pair<int, int>>> adj(nb);  // (branch, other bus)
    for (int k = 0; k < static_cast<int>(net.branches.size()); ++k) {
      const auto& br = net.branches[k];
      if (!br.in_service) continue;
      adj[br.from].emplace_back(k, br.to);
      adj[br.to].emplace_back(k, br.from);
    }
    // r_from - r_to = psi - phi along each transformer, 0 along lines and TCSCs.
    auto drop = [&](int k) {
      const auto& br = net.branches[k];
      if (br.kind != Branch::Kind::Transformer) return 0.0;
      return transformer_shift(transformer_data(net, br, clock, params.damping_r_over_x)) -
             br.phase_rad;
    };
    std::vector<bool> seen(nb, false);
    std::vector<int> order(nb);
    for (int b = 0; b < nb; ++b) order[b] = b;
    if (!net.generators.empty())
      std::swap(order[0], order[net.generators[net.slack_generator()].bus]);
    for (int root : order) {
      if (seen[root]) continue;
      seen[root] = true;
      std::deque<int> q{root};
      while (!q.empty()) {
        const int b = q.front();
        q.pop_front();
        for (auto [k, o] : adj[b]) {
          const auto& br = net.branches[k];
          const double r = br.from == b ? info.bus_rotation_rad[b] - drop(k)
                                        : info.bus_rotation_rad[b] + drop(k);
          if (!seen[o]) {
            seen[o] = true;
            info.bus_rotation_rad[o] = r;
            q.push_back(o);
          } else if (std::abs(wrap(r - info.bus_rotation_rad[o])) > 1e-9) {
            const auto& ts = spec.transformers;
            io::SourceLoc w{spec.source_file, 0, 0, ""};
            for (const auto& t : ts)
              if (t.id == br.id) w = t.where;
            errors.push_back(
                at(w, "") +
                fmt::format("branch '{}' closes a loop whose winding phase shifts do not add "
                            "up ({:.1f} deg): the EMT network cannot carry this power flow",
                            br.id, wrap(r - info.bus_rotation_rad[o]) * 180 / std::numbers::pi));
          }
        }
      }
    }
  }

  // --- which nodes have a capacitance to ground in every phase
  info.bus_capacitive = capacitive_buses(net);
  for (const auto& tc : spec.tcscs) {
    const auto& br = net.branches[net.branch(tc.id)];
    if (br.in_service && !info.bus_capacitive[br.from])
      errors.push_back(at(tc.where, "") +
                       fmt::format("TCSC '{}': neither bus '{}' nor bus '{}' has a capacitance to "
                                   "ground (line charging, a capacitor bank), which the module's "
                                   "capacitor between them needs in EMT",
                                   tc.id, tc.from, tc.to));
  }
  for (const auto& sh : net.shunts)
    if (sh.y0 == cplx{} && sh.y.imag() > 0 && !info.bus_capacitive[sh.bus])
      errors.push_back(
          at(spec.shunts[&sh - net.shunts.data()].where, "grounded") +
          fmt::format(
              "shunt '{}': an ungrounded (delta) capacitor at bus '{}', which has no capacitance "
              "to ground, leaves its zero sequence without one (set grounded: true)",
              sh.id, net.buses[sh.bus].id));
  if (!errors.empty()) throw io::InputError(errors);

  auto v_emt = [&](int b) { return pf.v(b) * std::polar(1.0, info.bus_rotation_rad[b]); };

  for (int b = 0; b < nb; ++b)
    sys.emplace<EmtBus>(net.buses[b].id, v_emt(b), omega, info.bus_capacitive[b],
                        params.stray_g_pu);

  // Every line breaker of a case line: the chains and which of their ends it switches.
  struct Breaker {
    EmtLine* line;
    bool from_end, to_end;
  };
  std::map<std::string, std::vector<Breaker>> breakers;
  for (int k = 0; k < static_cast<int>(net.branches.size()); ++k) {
    const auto& br = net.branches[k];
    if (!br.in_service) continue;
    const auto& from = net.buses[br.from].id;
    const auto& to = net.buses[br.to].id;
    if (br.kind == Branch::Kind::Line) {
      const io::LineSpec& ls = *line_specs.at(br.id);
      const double kv = net.buses[br.from].v_base_kv;
      if (auto it = faults.find(br.id); it != faults.end()) {
        // The faulted circuit through its fault node (an EMT node like a bus, with the
        // chains' end charging), the other circuits whole; the breakers at the line's ends.
        const FaultedCircuit& fc = it->second;
        const EmtLineData dn = circuit_share(ls, params, fc.fraction);
        const EmtLineData df = circuit_share(ls, params, 1.0 - fc.fraction);
        const TwoPort yn = two_port(EmtLine::abcd(dn)), yf = two_port(EmtLine::abcd(df));
        const cplx vf = v_emt(br.from), vt = v_emt(br.to);
        const cplx vn = -(yn.ft * vf + yf.ft * vt) / (yn.tt + yf.ff);
        const bool charged = dn.b1 > 0;
        sys.emplace<EmtBus>(fc.node, vn, omega, charged, params.stray_g_pu);
        auto& near = sys.emplace<EmtLine>(br.id + "@near", from, fc.node, dn, omega, s_base, kv);
        near.set_initial_voltages(vf, vn);
        auto& far = sys.emplace<EmtLine>(br.id + "@far", fc.node, to, df, omega, s_base, kv);
        far.set_initial_voltages(vn, vt);
        breakers[br.id] = {{&near, true, false}, {&far, false, true}};
        info.line_sections[k] = dn.sections + df.sections;
        if (ls.circuits > 1) {
          auto& healthy = sys.emplace<EmtLine>(br.id, from, to, line_data(ls, params, ls.circuits - 1),
                                               omega, s_base, kv);
          healthy.set_initial_voltages(vf, vt);
          breakers[br.id].push_back({&healthy, true, true});
        }
        continue;
      }
      const EmtLineData d = line_data(ls, params);
      info.line_sections[k] = d.sections;
      auto& line = sys.emplace<EmtLine>(br.id, from, to, d, omega, s_base, kv);
      line.set_initial_voltages(v_emt(br.from), v_emt(br.to));
      breakers[br.id] = {{&line, true, true}};
      if (d.series_cap_x_pu > 0) {
        const int s = line.cap_section();
        std::array<std::string, 3> vars;
        for (int p = 0; p < 3; ++p)
          vars[p] =
              fmt::format("line.{}.{}i{}", br.id,
                          s == 0 ? std::string() : fmt::format("s{}.", s + 1), kPhaseNames[p]);
        sys.emplace<EmtSeriesCap>(br.id, vars, d.series_cap_x_pu, omega);
      }
    } else if (br.kind == Branch::Kind::Transformer) {
      auto& tr = sys.emplace<EmtTransformer>(br.id, from, to,
                                             transformer_data(net, br, clock,
                                                              params.damping_r_over_x),
                                             omega, s_base, net.buses[br.to].v_base_kv);
      tr.set_initial_voltages(v_emt(br.from), v_emt(br.to));
    }
  }
  for (const auto& sh : net.shunts) {
    auto& s = sys.emplace<EmtShunt>(sh.id, net.buses[sh.bus].id, sh.y, sh.y0 == cplx{}, omega, s_base);
    s.set_initial_voltage(v_emt(sh.bus));
  }
  std::map<std::string, EmtLoad*> loads;
  for (const auto& ld : net.loads) {
    if (ld.s == cplx{} && !load_switchings.count(ld.id)) continue;
    auto& l = sys.emplace<EmtLoad>(ld.id, net.buses[ld.bus].id, ld.s, std::abs(pf.v(ld.bus)), omega,
                                   s_base);
    l.set_initial_voltage(v_emt(ld.bus));
    loads[ld.id] = &l;
  }
  for (const auto& g : net.generators) {
    if (!sources) {
      info.external_generators.push_back(g.id);
      continue;
    }
    double p_mw = 0, q_mvar = 0;
    for (const auto& r : pf.generators)
      if (r.id == g.id) p_mw = r.p_mw, q_mvar = r.q_mvar;
    const cplx v = v_emt(g.bus), s = cplx{p_mw, q_mvar} / s_base;
    const cplx i = std::conj(s / v);
    auto& src = sys.emplace<EmtSource>(g.id, net.buses[g.bus].id, EmtSource::emf_for(v, i, *g.z2),
                                       *g.z2, omega, s_base);
    src.set_initial_voltage(v);
  }
  auto add_fault = [&](const io::DisturbanceSpec& d, const std::string& bus, double v_kv) {
    const std::string& ph = d.phases;
    EmtFaultData f;
    f.grounded = ph == "abcg" || ph.back() == 'g';
    const std::string phases = f.grounded ? ph.substr(0, ph.size() - 1) : ph;
    for (int p = 0; p < 3; ++p) f.phases[p] = phases.find(kPhaseNames[p][0]) != std::string::npos;
    const bool line_to_line = phases.size() == 2 && !f.grounded;
    const double r = d.r_pu > 0 ? d.r_pu : 1e-6;  // bolted: the phasor model's 1e-6 pu
    f.r_phase_pu = line_to_line ? r / 2 : r;
    f.r_ground_pu = d.rg_pu;
    const double dur = d.duration_s ? *d.duration_s : *d.duration_cycles / net.f_hz;
    try {
      sys.emplace<EmtFault>(d.id, bus, f, d.t_s, d.t_s + dur, s_base, v_kv);
    } catch (const std::invalid_argument& e) {
      throw io::InputError({at(d.where, d.duration_s ? "duration_s" : "duration_cycles") + e.what()});
    }
  };
  for (const auto& d : spec.disturbances) {
    if (d.type == "branch_trip" || d.type == "branch_close") {
      const bool trip = d.type == "branch_trip";
      try {
        for (const Breaker& b : breakers.at(d.branch)) {
          b.line->add_switching(d.t_s, !trip, b.from_end, b.to_end);
          if (d.reclose_after_s)
            b.line->add_switching(d.t_s + *d.reclose_after_s, true, b.from_end, b.to_end);
        }
      } catch (const std::invalid_argument& e) {
        throw io::InputError({at(d.where, "branch") + e.what()});
      }
    } else if (d.type == "load_step" || d.type == "load_rejection") {
      auto it = loads.find(d.load);
      if (it == loads.end())
        throw io::InputError({at(d.where, "load") + fmt::format("no load '{}'", d.load)});
      cplx s_load{};
      for (const auto& l : net.loads)
        if (l.id == d.load) s_load = l.s;
      try {
        if (d.type == "load_step")
          it->second->set_switched(cplx{d.dp_mw, d.dq_mvar} / s_base, false, d.t_s, true);
        else
          it->second->set_switched(d.fraction * s_load, true, d.t_s, false);
      } catch (const std::invalid_argument& e) {
        throw io::InputError({at(d.where, d.type == "load_step" ? "dp_mw" : "fraction") + e.what()});
      }
    } else if (d.type == "bus_fault") {
      add_fault(d, d.bus, net.buses[net.bus(d.bus)].v_base_kv);
    } else if (d.type == "line_fault") {
      const Branch& br = net.branches[net.branch(d.branch)];
      add_fault(d, faults.at(d.branch).node, net.buses[br.from].v_base_kv);
    }
  }
  return info;
}

}  // namespace tcsim::grid
