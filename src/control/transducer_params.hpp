// Parameters of a damping controller's measurement transducer (transducer.hpp), the block
// `controllers[].transducer` of a case. Header-only for the case loader.
//
// type lag: a first-order lag 1/(1 + sT) between the measured variable and the controller, the
// transducer of IEEE Std 421.5-2005 PSS1A (§8.1, T6) and of PSS/E's ST2CUT (T1, T2), here in
// front of any controller type, in both formulations. type none: the controller reads the
// measured variable itself. type auto (the default) is the formulation's own need:
// - phasor: none. The phasor meters already are ideal fundamental-frequency transducers
//   (branch_meter.hpp), and the shipped cases' phasor results (the paper's figures) stay what
//   they were without a transducer; a 0.02 s lag would move them (measured: three-area A-E
//   lead-lag tie flow by up to 2.0 MW of a 290 MW swing, the 12-bus bang-bang lead-lag by up to
//   9 MW, and the pole-shift runs by up to 60 MW, whose identification follows another path).
// - EMT: lag with T_s. The instantaneous three-phase power carries the valves' harmonics and
//   the start-up transient; read directly, a lead-lag amplifies them (the 12-bus one's dkB
//   chatters between its limits within a cycle) and IDA's error test fails on the controller
//   states (Kundur, lead-lag on line.L7_8.p: 394 641 steps for 0.02 s, 1 729 with the lag).
// EMT and phasor runs with `auto` therefore differ by the lag; for a like-for-like comparison
// set `type: lag` (both formulations).
#pragma once

#include <string>

#include "model/fields.hpp"

namespace tcsim::control {

struct TransducerParams {
  std::string type = "auto";
  // 0.02 s: attenuates the valves' 6th harmonic of the power (360 Hz) 45 times and a 2nd
  // (unbalance, 120 Hz) 15 times, and lags the inter-area band (0.5-0.8 Hz) by 3.6-5.7 degrees.
  double T_s = 0.02;
  template <class V>
  void fields(V& v) {
    v.text("type", type,
           {.def = std::string("auto"),
            .choices = {"auto", "none", "lag"},
            .doc = "lag: the controller reads `input` through 1/(1 + s T_s); none: directly; "
                   "auto: lag in EMT, none in phasor mode"});
    v.num("T_s", T_s, {.def = 0.02, .min = 0, .min_open = true, .doc = "time constant of the lag"});
  }
};

}  // namespace tcsim::control
