// The module database (`moduleDBFilename`): the modules the pm may insert into designs or
// substitute for their modules, each with the parameter ranges, bits, const flags and component
// context new copies get. Format in docs/operators.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "d2k/model/configuration.h"

namespace d2k {

// largest module database file read_module_db accepts, in bytes
constexpr std::uintmax_t kMaxModuleDBFileBytes = std::uintmax_t{1} << 20;
// most entries in one module database
constexpr std::size_t kMaxModuleDBEntries = 1000;

struct ModuleDB {
  std::vector<Module> modules;  // entries in file order; none has attachments
};

// one module list `((TYPE [CONTEXT] PARAMS nil) ...)` in the `.l` module syntax; file names the
// text in messages
// @throws InputError "file:line:col: expected X, found Y" on malformed text, an entry with
//         attachments, an unknown module type or a parameter count its type does not declare
ModuleDB parse_module_db(const std::string& text, const std::string& file);
// @throws InputError as parse_module_db, or when the file cannot be read or is larger than
//         kMaxModuleDBFileBytes
ModuleDB read_module_db(const std::string& path);
// as above, but a malformed entry is appended to problems and reading goes on with the next
// entry; malformed S-expressions (unbalanced parentheses) still throw
ModuleDB parse_module_db(const std::string& text, const std::string& file, std::vector<InputError>& problems);
ModuleDB read_module_db(const std::string& path, std::vector<InputError>& problems);

}  // namespace d2k
