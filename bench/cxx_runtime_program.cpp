// The second baseline of bench/startup_bench.cpp: a C++ program that prints one line
// through std::cout, so it loads and initializes the C++ runtime (libstdc++) as every C++
// command does. What cosim costs beyond it is its own.
#include <iostream>

int main() {
  std::cout << "cosim\n";
  return 0;
}
