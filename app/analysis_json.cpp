#include "app/analysis_json.hpp"

#include <cmath>

#include "app/lti_json.hpp"
#include "cosim/analysis/run_metrics.hpp"

namespace cosim {

namespace {

using nlohmann::json;

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// JSON has no infinity: an integrating channel's gain is the string "infinite".
json gain_json(double gain) { return std::isinf(gain) ? json("infinite") : json(gain); }

json nan_as_null(double v) { return std::isnan(v) ? json(nullptr) : json(v); }

json complex_json(std::complex<double> c) { return {{"re", c.real()}, {"im", c.imag()}}; }

json complex_list_json(const Roots& values) {
  json list = json::array();
  for (const std::complex<double>& c : values) list.push_back(complex_json(c));
  return list;
}

json plant_json(const PlantModel& p) {
  json j = state_space_json(p.model);
  j["states"] = p.states;
  j["minimal_states"] = p.minimal_states;
  j["hidden_modes"] = complex_list_json(p.hidden_modes);
  j["growing_hidden_modes"] = complex_list_json(p.growing_hidden_modes);
  j["input"] = p.input;
  j["output"] = p.output;
  j["dc_gain"] = p.dc_gain ? json(*p.dc_gain) : json("infinite");
  j["notes"] = p.notes;
  return j;
}

json operating_point_json(const OperatingPoint& op) {
  json inputs = json::array(), drifting = json::array(), channels = json::array();
  for (const auto& in : op.inputs) {
    inputs.push_back({{"name", in.name}, {"value", in.value}, {"source", in.source}});
  }
  for (const auto& d : op.drifting) {
    drifting.push_back({{"state", d.name}, {"rate_per_s", nan_as_null(d.rate_per_s)}});
  }
  for (const auto& c : op.channels) {
    json modes = json::array();
    for (const auto& p : c.poles) {
      modes.push_back({{"re", p.pole.real()},
                       {"im", p.pole.imag()},
                       {"natural_frequency_rad_s", p.natural_frequency_rad_s},
                       {"damping", p.damping}});
    }
    channels.push_back(
        {{"input", c.input},
         {"transfer_function", transfer_function_json(c.G)},
         {"modes", modes},
         {"static_gain", gain_json(c.static_gain)},
         {"static_gain_db", c.static_gain == 0.0
                                ? json(nullptr)
                                : gain_json(20.0 * std::log10(std::abs(c.static_gain)))}});
  }
  return {{"output", op.output},
          {"inputs", inputs},
          {"states", op.state_names},
          {"equilibrium", op.state ? vector_json(*op.state) : json(nullptr)},
          {"drifting", drifting},
          {"A", matrix_json(op.model.A)},
          {"B", matrix_json(op.model.B)},
          {"C", matrix_json(op.model.C)},
          {"D", matrix_json(op.model.D)},
          {"channels", channels},
          {"notes", op.notes}};
}

json zoh_json(const LoopAnalysis& a) {
  json j = state_space_json(*a.zoh);
  j["period"] = a.zoh->period_s;
  j["delay"] = a.delay_s;
  j["states"] = a.zoh_states;
  j["hold"] = hold_name(a.hold);
  return j;
}

// Its loop poles are reported as closed_loop, beside it.
json controller_json(const ControllerModel& c, const std::vector<std::string>& states) {
  json j = c.description;
  if (c.error_feedback) j["transfer_function"] = transfer_function_json(*c.error_feedback);
  if (c.feedback_gain) {
    j["feedback_gain"] = {{"states", states}, {"K", vector_json(c.feedback_gain->transpose())}};
  }
  return j;
}

json loop_gain_json(const LoopGainAnalysis& g) {
  const StabilityMargins& m = g.margins;
  return {{"form", g.gain.form},
          {"transfer_function", transfer_function_json(g.gain.L)},
          {"gain_margin_db", optional_json(m.gain_margin_db)},
          {"gain_margin", optional_json(m.gain_margin)},
          {"phase_crossover_rad_s", optional_json(m.phase_crossover_rad_s)},
          {"phase_margin_deg", optional_json(m.phase_margin_deg)},
          {"gain_crossover_rad_s", optional_json(m.gain_crossover_rad_s)}};
}

// A cascade's loop: its name and period, and its loop_gain_json or why it has none.
json cascade_loop_json(const CascadeLoopAnalysis& l) {
  json j = l.loop_gain ? loop_gain_json(*l.loop_gain) : json{{"refusal", l.refusal}};
  if (l.loop_gain) j["closed_loop_poles"] = roots_json(l.closed_loop_poles);
  j["name"] = l.name;
  if (!l.command.empty()) j["command"] = l.command;
  j["period"] = l.period_s;
  return j;
}

json return_difference_json(const ReturnDifference& d) {
  json j{{"name", d.name}, {"period", d.period_s}, {"ticks", d.ticks}};
  if (!d.least_singular_value) {
    j["refusal"] = d.refusal;
    return j;
  }
  const double high = d.gain_margin_high_db();
  j["least_singular_value"] = *d.least_singular_value;
  j["at_rad_s"] = d.at_rad_s;
  j["gain_margin_low_db"] = d.gain_margin_low_db();
  j["gain_margin_high_db"] = std::isinf(high) ? json("infinite") : json(high);
  j["phase_margin_deg"] = d.phase_margin_deg();
  return j;
}

json frequency_specs_json(const std::vector<FrequencySpecResult>& specs) {
  json out = json::array();
  for (const FrequencySpecResult& s : specs) {
    out.push_back({{"metric", s.spec.metric},
                   {"label", metric_label(s.spec)},
                   {s.spec.is_upper_bound ? "max" : "min", s.spec.bound},
                   {"above_rad_s", optional_json(s.spec.above_rad_s)},
                   {"below_rad_s", optional_json(s.spec.below_rad_s)},
                   {"value", nan_as_null(s.value.value)},
                   {"at_rad_s", optional_json(s.value.at_rad_s)},
                   {"pass", s.pass},
                   {"note", s.value.note}});
  }
  return out;
}

// ---- discrete ----

json closed_form_json(const CheckedClosedForm& c) {
  json j{{"formula", format_response(c.closed_form, c.name)},
         {"closed_form", c.closed_form_samples},
         {"sequence", c.sequence},
         {"max_difference", c.max_difference}};
  if (c.closed_form.no_split_reason) {
    j["no_split_reason"] = *c.closed_form.no_split_reason;
  } else {
    j["transient"] = format_response(transient_part(c.closed_form), c.name + "_tr");
    j["steady_state"] = format_response(steady_state_part(c.closed_form), c.name + "_ss");
  }
  return j;
}

json response_json(const DiscreteResponse& r) {
  json j = closed_form_json(r.output);
  j["of"] = r.of;
  if (r.forced) {
    json residues = json::array();
    for (const PoleTerm& t : r.forced->y_over_z.terms) {
      json values = json::array();
      for (const auto& c : t.residues) values.push_back(complex_json(c));
      residues.push_back({{"pole", complex_json(t.pole)},
                          {"multiplicity", t.multiplicity()},
                          {"residues", values}});
    }
    j["transfer_function"] = transfer_function_json(r.forced->system);
    j["y_over_z_residues"] = residues;
    j["y_over_z_direct"] = vector_json(r.forced->y_over_z.direct);
  }
  if (!r.states.empty()) {
    j["states"] = json::array();
    for (const CheckedClosedForm& x : r.states) {
      json state = closed_form_json(x);
      state["state"] = x.name;
      j["states"].push_back(state);
    }
  }
  return j;
}

json discrete_plant_json(const DiscreteAnalysis& a) {
  json j{{"transfer_function", transfer_function_json(a.plant)},
         {"forward_difference_equation",
          {{"y", vector_json(a.forward.y_coefficients)},
           {"u", vector_json(a.forward.u_coefficients)}}},
         {"delay_difference_equation",
          {{"y", vector_json(a.delay.y_coefficients)}, {"u", vector_json(a.delay.u_coefficients)}}},
         {"realization", state_space_json(a.realization)}};
  j["realization"]["form"] = "controllable canonical";
  j["realization"]["error"] = a.realization_error;
  j["realization"]["realizes"] = a.realizes;
  if (a.state_space) {
    j["state_space"] = state_space_json(*a.state_space);
    j["state_space"]["x0"] = vector_json(a.x0);
  }
  if (!a.plant_note.empty()) j["note"] = a.plant_note;
  return j;
}

}  // namespace

json analysis_json(const LoopAnalysis& a) {
  json j{
      {"scenario", a.scenario},
      {"plant", plant_json(a.plant)},
      {"operating_point",
       a.operating_point ? operating_point_json(*a.operating_point) : json(nullptr)},
      {"zoh", a.zoh ? zoh_json(a) : json(nullptr)},
      {"controller", a.controller ? controller_json(*a.controller, a.plant.states) : json(nullptr)},
      {"closed_loop", a.closed_loop ? a.closed_loop->to_json() : json(nullptr)},
      {"loop_gain", a.loop_gain ? loop_gain_json(*a.loop_gain) : json(nullptr)},
      {"specs", frequency_specs_json(a.specs)}};
  if (!a.closed_loop_refusal.empty()) j["closed_loop_refusal"] = a.closed_loop_refusal;
  if (!a.cascade_loops.empty()) {
    j["loop_gains"] = json::array();
    for (const CascadeLoopAnalysis& l : a.cascade_loops)
      j["loop_gains"].push_back(cascade_loop_json(l));
  }
  if (!a.return_differences.empty()) {
    j["return_differences"] = json::array();
    for (const ReturnDifference& d : a.return_differences)
      j["return_differences"].push_back(return_difference_json(d));
  }
  return j;
}

json analysis_json(const DiscreteAnalysis& a) {
  json d{{"period", a.period_s},
         {"time_unit", a.period_in_seconds ? "s" : "samples"},
         {"samples", a.samples},
         {"plant", discrete_plant_json(a)}};
  if (a.input) {
    d["input"] = {{"kind", input_kind_name(a.input->input)},
                  {"scale", a.input->scale},
                  {"parameter", a.input->input.parameter},
                  {"text", input_formula(*a.input, a.input_name)}};
  } else {
    d["input"] = nullptr;
    d["input_note"] = a.input_note;
  }
  if (a.loop) {
    d["controller"] = {{"transfer_function", transfer_function_json(a.loop->controller)},
                       {"closed_loop", transfer_function_json(a.loop->closed_loop)},
                       {"loop_poles", a.loop->poles.to_json()}};
    if (a.loop->desired_closed_loop) {
      d["controller"]["desired_closed_loop"] = transfer_function_json(*a.loop->desired_closed_loop);
    }
  }
  if (a.response) d["response"] = response_json(*a.response);
  if (a.control) d["control"] = response_json(*a.control);
  if (a.free) d["free"] = response_json(*a.free);
  return {{"scenario", a.scenario}, {"discrete", d}};
}

}  // namespace cosim
