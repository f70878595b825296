// SPDX-License-Identifier: BSD-3-Clause
// module.cpp — the extension `nrtrack._nrtrack` (docs/python.md): libs/run's run, the vehicle
// models and the plugin list for Python. Options are the CLI's own keys and checks
// (set_simulate_option); results are the CLI's JSON object as Python values plus the log's columns
// as NumPy arrays. nrtrack/__init__.py makes the user-facing API of these.
#include <nrtrack/run/platform.hpp>
#include <nrtrack/run/resolve.hpp>
#include <nrtrack/run/simulate_run.hpp>
#include <nrtrack/runlog/csv_names.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <yaml-cpp/yaml.h>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace nrtrack;

namespace {

// The binary finds its plugins and configs beside itself; the module, in the build tree, beside
// it the same way (build/python/nrtrack -> build/lib/nrtrack/plugins, build/share/nrtrack/configs).
// Installed, the loader's and the config search's install folders hold them, as for the binary.
fs::path module_dir() {
  Dl_info info{};
  dladdr(reinterpret_cast<void*>(&module_dir), &info);
  return fs::path(info.dli_fname ? info.dli_fname : ".").parent_path();
}

std::vector<std::string> build_tree_plugin_dirs() {
  std::error_code ec;
  const fs::path dir = (module_dir() / NRTRACK_PY_PLUGINS_FROM_MODULE).lexically_normal();
  return fs::is_directory(dir, ec) ? std::vector<std::string>{dir.string()} : std::vector<std::string>{};
}

// $NRTRACK_CONFIG_PATH comes first, as for the binary; the build tree's configs follow it.
void add_build_tree_configs() {
  std::error_code ec;
  const fs::path dir = (module_dir() / NRTRACK_PY_CONFIGS_FROM_MODULE).lexically_normal();
  if (!fs::is_directory(dir, ec)) return;
  const char* given = std::getenv("NRTRACK_CONFIG_PATH");
  const std::string path = given && *given ? std::string(given) + ":" + dir.string() : dir.string();
  ::setenv("NRTRACK_CONFIG_PATH", path.c_str(), 1);
}

// One registry per plugin-folder list, opened once and kept (instances made from it live in Python
// objects, which may outlast any scope here).
const plugins::Registry& registry(const std::vector<std::string>& plugin_dirs) {
  static auto* cache = new std::map<std::vector<std::string>, std::unique_ptr<plugins::Registry>>();
  auto& r = (*cache)[plugin_dirs];
  if (!r) {
    std::vector<std::string> dirs = plugin_dirs;
    for (auto& d : build_tree_plugin_dirs()) dirs.push_back(d);
    r = cli::open_registry(dirs);
  }
  return *r;
}

// A keyword's value as the YAML a suite file would hold: a scalar, or a list for sequences; a dict
// ({"alpha": [20, 20, 20, 10]}) is the KEY=VALUE list of --set.
std::string scalar_text(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) return py::repr(v).cast<std::string>();
  if (py::hasattr(v, "__float__") && !py::hasattr(v, "__len__"))  // NumPy scalars
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(v))).cast<std::string>();
  if (py::isinstance<py::sequence>(v) || py::hasattr(v, "tolist")) {
    std::string joined;
    for (const auto& item : py::iter(v)) joined += (joined.empty() ? "" : ",") + scalar_text(item);
    return joined;
  }
  throw py::type_error("expected a string, a number or a list of them, got " +
                       py::str(v.get_type().attr("__name__")).cast<std::string>());
}

YAML::Node yaml_of(const py::handle& v) {
  if (py::isinstance<py::dict>(v)) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto& [k, value] : v.cast<py::dict>())
      list.push_back(py::str(k).cast<std::string>() + "=" + scalar_text(value));
    return list;
  }
  if (!py::isinstance<py::str>(v) && (py::isinstance<py::sequence>(v) || py::hasattr(v, "tolist"))) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto& item : py::iter(v)) list.push_back(scalar_text(item));
    return list;
  }
  return YAML::Node(scalar_text(v));
}

