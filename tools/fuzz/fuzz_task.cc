// read_task on an arbitrary evaluator p-file, then apply_task_params on the task it gives. The files it names are looked up in a fresh
// temporary folder (the working directory) holding only the small files of tests/data/fuzz_task,
// so a relative name resolves to one of them or to nothing.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "d2k/io/pfile.h"
#include "d2k/sim/task.h"
#include "fuzz_common.h"

namespace {

std::filesystem::path g_dir;

void remove_dir() {
  std::error_code ec;
  std::filesystem::remove_all(g_dir, ec);
}

}  // namespace

// a fresh folder holding copies of tests/data/fuzz_task (path and polyhedra files, seed
// p-files), made the working directory for the whole run
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::string tmpl = (std::filesystem::temp_directory_path() / "d2k_fuzz_task.XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    std::perror("mkdtemp");
    std::abort();
  }
  g_dir = tmpl;
  std::atexit(remove_dir);
  const std::filesystem::path files = std::filesystem::path(D2K_DATA_DIR) / "tests/data/fuzz_task";
  for (const auto& entry : std::filesystem::directory_iterator(files)) {
    std::filesystem::copy_file(entry.path(), g_dir / entry.path().filename());
  }
  std::filesystem::current_path(g_dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = d2k::fuzz::text_of(data, size);
  d2k::fuzz::accept_input_errors([&] {
    const d2k::PFile p = d2k::PFile::parse(text, "task.p");
    const d2k::Task task = d2k::read_task(p);
    // task parameters of values -1, 0, 1, 2 in turn (negative speeds, zero quaternions)
    std::vector<d2k::Parameter> values(task.task_params.size());
    for (size_t i = 0; i < values.size(); ++i) values[i] = {false, -1, 2, 2, i % 4};
    d2k::apply_task_params(task, values, {"fuzz.l", 1, 1});
  });
  return 0;
}
