// End-to-end robustness contract (docs/robustness.md): output paths are checked before any
// computation (exit 2, the option named, nothing created); an edited table value or checkpoint point
// is detected and named; a second run into a locked --out is refused naming the holder, a stale lock
// does not block; a full disk is exit 1 with the output directory untouched and no temporaries left;
// SIGTERM stops a sweep with exit 143 and a message saying how to resume, and the resume equals the
// uninterrupted sweep.
#include <doctest/doctest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "cli_support.hpp"
#include "common/content_checksum.hpp"
#include "common/json_reader.hpp"
#include "common/output_lock.hpp"

namespace { namespace BULLGEAR_UNITY_ID {  // this file's own names in a unity batch (tests/CMakeLists.txt)

namespace fs = std::filesystem;
using bullgear::Json;
using cli_test::Run;
using cli_test::slurp;

namespace {

const fs::path& dir() {
  static const fs::path d = cli_test::scratch_dir("robustness");
  return d;
}
Run run_cli(const std::string& args) { return cli_test::run_bullgear_in(dir(), args); }

struct Cleanup {
  ~Cleanup() {
    std::error_code ec;
    fs::remove_all(fs::temp_directory_path() / ("bullgear_cli_robustness_" + std::to_string(::getpid())), ec);
  }
} cleanup;

// The reference case with constant bearings: sweeps need no tables and stay fast.
const std::string& constant_case() {
  static const std::string path = [] {
    const fs::path src = fs::path(BULLGEAR_SOURCE_DIR) / "cases" / "igc_paper.json";
    Json c = bullgear::read_json_file(src.string());
    for (auto& [key, b] : c.at("bearings").items()) {
      if (!b.is_object()) continue;
      std::string type = b.value("type", "");
      if (b.contains("file"))
        type = bullgear::read_json_file((src.parent_path() / b["file"].get<std::string>()).string()).at("type");
      if (type == "journal")
        b = Json{{"type", "constant_journal"}, {"k_n_per_m", {{5e8, 0}, {0, 5e8}}}, {"c_ns_per_m", {{5e4, 0}, {0, 5e4}}}};
      else
        b = Json{{"type", "constant_thrust"}, {"k_n_per_m", 2e8}, {"c_ns_per_m", 2e4}};
    }
    const fs::path p = dir() / "constant_case.json";
    std::ofstream(p) << c.dump(1);
    return p.string();
  }();
  return path;
}

std::string sweep_args(const fs::path& out, const std::string& extra = "", int transient_periods = 20, int to_rpm = 1600) {
  return "sweep --case " + constant_case() + " --condition 1 --from 1000 --to " + std::to_string(to_rpm) +
         " --step 100 --transient-periods " +
         std::to_string(transient_periods) + " --record-periods 16 --steps-per-period 32 --threads 1 --quiet --out " +
         out.string() + " " + extra;
}

// The documented run-dependent fields (docs/robustness.md) removed, at any depth.
Json without_timing(const Json& j) {
  if (j.is_object()) {
    Json o = Json::object();
    for (const auto& [k, v] : j.items())
      if (k != "wall_s" && k != "compute_wall_s" && k != "run_time_s" && k != "checksum" && k != "created_utc" &&
          k != "command_line")  // provenance: a resumed sweep's command line has --resume
        o[k] = without_timing(v);
    return o;
  }
  if (j.is_array()) {
    Json a = Json::array();
    for (const auto& v : j) a.push_back(without_timing(v));
    return a;
  }
  return j;
}

std::string bearing(const char* name) { return std::string(BULLGEAR_SOURCE_DIR) + "/cases/bearings/" + name + ".json"; }

}  // namespace

TEST_CASE("output paths are validated before any computation, nothing is created") {
  const fs::path file = dir() / "a_regular_file";
  std::ofstream(file) << "x";
  const fs::path blocked = file / "sub";  // parent is a regular file
  const fs::path adir = dir() / "a_directory";
  fs::create_directories(adir);
  struct Bad {
    std::string args, option;
  } cases[] = {
      {"modes --case " + constant_case() + " --condition 1 --out " + file.string(), "--out"},
      {"modes --case " + constant_case() + " --condition 1 --out " + blocked.string(), "--out"},
      {"tables --bearing " + bearing("igc_pinion_journal") + " --speeds 3000:9000:2 --loads 200:600:2 --out " +
           (dir() / "t.table.json").string() + " --csv " + adir.string(),
       "--csv"},
      {"tables --bearing " + bearing("igc_pinion_journal") + " --speeds 3000:9000:2 --loads 200:600:2 --out " +
           adir.string(),
       "--out"},
      {sweep_args(file), "--out"},
      {"journal --bearing " + bearing("igc_pinion_journal") + " --speed-rpm 9000 --load-n 400 --out " + adir.string(),
       "--out"},
      {"run --case " + constant_case() + " --condition 1 --speed-rpm 1000 --out " + blocked.string(), "--out"},
  };
  for (const auto& b : cases) {
    CAPTURE(b.args);
    const auto t0 = std::chrono::steady_clock::now();
    const Run r = run_cli(b.args);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(r.code == 2);
    CHECK(r.err.find(b.option) != std::string::npos);
    CHECK(s < 20.0);  // rejected up front (a Campbell diagram or a table would take longer)
  }
  CHECK_FALSE(fs::exists(dir() / "t.table.json"));
  CHECK_FALSE(fs::exists(fs::path(dir() / "t.table.json").string() + ".partial.json"));
  CHECK(fs::is_empty(adir));
  CHECK(slurp(file) == "x");
}

TEST_CASE("a table value edited by hand (k_xx x 1.5) is detected and named, not used") {
  const fs::path p = dir() / "pinion.table.json";
  const Run made = run_cli("tables --bearing " + bearing("igc_pinion_journal") + " --speeds 3000:9000:2 --loads 200:600:2 --out " +
                           p.string() + " --quiet");
  REQUIRE_MESSAGE(made.code == 0, made.err);
  REQUIRE(run_cli("table show " + p.string()).code == 0);
  Json t = bullgear::read_json_file(p.string());
  CHECK(t.at("checksum").get<std::string>() == bullgear::content_checksum(t));
  t["points"]["k_xx_n_per_m"][0][0] = t["points"]["k_xx_n_per_m"][0][0].get<double>() * 1.5;
  const fs::path edited = dir() / "edited.table.json";
  std::ofstream(edited) << t.dump(1);
  const Run r = run_cli("table show " + edited.string());
  CHECK(r.code == 2);
  CHECK(r.err.find(edited.string()) != std::string::npos);
  CHECK(r.err.find("checksum mismatch") != std::string::npos);
  const Run l = run_cli("table lookup " + edited.string() + " --speed-rpm 5000 --load-n 300");
  CHECK(l.code == 2);
  CHECK(l.out.empty());
}

TEST_CASE("a doctored checkpoint point is named in a warning and recomputed, results equal the uninterrupted run") {
  const fs::path out = dir() / "doctored";
  fs::remove_all(out);
  const Run ref = run_cli(sweep_args(out));
  REQUIRE_MESSAGE(ref.code == 0, ref.err);
  const std::string stats = slurp(out / "statistics.csv"), bif = slurp(out / "bifurcation.csv");
  const fs::path point = out / "checkpoint" / "point_1_up_00003.json";
  Json p = bullgear::read_json_file(point.string());
  p["exact_state"]["q_nd"][0] = bullgear::hex_double(1.0);
  std::ofstream(point) << p.dump();
  fs::remove(out / "checkpoint" / "point_1_up_00005.json");
  fs::remove(out / "checkpoint" / "point_1_up_00006.json");
  const Run r = run_cli(sweep_args(out, "--resume"));
  CHECK(r.code == 0);
  CHECK(r.err.find("warning") != std::string::npos);
  CHECK(r.err.find(point.string()) != std::string::npos);
  CHECK(r.err.find("checksum mismatch") != std::string::npos);
  CHECK(slurp(out / "statistics.csv") == stats);
  CHECK(slurp(out / "bifurcation.csv") == bif);
  const Json summary = bullgear::read_json_file((out / "summary.json").string());
  CHECK(summary.at("checksum").get<std::string>() == bullgear::content_checksum(summary));
  CHECK(summary.at("file_checksums").contains("statistics.csv"));
}

TEST_CASE("two runs into one --out: the second is refused naming the holder, a stale lock does not block") {
  const fs::path out = dir() / "locked";
  fs::remove_all(out);
  fs::create_directories(out);
  {
    const bullgear::OutputLock held(bullgear::directory_lock_path(out.string()), "test");
    const Run r = run_cli(sweep_args(out));
    CHECK(r.code == 2);
    CHECK(r.err.find("pid " + std::to_string(::getpid())) != std::string::npos);
    CHECK(r.err.find("another bullgear run") != std::string::npos);
    CHECK_FALSE(fs::exists(out / "summary.json"));
    CHECK_FALSE(fs::exists(out / "checkpoint"));
  }
  // A lock file left by a process that died (no flock held), plus its temporaries.
  std::ofstream(bullgear::directory_lock_path(out.string())) << "pid 999999\n";
  std::ofstream(out / "statistics.csv.tmp.999999") << "half";
  fs::create_directories(out / ".staging-999999");
  const Run r = run_cli(sweep_args(out));
  CHECK_MESSAGE(r.code == 0, r.err);
  CHECK(fs::exists(out / "summary.json"));
  CHECK_FALSE(fs::exists(out / "statistics.csv.tmp.999999"));
  CHECK_FALSE(fs::exists(out / ".staging-999999"));
  CHECK_FALSE(fs::exists(bullgear::directory_lock_path(out.string())));  // released at the end
}

TEST_CASE("a full disk is exit 1, the output directory keeps its previous result set, no temporaries stay") {
  const fs::path mnt = dir() / "tiny_fs";
  fs::create_directories(mnt);
  // 1 MB tmpfs, filled to 16 kB free before the second run. Needs root (CI containers run as root).
  if (::geteuid() != 0 || ::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=1m") != 0) {
    MESSAGE("skipped: cannot mount a tmpfs here (not root)");
    return;
  }
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  const fs::path out = mnt / "out";
  // A previous, complete result set of a smaller sweep (fits), then fill the disk.
  const std::string small = "sweep --case " + constant_case() +
                            " --condition 1 --from 1000 --to 1100 --step 100 --transient-periods 20 --record-periods 8 "
                            "--steps-per-period 32 --threads 1 --quiet --out " + out.string();
  const Run first = run_cli(small);
  REQUIRE_MESSAGE(first.code == 0, first.err);
  const std::string old_summary = slurp(out / "summary.json"), old_stats = slurp(out / "statistics.csv");
  // Leave 16 kB: the new run fails writing its checkpoint or staging its result files.
  const auto avail = fs::space(mnt).available;
  REQUIRE(avail > 16 * 1024);
  std::ofstream(mnt / "filler", std::ios::binary) << std::string(avail - 16 * 1024, 'x');
  const Run r = run_cli(sweep_args(out));
  CHECK(r.code == 1);
  CHECK(r.err.find("No space left on device") != std::string::npos);
  CHECK(slurp(out / "summary.json") == old_summary);  // the old set, complete, untouched
  CHECK(slurp(out / "statistics.csv") == old_stats);
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    CHECK_MESSAGE(n.find(".tmp.") == std::string::npos, n);
    CHECK_MESSAGE(n.rfind(".staging-", 0) != 0, n);
  }
}

TEST_CASE("SIGTERM stops a sweep after the current point: exit 143, how to resume, and the resume is exact") {
  const fs::path ref = dir() / "term_ref", out = dir() / "term";
  fs::remove_all(ref);
  fs::remove_all(out);
  // Long transients (about a second per speed) so that the signal arrives while the sweep runs; three
  // speeds: the signal comes once the first is checkpointed, so the second is interrupted and the
  // resume has a finished point to keep and two to compute (under ASan a speed takes ~15 s).
  const Run full = run_cli(sweep_args(ref, "", 4000, 1200));
  REQUIRE_MESSAGE(full.code == 0, full.err);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string err = (dir() / "term_stderr").string();
    std::freopen(err.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    ::execl("/bin/sh", "sh", "-c", (std::string("exec ") + BULLGEAR_EXE + " " + sweep_args(out, "", 4000, 1200)).c_str(), nullptr);
    ::_exit(127);
  }
  const fs::path first = out / "checkpoint" / "point_1_up_00000.json";
  for (int i = 0; i < 6000 && !fs::exists(first); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  const std::string err = slurp(dir() / "term_stderr");
  if (code == 0) {
    MESSAGE("the sweep finished before the signal arrived");
  } else {
    CHECK(code == 143);
    CHECK(err.find("interrupted") != std::string::npos);
    CHECK(err.find("--resume") != std::string::npos);
    CHECK_FALSE(fs::exists(out / "summary.json"));
  }
  const Run resumed = run_cli(sweep_args(out, "--resume", 4000, 1200));
  REQUIRE_MESSAGE(resumed.code == 0, resumed.err);
  for (const char* f : {"statistics.csv", "bifurcation.csv", "impact.csv", "waterfall_y4.csv"}) {
    CAPTURE(f);
    CHECK(slurp(out / f) == slurp(ref / f));
  }
  Json a = bullgear::read_json_file((ref / "summary.json").string()), b = bullgear::read_json_file((out / "summary.json").string());
  CHECK(without_timing(a) == without_timing(b));
}
}}  // namespace BULLGEAR_UNITY_ID
