#include "app/recorder.hpp"

#include <fmt/format.h>
#include <fnmatch.h>

#include <algorithm>
#include <stdexcept>

namespace tcsim::app {

const std::vector<std::string>& default_signal_patterns() {
  static const std::vector<std::string> p = {"gen.*.delta_deg", "gen.*.omega_pu", "gen.*.p_mw",
                                             "line.*.p_mw",     "bus.*.v_pu",     "ctrl.*",
                                             "tcsc.*.kb",       "tcsc.*.dkb",     "tcsc.*.alpha_deg",
                                             "tcsc.*.x_ohm",    "tcsc.*.p_mw"};
  return p;
}

std::vector<int> select_signals(const std::vector<std::string>& names, const std::vector<std::string>& patterns,
                                const std::string& what, bool allow_unmatched) {
  std::vector<int> pick;
  std::vector<bool> taken(names.size(), false);
  for (const auto& p : patterns) {
    bool any = false;
    for (size_t j = 0; j < names.size(); ++j)
      if (fnmatch(p.c_str(), names[j].c_str(), 0) == 0) {
        any = true;
        if (!taken[j]) {
          taken[j] = true;
          pick.push_back(static_cast<int>(j));
        }
      }
    if (!any && !allow_unmatched) {
      // Suggest signals sharing the pattern's first two name parts.
      const std::string head = p.substr(0, p.find('.', p.find('.') + 1));
      std::string near;
      int shown = 0;
      for (const auto& n : names)
        if (n.rfind(head, 0) == 0 && shown++ < 6) near += (near.empty() ? "" : ", ") + n;
      throw std::invalid_argument(fmt::format("{}: '{}' matches no signal{}", what, p,
                                              near.empty() ? "" : " (available: " + near + ")"));
    }
  }
  return pick;
}

Recorder::Recorder(const engine::System& system, const std::vector<std::string>& patterns)
    : sys_(system), all_(system.signal_names().size()) {
  const bool defaults = patterns.empty();
  pick_ = select_signals(system.signal_names(), defaults ? default_signal_patterns() : patterns, "record.signals",
                         defaults);
  for (int j : pick_) ts_.names.push_back(system.signal_names()[j]);
  // Only the components whose signals are recorded compute them at each record instant, and
  // only the recorded ones.
  picked_.assign(system.signal_names().size(), 0);
  for (int j : pick_) {
    owners_.push_back(system.signal_owner(j));
    picked_[j] = 1;
  }
  std::sort(owners_.begin(), owners_.end());
  owners_.erase(std::unique(owners_.begin(), owners_.end()), owners_.end());
}

engine::Observer Recorder::observer() {
  engine::Observer o;
  o.record = [this](double t, const double* y, const double* yp) {
    sys_.signals(t, y, yp, all_.data(), owners_, picked_);
    row_.resize(pick_.size());
    for (size_t k = 0; k < pick_.size(); ++k) row_[k] = all_[pick_[k]];
    ++rows_;
    if (stream_)
      stream_->row(t, row_.data(), row_.size());
    else
      ts_.add_row(t, row_);
  };
  return o;
}

}  // namespace tcsim::app
