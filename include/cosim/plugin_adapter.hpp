// For plugin authors: turns a C++ class into the C entry point of cosim/plugin.h, so that a
// plugin is a class and one macro line. Header-only, C++17, nothing of cosim to link.
//
//   class MyPi {  // a controller
//    public:
//     MyPi(const std::string& parameters_json, double period_s);
//     std::uint32_t measurement_count() const;
//     double update(double reference, const double* measurements, std::uint32_t count);
//   };
//   COSIM_PLUGIN_CONTROLLER(my_pi, MyPi)
//
//   class MyTwoHeaters {  // a controller with several commands (the scenario's commands:)
//    public:
//     MyTwoHeaters(const std::string& parameters_json, double period_s);
//     std::uint32_t measurement_count() const;
//     std::uint32_t command_count() const;  // its presence selects this update
//     void update(double reference, const double* measurements, std::uint32_t count,
//                 double* commands);        // writes command_count() of them
//   };
//
//   class MyLag {  // a plant component
//    public:
//     explicit MyLag(const std::string& parameters_json);
//     std::vector<std::string> state_names() const;  // and input_names, output_names
//     bool direct_feedthrough() const;
//     void outputs(double t_s, const double* x, const double* u, double* y) const;
//     void derivatives(double t_s, const double* x, const double* u, double* dxdt) const;
//     // Optional, only for a linear time-invariant component: its exact linear model,
//     // row-major (plugin.h: linearization).
//     void linearization(double* A, double* B, double* C, double* D) const;
//   };
//   COSIM_PLUGIN_COMPONENT(my_lag, MyLag)
//
// Every call into the class runs inside a try block: an exception becomes
// COSIM_PLUGIN_FAILED with its what() in the error buffer, which cosim reports, so no
// exception ever unwinds through C (where it would abort the host or worse).
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cosim/plugin.h"

