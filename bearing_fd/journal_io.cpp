// Journal-bearing specification: strict JSON reading/writing and validation of the geometry.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bearing_fd/journal.hpp"
#include "bearing_fd/tilting_pad_journal.hpp"

namespace bullgear::bearing_fd {
namespace {

constexpr int kMinGridCircumferential = 8;
constexpr int kMaxGrid = 4000;
constexpr int kMinGridAxial = 2;

std::string cavitation_name(Cavitation c) {
  switch (c) {
    case Cavitation::none: return "none";
    case Cavitation::half_sommerfeld: return "half_sommerfeld";
    case Cavitation::reynolds: return "reynolds";
  }
  return "reynolds";
}

// Wraps an angle in degrees into [0, 360).
double wrap360(double a) {
  double r = std::fmod(a, 360.0);
  return r < 0.0 ? r + 360.0 : r;
}

}  // namespace

JournalBearing journal_bearing_from_json(const Json& j, const std::string& path) {
  JsonReader r(j, path);
  JournalBearing b;
  const std::string type = r.choice("type", {"journal"});
  (void)type;
  b.name = r.string_or("name", "");
  b.diameter_m = r.number("diameter_m", Range::positive());
  b.length_m = r.number("length_m", Range::positive());
  b.radial_clearance_m = r.number("radial_clearance_m", {0.0, 0.5 * b.diameter_m, true, true});
  b.viscosity_pa_s = read_oil_and_thermal(r, b.thermal);
  if (b.thermal.has_oil) b.viscosity_pa_s = isothermal_viscosity(b.thermal, 0.0);
  const std::string geometry = r.choice_or("geometry", "plain", {"plain", "axial_grooves", "tilting_pad"});
  if (geometry == "tilting_pad")
    b.tilting_pad = tilting_pad_geometry_from_json(r.child("tilting_pad"), r.field("tilting_pad"), b.diameter_m);
  else if (r.has("tilting_pad"))
    throw InputError(r.field("tilting_pad"), "only allowed with \"geometry\": \"tilting_pad\"");
  if (geometry == "axial_grooves") {
    const Json& lands = r.child("lands");
    const std::string lands_field = r.field("lands");
    if (!lands.is_array() || lands.empty())
      throw InputError(lands_field, "expected a non-empty array of {center_deg, arc_deg} objects");
    for (std::size_t i = 0; i < lands.size(); ++i) {
      JsonReader lr(lands[i], lands_field + "[" + std::to_string(i) + "]");
      JournalLand land;
      land.center_deg = lr.number("center_deg", Range::any());
      land.arc_deg = lr.number("arc_deg", Range::open_closed(0.0, 360.0));  // 360: one land, a feed line
      lr.finish();
      b.lands.push_back(land);
    }
    const std::string ref = r.choice_or("land_reference", "bearing", {"bearing", "max_film"});
    b.land_reference = ref == "max_film" ? LandReference::max_film : LandReference::bearing;
  } else if (r.has("lands")) {
    throw InputError(r.field("lands"), "only allowed with \"geometry\": \"axial_grooves\"");
  } else if (r.has("land_reference")) {
    throw InputError(r.field("land_reference"), "only allowed with \"geometry\": \"axial_grooves\"");
  }
  const std::string shear = r.choice_or("cavitated_shear", "film_fraction", {"film_fraction", "full_film"});
  b.cavitated_shear = shear == "full_film" ? CavitatedShear::full_film : CavitatedShear::film_fraction;
  const std::string cav = r.choice_or("cavitation", "reynolds", {"reynolds", "half_sommerfeld"});
  b.cavitation = cav == "half_sommerfeld" ? Cavitation::half_sommerfeld : Cavitation::reynolds;
  if (const Json* g = r.optional_child("grid")) {
    JsonReader gr(*g, r.field("grid"));
    b.grid_circumferential = gr.integer("circumferential", kMinGridCircumferential, kMaxGrid);
    b.grid_axial = gr.integer("axial", kMinGridAxial, kMaxGrid);
    gr.finish();
  }
  r.allow("notes");
  r.allow("source");
  r.finish();
  const std::string prefix = path.empty() ? "" : path + ".";
  try {
    validate(b);
  } catch (const InputError& e) {
    // validate() names struct fields; prefix them with the JSON location.
    throw InputError(prefix + e.field(), std::string(e.what()).substr(e.field().size() + 2));
  }
  return b;
}

Json journal_bearing_to_json(const JournalBearing& b) {
  Json j;
  j["type"] = "journal";
  if (!b.name.empty()) j["name"] = b.name;
  j["diameter_m"] = b.diameter_m;
  j["length_m"] = b.length_m;
  j["radial_clearance_m"] = b.radial_clearance_m;
  write_oil_and_thermal(j, b.thermal, b.viscosity_pa_s);
  if (b.tilting_pad) {
    j["geometry"] = "tilting_pad";
    j["tilting_pad"] = tilting_pad_geometry_to_json(*b.tilting_pad);
  } else if (b.lands.empty()) {
    j["geometry"] = "plain";
  } else {
    j["geometry"] = "axial_grooves";
    Json lands = Json::array();
    for (const JournalLand& l : b.lands) lands.push_back({{"center_deg", l.center_deg}, {"arc_deg", l.arc_deg}});
    j["lands"] = lands;
    if (b.land_reference == LandReference::max_film) j["land_reference"] = "max_film";
  }
  j["cavitation"] = cavitation_name(b.cavitation);
  if (b.cavitated_shear == CavitatedShear::full_film) j["cavitated_shear"] = "full_film";
  if (b.grid_circumferential > 0 || b.grid_axial > 0)
    j["grid"] = {{"circumferential", b.grid_circumferential}, {"axial", b.grid_axial}};
  return j;
}

void validate(const JournalBearing& b) {
  check_range("diameter_m", b.diameter_m, Range::positive());
  check_range("length_m", b.length_m, Range::positive());
  // The clearance must be smaller than the radius (a film thinner than the journal); anything
  // else is not a journal bearing.
  check_range("radial_clearance_m", b.radial_clearance_m, {0.0, 0.5 * b.diameter_m, true, true});
  if (b.thermal.has_oil)
    validate(b.thermal);
  else
    check_range("viscosity_pa_s", b.viscosity_pa_s, Range::positive());
  if (b.thermal.model != ThermalModel::isothermal) validate(b.thermal);
  // docs/thermal.md "Across the film": tilting-pad journals only so far (on fixed-geometry journals,
  // with their large striated zones, the Picard loop of the band fields did not converge).
  if (b.thermal.across_film_points != 0 && !b.tilting_pad)
    throw InputError("thermal.across_film_points",
                     "value " + std::to_string(b.thermal.across_film_points) +
                         ": the temperature across the film is available for tilting-pad journals only "
                         "(\"geometry\": \"tilting_pad\"); omit the key for the film-averaged thd");
  if (b.cavitation == Cavitation::none)
    throw InputError("cavitation", "\"none\" (full Sommerfeld) is not a bearing model; use \"reynolds\" or \"half_sommerfeld\"");
  if (b.grid_circumferential != 0)
    check_int_range("grid.circumferential", b.grid_circumferential, kMinGridCircumferential, kMaxGrid);
  if (b.grid_axial != 0) check_int_range("grid.axial", b.grid_axial, kMinGridAxial, kMaxGrid);
  if (b.tilting_pad) {
    if (!b.lands.empty()) throw InputError("lands", "a tilting-pad bearing has pads, not lands (leave lands empty)");
    validate(*b.tilting_pad);
    // All three thermal models (tilting_pad_thd.hpp: thd per pad, effective_temperature over the bearing).
  }
  if (b.land_reference == LandReference::max_film && b.lands.empty())
    throw InputError("land_reference", "\"max_film\" needs lands (geometry \"axial_grooves\")");
  // Lands: positive arcs that do not overlap (the grooves between them may have zero width).
  double total = 0.0;
  std::vector<std::pair<double, double>> spans;  // [start, end) in degrees, start in [0, 360)
  for (std::size_t i = 0; i < b.lands.size(); ++i) {
    const std::string f = "lands[" + std::to_string(i) + "]";
    check_range(f + ".center_deg", b.lands[i].center_deg, Range::any());
    check_range(f + ".arc_deg", b.lands[i].arc_deg, Range::open_closed(0.0, 360.0));
    total += b.lands[i].arc_deg;
    spans.emplace_back(wrap360(b.lands[i].center_deg - 0.5 * b.lands[i].arc_deg), 0.0);
    spans.back().second = spans.back().first + b.lands[i].arc_deg;
  }
  if (total > 360.0 + 1e-9)
    throw InputError("lands", "the arcs add up to " + format_number(total) + " deg; allowed range (0, 360]");
  std::sort(spans.begin(), spans.end());
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const double next_start = i + 1 < spans.size() ? spans[i + 1].first : spans[0].first + 360.0;
    if (spans.size() > 1 && spans[i].second > next_start + 1e-9)
      throw InputError("lands", "lands overlap (a land ends at " + format_number(wrap360(spans[i].second)) +
                                    " deg after the next one starts at " + format_number(wrap360(next_start)) +
                                    " deg)");
  }
}

}  // namespace bullgear::bearing_fd