// Python spells the options with underscores (plant_step=2); the CLI and suite files with dashes.
std::string option_key(std::string name) {
  for (auto& c : name)
    if (c == '_') c = '-';
  return name;
}

py::object python_of(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = python_of(v);
      return std::move(d);
    }
    case nlohmann::ordered_json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(python_of(v));
      return std::move(l);
    }
    case nlohmann::ordered_json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::ordered_json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::ordered_json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::ordered_json::value_t::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

template <class T, class Get>
py::array_t<T> column(size_t rows, Get get) {
  py::array_t<T> a(static_cast<py::ssize_t>(rows));
  T* p = a.mutable_data();
  for (size_t r = 0; r < rows; ++r) p[r] = get(r);
  return a;
}

// The log's columns, named and ordered as in its CSV (docs/log-format.md).
py::dict columns_of(const runlog::RunLog& log) {
  py::dict c;
  const size_t rows = log.rows();
  const int nx = log.nx(), nu = log.nu();
  c[runlog::kTimeColumn] = column<double>(rows, [&](size_t r) { return log.t[r]; });
  for (int i = 0; i < nx; ++i)
    c[py::str(log.state_names[i])] = column<double>(rows, [&](size_t r) { return log.x[r * nx + i]; });
  for (int i = 0; i < nu; ++i)
    c[py::str(log.input_names[i])] = column<double>(rows, [&](size_t r) { return log.u[r * nu + i]; });
  for (int i = 0; i < 4; ++i)
    c[runlog::kTrailingColumns[i]] = column<double>(rows, [&](size_t r) { return log.ref[r * 4 + i]; });
  c[runlog::kTrailingColumns[4]] = column<int64_t>(rows, [&](size_t r) { return log.solve_ns[r]; });
  c[runlog::kTrailingColumns[5]] = column<uint32_t>(rows, [&](size_t r) { return log.flags[r]; });
  return c;
}

// Raised with the Python error already set (KeyboardInterrupt) from a progress call.
struct Interrupted {};

// (the `simulate --json` object, the log's columns, the log's metadata)
py::tuple simulate(const py::dict& kwargs, const std::vector<std::string>& plugin_dirs) {
  cli::SimulateOptions o;
  std::string platform_spec;
  for (const auto& [name, value] : kwargs) {
    const std::string key = option_key(py::str(name).cast<std::string>());
    if (key == "platform") {
      platform_spec = py::str(value).cast<std::string>();
      continue;
    }
    try {
      const std::string where = "simulate(" + py::str(name).cast<std::string>() + "=...)";
      cli::set_simulate_option(o, key, yaml_of(value), where);
    } catch (const nrtrack::Error& e) {
      if (!e.key.empty()) throw;
      throw nrtrack::Error(e.what(), e.kind, key);  // the keyword it is about, for the exception's .key
    }
  }
  const auto& reg = registry(plugin_dirs);
  std::optional<cli::Platform> platform;
  if (!platform_spec.empty() && platform_spec != "none") platform = cli::load_platform(platform_spec);
  cli::RunOutput out;
  try {
    py::gil_scoped_release unlocked;
    // Now and then (every simulated second at most), a pending Ctrl-C stops the run.
    const auto check_signals = [](double, double) {
      py::gil_scoped_acquire locked;
      if (PyErr_CheckSignals() != 0) throw Interrupted{};
    };
    out = cli::simulate_run(o, reg, platform ? &*platform : nullptr, check_signals);
  } catch (const Interrupted&) {
    throw py::error_already_set();
  }
  if (out.diverged) PyErr_WarnEx(PyExc_RuntimeWarning, ("the run stopped early: " + out.message).c_str(), 1);
  py::dict metadata;
  for (const auto& [k, v] : out.log.metadata) metadata[py::str(k)] = py::str(v);
  return py::make_tuple(python_of(cli::run_json_tree(out)), columns_of(out.log), metadata);
}

// A vehicle model: f(x, u) and its exact Jacobians, as `nrtrack model eval`.
class Model {
 public:
  Model(const std::string& vehicle, const std::vector<std::string>& sets,
        const std::vector<std::string>& plugin_dirs)
      : setup_(cli::make_vehicle(registry(plugin_dirs), vehicle, sets)) {}

