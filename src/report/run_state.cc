#include "d2k/report/run_state.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

namespace d2k {
namespace {

namespace fs = std::filesystem;

// the lock file's holder ("pid 1234"), or a plain phrase when it wrote nothing
std::string holder_text(int fd) {
  char buf[64] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "another process" : s;
}

}  // namespace

RunStatus run_status(const std::string& run_dir) {
  RunStatus st;
  const std::string lock = (fs::path(run_dir) / "d2k.lock").string();
  const int fd = ::open(lock.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) {
    if (::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
      st.state = RunState::Going;
      st.holder = holder_text(fd);
    } else {
      ::flock(fd, LOCK_UN);
    }
    ::close(fd);
    if (st.state == RunState::Going) return st;
  }
  std::error_code ec;
  st.state = fs::is_regular_file(fs::path(run_dir) / "summary.json", ec) ? RunState::Finished : RunState::Stopped;
  return st;
}

}  // namespace d2k
