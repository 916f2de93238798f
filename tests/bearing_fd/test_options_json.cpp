// The solver options as JSON are the identity of a table (tables/format.hpp, input_hash): every field
// must be serialised, and a change of any field must change the JSON.
#include <doctest/doctest.h>

#include <functional>
#include <string>
#include <vector>

#include "bearing_fd/options_json.hpp"

namespace { namespace BULLGEAR_UNITY_ID {  // this file's own names in a unity batch (tests/CMakeLists.txt)

using namespace bullgear;
using namespace bullgear::bearing_fd;

TEST_CASE("solver options: every field is serialised (fails when a field is added but not to to_json)") {
  // aggregate_field_count counts the members of the struct itself; to_json must have one key per field.
  // A new field in JournalOptions/ThrustOptions makes the count differ until to_json (and the
  // perturbation list below) are extended.
  // JournalOptions::factorization is written only when it is not the default (tables made before it
  // existed keep their hash), so the default JSON has one key less and the non-default one all.
  CHECK(detail::aggregate_field_count<JournalOptions>() == to_json(JournalOptions{}).size() + 1);
  JournalOptions all;
  all.factorization = FvFactorization::cholmod;
  CHECK(detail::aggregate_field_count<JournalOptions>() == to_json(all).size());
  CHECK(detail::aggregate_field_count<ThrustOptions>() == to_json(ThrustOptions{}).size());
  // The counting itself is right on known aggregates.
  struct Three {
    int a = 0;
    double b = 1.0;
    bool c = false;
  };
  CHECK(detail::aggregate_field_count<Three>() == 3);
}

TEST_CASE("solver options: changing any one field changes the JSON, and only its own key") {
  const std::vector<std::pair<std::string, std::function<void(JournalOptions&)>>> journal{
      {"n_circumferential", [](JournalOptions& o) { o.n_circumferential = 97; }},
      {"n_axial", [](JournalOptions& o) { o.n_axial = 13; }},
      {"force_tolerance", [](JournalOptions& o) { o.force_tolerance *= 2; }},
      {"max_equilibrium_iterations", [](JournalOptions& o) { o.max_equilibrium_iterations += 1; }},
      {"max_active_set_iterations", [](JournalOptions& o) { o.max_active_set_iterations += 1; }},
      {"linearized_coefficients", [](JournalOptions& o) { o.linearized_coefficients = !o.linearized_coefficients; }},
      {"place_free_boundary", [](JournalOptions& o) { o.place_free_boundary = !o.place_free_boundary; }},
      {"perturbation", [](JournalOptions& o) { o.perturbation *= 2; }},
      {"max_eccentricity", [](JournalOptions& o) { o.max_eccentricity = 0.9; }},
      {"whirl_ratio", [](JournalOptions& o) { o.whirl_ratio = 0.5; }},
      {"factorization", [](JournalOptions& o) { o.factorization = FvFactorization::cholmod; }},
  };
  CHECK(journal.size() == detail::aggregate_field_count<JournalOptions>());
  const Json j0 = to_json(JournalOptions{});
  for (const auto& field : journal) {
    const auto& key = field.first;  // not a structured binding: CHECK_MESSAGE's lambda (clang < 16)
    const auto& change = field.second;
    JournalOptions o;
    change(o);
    const Json j = to_json(o);
    REQUIRE_MESSAGE(j.contains(key), key);
    CHECK_MESSAGE((!j0.contains(key) || j.at(key) != j0.at(key)), key);
    Json same = j;
    if (j0.contains(key))
      same[key] = j0.at(key);
    else
      same.erase(key);  // written only when not the default
    CHECK_MESSAGE(same == j0, key);
  }
  CHECK(!j0.contains("factorization"));  // the default (UMFPACK) leaves every table's hash as it was
  const std::vector<std::pair<std::string, std::function<void(ThrustOptions&)>>> thrust{
      {"n_radial", [](ThrustOptions& o) { o.n_radial = 11; }},
      {"n_circumferential", [](ThrustOptions& o) { o.n_circumferential = 17; }},
      {"load_tolerance", [](ThrustOptions& o) { o.load_tolerance *= 2; }},
      {"max_equilibrium_iterations", [](ThrustOptions& o) { o.max_equilibrium_iterations += 1; }},
      {"max_active_set_iterations", [](ThrustOptions& o) { o.max_active_set_iterations += 1; }},
      {"whirl_ratio", [](ThrustOptions& o) { o.whirl_ratio = 0.5; }},
      {"cavitation", [](ThrustOptions& o) { o.cavitation = Cavitation::none; }},
      {"grid_stretching", [](ThrustOptions& o) { o.grid_stretching = 0.1; }},
  };
  CHECK(thrust.size() == detail::aggregate_field_count<ThrustOptions>());
  const Json t0 = to_json(ThrustOptions{});
  for (const auto& field : thrust) {
    const auto& key = field.first;
    const auto& change = field.second;
    ThrustOptions o;
    change(o);
    const Json j = to_json(o);
    CHECK_MESSAGE(j.at(key) != t0.at(key), key);
    Json same = j;
    same[key] = t0.at(key);
    CHECK_MESSAGE(same == t0, key);
  }
}
}}  // namespace BULLGEAR_UNITY_ID
