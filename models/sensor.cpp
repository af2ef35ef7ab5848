#include "cosim/models/sensor.hpp"

#include <cmath>
#include <numbers>

#include "cosim/core/counter_random.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

Sensor::Sensor(SensorParameters p)
    : p_(std::move(p)), generator_(p_.noise_seed), gaussian_(0.0, 1.0) {
  if (!(p_.noise_std >= 0.0)) throw InputError("sensor: noise std must be >= 0");
  if (!(p_.quantization_step >= 0.0)) throw InputError("sensor: quantization step must be >= 0");
}

LinearBlock anti_aliasing_filter(double cutoff_hz) {
  if (!(cutoff_hz > 0.0) || !std::isfinite(cutoff_hz)) {
    throw InputError("sensor: the anti-aliasing cutoff must be > 0 Hz");
  }
  const double wc = 2.0 * std::numbers::pi * cutoff_hz;
  return {Eigen::MatrixXd::Constant(1, 1, -wc), Eigen::MatrixXd::Constant(1, 1, wc),
          Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)};
}

std::unique_ptr<Measurement> Sensor::path_for_task(std::size_t task) const {
  SensorParameters p = p_;
  if (task > 0) p.noise_seed = counter_bits(p_.noise_seed, task, "sensor path");
  return std::make_unique<Sensor>(std::move(p));
}

double Sensor::measure(double t_s, double true_value) {
  double measured = true_value;
  if (p_.noise_signal) measured += p_.noise_signal->value(t_s);
  if (p_.noise_std > 0.0) measured += p_.noise_std * gaussian_(generator_);
  if (p_.quantization_step > 0.0) {
    measured = p_.quantization_step * std::round(measured / p_.quantization_step);
  }
  return measured;
}

}  // namespace cosim
