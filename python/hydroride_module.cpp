// The `hydroride` Python module: pybind11 bindings of the study facade
// (python/study_facade.hpp) and of the `road` and `strut` commands' data. Thin and
// batch-first: numpy arrays in and out, the GIL released while C++ runs, and every bad
// input a ValueError carrying the command line's one-line message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/input_limits.hpp"
#include "hydroride/studies/road_request.hpp"
#include "hydroride/studies/run_budget.hpp"
#include "hydroride/studies/version.hpp"
#include "hydroride/studies/strut_curves.hpp"
#include "hydroride/thread_team.hpp"
#include "study_facade.hpp"

namespace py = pybind11;
using hydroride::InputError;
using hydroride::python::Evaluation;
using hydroride::python::StudyFacade;
using hydroride::python::VariableInfo;

namespace {

// ---- conversions ---------------------------------------------------------------------

// A Python value as the text of a `--set key=value`: numbers in their shortest exact
// form (repr), booleans as TOML's true/false, strings as given (the command line's
// text), lists element by element.
std::string override_text(const py::handle& value, bool in_list) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) {
    const std::string text = value.cast<std::string>();
    if (!in_list) return text;
    std::string quoted = "\"";
    for (const char c : text) quoted += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return quoted + "\"";
  }
  // Integers (Python's or numpy's) stay integers: a key such as seed must read one.
  if (py::hasattr(value, "__index__")) return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::hasattr(value, "__float__")) return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text = "[";
    bool first = true;
    for (const auto& item : value) {
      text += (first ? "" : ", ") + override_text(item, true);
      first = false;
    }
    return text + "]";
  }
  throw py::type_error("sets: value " + py::repr(value).cast<std::string>() +
                       ": expected a number, bool, string or list");
}

std::vector<std::string> overrides_of(const py::object& sets) {
  std::vector<std::string> out;
  if (sets.is_none()) return out;
  if (!py::isinstance<py::dict>(sets))
    throw py::type_error("sets: expected a dict of study keys to values, e.g. "
                         "{\"strut.front.precharge_Pa\": 3.1e6}");
  for (const auto& [key, value] : sets.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("sets: keys must be strings (dotted study keys)");
    out.push_back(key.cast<std::string>() + "=" + override_text(value, false));
  }
  return out;
}

// A path as the C++ side will open it: one with a NUL would be cut at the NUL there and
// open another file, so it is refused.
std::string path_text(const py::object& path) {
  const std::string text = py::module_::import("os").attr("fspath")(path).cast<std::string>();
  if (text.find('\0') != std::string::npos)
    throw py::value_error("path " + hydroride::studies::echoed(text) + ": contains a NUL byte");
  return text;
}

// A flat vector as a float64 array of `shape` (a copy Python owns).
py::array_t<double> array_of(const std::vector<double>& values, const std::vector<py::ssize_t>& shape) {
  py::array_t<double> array(shape);
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

py::array object_array(const std::vector<std::string>& values, py::ssize_t rows, py::ssize_t columns) {
  py::list flat;
  for (const auto& v : values) flat.append(v);
  py::module_ np = py::module_::import("numpy");
  return np.attr("array")(flat, py::arg("dtype") = np.attr("object_")).attr("reshape")(rows, columns);
}

// X as an n x d row-major vector, with a ValueError for anything that is not a 2-D
// array of numbers (NaN and bounds are checked by the facade, naming the cell).
std::vector<double> matrix_of(const py::object& X, int columns, py::ssize_t& rows,
                              const char* column = "design variable") {
  py::module_ np = py::module_::import("numpy");
  py::array array;
  try {
    array = np.attr("asarray")(X, py::arg("dtype") = np.attr("float64"));
  } catch (const py::error_already_set& e) {
    throw py::value_error("X: expected a 2-D array of numbers (n designs x " + std::to_string(columns) +
                          " variables): " + std::string(e.what()));
  }
  if (array.ndim() != 2) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < array.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(array.shape(i));
    shape += array.ndim() == 1 ? ",)" : ")";
    throw py::value_error("X has shape " + shape + ": expected a 2-D array (n designs x " + std::to_string(columns) +
                          " variables); one design is X.reshape(1, -1)");
  }
  rows = array.shape(0);
  const py::ssize_t cols = array.shape(1);
  auto c_array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  std::vector<double> values(c_array.data(), c_array.data() + rows * cols);
  if (cols != columns)
    throw py::value_error("X has shape (" + std::to_string(rows) + ", " + std::to_string(cols) + "): expected " +
                          std::to_string(columns) + " columns, one per " + column);
  return values;
}

