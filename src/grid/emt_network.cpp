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
EmtTransformerData transformer_data(const Network& net, const Branch& br, int clock) {
  EmtTransformerData d;
  d.z = 1.0 / br.y_series;
  d.tap = br.tap;
  d.from_winding = br.from_winding;
  d.to_winding = br.to_winding;
  const double kv_from = net.buses[br.from].v_base_kv, kv_to = net.buses[br.to].v_base_kv;
  const bool from_hv = kv_from >= kv_to;  // equal voltages: the from side counts as HV
  d.from_delta = delta_for_clock(clock, from_hv);
  d.to_delta = delta_for_clock(clock, !from_hv);
  return d;
}

double transformer_shift(const EmtTransformerData& d) {
  return std::arg(winding_gain(d.to_winding, d.to_delta)) -
         std::arg(winding_gain(d.from_winding, d.from_delta));
}

EmtLineData line_data(const io::LineSpec& l, const EmtNetworkParams& params) {
  const double n = static_cast<double>(l.circuits);
  EmtLineData d;
  d.z1 = cplx{l.r_total(), l.x_total()} / n;
  d.z0 = cplx{l.r0_total(), l.x0_total()} / n;
  d.b1 = n * l.b_total();
  d.b0 = n * l.b0_total();
  d.series_cap_x_pu = l.series_capacitor_pct / 100.0 * l.x_total() / n;
  const bool charged = d.b1 > 0 && d.b0 > 0;
  const double theta_max = params.section_angle_deg * std::numbers::pi / 180;
  d.sections =
      !charged ? 1
      : params.sections > 0
          ? static_cast<int>(params.sections)
          : std::max(1, static_cast<int>(std::ceil(EmtLine::electrical_length(d) / theta_max)));
  if (!charged) d.b1 = d.b0 = 0;  // a line with no charging in one sequence: series R-L only
  return d;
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
  for (auto& br : eq.branches) {
    if (br.kind != Branch::Kind::Line) continue;
    const Eigen::Matrix2cd m = EmtLine::abcd(line_data(line_spec(spec, br.id), params));
    // [V_f; I_f] = M [V_t; -I_t], det M = 1: I_f = (D V_f - V_t)/B, I_t = (A V_t - V_f)/B.
    br.y_ff = m(1, 1) / m(0, 1);
    br.y_ft = br.y_tf = -1.0 / m(0, 1);
    br.y_tt = m(0, 0) / m(0, 1);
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
  const double omega = 2 * std::numbers::pi * net.f_hz, t0 = params.t0, s_base = net.s_base_mva;
  const int clock = params.delta_clock == "11" ? 11 : 1;
  const bool sources = params.generators == "sources";
  const int nb = static_cast<int>(net.buses.size());
  if (net.shunts.size() != spec.shunts.size() ||
      net.branches.size() != spec.lines.size() + spec.transformers.size() + spec.tcscs.size())
    throw NetworkError(
        "add_emt_network: pass the case's own network (build_network), not its EMT equivalent");
  std::vector<std::string> errors;

  // --- what the EMT network does not have yet
  for (const auto& d : spec.disturbances) {
    if (d.type == "bus_fault") {
      if (d.x_pu != 0.0)
        errors.push_back(at(d.where, "x_pu") +
                         "fault reactance is not available in EMT (resistive faults only)");
      if (d.xg_pu != 0.0)
        errors.push_back(at(d.where, "xg_pu") +
                         "fault reactance is not available in EMT (resistive faults only)");
      if (d.duration_s.has_value() == d.duration_cycles.has_value())
        errors.push_back(at(d.where, "duration_s") +
                         "give exactly one of duration_s and duration_cycles");
    } else if (d.type == "branch_trip" && !d.branch.empty() && net.branch_index.count(d.branch) &&
               net.branches[net.branch(d.branch)].kind == Branch::Kind::Line &&
               !d.reclose_after_s) {
      // a line's breaker, per phase at current zeros (emt_line.hpp)
    } else if ((d.type == "vref_step" || d.type == "pref_step") && !sources) {
      // the machine's, attached by the caller
    } else {
      errors.push_back(at(d.where, "type") +
                       fmt::format("{} is not available in EMT yet{}", d.type,
                                   sources && (d.type == "vref_step" || d.type == "pref_step")
                                       ? " (generators are ideal sources here)"
                                       : ""));
    }
  }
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
      return transformer_shift(transformer_data(net, br, clock)) - br.phase_rad;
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
    sys.emplace<EmtBus>(net.buses[b].id, v_emt(b), omega, t0, info.bus_capacitive[b],
                        params.stray_g_pu);

  std::map<std::string, EmtLine*> lines;
  for (int k = 0; k < static_cast<int>(net.branches.size()); ++k) {
    const auto& br = net.branches[k];
    if (!br.in_service) continue;
    const auto& from = net.buses[br.from].id;
    const auto& to = net.buses[br.to].id;
    if (br.kind == Branch::Kind::Line) {
      const EmtLineData d = line_data(*line_specs.at(br.id), params);
      info.line_sections[k] = d.sections;
      auto& line =
          sys.emplace<EmtLine>(br.id, from, to, d, omega, t0, s_base, net.buses[br.from].v_base_kv);
      line.set_initial_voltages(v_emt(br.from), v_emt(br.to));
      lines[br.id] = &line;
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
      auto& tr = sys.emplace<EmtTransformer>(br.id, from, to, transformer_data(net, br, clock),
                                             omega, t0, s_base, net.buses[br.to].v_base_kv);
      tr.set_initial_voltages(v_emt(br.from), v_emt(br.to));
    }
  }
  for (const auto& sh : net.shunts) {
    auto& s = sys.emplace<EmtShunt>(sh.id, net.buses[sh.bus].id, sh.y, sh.y0 == cplx{}, omega, t0,
                                    s_base);
    s.set_initial_voltage(v_emt(sh.bus));
  }
  for (const auto& ld : net.loads) {
    if (ld.s == cplx{}) continue;
    auto& l = sys.emplace<EmtLoad>(ld.id, net.buses[ld.bus].id, ld.s, std::abs(pf.v(ld.bus)), omega,
                                   t0, s_base);
    l.set_initial_voltage(v_emt(ld.bus));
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
                                       *g.z2, omega, t0, s_base);
    src.set_initial_voltage(v);
  }
  for (const auto& d : spec.disturbances) {
    if (d.type == "branch_trip") {
      auto it = lines.find(d.branch);
      if (it == lines.end())
        throw io::InputError(
            {at(d.where, "branch") + fmt::format("line '{}' is not in service", d.branch)});
      try {
        it->second->add_trip(d.t_s);
      } catch (const std::invalid_argument& e) {
        throw io::InputError({at(d.where, "branch") + e.what()});
      }
    }
    if (d.type != "bus_fault") continue;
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
    const int b = net.bus(d.bus);
    sys.emplace<EmtFault>(d.id, d.bus, f, d.t_s, d.t_s + dur, s_base, net.buses[b].v_base_kv);
  }
  return info;
}

}  // namespace tcsim::grid
