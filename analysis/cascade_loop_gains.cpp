#include "cosim/analysis/cascade_loop_gains.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "analysis/lifted_loop.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

namespace {

std::string period_text(const SampledController& c) {
  return number_text(simtime_to_seconds(c.period)) + " s";
}

// Which controllers' outputs reach a plant input: each that drives one, and each whose
// output a reaching controller takes as reference (a reference comes before its reader).
std::vector<bool> reaching_inputs(const std::vector<SampledController>& controllers) {
  std::vector<bool> reaches(controllers.size());
  for (std::size_t j = controllers.size(); j-- > 0;) {
    reaches[j] = reaches[j] || !controllers[j].drives.empty();
    if (reaches[j] && controllers[j].reference) reaches[*controllers[j].reference] = true;
  }
  return reaches;
}

// How each controller stands to loop k, broken at its output.
struct LoopSides {
  std::vector<bool> inside;    // takes k's output as reference, through a chain: closed
  std::vector<bool> ticking;   // closed around the plant while k is broken: inside, or beside
  bool reaches_input = false;  // k's own output reaches a plant input
};

// Inside k and beside it (a loop on another plant input, or another branch of a
// cascade), the loops that reach a plant input are closed; k's outer loops (its
// reference's chain) and loops that reach none are frozen.
// reaches: reaching_inputs(controllers).
LoopSides sides_of(const std::vector<SampledController>& controllers, std::size_t k,
                   const std::vector<bool>& reaches) {
  const std::size_t n = controllers.size();
  std::vector<bool> outer(n, false);
  for (std::optional<std::size_t> j = controllers[k].reference; j; j = controllers[*j].reference) {
    outer[*j] = true;
  }
  LoopSides sides{std::vector<bool>(n, false), std::vector<bool>(n, false), reaches[k]};
  for (std::size_t j = k + 1; j < n; ++j) {
    const std::optional<std::size_t> r = controllers[j].reference;
    sides.inside[j] = r && (*r == k || sides.inside[*r]);
  }
  for (std::size_t j = 0; j < n; ++j) sides.ticking[j] = j != k && !outer[j] && reaches[j];
  return sides;
}

// Why loop k cannot be lifted at all, "" when it can: it or a loop closed around it has no
// linear law (lifting_refusal), or its output reaches no plant input.
std::string loop_refusal(const std::vector<SampledController>& controllers, std::size_t k,
                         const LoopSides& sides) {
  for (std::size_t j = 0; j < controllers.size(); ++j) {
    if (j != k && !sides.ticking[j]) continue;
    if (std::string why = lifting_refusal(controllers[j]); !why.empty()) return why;
  }
  if (!sides.reaches_input) {
    return "no chain of controllers inside " + controller_called(controllers[k]) +
           " takes its output as reference: it drives nothing";
  }
  return "";
}

// Why loop k, liftable, does not repeat over each of its own periods, "" when it does.
std::string own_period_refusal(const std::vector<SampledController>& controllers, std::size_t k,
                               const LoopSides& sides) {
  const SampledController& broken = controllers[k];
  for (std::size_t j = 0; j < controllers.size(); ++j) {
    const std::optional<SampledController::SensorTicks>& sensor = controllers[j].sensor_ticks;
    if ((j == k || sides.ticking[j]) && sensor && broken.period % sensor->period != 0) {
      return "the sensor '" + sensor->name + "' (every " +
             number_text(simtime_to_seconds(sensor->period)) + " s) that " +
             controller_called(controllers[j]) + " reads does not tick in step with " +
             controller_called(broken) + " (" + period_text(broken) +
             "): the loop would not repeat over each of its periods";
    }
  }
  for (std::size_t j = 0; j < controllers.size(); ++j) {
    if (!sides.ticking[j]) continue;
    const SampledController& closed = controllers[j];
    if (broken.period % closed.period != 0) {
      return "the period of " + controller_called(closed) + " (" + period_text(closed) +
             ") does not divide that of " + controller_called(broken) + " (" + period_text(broken) +
             "): the loops " + (sides.inside[j] ? "inside it" : "closed beside it") +
             " would not repeat over each of its periods";
    }
    if (static_cast<double>(broken.period / closed.period) > kMaxLiftedTicks) {
      return "the period of " + controller_called(broken) + " spans more than " +
             number_text(kMaxLiftedTicks) + " ticks of " + controller_called(closed);
    }
  }
  return "";
}

// The span over which loop k repeats, its closed loops and the sensors they and it read
// ticking: the least common multiple of their periods, T_k when each divides it; none
// beyond kMaxLiftedTicks ticks of the shortest.
std::optional<SimTime> repeat_span(const std::vector<SampledController>& controllers, std::size_t k,
                                   const LoopSides& sides) {
  std::vector<SimTime> periods;
  for (std::size_t j = 0; j < controllers.size(); ++j) {
    if (j != k && !sides.ticking[j]) continue;
    periods.push_back(controllers[j].period);
    if (controllers[j].sensor_ticks) periods.push_back(controllers[j].sensor_ticks->period);
  }
  return common_period(periods);
}

// P_k over one T_k, broken at k's command i: k's tick writes u to that command's hold, or
// with a computation delay to its pending command, written to the hold at t_k + delay (the
// old value gone either way), then the closed loops (inside and beside it, and k's other
// commands) run over [t_k, t_k + T_k); y is what k feeds back at its next tick, its
// measurement (C(z) acts on -y), or with several commands or a state feedback what it feeds
// back for command i, -u_i (LiftedLoop::fed_back: K_i x for a state feedback). With the delay,
// the hold's old value is a state of P_k. On the states
// that moves only: the frozen ones (the outer loops', k's law state) stay at rest from rest, and
// left in they would be modes at z = 1 beside an integrator's, which the minimal realization cannot
// then tell apart from it.
TransferFunction inner_closed_plant(LiftedLoop& lifted, const SampledController& c, std::size_t k,
                                    std::vector<bool> ticking, Eigen::Index command) {
  // With several commands k ticks for the others.
  ticking[k] = c.command_count() > 1;
  const Eigen::MatrixXd after =
      lifted.across(c.offset, c.period, ticking, BrokenCommand{k, command});
  // Where the tick writes u: the hold, or the pending command with a delay.
  const Eigen::Index hold = lifted.hold(k, command);
  const Eigen::Index written = lifted.pending(k) ? *lifted.pending(k) + command : hold;
  std::vector<Eigen::Index> moved = lifted.moved_states(ticking);
  for (const Eigen::Index i : {hold, written}) {
    if (!std::binary_search(moved.begin(), moved.end(), i))
      moved.insert(std::lower_bound(moved.begin(), moved.end(), i), i);
  }
  // A state whose old value acts on nothing over the period and is not fed back (a hold
  // written at k's tick before anything reads it, as k's other commands are) is no state of
  // P_k: left in, it would be a pole at 0 that rounding keeps from cancelling.
  const Eigen::RowVectorXd y =
      c.state_gain || c.command_count() > 1 ? lifted.fed_back(k, command) : lifted.measurement(k);
  std::erase_if(moved, [&](Eigen::Index m) {
    return m != written && after.col(m).isZero(0.0) && y(m) == 0.0;
  });
  const auto written_column = static_cast<Eigen::Index>(
      std::lower_bound(moved.begin(), moved.end(), written) - moved.begin());
  Eigen::MatrixXd A = after(moved, moved);
  A.col(written_column).setZero();  // after (I - e_w e_w'): the tick overwrites it
  const StateSpace P{A, after(moved, written), y(moved), Eigen::MatrixXd::Zero(1, 1),
                     simtime_to_seconds(c.period)};
  return minimal_transfer_function(P);
}

// L(z) = Y (zI - F)^-1 G + D over a period: its return difference's least singular value.
class ReturnDifferenceMap {
 public:
  ReturnDifferenceMap(Eigen::MatrixXd F, Eigen::MatrixXd G, Eigen::MatrixXd Y, Eigen::MatrixXd D,
                      double period_s)
      : F_(std::move(F)),
        G_(std::move(G)),
        Y_(std::move(Y)),
        D_(std::move(D)),
        period_s_(period_s) {}

