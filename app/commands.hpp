// The subcommands of `hydroride`: each file app/cmd_<name>.cpp registers one. Those that
// evaluate candidates are given the executor their runs go to (cluster::run_main's).
#pragma once

#include <CLI/CLI.hpp>

#include "hydroride/cluster/cell_executor.hpp"

namespace hydroride::app {

void register_strut_command(CLI::App& app);
void register_road_command(CLI::App& app);
void register_simulate_command(CLI::App& app, cluster::CellExecutor& executor);
void register_bench_command(CLI::App& app);
void register_optimize_command(CLI::App& app, cluster::CellExecutor& executor);
void register_pareto_command(CLI::App& app, cluster::CellExecutor& executor);
void register_fit_command(CLI::App& app);
void register_bench_data_command(CLI::App& app);
void register_modes_command(CLI::App& app);
void register_rainflow_command(CLI::App& app);
void register_sensitivity_command(CLI::App& app, cluster::CellExecutor& executor);
void register_uncertainty_command(CLI::App& app, cluster::CellExecutor& executor);

}  // namespace hydroride::app
