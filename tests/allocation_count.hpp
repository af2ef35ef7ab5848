// The number of operator new calls so far in this test runner, for tests that a hot path
// allocates nothing. tests/allocation_count.cpp replaces the global operator new to count
// them; a runner links it by listing that file among its sources. (Eigen allocates through
// malloc and is not counted.)
#pragma once

namespace cosim::test {

long allocation_count();

}  // namespace cosim::test