  double least_singular_value(double w_rad_s) const {
    using Complex = std::complex<double>;
    const Complex z = std::polar(1.0, w_rad_s * period_s_);
    const Eigen::Index n = F_.rows(), m = G_.cols();
    const Eigen::MatrixXcd zI_F = z * Eigen::MatrixXcd::Identity(n, n) - F_.cast<Complex>();
    const Eigen::MatrixXcd L =
        Y_.cast<Complex>() * zI_F.partialPivLu().solve(G_.cast<Complex>()) + D_.cast<Complex>();
    const Eigen::MatrixXcd I_L = Eigen::MatrixXcd::Identity(m, m) + L;
    return Eigen::JacobiSVD<Eigen::MatrixXcd>(I_L).singularValues().minCoeff();
  }

 private:
  Eigen::MatrixXd F_, G_, Y_, D_;
  double period_s_;
};

// Loop k broken at all its commands at each of its ticks over `span` (a multiple of T_k),
// the loops `ticking` closed: L(z) = Y (zI - F)^-1 G + D over span, its channels tick by
// tick and command by command, from the commands as written at each tick (its holds, kept
// to its next tick, or with a computation delay its pending commands, written to the holds
// delay later: the holds' old values are then states) to what k feeds back at each tick.
// k ticks, so its law's state (an observer's) moves. A command acts within the span on the
// ticks after its own: D is strictly lower block-triangular (zero over one T_k).
ReturnDifferenceMap broken_at_each_tick(LiftedLoop& lifted, const SampledController& c,
                                        std::size_t k, std::vector<bool> ticking, SimTime span) {
  ticking[k] = true;
  const auto commands = static_cast<Eigen::Index>(c.command_count());
  const std::optional<Eigen::Index> pending = lifted.pending(k);
  std::vector<Eigen::Index> written;
  for (Eigen::Index i = 0; i < commands; ++i)
    written.push_back(pending ? *pending + i : lifted.hold(k, i));
  std::vector<Eigen::Index> moved = lifted.moved_states(ticking);
  std::erase_if(moved, [&](Eigen::Index m) {
    return std::find(written.begin(), written.end(), m) != written.end();
  });
  const Eigen::Index n = std::ssize(moved);
  Eigen::MatrixXd fed_back(commands, n);
  for (Eigen::Index i = 0; i < commands; ++i) fed_back.row(i) = lifted.fed_back(k, i)(moved);
  const auto ticks = static_cast<Eigen::Index>(span / c.period);
  const Eigen::Index channels = ticks * commands;
  // The state just before tick i: Phi s + Gamma u, s the state at the span's start and u the
  // channels.
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd Gamma = Eigen::MatrixXd::Zero(n, channels);
  Eigen::MatrixXd Y(channels, n), D(channels, channels);
  for (Eigen::Index i = 0; i < ticks; ++i) {
    Y.middleRows(i * commands, commands) = fed_back * Phi;
    D.middleRows(i * commands, commands) = fed_back * Gamma;
    const Eigen::MatrixXd after =
        lifted.across(c.offset + i * c.period, c.period, ticking, BrokenCommand{k, std::nullopt});
    const Eigen::MatrixXd A = after(moved, moved);
    Phi = A * Phi;
    Gamma = A * Gamma;
    Gamma.middleCols(i * commands, commands) += after(moved, written);
  }
  return ReturnDifferenceMap(std::move(Phi), std::move(Gamma), std::move(Y), std::move(D),
                             simtime_to_seconds(span));
}

// The least s over (0, pi/T]: 100 frequencies a decade over the five decades below pi/T,
// then a golden-section search in log w between the best one's neighbours.
std::pair<double, double> least_over_frequency(const ReturnDifferenceMap& map, double period_s) {
  constexpr int kPerDecade = 100, kDecades = 5;
  const double nyquist = std::numbers::pi / period_s;
  const auto w_at = [&](double i) { return nyquist * std::pow(10.0, i / kPerDecade - kDecades); };
  int best = 0;
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kPerDecade * kDecades; ++i) {
    const double s = map.least_singular_value(w_at(i));
    if (s < least) least = s, best = i;
  }
  double low = std::max(0.0, best - 1.0), high = std::min(1.0 * kPerDecade * kDecades, best + 1.0);
  // Each step keeps one of the two inner points and its value: one evaluation a step.
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  const auto at = [&](double i) { return map.least_singular_value(w_at(i)); };
  double a = high - ratio * (high - low), b = low + ratio * (high - low);
  double sa = at(a), sb = at(b);
  for (int iteration = 0; iteration < 60; ++iteration) {
    if (sa < sb) {
      high = b, b = a, sb = sa;
      a = high - ratio * (high - low), sa = at(a);
    } else {
      low = a, a = b, sa = sb;
      b = low + ratio * (high - low), sb = at(b);
    }
  }
  const double w = w_at((low + high) / 2.0), s = map.least_singular_value(w);
  return s < least ? std::pair{s, w} : std::pair{least, w_at(best)};
}

}  // namespace

