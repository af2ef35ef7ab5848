#include "cosim/lti/state_space_response.hpp"

#include <string>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

using Complex = std::complex<double>;

// Below this reciprocal condition number the eigenvectors are numerically dependent (a
// defective A, or one so close that the modal coefficients would be noise times 1/rcond).
constexpr double kDiagonalizableRcond = 1e-8;

void require_discrete_siso_output(const StateSpace& ss, const Eigen::VectorXd& x0,
                                  Eigen::Index output) {
  validate(ss);
  if (!ss.is_discrete()) {
    throw InputError("state-space response: the model is continuous; this needs a discrete one");
  }
  if (x0.size() != ss.states()) {
    throw InputError("state-space response: x0 has " + std::to_string(x0.size()) +
                     " entries but the model has " + std::to_string(ss.states()) + " states");
  }
  if (output < 0 || output >= ss.outputs()) {
    throw InputError("state-space response: output " + std::to_string(output) +
                     " out of range (the model has " + std::to_string(ss.outputs()) + ")");
  }
}

// Modes of equal eigenvalues (a diagonalizable repeated eigenvalue) merged into one.
void add_mode(std::vector<Mode>& modes, Complex coefficient, Complex pole) {
  for (Mode& mode : modes) {
    if (is_same_pole(mode.pole, pole)) {
      mode.coefficient += coefficient;
      return;
    }
  }
  modes.push_back(Mode{coefficient, pole, 0, ModeOrigin::system});
}

}  // namespace

ModalResponse free_response(const StateSpace& ss, const Eigen::VectorXd& x0, Eigen::Index output) {
  require_discrete_siso_output(ss, x0, output);
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(ss.A);
  const Eigen::MatrixXcd& V = eigen.eigenvectors();
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXcd>(V).singularValues();
  if (ss.states() > 0 && sigma[sigma.size() - 1] > kDiagonalizableRcond * sigma[0]) {
    const Eigen::VectorXcd weights = V.partialPivLu().solve(x0.cast<Complex>());
    const Eigen::RowVectorXcd observed = ss.C.row(output).cast<Complex>() * V;
    std::vector<Mode> modes;
    double impulse = 0.0;
    for (Eigen::Index i = 0; i < ss.states(); ++i) {
      Complex lambda = eigen.eigenvalues()[i];
      const Complex c = observed[i] * weights[i];
      if (lambda == 0.0) {
        impulse += c.real();  // 0^k: only k = 0
      } else {
        add_mode(modes, lambda.imag() == 0.0 ? Complex(c.real()) : c, lambda);
      }
    }
    std::vector<DelayedImpulse> impulses;
    if (impulse != 0.0) impulses.push_back({impulse, 0});
    return make_modal_response(std::move(modes), std::move(impulses));
  }
  // Defective A: Y(z)/z = C (zI - A)^-1 x0, the transfer function with B := x0 and D := 0.
  const StateSpace through_x0{ss.A, x0, ss.C.row(output), Eigen::MatrixXd::Zero(1, 1), ss.period_s};
  const TransferFunction y_over_z = to_transfer_function(through_x0);
  const Roots system_poles = poles(ss);
  return inverse_z_transform(residue(y_over_z.num, system_poles, 1.0), system_poles, {});
}

ModalResponse forced_response(const StateSpace& ss, const DiscreteInput& input,
                              Eigen::Index output) {
  require_discrete_siso_output(ss, Eigen::VectorXd::Zero(ss.A.rows()), output);
  return forced_response(to_transfer_function(ss, 0, output), input);
}

StateTrajectory simulate(const StateSpace& ss, const Eigen::VectorXd& x0,
                         const std::vector<double>& u, Eigen::Index output) {
  require_discrete_siso_output(ss, x0, output);
  StateTrajectory trajectory{{x0}, {}};
  for (const double uk : u) {
    const Eigen::VectorXd& x = trajectory.states.back();
    trajectory.outputs.push_back(ss.C.row(output).dot(x) + ss.D(output, 0) * uk);
    trajectory.states.push_back(ss.A * x + ss.B.col(0) * uk);
  }
  return trajectory;
}

}  // namespace cosim
