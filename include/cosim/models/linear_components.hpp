// The linear plant components a scenario writes as models: `transfer_function`,
// `zpk` and `state_space` (docs/scenario-format.md). Each is realized once, at
// construction, as an LtiComponent; linearization() is the model itself.
//
// A transfer function (and a zpk, through its expanded polynomials) is realized in the
// controllable canonical form of to_state_space (lti/state_space.hpp, scipy's tf2ss): for
// H(s) = (b0 s^n + ... + bn) / (s^n + a1 s^(n-1) + ... + an), with w the output of
// 1 / den(s) driven by u, the states are x_n = w, x_(n-1) = dw/dt, ..., x1 = d^(n-1)w/dt^(n-1);
// A has -a1..-an in its first row and ones below the diagonal, B = e1,
// C = [b1 - b0 a1, ..., bn - b0 an], D = b0. Why this form: its entries are the
// coefficients themselves (nothing is rounded between the file and the model), it is
// minimal whenever num and den have no common root, the analog controller already runs
// in it, and its states are derivatives of one signal, so `initial_state` means something.
#pragma once

#include "cosim/engine/component_registry.hpp"

namespace cosim {

// type "transfer_function": num, den (descending powers of s; proper). Input u, output y,
// states x1..xn.
std::unique_ptr<Component> make_transfer_function_component(ComponentContext& context);

// type "zpk": zeros (optional), poles (real or "re+imj", complex ones in conjugate pairs),
// gain (the ratio of the leading coefficients). Input u, output y, states x1..xn.
std::unique_ptr<Component> make_zpk_component(ComponentContext& context);

// type "state_space": A, B, C, optional D (zeros), optional names of states, inputs and
// outputs (defaults x1.., u or u1.., y or y1..).
std::unique_ptr<Component> make_state_space_component(ComponentContext& context);

}  // namespace cosim
