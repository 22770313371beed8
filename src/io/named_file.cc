#include "d2k/io/named_file.h"

namespace d2k {

bool is_whole_file_error(const InputError& e, const std::string& path) {
  if (e.where().file != path || e.where().line != 0) return false;
  // the sentences of read_text_file and PFile::read about the file, not its text
  for (const char* start : {"cannot open file", "expected a regular file", "expected a file of at most",
                            "expected a file name", "error while reading", "expected a p-file, found a directory",
                            "expected a componentDB of at most"}) {
    if (e.message().rfind(start, 0) == 0) return true;
  }
  return false;
}

}  // namespace d2k
