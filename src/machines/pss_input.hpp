// Pieces shared by the PSS/E stabilisers (IEEEST, ST2CUT): the input signal selected by its PSS/E
// code, the terminal-voltage cut-off of the output, and the linear blocks in residual form.
//
// Input codes (PSS/E Model Library, IEEEST ICS / ST2CUT ICS1, ICS2; the same list in the
// PowerWorld and ANDES documentation):
//   0 none (ST2CUT only)            3 electrical power Pe, pu on MBASE   (gen.<id>.pe)
//   1 rotor speed deviation, pu     4 accelerating power Pm - Pe, pu on MBASE
//     (gen.<id>.omega - 1)             (gen.<id>.pm - gen.<id>.pe: both ports exist, so it is
//   2 bus frequency deviation          derived exactly, no extra measurement)
//     -> not supported               5 bus voltage magnitude |V|, pu of the bus base
//   6 derivative of the bus voltage    (bus.<b>.vr/vi of the remote bus IB, or of the
//     -> not supported                  generator's bus when IB = 0)
// Codes 2 and 6 need a frequency or a dV/dt measurement that we do not model; they are rejected
// with the code named. IB is used by code 5 only (PSS/E names a bus for its bus-based signals;
// the machine quantities 1, 3, 4 are the generator's own).
//
// Cut-off (PSS/E IEEEST and ST2CUT): the output is 0 while the generator terminal voltage VCT
// is above VCU or below VCL; VCU = 0 or VCL = 0 means that side is not used. VCT is |V| of the
// generator's bus in pu of the bus base (PSS/E's ETERM). ANDES's ST2CUT compares V with VCU + V0
// and VCL + V0 instead (thresholds relative to the initial voltage); we follow the PSS/E text,
// absolute thresholds, for both models.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/limiter.hpp"

