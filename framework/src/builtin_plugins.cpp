#include "fae/builtin_plugins.hpp"

namespace fae {

Expected<void> add_builtin_plugins(Registry& registry) {
  for (const PluginDescriptor* d : builtin_plugins())
    if (auto r = registry.add(*d, "built-in"); !r) return r;
  return {};
}

}  // namespace fae
