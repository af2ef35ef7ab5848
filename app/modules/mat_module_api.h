// The interface of the MAT writer module, libcosim_mat.so (mat_module.cpp): matio, and the
// HDF5, curl, gnutls... it links, loaded only by a command that writes results.mat
// (app/optional_module.hpp says why). Plain C, so that the module needs matio alone.
#pragma once

#include <stddef.h>

extern "C" {

struct CosimMatFile;

// Every write returns 0 when it wrote, non-zero when matio failed.
struct CosimMatApi {
  // A new MAT 5 file at `path`; null when matio cannot create it.
  CosimMatFile* (*create)(const char* path);
  // A double column vector of `count` values.
  int (*write_column)(CosimMatFile* file, const char* name, const double* values, size_t count);
  // A char row of `size` bytes.
  int (*write_text)(CosimMatFile* file, const char* name, const char* text, size_t size);
  // A 1x1 struct whose field i is the double scalar values[i].
  int (*write_scalar_struct)(CosimMatFile* file, const char* name, const char* const* fields,
                             const double* values, size_t count);
  // Closes and frees the file; only then is it complete. Returns non-zero when it failed.
  int (*close)(CosimMatFile* file);
};

// The module's one exported symbol.
const CosimMatApi* cosim_mat_api(void);
}
