// libFuzzer target: the rule cache reader (fae/rules/rule_cache.hpp, read_rule_cache), under the
// key the seeds were written with ("fuzz"); what it accepts is then run once by the animator's
// plain reference (every index it follows checked by the reader).
#include <cstdint>
#include <string_view>

#include "fae/rules/rule_cache.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fae::Diagnostics d;
  auto rules = fae::read_rule_cache(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bin",
                                    "fuzz", d);
  if (!rules || rules->vertex_count > 100000) return 0;
  fae::MatrixX3d V = fae::MatrixX3d::Zero(static_cast<Eigen::Index>(rules->vertex_count), 3);
  for (const fae::Rule& r : rules->rules) fae::apply_rule_reference(r, 10.0, V);
  fae::FapValues values{};
  values[3] = 100;
  rules->joints.apply(values);
  rules->lid_contact.apply(values);
  return 0;
}
