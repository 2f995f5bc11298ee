#pragma once
// What every glTF 2.0 file FAE writes shares (docs/formats/outputs.md, "glTF"): the neutral mesh
// laid out as glTF wants it (one primitive and material per part, a texture that wraps in u cut
// at its seam), a binary buffer with its views and accessors listed in a JSON document built with
// nlohmann::json, and the file itself, .glb or .gltf with its .bin. Used by the baked animation
// sink (frame_sink.hpp) and the rig (fae/rig/rig.hpp).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fae/core/error.hpp"
#include "fae/mesh/mesh.hpp"
#include "fae/render/image.hpp"

namespace fae::gltf {

using Json = nlohmann::json;

inline constexpr int kFloat = 5126, kUnsignedInt = 5125, kUnsignedShort = 5123, kUnsignedByte = 5121;
inline constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// The neutral mesh as glTF vertices. A texture that wraps around in u (fae/mesh/mesh.hpp): the
// corners of u < 0.5 of a face across the seam are copies of their vertex at u + 1, after the
// mesh's own vertices; whatever moves a vertex moves its copy.
struct NeutralMesh {
  std::size_t mesh_vertices = 0;           // the mesh's own
  std::vector<std::uint32_t> seam_source;  // the mesh vertex each copy repeats
  std::vector<float> positions, normals;   // 3 floats per glTF vertex; normals unit length
  std::vector<float> uv;                   // 2 per glTF vertex (glTF's v: from the image's top); empty: none
  float min[3] = {0, 0, 0}, max[3] = {0, 0, 0};
  struct Primitive {
    std::string name;  // the part's ("default" without parts)
    Rgb colour{};      // sRGB base colour
    std::vector<std::uint32_t> indices;
  };
  std::vector<Primitive> primitives;  // the parts that have faces, in part order

  std::size_t vertex_count() const { return mesh_vertices + seam_source.size(); }
  // The mesh vertex glTF vertex v shows.
  std::size_t source(std::size_t v) const { return v < mesh_vertices ? v : seam_source[v - mesh_vertices]; }
  // The glTF vertices that show mesh vertex v: v, and its seam copy if it has one.
  std::vector<std::uint32_t> copies_of(std::uint32_t v) const;

 private:
  friend NeutralMesh make_neutral_mesh(const Mesh&, const std::map<std::string, Rgb>&);
  std::vector<std::int64_t> copy_;  // mesh vertex -> its copy, -1: none (empty: no copies)
};

// part_colours overrides fae::default_part_colour() by part name.
NeutralMesh make_neutral_mesh(const Mesh& mesh, const std::map<std::string, Rgb>& part_colours);

// sRGB to linear, as glTF's baseColorFactor wants it.
float srgb_to_linear(float c);

// A glTF document and the binary buffer 0 it describes. Bytes go to `write` as they come (a file,
// or memory); views start 4-byte aligned.
class Builder {
 public:
  using Write = std::function<void(const void* data, std::size_t bytes)>;
  Builder(Write write, std::string generator);

  Json doc;  // asset set; accessors and bufferViews grow as they are added

  std::uint64_t offset() const { return offset_; }
  // Writes bytes and lists a view of them.
  int view(const void* data, std::size_t bytes, int target = 0);
  // Lists a view of bytes at [offset, offset + bytes) of the buffer, written some other way.
  int view_at(std::uint64_t offset, std::uint64_t bytes, int target = 0);
  // Counts bytes the caller wrote to the buffer itself (4-byte aligned lengths).
  void advance(std::uint64_t bytes) { offset_ += bytes; }
  int accessor(Json a);
  // A float accessor of data written now (count elements of `type`, "SCALAR", "VEC3", ...);
  // with_bounds: min and max per component.
  int floats(std::span<const float> data, const char* type, bool with_bounds, int target = 0);

  // The neutral mesh's attributes, its primitives (with a material each) in doc["materials"];
  // returns the primitives, to which a caller may add "targets".
  Json add_neutral(const NeutralMesh& mesh);

  // The document as text: buffers[0] with the byte length written (and `uri` when given),
  // strings that are not UTF-8 repaired.
  std::string text(const std::string& uri = {});

 private:
  void pad();
  Write write_;
  std::uint64_t offset_ = 0;
};

// Writes `file`: .glb (case ignored) the JSON and the binary in one file, else the JSON with
// `<stem>.bin` beside it. The binary is `bin` (4-byte aligned length). An io error names the file.
Expected<void> write_file(const std::filesystem::path& file, Builder& builder,
                          std::span<const std::uint8_t> bin);
bool is_glb(const std::filesystem::path& file);
// What a .glb holds before its binary data: the 12-byte header, the JSON chunk (padded with
// spaces) and the BIN chunk's header, for `json` and bin_bytes (4-byte aligned) of binary.
// Error: more than the 4 GiB a .glb can hold.
Expected<std::string> glb_head(const std::string& json, std::uint64_t bin_bytes);
// `<stem>.bin`, percent-encoded as a URI.
std::string bin_uri(const std::filesystem::path& file);

}  // namespace fae::gltf
