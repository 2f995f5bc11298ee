#pragma once
// A byte count as the commands print it: "3.1 MB", "812 KB", "96 B" (decimal units).
#include <cstdint>
#include <string>

namespace fae {

std::string human_bytes(std::uintmax_t bytes);

}  // namespace fae
