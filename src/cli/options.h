// Command-line options of one subcommand: positional arguments, `--name VALUE` and `--flag`.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "d2k/io/pfile.h"

namespace d2k::cli {

struct Options {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // --name VALUE (also --name=VALUE)
  std::set<std::string> flags;                // --flag

  bool has(const std::string& flag) const { return flags.count(flag) > 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
};

// splits args; `with_value` names the options that take a value, `flags` the ones that do not
// @throws UsageError for an unknown option or a missing value
Options parse_options(const Args& args, const std::set<std::string>& with_value, const std::set<std::string>& flags);

// a usage mistake: exit status 2 with the message and the command's usage line
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// bad input whose messages are already on stderr: exit status 2, nothing more printed
struct ReportedError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// prints one line per variable of p no reader asked for (after the readers ran): warnings and
// Darwin2K notes, or with strict the unknown ones as errors; returns how many were unknown
int report_unused_variables(const PFile& p, bool strict);

}  // namespace d2k::cli
