// The Python module `offroad` (pybind11, NumPy): the tyre table, a scenario's run, a study's sweep
// and the input check of the command line, as functions that return NumPy arrays and dicts. Each
// one goes through the same C++ as its command (`offroad tyre`, `run`, `sweep`, `check`), so that
// the values are the command's to the last digit; bad input raises offroad.InputError, carrying
// the parts of the C++ InputError. Long work runs with the GIL released (bindings/python/gil.h).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bindings/python/gil.h"
#include "scenarios/commands/study_command.h"
#include "scenarios/commands/tyre_command.h"
#include "scenarios/io/yaml_reader.h"
#include "scenarios/commands/tyre_table.h"
#include "scenarios/io/input_error.h"
#include "scenarios/io/units.h"
#include "scenarios/io/value_list.h"
#include "scenarios/io/version.h"
#include "scenarios/run/outputs.h"
#include "scenarios/run/runner.h"
#include "scenarios/run/study_run.h"
#include "scenarios/spec/compiled_scenario.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/provenance.h"
#include "tyre/model_registry.h"
#include "tyre/tyre_model.h"

namespace py = pybind11;
namespace sc = offroad::scenarios;
namespace ty = offroad::tyre;

namespace {

// ---------------------------------------------------------------------------------------------
// offroad.InputError

PyObject* input_error_type = nullptr;  // created at import, kept for the module's life

// "file:line:column", "file:line" or "file" into its parts; the places that are not a file
// ("offroad" and "offroad.*" for an option or argument, "--set KEY" for an override) have none.
struct Place {
  std::optional<std::string> file;
  std::optional<long> line, column;
};

std::optional<long> whole_number(std::string_view t) {
  if (t.empty() || t.size() > 12) return std::nullopt;
  long v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc{} || r.ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

Place parse_where(const std::string& where) {
  if (where.empty() || where == "offroad" || where.rfind("offroad.", 0) == 0 || where.rfind("--", 0) == 0) return {};
  Place p;
  std::string_view rest = where;
  std::vector<long> numbers;  // from the end: column, then line
  while (numbers.size() < 2) {
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string_view::npos) break;
    const std::optional<long> n = whole_number(rest.substr(colon + 1));
    if (!n) break;
    numbers.push_back(*n);
    rest = rest.substr(0, colon);
  }
  p.file = std::string(rest);
  if (numbers.size() == 2) {
    p.line = numbers[1];
    p.column = numbers[0];
  } else if (numbers.size() == 1) {
    p.line = numbers[0];
  }
  return p;
}

py::object optional_text(const std::optional<std::string>& s) { return s ? py::object(py::str(*s)) : py::object(py::none()); }

void raise_input_error(const sc::InputError& e) {
  py::object type = py::reinterpret_borrow<py::object>(input_error_type);
  py::object error = type(py::str(e.what()));
  const Place p = parse_where(e.where());
  error.attr("where") = py::str(e.where());
  error.attr("file") = optional_text(p.file);
  error.attr("line") = p.line ? py::object(py::int_(*p.line)) : py::object(py::none());
  error.attr("column") = p.column ? py::object(py::int_(*p.column)) : py::object(py::none());
  error.attr("key") = e.key().empty() ? py::object(py::none()) : py::object(py::str(e.key()));
  error.attr("value") = optional_text(e.value());
  error.attr("rule") = py::str(e.rule());
  PyErr_SetObject(input_error_type, error.ptr());
}

// ---------------------------------------------------------------------------------------------
// Arguments

// A value of set={...} as the command line's text: text as it is, numbers as Python writes them
// (the shortest text that reads back as the same float), booleans as true/false.
std::string value_text(const std::string& where, const std::string& key, const py::handle& v) {
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) return py::repr(v).cast<std::string>();
  throw sc::InputError(where, key, py::repr(v).cast<std::string>(), "must be text or a number");
}

// A path argument: text or any os.PathLike (pathlib.Path).
std::string path_text(const py::handle& p) {
  const py::object text = py::module_::import("os").attr("fspath")(p);
  if (!py::isinstance<py::str>(text)) throw py::type_error("a path must be text or os.PathLike of text");
  return text.cast<std::string>();
}
std::optional<std::string> optional_path(const py::object& p) {
  if (p.is_none()) return std::nullopt;
  return path_text(p);
}

