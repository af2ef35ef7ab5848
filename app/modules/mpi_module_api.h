// The interface of the MPI module, libcosim_mpi.so (mpi_module.cpp): OpenMPI, loaded only by
// a sweep under an MPI launcher (app/optional_module.hpp says why). Plain C, as the MAT
// module's: the module has a C++ runtime of its own (the command links its own statically),
// so no C++ object or exception crosses it.
#pragma once

#include <stddef.h>

extern "C" {

struct CosimMpiJob;

// What the ranks call back into the command with, and the context both receive.
struct CosimMpiCallbacks {
  void* context;
  // Runs `item` on a worker rank: its text in *text and *size, valid until the next call.
  // Returns 0; non-zero when the run could not be done at all, *text then the reason (the
  // job is then ended: rank 0 waits for that item).
  int (*run_item)(void* context, size_t item, const char** text, size_t* size);
  // Rank 0 receives an item's text. Returns 0; non-zero to stop dealing (run returns it).
  int (*item_done)(void* context, size_t item, const char* text, size_t size);
};

struct CosimMpiApi {
  // MPI_Init; this process's rank and the job's size.
  CosimMpiJob* (*open)(void);
  int (*rank)(const CosimMpiJob* job);
  int (*size)(const CosimMpiJob* job);
  // Rank 0 deals `items` to the other ranks, one at a time to whichever is free, and gives
  // each item's text to item_done; the others run what it deals them (their `items` are
  // not read). Returns 0 when every item is done, item_done's non-zero when it stopped.
  int (*run)(CosimMpiJob* job, const size_t* items, size_t count,
             const CosimMpiCallbacks* callbacks);
  // Ends every rank at once with `exit_status`; does not return.
  void (*abort)(CosimMpiJob* job, int exit_status);
  // MPI_Finalize, and frees the job.
  void (*close)(CosimMpiJob* job);
};

// The module's one exported symbol.
const CosimMpiApi* cosim_mpi_api(void);
}
