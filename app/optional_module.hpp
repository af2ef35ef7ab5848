// The heavy optional dependencies live in modules loaded on demand: matio, which pulls in
// HDF5, curl, gnutls, LDAP... (libcosim_mat.so, for results.mat), and OpenMPI
// (libcosim_mpi.so, for a sweep under mpirun). Linked into the command, they cost every
// start-up, `cosim --help` included, what loading them costs (docs/architecture.md gives
// the figures); loaded by the commands that use them, they cost nothing elsewhere.
#pragma once

#include <string>

namespace cosim {

// The address of `symbol` in the module `file_name` (e.g. "libcosim_mat.so"), loaded once:
// from the folder of the running executable, else from `built_path` (where the build put
// it, for the test programs). Throws Error naming the module, the places looked in and
// the loader's reason, for `needed_for` ("results.mat").
void* optional_module_symbol(const std::string& file_name, const std::string& built_path,
                             const char* symbol, const std::string& needed_for);

}  // namespace cosim
