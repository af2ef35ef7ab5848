// Everything a program using cosim as a library needs to load a scenario, register its
// own component and controller types and run: the public headers of engine, models,
// controllers, assembly and analysis, and of core the errors, the parameters, the registry
// and the version. The lti toolkit's headers come in through them; include cosim/lti/*.hpp
// for the rest of it. Link cosim::cosim (docs/library.md).
#pragma once

// core: errors, scenario parameters, registries by name, version
#include "cosim/core/error.hpp"
#include "cosim/core/parameter_map.hpp"
#include "cosim/core/parameter_matrix.hpp"
#include "cosim/core/parameter_node.hpp"
#include "cosim/core/registry.hpp"
#include "cosim/version.hpp"

// engine: signals, components and plants, ports, CVODE, the simulation loop, observers, metrics
#include "cosim/engine/atomic_file.hpp"
#include "cosim/engine/band_metrics.hpp"
#include "cosim/engine/component.hpp"
#include "cosim/engine/component_registry.hpp"
#include "cosim/engine/csv_trace_writer.hpp"
#include "cosim/engine/cvode_integrator.hpp"
#include "cosim/engine/discrete_controller.hpp"
#include "cosim/engine/discrete_plant.hpp"
#include "cosim/engine/discrete_plant_task.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/observer.hpp"
#include "cosim/engine/ode_system.hpp"
#include "cosim/engine/plant.hpp"
#include "cosim/engine/ports.hpp"
#include "cosim/engine/signal.hpp"
#include "cosim/engine/signal_samples.hpp"
#include "cosim/engine/sim_time.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/engine/step_metrics.hpp"
#include "cosim/engine/tracking_metrics.hpp"

// models: the built-in plant components
#include "cosim/models/antenna_plant.hpp"
#include "cosim/models/builtin_components.hpp"
#include "cosim/models/converter.hpp"
#include "cosim/models/dc_motor.hpp"
#include "cosim/models/linear_components.hpp"
#include "cosim/models/lti_component.hpp"
#include "cosim/models/rotor.hpp"
#include "cosim/models/sensor.hpp"

// controllers: the built-in controllers, their registry and design methods
#include "cosim/controllers/builtin_controllers.hpp"
#include "cosim/controllers/continuous_controller.hpp"
#include "cosim/controllers/controller_registry.hpp"
#include "cosim/controllers/deadbeat_controller.hpp"
#include "cosim/controllers/discretize_key.hpp"
#include "cosim/controllers/pid_controller.hpp"
#include "cosim/controllers/state_feedback.hpp"
#include "cosim/controllers/transfer_function_controller.hpp"

// assembly: scenario files to a runnable simulation, through the registries
#include "cosim/assembly/component_factory.hpp"
#include "cosim/assembly/controller_factory.hpp"
#include "cosim/assembly/discrete_plant_spec.hpp"
#include "cosim/assembly/discrete_scenario.hpp"
#include "cosim/assembly/plant_model.hpp"
#include "cosim/assembly/registries.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_overrides.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/assembly/signal_parser.hpp"

// analysis: the loop's linear analysis, run metrics and spec verdicts, the comparison
#include "cosim/analysis/comparison.hpp"
#include "cosim/analysis/discrete_analysis.hpp"
#include "cosim/analysis/frequency_specs.hpp"
#include "cosim/analysis/loop_analysis.hpp"
#include "cosim/analysis/loop_bode.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/operating_point.hpp"
#include "cosim/analysis/run_metrics.hpp"
