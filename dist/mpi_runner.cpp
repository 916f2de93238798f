// MPI ranks as a master/worker pool (docs/scale-out.md). Rank 0 hands out unit indices one at a time
// as ranks ask for them (dynamic scheduling: a unit in a chaotic speed band costs several times a
// harmonic one, so static slicing would idle ranks), computes units on its own threads meanwhile,
// writes every unit file any rank produces (workers send them; only rank 0 touches the output) and
// advances the progress bar. Only the main thread of a rank calls MPI (MPI_THREAD_FUNNELED): the
// compute threads talk to it through a queue. The main threads poll (MPI_Iprobe, 1 ms sleeps) rather
// than block, because OpenMPI's blocking receive spins a core that the compute threads need.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/input_error.hpp"
#include "common/interrupt.hpp"
#include "common/progress.hpp"
#include "dist/placement.hpp"

namespace bullgear::dist {

namespace {

enum Tag : int { kRequest = 1, kAssign = 2, kFile = 3, kDone = 4, kFail = 5, kShare = 6 };
// A process calls run() several times (reproduce: the table rows, then the sweeps; optimize: every
// evaluation), and a worker that has finished one run may already ask for units of the next while
// rank 0 still serves the others in the current one. The wire tags therefore carry the run's
// parity (a worker is never more than one run ahead: it cannot finish a run rank 0 has not
// entered), and rank 0 takes a worker's messages in order, stopping at the first of the next run.
constexpr int kRunTagStride = 16;
constexpr int kStop = -1;   // no unit left: the slot ends normally
constexpr int kAbort = -2;  // the run stops (a unit failed, or an interrupt): third field = exit code

void send_bytes(const std::string& s, int dest, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string recv_bytes(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_CHAR, &n);
  std::string s(static_cast<size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return s;
}

// Error kind on the wire: the exit code a serial run would have given.
char kind_of(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e)) return 'I';
  if (dynamic_cast<const Interrupted*>(&e)) return 'S';
  if (is_programming_error(e)) return 'B';
  return 'C';
}

int exit_code_of(char kind) { return kind == 'I' ? 2 : kind == 'B' ? 3 : kind == 'S' ? 130 : 1; }

int resolve_threads(int threads, size_t n) {
  int t = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min<int>(t, static_cast<int>(std::max<size_t>(n, 1))));
}

