// The entry point of a plugin as a scenario entry names it (keys `library` and `symbol`),
// and the checks that controller and component plugins share: the library found and
// opened once per process, the symbol found, the struct the plugin filled admitted only at
// this host's ABI version (include/cosim/plugin.h, docs/plugins.md).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "cosim/core/parameter_map.hpp"

namespace cosim {

struct PluginEntry {
  std::string library;  // the file opened, absolute
  std::string symbol;
  void* address = nullptr;  // the entry point; cast to its cosim_plugin_create_* type
  // "plugin 'my_pi' in '/abs/libmy.so'", for messages.
  std::string label() const;
};

// Reads `library` (relative to the scenario file's folder unless absolute) and `symbol`
// from p, opens the library (RTLD_NOW | RTLD_LOCAL; once per process, safe on several
// threads: libraries stay loaded until the process ends) and finds the symbol. Throws
// InputError at the key for a missing file (naming the path tried), a library that does
// not load, a missing symbol.
PluginEntry find_plugin_entry(ParameterMap& p);

// The message a plugin wrote into `error`, which it may have left empty or unterminated.
std::string plugin_message(std::span<const char> error);

// After the entry point returned: refuses a struct filled for another ABI version (read
// before anything else of the struct), then a failed create with the plugin's message.
// Throws InputError at the scenario entry.
void check_plugin_created(ParameterMap& p, const PluginEntry& entry, std::uint32_t abi_version,
                          std::int32_t status, std::span<const char> error);

}  // namespace cosim
