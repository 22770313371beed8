#include "d2k/io/input_error.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace d2k {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? "<input>" : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

namespace {

// what() is a C string: a NUL byte from the input (in a name, a string, a file name) would cut
// the message short, so it is shown as \0
std::string without_nul(std::string text) {
  for (size_t at = text.find('\0'); at != std::string::npos; at = text.find('\0', at + 2)) text.replace(at, 1, "\\0");
  return text;
}

}  // namespace

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(without_nul(where.str() + ": " + message)),
      where_(std::move(where)),
      message_(without_nul(message)) {}

std::string quoted(const std::string& text) {
  if (text.empty()) return "end of file";
  std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
  return "`" + shown + "`";
}

std::string read_text_file(const std::string& path, std::uintmax_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open file for reading");
  // a regular file says its size: an over-large one is refused before it is read
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes) {
      throw InputError({path, 0, 0}, "expected a file of at most " + std::to_string(max_bytes) + " bytes, found " +
                                         std::to_string(size) + " bytes");
    }
  }
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw InputError({path, 0, 0}, "expected a file of at most " + std::to_string(max_bytes) +
                                         " bytes, found a larger one");
    }
  }
  if (in.bad()) throw InputError({path, 0, 0}, "error while reading file");
  return text;
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  // the temp file sits beside the target so rename() stays within one file system
  std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + tmp);
    bool ok = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
    ok = (std::fflush(f) == 0) && ok;
    ok = (::fsync(::fileno(f)) == 0) && ok;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
}

}  // namespace d2k