namespace tcsim::machines {

enum class PssSignal {
  None = 0,
  Speed = 1,
  BusFrequency = 2,
  Pelec = 3,
  Paccel = 4,
  BusVoltage = 5,
  DvDt = 6
};

// Validates a PSS/E input code; `field` names it in the error (e.g. "ICS1").
inline PssSignal pss_signal(long code, const char* field, bool allow_none) {
  auto error = [&](const char* m) {
    return std::invalid_argument(fmt::format("{} = {}: {}", field, code, m));
  };
  switch (code) {
    case 0:
      if (!allow_none)
        throw error(
            "an input signal is required (1 speed, 3 Pe, 4 accelerating power, 5 bus voltage)");
      return PssSignal::None;
    case 1:
      return PssSignal::Speed;
    case 3:
      return PssSignal::Pelec;
    case 4:
      return PssSignal::Paccel;
    case 5:
      return PssSignal::BusVoltage;
    case 2:
      throw error(
          "bus frequency deviation is not supported (no bus frequency measurement is modelled)");
    case 6:
      throw error("the derivative of the bus voltage is not supported");
    default:
      throw error("unknown input code (PSS/E: 1 to 6)");
  }
}

inline bool needs_speed(PssSignal s) {
  return s == PssSignal::Speed;
}
inline bool needs_pe(PssSignal s) {
  return s == PssSignal::Pelec || s == PssSignal::Paccel;
}
inline bool needs_pm(PssSignal s) {
  return s == PssSignal::Paccel;
}
inline bool needs_bus(PssSignal s) {
  return s == PssSignal::BusVoltage;
}

template <class S>
S pss_signal_value(PssSignal s, const S& omega, const S& pe, const S& pm, const S& vr,
                   const S& vi) {
  using std::sqrt;
  switch (s) {
    case PssSignal::Speed:
      return omega - 1.0;
    case PssSignal::Pelec:
      return pe;
    case PssSignal::Paccel:
      return pm - pe;
    case PssSignal::BusVoltage:
      return sqrt(vr * vr + vi * vi);
    default:
      return S(0.0);
  }
}

// Lead-lag (1 + s Tn)/(1 + s Td) on u with state x: residual and output. Td = 0 is algebraic
// (x = u, output u); the caller rejects Td = 0 with Tn != 0 (an improper lead).
template <class S>
S lead_lag_residual(double Td, const S& u, const S& x, const S& xd) {
  return Td > 0 ? S(Td * xd - (u - x)) : S(x - u);
}
template <class S>
S lead_lag_output(double Tn, double Td, const S& u, const S& x) {
  return Td > 0 ? S(Tn / Td * u + (1 - Tn / Td) * x) : u;
}
inline void check_lead_lag(double Tn, double Td, const char* tn, const char* td) {
  if (Td == 0 && Tn != 0)
    throw std::invalid_argument(fmt::format("{} = 0 with {} = {} is an improper lead", td, tn, Tn));
}

// The output cut-off: two modes, above VCU and below VCL, switched by root events on VCT.
struct VoltageCutoff {
  double VCU = 0, VCL = 0;
  bool above = false, below = false;
  bool cut() const { return above || below; }
  // Roots [0] VCT - VCU, [1] VCT - VCL (a constant 1 for a side not used).
  void roots(double vct, double* g) const {
    g[0] = VCU > 0 ? vct - VCU : 1.0;
    g[1] = VCL > 0 ? vct - VCL : 1.0;
  }
  bool on_root(int which, int dir) {
    const bool oa = above, ob = below;
    if (which == 0)
      above = dir > 0;
    else
      below = dir < 0;
    return oa != above || ob != below;
  }
  // Strict comparisons: a voltage exactly on a threshold keeps its mode (where the root left it).
  bool settle(double vct) {
    const bool oa = above, ob = below;
    if (VCU > 0 && vct > VCU)
      above = true;
    else if (VCU > 0 && vct < VCU)
      above = false;
    if (VCL > 0 && vct < VCL)
      below = true;
    else if (VCL > 0 && vct > VCL)
      below = false;
    return oa != above || ob != below;
  }
  void reset(double vct) {
    above = VCU > 0 && vct > VCU;
    below = VCL > 0 && vct < VCL;
  }
};

// The output stage both stabilisers end in: the static limit [LSMIN, LSMAX] on the filtered
// signal y, then the cut-off on the terminal voltage VCT. Roots 0-1 the limits, 2-3 the
// thresholds (a stabiliser's only roots, so its indices are the stage's).
struct PssOutputStage {
  static constexpr int kRoots = 4;
  double LSMAX = 0, LSMIN = 0;
  engine::StaticClamp clamp;
  VoltageCutoff cut;
  PssOutputStage() = default;
  PssOutputStage(double lsmax, double lsmin, double vcu, double vcl) : LSMAX(lsmax), LSMIN(lsmin) {
    cut.VCU = vcu;
    cut.VCL = vcl;
  }
  bool is_cut() const { return cut.cut(); }
  template <class S>
  S out(const S& y) const {
    return clamp.out(y, LSMAX, LSMIN);
  }
  // Modes of the operating point (after the states are written).
  void reset(double y, double vct) {
    clamp = {};
    clamp.settle(y, LSMAX, LSMIN);
    cut.reset(vct);
  }
  void roots(double y, double vct, double* g) const {
    clamp.roots(y, LSMAX, LSMIN, g);
    cut.roots(vct, g + 2);
  }
  int root_direction(int i) const { return i == 0 ? clamp.dir_hi() : i == 1 ? clamp.dir_lo() : 0; }
  bool on_root(int i, int dir) { return i < 2 ? clamp.on_root(i, dir) : cut.on_root(i - 2, dir); }
  // The static clamp switches where its modes agree; the cut-off steps the output to or from 0.
  static bool keeps_consistency(int i) { return i < 2; }
  bool settle(double y, double vct) {
    const bool changed = clamp.settle(y, LSMAX, LSMIN);
    return cut.settle(vct) || changed;
  }
};

// Checks shared by both stabilisers' output stage.
inline void check_output_stage(double LSMAX, double LSMIN, double VCU, double VCL) {
  auto fail = [](const std::string& m) { throw std::invalid_argument(m); };
  if (LSMIN >= LSMAX) fail(fmt::format("LSMIN = {} must be below LSMAX = {}", LSMIN, LSMAX));
  if (LSMIN > 0 || LSMAX < 0)
    fail(fmt::format(
        "the output limits [LSMIN, LSMAX] = [{}, {}] must contain 0, the steady-state output",
        LSMIN, LSMAX));
  if (VCU > 0 && VCL > 0 && VCL >= VCU)
    fail(fmt::format("VCL = {} must be below VCU = {}", VCL, VCU));
}

}  // namespace tcsim::machines
