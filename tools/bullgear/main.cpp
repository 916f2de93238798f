// bullgear: dispatch to the registered subcommands, turn errors into messages and exit codes.
#include <algorithm>
#include <chrono>
#include <thread>
#include <cstdio>
#include <exception>
#include <set>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/input_error.hpp"
#include "common/interrupt.hpp"
#include "common/provenance.hpp"
#include "common/version.hpp"
#include "dist/placement.hpp"
#include "tools/bullgear/command.hpp"

namespace bullgear::cli {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

static void print_usage() {
  auto cmds = registry();
  std::sort(cmds.begin(), cmds.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  std::printf(
      "bullgear %s (%s): oil-film bearing coefficients and nonlinear dynamics of geared rotor systems\n\n"
      "usage: bullgear <command> [options]      (bullgear <command> --help lists every option)\n\ncommands:\n",
      kVersion, kGitCommit);
  for (const auto& c : cmds) std::printf("  %-10s %s\n", c.name.c_str(), c.summary.c_str());
  std::printf("\nExit codes: 0 success, 1 computation failed, 2 invalid input, 3 internal error (a bug),\n"
              "130/143 interrupted by SIGINT/SIGTERM (finished work is checkpointed; the message says how to\n"
              "resume; docs/robustness.md).\n");
}

}  // namespace bullgear::cli

namespace {
// Under MPI (docs/scale-out.md) rank 0 reports; a worker rank is silent unless it alone failed.
bool reports() { return bullgear::dist::rank() == 0; }

// The exit of a command under MPI: normal on success and when rank 0 stopped a worker; otherwise
// every rank is ended (a failure outside the unit exchange must not leave the others waiting).
int leave(int code) {
  if (code != 0 && bullgear::dist::ranks() > 1) {
    std::fflush(stdout);
    std::fflush(stderr);
    bullgear::dist::abort_all(code);
  }
  return code;
}
}  // namespace

static int dispatch(int argc, char** argv);

int main(int argc, char** argv) {
  bullgear::dist::init(&argc, &argv);
  const int code = dispatch(argc, argv);
  bullgear::dist::finalize();
  return code;
}

static int dispatch(int argc, char** argv) {
  using namespace bullgear::cli;
  bullgear::set_command_line(argc, argv);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() >= 2 && args[0] == "help") args = {args[1], "--help"};  // bullgear help CMD = bullgear CMD --help
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage();
    return args.empty() ? kExitBadInput : kExitOk;
  }
  if (args[0] == "--version") {
    std::printf("bullgear %s (%s)\n", bullgear::kVersion, bullgear::kGitCommit);
    return kExitOk;
  }
  for (const auto& c : registry()) {
    if (c.name != args[0]) continue;
    bullgear::install_interrupt_handlers();
    // Under mpirun, only these commands spread their units over the ranks (docs/scale-out.md); any
    // other command runs on rank 0 as it would alone, and the other ranks leave at once.
    static const std::set<std::string> spread = {"whatif", "sweep", "tables", "reproduce", "optimize"};
    if (bullgear::dist::ranks() > 1 && !spread.count(c.name) && !reports()) return kExitOk;
    try {
      return leave(c.run(std::vector<std::string>(args.begin() + 1, args.end())));
    } catch (const bullgear::dist::Stopped& e) {  // a worker rank told by rank 0 to stop: rank 0 reports
      return e.exit_code();
    } catch (const bullgear::Interrupted& e) {
      if (reports())
        std::fprintf(stderr, "bullgear %s: interrupted: %s. To resume, run the same command again%s.\n", c.name.c_str(),
                     e.what(), c.name == "sweep" ? " with --resume" : "");
      return leave(e.exit_code());
    } catch (const bullgear::InputError& e) {
      if (reports()) std::fprintf(stderr, "bullgear %s: error: %s\n", c.name.c_str(), e.what());
      if (!reports()) std::this_thread::sleep_for(std::chrono::seconds(2));  // let rank 0 say it first
      return leave(kExitBadInput);
    } catch (const std::exception& e) {
      // The single place where an error kind becomes an exit code (common/errors.hpp, README).
      if (bullgear::is_programming_error(e)) {
        std::fprintf(stderr,
                     "bullgear %s: internal error (a bug in bullgear, not in your input; please report it with "
                     "the command line): %s\n",
                     c.name.c_str(), e.what());
        return leave(kExitBug);
      }
      std::fprintf(stderr, "bullgear %s: %sfailed: %s\n", c.name.c_str(),
                   reports() ? "" : ("MPI rank " + std::to_string(bullgear::dist::rank()) + ": ").c_str(), e.what());
      return leave(kExitFailure);
    } catch (...) {
      std::fprintf(stderr, "bullgear %s: internal error: an unknown exception (a bug in bullgear)\n", c.name.c_str());
      return leave(kExitBug);
    }
  }
  std::fprintf(stderr, "bullgear: unknown command '%s' (see bullgear --help)\n", args[0].c_str());
  return kExitBadInput;
}
