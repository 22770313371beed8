// A p-file's `plugins` variable: `char plugins[] = "lib/libmine.so other.so";` in the global
// context of a pm or evaluator p-file, paths separated by spaces and relative to the p-file's
// folder. Loaded before anything in the file names a type.
#pragma once

#include <string>
#include <vector>

#include "d2k/io/pfile.h"

namespace d2k {

// the libraries p's `plugins` names, resolved against p's folder, in order; none when absent
std::vector<std::string> pfile_plugins(const PFile& p);

// loads them (a library already loaded is skipped)
// @throws InputError at the `plugins` value with the loader's sentence when one is refused
void load_pfile_plugins(const PFile& p);

}  // namespace d2k
