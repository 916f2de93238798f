#include "design/variant_checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "common/content_checksum.hpp"
#include "common/input_error.hpp"

namespace bullgear::design {

namespace {

Json num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

double get(const Json& j) {
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    throw std::runtime_error("not a number: " + s);
  }
  return j.get<double>();
}

Json nums(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}

std::vector<double> get_nums(const Json& j) {
  std::vector<double> v;
  for (const auto& x : j) v.push_back(get(x));
  return v;
}

Json metrics_json(const FilmMetrics& m) {
  return {{"journal", m.journal}, {"converged", m.converged}, {"message", m.message},
          {"speed_rpm", num(m.speed_rpm)}, {"load_n", num(m.load_n)},
          {"min_film_thickness_m", num(m.min_film_thickness_m)}, {"max_pressure_pa", num(m.max_pressure_pa)},
          {"friction_power_w", num(m.friction_power_w)}, {"power_loss_w", num(m.power_loss_w)},
          {"inlet_flow_m3_per_s", num(m.inlet_flow_m3_per_s)}, {"side_leakage_m3_per_s", num(m.side_leakage_m3_per_s)},
          {"effective_temperature_c", num(m.effective_temperature_c)}, {"max_temperature_c", num(m.max_temperature_c)},
          {"eccentricity_ratio", num(m.eccentricity_ratio)}, {"attitude_angle_rad", num(m.attitude_angle_rad)},
          {"sommerfeld_number", num(m.sommerfeld_number)}, {"load_capacity_n", num(m.load_capacity_n)},
          {"load_capacity_ratio", num(m.load_capacity_ratio)},
          {"k", {num(m.k[0][0]), num(m.k[0][1]), num(m.k[1][0]), num(m.k[1][1])}},
          {"c", {num(m.c[0][0]), num(m.c[0][1]), num(m.c[1][0]), num(m.c[1][1])}},
          {"film_thickness_pivot_m", num(m.film_thickness_pivot_m)}};
}

FilmMetrics metrics_from(const Json& j) {
  FilmMetrics m;
  m.journal = j.at("journal").get<bool>();
  m.converged = j.at("converged").get<bool>();
  m.message = j.at("message").get<std::string>();
  m.speed_rpm = get(j.at("speed_rpm"));
  m.load_n = get(j.at("load_n"));
  m.min_film_thickness_m = get(j.at("min_film_thickness_m"));
  m.max_pressure_pa = get(j.at("max_pressure_pa"));
  m.friction_power_w = get(j.at("friction_power_w"));
  m.power_loss_w = get(j.at("power_loss_w"));
  m.inlet_flow_m3_per_s = get(j.at("inlet_flow_m3_per_s"));
  m.side_leakage_m3_per_s = get(j.at("side_leakage_m3_per_s"));
  m.effective_temperature_c = get(j.at("effective_temperature_c"));
  m.max_temperature_c = get(j.at("max_temperature_c"));
  m.eccentricity_ratio = get(j.at("eccentricity_ratio"));
  m.attitude_angle_rad = get(j.at("attitude_angle_rad"));
  m.sommerfeld_number = get(j.at("sommerfeld_number"));
  m.load_capacity_n = get(j.at("load_capacity_n"));
  m.load_capacity_ratio = get(j.at("load_capacity_ratio"));
  const auto k = get_nums(j.at("k")), c = get_nums(j.at("c"));
  if (k.size() != 4 || c.size() != 4) throw std::runtime_error("k and c need 4 values");
  for (int i = 0; i < 4; ++i) {
    m.k[i / 2][i % 2] = k[static_cast<size_t>(i)];
    m.c[i / 2][i % 2] = c[static_cast<size_t>(i)];
  }
  m.film_thickness_pivot_m = get(j.at("film_thickness_pivot_m"));
  return m;
}

Json site_json(const SiteResult& s) {
  Json pts = Json::array(), ms = Json::array();
  for (const auto& p : s.points)
    pts.push_back({{"label", p.label}, {"speed_rpm", num(p.speed_rpm)}, {"load_n", num(p.load_n)},
                   {"load_angle_rad", num(p.load_angle_rad)}});
  for (const auto& m : s.metrics) ms.push_back(metrics_json(m));
  return {{"name", s.name}, {"path", s.path}, {"journal", s.journal}, {"bearing_hash", s.bearing_hash},
          {"points", pts}, {"metrics", ms}};
}

SiteResult site_from(const Json& j) {
  SiteResult s;
  s.name = j.at("name").get<std::string>();
  s.path = j.at("path").get<std::string>();
  s.journal = j.at("journal").get<bool>();
  s.bearing_hash = j.at("bearing_hash").get<std::string>();
  for (const auto& p : j.at("points"))
    s.points.push_back({p.at("label").get<std::string>(), get(p.at("speed_rpm")), get(p.at("load_n")), get(p.at("load_angle_rad"))});
  for (const auto& m : j.at("metrics")) s.metrics.push_back(metrics_from(m));
  return s;
}

Json dynamics_json(const DynamicsSummary& d) {
  Json regions = Json::array(), pp = Json::object(), rms = Json::object();
  for (const auto& r : d.nonlinear_regions) regions.push_back({num(r.from_rpm), num(r.to_rpm)});
  for (const auto& [k, v] : d.peak_to_peak) pp[k] = nums(v);
  for (const auto& [k, v] : d.rms) rms[k] = nums(v);
  return {{"computed", d.computed}, {"condition", d.condition}, {"speeds_rpm", nums(d.speeds_rpm)}, {"regime", d.regime},
          {"peak_to_peak", pp}, {"rms", rms}, {"nonlinear_regions", regions},
          {"failed_speeds_rpm", nums(d.failed_speeds_rpm)}, {"failures", d.failures},
          {"nonlinear_width_rpm", num(d.nonlinear_width_rpm)}, {"nonlinear_width_in_range_rpm", num(d.nonlinear_width_in_range_rpm)},
          {"operating_from_rpm", num(d.operating_from_rpm)}, {"operating_to_rpm", num(d.operating_to_rpm)},
          {"seconds", num(d.seconds)}};
}

DynamicsSummary dynamics_from(const Json& j) {
  DynamicsSummary d;
  d.computed = j.at("computed").get<bool>();
  d.condition = j.at("condition").get<std::string>();
  d.speeds_rpm = get_nums(j.at("speeds_rpm"));
  d.regime = j.at("regime").get<std::vector<std::string>>();
  for (const auto& [k, v] : j.at("peak_to_peak").items()) d.peak_to_peak[k] = get_nums(v);
  for (const auto& [k, v] : j.at("rms").items()) d.rms[k] = get_nums(v);
  for (const auto& r : j.at("nonlinear_regions")) d.nonlinear_regions.push_back({get(r.at(0)), get(r.at(1))});
  d.failed_speeds_rpm = get_nums(j.at("failed_speeds_rpm"));
  d.failures = j.at("failures").get<std::vector<std::string>>();
  d.nonlinear_width_rpm = get(j.at("nonlinear_width_rpm"));
  d.nonlinear_width_in_range_rpm = get(j.at("nonlinear_width_in_range_rpm"));
  d.operating_from_rpm = get(j.at("operating_from_rpm"));
  d.operating_to_rpm = get(j.at("operating_to_rpm"));
  d.seconds = get(j.at("seconds"));
  return d;
}

}  // namespace

