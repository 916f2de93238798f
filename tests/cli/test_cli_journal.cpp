// End-to-end tests of `bullgear journal`: every JSON key of issue 2, the table format, --out
// written atomically, Lund & Thomsen reproduced through the CLI, bad input -> exit 2 naming the
// field and the range, nothing written.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/json_reader.hpp"
#include "tests/cli/cli_support.hpp"

namespace { namespace BULLGEAR_UNITY_ID {  // this file's own names in a unity batch (tests/CMakeLists.txt)

namespace fs = std::filesystem;
using bullgear::Json;

namespace {

using cli_test::Run;
fs::path journal_scratch() { return cli_test::scratch_dir("journal"); }
Run run_bullgear(const std::string& args) { return cli_test::run_bullgear_in(journal_scratch(), args); }

std::string lund_file() { return (fs::path(BULLGEAR_SOURCE_DIR) / "cases" / "bearings" / "lund_thomsen_1978.json").string(); }

// A bearing file with one key changed (or added), in the scratch directory.
std::string bearing_variant(const std::string& key, const Json& value, const std::string& name) {
  Json j = bullgear::read_json_file(lund_file());
  j[key] = value;
  const fs::path p = journal_scratch() / name;
  std::ofstream(p) << j.dump(2);
  return p.string();
}

// W for the Sommerfeld number s with the case file's D, L, c, mu at 3000 rpm.
double lund_load(double s) {
  const Json j = bullgear::read_json_file(lund_file());
  const double d = j.at("diameter_m"), l = j.at("length_m"), c = j.at("radial_clearance_m"), mu = j.at("viscosity_pa_s");
  return mu * 50.0 * l * d / s * std::pow(0.5 * d / c, 2);
}

}  // namespace

TEST_CASE("cli journal: JSON output has every key and reproduces a Lund & Thomsen row") {
  // Row eps = 0.477: S = 0.58, attitude 51.01, Kxx 2.67, Kxy 3.70, Kyx -0.78, Kyy 1.75,
  // Bxx 6.96, Bxy = Byx 1.94, Byy 2.40 (tests/data/lund_thomsen_1978_LD0.5.csv).
  std::ostringstream args;
  args.precision(17);
  args << "journal --bearing " << lund_file() << " --speed-rpm 3000 --load-n " << lund_load(0.58);
  const Run r = run_bullgear(args.str());
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const Json j = bullgear::parse_json_text(r.out, "stdout");
  for (const char* k : {"eccentricity_ratio", "attitude_angle_deg", "sommerfeld_number", "min_film_thickness_m",
                        "max_pressure_pa", "stiffness_n_per_m", "damping_ns_per_m", "load_frame", "converged",
                        "equilibrium_iterations", "active_set_iterations", "grid"})
    CHECK_MESSAGE(j.contains(k), k);
  CHECK(j.at("converged").get<bool>());
  CHECK(j.at("sommerfeld_number").get<double>() == doctest::Approx(0.58).epsilon(1e-12));
  CHECK(j.at("eccentricity_ratio").get<double>() == doctest::Approx(0.477).epsilon(0.03));
  CHECK(j.at("attitude_angle_deg").get<double>() == doctest::Approx(51.01).epsilon(0.03));
  const Json& kb = j.at("load_frame").at("K_bar");
  const Json& bb = j.at("load_frame").at("B_bar");
  CHECK(kb[0][0].get<double>() == doctest::Approx(2.67).epsilon(0.03));
  CHECK(kb[0][1].get<double>() == doctest::Approx(3.70).epsilon(0.03));
  CHECK(std::abs(kb[1][0].get<double>() + 0.78) < 0.03);
  CHECK(kb[1][1].get<double>() == doctest::Approx(1.75).epsilon(0.03));
  CHECK(bb[0][0].get<double>() == doctest::Approx(6.96).epsilon(0.03));
  CHECK(bb[0][1].get<double>() == doctest::Approx(1.94).epsilon(0.03));
  CHECK(bb[1][0].get<double>() == doctest::Approx(1.94).epsilon(0.03));
  CHECK(bb[1][1].get<double>() == doctest::Approx(2.40).epsilon(0.03));
  // Load angle 0: the load frame is the bearing frame, so K = K_bar W / c.
  const double w = lund_load(0.58), c = 1e-4;
  CHECK(j.at("stiffness_n_per_m")[0][1].get<double>() == doctest::Approx(kb[0][1].get<double>() * w / c).epsilon(1e-9));
  CHECK(j.at("min_film_thickness_m").get<double>() ==
        doctest::Approx(c * (1 - j.at("eccentricity_ratio").get<double>())).epsilon(1e-9));
  CHECK(j.at("max_pressure_pa").get<double>() > w / (0.1 * 0.05));  // above the mean pressure
}

TEST_CASE("cli journal: a rotated load rotates the bearing-frame matrices, not the load-frame ones") {
  // Plain bearing: axisymmetric, so K_bar is (to the grid's rotation error) independent of the load
  // angle, while the (y, z) matrices rotate with it.
  const std::string plain = bearing_variant("geometry", "plain", "plain.json");
  Json p = bullgear::read_json_file(plain);
  p.erase("lands");
  std::ofstream(plain) << p.dump(2);
  const Run a = run_bullgear("journal --bearing " + plain + " --speed-rpm 3000 --load-n 5000");
  const Run b = run_bullgear("journal --bearing " + plain + " --speed-rpm 3000 --load-n 5000 --load-angle-deg 90");
  REQUIRE_MESSAGE(a.code == 0, a.err);
  REQUIRE_MESSAGE(b.code == 0, b.err);
  const Json ja = bullgear::parse_json_text(a.out, "a"), jb = bullgear::parse_json_text(b.out, "b");
  const double kxx = ja.at("load_frame").at("K_bar")[0][0].get<double>();
  CHECK(jb.at("load_frame").at("K_bar")[0][0].get<double>() == doctest::Approx(kxx).epsilon(2e-3));
  // load along +z: Lund x = +z, so k_zz (bearing frame) = K_xx (load frame)
  CHECK(jb.at("stiffness_n_per_m")[1][1].get<double>() ==
        doctest::Approx(ja.at("stiffness_n_per_m")[0][0].get<double>()).epsilon(2e-3));
}

TEST_CASE("cli journal: table format, grid option and --out") {
  const fs::path out = journal_scratch() / "journal_result.json";
  fs::remove(out);
  const Run t = run_bullgear("journal --bearing " + lund_file() + " --speed-rpm 3000 --load-n 8000 --format table --grid 48x16");
  REQUIRE_MESSAGE(t.code == 0, t.err);
  CHECK(t.out.find("eccentricity ratio") != std::string::npos);
  CHECK(t.out.find("K_bar") != std::string::npos);
  CHECK(t.out.find("48 circumferential x 16 axial") != std::string::npos);
  const Run f = run_bullgear("journal --bearing " + lund_file() + " --speed-rpm 3000 --load-n 8000 --out " + out.string());
  REQUIRE_MESSAGE(f.code == 0, f.err);
  CHECK(f.out.empty());
  const Json j = bullgear::read_json_file(out.string());
  CHECK(j.at("grid").at("circumferential").get<int>() == 72);
  CHECK(j.at("grid").at("axial").get<int>() == 32);
  // --factorization cholmod: the same point to round-off (docs/performance/journal.md, step 6).
  const Run c = run_bullgear("journal --bearing " + lund_file() + " --speed-rpm 3000 --load-n 8000 --factorization cholmod");
  REQUIRE_MESSAGE(c.code == 0, c.err);
  const Json jc = Json::parse(c.out);
  CHECK(std::abs(jc.at("eccentricity_ratio").get<double>() - j.at("eccentricity_ratio").get<double>()) < 1e-9);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const double k = j.at("stiffness_n_per_m")[a][b].get<double>(), kc = jc.at("stiffness_n_per_m")[a][b].get<double>();
      CHECK(std::abs(kc - k) < 1e-8 * std::abs(k) + 1e-3);
    }
}

TEST_CASE("cli journal: bad input -> exit 2, the field and range named, nothing written") {
  const fs::path out = journal_scratch() / "must_not_exist.json";
  fs::remove(out);
  const std::string o = " --out " + out.string();
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"journal --bearing " + bearing_variant("diameter_m", -0.1, "neg.json") + " --speed-rpm 3000 --load-n 1000",
       "diameter_m: value -0.1 is outside the allowed range (0, inf)"},
      {"journal --bearing " + bearing_variant("length_m", nullptr, "null.json") + " --speed-rpm 3000 --load-n 1000",
       "length_m: expected a number"},
      {"journal --bearing " + bearing_variant("radial_clearance_m", 0.05, "clear.json") + " --speed-rpm 3000 --load-n 1000",
       "radial_clearance_m: value 0.05 is outside the allowed range (0, 0.05)"},
      {"journal --bearing " + bearing_variant("viscosity_pas", 0.02, "typo.json") + " --speed-rpm 3000 --load-n 1000",
       "viscosity_pas: unknown key"},
      {"journal --bearing " + lund_file() + " --speed-rpm -5 --load-n 1000", "--speed-rpm: value -5 is outside"},
      {"journal --bearing " + lund_file() + " --speed-rpm 3000 --load-n nan", "--load-n"},
      {"journal --bearing " + lund_file() + " --speed-rpm 3000 --load-n 1000 --grid 4x2", "--grid: circumferential count 4"},
      {"journal --bearing " + lund_file() + " --speed-rpm 3000 --load-n 1e9", "load exceeds capacity"},
      {"journal --bearing " + lund_file() + " --speed-rpm 3000 --load-n 1000 --factorization lu",
       "--factorization: \"lu\" is not one of \"umfpack\", \"cholmod\""},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    const Run r = run_bullgear(c.args + o);
    CHECK(r.code == 2);
    CHECK_MESSAGE(r.err.find(c.expect) != std::string::npos, r.err);
    CHECK_FALSE(fs::exists(out));
  }
  // the capacity message gives the largest load found
  const Run cap = run_bullgear("journal --bearing " + lund_file() + " --speed-rpm 3000 --load-n 1e9");
  CHECK(cap.err.find("the largest load carried") != std::string::npos);
}
}}  // namespace BULLGEAR_UNITY_ID
