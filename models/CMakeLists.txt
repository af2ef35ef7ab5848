# Plant components: converter, DC motor, rotor, sensor, linear blocks (transfer function,
# zpk, state space), the user-written ODE, nonlinear blocks (saturation, dead zone,
# quantizer, relay, rate limiter, backlash).
cosim_add_library(models
  builtin_components.cpp
  converter.cpp
  corner_block.cpp
  dc_motor.cpp
  lagged_corner_block.cpp
  linear_components.cpp
  ode_component.cpp
  ode_expression.cpp
  lti_component.cpp
  quantizer_block.cpp
  relay.cpp
  builtin_units.cpp
  rotor.cpp
  sensor.cpp
)
target_link_libraries(cosim_models PUBLIC cosim_engine ${CMAKE_DL_LIBS})
target_include_directories(cosim_models PRIVATE ${PROJECT_SOURCE_DIR})

# muparser is read in one place, the expression module libcosim_expr.so, which
# models/ode_expression.cpp loads on the first `ode` expression
# (models/modules/expression_module_api.h): from the loader's search path (an installed
# package's run path, cmake/cosimConfig.cmake.in), else from where this build puts it.
add_library(cosim_expr MODULE modules/expression_module.cpp)
target_include_directories(cosim_expr PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cosim_expr PRIVATE PkgConfig::MUPARSER cosim_options)
set_target_properties(cosim_expr PROPERTIES PREFIX lib CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(cosim_models PRIVATE COSIM_EXPR_MODULE="$<TARGET_FILE:cosim_expr>")
add_dependencies(cosim_models cosim_expr)
