#include "d2k/io/pfile_plugins.h"

#include <filesystem>
#include <sstream>

#include "d2k/base/plugin_loader.h"

namespace d2k {

std::vector<std::string> pfile_plugins(const PFile& p) {
  std::vector<std::string> out;
  if (!p.has("", "plugins")) return out;
  std::istringstream words(p.get_string("", "plugins"));
  const std::filesystem::path folder = std::filesystem::path(p.file()).parent_path();
  for (std::string w; words >> w;) out.push_back(std::filesystem::path(w).is_absolute() ? w : (folder / w).string());
  return out;
}

void load_pfile_plugins(const PFile& p) {
  for (const std::string& lib : pfile_plugins(p)) {
    try {
      load_plugin(lib);
    } catch (const PluginError& e) {
      throw InputError(p.value_location("", "plugins"), e.what());
    }
  }
}

}  // namespace d2k
