// What the harnesses share: the fuzzer's bytes as text and as a file, and the one rule of
// what an input may do (throw cosim::Error, the error a user sees as one line).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace cosim::fuzz {

std::string as_text(const std::uint8_t* data, std::size_t size);

// The bytes written to a file of this process's own (same name on every call, so a run of
// millions of inputs leaves one file), with the given extension; returns its path.
std::filesystem::path as_file(const std::uint8_t* data, std::size_t size,
                              const std::string& extension);

// Runs f; cosim::Error is the expected outcome of bad input and is swallowed; anything
// else propagates, and libFuzzer reports the uncaught exception as a crash.
template <class F>
void refusing_bad_input(F&& f);

}  // namespace cosim::fuzz

#include "cosim/core/error.hpp"

template <class F>
void cosim::fuzz::refusing_bad_input(F&& f) {
  try {
    f();
  } catch (const cosim::Error&) {
  }
}
