#pragma once
// A glTF 2.0 checker for the sink tests, written from the specification, not from the writer:
// it reads a .gltf (with its external buffer) or a .glb, parses the JSON with nlohmann::json and
// lists every violation it finds of the rules the sink's files must follow — GLB framing, asset
// version, index ranges, buffer views inside their buffer, 4-byte aligned offsets, accessor
// sizes, min/max present on POSITION accessors and equal to the data, sparse indices increasing
// and in range, unit normals, triangle indices in range, equal morph target counts, default
// weights, animation inputs increasing with min/max and outputs of inputs x targets.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fae::testing {

struct GltfAsset {
  nlohmann::json doc;
  std::vector<std::uint8_t> buffer;   // buffer 0
  std::vector<std::string> problems;  // empty: valid
  bool loaded = false;                // the JSON and the buffer could be read
};

GltfAsset load_gltf(const std::filesystem::path& file);

// Every component of every element of an accessor, as float (sparse values substituted).
std::vector<float> accessor_floats(const GltfAsset& asset, int accessor);
// The same for integer accessors (indices).
std::vector<std::uint32_t> accessor_uints(const GltfAsset& asset, int accessor);

}  // namespace fae::testing