class MpiRunner : public UnitRunner {
 public:
  MpiRunner() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  void run(const std::vector<std::string>& names, int threads, const std::function<void(size_t)>& work) override {
    ++run_;
    if (rank_ == 0)
      master(names, threads, work);
    else
      worker(names, threads, work);
  }
  void write_unit_file(const std::string& path, const std::string& content) override {
    if (rank_ == 0) {
      write_file_atomic(path, content);
      if (progress_) progress_->advance();
      return;
    }
    std::string msg = path;
    msg.push_back('\0');
    msg += content;
    std::lock_guard<std::mutex> lock(mutex_);
    outgoing_.push_back({kFile, std::move(msg)});
  }
  void set_progress(Progress* progress) override { progress_ = progress; }
  // Rank 0 sends, the workers poll for it (a blocking receive would spin a core; see the top).
  void share(std::string& text) override {
    if (rank_ == 0) {
      for (int r = 1; r < size_; ++r) send_bytes(text, r, wire(kShare));
      return;
    }
    for (;;) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(0, wire(kShare), MPI_COMM_WORLD, &flag, &st);
      if (flag) {
        text = recv_bytes(st);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  bool writes() const override { return rank_ == 0; }
  bool assembles() const override { return rank_ == 0; }

 private:
  struct Failure {
    bool set = false;
    std::string unit;
    int rank = 0;
    char kind = 'C';
    std::string message;
    std::exception_ptr local;  // rank 0's own exception, rethrown as it is
  };

  void master(const std::vector<std::string>& names, int threads, const std::function<void(size_t)>& work) {
    const size_t n = names.size();
    size_t next = 0;
    bool stopping = false;
    Failure failure;
    std::map<int, std::set<size_t>> in_flight;  // rank -> units it is computing (messages)
    std::mutex m;
    auto take = [&](int r) -> long {  // under m
      if (stopping || next >= n || interrupt_requested()) return -1;
      in_flight[r].insert(next);
      return static_cast<long>(next++);
    };
    auto fail = [&](size_t k, int r, char kind, const std::string& msg, std::exception_ptr local) {  // under m
      if (!failure.set) failure = Failure{true, names[k], r, kind, msg, local};
      stopping = true;
    };
    // Rank 0's own compute threads take units from the same counter as the workers.
    std::vector<std::thread> pool;
    const int local_threads = resolve_threads(threads, n);
    for (int i = 0; i < local_threads; ++i)
      pool.emplace_back([&] {
        for (;;) {
          long k;
          {
            std::lock_guard<std::mutex> lock(m);
            k = take(0);
          }
          if (k < 0) return;
          try {
            work(static_cast<size_t>(k));
          } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(m);
            fail(static_cast<size_t>(k), 0, kind_of(e), e.what(), std::current_exception());
          } catch (...) {
            std::lock_guard<std::mutex> lock(m);
            fail(static_cast<size_t>(k), 0, 'B', "unknown exception", std::current_exception());
          }
          std::lock_guard<std::mutex> lock(m);
          in_flight[0].erase(static_cast<size_t>(k));
        }
      });
    // The main thread serves the workers until every slot of every worker has been told to stop.
    std::map<int, int> slots, stopped;  // per worker rank: its compute slots, slots told to stop
    int finished_workers = 0;
    bool reported_interrupt = false;
    int turn = 0;  // the worker whose messages are looked at first (round robin, so none starves)
    while (finished_workers < size_ - 1) {
      int flag = 0;
      MPI_Status st;
      // The earliest message of each worker in turn (any tag, so a worker's messages are taken in the
      // order it sent them); one of the next run stays queued until that run.
      for (int i = 0; i < size_ - 1 && !flag; ++i) {
        const int src = 1 + (turn + i) % (size_ - 1);
        MPI_Iprobe(src, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
        if (flag && (st.MPI_TAG < wire(kRequest) || st.MPI_TAG > wire(kFail))) flag = 0;
      }
      turn = (turn + 1) % std::max(1, size_ - 1);
      if (!flag) {
        if (interrupt_requested() && !reported_interrupt) {
          reported_interrupt = true;
          report_in_flight(names, in_flight, m);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      const int r = st.MPI_SOURCE;
      if (st.MPI_TAG == wire(kRequest)) {
        int req[2];
        MPI_Recv(req, 2, MPI_INT, r, wire(kRequest), MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        slots[r] = req[1];
        int reply[3] = {req[0], kStop, 0};
        {
          std::lock_guard<std::mutex> lock(m);
          const long k = take(r);
          if (k >= 0) {
            reply[1] = static_cast<int>(k);
          } else if (failure.set) {
            reply[1] = kAbort;
            reply[2] = exit_code_of(failure.kind);
          } else if (interrupt_requested()) {
            reply[1] = kAbort;
            reply[2] = 128 + interrupt_signal();
          }
        }
        MPI_Send(reply, 3, MPI_INT, r, wire(kAssign), MPI_COMM_WORLD);
        if (reply[1] < 0 && ++stopped[r] == slots[r]) ++finished_workers;
      } else if (st.MPI_TAG == wire(kFile)) {
        const std::string msg = recv_bytes(st);
        const size_t z = msg.find('\0');
        write_file_atomic(msg.substr(0, z), msg.substr(z + 1));
        if (progress_) progress_->advance();
      } else if (st.MPI_TAG == wire(kDone)) {
        int k = 0;
        MPI_Recv(&k, 1, MPI_INT, r, wire(kDone), MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        std::lock_guard<std::mutex> lock(m);
        in_flight[r].erase(static_cast<size_t>(k));
      } else if (st.MPI_TAG == wire(kFail)) {
        const std::string msg = recv_bytes(st);
        const size_t z1 = msg.find('\0'), z2 = msg.find('\0', z1 + 1);
        const size_t k = std::stoul(msg.substr(0, z1));
        std::lock_guard<std::mutex> lock(m);
        in_flight[r].erase(k);
        fail(k, r, msg[z1 + 1], msg.substr(z2 + 1), nullptr);
      }
    }
    for (auto& t : pool) t.join();
    if (!failure.set) return;
    std::fprintf(stderr, "bullgear: unit '%s' failed on MPI rank %d; the run stops (finished units are checkpointed, a rerun resumes)\n",
                 failure.unit.c_str(), failure.rank);
    if (failure.local) std::rethrow_exception(failure.local);
    const std::string what = "unit '" + failure.unit + "' (MPI rank " + std::to_string(failure.rank) + "): " + failure.message;
    switch (failure.kind) {
      case 'I': throw InputError("unit '" + failure.unit + "' (MPI rank " + std::to_string(failure.rank) + ")", failure.message);
      case 'B': throw std::logic_error(what);
      case 'S': throw Interrupted(interrupt_signal() ? interrupt_signal() : 2, what);
      default: throw ComputationError(what);
    }
  }

  // On SIGINT/SIGTERM (mpirun also sends SIGTERM to every rank when one of them dies): which units
  // were in progress where, so the message names them; a rerun resumes from the checkpoint.
  void report_in_flight(const std::vector<std::string>& names, const std::map<int, std::set<size_t>>& in_flight, std::mutex& m) {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& [r, units] : in_flight)
      for (size_t k : units)
        std::fprintf(stderr, "bullgear: stopping: unit '%s' was in progress on MPI rank %d (a rerun, with any number of "
                             "ranks, resumes from the checkpoint)\n",
                     names[k].c_str(), r);
  }

  void worker(const std::vector<std::string>& names, int threads, const std::function<void(size_t)>& work) {
    const int t = resolve_threads(threads, names.size());
    enum class S { idle, requested, assigned, stopped };
    std::vector<S> state(static_cast<size_t>(t), S::idle);
    std::vector<int> unit(static_cast<size_t>(t), -1);
    int abort_code = 0;
    std::condition_variable cv;
    std::vector<std::thread> pool;
    for (int i = 0; i < t; ++i)
      pool.emplace_back([&, i] {
        for (;;) {
          int k;
          {
            std::unique_lock<std::mutex> lock(mutex_);
            cv.wait(lock, [&] { return state[static_cast<size_t>(i)] == S::assigned || state[static_cast<size_t>(i)] == S::stopped; });
            if (state[static_cast<size_t>(i)] == S::stopped) return;
            k = unit[static_cast<size_t>(i)];
          }
          std::string fail;
          try {
            work(static_cast<size_t>(k));
          } catch (const std::exception& e) {
            fail = std::to_string(k) + '\0' + kind_of(e) + '\0' + e.what();
          } catch (...) {
            fail = std::to_string(k) + '\0' + 'B' + '\0' + "unknown exception";
          }
          std::lock_guard<std::mutex> lock(mutex_);
          if (fail.empty())
            outgoing_.push_back({kDone, std::to_string(k)});
          else
            outgoing_.push_back({kFail, fail});
          state[static_cast<size_t>(i)] = S::idle;
        }
      });
    for (;;) {
      std::deque<std::pair<int, std::string>> out;
      std::vector<int> requests;
      bool all_stopped = true;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        out.swap(outgoing_);
        for (int i = 0; i < t; ++i) {
          auto& s = state[static_cast<size_t>(i)];
          if (s == S::idle) {
            s = S::requested;
            requests.push_back(i);
          }
          all_stopped &= s == S::stopped;
        }
      }
      // Files and completions go before the requests of the slots that produced them.
      for (const auto& [tag, payload] : out) {
        if (tag == kDone) {
          int k = std::stoi(payload);
          MPI_Send(&k, 1, MPI_INT, 0, wire(kDone), MPI_COMM_WORLD);
        } else {
          send_bytes(payload, 0, wire(tag));
        }
      }
      for (int i : requests) {
        int req[2] = {i, t};
        MPI_Send(req, 2, MPI_INT, 0, wire(kRequest), MPI_COMM_WORLD);
      }
      if (all_stopped && out.empty()) break;
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(0, wire(kAssign), MPI_COMM_WORLD, &flag, &st);
      if (flag) {
        int reply[3];
        MPI_Recv(reply, 3, MPI_INT, 0, wire(kAssign), MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        std::lock_guard<std::mutex> lock(mutex_);
        if (reply[1] >= 0) {
          state[static_cast<size_t>(reply[0])] = S::assigned;
          unit[static_cast<size_t>(reply[0])] = reply[1];
        } else {
          state[static_cast<size_t>(reply[0])] = S::stopped;
          if (reply[1] == kAbort) abort_code = reply[2];
        }
        cv.notify_all();
      } else if (out.empty() && requests.empty()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    for (auto& th : pool) th.join();
    if (abort_code) throw Stopped(abort_code, "stopped by rank 0");
  }

  int wire(int tag) const { return tag + kRunTagStride * (run_ % 2); }

  Progress* progress_ = nullptr;
  int rank_ = 0, size_ = 1;
  long run_ = 0;  // run() calls so far (the same on every rank: run is a collective)
  std::mutex mutex_;
  std::deque<std::pair<int, std::string>> outgoing_;
};

}  // namespace

std::unique_ptr<UnitRunner> make_mpi_runner() { return std::make_unique<MpiRunner>(); }

}  // namespace bullgear::dist
