// Schedule: commands at given instants (a set-point step, a breaker operation, a load change),
// the timed-event half of a component. next_after() feeds Component::next_event_time and
// apply_at() runs the commands due at exactly that instant in on_time_event.
#pragma once

#include <utility>
#include <vector>

#include "engine/component.hpp"
#include "engine/instant.hpp"

namespace tcsim::engine {

template <class Command>
class Schedule {
 public:
  void add(double t, Command c) { items_.emplace_back(t, std::move(c)); }
  bool empty() const { return items_.empty(); }

  // The first instant strictly after t, or kNever. An instant within the tolerance of t is
  // returned too; System::next_event_time steps over it (it was applied with t).
  double next_after(double t) const {
    double next = kNever;
    for (const auto& [ti, c] : items_)
      if (ti > t && ti < next) next = ti;
    return next;
  }

  // Calls f(command) for every command due within the instant tolerance of t, in the order added;
  // returns whether any was.
  template <class F>
  bool apply_at(double t, F&& f) const {
    bool any = false;
    for (const auto& [ti, c] : items_)
      if (same_instant(ti, t)) {
        f(c);
        any = true;
      }
    return any;
  }

 private:
  std::vector<std::pair<double, Command>> items_;
};

}  // namespace tcsim::engine