// ---- the result of a batch --------------------------------------------------------------

struct Result {
  py::array_t<double> metrics;
  std::vector<std::string> metric_names, scenario_names;
  py::object candidate_names = py::none();
  py::array status, reason;
  py::object objective = py::none(), constraints = py::none(), feasible = py::none(), ran = py::none(),
             violation = py::none();
  std::vector<std::string> constraint_names;
  py::object outputs = py::none();
  std::vector<std::string> output_names;

  py::array_t<double> metric(const std::string& name) const {
    for (std::size_t i = 0; i < metric_names.size(); ++i) {
      if (metric_names[i] == name)
        return py::module_::import("numpy").attr("ascontiguousarray")(
            metrics[py::make_tuple(py::slice(py::none(), py::none(), py::none()),
                                   py::slice(py::none(), py::none(), py::none()), i)]);
    }
    throw py::value_error("metric '" + name + "': not a metric of this result (see metric_names)");
  }
};

Result result_of(const Evaluation& e) {
  Result r;
  const auto n = static_cast<py::ssize_t>(e.candidates);
  const auto s = static_cast<py::ssize_t>(e.scenario_names.size());
  const auto m = static_cast<py::ssize_t>(e.metric_names.size());
  r.metrics = array_of(e.metrics, {n, s, m});
  r.metric_names = e.metric_names;
  r.scenario_names = e.scenario_names;
  if (!e.candidate_names.empty()) r.candidate_names = py::cast(e.candidate_names);
  r.status = object_array(e.status, n, s);
  r.reason = object_array(e.reason, n, s);
  if (e.scored) {
    const auto c = static_cast<py::ssize_t>(e.constraint_names.size());
    r.constraint_names = e.constraint_names;
    r.objective = array_of(e.objective, {n});
    r.constraints = array_of(e.constraints, {n, c});
    r.violation = array_of(e.violation, {n});
    py::array_t<bool> feasible({n}), ran({n});
    for (py::ssize_t k = 0; k < n; ++k) {
      feasible.mutable_data()[k] = e.feasible[k] != 0;
      ran.mutable_data()[k] = e.ran[k] != 0;
    }
    r.feasible = feasible;
    r.ran = ran;
  }
  if (!e.output_names.empty()) {
    r.output_names = e.output_names;
    r.outputs = array_of(e.outputs, {n, static_cast<py::ssize_t>(e.output_names.size())});
  }
  return r;
}

// ---- Study ------------------------------------------------------------------------------

std::unique_ptr<StudyFacade> make_study(const py::object& path, const py::object& sets) {
  const std::string file = path_text(path);
  const std::vector<std::string> overrides = overrides_of(sets);
  py::gil_scoped_release release;  // roads are sampled here
  return std::make_unique<StudyFacade>(file, overrides);
}

Result evaluate(const StudyFacade& study, const py::object& X, const py::object& controllers, int threads,
                double budget) {
  hydroride::check_thread_count(threads, "threads");
  hydroride::studies::check_budget_scale(budget, "budget");
  Evaluation e;
  if (X.is_none()) {
    std::vector<std::string> names;
    if (!controllers.is_none()) names = controllers.cast<std::vector<std::string>>();
    py::gil_scoped_release release;
    e = study.evaluate_controllers(names, threads);
  } else {
    if (!controllers.is_none())
      throw py::value_error("controllers: give either X (designs of the designed controller) or controllers, not both");
    if (!study.has_design())
      throw py::value_error(study.path() + ": the study has no [optimize] table, so no design variables: "
                            "evaluate() with no X runs its controllers");
    const int d = static_cast<int>(study.variables().size());
    py::ssize_t rows = 0;
    const std::vector<double> values = matrix_of(X, d, rows);
    if (rows > std::numeric_limits<int>::max())
      throw py::value_error("X has " + std::to_string(rows) + " rows: more than a batch can hold");
    py::gil_scoped_release release;
    e = study.evaluate_designs(values, static_cast<int>(rows), d, threads,
                               hydroride::studies::RunBudget{budget, "budget="});
  }
  return result_of(e);
}