// set={"KEY": value, ...} as the command line's overrides: each key checked, each value as its text.
std::vector<sc::Override> set_overrides(const std::string& where, const py::dict& set) {
  std::vector<sc::Override> overrides;
  for (const auto& [k, v] : set) {
    if (!py::isinstance<py::str>(k)) throw sc::InputError(where, "set", py::repr(k).cast<std::string>(), "keys must be text");
    const std::string key = k.cast<std::string>();
    if (key.empty() || key.find('=') != std::string::npos)
      throw sc::InputError(where, "set", key, "a key must be a dotted name without '=', e.g. duration or tractor.mass");
    overrides.push_back({key, value_text(where, key, v)});
  }
  return overrides;
}

// The same as the KEY=VALUE texts of `--set` (`offroad tyre`'s tyre.KEY and soil.KEY).
std::vector<std::string> set_texts(const std::string& where, const py::dict& set) {
  std::vector<std::string> texts;
  for (const sc::Override& o : set_overrides(where, set)) texts.push_back(o.path + "=" + o.value);
  return texts;
}

// ---------------------------------------------------------------------------------------------
// offroad.tyre

// load, slip, alpha: each argument's rule (tyre::OperatingPointRanges, as `offroad tyre` checks) and unit.
struct PointArgument {
  const char* name;
  ty::Range range;
  sc::Dimension dimension;
};
const PointArgument kPointArguments[3] = {{"load", ty::OperatingPointRanges::load_N, sc::dim::force},
                                          {"slip", ty::OperatingPointRanges::slip, sc::dim::none},
                                          {"alpha", ty::OperatingPointRanges::slip_angle_rad, sc::dim::angle}};

// Why a value (SI) breaks an argument's rule, in the command line's words ("1.5 must be in [-1, 1]").
std::optional<std::string> refusal(double v, const ty::Range& range, const sc::Dimension& d) {
  if (range.holds(v)) return std::nullopt;
  return sc::Rule(range).broken_by(v, d);
}

py::dict tyre_table(const std::string& model, const py::object& tyre_path, const py::object& soil_path, py::object load,
                    py::object slip, py::object alpha, double speed, const py::dict& set) {
  const std::string where = "offroad.tyre";
  const std::string tyre_name = path_text(tyre_path), soil_name = path_text(soil_path);
  const ty::ModelInfo& info = sc::model_named(model, sc::Origin{where, "model"});
  const sc::TyreSoilOverrides sets = sc::split_tyre_soil_overrides(set_texts(where, set), where);
  const sc::Origin tyre_origin{where, "tyre"}, soil_origin{where, "soil"};
  const ty::TyreSpec spec = sc::load_tyre(tyre_name, sets.tyre, &tyre_origin);
  const ty::Soil soil = sc::load_soil(soil_name, sets.soil, &soil_origin);
  if (const std::optional<std::string> why = refusal(speed, ty::OperatingPointRanges::speed_mps, sc::dim::speed))
    throw sc::InputError(where, "speed", sc::number_text(speed), *why);
  const std::unique_ptr<ty::TyreModel> tyre_model = sc::make_model_on(info, spec, soil, sc::Origin{where, "model"});

  // load, slip and alpha broadcast together (NumPy's rules), then each a contiguous copy of doubles.
  py::module_ np = py::module_::import("numpy");
  if (load.is_none()) load = py::float_(sc::parse_value_list("--load", sc::TyreCommandOptions{}.loads, sc::dim::force).at(0));
  const py::tuple broadcast = np.attr("broadcast_arrays")(np.attr("asarray")(load, "float64"),
                                                          np.attr("asarray")(slip, "float64"),
                                                          np.attr("asarray")(alpha, "float64"));
  using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Doubles inputs[3] = {Doubles::ensure(broadcast[0]), Doubles::ensure(broadcast[1]), Doubles::ensure(broadcast[2])};
  const py::tuple shape = broadcast[0].attr("shape");
  const std::size_t n = static_cast<std::size_t>(inputs[0].size());
  std::vector<py::ssize_t> dims;
  for (const py::handle& d : shape) dims.push_back(d.cast<py::ssize_t>());

  constexpr std::size_t kColumns = std::size(sc::kTyreTableColumns);
  std::vector<py::array_t<double>> outputs;
  std::vector<double*> out;
  for (std::size_t c = 0; c < kColumns; ++c) {
    outputs.emplace_back(dims);
    out.push_back(outputs.back().mutable_data());
  }
  py::array_t<std::uint8_t> status_codes(dims);
  std::uint8_t* status = status_codes.mutable_data();
  const double* in[3] = {inputs[0].data(), inputs[1].data(), inputs[2].data()};

  std::optional<sc::InputError> refused;
  {
    // The points are evaluated in C order (the last axis fastest), as one list through
    // tyre::evaluate_lines: a load outermost, slip, then slip angle grid gives `offroad tyre`'s
    // lines and its warm starts, hence its digits.
    py::gil_scoped_release release;
    std::vector<ty::OperatingPoint> points(n);
    for (std::size_t i = 0; i < n && !refused; ++i) {
      for (int q = 0; q < 3 && !refused; ++q) {
        const PointArgument& a = kPointArguments[q];
        if (const std::optional<std::string> why = refusal(in[q][i], a.range, a.dimension))
          refused.emplace(where, a.name, sc::number_text(in[q][i]),
                          *why + (n > 1 ? " (at flat index " + std::to_string(i) + ")" : ""));
      }
      points[i] = ty::OperatingPoint{in[1][i], in[2][i], in[0][i], speed};
    }
    if (!refused) {
      std::vector<ty::TyreForces> forces(n);
      ty::evaluate_lines(*tyre_model, points, forces);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < kColumns; ++c) out[c][i] = sc::kTyreTableColumns[c].value(points[i], forces[i]).value_or(nan);
        status[i] = static_cast<std::uint8_t>(forces[i].status);
      }
    }
  }
  if (refused) throw *refused;

  // The status codes, turned into their names in one NumPy take: names[code].
  constexpr ty::SolveStatus kStatuses[] = {ty::SolveStatus::ok, ty::SolveStatus::not_converged, ty::SolveStatus::no_bracket};
  py::list status_names(std::size(kStatuses));
  for (ty::SolveStatus s : kStatuses) status_names[static_cast<std::size_t>(s)] = py::str(std::string(ty::to_string(s)));
  py::dict result;
  result["model"] = py::str(std::string(info.name));
  for (std::size_t c = 0; c < kColumns; ++c) result[py::str(std::string(sc::kTyreTableColumns[c].name))] = outputs[c];
  result["soil"] = py::str(soil.name);
  result["status"] = np.attr("array")(status_names)[status_codes];
  return result;
}

