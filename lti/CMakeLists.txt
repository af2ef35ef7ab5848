add_library(cosim_lti INTERFACE)
target_link_libraries(cosim_lti INTERFACE cosim_options Eigen3::Eigen)
