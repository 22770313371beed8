// Loading plugins: shared libraries linked against libd2k whose one entry point registers
// their types into the same registries as the built-ins (include/d2k/plugin.h, docs/plugins.md).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace d2k {

// what a plugin's entry point returns: the stamp the loader checks, and its registration
struct PluginEntry {
  const char* d2k_version;  // D2K_VERSION_STRING the plugin was compiled against
  int plugin_abi;           // kPluginAbi it was compiled against
  int cxx_abi;              // the compiler's C++ ABI (__GXX_ABI_VERSION); std::string's layout
  void (*register_types)(); // adds the plugin's types to the registries
};

// the layout of PluginEntry and of the registries a plugin sees; bumped when either changes
constexpr int kPluginAbi = 1;
// the exported C symbol every plugin defines (with D2K_PLUGIN)
constexpr const char* kPluginEntrySymbol = "d2k_plugin_entry";

// a plugin refused at load: what() is one sentence naming the file
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// loads the plugin at path, relative to the working folder, once: loading the same file again
// does nothing. Its registrations are credited to "plugin PATH".
// @throws PluginError for a missing file, a library that does not load, one without the entry
//         point, one stamped with another d2k version or ABI (both named), or a registration the
//         registries refuse (a taken name: both origins named)
void load_plugin(const std::string& path);

// the plugins loaded, as absolute paths, in load order
const std::vector<std::string>& loaded_plugins();

// for messages about an unknown type name: "plugins loaded: none; a type from a plugin needs
// --plugin LIB.so or the p-file's `plugins`" (or the list of loaded plugins)
std::string plugins_note();

// this d2k's version, as plugins are stamped with it
const char* d2k_version();

}  // namespace d2k
