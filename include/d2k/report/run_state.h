// Whether a synthesis run is finished, still going, or stopped short, as its folder shows it:
// d2k synth holds an exclusive flock(2) on RUN_DIR/d2k.lock while it runs (run_folder.h) and
// writes RUN_DIR/summary.json as its last file.
#pragma once

#include <string>

namespace d2k {

enum class RunState {
  Finished,  // summary.json is there and no process holds the lock
  Going,     // another process holds d2k.lock: the files grow while one looks
  Stopped,   // no summary.json and no holder: killed or interrupted; `d2k synth --resume` goes on
};

struct RunStatus {
  RunState state = RunState::Stopped;
  std::string holder;  // Going: what the holder wrote in the lock file ("pid 1234")
};

// probes the lock with a shared, non-blocking flock that is released at once, so a run that
// starts in that instant may be refused as "locked" (it says so and exits 2; start it again)
RunStatus run_status(const std::string& run_dir);

}  // namespace d2k
