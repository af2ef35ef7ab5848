#include "cosim/engine/discrete_plant_loop.hpp"

namespace cosim {

namespace {

// The Simulator owns the controllers of its tasks; this one stays with its owner (the
// scenario that designed it), so the task only forwards to it.
class BorrowedController final : public DiscreteController {
 public:
  explicit BorrowedController(DiscreteController& controller) : controller_(controller) {}
  std::size_t measurement_count() const override { return controller_.measurement_count(); }
  double update(double reference, std::span<const double> measurements) override {
    return controller_.update(reference, measurements);
  }
  nlohmann::json describe() const override { return controller_.describe(); }

 private:
  DiscreteController& controller_;
};

}  // namespace

std::unique_ptr<Simulator> discrete_plant_loop(DiscretePlant& plant, DiscreteController* controller,
                                               SignalPtr setpoint, double period_s,
                                               std::int64_t samples) {
  constexpr std::size_t kInput = 0, kOutput = 0;  // the discrete plant's only ones
  auto sim = std::make_unique<Simulator>(plant, period_s, samples);
  sim->set_reference(setpoint);
  sim->set_output(kOutput, nullptr);  // no sensor model: y_meas = y
  sim->set_command_input(kInput);
  if (controller == nullptr) {
    sim->add_input_signal(kInput, std::move(setpoint));
    return sim;
  }
  ControlTask task{PeriodicTask(seconds_to_simtime(period_s), 0),
                   0,
                   std::make_unique<BorrowedController>(*controller),
                   {Sampler(Sampler::Source::output, kOutput)},
                   kInput};
  sim->add_control_task(std::move(task));
  return sim;
}

}  // namespace cosim
