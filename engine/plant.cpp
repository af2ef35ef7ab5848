#include "cosim/engine/plant.hpp"

#include <algorithm>
#include <numeric>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

std::optional<std::size_t> index_of(const std::vector<std::string>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names.begin());
}

}  // namespace

void Plant::require_open(std::string_view what) const {
  if (finalized_) throw Error("plant: cannot " + std::string(what) + " after finalize()");
}

Component& Plant::add(std::unique_ptr<Component> component) {
  require_open("add a component");
  for (const auto& c : components_) {
    if (c->name() == component->name()) {
      throw InputError("plant: two components are named '" + component->name() + "'");
    }
  }
  components_.push_back(std::move(component));
  return *components_.back();
}

void Plant::connect(std::string_view from_output, std::string_view to_input, double gain) {
  require_open("connect");
  pending_wires_.push_back({std::string(from_output), std::string(to_input), false, gain});
}

std::size_t Plant::connect_input(std::string_view plant_input, std::string_view to_input,
                                 double gain) {
  require_open("connect an input");
  pending_wires_.push_back({std::string(plant_input), std::string(to_input), true, gain});
  if (const auto i = index_of(input_names_, plant_input)) return *i;
  input_names_.emplace_back(plant_input);
  return input_names_.size() - 1;
}

void Plant::finalize() {
  require_open("finalize");
  slices_.clear();
  for (const auto& c : components_) {
    Slice s;
    s.state_offset = state_names_.size();
    s.input_offset = component_input_names_.size();
    s.output_offset = output_names_.size();
    for (const auto& n : c->state_names()) state_names_.push_back(c->name() + "." + n);
    for (const auto& n : c->input_names()) component_input_names_.push_back(c->name() + "." + n);
    for (const auto& n : c->output_names()) output_names_.push_back(c->name() + "." + n);
    s.state_count = state_names_.size() - s.state_offset;
    s.input_count = component_input_names_.size() - s.input_offset;
    s.output_count = output_names_.size() - s.output_offset;
    s.feedthrough = c->has_direct_feedthrough();
    s.crossing_offset = crossing_count_;
    s.crossing_count = c->crossing_count();
    crossing_count_ += s.crossing_count;
    if (s.crossing_count > 0) with_crossings_.push_back(slices_.size());
    slices_.push_back(s);
  }
  for (const auto& w : pending_wires_) {
    const auto to = index_of(component_input_names_, w.to);
    if (!to) {
      throw InputError("plant: no component input '" + w.to +
                       "' (inputs: " + joined(component_input_names_) + ")");
    }
    std::optional<std::size_t> from;
    if (w.from_plant_input) {
      from = index_of(input_names_, w.from);
    } else {
      from = index_of(output_names_, w.from);
      if (!from) {
        throw InputError("plant: no component output '" + w.from +
                         "' (outputs: " + joined(output_names_) + ")");
      }
    }
    wires_.push_back({*to, w.from_plant_input, false, *from, w.gain});
  }
  std::stable_sort(wires_.begin(), wires_.end(), [](const Wire& a, const Wire& b) {
    return a.component_input < b.component_input;
  });
  for (std::size_t w = 0; w < wires_.size(); ++w) {
    wires_[w].first_of_input = w == 0 || wires_[w - 1].component_input != wires_[w].component_input;
  }
  wire_begin_.assign(components_.size() + 1, wires_.size());
  for (std::size_t c = components_.size(); c-- > 0;) {
    const auto first = std::lower_bound(
        wires_.begin(), wires_.end(), slices_[c].input_offset,
        [](const Wire& w, std::size_t input) { return w.component_input < input; });
    wire_begin_[c] = static_cast<std::size_t>(first - wires_.begin());
  }
  evaluation_order();
  component_inputs_.assign(component_input_names_.size(), 0.0);
  outputs_.assign(output_names_.size(), 0.0);
  mode_changes_.reserve(with_crossings_.size() * (with_crossings_.size() + 1));
  no_crossing_.assign(crossing_count_, 0);
  pending_wires_.clear();
  finalized_ = true;
}

