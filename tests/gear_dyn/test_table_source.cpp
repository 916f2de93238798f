// A table-driven run with flat tables equals a constant-coefficient run to round-off: the table
// plumbing (request naming, lookup at every step at the shaft speed and bearing load, rotation from
// the load frame into (y, z)) changes nothing when the coefficients do not vary.
#include <doctest/doctest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>

#include "common/errors.hpp"
#include "common/version.hpp"
#include "gear_dyn/simulation.hpp"
#include "gear_dyn/table_binding.hpp"
#include "tables/format.hpp"

namespace { namespace BULLGEAR_UNITY_ID {  // this file's own names in a unity batch (tests/CMakeLists.txt)

using namespace bullgear;
using namespace bullgear::gear_dyn;

namespace {
constexpr double kJ = 4.0e7, kJc = 6.0e4, kT = 8.0e7, kTc = 3.0e4;

// A flat table with the identity `bullgear tables` would give it (the solver options of this build).
// `edit` may change it before it is written (with a consistent stored hash).
void write_flat_table(const std::string& dir, const tables::TableRequest& r,
                      const std::function<void(tables::Table&)>& edit = nullptr) {
  tables::Table t;
  t.kind = r.bearing["type"] == "journal" ? tables::BearingKind::journal : tables::BearingKind::thrust;
  t.bearing_name = r.bearing["name"].get<std::string>();
  t.bearing = r.bearing;
  t.solver_options = t.kind == tables::BearingKind::journal
                         ? tables::journal_options_json(tables::GenerateOptions{}.journal)
                         : tables::thrust_options_json(tables::GenerateOptions{}.thrust);
  t.speed_rpm = {r.speed_min_rpm, std::sqrt(r.speed_min_rpm * r.speed_max_rpm), r.speed_max_rpm};
  t.load_n = {r.load_min_n, std::sqrt(r.load_min_n * r.load_max_n), r.load_max_n};
  t.spacing = "given";
  tables::allocate_points(t);
  const auto& q = tables::quantities(t.kind);
  for (size_t k = 0; k < q.size(); ++k) {
    const std::string name = q[k].name;
    double v = 0.3;  // equilibrium quantities: any positive value
    if (name == "k_xx_n_per_m" || name == "k_yy_n_per_m") v = kJ;
    if (name == "c_xx_ns_per_m" || name == "c_yy_ns_per_m") v = kJc;
    if (name == "k_xy_n_per_m" || name == "k_yx_n_per_m" || name == "c_xy_ns_per_m" || name == "c_yx_ns_per_m") v = 0.0;
    if (name == "k_n_per_m") v = kT;
    if (name == "c_ns_per_m") v = kTc;
    for (int p = 0; p < t.points(); ++p) t.values[k][p] = v;
  }
  for (int p = 0; p < t.points(); ++p) t.converged[p] = 1, t.residual[p] = 0.0;
  if (edit) edit(t);
  t.provenance = {kVersion, kGitCommit, tables::utc_now_iso8601(),
                  tables::input_hash(t.bearing, t.solver_options, t.speed_rpm, t.load_n)};
  tables::write_table(tables::table_path(dir, r), t);
}
}  // namespace

TEST_CASE("flat tables give the constant-coefficient run to round-off") {
  const std::string path = std::string(BULLGEAR_SOURCE_DIR) + "/cases/igc_paper.json";
  const Case table_case = load_case(path);
  const std::string dir = (std::filesystem::temp_directory_path() / ("bullgear_flat_tables_test_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  const auto requests = table_requests(table_case);
  for (const auto& r : requests) write_flat_table(dir, r);

  Json tree = expand_case(path);
  for (auto& [name, b] : tree["bearings"].items()) {
    if (!b.is_object()) continue;
    if (b["type"] == "journal")
      b = Json{{"type", "constant_journal"},
               {"k_n_per_m", Json::array({Json::array({kJ, 0.0}), Json::array({0.0, kJ})})},
               {"c_ns_per_m", Json::array({Json::array({kJc, 0.0}), Json::array({0.0, kJc})})}};
    else
      b = Json{{"type", "constant_thrust"}, {"k_n_per_m", kT}, {"c_ns_per_m", kTc}};
  }
  const Case const_case = parse_case(tree, "constant");

  SimulationOptions opt;
  opt.tables_dir = dir;
  opt.reuse_coefficients = false;  // the tables consulted at every step (reuse: the next test case)
  for (const char* cond : {"1", "2"}) {
    Simulation a(table_case, cond, opt), b(const_case, cond, opt);
    a.set_speed(1000.0);  // periodic regime (at 2280 r/min the response is chaotic: round-off grows)
    b.set_speed(1000.0);
    std::vector<double> ya, yb;
    const int iy = a.dof_index("y4");
    a.run_periods(60, [&](const Sample& s) { ya.push_back(s.q[iy]); });
    b.run_periods(60, [&](const Sample& s) { yb.push_back(s.q[iy]); });
    REQUIRE(ya.size() == yb.size());
    double scale = 0.0, diff = 0.0;
    for (size_t i = 0; i < ya.size(); ++i) scale = std::max(scale, std::abs(yb[i])), diff = std::max(diff, std::abs(ya[i] - yb[i]));
    MESSAGE("condition " << std::string(cond) << ": max |y4(tables) - y4(constant)| / max |y4| = " << diff / scale);
    CHECK(diff <= 1e-9 * scale);
    CHECK(a.statistics().coefficient_updates > (std::string(cond) == "2" ? 15 * 60 * 60 : 0));
  }

  // Instantaneous bearing load (static + dynamic support force): the loads move at every step, so
  // every step re-locates each lookup's load cell. With flat tables the values stay the same, so the
  // run still equals the constant one; where the dynamic reaction leaves a table's load range the
  // default policy stops the run naming the table, and clamp_table_range clamps and counts instead.
  SimulationOptions inst = opt;
  inst.instantaneous_bearing_load = true;
  inst.clamp_table_range = true;
  {
    Simulation a(table_case, "2", inst), b(const_case, "2", opt);
    a.set_speed(1000.0);
    b.set_speed(1000.0);
    const int iy = a.dof_index("y4");
    double scale = 0.0, diff = 0.0;
    std::vector<double> yb;
    b.run_periods(60, [&](const Sample& s) { yb.push_back(s.q[iy]); });
    size_t k = 0;
    a.run_periods(60, [&](const Sample& s) {
      scale = std::max(scale, std::abs(yb[k])), diff = std::max(diff, std::abs(s.q[iy] - yb[k]));
      ++k;
    });
    REQUIRE(k == yb.size());
    MESSAGE("instantaneous load, 1000 r/min: max |y4(tables) - y4(constant)| / max |y4| = " << diff / scale
                                                                                          << ", clamped lookups "
                                                                                          << a.statistics().table_clamps);
    CHECK(diff <= 1e-9 * scale);
  }
  {
    // 2280 r/min (impacting): the dynamic reaction of the pinion journals drops below half the lowest
    // static load, outside the tables.
    Simulation strict(table_case, "2", [&] { SimulationOptions o = inst; o.clamp_table_range = false; return o; }());
    strict.set_speed(2280.0);
    CHECK_THROWS_WITH_AS(strict.run_periods(100, nullptr), doctest::Contains("outside the table range"), bullgear::TableRangeError);
    Simulation clamped(table_case, "2", inst);
    clamped.set_speed(2280.0);
    clamped.run_periods(100, nullptr);
    MESSAGE("instantaneous load, 2280 r/min: clamped lookups " << clamped.statistics().table_clamps << " of "
                                                               << clamped.statistics().coefficient_updates);
    CHECK(clamped.statistics().table_clamps > 0);
    CHECK(clamped.statistics().table_clamps < clamped.statistics().coefficient_updates);
  }
  if (!getenv("KEEP_FLAT")) std::filesystem::remove_all(dir);
}

TEST_CASE("a table of other solver options, another bearing or too narrow a range is refused before the first step") {
  const std::string path = std::string(BULLGEAR_SOURCE_DIR) + "/cases/igc_paper.json";
  const Case c = load_case(path);
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("bullgear_identity_tables_test_" + std::to_string(::getpid()))).string();
  const auto requests = table_requests(c);
  REQUIRE(!requests.empty());
  SimulationOptions opt;
  opt.tables_dir = dir;
  auto error_with = [&](const std::function<void(tables::Table&)>& edit) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (size_t k = 0; k < requests.size(); ++k) write_flat_table(dir, requests[k], k == 0 ? edit : nullptr);
    try {
      Simulation sim(c, "2", opt);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(error_with(nullptr).empty());  // the tables `bullgear tables --case` would write are accepted
  const std::string journal_or_thrust = requests[0].bearing["type"].get<std::string>();
  const std::string option = journal_or_thrust == "journal" ? "place_free_boundary" : "grid_stretching";
  const std::string e1 = error_with([&](tables::Table& t) {
    t.solver_options[option] = option == "grid_stretching" ? Json(0.1) : Json(false);
  });
  CHECK(e1.find("other solver options") != std::string::npos);
  CHECK(e1.find("bullgear tables --case") != std::string::npos);
  CHECK(e1.find(requests[0].name) != std::string::npos);  // names the table file
  const std::string e2 = error_with([](tables::Table& t) {
    for (double& s : t.speed_rpm) s *= 1.2;  // starts above the case's lowest shaft speed
  });
  CHECK(e2.find("covers shaft speeds") != std::string::npos);
  CHECK(e2.find("bullgear tables --case") != std::string::npos);
  const std::string e3 = error_with([](tables::Table& t) {
    for (double& l : t.load_n) l *= 4.0;  // misses the static load
  });
  CHECK(e3.find("covers loads") != std::string::npos);
  std::filesystem::remove_all(dir);
}

// With the instantaneous bearing load the direction of a journal's load reaches the lookup as
// (cos, sin) = (F_y, F_z) / |F| instead of as atan2(F_z, F_y), whose cos and sin were taken again:
// a change in the last bits only (docs/performance/dynamics.md). Here both are evaluated for the
// same loads on a table whose eight coefficients all differ and vary with speed and load, in every
// quadrant and on the axes, for both spin directions: every matrix agrees to 1e-14 of its largest
// entry. The shaft's log speed given by the caller (one per gear) is used as the table's own: the
// same bits.
TEST_CASE("a load direction given as components gives the angle's coefficients to round-off") {
  const std::string path = std::string(BULLGEAR_SOURCE_DIR) + "/cases/igc_paper.json";
  const Case c = load_case(path);
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("bullgear_direction_tables_test_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  auto vary = [](tables::Table& t) {
    const auto& q = tables::quantities(t.kind);
    for (size_t k = 0; k < q.size(); ++k)
      for (int p = 0; p < t.points(); ++p) {
        const double s = t.speed_rpm[p % t.n_speed()] / t.speed_rpm[0], w = t.load_n[p / t.n_speed()] / t.load_n[0];
        const double base = std::string(q[k].name).rfind("c_", 0) == 0 ? kJc : kJ;
        double& v = t.values[k][p];
        v = base * (0.3 + 0.1 * double(k)) * (1.0 + 0.2 * std::log(s)) * std::pow(w, 0.3);
      }
  };
  int journals = 0;
  long compared = 0;
  double worst = 0.0;
  for (const auto& r : table_requests(c)) {
    write_flat_table(dir, r, vary);
    if (r.bearing["type"] != "journal") continue;
    const BearingSpec* found = nullptr;
    for (const auto& [key, spec] : c.bearings)
      if (spec.definition == r.bearing) found = &spec;
    REQUIRE(found != nullptr);
    const BearingSpec& b = *found;
    ++journals;
    for (int spin : {+1, -1}) {
      auto angle_src = make_table_source(c, b, dir, spin, false), dir_src = make_table_source(c, b, dir, spin, false);
      for (double fs : {0.0, 0.37, 0.81, 1.0})
        for (double fl : {0.02, 0.5, 0.98})  // inside the range: hypot of the components may round below its edge
          for (int a = 0; a < 40; ++a) {
            const double speed = r.speed_min_rpm * std::pow(r.speed_max_rpm / r.speed_min_rpm, fs);
            const double load = r.load_min_n * std::pow(r.load_max_n / r.load_min_n, fl);
            // components of a load of that magnitude: 36 directions + the four axes
            const double th = a < 36 ? 0.1 + a * (2.0 * 3.141592653589793 / 36) : (a - 36) * (3.141592653589793 / 2);
            const double fy = a < 36 ? load * std::cos(th) : (a == 36 ? load : (a == 38 ? -load : 0.0));
            const double fz = a < 36 ? load * std::sin(th) : (a == 37 ? load : (a == 39 ? -load : 0.0));
            const double mag = std::hypot(fy, fz);
            BearingCoefficients old_way, new_way, log_given;
            angle_src->evaluate(speed, mag, std::atan2(fz, fy), old_way);
            OperatingPoint p;
            p.speed_rpm = speed;
            p.load_n = mag;
            p.direction_given = true;
            p.cos_psi = fy / mag;
            p.sin_psi = fz / mag;
            dir_src->evaluate_at(p, new_way);
            p.ln_speed = std::log(speed);
            dir_src->evaluate_at(p, log_given);
            for (int i = 0; i < 2; ++i)
              for (int j = 0; j < 2; ++j) {
                CHECK(std::bit_cast<std::uint64_t>(log_given.k[i][j]) == std::bit_cast<std::uint64_t>(new_way.k[i][j]));
                CHECK(std::bit_cast<std::uint64_t>(log_given.c[i][j]) == std::bit_cast<std::uint64_t>(new_way.c[i][j]));
              }
            // k and c separately relative to their own largest entry
            double ks = 0, kd = 0, cs = 0, cd = 0;
            for (int i = 0; i < 2; ++i)
              for (int j = 0; j < 2; ++j) {
                ks = std::max(ks, std::abs(old_way.k[i][j]));
                cs = std::max(cs, std::abs(old_way.c[i][j]));
                kd = std::max(kd, std::abs(new_way.k[i][j] - old_way.k[i][j]));
                cd = std::max(cd, std::abs(new_way.c[i][j] - old_way.c[i][j]));
              }
            REQUIRE(ks > 0.0);
            REQUIRE(cs > 0.0);
            CHECK(kd <= 1e-14 * ks);
            CHECK(cd <= 1e-14 * cs);
            worst = std::max({worst, kd / ks, cd / cs});
            ++compared;
          }
    }
  }
  MESSAGE(journals << " journal tables, " << compared << " loads: worst |new - old| / max |entry| = " << worst);
  CHECK(journals >= 3);
  CHECK(worst > 0.0);  // the two are different arithmetic (else this test would not test the change)
  std::filesystem::remove_all(dir);
}

// SimulationOptions::reuse_coefficients keeps the supports (and their factorisation) while the
// lookups' inputs are bit-identical and looks up once the two journals of a gear that share a
// definition and a load. It is the same arithmetic, so the trajectory must be the same bits as the
// one that looks every source up at every step, also at 2280 r/min where the response is chaotic
// (any difference in the last bit would grow), with coefficients that vary with speed and load.
TEST_CASE("reusing bearing coefficients gives the same bits as looking them up at every step") {
  const std::string path = std::string(BULLGEAR_SOURCE_DIR) + "/cases/igc_paper.json";
  const Case c = load_case(path);
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("bullgear_reuse_tables_test_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  auto vary = [](tables::Table& t) {  // every coefficient a different smooth function of speed and load
    const auto& q = tables::quantities(t.kind);
    for (size_t k = 0; k < q.size(); ++k)
      for (int p = 0; p < t.points(); ++p) {
        const double s = t.speed_rpm[p % t.n_speed()] / t.speed_rpm[0], w = t.load_n[p / t.n_speed()] / t.load_n[0];
        const std::string name = q[k].name;
        const double cross = name.rfind("c_", 0) == 0 ? 0.02 * kJc : 0.02 * kJ;  // small cross-coupling
        double& v = t.values[k][p];
        v = (v != 0.0 ? v : cross) * (1.0 + 0.1 * std::log(s) + 0.01 * double(k)) * std::pow(w, 0.2);
      }
  };
  for (const auto& r : table_requests(c)) write_flat_table(dir, r, vary);
  struct Mode {
    const char* name;
    double ramp_to;
    bool instantaneous;
  };
  const Mode modes[] = {{"constant speed", 0.0, false}, {"speed ramp", 2600.0, false}, {"instantaneous load", 0.0, true}};
  const int periods = 20, spp = 64;
  for (const std::string cond : {"1", "2", "3"})
    for (const Mode& m : modes) {
      const std::string mode = m.name;
      CAPTURE(cond);
      CAPTURE(mode);
      SimulationOptions reuse;
      reuse.tables_dir = dir;
      reuse.instantaneous_bearing_load = m.instantaneous;
      reuse.clamp_table_range = m.instantaneous;
      SimulationOptions every = reuse;
      every.reuse_coefficients = false;
      Simulation a(c, cond, reuse), b(c, cond, every);
      std::vector<double> qa, qb;
      for (auto run : {std::pair{&a, &qa}, std::pair{&b, &qb}}) {
        Simulation* sim = run.first;  // not a structured binding: the lambda below captures it (clang < 16)
        std::vector<double>* out = run.second;
        sim->set_speed(2280.0);
        sim->run_periods(10, nullptr);
        if (m.ramp_to > 0) sim->set_speed_ramp(m.ramp_to, 2.0 * periods / sim->mesh_frequency_hz());
        sim->reset_statistics();
        sim->run_periods(periods, [&](const Sample& s) {
          out->insert(out->end(), s.q.begin(), s.q.end());
          out->insert(out->end(), s.bearing_force_n.begin(), s.bearing_force_n.end());
        });
      }
      REQUIRE(qa.size() == qb.size());
      long differing = 0;
      for (size_t i = 0; i < qa.size(); ++i) differing += std::bit_cast<std::uint64_t>(qa[i]) != std::bit_cast<std::uint64_t>(qb[i]);
      CHECK(differing == 0);
      const long steps = long(periods) * spp;
      REQUIRE(b.statistics().steps == steps);
      const long live = cond == "1" ? 0 : 15;  // Condition 1 freezes its coefficients
      const long ua = a.statistics().coefficient_updates, ub = b.statistics().coefficient_updates;
      MESSAGE("condition " << cond << ", " << mode << ": evaluations per step " << double(ua) / steps
                           << " reusing, " << double(ub) / steps << " at every step");
      if (live == 0) continue;
      CHECK(ub == live * steps);
      if (m.ramp_to > 0 || m.instantaneous)
        CHECK(ua == live * steps);  // speed or load new at every step; the helical moments make the two journals' loads differ
      else
        CHECK(ua == 0);  // constant speed, static loads: evaluated once, before the timed steps
    }
  std::filesystem::remove_all(dir);
}
}}  // namespace BULLGEAR_UNITY_ID