namespace cosim::plugin {

namespace detail {

inline void write_error(char* error, std::uint32_t error_size, const char* message) noexcept {
  if (error == nullptr || error_size == 0) return;
  std::size_t length = std::strlen(message);
  if (length >= error_size) length = error_size - 1;
  std::memcpy(error, message, length);
  error[length] = '\0';
}

// Runs `body`, turning any exception into a failure with its message.
template <typename Body>
std::int32_t guarded(char* error, std::uint32_t error_size, Body&& body) noexcept {
  try {
    body();
    return COSIM_PLUGIN_OK;
  } catch (const std::exception& e) {
    write_error(error, error_size, e.what());
  } catch (...) {
    write_error(error, error_size, "an exception not derived from std::exception");
  }
  return COSIM_PLUGIN_FAILED;
}

// Writes the version this plugin was built for, and fails for a host of another version
// before anything else of the struct is written (its layout may differ there).
inline bool admits_host(std::uint32_t host_abi_version, std::uint32_t& abi_version, char* error,
                        std::uint32_t error_size) noexcept {
  abi_version = COSIM_PLUGIN_ABI_VERSION;
  if (host_abi_version == COSIM_PLUGIN_ABI_VERSION) return true;
  char message[128];
  std::snprintf(
      message, sizeof message, "built for plugin ABI version %u, the host speaks version %u",
      static_cast<unsigned>(COSIM_PLUGIN_ABI_VERSION), static_cast<unsigned>(host_abi_version));
  write_error(error, error_size, message);
  return false;
}

template <typename T>
void destroy(void* instance) noexcept {
  delete static_cast<T*>(instance);
}

template <typename T, typename = void>
struct has_command_count : std::false_type {};
template <typename T>
struct has_command_count<T, std::void_t<decltype(std::declval<const T&>().command_count())>>
    : std::true_type {};

template <typename T>
std::int32_t update(void* instance, double reference, const double* measurements,
                    std::uint32_t count, double* commands, char* error,
                    std::uint32_t error_size) noexcept {
  return guarded(error, error_size, [&] {
    T& controller = *static_cast<T*>(instance);
    if constexpr (has_command_count<T>::value) {
      controller.update(reference, measurements, count, commands);
    } else {
      commands[0] = controller.update(reference, measurements, count);
    }
  });
}

// A component with the names it hands out: plugin.h asks for arrays of C strings.
template <typename T>
struct ComponentInstance {
  explicit ComponentInstance(const std::string& parameters_json)
      : model(parameters_json),
        names{model.state_names(), model.input_names(), model.output_names()} {
    for (int kind = 0; kind < 3; ++kind) {
      for (const std::string& name : names[kind]) pointers[kind].push_back(name.c_str());
    }
  }
  T model;
  std::vector<std::string> names[3];     // states, inputs, outputs
  std::vector<const char*> pointers[3];  // into names
};

template <typename T>
std::int32_t outputs(void* instance, double t_s, const double* x, const double* u, double* y,
                     char* error, std::uint32_t error_size) noexcept {
  return guarded(error, error_size, [&] {
    static_cast<const ComponentInstance<T>*>(instance)->model.outputs(t_s, x, u, y);
  });
}

template <typename T>
std::int32_t derivatives(void* instance, double t_s, const double* x, const double* u, double* dxdt,
                         char* error, std::uint32_t error_size) noexcept {
  return guarded(error, error_size, [&] {
    static_cast<const ComponentInstance<T>*>(instance)->model.derivatives(t_s, x, u, dxdt);
  });
}

template <typename T>
std::int32_t linearization(void* instance, double* A, double* B, double* C, double* D, char* error,
                           std::uint32_t error_size) noexcept {
  return guarded(error, error_size, [&] {
    static_cast<const ComponentInstance<T>*>(instance)->model.linearization(A, B, C, D);
  });
}

template <typename T, typename = void>
struct has_linearization : std::false_type {};
template <typename T>
struct has_linearization<T, std::void_t<decltype(std::declval<const T&>().linearization(
                                std::declval<double*>(), std::declval<double*>(),
                                std::declval<double*>(), std::declval<double*>()))>>
    : std::true_type {};

inline std::uint32_t count_of(const std::vector<const char*>& names) {
  return static_cast<std::uint32_t>(names.size());
}

inline const char* const* array_of(const std::vector<const char*>& names) {
  return names.empty() ? nullptr : names.data();
}

}  // namespace detail

// The body of a controller entry point for class T.
template <typename T>
std::int32_t create_controller(std::uint32_t host_abi_version, const char* parameters_json,
                               double period_s, cosim_plugin_controller* controller, char* error,
                               std::uint32_t error_size) noexcept {
  if (!detail::admits_host(host_abi_version, controller->abi_version, error, error_size)) {
    return COSIM_PLUGIN_FAILED;
  }
  return detail::guarded(error, error_size, [&] {
    auto instance = std::make_unique<T>(std::string(parameters_json), period_s);
    controller->measurement_count = static_cast<std::uint32_t>(instance->measurement_count());
    if constexpr (detail::has_command_count<T>::value) {
      controller->command_count = static_cast<std::uint32_t>(instance->command_count());
    } else {
      controller->command_count = 1;
    }
    controller->update = &detail::update<T>;
    controller->destroy = &detail::destroy<T>;
    controller->instance = instance.release();
  });
}

// The body of a component entry point for class T.
template <typename T>
std::int32_t create_component(std::uint32_t host_abi_version, const char* parameters_json,
                              cosim_plugin_component* component, char* error,
                              std::uint32_t error_size) noexcept {
  if (!detail::admits_host(host_abi_version, component->abi_version, error, error_size)) {
    return COSIM_PLUGIN_FAILED;
  }
  return detail::guarded(error, error_size, [&] {
    using Instance = detail::ComponentInstance<T>;
    auto instance = std::make_unique<Instance>(std::string(parameters_json));
    component->state_count = detail::count_of(instance->pointers[0]);
    component->input_count = detail::count_of(instance->pointers[1]);
    component->output_count = detail::count_of(instance->pointers[2]);
    component->state_names = detail::array_of(instance->pointers[0]);
    component->input_names = detail::array_of(instance->pointers[1]);
    component->output_names = detail::array_of(instance->pointers[2]);
    component->direct_feedthrough = instance->model.direct_feedthrough() ? 1 : 0;
    component->outputs = &detail::outputs<T>;
    component->derivatives = &detail::derivatives<T>;
    if constexpr (detail::has_linearization<T>::value) {
      component->linearization = &detail::linearization<T>;
    }
    component->destroy = &detail::destroy<Instance>;
    component->instance = instance.release();
  });
}

}  // namespace cosim::plugin

// The exported entry point `symbol` (the scenario's `symbol:`) for a controller class.
#define COSIM_PLUGIN_CONTROLLER(symbol, Class)                                                    \
  extern "C" COSIM_PLUGIN_EXPORT std::int32_t symbol(                                             \
      std::uint32_t host_abi_version, const char* parameters_json, double period_s,               \
      cosim_plugin_controller* controller, char* error, std::uint32_t error_size) noexcept {      \
    return ::cosim::plugin::create_controller<Class>(host_abi_version, parameters_json, period_s, \
                                                     controller, error, error_size);              \
  }                                                                                               \
  static_assert(std::is_convertible_v<decltype(&symbol), cosim_plugin_create_controller>,         \
                "the entry point matches cosim/plugin.h")

// The exported entry point `symbol` for a plant component class.
#define COSIM_PLUGIN_COMPONENT(symbol, Class)                                                     \
  extern "C" COSIM_PLUGIN_EXPORT std::int32_t symbol(                                             \
      std::uint32_t host_abi_version, const char* parameters_json,                                \
      cosim_plugin_component* component, char* error, std::uint32_t error_size) noexcept {        \
    return ::cosim::plugin::create_component<Class>(host_abi_version, parameters_json, component, \
                                                    error, error_size);                           \
  }                                                                                               \
  static_assert(std::is_convertible_v<decltype(&symbol), cosim_plugin_create_component>,          \
                "the entry point matches cosim/plugin.h")
