#include "control/registry.hpp"

#include <map>
#include <stdexcept>

#include "control/lead_lag.hpp"
#include "control/pole_shift_block.hpp"

namespace tcsim::control {

namespace {

using Factory = std::unique_ptr<engine::Component> (*)(const ControllerSpec&, std::uint64_t);

template <class T>
const T& block(const std::optional<T>& b, const ControllerSpec& s) {
  if (!b) throw std::invalid_argument("a " + s.type + " controller needs its '" + s.type + "' parameter block");
  return *b;
}

std::unique_ptr<engine::Component> make_lead_lag(const ControllerSpec& s, std::uint64_t) {
  return std::make_unique<LeadLag>(s.id, block(s.lead_lag, s), s.input, s.input_scale);
}

std::unique_ptr<engine::Component> make_pole_shift(const ControllerSpec& s, std::uint64_t seed) {
  return std::make_unique<PoleShiftBlock>(s.id, block(s.pole_shift, s), s.input, s.input_scale, seed);
}

const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> r = {
      {"lead_lag", make_lead_lag},
      {"pole_shift", make_pole_shift},
  };
  return r;
}

}  // namespace

std::unique_ptr<engine::Component> make_controller(const ControllerSpec& spec, std::uint64_t seed) {
  if (spec.type == "none") return nullptr;
  const auto it = registry().find(spec.type);
  if (it == registry().end()) throw std::invalid_argument("unknown controller type '" + spec.type + "'");
  return it->second(spec, seed);
}

}  // namespace tcsim::control
