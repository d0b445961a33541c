// The subcommands of `hydroride`: each file app/cmd_<name>.cpp registers one.
#pragma once

#include <CLI/CLI.hpp>

namespace hydroride::app {

void register_strut_command(CLI::App& app);
void register_road_command(CLI::App& app);
void register_simulate_command(CLI::App& app);
void register_bench_command(CLI::App& app);
void register_optimize_command(CLI::App& app);
void register_pareto_command(CLI::App& app);
void register_fit_command(CLI::App& app);
void register_bench_data_command(CLI::App& app);
void register_modes_command(CLI::App& app);
void register_rainflow_command(CLI::App& app);
void register_sensitivity_command(CLI::App& app);
void register_uncertainty_command(CLI::App& app);

}  // namespace hydroride::app
