// libFuzzer target: the Xface .fdp reader (fae/model/xface_fdp.hpp, parse_xface_fdp).
#include <cstdint>
#include <string_view>

#include "fae/model/xface_fdp.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto fdp = fae::parse_xface_fdp(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.fdp",
                                  "/nonexistent");
  if (fdp) (void)fae::format_xface_fdp(*fdp);
  return 0;
}
