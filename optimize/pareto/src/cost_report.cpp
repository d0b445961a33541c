// The summary's Cost section: what the run asked of the simulator, stage by stage, and
// how long this session took (the one line tests/mpi/common.sh masks as a time).
#include <cstdio>
#include <sstream>

#include "hydroride/optimize/pareto/pareto_report.hpp"

namespace hydroride::optimize {

std::string cost_markdown(const std::string& method, const ParetoRun& run) {
  const std::size_t scenarios = run.evaluations.empty() ? 0 : run.evaluations.front().result.metrics.size();
  const std::size_t markers = run.markers.size();
  std::ostringstream md;
  md << "\n## Cost\n\nEach evaluation runs a design on every training scenario (" << scenarios
     << "); the validation runs the markers and both fronts' points on the " << run.validation.scenario_names.size()
     << " validation scenarios.\n\n| stage | designs | scenario runs |\n|---|---:|---:|\n";
  const auto line = [&](const std::string& stage, std::size_t designs, std::size_t per) {
    md << "| " << stage << " | " << designs << " | " << designs * per << " |\n";
  };
  line("reference and markers", markers, scenarios);
  line(method, static_cast<std::size_t>(run.method_evaluations), scenarios);
  if (run.peer.ran) line(run.peer.algorithm + " (peer)", static_cast<std::size_t>(run.peer.evaluations), scenarios);
  if (run.validation.ran)
    line("validation", markers + run.validation.point_scores.size() + run.validation.peer_scores.size(),
         run.validation.scenario_names.size());
  char text[200];
  const double rate = run.session_time_s > 0.0 ? run.session_evaluations / run.session_time_s : 0.0;
  std::snprintf(text, sizeof text, "Cost of this session: %.1f s for %d evaluations (%.3g/s), the validation after it.",
                run.session_time_s, run.session_evaluations, rate);
  md << "\n" << text << "\n";
  return md.str();
}

}  // namespace hydroride::optimize
