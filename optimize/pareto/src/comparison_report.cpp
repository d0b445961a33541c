// The summary's section that judges the method's front and the peer's alike.
#include <sstream>

#include "hydroride/optimize/common/report_writing.hpp"
#include "hydroride/optimize/pareto/pareto_report.hpp"

namespace hydroride::optimize {

namespace {

using detail::fmt;

std::string share(int part, int whole) { return std::to_string(part) + " of " + std::to_string(whole); }

}  // namespace

std::string comparison_markdown(const std::string& method, const ParetoRun& run) {
  const FrontComparison& c = run.comparison;
  std::ostringstream md;
  md << "\n## The method against the peer\n\nBoth fronts on the training roads and, for the points that keep "
        "every constraint there, on the validation roads (their front: those points' validation objectives, "
        "the non-dominated ones). \"Dominated by the other\" counts a front's points that some point of the "
        "other front dominates; the widest gap is the largest nearest-neighbour distance, each objective "
        "scaled to the front's range.\n\n";
  const bool validated = c.ours.validated;
  md << "| front | evaluations | points | hypervolume | widest gap | dominated by the other |";
  if (validated)
    md << " feasible on validation | validation hypervolume | validation widest gap | dominated by the other on "
          "validation |";
  md << "\n|---|---:|---:|---:|---:|---:|" << (validated ? "---:|---:|---:|---:|" : "") << "\n";
  const auto row = [&](const std::string& name, int evaluations, const FrontJudgement& j) {
    md << "| " << name << " | " << evaluations << " | " << j.points << " | " << fmt(j.hypervolume, "%.5g") << " | "
       << fmt(j.widest_gap) << " | " << share(j.dominated_by_other, j.points) << " |";
    if (validated)
      md << " " << share(j.validation_feasible, j.points) << " | " << fmt(j.validation_hypervolume, "%.5g") << " | "
         << fmt(j.validation_widest_gap) << " | " << share(j.validation_dominated_by_other, j.validation_points)
         << " |";
    md << "\n";
  };
  row(method, run.method_evaluations, c.ours);
  row(run.peer.algorithm, run.peer.evaluations, c.peer);
  return md.str();
}

}  // namespace hydroride::optimize
