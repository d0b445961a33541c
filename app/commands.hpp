// The subcommands of `hydroride`: each file app/cmd_<name>.cpp registers one, and
// main.cpp's table lists them all. Every command is registered with the executor its
// evaluations go to (cluster::run_main's); those that evaluate nothing ignore it.
#pragma once

#include <CLI/CLI.hpp>

#include "hydroride/cluster/cell_executor.hpp"

namespace hydroride::app {

using RegisterCommand = void (*)(CLI::App& app, cluster::CellExecutor& executor);

void register_strut_command(CLI::App& app, cluster::CellExecutor& executor);
void register_road_command(CLI::App& app, cluster::CellExecutor& executor);
void register_simulate_command(CLI::App& app, cluster::CellExecutor& executor);
void register_bench_command(CLI::App& app, cluster::CellExecutor& executor);
void register_optimize_command(CLI::App& app, cluster::CellExecutor& executor);
void register_pareto_command(CLI::App& app, cluster::CellExecutor& executor);
void register_fit_command(CLI::App& app, cluster::CellExecutor& executor);
void register_bench_data_command(CLI::App& app, cluster::CellExecutor& executor);
void register_modes_command(CLI::App& app, cluster::CellExecutor& executor);
void register_rainflow_command(CLI::App& app, cluster::CellExecutor& executor);
void register_params_command(CLI::App& app, cluster::CellExecutor& executor);
void register_metrics_command(CLI::App& app, cluster::CellExecutor& executor);
void register_sensitivity_command(CLI::App& app, cluster::CellExecutor& executor);
void register_uncertainty_command(CLI::App& app, cluster::CellExecutor& executor);

}  // namespace hydroride::app