Result evaluate_samples(const StudyFacade& study, const py::object& X, int threads, double budget) {
  hydroride::check_thread_count(threads, "threads");
  hydroride::studies::check_budget_scale(budget, "budget");
  const int d = static_cast<int>(study.sample_input_names().size());
  if (d == 0)
    throw py::value_error(study.path() + ": the study has no [optimize] and [uncertain.<name>] tables, so no "
                          "samples to evaluate (a sensitivity or uncertainty study has them)");
  py::ssize_t rows = 0;
  const std::vector<double> values = matrix_of(X, d, rows, "sample input (Study.sample_inputs)");
  if (rows > std::numeric_limits<int>::max())
    throw py::value_error("X has " + std::to_string(rows) + " rows: more than a batch can hold");
  Evaluation e;
  {
    py::gil_scoped_release release;
    e = study.evaluate_samples(values, static_cast<int>(rows), d, threads, hydroride::studies::RunBudget{budget, "budget="});
  }
  return result_of(e);
}

py::dict simulate(const StudyFacade& study, const py::object& design, const py::object& scenario,
                  const py::object& controller, int record_every) {
  if (record_every < 1) throw py::value_error("record_every = " + std::to_string(record_every) + ": must be >= 1");
  std::optional<std::vector<double>> values;
  if (!design.is_none()) {
    py::module_ np = py::module_::import("numpy");
    py::array array = np.attr("asarray")(design, py::arg("dtype") = np.attr("float64"));
    if (array.ndim() != 1)
      throw py::value_error("design: expected one value per design variable (a 1-D sequence), got " +
                            std::to_string(array.ndim()) + " dimensions");
    auto c_array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
    values.emplace(c_array.data(), c_array.data() + c_array.size());
  }
  const std::string scenario_name = scenario.is_none() ? "" : scenario.cast<std::string>();
  const std::string controller_name = controller.is_none() ? "" : controller.cast<std::string>();
  StudyFacade::Run run;
  {
    py::gil_scoped_release release;
    run = study.simulate(values ? &*values : nullptr, scenario_name, controller_name);
  }
  if (run.result.status != hydroride::RunStatus::ok) {
    const std::string message = std::string("the run is ") + hydroride::run_status_name(run.result.status) + ": " +
                                run.result.reason + " (the series stops where it did)";
    if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) != 0) throw py::error_already_set();
  }
  const std::size_t columns = run.series.columns.size();
  const std::size_t rows = (run.series.rows.size() + record_every - 1) / record_every;
  py::dict out;
  for (std::size_t k = 0; k < columns; ++k) {
    py::array_t<double> column(static_cast<py::ssize_t>(rows));
    double* data = column.mutable_data();
    for (std::size_t r = 0; r < rows; ++r) data[r] = run.series.rows[r * record_every][k];
    out[py::str(run.series.columns[k])] = column;
  }
  return out;
}

// ---- road() and strut_curve() --------------------------------------------------------