double ReturnDifference::gain_margin_low_db() const {
  return -20.0 * std::log10(1.0 + *least_singular_value);
}

double ReturnDifference::gain_margin_high_db() const {
  const double s = *least_singular_value;
  return s >= 1.0 ? std::numeric_limits<double>::infinity() : -20.0 * std::log10(1.0 - s);
}

double ReturnDifference::phase_margin_deg() const {
  const double s = *least_singular_value;
  return s >= 2.0 ? 180.0 : 2.0 * std::asin(s / 2.0) * 180.0 / std::numbers::pi;
}

std::vector<ReturnDifference> return_differences(const LinearLoop& loop) {
  const std::vector<SampledController>& controllers = loop.controllers;
  std::vector<ReturnDifference> differences;
  std::optional<LiftedLoop> lifted;  // built for the first controller that has one
  const std::vector<bool> reaches = reaching_inputs(controllers);
  for (std::size_t k = 0; k < controllers.size(); ++k) {
    const SampledController& c = controllers[k];
    const LoopSides sides = sides_of(controllers, k, reaches);
    const std::string cannot = loop_refusal(controllers, k, sides);
    // A loop of one command has one only where it has no loop gain for repeating over
    // several of its periods alone.
    if (c.command_count() == 1 &&
        (!cannot.empty() || own_period_refusal(controllers, k, sides).empty()))
      continue;
    std::optional<SimTime> span;
    if (cannot.empty()) span = repeat_span(controllers, k, sides);
    ReturnDifference d{c.name, simtime_to_seconds(span.value_or(c.period)), std::nullopt, 0.0,
                       cannot};
    if (span) {
      if (!lifted) lifted.emplace(loop);
      d.ticks = static_cast<int>(*span / c.period);
      const ReturnDifferenceMap map = broken_at_each_tick(*lifted, c, k, sides.ticking, *span);
      std::tie(d.least_singular_value, d.at_rad_s) = least_over_frequency(map, d.period_s);
    } else if (cannot.empty()) {
      d.refusal = "the loops closed around " + controller_called(c) + " repeat over no span of " +
                  number_text(kMaxLiftedTicks) + " ticks of the shortest period or fewer";
    }
    differences.push_back(std::move(d));
  }
  return differences;
}