// Components without feedthrough first (their outputs need only the state), then the
// feedthrough ones so that each comes after every feedthrough component it reads.
void Plant::evaluation_order() {
  const std::size_t n = components_.size();
  std::vector<std::size_t> component_of_output(output_names_.size());
  for (std::size_t c = 0; c < n; ++c) {
    for (std::size_t k = 0; k < slices_[c].output_count; ++k) {
      component_of_output[slices_[c].output_offset + k] = c;
    }
  }
  std::vector<bool> placed(n, false);
  for (std::size_t c = 0; c < n; ++c) {
    if (!slices_[c].feedthrough) {
      order_.push_back(c);
      placed[c] = true;
    }
  }
  while (order_.size() < n) {
    bool progress = false;
    for (std::size_t c = 0; c < n; ++c) {
      if (placed[c]) continue;
      bool ready = true;
      for (std::size_t w = wire_begin_[c]; w < wire_begin_[c + 1]; ++w) {
        if (!wires_[w].from_plant_input && !placed[component_of_output[wires_[w].source]]) {
          ready = false;
        }
      }
      if (ready) {
        order_.push_back(c);
        placed[c] = true;
        progress = true;
      }
    }
    if (!progress) {
      std::vector<std::string> loop;
      for (std::size_t c = 0; c < n; ++c) {
        if (!placed[c]) loop.push_back(components_[c]->name());
      }
      throw InputError("plant: algebraic loop through the feedthrough components " + joined(loop));
    }
  }
}

std::optional<std::size_t> Plant::find_state(std::string_view name) const {
  return index_of(state_names_, name);
}
std::optional<std::size_t> Plant::find_output(std::string_view name) const {
  return index_of(output_names_, name);
}
std::optional<std::size_t> Plant::find_input(std::string_view name) const {
  return index_of(input_names_, name);
}

// Inputs without a wire are never written and keep the 0 they were created with.
void Plant::gather_inputs(std::size_t c, std::span<const double> inputs) {
  for (std::size_t w = wire_begin_[c]; w < wire_begin_[c + 1]; ++w) {
    const Wire& wire = wires_[w];
    const double source =
        wire.gain * (wire.from_plant_input ? inputs[wire.source] : outputs_[wire.source]);
    double& input = component_inputs_[wire.component_input];
    input = wire.first_of_input ? source : input + source;
  }
}

std::span<const double> Plant::inputs_of(std::size_t c) const {
  return std::span<const double>(component_inputs_)
      .subspan(slices_[c].input_offset, slices_[c].input_count);
}

void Plant::evaluate(double t_s, std::span<const double> x, std::span<const double> inputs) {
  for (const std::size_t c : order_) {
    const Slice& s = slices_[c];
    if (s.feedthrough) gather_inputs(c, inputs);
    components_[c]->outputs(
        t_s, x.subspan(s.state_offset, s.state_count),
        std::span<const double>(component_inputs_).subspan(s.input_offset, s.input_count),
        std::span<double>(outputs_).subspan(s.output_offset, s.output_count));
  }
}

void Plant::derivatives(double t_s, std::span<const double> x, std::span<const double> inputs,
                        std::span<double> dxdt) {
  evaluate(t_s, x, inputs);
  for (std::size_t c = 0; c < components_.size(); ++c) {
    const Slice& s = slices_[c];
    if (s.state_count == 0) continue;
    if (!s.feedthrough) gather_inputs(c, inputs);
    components_[c]->derivatives(
        t_s, x.subspan(s.state_offset, s.state_count),
        std::span<const double>(component_inputs_).subspan(s.input_offset, s.input_count),
        dxdt.subspan(s.state_offset, s.state_count));
  }
}

void Plant::crossings(double t_s, std::span<const double> x, std::span<const double> inputs,
                      std::span<double> g) {
  evaluate(t_s, x, inputs);
  for (const std::size_t c : with_crossings_) {
    const Slice& s = slices_[c];
    if (!s.feedthrough) gather_inputs(c, inputs);
    components_[c]->crossings(t_s, state_of(c, x), inputs_of(c),
                              g.subspan(s.crossing_offset, s.crossing_count));
  }
}

