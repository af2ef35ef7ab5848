// The loader of the optional modules (app/optional_module.hpp): a module that is not there
// is an error naming it, what it is needed for and every place looked in.
#include "app/optional_module.hpp"

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"

TEST_CASE("a module that cannot be found is an error naming it and the places looked in",
          "[module]") {
  const auto missing = [] {
    cosim::optional_module_symbol("libcosim_none.so", "/nonexistent/build/libcosim_none.so",
                                  "cosim_none_api", "results.none");
  };
  REQUIRE_THROWS_AS(missing(), cosim::Error);
  REQUIRE_THROWS_WITH(
      missing(),
      Catch::StartsWith("results.none needs the module libcosim_none.so, which cannot be loaded") &&
          Catch::Contains("/nonexistent/build/libcosim_none.so: not there") &&
          Catch::Contains("tests/app/libcosim_none.so: not there"));
}

TEST_CASE("a module without the symbol asked for is an error naming the symbol", "[module]") {
  // The C library is a shared object that has no cosim symbol.
  REQUIRE_THROWS_WITH(cosim::optional_module_symbol("libc.so.6", "/lib/x86_64-linux-gnu/libc.so.6",
                                                    "cosim_mat_api", "results.mat"),
                      Catch::Contains("libc.so.6: no cosim_mat_api"));
}
