// Small helpers to write CaseSpec objects in code, in the units of the YAML keys.
#pragma once

#include <string>

#include "io/case_spec.hpp"

namespace tcsim::grid::test {

inline io::BusSpec bus(std::string id, double v_kv = 230) {
  io::BusSpec b;
  b.id = std::move(id);
  b.v_kv = v_kv;
  return b;
}

inline io::LineSpec line(std::string id, std::string from, std::string to, double r_pu, double x_pu,
                         double b_pu = 0, long circuits = 1) {
  io::LineSpec l;
  l.id = std::move(id), l.from = std::move(from), l.to = std::move(to);
  l.r_pu = r_pu, l.x_pu = x_pu, l.b_pu = b_pu, l.circuits = circuits;
  return l;
}

inline io::LineSpec line_km(std::string id, std::string from, std::string to, double km,
                            double r_km, double x_km, double b_km, long circuits) {
  io::LineSpec l;
  l.id = std::move(id), l.from = std::move(from), l.to = std::move(to);
  l.length_km = km;
  l.r_pu_per_km = r_km, l.x_pu_per_km = x_km, l.b_pu_per_km = b_km, l.circuits = circuits;
  return l;
}

inline io::TransformerSpec transformer(std::string id, std::string from, std::string to,
                                       double s_mva, double r_pu, double x_pu, double tap = 1.0,
                                       double phase_deg = 0.0) {
  io::TransformerSpec t;
  t.id = std::move(id), t.from = std::move(from), t.to = std::move(to);
  t.s_mva = s_mva, t.r_pu = r_pu, t.x_pu = x_pu, t.tap_pu = tap, t.phase_deg = phase_deg;
  return t;
}

inline io::LoadSpec load(std::string id, std::string bus, double p_mw, double q_mvar) {
  io::LoadSpec l;
  l.id = std::move(id), l.bus = std::move(bus), l.p_mw = p_mw, l.q_mvar = q_mvar;
  return l;
}

inline io::ShuntSpec shunt(std::string id, std::string bus, double q_mvar, double p_mw = 0) {
  io::ShuntSpec s;
  s.id = std::move(id), s.bus = std::move(bus), s.q_mvar = q_mvar, s.p_mw = p_mw;
  return s;
}

inline io::GeneratorSpec generator(std::string id, std::string bus, double p_mw, double v_pu,
                                   bool slack = false, double angle_deg = 0.0) {
  io::GeneratorSpec g;
  g.id = std::move(id), g.bus = std::move(bus), g.p_mw = p_mw, g.v_pu = v_pu;
  g.slack = slack, g.angle_deg = angle_deg;
  return g;
}

}  // namespace tcsim::grid::test
