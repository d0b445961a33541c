// EnumNames: each enum's names are listed once and read both ways, so a name written to
// a report is the name a study file selects the value with, and a study file's key takes
// exactly the listed names (an unknown one is the table's one-line error naming them).
#include <catch2/catch.hpp>

#include <string>

#include "hydroride/enum_names.hpp"
#include "hydroride/input_error.hpp"
#include "hydroride/optimize/common/optimize_spec.hpp"
#include "hydroride/optimize/uq/sobol_analysis.hpp"
#include "hydroride/road.hpp"
#include "hydroride/studies/study_document.hpp"
#include "hydroride/studies/table_reader.hpp"

using hydroride::optimize::ConstraintOp;
using hydroride::RoadLevel;
using hydroride::optimize::uq::SobolEstimator;
using hydroride::studies::StudyDocument;
using hydroride::studies::TableReader;

TEST_CASE("every name reads back as its value, and another name as nothing") {
  for (const RoadLevel level : {RoadLevel::lower, RoadLevel::mean, RoadLevel::upper})
    CHECK(hydroride::road_level_named(hydroride::road_level_name(level)) == level);
  CHECK(std::string(hydroride::road_level_name(RoadLevel::upper)) == "upper");
  CHECK_FALSE(hydroride::road_level_named("Upper").has_value());
  CHECK(std::string(hydroride::optimize::constraint_op_text(ConstraintOp::greater_equal)) == ">=");
  CHECK(hydroride::optimize::kConstraintOpNames.parse("==") == ConstraintOp::equal);
  CHECK(std::string(hydroride::optimize::uq::sobol_estimator_name(SobolEstimator::martinez)) == "martinez");
  CHECK_FALSE(hydroride::optimize::uq::kSobolEstimatorNames.parse("sobol").has_value());
}

TEST_CASE("a study key takes an enum by its listed name, its fallback when absent") {
  const StudyDocument document =
      StudyDocument::from_string("[c]\nop = \">=\"\n[d]\nop = \"=>\"\n[e]\n", "names.toml", {});
  TableReader root = TableReader::root(document);
  const auto& ops = hydroride::optimize::kConstraintOpNames;
  CHECK(root.table("c").enum_or("op", ops, ConstraintOp::less_equal) == ConstraintOp::greater_equal);
  CHECK(root.table("e").enum_or("op", ops, ConstraintOp::equal) == ConstraintOp::equal);
  CHECK_THROWS_AS(root.table("d").enum_or("op", ops, ConstraintOp::less_equal), hydroride::InputError);
  CHECK_THROWS_WITH(root.table("d").enum_or("op", ops, ConstraintOp::less_equal),
                    Catch::Contains("op") && Catch::Contains("expected one of: <=, >=, =="));
}
