// Each loop of a cascade (LinearLoop::controllers, outer loops first) broken at its own
// command, as a cascade is tuned, inner loop first: loop k's L_k(z), at its period T_k,
// broken at its held output, with the loops inside it (the controllers that take its
// output as reference, through a chain) and the loops beside it (on another plant input,
// or another branch of a cascade) closed, and the loops outside it (its reference's
// chain) open, their held outputs frozen, so that k's reference is an input. A loop whose
// output reaches no plant input is frozen too: it moves nothing. This is the only way to break a
// loop of a cascade that is time-invariant: with a slower loop closed, the loop seen at a faster
// loop's command is periodically time-varying (the slower one ticks in some of its periods and not
// in others) and has no transfer function.
//
// L_k(z) = C_k(z) P_k(z). P_k is the map over one T_k, lifted exactly (analysis/
// lifted_loop.hpp), from the output k holds at a tick (piecewise constant over T_k,
// through its zero-order hold) to its feedback as it measures it at its next tick: the
// closed controllers run at their own rates inside [0, T_k), each reading its reference
// as just written; P_k is that map's minimal realization (a state it cannot move or its
// feedback does not show, as the frozen outer loops', is no part of it). k measures
// before it writes, so P_k is strictly proper. A loop with none closed around it (the
// innermost of a cascade) has P_k the plant from its input to its feedback through the
// hold: L = C(z) P_zoh(z). A state feedback k feeds back K x (u = -K x + kr r): P_k runs to
// K x at its next tick, and L_k = P_k (K (zI - Ad)^-1 Bd with none closed around it). A
// law with several commands (an observer's) ticks for the others, so its own state is in
// P_k, which runs to -u_i at its next tick: L_k = P_k.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cosim/analysis/loop_gain.hpp"

namespace cosim {

struct LinearLoop;

struct CascadeLoopGain {
  std::string name;              // the controller's
  double period_s = 0.0;         // T_k [s], z's period
  std::optional<LoopGain> gain;  // L_k(z), negative feedback
  std::string refusal;           // why there is none
  // With several commands, the one (its plant input) the loop is broken at, the others
  // closed; "" with one.
  std::string command = {};
};

// One per controller of loop.controllers, in its order, and one per command for a controller
// with several (each broken at its command, the others closed: loop-at-a-time, as a MIMO
// controller's margins are read channel by channel); loop k over [t_k, t_k + T_k) from
// a tick t_k of its own (its offset). A loop has none when it or a loop closed around it has
// jitter, an execution time that varies, a first-order or triangle hold or no linear law
// (as multirate_loop_poles refuses them),
// when a closed loop's period does not divide T_k (it would not repeat over each T_k) or
// when T_k spans more than kMaxLiftedTicks ticks of the shortest closed period.
std::vector<CascadeLoopGain> cascade_loop_gains(const LinearLoop& loop);

// A controller with several commands broken at all of them at once, the loops inside and
// beside it closed as above: L(z) = K P(z), commands x commands, from its held commands to
// the K x it feeds back at its next tick (an observer-based law updates its estimate and
// writes nothing: L(z) = C_obs(z) P(z), to -u at its next tick). The least singular value s of the
// return difference I + L(exp(j w T)) over (0, pi/T] says how far the loop is from instability in
// every channel together, which loop-at-a-time margins cannot (Lehtomaki, Sandell and
// Athans, IEEE TAC 1981): independent gains within [1/(1 + s), 1/(1 - s)], or phases
// within +-2 asin(s/2), in all the commands at once keep the loop stable.
//
// A loop that repeats only over several of its periods (a slower loop closed beside it
// ticks in some of its periods and not in others) has no loop gain; lifted over the span
// it repeats over (the least common multiple of the periods), it is broken at every tick
// of that span: L(z) = Y (zI - F)^-1 G + D, (ticks x commands) square, a channel per
// command and tick, D carrying a tick's command to the later ticks' feedback within the
// span. s bounds the gains and phases that may differ from tick to tick as well.
struct ReturnDifference {
  std::string name;                            // the controller's
  double period_s = 0.0;                       // T [s], z's period
  std::optional<double> least_singular_value;  // s; none: refusal says why
  double at_rad_s = 0.0;                       // where s is reached
  std::string refusal;
  int ticks = 1;  // the controller's ticks in T, each broken: T / T_k

  // The margins s guarantees for every command at once: gains in dB (low <= 0 <= high;
  // high infinite for s >= 1) and phase in degrees (180 for s >= 2).
  double gain_margin_low_db() const;
  double gain_margin_high_db() const;
  double phase_margin_deg() const;
};

// One per controller of loop.controllers with several commands, and one per controller
// whose loop repeats only over several of its periods; with a computation delay broken at
// its pending commands (the holds' old values states of P, as for one command). None where
// its loop cannot be lifted (as cascade_loop_gains refuses it, but for its period).
std::vector<ReturnDifference> return_differences(const LinearLoop& loop);

}  // namespace cosim
