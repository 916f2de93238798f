// How much CPU the scheduler gives one process on a shared machine (docs/scale-out.md, "1 rank x 2
// threads vs 2 ranks x 1 thread"): N threads spin for S seconds of wall time, with or without a main
// thread that wakes every millisecond (as an MPI rank's main thread polls, dist/mpi_runner.cpp); the
// process's CPU time over the wall time is its share. Nothing of bullgear runs here: it separates
// what the scheduler grants a configuration from what bullgear does with it.
//   bench_sched_share THREADS SECONDS [poll] [LABEL]
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_sched_share THREADS SECONDS [poll] [LABEL]\n");
    return 2;
  }
  const int n = std::atoi(argv[1]);
  const double seconds = std::atof(argv[2]);
  const bool poll = argc > 3 && std::strcmp(argv[3], "poll") == 0;
  const std::string label = argc > 4 ? argv[4] : (argc > 3 && !poll ? argv[3] : "");
  std::atomic<bool> stop{false};
  std::atomic<double> sink{0.0};
  std::vector<std::thread> pool;
  for (int i = 0; i < n; ++i)
    pool.emplace_back([&] {
      double x = 1.0;
      while (!stop) {
        for (int k = 0; k < 100000; ++k) x = x * 1.0000001 + 1e-9;
        sink = x;
      }
    });
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  if (poll)
    while (std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  else
    std::this_thread::sleep_until(end);
  stop = true;
  for (auto& t : pool) t.join();
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const double cpu = u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
  std::printf("%s threads=%d poll=%d cpu_s=%.2f wall_s=%.1f share=%.0f%%\n", label.c_str(), n, poll ? 1 : 0, cpu, seconds,
              100.0 * cpu / seconds);
  return 0;
}
