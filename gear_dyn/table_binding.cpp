#include "gear_dyn/table_binding.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "common/hash.hpp"

#include "gear_dyn/simulation.hpp"
#include "gear_dyn/system.hpp"

namespace bullgear::gear_dyn {

std::string table_name(const Json& def) {
  std::string base = "bearing";
  if (def.is_object() && def.contains("name") && def.at("name").is_string()) base = def.at("name").get<std::string>();
  return base + "_" + hash_hex(def.dump()).substr(0, 8);
}

namespace {

// Before the first step: the table must have been made from this bearing definition with the solver
// options this bullgear uses (its stored input hash, which read_table has checked against the file's
// content, equals the hash of the current inputs), and its axes must cover the case's operating range.
void check_table_identity(const tables::Table& t, const Case& c, const BearingSpec& b, const std::string& path,
                          const std::string& tables_dir, const std::vector<BearingOperatingRange>& ranges) {
  const std::string field = "bearings." + b.name;
  const std::string regenerate = "regenerate it with `bullgear tables --case " + c.source + " --out " + tables_dir + "`";
  const Json options = b.is_journal() ? tables::journal_options_json(tables::GenerateOptions{}.journal)
                                      : tables::thrust_options_json(tables::GenerateOptions{}.thrust);
  const std::string expected = tables::input_hash(b.definition, options, t.speed_rpm, t.load_n);
  if (t.provenance.input_hash != expected)
    throw InputError(field, path + " was made from " +
                                (t.bearing != b.definition ? std::string("another definition of this bearing")
                                                           : std::string("other solver options (an older bullgear?)")) +
                                " (input hash " + t.provenance.input_hash + ", expected " + expected + "); " + regenerate);
  for (const auto& r : ranges) {
    if (r.bearing != b.definition) continue;
    auto covers = [](double lo, double hi, double need_lo, double need_hi) {
      const double tol = 1e-9;
      return lo <= need_lo * (1 + tol) && hi >= need_hi * (1 - tol);
    };
    auto span = [](double lo, double hi, const char* unit) {
      return "[" + format_number(lo) + ", " + format_number(hi) + "] " + unit;
    };
    if (!covers(t.speed_rpm.front(), t.speed_rpm.back(), r.speed_min_rpm, r.speed_max_rpm))
      throw InputError(field, path + " covers shaft speeds " + span(t.speed_rpm.front(), t.speed_rpm.back(), "r/min") +
                                  ", the case needs " + span(r.speed_min_rpm, r.speed_max_rpm, "r/min") + "; " + regenerate);
    if (!covers(t.load_n.front(), t.load_n.back(), r.load_min_n, r.load_max_n))
      throw InputError(field, path + " covers loads " + span(t.load_n.front(), t.load_n.back(), "N") +
                                  ", the case needs " + span(r.load_min_n, r.load_max_n, "N") + "; " + regenerate);
  }
}

}  // namespace

std::shared_ptr<CoefficientSource> make_table_source(const Case& c, const BearingSpec& b, const std::string& tables_dir,
                                                     int spin_sign, bool clamp) {
  TableBindingCache cache;
  return make_table_source(c, b, tables_dir, spin_sign, clamp, cache);
}

std::shared_ptr<CoefficientSource> make_table_source(const Case& c, const BearingSpec& b, const std::string& tables_dir,
                                                     int spin_sign, bool clamp, TableBindingCache& cache) {
  tables::TableRequest req;
  req.name = table_name(b.definition);
  req.bearing = b.definition;
  const std::string path = tables::table_path(tables_dir, req);
  std::shared_ptr<const tables::Table>& table = cache.tables[path];
  if (!table) {
    if (!std::filesystem::exists(path)) {
      cache.tables.erase(path);
      throw InputError("bearings." + b.name, "needs the table " + path + " (generate it with `bullgear tables --case " +
                                                 c.source + " --out " + tables_dir + "`)");
    }
    table = std::make_shared<const tables::Table>(tables::read_table(path));
  }
  const bool want_journal = b.is_journal();
  if ((table->kind == tables::BearingKind::journal) != want_journal)
    throw InputError("bearings." + b.name, path + " is a " +
                                               (want_journal ? std::string("thrust") : std::string("journal")) +
                                               " table, a " + (want_journal ? "journal" : "thrust") + " table is needed");
  if (!cache.have_ranges) {
    cache.ranges = bearing_operating_ranges(c, false);
    cache.have_ranges = true;
  }
  check_table_identity(*table, c, b, path, tables_dir, cache.ranges);
  // A lookup of its own per source (its clamp counter is the source's: Simulation sums them).
  auto lookup = std::make_shared<const tables::TableLookup>(tables::TableLookup::from_table(
      *table, path, clamp ? tables::OutOfRangePolicy::clamp : tables::OutOfRangePolicy::error));
  return std::make_shared<TableSource>(lookup, want_journal, spin_sign);
}

std::vector<tables::TableRequest> table_requests(const Case& c) {
  std::vector<tables::TableRequest> out;
  for (const auto& r : bearing_operating_ranges(c)) {
    tables::TableRequest q;
    q.name = table_name(r.bearing);
    q.bearing = r.bearing;
    q.speed_min_rpm = r.speed_min_rpm;
    q.speed_max_rpm = r.speed_max_rpm;
    q.load_min_n = r.load_min_n;
    q.load_max_n = r.load_max_n;
    q.n_speed = 0;  // the generator's default density
    q.n_load = 0;
    out.push_back(q);
  }
  return out;
}

std::vector<BearingOperatingRange> bearing_operating_ranges(const Case& c, bool with_margins) {
  std::map<std::string, BearingOperatingRange> by_def;  // canonical JSON -> range
  std::vector<std::string> order;
  for (const auto& condition : c.conditions) {
    // The bearings as this condition runs them (its oil supply temperature is part of the definition).
    const Case cc = case_for_condition(c, condition.name);
    const SystemModel s = build_system(cc, condition.load_factor);
    for (size_t g = 0; g < c.gears.size(); ++g) {
      const GearModel& gm = s.gears[g];
      double f[3] = {gm.load_force[0], gm.load_force[1], gm.load_force[2]};
      double mo[2] = {gm.load_moment[0], gm.load_moment[1]};
      const BearingLoads bl = split_bearing_loads(gm, f, mo);
      const std::string names[3] = {c.gears[g].journal_left, c.gears[g].journal_right, c.gears[g].thrust};
      const double loads[3] = {std::hypot(bl.left[0], bl.left[1]), std::hypot(bl.right[0], bl.right[1]), bl.axial};
      double smin = c.speed_min_rpm, smax = c.speed_max_rpm;
      for (const auto& cond : c.conditions)
        if (cond.mode == CoefficientMode::frozen) {
          smin = std::min(smin, cond.frozen_input_speed_rpm);
          smax = std::max(smax, cond.frozen_input_speed_rpm);
        }
      for (int k = 0; k < 3; ++k) {
        const BearingSpec& b = cc.bearings.at(names[k]);
        if (b.is_constant()) continue;
        const std::string key = b.definition.dump();
        auto it = by_def.find(key);
        if (it == by_def.end()) {
          BearingOperatingRange r;
          r.name = names[k];
          r.bearing = b.definition;
          r.journal = b.is_journal();
          r.speed_min_rpm = smin * gm.speed_ratio;
          r.speed_max_rpm = smax * gm.speed_ratio;
          r.load_min_n = r.load_max_n = loads[k];
          it = by_def.emplace(key, r).first;
          order.push_back(key);
        }
        BearingOperatingRange& r = it->second;
        if (std::find(r.users.begin(), r.users.end(), names[k]) == r.users.end()) r.users.push_back(names[k]);
        r.speed_min_rpm = std::min(r.speed_min_rpm, smin * gm.speed_ratio);
        r.speed_max_rpm = std::max(r.speed_max_rpm, smax * gm.speed_ratio);
        r.load_min_n = std::min(r.load_min_n, loads[k]);
        r.load_max_n = std::max(r.load_max_n, loads[k]);
      }
    }
  }
  std::vector<BearingOperatingRange> out;
  for (const auto& key : order) {
    BearingOperatingRange r = by_def.at(key);
    if (!with_margins) {
      out.push_back(r);
      continue;
    }
    // Margins: 5 % in speed; loads x0.5 ... x2 (dynamic loads with the instantaneous option, what-ifs).
    r.speed_min_rpm *= 0.95;
    r.speed_max_rpm *= 1.05;
    r.load_max_n = std::max(2.0 * r.load_max_n, 10.0);
    r.load_min_n = std::max(0.5 * r.load_min_n, 0.02 * r.load_max_n);
    out.push_back(r);
  }
  return out;
}

}  // namespace bullgear::gear_dyn