Json dynamics_exact_json(const DynamicsSummary& d) { return dynamics_json(d); }
DynamicsSummary dynamics_from_exact_json(const Json& j) { return dynamics_from(j); }

Json variant_checkpoint_json(const VariantResult& v, const Json& identity) {
  Json sites = Json::array();
  for (const auto& s : v.design.bearings) sites.push_back(site_json(s));
  Json j{{"format", "bullgear-whatif-variant"}, {"version", 1}, {"identity", identity}, {"index", v.index},
         {"values", nums(v.values)}, {"ok", v.ok}, {"error", v.error}, {"seconds", num(v.seconds)},
         {"bearings", sites}, {"dynamics", dynamics_json(v.design.dynamics)}};
  add_checksum(j);
  return j;
}

VariantResult variant_from_checkpoint(const Json& j, const Json& identity, const std::string& source) {
  if (!j.is_object() || j.value("format", "") != "bullgear-whatif-variant" || j.value("version", 0) != 1)
    throw InputError(source, "not a what-if variant checkpoint (format bullgear-whatif-variant, version 1)");
  verify_checksum(j, source, true);
  if (j.at("identity") != identity)
    throw InputError(source, "the variant was computed by a different what-if run (case, --vary or settings differ)");
  try {
    VariantResult v;
    v.index = j.at("index").get<int>();
    v.values = get_nums(j.at("values"));
    v.ok = j.at("ok").get<bool>();
    v.error = j.at("error").get<std::string>();
    v.seconds = get(j.at("seconds"));
    for (const auto& s : j.at("bearings")) v.design.bearings.push_back(site_from(s));
    v.design.dynamics = dynamics_from(j.at("dynamics"));
    return v;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(source, std::string("unreadable what-if variant checkpoint: ") + e.what());
  }
}

std::string variant_checkpoint_path(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "variant_%06d.json", index);
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace bullgear::design