// The Python spelling of a command line option ("length-m" -> "length_m").
std::string python_option(std::string_view option) {
  // The command line's names (those of the study file's scenario keys) where the Python
  // keyword keeps its older, shorter one.
  static const std::pair<std::string_view, const char*> kRenamed[] = {
      {"road", "profile"},          {"road-level", "level"},       {"road-method", "method"},
      {"road-dx-m", "dx_m"},        {"road-track-m", "track_m"},   {"tyre-envelope-m", "envelope_m"},
      {"bump-height-m", "height_m"}, {"bump-length-m", "wavelength_m"}, {"bump-start-m", "start_m"},
      {"velocity-max", "velocity_max_mps"}};
  for (const auto& [cli, python] : kRenamed) {
    if (option == cli) return python;
  }
  std::string name(option);
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

template <typename T>
void take(const std::optional<T>& given, T& field) {
  if (given) field = *given;
}

py::dict road(std::optional<std::string> profile, std::optional<std::string> road_class,
              std::optional<std::string> level, std::optional<std::string> method, std::optional<double> length_m,
              std::optional<double> dx_m, std::optional<double> x_start_m, std::optional<std::uint64_t> seed,
              std::optional<double> track_m, std::optional<double> coherence_k,
              std::optional<double> n_min_cycles_per_m, std::optional<double> n_max_cycles_per_m,
              std::optional<int> harmonics, std::optional<double> track_correlation,
              std::optional<double> envelope_m, std::optional<double> blend_m, std::optional<double> height_m,
              std::optional<double> wavelength_m, std::optional<double> start_m) {
  hydroride::studies::RoadRequest r;
  take(profile, r.profile);
  take(road_class, r.road_class);
  take(level, r.level);
  take(method, r.method);
  take(length_m, r.length_m);
  take(dx_m, r.dx_m);
  take(x_start_m, r.x_start_m);
  take(seed, r.seed);
  take(track_m, r.track_m);
  take(coherence_k, r.coherence_k);
  take(n_min_cycles_per_m, r.n_min_cycles_per_m);
  take(n_max_cycles_per_m, r.n_max_cycles_per_m);
  take(harmonics, r.harmonics);
  take(track_correlation, r.track_correlation);
  take(envelope_m, r.envelope_m);
  take(blend_m, r.blend_m);
  take(height_m, r.height_m);
  take(wavelength_m, r.wavelength_m);
  take(start_m, r.start_m);
  const auto given = [&](std::string_view option) {
    if (option == "road-class") return road_class.has_value();
    if (option == "road-level") return level.has_value();
    if (option == "road-method") return method.has_value();
    if (option == "seed") return seed.has_value();
    if (option == "road-track-m") return track_m.has_value();
    if (option == "coherence-k") return coherence_k.has_value();
    if (option == "n-min-cycles-per-m") return n_min_cycles_per_m.has_value();
    if (option == "n-max-cycles-per-m") return n_max_cycles_per_m.has_value();
    if (option == "harmonics") return harmonics.has_value();
    if (option == "track-correlation") return track_correlation.has_value();
    if (option == "bump-height-m") return height_m.has_value();
    if (option == "bump-length-m") return wavelength_m.has_value();
    if (option == "bump-start-m") return start_m.has_value();
    return false;
  };
  hydroride::RoadProfile p;
  {
    py::gil_scoped_release release;
    hydroride::studies::validate_road_request(r, python_option);
    hydroride::studies::reject_unused_road_options(r, given, python_option);
    std::ostringstream summary;
    p = hydroride::studies::make_road(r, summary, python_option);
  }
  const auto n = static_cast<py::ssize_t>(p.z_left_m.size());
  py::array_t<double> x(n);
  for (py::ssize_t k = 0; k < n; ++k) x.mutable_data()[k] = p.x_start_m + static_cast<double>(k) * p.dx_m;
  py::dict out;
  out["x_m"] = x;
  out["z_left_m"] = array_of(p.z_left_m, {n});
  out["z_right_m"] = array_of(p.z_right_m, {n});
  return out;
}

py::dict strut_curve(const std::string& axle, const std::string& curve, const py::object& truck,
                     const py::object& sets, std::optional<std::vector<double>> openings,
                     std::optional<std::string> load_case, std::optional<double> velocity_max_mps,
                     std::optional<int> points) {
  hydroride::studies::StrutRequest r;
  r.axle = axle;
  r.curve = curve;
  if (!truck.is_none()) r.truck_file = path_text(truck);
  r.overrides = overrides_of(sets);
  take(openings, r.openings);
  take(load_case, r.load_case);
  take(velocity_max_mps, r.velocity_max_mps);
  take(points, r.points);
  hydroride::studies::StrutReport report;
  {
    py::gil_scoped_release release;
    report = hydroride::studies::strut_report(r, python_option);
  }
  py::dict columns;
  for (std::size_t k = 0; k < report.curve.columns.size(); ++k)
    columns[py::str(report.curve.columns[k])] =
        array_of(report.curve.values[k], {static_cast<py::ssize_t>(report.curve.values[k].size())});
  py::list load_cases;
  for (const auto& s : report.load_cases) {
    py::dict d;
    d["name"] = s.name;
    d["load_N"] = s.load_N;
    d["feasible"] = s.feasible;
    d["reason"] = s.reason;
    d["static_stroke_m"] = s.static_stroke_m;
    d["stroke_use"] = s.stroke_use;
    d["spring_rate_Npm"] = s.spring_rate_Npm;
    d["strut_frequency_Hz"] = s.strut_frequency_Hz;
    d["series_frequency_Hz"] = s.series_frequency_Hz;
    load_cases.append(d);
  }
  py::dict out;
  out["columns"] = columns;
  out["load_cases"] = load_cases;
  out["table"] = report.table;
  out["feasible"] = report.infeasible_message.empty();
  out["infeasible_reason"] = report.infeasible_message;
  return out;
}

std::string variable_repr(const VariableInfo& v) {
  std::ostringstream text;
  text.precision(17);
  text << "DesignVariable(name='" << v.name << "', lower=" << v.lower << ", upper=" << v.upper << ", scale='"
       << v.scale << "', start=" << v.start << ", keys=[";
  for (std::size_t k = 0; k < v.keys.size(); ++k) text << (k ? ", " : "") << "'" << v.keys[k] << "'";
  text << "])";
  return text.str();
}

// The classes and functions of the module, in the order their signatures name them.
void bind_design_variable(py::module_& m) {
  py::class_<VariableInfo>(m, "DesignVariable",
                           "One design variable of a study's [design.<name>] table (physical units).")
      .def_readonly("name", &VariableInfo::name, "The variable's name (the [design.<name>] table's).")
      .def_readonly("keys", &VariableInfo::keys, "The study keys it sets (more than one: tied values).")
      .def_readonly("lower", &VariableInfo::lower, "Lower bound, physical units.")
      .def_readonly("upper", &VariableInfo::upper, "Upper bound, physical units.")
      .def_readonly("scale", &VariableInfo::scale,
                    "'linear', or 'log' (the optimiser searches it evenly in log(value)).")
      .def_readonly("start", &VariableInfo::start, "The design's start value (default: the study's value).")
      .def("__repr__", &variable_repr);
}

void bind_evaluation(py::module_& m) {
  py::class_<Result>(m, "Evaluation", R"doc(The results of one batch (Study.evaluate).

Attributes:
    metrics          float64 array, candidates x scenarios x metrics; NaN in a cell
                     whose run is not ok.
    metric_names     list of the metric names (units in the names).
    scenario_names   list of the scenarios evaluated (axis 1).
    candidate_names  the controllers' names when the batch was the study's controllers,
                     else None.
    status           object array of str, candidates x scenarios: 'ok', 'infeasible'
                     or 'diverged'.
    reason           object array of str, candidates x scenarios: why not ok ('' when ok).
For designs of a study with an [objective] (else None):
    objective        float64 array (candidates): what `hydroride optimize` minimises
                     (the reference design scores the sum of the weights).
    constraints      float64 array, candidates x constraints, normalised: <= 0 holds.
    constraint_names list of the constraints' names.
    feasible         bool array: ran on every scenario and every constraint holds.
    ran              bool array: ran ok on every scenario.
    violation        float64 array: the sum of the positive constraint values.
)doc")
      .def_readonly("metrics", &Result::metrics,
                    "float64 array, candidates x scenarios x metrics; NaN where a run is not ok.")
      .def_readonly("metric_names", &Result::metric_names,
                    "The metric names of axis 2 (units in the names).")
      .def_readonly("scenario_names", &Result::scenario_names,
                    "The scenarios of axis 1.")
      .def_readonly("candidate_names", &Result::candidate_names,
                    "The controllers' names when the batch was the study's controllers, else None.")
      .def_readonly("status", &Result::status,
                    "Object array of str, candidates x scenarios: 'ok', 'infeasible' or 'diverged'.")
      .def_readonly("reason", &Result::reason,
                    "Object array of str, candidates x scenarios: why a run is not ok ('' when ok).")
      .def_readonly("objective", &Result::objective,
                    "float64 array per candidate: the objective `hydroride optimize` minimises (None unscored).")
      .def_readonly("constraints", &Result::constraints,
                    "float64 array, candidates x constraints, normalised so that <= 0 holds (None unscored).")
      .def_readonly("constraint_names", &Result::constraint_names,
                    "The constraints' names, in the order of the constraints' columns.")
      .def_readonly("feasible", &Result::feasible,
                    "bool array per candidate: ran everywhere and every constraint holds (None unscored).")
      .def_readonly("ran", &Result::ran,
                    "bool array per candidate: ran ok on every scenario (None unscored).")
      .def_readonly("violation", &Result::violation,
                    "float64 array per candidate: the sum of the positive constraint values (None unscored).")
      .def_readonly("outputs", &Result::outputs,
                    "float64 array, samples x outputs: the analysis' outputs (Study.evaluate_samples only, "
                    "else None).")
      .def_readonly("output_names", &Result::output_names,
                    "The outputs' names (the obj_<name> columns of that command's evaluations.csv).")
      .def("metric", &Result::metric, py::arg("name"),
           "One metric over the batch: a candidates x scenarios float64 array.")
      .def("__repr__", [](const Result& r) {
        return "<hydroride.Evaluation: " + std::to_string(r.metrics.shape(0)) + " candidates x " +
               std::to_string(r.scenario_names.size()) + " scenarios x " + std::to_string(r.metric_names.size()) +
               " metrics" + (r.objective.is_none() ? "" : ", scored") + ">";
      });
}

// Study: its constructor and what it tells of the study, then what it runs.
void add_study_properties(py::class_<StudyFacade>& study) {
  study
      .def(py::init(&make_study), py::arg("path"), py::arg("sets") = py::none())
      .def_property_readonly("path", &StudyFacade::path, "The study file.")
      .def_property_readonly("name", [](const StudyFacade& s) { return s.study().name; }, "The study's name.")
      .def_property_readonly("scenarios", &StudyFacade::scenario_names,
                             "The study's scenarios, in its order (what evaluate() runs the controllers on).")
      .def_property_readonly("controllers", &StudyFacade::controller_names, "The study's controllers, in its order.")
      .def_property_readonly("has_design", &StudyFacade::has_design,
                             "True when the study has an [optimize] table and so design variables.")
      .def_property_readonly("designed_controller", &StudyFacade::designed_controller,
                             "The controller the design sets ([optimize] controller), or ''.")
      .def_property_readonly("design_scenarios", &StudyFacade::design_scenario_names,
                             "The scenarios evaluate(X) runs each design on ([optimize] scenarios).")
      .def_property_readonly("variables", &StudyFacade::variables,
                             "The design variables (list of DesignVariable), in the order of X's columns.")
      .def_property_readonly("variable_names",
                             [](const StudyFacade& s) {
                               std::vector<std::string> names;
                               for (const auto& v : s.variables()) names.push_back(v.name);
                               return names;
                             },
                             "The design variables' names, in the order of X's columns.")
      .def_property_readonly("bounds",
                             [](const StudyFacade& s) {
                               const auto vars = s.variables();
                               std::vector<double> flat;
                               for (const auto& v : vars) {
                                 flat.push_back(v.lower);
                                 flat.push_back(v.upper);
                               }
                               return array_of(flat, {static_cast<py::ssize_t>(vars.size()), 2});
                             },
                             "d x 2 float64 array of (lower, upper) per design variable, physical units.")
      .def_property_readonly("start",
                             [](const StudyFacade& s) {
                               std::vector<double> start;
                               for (const auto& v : s.variables()) start.push_back(v.start);
                               return array_of(start, {static_cast<py::ssize_t>(start.size())});
                             },
                             "The design's start point (float64 array, physical units).")
      .def_property_readonly("constraint_names", &StudyFacade::constraint_names,
                             "The [[constraint]] names, in the order of Evaluation.constraints' columns.")
      .def_property_readonly("reference", &StudyFacade::reference_controller,
                             "The [objective]'s reference controller, or ''.");
}

void add_study_runs(py::class_<StudyFacade>& study) {
  study
      .def("evaluate", &evaluate, py::arg("X") = py::none(), py::kw_only(), py::arg("controllers") = py::none(),
           py::arg("threads") = 0, py::arg("budget") = 1.0, R"doc(Evaluate a batch; returns an Evaluation.

evaluate(X)            X: n x d array of designs (physical units, the order of
                       Study.variables): each row sets the design variables of the
                       designed controller, run on Study.design_scenarios and scored
                       (objective, constraints, feasible) exactly as `hydroride optimize`
                       scores a point. The reference design is evaluated once per Study.
evaluate()             the study's controllers on the study's truck, on every scenario:
evaluate(controllers=[...])   the numbers of `hydroride simulate`'s metrics.json.

threads: worker threads (0: all cores; at most 4 x the machine's cores, at least 8).
The GIL is released while the batch runs.
budget: the factor on the work limits (docs/limits.md): a batch estimated past them
(runs, core-seconds, the memory of its candidates and cells) raises ValueError first.
Raises ValueError for an X that is not n x d, or holds a NaN or a value outside its
variable's bounds (naming the row and the variable), or for X on a study without design
variables.
)doc")
      .def_property_readonly("sample_inputs", &StudyFacade::sample_input_names,
                             "The inputs of a sensitivity or uncertainty study's samples, in the order of "
                             "evaluate_samples' columns: the design variables (as unit coordinates) when the "
                             "analysis varies them, then each [uncertain.<name>]; [] for another study.")
      .def("evaluate_samples", &evaluate_samples, py::arg("X"), py::kw_only(), py::arg("threads") = 0,
           py::arg("budget") = 1.0, R"doc(Evaluate samples of a sensitivity or uncertainty study.

evaluate_samples(X)    X: n x len(Study.sample_inputs) array, each row a sample exactly as
                       `hydroride sensitivity` or `hydroride uncertainty` records it in
                       evaluations.csv: the design variables as their unit coordinate in
                       [0, 1] (a log variable evenly in log) when the analysis varies them,
                       then each uncertain parameter's value. Each row runs on the study's
                       [optimize] scenarios; returns an Evaluation whose metrics, status and
                       outputs (the obj_<output> columns) are that file's, bit for bit.

threads, budget: as evaluate(). Raises ValueError for an X that is not n x d, or holds a
value outside its input's range (naming the row and the input), or on a study without
[uncertain.<name>] tables.
)doc")
      .def("simulate", &simulate, py::arg("design") = py::none(), py::kw_only(), py::arg("scenario") = py::none(),
           py::arg("controller") = py::none(), py::arg("record_every") = 1, R"doc(One run's time series.

simulate(design=None, scenario=None, controller=None, record_every=1)
    design       one value per design variable (the designed controller with them set),
                 or None: the study's controller `controller` on the study's truck.
    scenario     a scenario of the study (default: its first).
    controller   a controller of the study (default: the designed one, or the first).
    record_every keep every n-th step.
Returns a dict of float64 arrays keyed by the columns of `hydroride simulate
--timeseries` (units in the names: time_s, heave_acc_mps2, ...,
front_left_strut_force_N, ...). A run that is
not ok warns (RuntimeWarning) and its series stops where it did. The GIL is released.
)doc")
      .def("__repr__", [](const StudyFacade& s) {
        return "<hydroride.Study '" + s.path() + "': " + std::to_string(s.study().controllers.size()) +
               " controllers, " + std::to_string(s.study().scenarios.size()) + " scenarios, " +
               std::to_string(s.variables().size()) + " design variables>";
      });
}

void bind_study(py::module_& m) {
  py::class_<StudyFacade> study(m, "Study", R"doc(A study file, layered over the embedded reference truck.

Study(path, sets=None)

    path   the study file (TOML), e.g. "studies/paper.toml".
    sets   {"dotted.key": value} overrides, as `--set key=value` on the command line:
           numbers, bools, strings (taken as the command line's text) or lists.
           E.g. {"scenario.class_c_50kmh.duration_s": 6, "strut.front.precharge_Pa": 3.1e6}.

A study with an [optimize] table (and its [design.<name>], [objective] and [[constraint]]
tables, as `hydroride optimize` reads them) has design variables; evaluate(X) runs
designs of its designed controller. Any study runs its controllers: evaluate().

Raises ValueError with the command line's one-line message for a missing file, an
unknown key, a bad value.
)doc");
  add_study_properties(study);
  add_study_runs(study);
}

void bind_road_and_strut(py::module_& m) {
  m.def("road", &road, py::kw_only(), py::arg("profile") = py::none(), py::arg("road_class") = py::none(),
        py::arg("level") = py::none(), py::arg("method") = py::none(), py::arg("length_m") = py::none(),
        py::arg("dx_m") = py::none(), py::arg("x_start_m") = py::none(), py::arg("seed") = py::none(),
        py::arg("track_m") = py::none(), py::arg("coherence_k") = py::none(),
        py::arg("n_min_cycles_per_m") = py::none(), py::arg("n_max_cycles_per_m") = py::none(),
        py::arg("harmonics") = py::none(), py::arg("track_correlation") = py::none(),
        py::arg("envelope_m") = py::none(), py::arg("blend_m") = py::none(), py::arg("height_m") = py::none(),
        py::arg("wavelength_m") = py::none(), py::arg("start_m") = py::none(),
        R"doc(A road profile: the data of `hydroride road`, as a dict of float64 arrays
x_m, z_left_m, z_right_m (heights in m, up +). Keyword arguments (None: the command
line's default; each is one of that command's options, named there as in study
files: --road, --road-class, --bump-height-m, ..., see docs/commands.md):

    profile='iso8608'       or 'long-slope' (the bump of docs/model.md 4.2)
    road_class='C'          ISO 8608 class A..H          (iso8608)
    level='mean'            'lower' | 'mean' | 'upper'   (iso8608)
    method='harmonic'       or 'filtered-noise'          (iso8608)
    length_m=1000, dx_m=0.05, x_start_m=0
    seed=1                                                (iso8608)
    track_m=5.3, coherence_k=0.5, n_min_cycles_per_m=0.011, n_max_cycles_per_m=2.83,
    harmonics=0 (automatic)                               (harmonic)
    track_correlation=0                                   (filtered-noise)
    envelope_m=0 (tyre contact length; 0: none), blend_m=0 (0: none)
    height_m=0.12, wavelength_m=4, start_m=20             (long-slope)

Raises ValueError for a bad value, or an option the chosen profile or method would
ignore, with the command's message in Python's spelling.
)doc");

  m.def("strut_curve", &strut_curve, py::arg("axle"), py::arg("curve") = "force-velocity", py::kw_only(),
        py::arg("truck") = py::none(), py::arg("sets") = py::none(), py::arg("openings") = py::none(),
        py::arg("load_case") = py::none(), py::arg("velocity_max_mps") = py::none(), py::arg("points") = py::none(),
        R"doc(One axle's strut: the data of `hydroride strut`.

strut_curve(axle, curve='force-velocity', *, truck=None, sets=None, openings=None,
            load_case=None, velocity_max_mps=None, points=None)
    axle              'front' or 'rear'
    curve             'force-velocity': velocity_m_per_s and force_N_opening_<x_e>, the
                      damper force [N] per valve opening (> 0 when the strut shortens);
                      'force-stroke': stroke_m, gas_force_N, gas_pressure_Pa,
                      spring_rate_Npm, stop_force_N over the free stroke and 10 % into
                      each stop, at rest.
    truck, sets       a truck file (default: the embedded reference truck) and overrides
    openings          valve openings for force-velocity (default 0.05, 0.25, 0.5, 0.75, 1)
    load_case         the load case whose static state the curve uses (default 'loaded')
    velocity_max_mps  the sweep -v..v (default 1.5); points: rows (default 301)
Returns a dict: 'columns' (dict of float64 arrays, the CSV's columns), 'load_cases'
(a dict per load case: name, load_N, feasible, reason, static_stroke_m, stroke_use,
spring_rate_Npm, strut_frequency_Hz, series_frequency_Hz), 'table', 'feasible' (False
when infeasible in every load case, where the command exits 2) and 'infeasible_reason'.
)doc");
}

}  // namespace

PYBIND11_MODULE(hydroride, m) {
  // The version and commit of the build, as `hydroride --version` prints them.
  m.attr("__version__") = hydroride::studies::project_version();
  m.attr("build_commit") = hydroride::studies::build_commit();
  m.doc() = R"doc(hydroride: the semi-active hydro-pneumatic suspension of a mining truck, from Python.

The engine of the `hydroride` command (C++), batch-first: load a study, evaluate a
batch of designs into numpy arrays, hand `Study.evaluate` to an optimiser, read one
run's time series. The numbers are the command line's, bit for bit.

    import numpy as np, hydroride
    study = hydroride.Study("studies/tune_gains.toml",
                            sets={"scenario.class_c_50kmh.duration_s": 10})
    study.variables                       # names, bounds, scales, keys
    X = np.array([[3e5, 6e5, 1.0, 1.0]])  # physical units, the study's variable order
    r = study.evaluate(X)                 # r.metrics: n x scenarios x metrics
    r.objective, r.constraints, r.feasible
    series = study.simulate(X[0], scenario="class_c_50kmh")   # dict of numpy arrays

Bad input (a study file, a key, a value, the shape of X) raises ValueError with the
command line's one-line message. Long calls release the GIL.
)doc";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  bind_design_variable(m);
  bind_evaluation(m);
  bind_study(m);
  bind_road_and_strut(m);
}
