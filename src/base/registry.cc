#include "d2k/base/registry.h"

namespace d2k {
namespace {

std::string& current_origin() {
  static std::string origin = "built in";
  return origin;
}

}  // namespace

const std::string& registration_origin() { return current_origin(); }

OriginScope::OriginScope(std::string origin) : before_(std::move(current_origin())) {
  current_origin() = std::move(origin);
}

OriginScope::~OriginScope() { current_origin() = std::move(before_); }

}  // namespace d2k
