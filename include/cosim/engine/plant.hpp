// A continuous plant assembled from components. Each component gets a slice of one
// global state vector; a component input reads the weighted sum of its sources (other
// components' outputs and named plant inputs such as the control command or a load
// torque); an input with no source reads 0. Outputs are evaluated in an order that
// respects direct feedthrough (an algebraic loop is an error). After finalize(), the
// evaluation allocates nothing and throws nothing: it runs inside CVODE's right-hand side.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/engine/component.hpp"

namespace cosim {

class Plant {
 public:
  // Component names are unique; signal names are "component.local".
  Component& add(std::unique_ptr<Component> component);
  // Input `to_input` reads gain * output `from_output` (both "component.name").
  void connect(std::string_view from_output, std::string_view to_input, double gain = 1.0);
  // Input `to_input` reads gain * the named plant input (created on first use).
  std::size_t connect_input(std::string_view plant_input, std::string_view to_input,
                            double gain = 1.0);
  // Resolves offsets and evaluation order; no component or wire may be added after.
  void finalize();

  std::size_t state_count() const { return state_names_.size(); }
  std::size_t input_count() const { return input_names_.size(); }
  std::size_t output_count() const { return output_names_.size(); }
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<std::string>& input_names() const { return input_names_; }
  const std::vector<std::string>& output_names() const { return output_names_; }
  // The components' initial states (Component::initial_state), in state_names() order.
  std::vector<double> initial_state() const;
  std::optional<std::size_t> find_state(std::string_view name) const;
  std::optional<std::size_t> find_output(std::string_view name) const;
  std::optional<std::size_t> find_input(std::string_view name) const;
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }

  // Hot path. Evaluates every component output at (t, x, plant inputs); outputs() then
  // holds them in output_names() order.
  void evaluate(double t_s, std::span<const double> x, std::span<const double> inputs);
  std::span<const double> outputs() const { return outputs_; }
  // dx/dt at (t, x, plant inputs); also leaves outputs() evaluated there.
  void derivatives(double t_s, std::span<const double> x, std::span<const double> inputs,
                   std::span<double> dxdt);

  // Events inside the plant: every component's crossing functions (Component::crossings),
  // stacked in component order. crossings() leaves outputs() evaluated at (t, x, inputs).
  std::size_t crossing_count() const { return crossing_count_; }
  void crossings(double t_s, std::span<const double> x, std::span<const double> inputs,
                 std::span<double> g);
  // Moves every component with crossings to the mode (t, x, inputs) calls for, given which
  // functions crossed (crossing_count() values; empty: none, at an event of the run); a
  // component may set its states in x there. Returns the modes that changed (x is
  // unchanged when none did); it allocates nothing. outputs() are then not evaluated in
  // the new modes: the caller evaluates when it reads them.
  struct ModeChange {
    const Component* component;
    const char* what;  // Component::update_mode's text
  };
  std::span<const ModeChange> update_modes(double t_s, std::span<double> x,
                                           std::span<const double> inputs,
                                           std::span<const int> crossed);

  // The exact linear model from the components' own: dx = A x + B u, y = C x + D u over
  // all states, plant inputs and outputs (in the names' order). Components that are
  // nonlinear contribute their linear region; linearization_notes() says which.
  LinearBlock linear_model() const;
  std::vector<std::string> linearization_notes() const;
  // True when every component acts linearly (Component::acts_linearly) at (t, x, plant
  // inputs): the plant is its linear_model() there. Leaves outputs() evaluated there.
  bool acts_linearly(double t_s, std::span<const double> x, std::span<const double> inputs);

 private:
  struct Slice {
    std::size_t state_offset = 0, state_count = 0;
    std::size_t input_offset = 0, input_count = 0;
    std::size_t output_offset = 0, output_count = 0;
    std::size_t crossing_offset = 0, crossing_count = 0;
    bool feedthrough = false;  // cached: the hot path makes no virtual call to ask
  };
  struct Wire {
    std::size_t component_input;  // index into the flattened component inputs
    bool from_plant_input;        // else from a component output
    bool first_of_input;          // assigns the input; later wires of the same input add
    std::size_t source;
    double gain;
  };
  struct PendingWire {
    std::string from, to;
    bool from_plant_input;
    double gain;
  };

  void require_open(std::string_view what) const;
  void gather_inputs(std::size_t component, std::span<const double> inputs);
  // The slices of component c: its state, its inputs (gathered), its crossing functions.
  template <typename T>
  std::span<T> state_of(std::size_t c, std::span<T> x) const {
    return x.subspan(slices_[c].state_offset, slices_[c].state_count);
  }
  std::span<const double> inputs_of(std::size_t c) const;
  void evaluation_order();

  std::vector<std::unique_ptr<Component>> components_;
  std::vector<PendingWire> pending_wires_;
  bool finalized_ = false;

  std::vector<Slice> slices_;
  std::vector<Wire> wires_;              // sorted by component_input
  std::vector<std::size_t> wire_begin_;  // per component: first wire of its inputs
  std::vector<std::size_t> order_;       // evaluation order of the components
  std::vector<std::string> state_names_, input_names_, output_names_;
  std::vector<std::string> component_input_names_;
  std::vector<double> component_inputs_;  // scratch, one per component input
  std::vector<double> outputs_;           // scratch, one per component output
  std::size_t crossing_count_ = 0;
  std::vector<std::size_t> with_crossings_;  // the components that have crossing functions
  std::vector<ModeChange> mode_changes_;     // update_modes()'s result, reserved once
  std::vector<int> no_crossing_;             // all zero: update_modes at an event
};

}  // namespace cosim
