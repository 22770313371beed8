#include "d2k/synth/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <regex>

#include "d2k/io/input_error.h"
#include "d2k/io/io_error.h"
#include "d2k/io/safe_file.h"

namespace d2k {
namespace {

namespace fs = std::filesystem;

constexpr char kLockName[] = "d2k.lock";
constexpr char kOptimalDir[] = "optimal";
// the fixed names checked at the start; numbered logs and designs are checked when written
const char* const kFixedOutputs[] = {"evaluations.csv", "checkpoint.json", "summary.json", "pm.p", "pop.l", "optimal.l", "init.l", "initPop.l"};

// what an existing path is, without following a link
enum class Kind { Missing, Link, Folder, File };

Kind kind_of(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return Kind::Missing;
  if (S_ISLNK(st.st_mode)) return Kind::Link;
  return S_ISDIR(st.st_mode) ? Kind::Folder : Kind::File;
}

void make_run_dir(const std::string& dir) {
  if (dir.empty()) throw InputError({"--out", 0, 0}, "expected a run folder, found an empty name");
  std::error_code ec;
  fs::create_directories(dir, ec);
  // the user named dir: a link to a folder is theirs to give
  if (!fs::is_directory(dir)) {
    if (ec) throw IoError("create the run folder", dir, ec.value());
    throw InputError({dir, 0, 0}, "expected a folder for the run's files, found a file");
  }
}

// an optimal/ that is a file or a link fails now, not after the last evaluation
void make_optimal_dir(const std::string& path) {
  switch (kind_of(path)) {
    case Kind::Link: refuse_link(path, "the folder of the optimal designs"); break;
    case Kind::File: throw InputError({path, 0, 0}, "expected a folder for the optimal designs, found a file");
    case Kind::Folder: break;
    case Kind::Missing:
      if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) throw IoError("create the folder", path, errno);
  }
}

// "pid 1234" as the holder wrote it, or a plain phrase when it wrote nothing
std::string holder_of(int fd) {
  char buf[64] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "another process" : s;
}

int take_lock(const std::string& dir) {
  const std::string path = (fs::path(dir) / kLockName).string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0 && errno == ELOOP) refuse_link(path, "the run's lock file");
  if (fd < 0) throw IoError("open the lock file", path, errno);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string holder = holder_of(fd);
    ::close(fd);
    if (err == EWOULDBLOCK) {
      throw InputError({dir, 0, 0}, "expected a run folder no other d2k synth is using, found it locked by " + holder +
                                        " (" + path + "); wait for that run or choose another --out");
    }
    throw IoError("lock", path, err);
  }
  const std::string me = "pid " + std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    const int err = errno;
    ::close(fd);
    throw IoError("write", path, err);
  }
  return fd;
}

}  // namespace

bool is_run_file_name(const std::string& name) {
  static const std::regex re(R"((evaluations\.csv|checkpoint\.json|summary\.json|pm\.p|(pop|optimal)([0-9]+)?\.l|init\.l|initPop\.l))");
  return std::regex_match(name, re);
}

bool is_optimal_file_name(const std::string& name) {
  static const std::regex re(R"(design[0-9]+\.(l|xml))");
  return std::regex_match(name, re);
}

RunFolder::RunFolder(const std::string& dir) : dir_(dir) {
  make_run_dir(dir_);
  lock_fd_ = take_lock(dir_);
  try {
    for (const char* name : kFixedOutputs) refuse_link(path(name), "a file d2k writes");
    make_optimal_dir(path(kOptimalDir));
  } catch (...) {
    ::close(lock_fd_);
    throw;
  }
}

RunFolder::~RunFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

std::string RunFolder::path(const std::string& name) const { return (fs::path(dir_) / name).string(); }

void RunFolder::write(const std::string& name, const std::string& contents) const {
  const std::string p = path(name);
  refuse_link(p, "a file d2k writes");
  write_file_atomically(p, contents);
}

void RunFolder::append(const std::string& name, const std::string& text) const { append_to_file(path(name), text); }

int RunFolder::remove_temporaries() const {
  int removed = 0;
  for (const bool optimal : {false, true}) {
    const fs::path folder = optimal ? fs::path(dir_) / kOptimalDir : fs::path(dir_);
    if (kind_of(folder.string()) != Kind::Folder) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      const auto target = temporary_target(name);
      if (!target || !(optimal ? is_optimal_file_name(*target) : is_run_file_name(*target))) continue;
      if (kind_of(entry.path().string()) != Kind::File) continue;
      if (::unlink(entry.path().c_str()) != 0) throw IoError("remove the temporary", entry.path().string(), errno);
      ++removed;
    }
  }
  return removed;
}

}  // namespace d2k
