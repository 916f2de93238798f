#pragma once
// Bearing tables that several test cases need, generated once per build tree instead of once per
// test process. ctest runs every TEST_CASE in its own process, so an in-process static does not
// help: six resume cases of test_sweep_resume.cpp each regenerated all six tables of the reference case
// (about 30 s apiece under AddressSanitizer). The directory is <build>/test_cache/<name>
// (BULLGEAR_TEST_CACHE_DIR); the table generator reuses a table whose input hash matches, so the
// second and later users only read. A blocking flock(2) serialises the generation between test
// processes that ctest -j runs at the same time.
//
// What the users rely on: the tables are the real generator's output for the given inputs. They do not
// depend on which test generated them. A cache left by an older build of the solvers in the same build
// tree is reused as it is (the input hash does not cover the code): only tests that compare runs made
// with the same tables with each other (resume = uninterrupted, export = lookup) may use it, never a
// test of the tables' values.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace test_cache {

// <build>/test_cache/<name>, created.
inline std::filesystem::path directory(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(BULLGEAR_TEST_CACHE_DIR) / name;
  std::filesystem::create_directories(d);
  return d;
}

// Holds an exclusive lock on <dir>/.test_cache.lock for its lifetime, waiting for another holder.
class Lock {
 public:
  explicit Lock(const std::filesystem::path& dir) {
    const std::string path = (dir / ".test_cache.lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("test cache: cannot open " + path);
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno != EINTR) throw std::runtime_error("test cache: cannot lock " + path);
    }
  }
  ~Lock() {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
  Lock(const Lock&) = delete;
  Lock& operator=(const Lock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace test_cache