std::vector<CascadeLoopGain> cascade_loop_gains(const LinearLoop& loop) {
  const std::vector<SampledController>& controllers = loop.controllers;
  std::vector<CascadeLoopGain> loops;
  std::optional<LiftedLoop> lifted;  // built for the first loop that has a gain
  const std::vector<bool> reaches = reaching_inputs(controllers);
  for (std::size_t k = 0; k < controllers.size(); ++k) {
    const SampledController& c = controllers[k];
    const LoopSides sides = sides_of(controllers, k, reaches);
    std::string why = loop_refusal(controllers, k, sides);
    if (why.empty()) {
      why = own_period_refusal(controllers, k, sides);
      if (const std::optional<SimTime> span = repeat_span(controllers, k, sides);
          !why.empty() && span) {
        why += "; its return difference over " + number_text(simtime_to_seconds(*span)) +
               " s, broken at each of its ticks, follows";
      }
    }
    // One loop per command, broken there with the others closed (one, for an outer loop).
    for (std::size_t i = 0; i < c.command_count(); ++i) {
      CascadeLoopGain gain{c.name, simtime_to_seconds(c.period), std::nullopt, why,
                           c.command_count() > 1 ? c.drives[i] : std::string()};
      if (why.empty()) {
        if (!lifted) lifted.emplace(loop);
        const bool alone =
            c.command_count() == 1 && std::none_of(sides.ticking.begin(), sides.ticking.end(),
                                                   [](bool closed) { return closed; });
        TransferFunction plant =
            inner_closed_plant(*lifted, c, k, sides.ticking, static_cast<Eigen::Index>(i));
        if (c.state_gain) {
          gain.gain = LoopGain{std::move(plant), alone ? "K (zI - Ad)^-1 Bd" : "K P_inner(z)"};
        } else if (c.command_count() > 1) {  // the law's own states are in P_inner already
          gain.gain = LoopGain{std::move(plant), "C_obs(z) P_inner(z)"};
        } else if (c.law->error_feedback) {
          gain.gain = LoopGain{series(*c.law->error_feedback, plant),
                               alone ? "C(z) P_zoh(z)" : "C(z) P_inner(z)"};
        } else {  // an observer-based law, from y to -u: u = -C_obs(z) y
          gain.gain = LoopGain{series(*c.law->output_feedback, plant),
                               alone ? "C_obs(z) P_zoh(z)" : "C_obs(z) P_inner(z)"};
        }
      }
      loops.push_back(std::move(gain));
    }
  }
  return loops;
}

}  // namespace cosim