// ---------------------------------------------------------------------------------------------
// offroad.run

// A YAML scalar as Python reads YAML 1.2's core schema: quoted text stays text; plain null, ~ and
// nothing are None, true/false booleans, integers and floats (also .nan, .inf) numbers.
py::object scalar_object(const YAML::Node& node) {
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return py::str(s);  // quoted
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return py::none();
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return py::float_(std::numeric_limits<double>::quiet_NaN());
  for (const char* sign : {"", "+", "-"})
    for (const char* inf : {".inf", ".Inf", ".INF"})
      if (s == std::string(sign) + inf)
        return py::float_(sign[0] == '-' ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity());
  const char* b = s.data();
  const char* e = s.data() + s.size();
  const char* digits = (*b == '+' || *b == '-') ? b + 1 : b;
  if (digits < e && std::all_of(digits, e, [](char c) { return c >= '0' && c <= '9'; }))
    return py::reinterpret_steal<py::object>(PyLong_FromString(s.c_str(), nullptr, 10));
  double v = 0.0;
  const auto r = std::from_chars(*b == '+' ? b + 1 : b, e, v);  // from_chars takes no '+'
  const bool numeric_chars = std::all_of(b, e, [](char c) { return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-'; });
  if (numeric_chars && r.ec == std::errc{} && r.ptr == e) return py::float_(v);
  return py::str(s);
}

py::object yaml_object(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : node) d[scalar_object(kv.first)] = yaml_object(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const YAML::Node& item : node) l.append(yaml_object(item));
      return l;
    }
    case YAML::NodeType::Scalar: return scalar_object(node);
    default: return py::none();
  }
}

