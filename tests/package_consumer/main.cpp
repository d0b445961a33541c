// Counts the rainflow cycles of a short load history with hydroride's core and says which
// kernel path the simulator would take on this CPU.
#include <iostream>
#include <vector>

#include "hydroride/kernel_path.hpp"
#include "hydroride/rainflow.hpp"

int main() {
  const std::vector<double> load_N = {0.0, 5.0, -3.0, 4.0, -6.0, 2.0, 0.0};
  const auto cycles = hydroride::rainflow::count_cycles(load_N);
  std::cout << "cycles: " << cycles.size() << ", damage sum (m = 3): " << hydroride::rainflow::damage_sum(cycles, 3.0)
            << ", kernel path: " << hydroride::kernel_path() << "\n";
}
