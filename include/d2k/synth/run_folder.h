// The folder of one synthesis run (--out): the only way the pm writes its files. It holds an
// exclusive lock on the folder for the run's life, so two runs cannot interleave their rows
// or mix their optimal sets; it refuses outputs that are links or of the wrong kind before the
// first evaluation; and after a kill it removes the temporaries d2k made, and nothing else.
#pragma once

#include <string>

namespace d2k {

// how a run takes its folder
enum class FolderUse {
  New,      // refused when the folder holds anything: an earlier run's files or others
  Replace,  // --force: the files a run writes are removed first (no link followed); others stay
  Resume,   // --resume: the run in the folder goes on
};

class RunFolder {
 public:
  // creates dir when missing (dir itself may be a link: the user named it), takes the lock
  // (dir/d2k.lock, holding the pid), checks the files the run will write, and with
  // FolderUse::Replace removes an earlier run's
  // @throws InputError when another process holds the lock (naming its pid), when dir or
  // dir/optimal is a file, an output in it is a link, or (FolderUse::New) dir holds files;
  // IoError when the OS refuses
  explicit RunFolder(const std::string& dir, FolderUse use = FolderUse::New);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::string& dir() const { return dir_; }
  // dir/name (name may be "optimal/designN.l")
  std::string path(const std::string& name) const;

  // replaces dir/name atomically; a link at dir/name is refused, never followed
  void write(const std::string& name, const std::string& contents) const;
  // appends with one write(2) (and fdatasync with sync); a link is refused
  void append(const std::string& name, const std::string& text, bool sync = false) const;

  // removes the temporaries of writes a kill cut short (TARGET.d2k-tmp.XXXXXX, TARGET one of
  // the run's own file names) in dir and dir/optimal; gives how many went
  int remove_temporaries() const;
  // removes the designs in dir/optimal (designN.l, designN.xml), before a run writes its own
  void clear_optimal() const;

 private:
  std::string dir_;
  int lock_fd_ = -1;
};

// file names a run writes into its folder (pop.l, pop0400.l, checkpoint.json, ...) and into
// its optimal/ subfolder (design12.l, design12.xml): the only files --force removes
bool is_run_file_name(const std::string& name);
bool is_optimal_file_name(const std::string& name);

}  // namespace d2k
