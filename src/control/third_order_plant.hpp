// The nonlinear third-order discrete test plant of paper §II-C (Fig. 2), our first control bench:
//   A(z⁻¹) y(t) = B(z⁻¹) u_act(t) + e(t),
//   A = (1 + 0.8 z⁻¹)(1 − 1.4 z⁻¹ + 1.13 z⁻²) = 1 − 0.6 z⁻¹ + 0.01 z⁻² + 0.904 z⁻³
//       (poles −0.8 and 0.7 ± j0.8, |0.7 ± j0.8| = 1.063: unstable),
//   B = 2.0 z⁻¹ + 1.2 z⁻² + 0.4 z⁻³ (our choice — the paper only draws it: zeros −0.3 ± j0.332,
//       minimum phase; DC gain B(1)/A(1) = 3.6/1.314 = 2.74 ≫ 1/0.55, so y = ±1 needs
//       u = ±0.365, inside the ±0.55 saturation with room to reject noise),
//   u_act = rate-limit(saturate(u, ±0.55), 0.8 units/s), e white Gaussian, σ = 0.01 (1 %).
// Reference: square wave ±1 (first half-period +1).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/pole_shift.hpp"
#include "control/random.hpp"
#include "control/third_order_plant_spec.hpp"
#include "io/case_spec.hpp"
#include "io/timeseries.hpp"

namespace tcsim::control {


class ThirdOrderPlant {
 public:
  ThirdOrderPlant(const ThirdOrderPlantSpec& spec, std::uint64_t seed);
  double y() const { return y_[0]; }        // y(t)
  double u_act() const { return ua_[0]; }   // actuator output applied at t−1 → latest
  // Applies u(t) through the actuator and advances to y(t+1). Returns the actuator output.
  double step(double u_cmd);
  double reference(double t) const;

 private:
  ThirdOrderPlantSpec s_;
  Gaussian noise_;
  double y_[8] = {}, ua_[8] = {};  // newest first
};

// The closed-loop bench: plant, one pole-shift controller, run length and seed. A case file
// reaches it through io::CaseSpec (`plant:` and `controllers:`); see cases/examples/.
struct PoleShiftControllerSpec {
  std::string id = "ps";
  PoleShiftConfig pole_shift;
};

struct ThirdOrderPlantCase {
  io::SimulationSpec simulation;  // t_end and seed are used
  ThirdOrderPlantSpec plant;
  std::vector<PoleShiftControllerSpec> controllers;  // exactly one
};

// Defaults of the case file (t_end 120 s, controller "ps" tuned as in the YAML).
ThirdOrderPlantCase third_order_plant_default_case();

// Runs the closed loop; columns plant.y, plant.yr, plant.u (actuator output), plant.u_cmd,
// ctrl.<id>.alpha, .a1..a_na, .b1..b_nb, .c1..c_nc, .u, .y_hat, .lambda_max, .beta, .lambda.
// Rows at every sample t = k Ts, k = 0 .. floor(t_end / Ts). Throws std::invalid_argument.
io::TimeSeries run_third_order_plant(const ThirdOrderPlantCase& c);

}  // namespace tcsim::control
