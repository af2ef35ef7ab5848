// The baseline of bench/startup_bench.cpp: a C++ program that does nothing.
int main() { return 0; }
