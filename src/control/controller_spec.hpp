// A supplementary damping controller in a case: its type picks the model, `input` names the
// measured variable and `actuator` what its output drives. One parameter block per type; the
// block of the chosen type must be present (checked when the model is built). `transducer` puts
// a measurement lag between the measured variable and any controller type (transducer.hpp).
#pragma once

#include <optional>
#include <string>

#include "control/lead_lag_params.hpp"
#include "control/pole_shift_config.hpp"
#include "control/transducer_params.hpp"
#include "model/fields.hpp"

namespace tcsim::control {

struct ControllerSpec {
  std::string id;
  std::string type = "none";
  std::string input;     // engine variable, e.g. gen.G1.omega or line.L7_8.p; plant.y in the plant case
  std::string actuator;  // e.g. gen.G1.vs (exciter supplementary input); or plant.u
  double input_scale = 1.0;
  TransducerParams transducer;
  std::optional<LeadLagParams> lead_lag;
  std::optional<PoleShiftConfig> pole_shift;
  model::SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "controller id; its signals are ctrl.<id>.*"});
    v.text("type", type, {.def = std::string("none"), .choices = {"none", "lead_lag", "pole_shift"},
                          .doc = "controller model"});
    v.text("input", input, {.def = std::string(""), .doc = "measured variable, e.g. gen.G1.omega or line.L7_8.p (pu); its deviation from t = 0 is the input"});
    v.text("actuator", actuator, {.def = std::string(""), .doc = "what the output drives: gen.<id>.vs or plant.u"});
    v.num("input_scale", input_scale, {.def = 1.0, .doc = "input multiplier (e.g. unit conversion)"});
    v.sub("transducer", transducer, {.doc = "measurement transducer between `input` and the controller; its output is ctrl.<id>.y_meas"});
    v.optional("lead_lag", lead_lag, "lead_lag parameters");
    v.optional("pole_shift", pole_shift, "pole_shift parameters");
  }
};

}  // namespace tcsim::control