py::tuple run(const py::object& path_arg, const py::dict& set, const py::object& video_arg, const py::object& out_arg) {
  const std::string path = path_text(path_arg);
  const std::optional<std::string> video = optional_path(video_arg), out = optional_path(out_arg);
  const std::vector<sc::Override> overrides = set_overrides("offroad.run", set);
  std::atomic<bool> interrupt{false};
  sc::InMemoryTimeSeries series;
  sc::RunSummary summary;
  std::string summary_text;
  offroad::python::run_interruptibly(interrupt, [&] {
    const sc::CompiledScenario compiled = sc::compile_scenario(path, overrides);
    sc::RunOptions options;
    options.out_dir = out.value_or("");
    options.video_path = video.value_or("");
    options.interrupt = &interrupt;
    options.series = &series;
    summary = sc::run_scenario(compiled, options);
    summary_text = sc::summary_yaml(summary) + sc::provenance_yaml(compiled);  // summary.yaml's text
  });
  if (summary.interrupted) {  // the flag set without a signal's exception: still an interrupt
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  py::dict columns;
  for (std::size_t c = 0; c < series.columns.size(); ++c) {
    const std::vector<double>& v = series.values[c];
    columns[py::str(series.columns[c])] = py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
  }
  return py::make_tuple(columns, yaml_object(YAML::Load(summary_text)));
}

// ---------------------------------------------------------------------------------------------
// offroad.sweep

std::optional<double> number_cell(const std::string& cell) {
  double v = 0.0;
  const char* b = cell.data();
  const char* e = b + cell.size();
  const auto r = std::from_chars(b, e, v);
  if (cell.empty() || r.ec != std::errc{} || r.ptr != e) return std::nullopt;
  return v;
}

py::dict sweep(const py::object& path_arg, int jobs) {
  const std::string path = path_text(path_arg);
  std::atomic<bool> interrupt{false};
  sc::StudyResults results;
  offroad::python::run_interruptibly(interrupt, [&] { results = sc::run_study(path, jobs, &interrupt, sc::Origin{"offroad.sweep", "jobs"}); });
  if (results.interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  const std::vector<std::string> columns = sc::results_columns(results.study);
  std::vector<std::vector<std::string>> cells;
  for (const sc::ResultRow& r : results.rows) cells.push_back(sc::result_cells(r));
  // case, the grid's keys, stop_reason, the metrics (sc::results_columns).
  const std::size_t grid_end = 1 + results.study.grid.size();
  const std::size_t stop_reason = grid_end;
  py::dict table;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const bool metric = c > stop_reason;
    bool numeric = c != stop_reason;
    for (const auto& row : cells)
      if (!number_cell(row[c]) && !(metric && row[c].empty())) numeric = false;
    if (c == 0) {
      py::array_t<std::int64_t> a(static_cast<py::ssize_t>(cells.size()));
      for (std::size_t i = 0; i < cells.size(); ++i) a.mutable_data()[i] = static_cast<std::int64_t>(results.rows[i].number);
      table[py::str(columns[c])] = a;
    } else if (numeric) {
      py::array_t<double> a(static_cast<py::ssize_t>(cells.size()));
      for (std::size_t i = 0; i < cells.size(); ++i)
        a.mutable_data()[i] = number_cell(cells[i][c]).value_or(std::numeric_limits<double>::quiet_NaN());
      table[py::str(columns[c])] = a;
    } else {
      py::list l;
      for (const auto& row : cells) l.append(py::str(row[c]));
      table[py::str(columns[c])] = l;
    }
  }
  return table;
}

std::string check(const py::object& path_arg) {
  const std::string path = path_text(path_arg);
  const py::gil_scoped_release release;
  return sc::check_any_file(path);
}

}  // namespace

