// Smoke test of the installed package (scripts/check_install.sh): the seed antenna plant
// driven by the engine directly, 1 V on the converter for 1 s without a controller; then,
// given a scenario file with an `ode` component, that scenario built, which loads the
// expression module, and the module's path printed ("expression module: PATH"). Exits
// non-zero when the run fails, a state is not finite or the scenario cannot be built.
#include <link.h>

#include <cmath>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cosim/cosim.hpp"

namespace {

// The path of the loaded libcosim_expr.so, "" when it is not loaded.
std::string expression_module_path() {
  std::string path;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* found) {
        const std::string name = info->dlpi_name;
        if (name.find("libcosim_expr.so") == std::string::npos) return 0;
        *static_cast<std::string*>(found) = name;
        return 1;
      },
      &path);
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  if (std::strcmp(cosim::kVersion, COSIM_PACKAGE_VERSION) != 0) {
    std::cerr << "install_consumer: cosim/version.hpp says " << cosim::kVersion << ", the package "
              << COSIM_PACKAGE_VERSION << "\n";
    return 1;
  }
  try {
    cosim::Plant plant;
    cosim::assemble_antenna_plant(plant);
    cosim::SimulationOptions options;
    options.duration = cosim::seconds_to_simtime(1.0);
    options.log_period = cosim::seconds_to_simtime(0.01);
    cosim::Simulator simulator(plant, std::vector<double>(plant.state_count(), 0.0), options);
    simulator.add_input_signal(plant.find_input("v").value(), cosim::step_signal(1.0, 0.0));
    simulator.set_output(plant.find_output("rotor.theta").value(), nullptr);
    cosim::MemoryLog log;
    simulator.add_observer(log);
    const cosim::RunStats stats = simulator.run();

    bool ok = !log.t_s.empty() && log.t_s.back() == 1.0 && stats.integrator.steps > 0 &&
              plant.state_count() > 0 && log.states.size() == plant.state_count();
    for (std::size_t i = 0; i < log.states.size(); ++i) {
      const double x = log.states[i].empty() ? NAN : log.states[i].back();
      std::cout << log.state_names[i] << "(1 s) = " << x << "\n";
      ok = ok && std::isfinite(x);
    }
    // The step turns the antenna: theta(1 s) > 0.
    ok = ok && std::isfinite(log.y.back()) && log.y.back() > 0.0;
    std::cout << "cosim " << cosim::kVersion << ": " << stats.integrator.steps
              << " integrator steps, " << (ok ? "ok" : "FAILED") << "\n";
    if (argc > 1) {
      const cosim::ScenarioRun built(cosim::load_scenario(argv[1]));
      std::cout << "built " << argv[1] << "\nexpression module: " << expression_module_path()
                << "\n";
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "install_consumer: " << e.what() << "\n";
    return 1;
  }
}
