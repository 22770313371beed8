// The d2k subcommands; each takes the arguments after its name and returns the exit status.
#pragma once

#include <string>
#include <vector>

namespace d2k::cli {

using Args = std::vector<std::string>;

struct Command {
  const char* name;
  const char* summary;  // one line for `d2k --help`
  const char* usage;    // full text for `d2k <cmd> --help`
  int (*run)(const Args& args);
};

// every command, in the order `d2k --help` lists them
const std::vector<Command>& commands();

// exit statuses
constexpr int kOk = 0;
constexpr int kFailed = 1;     // the command ran and the result is negative (e.g. a check failed)
constexpr int kBadInput = 2;   // bad user input or usage, or an output refused (a link, a locked run folder)
constexpr int kIoError = 3;    // the OS refused to write an output (disk full, permission): its reason is printed
constexpr int kRankLost = 4;   // d2k synth under MPI: a rank died or stopped answering (the run is resumable)

// the bundled data folder (components/, tasks/, mjcf_templates/); D2K_DATA_DIR overrides
std::string data_dir();

int run_check(const Args& args);
int run_show(const Args& args);
int run_export(const Args& args);
int run_render(const Args& args);
int run_modules(const Args& args);
int run_types(const Args& args);
int run_eval(const Args& args);
int run_synth(const Args& args);
int run_report(const Args& args);
int run_view(const Args& args);

}  // namespace d2k::cli
