// Mode selection and mode-shape helpers shared by the system tests (Kundur, three-area).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "analysis/modal.hpp"

namespace tcsim::test {

// Electromechanical modes (indices into r.modes), slowest first: oscillatory, 0.2-2 Hz, led by a
// rotor angle or speed state.
inline std::vector<int> electromechanical(const analysis::ModalResult& r) {
  std::vector<int> em;
  for (int i = 0; i < static_cast<int>(r.modes.size()); ++i) {
    const auto& m = r.modes[i];
    if (m.imag <= 0 || m.freq_hz < 0.2 || m.freq_hz > 2.0 || m.dominant.empty()) continue;
    const std::string& s = r.states[m.dominant[0].state];
    if (s.find(".delta") != std::string::npos || s.find(".omega") != std::string::npos) em.push_back(i);
  }
  return em;
}

// Speed component of mode i's right eigenvector (mode shape) for generator g.
inline std::complex<double> speed_shape(const analysis::ModalResult& r, int i, const std::string& g) {
  for (int k = 0; k < static_cast<int>(r.states.size()); ++k)
    if (r.states[k] == "gen." + g + ".omega") return r.right(k, i);
  ADD_FAILURE() << "no speed state for " << g;
  return {};
}

// Cosine of the phase angle between two mode-shape entries: +1 in phase, -1 in opposition.
inline double phase_cos(std::complex<double> a, std::complex<double> b) { return std::cos(std::arg(a / b)); }

}  // namespace tcsim::test
