#include "control/transducer.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace tcsim::control {

Transducer::Transducer(std::string controller_id, double T_s, std::string input_var)
    : Block(std::move(controller_id)), T_(T_s), input_var_(std::move(input_var)) {
  if (!(T_ > 0))
    throw std::invalid_argument(fmt::format("transducer of '{}': T_s = {} must be > 0", id(), T_));
  if (input_var_.empty())
    throw std::invalid_argument(fmt::format("transducer of '{}': no input variable", id()));
}

void Transducer::declare(engine::Layout& l) {
  declare_own(l, {{"y_meas", engine::VarType::Differential}});
}

void Transducer::connect(const engine::Layout& l) {
  var_[IN] = l.require(input_var_, name());
}

void Transducer::initialise(double, double* y, double* yp) {
  y[var_[Y]] = y_start_.value_or(y[var_[IN]]);
  yp[var_[Y]] = (y[var_[IN]] - y[var_[Y]]) / T_;
}

template <class S>
void Transducer::eval(double, const S* x, const S* xp, S* f) const {
  f[Y] = T_ * xp[Y] - (x[IN] - x[Y]);
}

// eval is defined here only; these are the two scalar types Block uses.
template void Transducer::eval<double>(double, const double*, const double*, double*) const;
template void Transducer::eval<Transducer::AD>(double, const AD*, const AD*, AD*) const;

void Transducer::signal_names(std::vector<std::string>& names) const {
  names.push_back(output(id()));
}

void Transducer::signals(double, const double* y, const double*, double* out) const {
  out[0] = y[var_[Y]];
}

}  // namespace tcsim::control
