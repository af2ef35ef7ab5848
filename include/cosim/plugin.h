/* The C entry point of a cosim plugin: a controller or a plant component compiled as a
 * shared library and loaded at run time by a scenario entry
 *   controller: {type: plugin, period: 0.1, library: libmy.so, symbol: my_pi, Kp: 2}
 *   plant.components.NAME: {type: plugin, library: libmy.so, symbol: my_lag, tau: 0.5}
 * Only C types of fixed size and function pointers cross it, so a plugin built by another
 * compiler, another compiler version or in another language (C, C++, Rust, ...) loads.
 * Valid C99 and C++. docs/plugins.md has the rules in full and a worked example;
 * cosim/plugin_adapter.hpp writes this entry point for a C++ class.
 *
 * Lifetime of one instance:
 *   1. The host calls the entry point `symbol` with the ABI version it speaks, the
 *      instance's parameters and a zero-filled struct; the plugin fills the struct.
 *   2. The host calls update (controller) or outputs/derivatives (component) many times,
 *      always from one thread at a time for one instance. Other instances of the same
 *      plugin may run on other threads at the same time (`cosim compare` runs variants in
 *      parallel), so a plugin keeps its state in its instance, not in globals.
 *   3. The host calls destroy once, and nothing of the instance after that.
 *
 * Errors: every function returns COSIM_PLUGIN_OK or COSIM_PLUGIN_FAILED. On failure it
 * writes a one-line, NUL-terminated UTF-8 message (truncated to fit) into `error`, a
 * buffer of `error_size` bytes that the host owns and allocates. A C++ plugin must not
 * let an exception leave any of these functions. */
#ifndef COSIM_PLUGIN_H
#define COSIM_PLUGIN_H

#include <stdint.h>

/* The version of this header's structs and functions. Versioning rule: any change of a
 * struct's layout or of a function's meaning gives a new version; the host admits a
 * plugin only when the version the plugin was built with equals its own. */
#define COSIM_PLUGIN_ABI_VERSION 2  /* 2: a controller gives command_count commands */

#define COSIM_PLUGIN_OK 0
#define COSIM_PLUGIN_FAILED 1

/* Makes the entry point visible when the plugin is built with -fvisibility=hidden. */
#if defined(_WIN32)
#define COSIM_PLUGIN_EXPORT __declspec(dllexport)
#else
#define COSIM_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* A discrete controller: at each tick of its period it reads the set-point and its
 * measurements and writes its commands, one per plant input it drives, each held by a
 * zero-order hold until the next tick. */
typedef struct cosim_plugin_controller {
  /* COSIM_PLUGIN_ABI_VERSION as the plugin was built. The first field in every version:
   * the host reads it before anything else, even when the entry point failed. */
  uint32_t abi_version;
  /* How many measurements update reads, in the order the scenario lists them. */
  uint32_t measurement_count;
  /* How many commands update writes: one per plant input the scenario's `command` (one)
   * or `commands` (a list) names, in its order; the host refuses a count that differs.
   * 0, as the struct comes zero-filled, counts as 1. */
  uint32_t command_count;
  /* The plugin's own state, allocated and owned by the plugin; passed back to every
   * call. May be NULL when the plugin keeps none. */
  void* instance;
  /* One tick: `reference` the set-point r, `measurements` the `count` values sampled at
   * this tick (host-owned, valid during the call; count == measurement_count). Writes
   * the commands, each in the units of the plant input it drives, into commands[0] to
   * commands[command_count - 1] (host-owned). Required. */
  int32_t (*update)(void* instance, double reference, const double* measurements, uint32_t count,
                    double* commands, char* error, uint32_t error_size);
  /* Frees the instance. Required. */
  void (*destroy)(void* instance);
} cosim_plugin_controller;

/* A continuous plant component, dx/dt = f(t, x, u), y = g(t, x, u), that cosim
 * integrates: its states are a slice of the plant's state vector, so the plugin keeps no
 * state of its own between calls. outputs and derivatives run inside the integrator,
 * many times per step: they should allocate nothing. */
