/* A controller plugin built against a later plugin.h than the host's, written in C99 (which
 * also shows that plugin.h is valid C): it states the version it was built for and, as the
 * versioning rule asks, fills nothing else when the host speaks another one. */
#include <stdio.h>

#include "cosim/plugin.h"

#define FUTURE_ABI_VERSION (COSIM_PLUGIN_ABI_VERSION + 1)

COSIM_PLUGIN_EXPORT int32_t future_controller(uint32_t host_abi_version,
                                              const char* parameters_json, double period_s,
                                              cosim_plugin_controller* controller, char* error,
                                              uint32_t error_size) {
  (void)parameters_json;
  (void)period_s;
  controller->abi_version = FUTURE_ABI_VERSION;
  if (host_abi_version != FUTURE_ABI_VERSION) {
    snprintf(error, error_size, "built for plugin ABI version %u, the host speaks version %u",
             (unsigned)FUTURE_ABI_VERSION, (unsigned)host_abi_version);
    return COSIM_PLUGIN_FAILED;
  }
  return COSIM_PLUGIN_OK; /* a real plugin of that version would fill the struct here */
}
