// bearing_fd: JournalBearing / ThrustBearing and their one-point solves. The result dictionaries have
// exactly the keys and values of `bullgear journal --format json` / `bullgear thrust --format json`
// (both come from bearing_fd/result_json.hpp); the package wraps them into result objects with
// numpy matrices (bullgear/__init__.py).
#include <cmath>
#include <numbers>

#include "bearing_fd/result_json.hpp"
#include "bindings.hpp"
#include "common/input_error.hpp"
#include "common/validate.hpp"
#include "py_support.hpp"

namespace bullgear::python {

using bearing_fd::JournalResult;
using bearing_fd::ThrustResult;

namespace {

// grid=(n1, n2) as the CLI's --grid N1xN2, with the CLI's limits.
void read_grid(const py::object& grid, long long lo1, long long hi1, long long lo2, long long hi2, const char* what1,
               const char* what2, int& n1, int& n2) {
  if (grid.is_none()) return;
  py::sequence s;
  try {
    s = grid.cast<py::sequence>();
  } catch (const py::cast_error&) {
    throw InputError("grid", "expected a pair of node counts (e.g. (72, 32))");
  }
  if (py::len(s) != 2) throw InputError("grid", "expected a pair of node counts, got " + std::to_string(py::len(s)) + " values");
  long long v1 = 0, v2 = 0;
  try {
    v1 = s[0].cast<long long>();
    v2 = s[1].cast<long long>();
  } catch (const py::cast_error&) {
    throw InputError("grid", "node counts must be integers");
  }
  n1 = check_int_range(std::string("grid (") + what1 + ")", v1, lo1, hi1);
  n2 = check_int_range(std::string("grid (") + what2 + ")", v2, lo2, hi2);
}

}  // namespace

std::pair<Json, std::string> bearing_json_from(const py::handle& o) {
  if (is_path_like(o)) {
    const std::string path = path_text(o);
    return {read_json_file(path), path};
  }
  if (py::isinstance<py::dict>(o)) return {py_to_json(o, "<dict>"), "<dict>"};
  throw InputError("bearing", "expected a path (str or os.PathLike) or a dict");
}

void bind_bearings(py::module_& m) {
  py::class_<PyJournalBearing>(m, "JournalBearing", "Journal bearing specification (bearing file, \"type\": \"journal\").")
      .def_static(
          "from_json",
          [](const py::object& o) {
            auto [j, source] = bearing_json_from(o);
            PyJournalBearing b{bearing_fd::journal_bearing_from_json(j, source), j, source};
            return b;
          },
          py::arg("path_or_dict"),
          "Reads and validates a journal bearing from a JSON file path or a dict (same keys as the file). Raises "
          "InputError naming the field.")
      .def_property_readonly("name", [](const PyJournalBearing& b) { return b.bearing.name; })
      .def_property_readonly("diameter_m", [](const PyJournalBearing& b) { return b.bearing.diameter_m; })
      .def_property_readonly("length_m", [](const PyJournalBearing& b) { return b.bearing.length_m; })
      .def_property_readonly("radial_clearance_m", [](const PyJournalBearing& b) { return b.bearing.radial_clearance_m; })
      .def_property_readonly("viscosity_pa_s", [](const PyJournalBearing& b) { return b.bearing.viscosity_pa_s; })
      .def_property_readonly("source", [](const PyJournalBearing& b) { return b.source; })
      .def("to_dict", [](const PyJournalBearing& b) { return json_to_py(b.json); },
           "The specification as given (a dict with the bearing file's keys).")
      .def(
          "_solve",
          [](const PyJournalBearing& b, double speed_rpm, double load_n, double load_angle_deg, const py::object& grid,
             const std::string& factorization) {
            check_range("speed_rpm", speed_rpm, Range::positive());
            check_range("load_n", load_n, Range::positive());
            check_range("load_angle_deg", load_angle_deg, Range::any());
            bearing_fd::JournalOptions o;
            read_grid(grid, 8, 4000, 2, 4000, "circumferential", "axial", o.n_circumferential, o.n_axial);
            // As the CLI's --factorization (docs/performance/journal.md): the film-block solver.
            if (factorization == "cholmod")
              o.factorization = bearing_fd::FvFactorization::cholmod;
            else if (factorization != "umfpack")
              throw InputError("factorization", "\"" + factorization + "\" is not one of \"umfpack\", \"cholmod\"");
            throw_if_invalid(o.validate());  // JournalOptions' ranges (the grid's message names "grid" above)
            JournalResult r;
            {
              py::gil_scoped_release release;
              r = bearing_fd::solve_journal(b.bearing, {speed_rpm, load_n, load_angle_deg * std::numbers::pi / 180.0}, o,
                                            nullptr);
            }
            if (!r.converged) {
              // As the CLI: a load beyond the capacity is an input to change (InputError), else a failure.
              if (r.capacity_n > 0.0) throw InputError("load_n", r.message);
              throw std::runtime_error("journal bearing " + b.bearing.name + ": " + r.message);
            }
            return json_to_py(bearing_fd::journal_result_json(r, b.bearing, speed_rpm, load_n, load_angle_deg));
          },
          py::arg("speed_rpm"), py::arg("load_n"), py::arg("load_angle_deg") = 0.0, py::arg("grid") = py::none(),
          py::arg("factorization") = "umfpack");

  py::class_<PyThrustBearing>(m, "ThrustBearing", "Thrust bearing specification (bearing file, \"type\": \"thrust\").")
      .def_static(
          "from_json",
          [](const py::object& o) {
            auto [j, source] = bearing_json_from(o);
            PyThrustBearing b{bearing_fd::thrust_bearing_from_json(j, source), j, source};
            return b;
          },
          py::arg("path_or_dict"),
          "Reads and validates a thrust bearing from a JSON file path or a dict. Raises InputError naming the field.")
      .def_property_readonly("name", [](const PyThrustBearing& b) { return b.bearing.name; })
      .def_property_readonly("kind", [](const PyThrustBearing& b) {
        return b.bearing.kind == bearing_fd::ThrustKind::tilting_pad ? "tilting_pad" : "taper_land";
      })
      .def_property_readonly("pads", [](const PyThrustBearing& b) { return b.bearing.pads; })
      .def_property_readonly("source", [](const PyThrustBearing& b) { return b.source; })
      .def("to_dict", [](const PyThrustBearing& b) { return json_to_py(b.json); })
      .def(
          "_solve",
          [](const PyThrustBearing& b, double speed_rpm, double load_n, double whirl_ratio, const py::object& grid) {
            // The CLI's ranges (cmd_thrust.cpp).
            check_range("speed_rpm", speed_rpm, Range::open_closed(0.0, 1e6));
            check_range("load_n", load_n, Range::open_closed(0.0, 1e9));
            bearing_fd::ThrustOptions o;
            o.whirl_ratio = whirl_ratio;  // range: ThrustOptions::validate ("whirl_ratio: ...")
            read_grid(grid, 4, 2000, 4, 2000, "radial", "circumferential", o.n_radial, o.n_circumferential);
            throw_if_invalid(o.validate());
            ThrustResult r;
            {
              py::gil_scoped_release release;
              r = bearing_fd::solve_thrust(b.bearing, speed_rpm, load_n, o);
            }
            if (!r.converged) throw std::runtime_error("thrust bearing " + b.bearing.name + ": " + r.message);
            return json_to_py(bearing_fd::thrust_result_json(r, b.bearing, speed_rpm, o.whirl_ratio));
          },
          py::arg("speed_rpm"), py::arg("load_n"), py::arg("whirl_ratio") = 1.0, py::arg("grid") = py::none());
}

}  // namespace bullgear::python
