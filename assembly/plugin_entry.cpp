#include "assembly/plugin_entry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>

#include "cosim/core/error.hpp"
#include "cosim/plugin.h"

namespace cosim {

namespace {

namespace fs = std::filesystem;

// One handle per library file for the whole process. A library is never closed: an
// instance built from it may live anywhere (a variant of `cosim compare` still running on
// another thread), and unloading code that is still called is a crash, not an error.
class LoadedLibraries {
 public:
  // The handle of `file` (canonical); throws Error with dlerror()'s text when it does not load.
  void* open(const std::string& file) {
    const std::lock_guard lock(mutex_);
    if (const auto it = handles_.find(file); it != handles_.end()) return it->second;
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) throw Error(dlerror());
    handles_.emplace(file, handle);
    return handle;
  }

  // The address of `symbol` in an opened library, or nullptr.
  void* find(void* handle, const std::string& symbol) {
    const std::lock_guard lock(mutex_);  // dlerror()'s state is shared with open()
    dlerror();
    void* address = dlsym(handle, symbol.c_str());
    return dlerror() == nullptr ? address : nullptr;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, void*> handles_;
};

LoadedLibraries& loaded_libraries() {
  static LoadedLibraries libraries;
  return libraries;
}

}  // namespace

std::string PluginEntry::label() const { return "plugin '" + symbol + "' in '" + library + "'"; }

PluginEntry find_plugin_entry(ParameterMap& p) {
  const fs::path written = p.string("library");
  const fs::path folder = fs::absolute(fs::path(p.file())).parent_path();
  const fs::path tried = written.is_absolute() ? written : (folder / written).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(tried, ec)) {
    p.fail("library", "no such file '" + tried.string() +
                          "' (a relative path is read from the scenario's folder)");
  }
  PluginEntry entry{fs::canonical(tried).string(), p.string("symbol")};
  void* handle = nullptr;
  try {
    handle = loaded_libraries().open(entry.library);
  } catch (const Error& e) {
    p.fail("library", "cannot load '" + entry.library + "': " + e.what());
  }
  entry.address = loaded_libraries().find(handle, entry.symbol);
  if (entry.address == nullptr) {
    p.fail("symbol", "no symbol '" + entry.symbol + "' in '" + entry.library +
                         "' (an entry point is declared extern \"C\"; docs/plugins.md)");
  }
  return entry;
}

std::string plugin_message(std::span<const char> error) {
  const auto end = std::find(error.begin(), error.end(), '\0');
  std::string message(error.begin(), end);
  return message.empty() ? "no message" : message;
}

void check_plugin_created(ParameterMap& p, const PluginEntry& entry, std::uint32_t abi_version,
                          std::int32_t status, std::span<const char> error) {
  if (abi_version == 0) {
    p.fail("symbol", entry.label() + " did not state its plugin ABI version (abi_version is 0)");
  }
  if (abi_version != COSIM_PLUGIN_ABI_VERSION) {
    p.fail("symbol", entry.label() + " was built for plugin ABI version " +
                         std::to_string(abi_version) + "; this cosim speaks version " +
                         std::to_string(COSIM_PLUGIN_ABI_VERSION) +
                         " (rebuild the plugin against its cosim/plugin.h)");
  }
  if (status != COSIM_PLUGIN_OK) {
    p.fail_here(entry.label() + " failed to create: " + plugin_message(error));
  }
}

}  // namespace cosim