PYBIND11_MODULE(offroad, m) {
  m.doc() =
      "The off-road tractor simulator's tyre-soil models, scenario runs and studies from Python.\n\n"
      "Every quantity is in SI units (N, m, s, rad, m/s) unless its name says otherwise (slip_angle_deg). The\n"
      "functions give what the command line writes: tyre() the columns of `offroad tyre --out`, run() those of\n"
      "timeseries.csv and the content of summary.yaml, sweep() results.csv, check() what `offroad check` says.\n"
      "Bad input raises offroad.InputError (a ValueError) with file, line, column, key, value and rule.";
  m.attr("__version__") = py::str(std::string(sc::program_version()));

  py::dict error_namespace;
  input_error_type = PyErr_NewExceptionWithDoc(
      "offroad.InputError",
      "Bad input: a file, a key or an argument that breaks a rule. A ValueError. Attributes:\n"
      "  where   the place as the command line prints it: 'file:line:column', '--set KEY', or 'offroad...'\n"
      "          for an argument\n"
      "  file, line, column   the parts of `where` (None where it has none; line and column are 1-based)\n"
      "  key     the key or argument (None when the error is about the file as a whole)\n"
      "  value   a bounded echo of the value given (None when there was none)\n"
      "  rule    the rule it breaks, in words\n"
      "str(error) is the command line's one-line message.",
      PyExc_ValueError, nullptr);
  if (input_error_type == nullptr) throw py::error_already_set();
  m.attr("InputError") = py::reinterpret_borrow<py::object>(input_error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sc::InputError& e) {
      raise_input_error(e);
    }
  });

  // Provenance names the process that made an output: the interpreter and its arguments.
  {
    py::module_ sys = py::module_::import("sys");
    std::vector<std::string> argv{sys.attr("executable").cast<std::string>()};
    for (const py::handle& a : sys.attr("argv")) argv.push_back(py::str(a).cast<std::string>());
    sc::set_command_line(argv);
  }

  const sc::TyreCommandOptions cli_defaults;
  m.def("tyre", &tyre_table, py::kw_only(), py::arg("model") = cli_defaults.model, py::arg("tyre") = py::str(cli_defaults.tyre),
        py::arg("soil") = py::str(cli_defaults.soil), py::arg("load") = py::none(), py::arg("slip") = 0.0, py::arg("alpha") = 0.0,
        py::arg("speed") = 1.0, py::arg("set") = py::dict(),
        R"(Steady-state forces of a tyre model on a soil, as `offroad tyre` tabulates them.

Arguments (keyword only):
  model  a model name (see `offroad tyre --help`; default spoke)
  tyre   a catalogue name or a path of a tyre file (default 7.50x18-table-4.1)
  soil   a catalogue name or a path of a soil file (default sandy-loam-table-4.1)
  load   vertical load W in N, > 0 (default 5200 N, `offroad tyre`'s)
  slip   slip s, eq. 4.8/4.9, in [-1, 1]: > 0 driving, < 0 braking, -1 a locked wheel (default 0)
  alpha  slip angle in rad, in (-pi/2, pi/2) (default 0); the result gives it back in degrees
  speed  forward speed of the wheel centre in m/s, >= 0 (default 1)
  set    overrides of the files, {"tyre.KEY": value, "soil.KEY": value}; a value is text as on the command
         line ("0.2 m", "4 kPa") or a number in the key's SI unit
load, slip and alpha are NumPy arrays or scalars and broadcast together (NumPy's rules). The points are
evaluated in C order with a warm start carried along each run of equal load and slip (tyre::evaluate_lines),
so a grid with load outermost, then slip, then alpha equals `offroad tyre`'s table to the last digit.

Returns a dict in the CSV's column order: model and soil (the names, text), and arrays of the broadcast shape:
load_N, slip, slip_angle_deg, Fx_N, Fy_N, Fz_N, Mz_Nm, rolling_resistance_N, sinkage_m, contact_length_m,
axle_torque_Nm (N, m, N m; NaN where the model does not define a quantity), and status ('ok',
'not converged', 'root not bracketed': tyre::to_string of the solver's status). Forces act on the tyre from the ground, Z up (tyre/tyre_model.h).
Raises InputError for an unknown model or file, a refused override, or a point out of its range.)");

  m.def("run", &run, py::arg("path"), py::kw_only(), py::arg("set") = py::dict(), py::arg("video") = py::none(),
        py::arg("out") = py::none(),
        R"(Compiles and runs a scenario file, as `offroad run` does.

Arguments:
  path   the scenario file
  set    overrides, {"KEY": value} as `--set KEY=VALUE` (e.g. {"duration": "5 s", "tractor.mass": 3500});
         a value is text with its unit, or a number in the key's SI unit
  video  an MP4 to write (needs ffmpeg), or None
  out    a folder for timeseries.csv, summary.yaml (and a terrain's state) as `offroad run --out` writes
         them (no plots), or None to write nothing

Returns (timeseries, summary): timeseries a dict of NumPy float arrays keyed by timeseries.csv's header, in
its order, each value as the CSV prints it (SI units, named in the column: time_s, x_m, heading_rad, ...);
summary summary.yaml's content as a dict (stop_reason, metrics, undefined, warnings, events, provenance, ...).
The run releases the GIL. Ctrl-C (KeyboardInterrupt) ends it cleanly: the run stops at its next step, files
given with out are left as `offroad run` leaves them when interrupted, and KeyboardInterrupt is raised.
Raises InputError for bad input (nothing is written then).)");

  m.def("sweep", &sweep, py::arg("path"), py::kw_only(), py::arg("jobs") = 1,
        R"(Runs every case of a study file on `jobs` threads (0: one a processor core), as `offroad sweep`.

Returns results.csv's table as a dict keyed by its header: case (int64 array), each grid key (a float array
when every value is a plain number, else a list of the values as written, e.g. '300 kg'), stop_reason (a list
of text), and each metric (float arrays in the metric's SI unit, NaN where a case has none). Nothing is
written. Releases the GIL; KeyboardInterrupt stops the cases and is raised. Raises InputError for bad input.)");

  m.def("check", &check, py::arg("path"),
        R"(Checks any offroad file (soil, tyre, tractor, trailer, implement, scenario, study) as `offroad check` does,
and returns its description, e.g. "soil 'dry-sand-lll'". Raises InputError for bad input.)");
}
