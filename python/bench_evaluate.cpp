// The C++ side of scripts/bench_python.py: evaluates the batch of designs in a file
// through the same facade the Python module calls, and prints the wall time of each
// repeat, so the cost of going through Python can be read off against it.
//
//   hydroride_python_bench STUDY DESIGNS.csv REPEATS [key=value ...]
//   DESIGNS.csv: one design per line, the study's variables in order, comma separated
//   (17 significant digits, so the values are the Python script's bit for bit).
// Prints {"wall_s": [...], "cpu_s": [...], "designs": n, "objective_sum": s} on stdout.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "hydroride/input_error.hpp"
#include "study_facade.hpp"

// The process's CPU time (s), all threads: less moved by other processes than wall time.
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: hydroride_python_bench STUDY DESIGNS.csv REPEATS [key=value ...]\n";
    return 2;
  }
  try {
    const std::vector<std::string> overrides(argv + 4, argv + argc);
    const hydroride::python::StudyFacade study(argv[1], overrides);
    std::ifstream in(argv[2]);
    if (!in) throw hydroride::InputError(std::string(argv[2]) + ": cannot open the file");
    std::vector<double> values;
    int rows = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      std::stringstream fields(line);
      for (std::string field; std::getline(fields, field, ',');) values.push_back(std::stod(field));
      ++rows;
    }
    const int columns = rows ? static_cast<int>(values.size()) / rows : 0;
    const int repeats = std::stoi(argv[3]);
    // The reference design, once, as the Python script's warm-up does.
    study.evaluate_designs({}, 0, columns, 0);
    std::vector<double> wall, cpu;
    double objective_sum = 0.0;
    for (int r = 0; r < repeats; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = process_cpu_s();
      const hydroride::python::Evaluation e = study.evaluate_designs(values, rows, columns, 0);
      cpu.push_back(process_cpu_s() - cpu_start);
      wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      objective_sum = 0.0;
      for (const double o : e.objective) objective_sum += o;
    }
    const auto list = [](const std::vector<double>& values) {
      std::string text = "[";
      for (std::size_t k = 0; k < values.size(); ++k) {
        char number[64];
        std::snprintf(number, sizeof number, "%.9g", values[k]);
        text += (k ? ", " : "") + std::string(number);
      }
      return text + "]";
    };
    char sum[64];
    std::snprintf(sum, sizeof sum, "%.17g", objective_sum);
    std::cout << "{\"wall_s\": " << list(wall) << ", \"cpu_s\": " << list(cpu) << ", \"designs\": " << rows
              << ", \"objective_sum\": " << sum << "}\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
