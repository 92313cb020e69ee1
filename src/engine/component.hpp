// Component: the unit the DAE is assembled from (docs/design.md §2).
//
// A component owns a slice of variables (each with the residual row of the same index) and may
// add terms into rows owned by others (a KCL node row, a summing junction). The system residual is
// F(t, y, y') = sum over components of their contributions; IDA solves F = 0.
//
// Lifecycle: declare() adds own variables -> connect() resolves ports by name -> the system fixes
// the Jacobian pattern -> initialise() back-solves states from the power flow (in init_rank
// order, so a machine writes the field voltage it needs before its exciter reads it) -> residual,
// jacobian, roots and events during the run.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace tcsim::engine {

enum class VarType { Differential, Algebraic };

struct Variable {
  std::string name;
  VarType type = VarType::Algebraic;
  double abstol_scale = 1.0;  // absolute tolerance = atol * abstol_scale
  int owner = -1;             // component index
};

class Layout {
 public:
  // Adds a variable and its residual row; returns its global index. Names are unique.
  int add(const std::string& name, VarType type, double abstol_scale = 1.0);
  int find(const std::string& name) const;  // -1 if absent
  // Like find(), but a missing name throws an error that names `who` asked for it.
  int require(const std::string& name, const std::string& who) const;
  const std::vector<Variable>& variables() const { return vars_; }
  int size() const { return static_cast<int>(vars_.size()); }
  void set_owner(int c) { owner_ = c; }

 private:
  std::vector<Variable> vars_;
  std::vector<std::pair<std::string, int>> index_;  // sorted by name once connect starts
  mutable bool sorted_ = false;
  int owner_ = -1;
  void sort_index() const;
  friend class System;
};

// Whether a Component::picked_signals() call asks for the component's signal k (nullptr: all).
inline bool signal_picked(const char* picked, int k) { return !picked || picked[k] != 0; }

inline constexpr double kNever = std::numeric_limits<double>::infinity();

class Component {
 public:
  explicit Component(std::string id) : id_(std::move(id)) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& id() const { return id_; }
  virtual std::string kind() const = 0;
  std::string name() const { return kind() + "." + id_; }

  // --- structure
  virtual void declare(Layout& layout) = 0;
  virtual void connect(const Layout& layout) = 0;
  // (row, column) pairs the residual may touch; fixed for the whole run.
  virtual void pattern(std::vector<std::pair<int, int>>& entries) const = 0;
  // Positions in the CSC value array for the entries of pattern(), in the same order.
  void set_slots(std::vector<int> slots) { slots_ = std::move(slots); }

  // --- equations
  // Adds this component's terms into F (which the system zeroes first).
  virtual void residual(double t, const double* y, const double* yp, double* F) const = 0;
  // Adds a*dF/dy + b*dF/dy' into the CSC values at slots_ (IDA uses a = 1, b = cj).
  virtual void jacobian(double t, const double* y, const double* yp, double a, double b,
                        double* values) const = 0;
  // The same with a weight per column: adds a[j] dF/dy_j + b[j] dF/dy'_j (a, b indexed by
  // global variable) in one evaluation, e.g. the matrix of a consistent initialisation
  // (simulator.cpp, warm restarts). False if not provided: System combines two jacobian() calls.
  virtual bool jacobian_by_column(double /*t*/, const double* /*y*/, const double* /*yp*/,
                                  const double* /*a*/, const double* /*b*/,
                                  double* /*values*/) const {
    return false;
  }
  const std::vector<int>& slots() const { return slots_; }

  // --- initialisation
  virtual int init_rank() const { return 0; }
  // Writes own variables (and set-points on ports it drives) so that F(0, y, y') = 0.
  virtual void initialise(double t0, double* y, double* yp) = 0;

  // --- hybrid behaviour
  virtual int num_roots() const { return 0; }
  // Root functions g_i; a mode change happens where one crosses zero.
  virtual void roots(double /*t*/, const double* /*y*/, const double* /*yp*/, double* /*g*/) const {}
  // +1: only rising crossings, -1: only falling, 0: both.
  virtual int root_direction(int /*i*/) const { return 0; }
  // Called when root i crossed in `direction`; returns true if the equations changed.
  virtual bool on_root(int /*i*/, int /*direction*/, double /*t*/, double* /*y*/, double* /*yp*/) {
    return false;
  }
  // Whether a mode change at root i keeps the point consistent, so that the engine restarts IDA
  // without a consistent-initialisation solve (IDACalcIC): y stays continuous, and the residual
  // of every changed equation stays zero, because either the two modes agree where the root
  // falls (a limit engages where the signal equals it) or on_root writes the jump of y' itself
  // (a reactor current's derivative when its valve fires). Only differential equations and
  // equations whose two modes agree at the root qualify. The engine checks the claim (the
  // residual must not move) and falls back to the solve, counting it (RunStats).
  virtual bool root_keeps_consistency(int /*i*/) const { return false; }
  // After re-initialisation: re-check modes against the new consistent point (e.g. a limiter that
  // the jump pushed back inside its band). Returns true if a mode changed.
  virtual bool settle_modes(double /*t*/, const double* /*y*/, const double* /*yp*/) { return false; }
  // Staged recovery when no consistent point can be found after an event: switch to the mode
  // most likely to have an algebraic solution (a load to constant impedance at its pre-event
  // voltage), given the state just before the event. Returns true if a mode changed (a component
  // that needs no relaxing returns false); settle_modes() later returns the component to its
  // normal mode where it can.
  virtual bool relax_for_consistency(double /*t*/, const double* /*y*/, const double* /*yp*/) { return false; }
  // Timed events (fault on/off, breaker command, controller sample): next instant strictly after t.
  virtual double next_event_time(double /*t*/) const { return kNever; }
  // Called with an instant this component returned from next_event_time, exactly that value, and
  // only when it falls within the instant tolerance of the instant being fired (System gathers
  // the events of all components there); returns true if the equations changed.
  virtual bool on_time_event(double /*t*/, double* /*y*/, double* /*yp*/) { return false; }

  // --- outputs
  // Signal names, full: "<kind>.<id>.<quantity>_<unit>".
  virtual void signal_names(std::vector<std::string>& /*names*/) const {}
  virtual void signals(double /*t*/, const double* /*y*/, const double* /*yp*/, double* /*out*/) const {}
  // The same for the signals a caller picked: picked[k] != 0 for the k-th of this component's
  // signal_names() that must be written (nullptr: all of them); the others may be left as they
  // were. A recorder asks only for what it records, so a component whose signals cost unequally
  // (a magnitude, a power, a frame transform) overrides this to compute only those and
  // implements signals() as picked_signals(t, y, yp, nullptr, out); the values written are
  // those signals() writes, bit for bit.
  virtual void picked_signals(double t, const double* y, const double* yp, const char* /*picked*/,
                              double* out) const {
    signals(t, y, yp, out);
  }
  // Names of the own variables in declaration order, for diagnostics.
  int first_var() const { return first_var_; }
  int num_vars() const { return num_vars_; }

 protected:
  std::vector<int> slots_;

 private:
  std::string id_;
  int first_var_ = -1;
  int num_vars_ = 0;
  friend class System;
};

}  // namespace tcsim::engine
