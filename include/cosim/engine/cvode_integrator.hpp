// CVODE (SUNDIALS 6) behind an RAII wrapper: BDF with the dense direct solver, or
// Adams-Moulton with functional iteration for non-stiff plants. The stop time is set
// before every advance, so the solver never steps past an event; reinitialize() is
// called by the simulator only when an input jumped. Times in between (log points) are
// served from CVODE's own interpolating polynomial (CVodeGetDky) and never stop it, so
// the path from event to event does not depend on them. Every SUNDIALS call is checked and
// a failure throws SimulationError naming the call, the time and CVODE's flag.
#pragma once

#include <memory>
#include <span>

#include "cosim/engine/plant_stepper.hpp"

namespace cosim {

struct IntegratorOptions {
  // What advances the plant: the exact path where it applies (Simulator::stepper_choice),
  // else CVODE; or always CVODE; or the exact path, refused where it does not apply.
  enum class Solver { automatic, cvode, exact };
  Solver solver = Solver::automatic;
  enum class Method { bdf, adams };  // CVODE's linear multistep method
  Method method = Method::bdf;
  double rtol = 1e-8;
  double atol = 1e-10;
  double max_step_s = 0.0;              // 0: no limit
  long max_steps_per_advance = 100000;  // between two log points or events
};

class CvodeIntegrator final : public PlantStepper {
 public:
  // Throws InputError for bad options, SimulationError when SUNDIALS refuses them.
  CvodeIntegrator(OdeSystem& system, const IntegratorOptions& options, double t0_s,
                  std::span<const double> x0);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Integrates to exactly t_stop_s (> time()), one internal step at a time; after each
  // step, every time output asks for that the step covered gets the state there. output's
  // times must lie before t_stop_s. More than max_steps_per_advance steps without reaching
  // one of those times or t_stop_s is a failure. With crossing functions, it stops early
  // where one crosses zero (CVODE's root finding): time() and state() are then there, and
  // crossed() says which; the caller reinitializes before advancing on.
  Advance advance_to(double t_stop_s, DenseOutput* output = nullptr) override;
  std::span<const int> crossed() const override;
  // Restarts the solver's history at the current time and state: the right-hand side
  // jumped there (a held input changed), so the old step history is no longer valid.
  void reinitialize() override;
  // The same from state x: the state itself jumped (an impulse input).
  void reinitialize(std::span<const double> x) override;

  double time() const override { return t_s_; }
  std::span<const double> state() const override;
  IntegratorStats stats() const override;

 private:
  struct Sundials;  // the SUNDIALS objects and their deleters
  std::unique_ptr<Sundials> s_;
  double t_s_;
  IntegratorStats before_reinit_;  // CVodeReInit zeroes CVODE's own counters
};

}  // namespace cosim
