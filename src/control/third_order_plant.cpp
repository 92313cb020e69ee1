#include "control/third_order_plant.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace tcsim::control {

ThirdOrderPlant::ThirdOrderPlant(const ThirdOrderPlantSpec& spec, std::uint64_t seed)
    : s_(spec), noise_(seed) {
  if (spec.a.empty() || spec.a.size() > 8 || spec.b.empty() || spec.b.size() > 8)
    throw std::invalid_argument("third_order_plant: a and b need 1..8 coefficients");
}

double ThirdOrderPlant::step(double u_cmd) {
  // Fig. 2 actuator: saturation, then slew limit relative to the previous actuator output.
  const double sat = std::clamp(u_cmd, -s_.u_sat, s_.u_sat);
  const double du = s_.slew_per_s * s_.Ts_s;
  const double ua = std::clamp(sat, ua_[0] - du, ua_[0] + du);
  for (int i = 7; i > 0; --i) ua_[i] = ua_[i - 1];
  ua_[0] = ua;  // u_act(t)
  double y = s_.noise_std * noise_.next();
  for (size_t i = 0; i < s_.a.size(); ++i) y -= s_.a[i] * y_[i];
  for (size_t j = 0; j < s_.b.size(); ++j) y += s_.b[j] * ua_[j];  // b1 u_act(t) → y(t+1)
  for (int i = 7; i > 0; --i) y_[i] = y_[i - 1];
  y_[0] = y;
  return ua;
}

double ThirdOrderPlant::reference(double t) const {
  const double ph = std::fmod(t, s_.ref_period_s);
  return ph < 0.5 * s_.ref_period_s - 1e-9 ? s_.ref_amplitude : -s_.ref_amplitude;
}

ThirdOrderPlantCase third_order_plant_default_case() {
  ThirdOrderPlantCase c;
  c.simulation.t_end = 120;
  c.simulation.seed = 1;
  PoleShiftControllerSpec ps;
  ps.pole_shift.u_min = -0.55;
  ps.pole_shift.u_max = 0.55;
  ps.pole_shift.dither = 0.01;
  ps.pole_shift.mu = 0.3;          // smaller μ lets α chatter between its bounds → bang-bang u
  ps.pole_shift.warmup_s = 2.0;    // identify (u = dither) before closing the loop
  ps.pole_shift.du_max_per_s = 0.8;  // the controller knows the actuator slew limit
  c.controllers.push_back(ps);
  return c;
}

io::TimeSeries run_third_order_plant(const ThirdOrderPlantCase& c) {
  if (c.controllers.size() != 1)
    throw std::invalid_argument("third_order_plant: needs exactly one pole_shift controller");
  const auto& cs = c.controllers[0];
  const double Ts = c.plant.Ts_s;
  if (std::abs(cs.pole_shift.Ts_s - Ts) > 1e-12 * Ts)
    throw std::invalid_argument("third_order_plant: controller Ts_s must equal plant Ts_s");
  // Independent streams for plant noise and dither, both from the one case seed.
  const auto seed = static_cast<std::uint64_t>(c.simulation.seed);
  PoleShiftConfig pc = cs.pole_shift;
  pc.seed = static_cast<long>((seed * 2 + 1) & 0x7FFFFFFF);
  ThirdOrderPlant plant(c.plant, seed * 2);
  PoleShiftController ctrl(pc);

  const int na = static_cast<int>(pc.rls.na), nb = static_cast<int>(pc.rls.nb), nc = static_cast<int>(pc.rls.nc);
  io::TimeSeries ts;
  ts.names = {"plant.y", "plant.yr", "plant.u", "plant.u_cmd"};
  const std::string p = "ctrl." + cs.id + ".";
  ts.names.push_back(p + "alpha");
  for (int i = 1; i <= na; ++i) ts.names.push_back(fmt::format("{}a{}", p, i));
  for (int i = 1; i <= nb; ++i) ts.names.push_back(fmt::format("{}b{}", p, i));
  for (int i = 1; i <= nc; ++i) ts.names.push_back(fmt::format("{}c{}", p, i));
  for (const char* q : {"u", "y_hat", "lambda_max", "beta", "lambda"}) ts.names.push_back(p + q);

  const long n = static_cast<long>(std::floor(c.simulation.t_end / Ts + 1e-9));
  ts.t.reserve(n + 1);
  ts.rows.reserve(n + 1);
  for (long k = 0; k <= n; ++k) {
    const double t = k * Ts;
    const double y = plant.y(), yr = plant.reference(t);
    const double u = ctrl.step(y, plant.reference(t + Ts));
    const double ua = plant.step(u);
    const auto& st = ctrl.state();
    const auto& th = ctrl.rls().theta();
    std::vector<double> row = {y, yr, ua, u, st.alpha};
    for (int i = 0; i < na + nb + nc; ++i) row.push_back(th[i]);
    row.insert(row.end(), {st.u, st.y_hat, st.lambda_max, ctrl.rls().beta(), ctrl.rls().lambda()});
    ts.add_row(t, std::move(row));
  }
  return ts;
}

}  // namespace tcsim::control
