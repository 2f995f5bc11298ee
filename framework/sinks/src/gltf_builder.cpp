#include "fae/sinks/gltf_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "fae/mesh/mesh_geometry.hpp"
#include "fae/render/render.hpp"
#include "sink_common.hpp"

namespace fae::gltf {

std::vector<std::uint32_t> NeutralMesh::copies_of(std::uint32_t v) const {
  std::vector<std::uint32_t> out{v};
  if (!copy_.empty() && copy_[v] >= 0) out.push_back(static_cast<std::uint32_t>(copy_[v]));
  return out;
}

float srgb_to_linear(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

NeutralMesh make_neutral_mesh(const Mesh& neutral, const std::map<std::string, Rgb>& part_colours) {
  NeutralMesh m;
  m.mesh_vertices = static_cast<std::size_t>(neutral.vertex_count());
  const bool wraps = neutral.uv_wraps_u && neutral.has_uv();
  auto seam = [&](Eigen::Index f) {
    return wraps && crosses_u_seam(neutral.UV(neutral.F(f, 0), 0), neutral.UV(neutral.F(f, 1), 0),
                                   neutral.UV(neutral.F(f, 2), 0));
  };
  if (wraps) {
    m.copy_.assign(m.mesh_vertices, -1);
    for (Eigen::Index f = 0; f < neutral.face_count(); ++f)
      if (seam(f))
        for (int c = 0; c < 3; ++c) {
          const auto v = static_cast<std::size_t>(neutral.F(f, c));
          if (neutral.UV(Eigen::Index(v), 0) < 0.5 && m.copy_[v] < 0) {
            m.copy_[v] = static_cast<std::int64_t>(m.mesh_vertices + m.seam_source.size());
            m.seam_source.push_back(static_cast<std::uint32_t>(v));
          }
        }
  }
  const std::size_t nv = m.vertex_count();
  m.positions.resize(3 * nv);
  for (std::size_t v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c)
      m.positions[3 * v + c] = static_cast<float>(neutral.V(Eigen::Index(m.source(v)), c));
  for (int c = 0; c < 3; ++c) {
    m.min[c] = m.max[c] = m.positions[c];
    for (std::size_t v = 0; v < nv; ++v) {
      m.min[c] = std::min(m.min[c], m.positions[3 * v + c]);
      m.max[c] = std::max(m.max[c], m.positions[3 * v + c]);
    }
  }

  // Unit normals: the mesh's own where they have a length, else area-weighted face normals, else
  // +z (a vertex in no face).
  const MatrixX3d computed = vertex_normals(neutral);
  m.normals.resize(3 * nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const auto at = Eigen::Index(m.source(v));
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    if (neutral.has_normals()) n = neutral.N.row(at).transpose();
    if (!(n.norm() > 1e-12)) n = computed.row(at).transpose();
    if (!(n.norm() > 1e-12)) n = Eigen::Vector3d::UnitZ();
    n.normalize();
    for (int c = 0; c < 3; ++c) m.normals[3 * v + c] = static_cast<float>(n[c]);
  }
  if (neutral.has_uv()) {
    // glTF's texture origin is the image's top-left corner; FAE's v = 0 is its bottom row.
    m.uv.resize(2 * nv);
    for (std::size_t v = 0; v < nv; ++v) {
      const auto at = Eigen::Index(m.source(v));
      m.uv[2 * v] = static_cast<float>(neutral.UV(at, 0) + (v < m.mesh_vertices ? 0.0 : 1.0));
      m.uv[2 * v + 1] = static_cast<float>(1.0 - neutral.UV(at, 1));
    }
  }

  const int parts = std::max<int>(1, static_cast<int>(neutral.part_names.size()));
  std::vector<std::vector<std::uint32_t>> indices(static_cast<std::size_t>(parts));
  for (Eigen::Index f = 0; f < neutral.face_count(); ++f) {
    const int p = neutral.face_part.size() ? neutral.face_part[f] : 0;
    const bool across = seam(f);
    for (int c = 0; c < 3; ++c) {
      const auto v = static_cast<std::size_t>(neutral.F(f, c));
      const bool copy = across && neutral.UV(Eigen::Index(v), 0) < 0.5;
      indices[static_cast<std::size_t>(p)].push_back(
          static_cast<std::uint32_t>(copy ? static_cast<std::size_t>(m.copy_[v]) : v));
    }
  }
  for (int p = 0; p < parts; ++p) {
    auto& list = indices[static_cast<std::size_t>(p)];
    if (list.empty()) continue;
    NeutralMesh::Primitive prim;
    const std::string part = neutral.part_names.empty() ? std::string() : neutral.part_names[std::size_t(p)];
    prim.name = part.empty() ? std::string("default") : part;
    const auto colour = part_colours.find(part);
    prim.colour = colour != part_colours.end() ? colour->second : default_part_colour(part);
    prim.indices = std::move(list);
    m.primitives.push_back(std::move(prim));
  }
  return m;
}

Builder::Builder(Write write, std::string generator) : write_(std::move(write)) {
  doc["asset"] = {{"version", "2.0"}, {"generator", std::move(generator)}};
  doc["bufferViews"] = Json::array();
  doc["accessors"] = Json::array();
}

void Builder::pad() {
  static constexpr std::uint8_t zeros[4] = {0, 0, 0, 0};
  if (offset_ % 4) {
    const std::size_t n = 4 - offset_ % 4;
    write_(zeros, n);
    offset_ += n;
  }
}

int Builder::view(const void* data, std::size_t bytes, int target) {
  pad();
  const int v = view_at(offset_, bytes, target);
  write_(data, bytes);
  offset_ += bytes;
  return v;
}

int Builder::view_at(std::uint64_t offset, std::uint64_t bytes, int target) {
  Json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
  if (target) v["target"] = target;
  doc["bufferViews"].push_back(std::move(v));
  return static_cast<int>(doc["bufferViews"].size()) - 1;
}

int Builder::accessor(Json a) {
  doc["accessors"].push_back(std::move(a));
  return static_cast<int>(doc["accessors"].size()) - 1;
}

int Builder::floats(std::span<const float> data, const char* type, bool with_bounds, int target) {
  const std::string t = type;
  const std::size_t n = t == "SCALAR" ? 1 : t == "VEC2" ? 2 : t == "VEC3" ? 3 : t == "VEC4" ? 4 : 16;
  Json a = {{"bufferView", view(data.data(), data.size() * sizeof(float), target)},
            {"componentType", kFloat},
            {"count", data.size() / n},
            {"type", t}};
  if (with_bounds && !data.empty()) {
    std::vector<float> lo(data.begin(), data.begin() + std::ptrdiff_t(n)), hi = lo;
    for (std::size_t i = 0; i < data.size(); ++i) {
      lo[i % n] = std::min(lo[i % n], data[i]);
      hi[i % n] = std::max(hi[i % n], data[i]);
    }
    a["min"] = lo;
    a["max"] = hi;
  }
  return accessor(std::move(a));
}

Json Builder::add_neutral(const NeutralMesh& m) {
  const std::size_t nv = m.vertex_count();
  Json position = {{"bufferView", view(m.positions.data(), m.positions.size() * 4, kArrayBuffer)},
                   {"componentType", kFloat},
                   {"count", nv},
                   {"type", "VEC3"},
                   {"min", {m.min[0], m.min[1], m.min[2]}},
                   {"max", {m.max[0], m.max[1], m.max[2]}}};
  Json attributes = {{"POSITION", accessor(std::move(position))},
                     {"NORMAL", floats(m.normals, "VEC3", false, kArrayBuffer)}};
  if (!m.uv.empty()) attributes["TEXCOORD_0"] = floats(m.uv, "VEC2", false, kArrayBuffer);
  Json primitives = Json::array();
  if (!doc.contains("materials")) doc["materials"] = Json::array();
  for (const auto& p : m.primitives) {
    const int indices =
        accessor({{"bufferView", view(p.indices.data(), p.indices.size() * 4, kElementArrayBuffer)},
                  {"componentType", kUnsignedInt},
                  {"count", p.indices.size()},
                  {"type", "SCALAR"}});
    doc["materials"].push_back(
        {{"name", p.name},
         {"pbrMetallicRoughness",
          {{"baseColorFactor",
            {srgb_to_linear(p.colour[0]), srgb_to_linear(p.colour[1]), srgb_to_linear(p.colour[2]), 1.0f}},
           {"metallicFactor", 0},
           {"roughnessFactor", 0.6}}}});
    primitives.push_back({{"attributes", attributes},
                          {"indices", indices},
                          {"material", doc["materials"].size() - 1},
                          {"mode", 4}});
  }
  return primitives;
}

std::string Builder::text(const std::string& uri) {
  pad();
  Json buffer = {{"byteLength", offset_}};
  if (!uri.empty()) buffer["uri"] = uri;
  doc["buffers"] = Json::array({buffer});
  return doc.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

bool is_glb(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".glb";
}

std::string bin_uri(const std::filesystem::path& file) {
  std::string out;
  for (const char ch : file.stem().string() + ".bin") {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~')
      out.push_back(ch);
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

Expected<void> write_file(const std::filesystem::path& file, Builder& builder,
                          std::span<const std::uint8_t> bin) {
  const bool glb = is_glb(file);
  const std::string json = builder.text(glb ? std::string() : bin_uri(file));
  if (bin.size() != builder.offset())
    return make_error(ErrorCode::internal, fmt::format("{}: {} bytes of binary data, the document lists {}",
                                                       file.string(), bin.size(), builder.offset()));
  detail::OutputFile out;
  if (!glb) {
    const auto bin_file = file.parent_path() / (file.stem().string() + ".bin");
    if (auto ok = out.open(bin_file); !ok) return ok;
    out.write(bin.data(), bin.size());
    if (auto ok = out.close(); !ok) return ok;
    if (auto ok = out.open(file); !ok) return ok;
    out.write(json);
    return out.close();
  }
  auto head = glb_head(json, bin.size());
  if (!head) return make_error(head.error().code, file.string() + ": " + head.error().message);
  if (auto ok = out.open(file); !ok) return ok;
  out.write(*head);
  out.write(bin.data(), bin.size());
  return out.close();
}

Expected<std::string> glb_head(const std::string& json, std::uint64_t bin_bytes) {
  const std::uint64_t json_padded = (json.size() + 3) / 4 * 4;
  const std::uint64_t total = 12 + 8 + json_padded + 8 + bin_bytes;
  if (total > 0xFFFFFFFFull)
    return make_error(
        ErrorCode::unsupported,
        fmt::format("{} bytes do not fit in a .glb (at most 4 GiB): write a .gltf instead", total));
  std::string head;
  auto put = [&](std::uint32_t v) { head.append(reinterpret_cast<const char*>(&v), 4); };
  put(0x46546C67u);  // "glTF"
  put(2u);
  put(static_cast<std::uint32_t>(total));
  put(static_cast<std::uint32_t>(json_padded));
  put(0x4E4F534Au);  // "JSON"
  head += json;
  head.append(json_padded - json.size(), ' ');
  put(static_cast<std::uint32_t>(bin_bytes));
  put(0x004E4942u);  // "BIN"
  return head;
}

}  // namespace fae::gltf