  int nx() const { return setup_.vehicle.nx(); }
  int nu() const { return setup_.vehicle.nu(); }
  std::string name() const { return setup_.vehicle.name(); }

  py::array_t<double> f(const std::vector<double>& x, const std::vector<double>& u) const {
    check(x, u);
    py::array_t<double> xdot(nx());
    setup_.vehicle.f(x.data(), u.data(), xdot.mutable_data());
    return xdot;
  }
  // (df/dx as nx x nx, df/du as nx x nu), row i the derivative of state i.
  py::tuple jacobians(const std::vector<double>& x, const std::vector<double>& u) const {
    check(x, u);
    const int n = nx(), m = nu();
    std::vector<double> xdot(n), a(n * n), b(n * m);
    setup_.vehicle.jacobian(x.data(), u.data(), xdot.data(), a.data(), b.data());  // column-major
    py::array_t<double> A({n, n}), B({n, m});
    auto pa = A.mutable_unchecked<2>();
    auto pb = B.mutable_unchecked<2>();
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) pa(r, c) = a[c * n + r];
      for (int c = 0; c < m; ++c) pb(r, c) = b[c * n + r];
    }
    return py::make_tuple(A, B);
  }

 private:
  void check(const std::vector<double>& x, const std::vector<double>& u) const {
    if (static_cast<int>(x.size()) != nx() || static_cast<int>(u.size()) != nu())
      throw py::value_error(name() + ": x needs " + std::to_string(nx()) + " values and u " +
                            std::to_string(nu()) + " (got " + std::to_string(x.size()) + " and " +
                            std::to_string(u.size()) + ")");
  }
  cli::VehicleSetup setup_;
};

py::list plugin_list(const std::vector<std::string>& plugin_dirs) {
  py::list out;
  for (const auto& p : registry(plugin_dirs).plugins()) {
    py::dict d;
    d["name"] = p.desc->name;
    d["kind"] = p.desc->kind == NRTRACK_KIND_VEHICLE ? "vehicle" : "controller";
    d["version"] = p.desc->version;
    d["path"] = p.path;
    d["description"] = p.desc->description ? p.desc->description : "";
    out.append(d);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_nrtrack, m) {
  m.doc() = "nrtrack's runs, models and plugins (docs/python.md); use the package `nrtrack`.";
  add_build_tree_configs();
  // The CLI's exit codes as Python's exceptions: bad input (2) ValueError, an unwritable output (3)
  // OSError, a failed run (1) RuntimeError; the message is the CLI's error line.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const plugins::PluginError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());  // a plugin call that failed, as main.cpp says
    } catch (const nrtrack::Error& e) {
      PyObject* type = e.kind == ErrorKind::kBadInput ? PyExc_ValueError
                       : e.kind == ErrorKind::kOutput ? PyExc_OSError
                                                      : PyExc_RuntimeError;
      // The exception carries the key, option or file the message names (.key, None if unknown).
      py::object error = py::reinterpret_borrow<py::object>(type)(e.what());
      error.attr("key") = e.key.empty() ? py::none() : py::object(py::str(e.key));
      PyErr_SetObject(type, error.ptr());
    }
  });
  m.def("simulate", &simulate, py::arg("options"), py::arg("plugin_dirs"));
  m.def("plugins", &plugin_list, py::arg("plugin_dirs"));
  py::class_<Model>(m, "Model")
      .def(py::init<const std::string&, const std::vector<std::string>&, const std::vector<std::string>&>(),
           py::arg("vehicle"), py::arg("vehicle_set"), py::arg("plugin_dirs"))
      .def_property_readonly("nx", &Model::nx)
      .def_property_readonly("nu", &Model::nu)
      .def_property_readonly("name", &Model::name)
      .def("f", &Model::f, py::arg("x"), py::arg("u"))
      .def("jacobians", &Model::jacobians, py::arg("x"), py::arg("u"));
}