std::span<const Plant::ModeChange> Plant::update_modes(double t_s, std::span<double> x,
                                                       std::span<const double> inputs,
                                                       std::span<const int> crossed) {
  mode_changes_.clear();
  if (with_crossings_.empty()) return {};
  if (crossed.empty()) crossed = no_crossing_;
  // A mode that changed changes outputs that other components with modes may read, so
  // the pass repeats (with no crossing flagged) until no mode moves. A chain of modes
  // settles within one pass per component with modes; the cap stops a mode that switches
  // itself back at once (a relay whose output reaches its own input past the hysteresis).
  for (std::size_t pass = 0; pass <= with_crossings_.size(); ++pass) {
    bool changed = false;
    evaluate(t_s, x, inputs);
    for (const std::size_t c : with_crossings_) {
      const Slice& s = slices_[c];
      if (!s.feedthrough) gather_inputs(c, inputs);
      const auto flags = (pass == 0 ? crossed : std::span<const int>(no_crossing_))
                             .subspan(s.crossing_offset, s.crossing_count);
      if (const char* what =
              components_[c]->update_mode(t_s, state_of(c, x), inputs_of(c), flags)) {
        if (mode_changes_.size() < mode_changes_.capacity()) {
          mode_changes_.push_back({components_[c].get(), what});
        }
        changed = true;
      }
    }
    if (!changed) break;
  }
  return mode_changes_;
}

bool Plant::acts_linearly(double t_s, std::span<const double> x, std::span<const double> inputs) {
  evaluate(t_s, x, inputs);
  for (std::size_t c = 0; c < components_.size(); ++c) {
    const Slice& s = slices_[c];
    if (!s.feedthrough) gather_inputs(c, inputs);
    if (!components_[c]->acts_linearly(
            x.subspan(s.state_offset, s.state_count),
            std::span<const double>(component_inputs_).subspan(s.input_offset, s.input_count))) {
      return false;
    }
  }
  return true;
}

std::vector<double> Plant::initial_state() const {
  std::vector<double> x0;
  for (const auto& c : components_) {
    const std::vector<double> own = c->initial_state();
    x0.insert(x0.end(), own.begin(), own.end());
  }
  return x0;
}

LinearBlock Plant::linear_model() const {
  if (!finalized_) throw Error("plant: linear_model() needs finalize()");
  const auto n = static_cast<Eigen::Index>(state_count());
  const auto m = static_cast<Eigen::Index>(input_count());
  const auto p = static_cast<Eigen::Index>(output_count());
  const auto q = static_cast<Eigen::Index>(component_input_names_.size());
  // Block-diagonal stack of the components' own models.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, q);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(p, n), D = Eigen::MatrixXd::Zero(p, q);
  for (std::size_t c = 0; c < components_.size(); ++c) {
    const LinearBlock blk = components_[c]->linearization();
    const auto xs = static_cast<Eigen::Index>(slices_[c].state_offset);
    const auto us = static_cast<Eigen::Index>(slices_[c].input_offset);
    const auto ys = static_cast<Eigen::Index>(slices_[c].output_offset);
    A.block(xs, xs, blk.A.rows(), blk.A.cols()) = blk.A;
    B.block(xs, us, blk.B.rows(), blk.B.cols()) = blk.B;
    C.block(ys, xs, blk.C.rows(), blk.C.cols()) = blk.C;
    D.block(ys, us, blk.D.rows(), blk.D.cols()) = blk.D;
  }
  // Wiring: component inputs = M y + N u.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(q, p), N = Eigen::MatrixXd::Zero(q, m);
  for (const Wire& w : wires_) {
    const auto row = static_cast<Eigen::Index>(w.component_input);
    const auto col = static_cast<Eigen::Index>(w.source);
    (w.from_plant_input ? N(row, col) : M(row, col)) += w.gain;
  }
  // y = C x + D (M y + N u)  =>  y = (I - D M)^-1 (C x + D N u); the inverse exists
  // because the feedthrough graph has no loop (checked in finalize()).
  const Eigen::MatrixXd I_DM = Eigen::MatrixXd::Identity(p, p) - D * M;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(I_DM);
  LinearBlock plant;
  plant.C = lu.solve(C);
  plant.D = lu.solve(D * N);
  plant.A = A + B * M * plant.C;
  plant.B = B * (M * plant.D + N);
  return plant;
}

std::vector<std::string> Plant::linearization_notes() const {
  std::vector<std::string> notes;
  for (const auto& c : components_) {
    if (auto note = c->linearization_note(); !note.empty()) notes.push_back(std::move(note));
  }
  return notes;
}

}  // namespace cosim
