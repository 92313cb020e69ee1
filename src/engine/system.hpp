// System: the assembled DAE F(t, y, y') = 0 over all components, with its sparse Jacobian
// pattern in compressed-sparse-column form (what KLU factorises).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/component.hpp"

namespace tcsim::engine {

// A component could not back-solve its states from the operating point it was given (a limit
// the power-flow point violates, data that admit no steady state): bad data for the case, not
// an internal fault. The message starts with the component's name.
struct InitialisationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ResidualReport {
  struct Entry {
    int index;
    std::string variable;   // the row's variable, "<kind>.<id>.<name>"
    std::string component;  // owner, "<kind>.<id>"
    double value;
  };
  std::vector<Entry> worst;  // largest |F_i| first
  double max_abs = 0;
  std::string str(int max_lines = 5) const;
};

class System {
 public:
  // Takes ownership. Components are laid out in the order added.
  Component& add(std::unique_ptr<Component> c);
  template <class T, class... Args>
  T& emplace(Args&&... args) {
    return static_cast<T&>(add(std::make_unique<T>(std::forward<Args>(args)...)));
  }

  // declare -> connect -> pattern. Throws on unresolved ports or duplicate variable names.
  void finalise();
  // Runs every component's initialise(t0, ...) in init_rank order; y, yp sized size(). t0 is the
  // instant the run starts at (the EMT devices place their waveforms at it).
  void initialise(std::vector<double>& y, std::vector<double>& yp, double t0 = 0.0);

  int size() const { return layout_.size(); }
  const std::vector<Variable>& variables() const { return layout_.variables(); }
  const Layout& layout() const { return layout_; }
  const std::vector<std::unique_ptr<Component>>& components() const { return comps_; }
  Component* find_component(const std::string& name) const;  // "<kind>.<id>" or nullptr

  // Residual and Jacobian. No allocation: they run inside IDA's hot loop.
  void residual(double t, const double* y, const double* yp, double* F) const;
  // values[k] for the CSC pattern below: a*dF/dy + b*dF/dy'.
  void jacobian(double t, const double* y, const double* yp, double a, double b,
                double* values) const;
  // values[k]: a[j] dF/dy_j + b[j] dF/dy'_j for column j of entry k (Component::
  // jacobian_by_column); scratch holds 2 nnz() doubles for the components without it.
  void jacobian_by_column(double t, const double* y, const double* yp, const double* a,
                          const double* b, double* values, std::vector<double>& scratch) const;
  const std::vector<int>& col_ptr() const { return col_ptr_; }
  const std::vector<int>& row_idx() const { return row_idx_; }
  int nnz() const { return static_cast<int>(row_idx_.size()); }

  // Roots concatenated over components.
  int num_roots() const { return num_roots_; }
  void roots(double t, const double* y, const double* yp, double* g) const;
  std::vector<int> root_directions() const;
  // Dispatches root i of the concatenation to its component; returns true if equations changed.
  bool on_root(int i, int direction, double t, double* y, double* yp);
  int root_owner(int i) const;  // index of the component root i of the concatenation belongs to
  // The owner's root_keeps_consistency for root i (component.hpp).
  bool root_keeps_consistency(int i) const;
  bool settle_modes(double t, const double* y, const double* yp);
  // Only the components `owners` (indices into components()).
  bool settle_modes(double t, const double* y, const double* yp, const std::vector<int>& owners);
  bool relax_for_consistency(double t, const double* y, const double* yp);
  double next_event_time(double t) const;
  bool on_time_event(double t, double* y, double* yp);

  // Differential (1) / algebraic (0) flags for IDASetId.
  std::vector<double> id_vector() const;
  std::vector<double> abstol_vector(double atol) const;

  // The |F| ranking at (t, y, yp), for initialisation checks and failure reports.
  ResidualReport residual_report(double t, const double* y, const double* yp, int n = 5) const;

  // Signals for the recorder.
  const std::vector<std::string>& signal_names() const { return signal_names_; }
  void signals(double t, const double* y, const double* yp, double* out) const;
  // Only the signals of `owners` (component indices, from signal_owner), each at its place in out;
  // of those, only the ones with picked[j] != 0 (j over signal_names()) need be computed
  // (Component::picked_signals): the others in out are left as they were.
  void signals(double t, const double* y, const double* yp, double* out, const std::vector<int>& owners,
               const std::vector<char>& picked) const;
  int signal_owner(int signal) const;  // index of the component computing signal_names()[signal]

 private:
  std::vector<std::unique_ptr<Component>> comps_;
  Layout layout_;
  std::vector<int> col_ptr_, row_idx_;
  std::vector<int> slot_col_;     // column of each CSC entry
  std::vector<int> root_offset_;  // per component, into the concatenated roots
  std::vector<int> root_comps_;   // the components with roots (IDA evaluates them every step)
  std::vector<int> signal_offset_;
  std::vector<std::string> signal_names_;
  int num_roots_ = 0;
  bool finalised_ = false;
};

}  // namespace tcsim::engine
