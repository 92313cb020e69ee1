// Controller registry: the one place a controller type name meets its model class. Adding a type
// is one file pair plus one line in registry.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "control/controller_spec.hpp"
#include "engine/component.hpp"

namespace tcsim::control {

// Engine component for the spec (nullptr for type "none"). Throws std::invalid_argument when the
// type's parameter block is missing or inconsistent.
std::unique_ptr<engine::Component> make_controller(const ControllerSpec& spec, std::uint64_t seed);

// Name of the variable holding a controller's output, which its actuator reads.
inline std::string controller_output(const ControllerSpec& spec) { return "ctrl." + spec.id + ".u"; }

}  // namespace tcsim::control