typedef struct cosim_plugin_component {
  uint32_t abi_version; /* as in cosim_plugin_controller: first, read first */
  uint32_t state_count;
  uint32_t input_count;
  uint32_t output_count;
  /* Local names (without the component's name: "u", not "converter.u"), state_count,
   * input_count and output_count of them: non-empty, unique within their kind, UTF-8,
   * NUL-terminated. Owned by the plugin; the host copies them when the entry point
   * returns, so they need to live only until then. NULL when the count is 0. */
  const char* const* state_names;
  const char* const* input_names;
  const char* const* output_names;
  /* Nonzero when outputs reads u (the plant orders evaluation by it and refuses
   * algebraic loops); 0 when y depends on x only. */
  int32_t direct_feedthrough;
  void* instance; /* as in cosim_plugin_controller */
  /* y = g(t, x, u): t in s; x (state_count), u (input_count) and y (output_count) are
   * host-owned arrays valid during the call. Required. */
  int32_t (*outputs)(void* instance, double t_s, const double* x, const double* u, double* y,
                     char* error, uint32_t error_size);
  /* dxdt = f(t, x, u), dxdt of state_count entries. Required when state_count > 0. */
  int32_t (*derivatives)(void* instance, double t_s, const double* x, const double* u, double* dxdt,
                         char* error, uint32_t error_size);
  /* The exact linear model dx/dt = A x + B u, y = C x + D u of a linear time-invariant
   * component, for the loop's analysis and the controller designs. The host takes it as
   * exact at every x, u and t: it may advance the plant by the model's matrix exponential
   * instead of integrating (solver.method auto) and gives CVODE its Jacobian. So a
   * nonlinear or time-varying component must leave it NULL. A (state x state),
   * B (state x input), C (output x state), D (output x input) are host-owned,
   * zero-filled, row-major arrays. Called when the scenario is built, not during the run.
   * Optional: NULL, and the host differentiates outputs and derivatives numerically at
   * x = 0, u = 0, t = 0, notes that the plant is not known to be linear, and integrates
   * the equations. */
  int32_t (*linearization)(void* instance, double* A, double* B, double* C, double* D, char* error,
                           uint32_t error_size);
  void (*destroy)(void* instance); /* frees the instance. Required. */
} cosim_plugin_component;

/* The entry points, found by the scenario's `symbol`. Both get:
 *   host_abi_version  COSIM_PLUGIN_ABI_VERSION of the host. A plugin built for another
 *                     version writes its own version into abi_version, writes nothing
 *                     else into the struct and fails.
 *   parameters_json   the scenario's mapping of this instance as JSON text (UTF-8,
 *                     NUL-terminated, host-owned, valid during the call), without the
 *                     keys cosim reads itself (type, library, symbol; for a controller
 *                     also name, period, offset, delay, execution, jitter, hold,
 *                     reference, feedback, command, commands and states). Values that read
 *                     as finite numbers are JSON numbers, other scalars JSON strings,
 *                     lists arrays, mappings objects. The plugin refuses keys it does
 *                     not know by failing: cosim cannot check them for it.
 *   error, error_size as above.
 * On success the plugin has filled the struct and returns COSIM_PLUGIN_OK; the host calls
 * destroy later. On failure it has freed what it allocated; the host never calls destroy. */
typedef int32_t (*cosim_plugin_create_controller)(uint32_t host_abi_version,
                                                  const char* parameters_json,
                                                  double period_s /* T, s, > 0 */,
                                                  cosim_plugin_controller* controller, char* error,
                                                  uint32_t error_size);
typedef int32_t (*cosim_plugin_create_component)(uint32_t host_abi_version,
                                                 const char* parameters_json,
                                                 cosim_plugin_component* component, char* error,
                                                 uint32_t error_size);

#ifdef __cplusplus
}
#endif

#endif /* COSIM_PLUGIN_H */
