#include "d2k/base/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>

#include "d2k/base/registry.h"
#include "d2k/version.h"

namespace d2k {
namespace {

std::vector<std::string>& loaded() {
  static std::vector<std::string> plugins;
  return plugins;
}

std::string stamp_text(const char* version, int plugin_abi, int cxx_abi) {
  return "d2k " + std::string(version) + " (plugin ABI " + std::to_string(plugin_abi) + ", C++ ABI " +
         std::to_string(cxx_abi) + ")";
}

// the library's entry, checked against this d2k
const PluginEntry& checked_entry(void* library, const std::string& path) {
  using Entry = const PluginEntry* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(library, kPluginEntrySymbol));
  if (!entry) {
    throw PluginError("plugin " + path + " has no entry point `" + kPluginEntrySymbol +
                      "` (define it with D2K_PLUGIN from d2k/plugin.h)");
  }
  const PluginEntry* e = entry();
  if (!e || !e->d2k_version || !e->register_types) throw PluginError("plugin " + path + " gave an empty entry");
  if (std::string(e->d2k_version) != d2k_version() || e->plugin_abi != kPluginAbi ||
      e->cxx_abi != __GXX_ABI_VERSION) {
    throw PluginError("plugin " + path + " was built against " +
                      stamp_text(e->d2k_version, e->plugin_abi, e->cxx_abi) + ", but this is " +
                      stamp_text(d2k_version(), kPluginAbi, __GXX_ABI_VERSION) + "; rebuild it against this d2k");
  }
  return *e;
}

}  // namespace

const char* d2k_version() { return D2K_VERSION_STRING; }

void load_plugin(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw PluginError("plugin " + path + " not found (expected a shared library file)");
  const std::string absolute = fs::canonical(path, ec).string();
  auto& done = loaded();
  if (std::find(done.begin(), done.end(), absolute) != done.end()) return;
  // RTLD_NOW: an unresolved symbol is refused here, not when a type is first used
  void* library = dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) throw PluginError("plugin " + path + " does not load: " + dlerror());
  const PluginEntry& e = checked_entry(library, path);
  try {
    OriginScope origin("plugin " + absolute);
    e.register_types();
  } catch (const RegistryError& err) {
    throw PluginError(err.what());
  }
  done.push_back(absolute);
}

const std::vector<std::string>& loaded_plugins() { return loaded(); }

std::string plugins_note() {
  std::string list;
  for (const auto& p : loaded()) list += (list.empty() ? "" : ", ") + p;
  return "plugins loaded: " + (list.empty() ? std::string("none") : list) +
         "; a type from a plugin needs --plugin LIB.so or the p-file's `plugins`";
}

}  // namespace d2k
