// Everything a program using cosim as a library needs to load a scenario, register its
// own component and controller types and run: the public headers of engine, models,
// controllers, assembly and analysis, and of core the errors, the parameter accessor and
// the version. The lti toolkit's headers come in through them; include cosim/lti/*.hpp for
// the rest of it. Link cosim::cosim (README.md, "Using cosim as a library").
//
// Not yet here: the type registries (core/registry.hpp, engine/component_registry.hpp,
// controllers/controller_registry.hpp, ...), which are being written on another branch and
// join this header when it is merged (controller_registry.hpp and
// assembly/controller_factory.hpp both define ControllerBuild until then).
#pragma once

// core: errors, parameters, version
#include "cosim/core/error.hpp"
#include "cosim/core/parameter_map.hpp"
#include "cosim/version.hpp"

// engine: signals, components and plants, ports, CVODE, the simulation loop, observers, metrics
#include "cosim/engine/atomic_file.hpp"
#include "cosim/engine/band_metrics.hpp"
#include "cosim/engine/component.hpp"
#include "cosim/engine/csv_trace_writer.hpp"
#include "cosim/engine/cvode_integrator.hpp"
#include "cosim/engine/discrete_controller.hpp"
#include "cosim/engine/discrete_loop.hpp"
#include "cosim/engine/discrete_plant.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/observer.hpp"
#include "cosim/engine/ode_system.hpp"
#include "cosim/engine/plant.hpp"
#include "cosim/engine/ports.hpp"
#include "cosim/engine/signal.hpp"
#include "cosim/engine/sim_time.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/engine/step_metrics.hpp"
#include "cosim/engine/tracking_metrics.hpp"

// models: plant components
#include "cosim/models/antenna_plant.hpp"
#include "cosim/models/converter.hpp"
#include "cosim/models/dc_motor.hpp"
#include "cosim/models/lti_component.hpp"
#include "cosim/models/rotor.hpp"
#include "cosim/models/sensor.hpp"

// controllers: discrete controllers and their design
#include "cosim/controllers/loop_poles.hpp"
#include "cosim/controllers/pid_controller.hpp"
#include "cosim/controllers/plant_model.hpp"
#include "cosim/controllers/state_feedback.hpp"
#include "cosim/controllers/state_feedback_design.hpp"
#include "cosim/controllers/transfer_function_controller.hpp"

// assembly: scenario files into a runnable simulation
#include "cosim/assembly/component_factory.hpp"
#include "cosim/assembly/continuous_controller.hpp"
#include "cosim/assembly/controller_factory.hpp"
#include "cosim/assembly/discrete_plant_spec.hpp"
#include "cosim/assembly/discrete_scenario.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_overrides.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/assembly/signal_parser.hpp"

// analysis: loop gain, operating point, frequency-domain specs
#include "cosim/analysis/frequency_specs.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/analysis/operating_point.hpp"
