cosim_add_test_runner(cosim_tests_lti
  SOURCES
    polynomial_test.cpp
    transfer_function_test.cpp
    state_space_test.cpp
    discretize_closed_form_test.cpp
    discretize_invariants_test.cpp
    discretize_seed_test.cpp
    pole_placement_test.cpp
    frequency_response_test.cpp
    difference_equation_test.cpp
    residue_test.cpp
    discrete_response_test.cpp
    deadbeat_test.cpp
    realization_test.cpp
    damping_test.cpp
    root_locus_test.cpp
  LIBS cosim_lti nlohmann_json::nlohmann_json)
