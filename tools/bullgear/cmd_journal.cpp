// bullgear journal: equilibrium and dynamic coefficients of one journal bearing at one operating point.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "bearing_fd/journal.hpp"
#include "bearing_fd/result_json.hpp"
#include "common/json_reader.hpp"
#include "common/provenance.hpp"
#include "tools/bullgear/command.hpp"
#include "tools/bullgear/options.hpp"
#include "tools/bullgear/output.hpp"

namespace bullgear::cli {
namespace { namespace BULLGEAR_UNITY_ID {  // this file's own names in a unity batch (tools/CMakeLists.txt)

using bearing_fd::JournalResult;

void parse_grid(const std::string& text, int& nc, int& na) {
  const auto x = text.find('x');
  const std::string field = "--grid";
  if (x == std::string::npos)
    throw InputError(field, "\"" + text + "\" is not of the form NTHETAxNAXIAL (e.g. 72x16)");
  auto to_int = [&](const std::string& s, long long lo, long long hi, const char* what) {
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size())
      throw InputError(field, "\"" + text + "\": " + what + " count is not an integer");
    if (v < lo || v > hi)
      throw InputError(field, std::string(what) + " count " + std::to_string(v) + " is outside the allowed range [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(v);
  };
  nc = to_int(text.substr(0, x), 8, 4000, "circumferential");
  na = to_int(text.substr(x + 1), 2, 4000, "axial");
}




std::string to_json_text(const JournalResult& r, const bearing_fd::JournalBearing& b, double speed_rpm,
                         double load_n, double load_angle_deg, const std::string& bearing_path) {
  Json j = bearing_fd::journal_result_json(r, b, speed_rpm, load_n, load_angle_deg);
  add_provenance(j, {input_file(bearing_path)});
  return j.dump(2) + "\n";
}

std::string to_table_text(const JournalResult& r, const bearing_fd::JournalBearing& b, double speed_rpm,
                          double load_n, double load_angle_deg) {
  constexpr double deg = 180.0 / std::numbers::pi;
  char buf[256];
  std::ostringstream o;
  auto line = [&](const char* name, double v, const char* unit) {
    std::snprintf(buf, sizeof buf, "%-24s %14.6g  %s\n", name, v, unit);
    o << buf;
  };
  auto mat = [&](const char* name, const Eigen::Matrix2d& m, const char* r0, const char* r1, const char* unit) {
    std::snprintf(buf, sizeof buf, "%-24s %-3s %14.6g %14.6g   %s\n", name, r0, m(0, 0), m(0, 1), unit);
    o << buf;
    std::snprintf(buf, sizeof buf, "%-24s %-3s %14.6g %14.6g\n", "", r1, m(1, 0), m(1, 1));
    o << buf;
  };
  o << "journal bearing " << (b.name.empty() ? "(unnamed)" : b.name) << "\n";
  line("speed", speed_rpm, "rpm");
  line("load", load_n, "N");
  line("load angle", load_angle_deg, "deg from +y toward +z");
  std::snprintf(buf, sizeof buf, "%-24s %14s  (%d circumferential x %d axial)\n", "grid", "", r.grid_circumferential,
                r.grid_axial);
  o << buf;
  std::snprintf(buf, sizeof buf, "%-24s %14s  %d Newton, %d active-set, %d factorisations\n", "converged",
                r.converged ? "yes" : "no", r.equilibrium_iterations, r.active_set_iterations, r.factorizations);
  o << buf;
  line("eccentricity ratio", r.eccentricity_ratio, "-");
  line("attitude angle", r.attitude_angle_rad * deg, "deg");
  line("Sommerfeld number", r.sommerfeld_number, "- (mu N L D / W (R/c)^2)");
  line("min film thickness", r.min_film_thickness_m, "m");
  line("max pressure", r.max_pressure_pa, "Pa");
  line("friction power", r.friction_power_w, "W");
  line("power loss", r.power_loss_w, "W (film-fraction model)");
  line("friction torque", r.friction_torque_n_m, "N m");
  line("friction coefficient", r.friction_coefficient, "- (torque / (R W))");
  line("inlet flow", r.inlet_flow_m3_per_s, "m^3/s (at the feed; plain: = side leakage)");
  line("side leakage", r.side_leakage_m3_per_s, "m^3/s");
  line("groove outflow", r.groove_outflow_m3_per_s, "m^3/s (hot-oil carry-over)");
  line("film viscosity", r.viscosity_pa_s, "Pa s");
  if (b.thermal.has_oil) {
    o << "thermal model " << bearing_fd::thermal_model_name(b.thermal.model) << ", oil " << b.thermal.oil.name << "\n";
    line("supply temperature", r.supply_temperature_c, "degC");
    line("inlet temperature", r.inlet_temperature_c, "degC");
    line("effective temperature", r.effective_temperature_c, "degC");
    line("outlet temperature", r.outlet_temperature_c, "degC");
    line("max temperature", r.max_temperature_c, "degC");
    if (b.thermal.model == bearing_fd::ThermalModel::thd) {
      line("  at theta", r.max_temperature_theta_deg, "deg (bearing frame)");
      line("  at axial", r.max_temperature_axial_m, "m from the mid-plane (both sides)");
      line("  on land", r.max_temperature_land, "");
      line("heat carried", r.heat_carried_w, "W (out - in; adiabatic: = power loss)");
      line("Picard iterations", r.thd_picard_iterations, "");
      if (r.across_film_points > 0) {  // docs/thermal.md "Across the film"
        line("across-film points", r.across_film_points, "");
        line("max pad/bush surface temp.", r.max_bush_temperature_c, "degC");
        line("  at theta", r.max_bush_temperature_theta_deg, "deg (bearing frame)");
        line("  on land/pad", r.max_bush_temperature_land, "");
        line("journal temperature", r.journal_temperature_c, "degC (zero net heat)");
      }
    }
  }
  o << "bearing frame (y, z), columns y z:\n";
  mat("  stiffness", r.stiffness_n_per_m, "y", "z", "N/m");
  mat("  damping", r.damping_ns_per_m, "y", "z", "N s/m");
  o << "load frame (Lund: x = load), columns x y:\n";
  mat("  K_bar = K c / W", r.K_bar, "x", "y", "-");
  mat("  B_bar = B c omega / W", r.B_bar, "x", "y", "-");
  if (r.tilting_pad) {
    std::snprintf(buf, sizeof buf, "tilting pad: C_p = %.6g m, coefficients reduced at whirl ratio %g\n",
                  r.tilting_pad->pad_clearance_m, r.tilting_pad->whirl_ratio);
    o << buf;
    o << "  pad  pivot_deg     tilt_rad       load_N   min_film_m  max_pressure_Pa\n";
    for (std::size_t k = 0; k < r.tilting_pad->pads.size(); ++k) {
      const auto& p = r.tilting_pad->pads[k];
      std::snprintf(buf, sizeof buf, "  %3zu %10.4g %12.5g %12.5g %12.5g %16.6g\n", k, p.pivot_deg, p.tilt_rad, p.load_n,
                    p.min_film_thickness_m, p.max_pressure_pa);
      o << buf;
    }
  }
  return o.str();
}

int run(const std::vector<std::string>& args) {
  Options opt("journal", "--bearing FILE.json --speed-rpm N --load-n W [options]",
              "Static equilibrium and the 8 dynamic coefficients of a journal bearing (finite-volume Reynolds "
              "equation, UMFPACK). Frames and signs: docs/bearing-frames.md.");
  opt.value("bearing", "FILE", "", "", "journal bearing file (JSON, \"type\": \"journal\")", true)
      .value("speed-rpm", "N", "rpm", "", "journal speed", true)
      .value("load-n", "W", "N", "", "static load magnitude on the journal", true)
      .value("load-angle-deg", "A", "deg", "0", "load direction, from +y toward +z (rotation direction)")
      .value("grid", "NTHETAxNAXIAL", "", "",
             "grid: nodes over 360 deg x nodes over the length (default: the bearing file's, else " +
                 std::to_string(bearing_fd::kDefaultGridCircumferential) + "x" +
                 std::to_string(bearing_fd::kDefaultGridAxial) + ")")
      .value("whirl-ratio", "R", "", "1",
             "tilting pad only: whirl / running frequency of the pad-reduced coefficients (0 = static reduction)")
      .value("factorization", "umfpack|cholmod", "", "umfpack",
             "film-block solver of a fixed-geometry journal: UMFPACK LU, or CHOLMOD Cholesky (same results to "
             "round-off, about 2.5x faster; docs/performance/journal.md)")
      .value("format", "json|table", "", "json", "output format")
      .value("out", "FILE", "", "", "write the result to FILE (atomically) instead of stdout");
  if (!opt.parse(args)) return kExitOk;
  check_output_file_option(opt, "out");

  const std::string path = opt.str("bearing");
  const Json j = read_json_file(path);
  const bearing_fd::JournalBearing bearing = bearing_fd::journal_bearing_from_json(j, path);
  const double speed = opt.number("speed-rpm", Range::positive());
  const double load = opt.number("load-n", Range::positive());
  const double angle_deg = opt.number("load-angle-deg", Range::any());
  const std::string format = opt.str("format");
  if (format != "json" && format != "table")
    throw InputError("--format", "\"" + format + "\" is not one of \"json\", \"table\"");
  bearing_fd::JournalOptions o;
  if (opt.given("grid")) parse_grid(opt.str("grid"), o.n_circumferential, o.n_axial);
  o.whirl_ratio = opt.number("whirl-ratio", Range::any());  // range: JournalOptions::validate
  const std::string factorization = opt.str("factorization");
  if (factorization == "cholmod")
    o.factorization = bearing_fd::FvFactorization::cholmod;
  else if (factorization != "umfpack")
    throw InputError("--factorization", "\"" + factorization + "\" is not one of \"umfpack\", \"cholmod\"");
  throw_if_invalid_option(o.validate(), {{"n_circumferential", "--grid"}, {"n_axial", "--grid"},
                                         {"whirl_ratio", "--whirl-ratio"}});
  if (opt.given("whirl-ratio") && !bearing.tilting_pad)
    throw InputError("--whirl-ratio", "only for a tilting-pad bearing (\"geometry\": \"tilting_pad\"); " + path +
                                          " has fixed geometry");

  const JournalResult r =
      bearing_fd::solve_journal(bearing, {speed, load, angle_deg * std::numbers::pi / 180.0}, o, nullptr);
  if (!r.converged) {
    // A load the bearing cannot carry is an input the user must change: exit code 2, like any
    // other out-of-range input, with the largest load found.
    if (r.capacity_n > 0.0) throw InputError("--load-n", r.message);
    std::fprintf(stderr, "bullgear journal: failed: %s\n", r.message.c_str());
    return kExitFailure;
  }
  const std::string text = format == "json" ? to_json_text(r, bearing, speed, load, angle_deg, path)
                                            : to_table_text(r, bearing, speed, load, angle_deg);
  emit(opt.given("out") ? opt.str("out") : std::string(), text);
  return kExitOk;
}

const Registrar reg{{"journal", "equilibrium and stiffness/damping of a journal bearing at one point", run}};

}}  // namespace BULLGEAR_UNITY_ID
}  // namespace bullgear::cli
