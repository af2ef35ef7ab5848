#include "app/optional_module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>
#include <vector>

#include "cosim/core/error.hpp"

namespace cosim {

void* optional_module_symbol(const std::string& file_name, const std::string& built_path,
                             const char* symbol, const std::string& needed_for) {
  std::vector<std::filesystem::path> places;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) places.push_back(exe.parent_path() / file_name);
  places.emplace_back(built_path);
  std::string reasons;
  for (const std::filesystem::path& place : places) {
    if (!std::filesystem::exists(place)) {
      reasons += "; " + place.string() + ": not there";
      continue;
    }
    // RTLD_LOCAL: the module's libraries do not resolve anybody else's symbols. Never
    // closed: the process keeps using it, and a second call finds it loaded.
    void* module = dlopen(place.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
      reasons += "; " + std::string(dlerror());
      continue;
    }
    if (void* address = dlsym(module, symbol)) return address;
    reasons += "; " + place.string() + ": no " + symbol;
  }
  throw Error(needed_for + " needs the module " + file_name + ", which cannot be loaded" + reasons);
}

}  // namespace cosim
