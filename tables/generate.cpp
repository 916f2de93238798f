#include "tables/generate.hpp"

#include "bearing_fd/options_json.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/content_checksum.hpp"
#include "common/interrupt.hpp"
#include "common/progress.hpp"
#include "common/validate.hpp"
#include "common/version.hpp"

namespace bullgear::tables {

namespace bfd = bullgear::bearing_fd;

namespace {

constexpr const char* kPartialFormat = "bullgear-table-partial";

// The state carried from one grid point to its neighbour in the speed sweep.
struct Warm {
  bool valid = false;
  double speed_rpm = 0.0;
  double a = 0.0, b = 0.0, c = 0.0;  // journal: eps, attitude; thrust: h, pitch, roll
};

struct PointOut {
  bool converged = false;
  double residual = 0.0;
  std::vector<double> values;
  Warm warm;
};

// Never store a non-finite number: such a point is marked non-converged and the bad values zeroed.
void sanitise(PointOut& p) {
  for (double& v : p.values)
    if (!std::isfinite(v)) {
      v = 0.0;
      p.converged = false;
    }
  if (!std::isfinite(p.residual) || p.residual < 0) {
    p.residual = std::numeric_limits<double>::max();
    p.converged = false;
  }
}

// Temperature columns: 0 for a bearing with a fixed viscosity (not written to the table).
void append_thermal(PointOut& p, bool has_oil, double viscosity, double t_eff, double t_max) {
  if (has_oil)
    p.values.insert(p.values.end(), {viscosity, t_eff, t_max});
  else
    p.values.insert(p.values.end(), {0.0, 0.0, 0.0});
}

PointOut journal_point(const bfd::JournalBearing& b, const bfd::JournalOptions& o, double speed, double load,
                       const Warm& warm) {
  const bfd::JournalOperatingPoint op{speed, load, 0.0};
  bfd::JournalResult r;
  bool solved = false;
  if (warm.valid) {
    const bfd::JournalWarmStart ws{warm.a, warm.b};
    r = bfd::solve_journal(b, op, o, &ws);
    solved = r.converged;
  }
  if (!solved) r = bfd::solve_journal(b, op, o, nullptr);  // cold start as the fallback
  PointOut p;
  p.converged = r.converged;
  p.residual = r.force_residual;
  const auto& K = r.stiffness_load_frame;
  const auto& C = r.damping_load_frame;
  p.values = {r.eccentricity_ratio, r.attitude_angle_rad, K(0, 0), K(0, 1), K(1, 0), K(1, 1), C(0, 0), C(0, 1),
              C(1, 0),           C(1, 1),            r.min_film_thickness_m, r.max_pressure_pa, r.friction_power_w,
              r.power_loss_w,    r.inlet_flow_m3_per_s, r.side_leakage_m3_per_s};
  append_thermal(p, b.thermal.has_oil, r.viscosity_pa_s, r.effective_temperature_c, r.max_temperature_c);
  sanitise(p);
  p.warm = {p.converged, speed, r.eccentricity_ratio, r.attitude_angle_rad, 0.0};
  return p;
}

PointOut thrust_point(const bfd::ThrustBearing& b, const bfd::ThrustOptions& o, double speed, double load,
                      const Warm& warm) {
  bfd::ThrustResult r;
  bool solved = false;
  if (warm.valid) {
    // Rigid isoviscous films are self-similar: h and the tilts scale with sqrt(speed) at fixed load.
    const double s = std::sqrt(speed / warm.speed_rpm);
    const bfd::ThrustWarmStart ws{warm.a * s, warm.b * s, warm.c * s};
    r = bfd::solve_thrust(b, speed, load, o, &ws);
    solved = r.converged;
  }
  if (!solved) r = bfd::solve_thrust(b, speed, load, o, nullptr);
  PointOut p;
  p.converged = r.converged;
  p.residual = r.residual;
  p.values = {r.film_thickness_pivot_m,   r.pitch_rad,        r.roll_rad,
              r.min_film_thickness_m,     r.stiffness_n_per_m, r.damping_ns_per_m,
              r.static_stiffness_n_per_m, r.frozen_tilt_stiffness_n_per_m, r.frozen_tilt_damping_ns_per_m,
              r.max_pressure_pa,          r.friction_power_w,
              r.power_loss_w,             r.inlet_flow_m3_per_s, r.side_leakage_m3_per_s};
  append_thermal(p, b.thermal.has_oil, r.viscosity_pa_s, r.effective_temperature_c, r.max_temperature_c);
  sanitise(p);
  p.warm = {p.converged, speed, r.film_thickness_pivot_m, r.pitch_rad, r.roll_rad};
  return p;
}

struct Solver {
  BearingKind kind;
  bfd::JournalBearing journal;
  bfd::ThrustBearing thrust;
  bfd::JournalOptions journal_options;
  bfd::ThrustOptions thrust_options;
  PointOut operator()(double speed, double load, const Warm& w) const {
    return kind == BearingKind::journal ? journal_point(journal, journal_options, speed, load, w)
                                        : thrust_point(thrust, thrust_options, speed, load, w);
  }
};

Solver make_solver(const TableRequest& req, const GenerateOptions& opt, BearingKind kind) {
  Solver s{kind, {}, {}, opt.journal, opt.thrust};
  if (kind == BearingKind::journal) s.journal = bfd::journal_bearing_from_json(req.bearing, "bearing");
  else s.thrust = bfd::thrust_bearing_from_json(req.bearing, "bearing");
  return s;
}

// One load row, swept from the highest speed down (the film thins gradually toward the hard,
// heavily loaded corner), each point warm-started from the previous one.
template <class OnPoint>
void solve_row(const Solver& solver, const std::vector<double>& speeds, double load, OnPoint on_point) {
  Warm warm;
  for (int i = static_cast<int>(speeds.size()) - 1; i >= 0; --i) {
    PointOut p = solver(speeds[i], load, warm);
    warm = p.warm;
    on_point(i, p);
  }
}

Json row_json(const Table& t, int j) {
  const int ns = t.n_speed();
  Json conv = Json::array(), res = Json::array(), vals = Json::array();
  for (int i = 0; i < ns; ++i) {
    conv.push_back(static_cast<bool>(t.converged[t.point(i, j)]));
    res.push_back(t.residual[t.point(i, j)]);
  }
  for (const auto& q : t.values) {
    Json row = Json::array();
    for (int i = 0; i < ns; ++i) row.push_back(q[t.point(i, j)]);
    vals.push_back(row);
  }
  return Json{{"load_n", t.load_n[j]}, {"converged", conv}, {"residual", res}, {"values", vals}};
}

// Restores the rows of a sidecar whose input hash matches; anything unexpected discards the
// sidecar (it is only a cache of our own work). Returns the restored row indices.
std::vector<int> restore_partial(const std::string& path, const std::string& hash, Table& t,
                                 std::vector<std::string>& warnings) {
  std::vector<int> rows;
  if (!std::filesystem::exists(path)) return rows;
  try {
    const Json j = read_json_file(path);
    verify_checksum(j, path, true);
    if (j.at("format") != kPartialFormat || j.at("input_hash") != hash) return rows;
    const int ns = t.n_speed(), nq = static_cast<int>(t.values.size());
    for (const auto& [key, row] : j.at("rows").items()) {
      const int r = std::stoi(key);
      if (r < 0 || r >= t.n_load() || row.at("load_n").get<double>() != t.load_n[r]) return {};
      const Json &conv = row.at("converged"), &res = row.at("residual"), &vals = row.at("values");
      if (static_cast<int>(conv.size()) != ns || static_cast<int>(res.size()) != ns || static_cast<int>(vals.size()) != nq)
        return {};
      for (int i = 0; i < ns; ++i) {
        t.converged[t.point(i, r)] = conv.at(i).get<bool>();
        t.residual[t.point(i, r)] = res.at(i).get<double>();
        for (int q = 0; q < nq; ++q) {
          if (static_cast<int>(vals.at(q).size()) != ns) return {};
          t.values[q][t.point(i, r)] = vals.at(q).at(i).get<double>();
        }
      }
      rows.push_back(r);
    }
  } catch (const std::exception& e) {
    warnings.push_back(std::string("ignoring the unfinished-table sidecar (its rows are recomputed): ") + e.what());
    return {};
  }
  return rows;
}

std::string sanitise_name(const std::string& name) {
  std::string s;
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                    ch == '-' || ch == '.';
    s += ok ? ch : '_';
  }
  return s;
}

// Computes the rows of t not listed in `done`, in parallel over load rows. after_row is called
// (under a lock) with each finished row.
template <class AfterRow>
void compute_rows(const Solver& solver, Table& t, const std::vector<int>& done, const GenerateOptions& opt,
                  AfterRow after_row) {
  std::vector<int> todo;
  for (int j = 0; j < t.n_load(); ++j)
    if (std::find(done.begin(), done.end(), j) == done.end()) todo.push_back(j);
  if (todo.empty()) return;
  unsigned hw = std::thread::hardware_concurrency();
  int threads = opt.threads > 0 ? opt.threads : static_cast<int>(hw ? hw : 1);
  threads = std::clamp(threads, 1, static_cast<int>(todo.size()));

  Progress progress("table " + t.bearing_name, static_cast<long>(todo.size()) * t.n_speed(), opt.quiet);
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::atomic<size_t> rows_done{0};
  std::exception_ptr error;
  std::mutex mutex;
  auto worker = [&] {
    for (;;) {
      const size_t k = next.fetch_add(1);
      if (k >= todo.size() || failed || interrupt_requested()) return;  // finished rows are in the sidecar
      const int j = todo[k];
      try {
        std::vector<PointOut> row(t.n_speed());
        solve_row(solver, t.speed_rpm, t.load_n[j], [&](int i, PointOut& p) {
          row[i] = std::move(p);
          progress.advance();
          if (opt.on_point) opt.on_point();
        });
        std::lock_guard<std::mutex> lock(mutex);
        for (int i = 0; i < t.n_speed(); ++i) {
          const int p = t.point(i, j);
          t.converged[p] = row[i].converged;
          t.residual[p] = row[i].residual;
          for (size_t q = 0; q < t.values.size(); ++q) t.values[q][p] = row[i].values[q];
        }
        after_row(j);
        ++rows_done;
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  progress.finish();
  if (error) std::rethrow_exception(error);
  if (rows_done.load() < todo.size())
    throw_if_interrupted("table " + t.bearing_name + " (finished load rows are kept in the sidecar)");
}

Table empty_table(const ResolvedRequest& r, const TableRequest& req) {
  Table t;
  t.kind = r.kind;
  t.bearing_name = r.bearing_name;
  t.bearing = req.bearing;
  t.solver_options = r.solver_options;
  t.speed_rpm = r.speed_rpm;
  t.load_n = r.load_n;
  t.spacing = "log";
  allocate_points(t);
  t.provenance = {kVersion, kGitCommit, "", r.input_hash};
  return t;
}

// Fills row j of t from a row object (row_json's layout); false if it does not fit t.
bool fill_row(const Json& row, int r, Table& t) {
  const int ns = t.n_speed(), nq = static_cast<int>(t.values.size());
  if (r < 0 || r >= t.n_load() || row.at("load_n").get<double>() != t.load_n[r]) return false;
  const Json &conv = row.at("converged"), &res = row.at("residual"), &vals = row.at("values");
  if (static_cast<int>(conv.size()) != ns || static_cast<int>(res.size()) != ns || static_cast<int>(vals.size()) != nq)
    return false;
  for (int q = 0; q < nq; ++q)
    if (static_cast<int>(vals.at(q).size()) != ns) return false;
  for (int i = 0; i < ns; ++i) {
    t.converged[t.point(i, r)] = conv.at(i).get<bool>();
    t.residual[t.point(i, r)] = res.at(i).get<double>();
    for (int q = 0; q < nq; ++q) t.values[q][t.point(i, r)] = vals.at(q).at(i).get<double>();
  }
  return true;
}

constexpr const char* kRowFormat = "bullgear-table-row";

}  // namespace

Json compute_table_row(const TableRequest& request, const GenerateOptions& options, const ResolvedRequest& r, int row) {
  const Solver solver = make_solver(request, options, r.kind);
  Table t = empty_table(r, request);
  if (row < 0 || row >= t.n_load()) throw std::logic_error("compute_table_row: row out of range");
  solve_row(solver, t.speed_rpm, t.load_n[row], [&](int i, PointOut& p) {
    const int k = t.point(i, row);
    t.converged[k] = p.converged;
    t.residual[k] = p.residual;
    for (size_t q = 0; q < t.values.size(); ++q) t.values[q][k] = p.values[q];
    if (options.on_point) options.on_point();
  });
  Json j{{"format", kRowFormat}, {"version", 1}, {"table", t.bearing_name}, {"input_hash", r.input_hash}, {"row", row},
         {"data", row_json(t, row)}};
  add_checksum(j);
  return j;
}

bool restore_table_row(const Json& unit, const std::string& source, int row, Table& t) {
  try {
    verify_checksum(unit, source, true);
    if (unit.at("format") != kRowFormat || unit.at("version") != 1 || unit.at("input_hash") != t.provenance.input_hash ||
        unit.at("row").get<int>() != row)
      return false;
    return fill_row(unit.at("data"), row, t);
  } catch (const std::exception&) {
    return false;
  }
}

Table empty_table_for(const ResolvedRequest& r, const TableRequest& request) { return empty_table(r, request); }

int default_count(double from, double to) {
  const int n = static_cast<int>(std::ceil(kDefaultPointsPerDecade * std::log10(to / from) - 1e-9)) + 1;
  return std::max(n, kMinimumPoints);
}

std::vector<double> geometric_axis(double from, double to, int n) {
  std::vector<double> v(n);
  for (int k = 0; k < n; ++k) v[k] = from * std::pow(to / from, static_cast<double>(k) / (n - 1));
  v.front() = from;
  v.back() = to;
  return v;
}

std::string table_path(const std::string& dir, const TableRequest& request) {
  std::string name = request.name;
  if (name.empty() && request.bearing.is_object() && request.bearing.contains("name") && request.bearing["name"].is_string())
    name = request.bearing["name"].get<std::string>();
  if (name.empty()) throw InputError("name", "a table needs a bearing name (for its file name)");
  const std::string file = sanitise_name(name) + ".table.json";
  return dir.empty() ? file : (std::filesystem::path(dir) / file).string();
}

std::string partial_path(const std::string& table_file) { return table_file + ".partial.json"; }

// The solver options of a table: every field of the Options struct (bearing_fd/options_json.hpp) plus
// what the generator itself fixes (load angle, warm-start strategy).
Json journal_options_json(const bfd::JournalOptions& o) {
  Json j = bfd::to_json(o);
  j["solver"] = "journal";
  j["load_angle_rad"] = 0.0;
  j["warm_start"] = "previous speed of the same load row, swept from high to low speed";
  return j;
}

Json thrust_options_json(const bfd::ThrustOptions& o) {
  Json j = bfd::to_json(o);
  j["solver"] = "thrust";
  j["warm_start"] = "previous speed of the same load row (film scaled by sqrt of the speed ratio)";
  return j;
}

ResolvedRequest resolve_request(const TableRequest& req, const GenerateOptions& opt) {
  throw_if_invalid(opt.validate());
  ResolvedRequest r;
  if (!req.bearing.is_object()) throw InputError("bearing", "expected a bearing specification object");
  JsonReader probe(req.bearing, "bearing");
  const std::string type = probe.choice("type", {"journal", "thrust"});
  r.kind = type == "journal" ? BearingKind::journal : BearingKind::thrust;
  make_solver(req, opt, r.kind);  // strict parse + validation of the bearing (InputError on a bad spec)
  r.bearing_name = req.bearing.contains("name") && req.bearing["name"].is_string() ? req.bearing["name"].get<std::string>()
                                                                                   : req.name;
  check_range("speed_min_rpm", req.speed_min_rpm, Range::positive());
  check_range("speed_max_rpm", req.speed_max_rpm, Range::positive());
  check_range("load_min_n", req.load_min_n, Range::positive());
  check_range("load_max_n", req.load_max_n, Range::positive());
  if (!(req.speed_max_rpm > req.speed_min_rpm))
    throw InputError("speed_max_rpm", "value " + format_number(req.speed_max_rpm) + " must be greater than speed_min_rpm (" +
                                          format_number(req.speed_min_rpm) + ")");
  if (!(req.load_max_n > req.load_min_n))
    throw InputError("load_max_n", "value " + format_number(req.load_max_n) + " must be greater than load_min_n (" +
                                       format_number(req.load_min_n) + ")");
  if (req.n_speed != 0) check_int_range("n_speed", req.n_speed, 2, 10000);
  if (req.n_load != 0) check_int_range("n_load", req.n_load, 2, 10000);
  const int ns = req.n_speed ? req.n_speed : default_count(req.speed_min_rpm, req.speed_max_rpm);
  const int nl = req.n_load ? req.n_load : default_count(req.load_min_n, req.load_max_n);
  r.speed_rpm = geometric_axis(req.speed_min_rpm, req.speed_max_rpm, ns);
  r.load_n = geometric_axis(req.load_min_n, req.load_max_n, nl);
  r.solver_options = r.kind == BearingKind::journal ? journal_options_json(opt.journal) : thrust_options_json(opt.thrust);
  r.input_hash = input_hash(req.bearing, r.solver_options, r.speed_rpm, r.load_n);
  return r;
}

Table compute_table(const TableRequest& request, const GenerateOptions& options) {
  const ResolvedRequest r = resolve_request(request, options);
  const Solver solver = make_solver(request, options, r.kind);
  Table t = empty_table(r, request);
  compute_rows(solver, t, {}, options, [](int) {});
  t.provenance.created_utc = utc_now_iso8601();
  return t;
}

GenerateResult generate_table(const TableRequest& request, const GenerateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const ResolvedRequest r = resolve_request(request, options);
  GenerateResult out;
  out.path = !options.output_path.empty() ? options.output_path : table_path(options.output_dir, request);
  out.input_hash = r.input_hash;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  // Reuse: an existing, valid table with the same input hash.
  if (std::filesystem::exists(out.path)) {
    try {
      const Table old = read_table(out.path);
      if (old.provenance.input_hash == r.input_hash) {
        out.reused = true;
        out.points = old.points();
        out.non_converged = old.non_converged();
        out.seconds = elapsed();
        return out;
      }
    } catch (const InputError&) {
      // unreadable or invalid: recomputed and replaced below
    }
  }

  const Solver solver = make_solver(request, options, r.kind);
  Table t = empty_table(r, request);
  const std::string sidecar = partial_path(out.path);
  const std::vector<int> done = restore_partial(sidecar, r.input_hash, t, out.warnings);
  out.resumed = !done.empty();
  out.resumed_rows = static_cast<int>(done.size());

  Json partial{{"format", kPartialFormat}, {"input_hash", r.input_hash}, {"rows", Json::object()}};
  for (int j : done) partial["rows"][std::to_string(j)] = row_json(t, j);
  compute_rows(solver, t, done, options, [&](int j) {
    partial["rows"][std::to_string(j)] = row_json(t, j);
    add_checksum(partial);
    write_file_atomic(sidecar, partial.dump());
  });
  t.provenance.created_utc = utc_now_iso8601();
  try {
    write_table(out.path, t);
  } catch (const InputError&) {
    // The path cannot take the table (checked up front by the CLI; a library caller may not have):
    // the sidecar would not help a rerun with the same path, so nothing stays behind. A full disk
    // (runtime_error) keeps it: the rerun resumes from it.
    std::error_code rm;
    std::filesystem::remove(sidecar, rm);
    throw;
  }
  std::error_code ec;
  std::filesystem::remove(sidecar, ec);
  out.points = t.points();
  out.non_converged = t.non_converged();
  out.seconds = elapsed();
  return out;
}

}  // namespace bullgear::tables
