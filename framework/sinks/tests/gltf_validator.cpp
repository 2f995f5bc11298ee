#include "gltf_validator.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

namespace fae::testing {
namespace {

using nlohmann::json;

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& file, bool& ok) {
  std::ifstream in(file, std::ios::binary);
  ok = static_cast<bool>(in);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  return {text.begin(), text.end()};
}

std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

int component_size(int type) {
  switch (type) {
    case 5120:
    case 5121: return 1;
    case 5122:
    case 5123: return 2;
    case 5125:
    case 5126: return 4;
    default: return 0;
  }
}

int component_count(const std::string& type) {
  static const std::map<std::string, int> n = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                               {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
  const auto it = n.find(type);
  return it == n.end() ? 0 : it->second;
}

double read_component(const std::uint8_t* p, int type) {
  switch (type) {
    case 5120: return static_cast<std::int8_t>(*p);
    case 5121: return *p;
    case 5122: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case 5123: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case 5125: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case 5126: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

bool is_index(const json& j, std::size_t size) {
  return j.is_number_integer() && j.get<long long>() >= 0 &&
         static_cast<std::size_t>(j.get<long long>()) < size;
}

std::size_t size_of(const json& doc, const char* key) {
  return doc.contains(key) && doc[key].is_array() ? doc[key].size() : 0;
}

// count x components values read from a bufferView at byteOffset; nullopt (and a problem) when
// the range does not fit.
std::optional<std::vector<double>> read_view(const GltfAsset& a, const json& view_index,
                                             std::uint64_t byte_offset, std::uint64_t count, int components,
                                             int type, std::vector<std::string>* problems,
                                             const std::string& what) {
  auto problem = [&](const std::string& m) {
    if (problems) problems->push_back(what + ": " + m);
    return std::nullopt;
  };
  const json& views = a.doc["bufferViews"];
  if (!is_index(view_index, views.size())) return problem("bufferView index out of range");
  const json& v = views[view_index.get<std::size_t>()];
  const std::uint64_t view_offset = v.value("byteOffset", 0ull), view_length = v.value("byteLength", 0ull);
  const int csize = component_size(type);
  if (csize == 0) return problem("unknown componentType " + std::to_string(type));
  const std::uint64_t element = std::uint64_t(csize) * components;
  const std::uint64_t stride = v.value("byteStride", 0ull) ? v.value("byteStride", 0ull) : element;
  if (count == 0) return std::vector<double>();
  if ((view_offset + byte_offset) % csize != 0 || byte_offset % csize != 0)
    return problem("offset " + std::to_string(view_offset + byte_offset) +
                   " not a multiple of the component size");
  if (byte_offset + stride * (count - 1) + element > view_length)
    return problem("data of " + std::to_string(count) + " elements goes past its bufferView (" +
                   std::to_string(view_length) + " bytes)");
  if (view_offset + view_length > a.buffer.size()) return problem("bufferView goes past the buffer");
  std::vector<double> out;
  out.reserve(count * static_cast<std::uint64_t>(components));
  for (std::uint64_t e = 0; e < count; ++e)
    for (int c = 0; c < components; ++c)
      out.push_back(read_component(
          a.buffer.data() + view_offset + byte_offset + e * stride + std::uint64_t(c) * csize, type));
  return out;
}

// Every value of an accessor, sparse applied; nullopt (with problems) when it cannot be read.
std::optional<std::vector<double>> read_accessor(const GltfAsset& a, int index,
                                                 std::vector<std::string>* problems) {
  const std::string what = "accessor " + std::to_string(index);
  auto problem = [&](const std::string& m) {
    if (problems) problems->push_back(what + ": " + m);
    return std::nullopt;
  };
  if (!is_index(json(index), size_of(a.doc, "accessors"))) return problem("does not exist");
  const json& acc = a.doc["accessors"][static_cast<std::size_t>(index)];
  const int type = acc.value("componentType", 0);
  const int n = component_count(acc.value("type", std::string()));
  const std::uint64_t count = acc.value("count", 0ull);
  if (n == 0) return problem("unknown type");
  if (component_size(type) == 0) return problem("unknown componentType");
  if (count < 1) return problem("count must be at least 1");
  std::vector<double> values;
  if (acc.contains("bufferView")) {
    auto v = read_view(a, acc["bufferView"], acc.value("byteOffset", 0ull), count, n, type, problems, what);
    if (!v) return std::nullopt;
    values = std::move(*v);
  } else {
    values.assign(count * static_cast<std::uint64_t>(n), 0.0);
  }
  if (acc.contains("sparse")) {
    const json& sp = acc["sparse"];
    const std::uint64_t sc = sp.value("count", 0ull);
    if (sc < 1 || sc > count) return problem("sparse.count " + std::to_string(sc) + " not in 1..count");
    const int itype = sp["indices"].value("componentType", 0);
    if (itype != 5121 && itype != 5123 && itype != 5125) return problem("sparse indices componentType");
    auto idx = read_view(a, sp["indices"]["bufferView"], sp["indices"].value("byteOffset", 0ull), sc, 1,
                         itype, problems, what + " sparse indices");
    auto val = read_view(a, sp["values"]["bufferView"], sp["values"].value("byteOffset", 0ull), sc, n, type,
                         problems, what + " sparse values");
    if (!idx || !val) return std::nullopt;
    for (std::uint64_t i = 0; i < sc; ++i) {
      const auto k = static_cast<std::uint64_t>((*idx)[i]);
      if (k >= count) return problem("sparse index " + std::to_string(k) + " >= count");
      if (i > 0 && !((*idx)[i] > (*idx)[i - 1])) return problem("sparse indices not strictly increasing");
      for (int c = 0; c < n; ++c) values[k * n + c] = (*val)[i * n + c];
    }
    const json& iview = a.doc["bufferViews"][sp["indices"]["bufferView"].get<std::size_t>()];
    if (iview.contains("target") || iview.contains("byteStride"))
      return problem("the sparse indices' bufferView must have neither target nor byteStride");
  }
  return values;
}

}  // namespace

std::vector<float> accessor_floats(const GltfAsset& asset, int accessor) {
  auto v = read_accessor(asset, accessor, nullptr);
  return v ? std::vector<float>(v->begin(), v->end()) : std::vector<float>();
}

std::vector<std::uint32_t> accessor_uints(const GltfAsset& asset, int accessor) {
  auto v = read_accessor(asset, accessor, nullptr);
  std::vector<std::uint32_t> out;
  if (v)
    for (double d : *v) out.push_back(static_cast<std::uint32_t>(d));
  return out;
}

GltfAsset load_gltf(const std::filesystem::path& file) {
  GltfAsset a;
  auto& P = a.problems;
  bool ok = false;
  const auto bytes = read_bytes(file, ok);
  if (!ok) {
    P.push_back("cannot read " + file.string());
    return a;
  }
  const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  std::string json_text;
  bool has_bin_chunk = false;
  if (glb) {
    // Header: magic, version 2, total length; then chunks (length, type, data), each 4-aligned.
    if (bytes.size() < 20) {
      P.push_back("glb: shorter than header and one chunk header");
      return a;
    }
    if (u32(bytes, 4) != 2) P.push_back("glb: version is not 2");
    if (u32(bytes, 8) != bytes.size()) P.push_back("glb: header length differs from the file size");
    std::size_t at = 12;
    int chunk = 0;
    while (at + 8 <= bytes.size()) {
      const std::uint32_t length = u32(bytes, at), type = u32(bytes, at + 4);
      if (length % 4 != 0) P.push_back("glb: chunk length not a multiple of 4");
      if (at + 8 + length > bytes.size()) {
        P.push_back("glb: chunk goes past the end of the file");
        return a;
      }
      if (chunk == 0 && type != 0x4E4F534Au) P.push_back("glb: the first chunk is not JSON");
      if (type == 0x4E4F534Au) json_text.assign(reinterpret_cast<const char*>(bytes.data() + at + 8), length);
      if (type == 0x004E4942u) {
        if (chunk != 1) P.push_back("glb: the BIN chunk is not the second chunk");
        a.buffer.assign(bytes.begin() + static_cast<long>(at + 8),
                        bytes.begin() + static_cast<long>(at + 8 + length));
        has_bin_chunk = true;
      }
      at += 8 + length;
      ++chunk;
    }
    if (at != bytes.size()) P.push_back("glb: trailing bytes after the last chunk");
  } else {
    json_text.assign(bytes.begin(), bytes.end());
  }
  try {
    a.doc = json::parse(json_text);
  } catch (const std::exception& e) {
    P.push_back(std::string("JSON does not parse: ") + e.what());
    return a;
  }
  const json& d = a.doc;
  if (!d.is_object()) {
    P.push_back("the JSON is not an object");
    return a;
  }
  if (!d.contains("asset") || d["asset"].value("version", std::string()) != "2.0")
    P.push_back("asset.version is not \"2.0\"");

  // Buffers.
  if (size_of(d, "buffers") != 1) {
    P.push_back("expected exactly one buffer");
    return a;
  }
  const json& buffer = d["buffers"][0];
  const std::uint64_t byte_length = buffer.value("byteLength", 0ull);
  if (glb) {
    if (buffer.contains("uri")) P.push_back("glb: buffer 0 has a uri");
    if (!has_bin_chunk) P.push_back("glb: no BIN chunk");
    if (a.buffer.size() < byte_length || a.buffer.size() > byte_length + 3)
      P.push_back("glb: BIN chunk is not byteLength padded to 4");
    a.buffer.resize(std::min<std::size_t>(a.buffer.size(), byte_length));
  } else {
    if (!buffer.contains("uri")) {
      P.push_back("gltf: buffer 0 has no uri");
      return a;
    }
    bool read = false;
    a.buffer = read_bytes(file.parent_path() / buffer["uri"].get<std::string>(), read);
    if (!read) {
      P.push_back("cannot read the buffer " + buffer["uri"].get<std::string>());
      return a;
    }
    if (a.buffer.size() != byte_length)
      P.push_back("buffer file has " + std::to_string(a.buffer.size()) + " bytes, byteLength says " +
                  std::to_string(byte_length));
  }
  a.loaded = true;

  // Buffer views: inside the buffer, 4-aligned.
  for (std::size_t i = 0; i < size_of(d, "bufferViews"); ++i) {
    const json& v = d["bufferViews"][i];
    const std::string w = "bufferView " + std::to_string(i) + ": ";
    if (v.value("buffer", -1) != 0) P.push_back(w + "buffer is not 0");
    const std::uint64_t off = v.value("byteOffset", 0ull), len = v.value("byteLength", 0ull);
    if (len < 1) P.push_back(w + "byteLength < 1");
    if (off + len > byte_length) P.push_back(w + "goes past the buffer");
    if (off % 4 != 0) P.push_back(w + "byteOffset not a multiple of 4");
    if (v.contains("target") && v["target"] != 34962 && v["target"] != 34963) P.push_back(w + "bad target");
  }

  // Accessors: readable, min/max equal to the data where present.
  std::vector<std::optional<std::vector<double>>> data;
  for (std::size_t i = 0; i < size_of(d, "accessors"); ++i) {
    data.push_back(read_accessor(a, static_cast<int>(i), &P));
    const json& acc = d["accessors"][i];
    const int n = component_count(acc.value("type", std::string()));
    for (const char* key : {"min", "max"}) {
      if (!acc.contains(key) || !data.back()) continue;
      const json& m = acc[key];
      if (!m.is_array() || m.size() != static_cast<std::size_t>(n)) {
        P.push_back("accessor " + std::to_string(i) + ": " + key + " has the wrong length");
        continue;
      }
      for (int c = 0; c < n; ++c) {
        double e = std::strcmp(key, "min") == 0 ? std::numeric_limits<double>::infinity()
                                                : -std::numeric_limits<double>::infinity();
        for (std::size_t k = static_cast<std::size_t>(c); k < data.back()->size();
             k += static_cast<std::size_t>(n))
          e = std::strcmp(key, "min") == 0 ? std::min(e, (*data.back())[k]) : std::max(e, (*data.back())[k]);
        // JSON holds the float's shortest decimal; compare in single precision.
        if (static_cast<float>(m[static_cast<std::size_t>(c)].get<double>()) != static_cast<float>(e))
          P.push_back("accessor " + std::to_string(i) + ": " + key + "[" + std::to_string(c) + "] is " +
                      std::to_string(m[static_cast<std::size_t>(c)].get<double>()) + ", the data's is " +
                      std::to_string(e));
      }
    }
  }
  auto accessor = [&](const json& j) -> const json* {
    return is_index(j, size_of(d, "accessors")) ? &d["accessors"][j.get<std::size_t>()] : nullptr;
  };
  auto float_vec3_with_bounds = [&](const json& j, const std::string& w) {
    const json* acc = accessor(j);
    if (!acc) return P.push_back(w + ": accessor index out of range");
    if (acc->value("componentType", 0) != 5126 || acc->value("type", std::string()) != "VEC3")
      P.push_back(w + ": not a float VEC3");
    if (!acc->contains("min") || !acc->contains("max"))
      P.push_back(w + ": POSITION accessor without min/max");
  };

  // Scene and nodes.
  if (!is_index(d.value("scene", json(-1)), size_of(d, "scenes"))) P.push_back("scene index out of range");
  for (std::size_t s = 0; s < size_of(d, "scenes"); ++s)
    for (const json& n : d["scenes"][s].value("nodes", json::array()))
      if (!is_index(n, size_of(d, "nodes"))) P.push_back("scene node index out of range");
  for (std::size_t n = 0; n < size_of(d, "nodes"); ++n)
    if (d["nodes"][n].contains("mesh") && !is_index(d["nodes"][n]["mesh"], size_of(d, "meshes")))
      P.push_back("node mesh index out of range");

  // Meshes.
  std::vector<std::size_t> mesh_targets;
  for (std::size_t m = 0; m < size_of(d, "meshes"); ++m) {
    const json& mesh = d["meshes"][m];
    const std::string w = "mesh " + std::to_string(m);
    std::optional<std::size_t> targets;
    if (!mesh.contains("primitives") || mesh["primitives"].empty()) P.push_back(w + ": no primitives");
    for (std::size_t p = 0; p < mesh.value("primitives", json::array()).size(); ++p) {
      const json& prim = mesh["primitives"][p];
      const std::string pw = w + " primitive " + std::to_string(p);
      const json& attributes = prim["attributes"];
      if (!attributes.contains("POSITION")) {
        P.push_back(pw + ": no POSITION");
        continue;
      }
      float_vec3_with_bounds(attributes["POSITION"], pw + " POSITION");
      const json* pos = accessor(attributes["POSITION"]);
      const std::uint64_t vertices = pos ? pos->value("count", 0ull) : 0;
      for (const auto& [name, index] : attributes.items()) {
        const json* acc = accessor(index);
        if (!acc) {
          P.push_back(pw + " " + name + ": accessor out of range");
          continue;
        }
        if (acc->value("count", 0ull) != vertices)
          P.push_back(pw + " " + name + ": count differs from POSITION's");
        if (name == "NORMAL") {
          const auto& v = data[index.get<std::size_t>()];
          for (std::size_t k = 0; v && k + 2 < v->size(); k += 3) {
            const double len =
                std::sqrt((*v)[k] * (*v)[k] + (*v)[k + 1] * (*v)[k + 1] + (*v)[k + 2] * (*v)[k + 2]);
            if (std::abs(len - 1) > 1e-5) {
              P.push_back(pw + " NORMAL " + std::to_string(k / 3) + " is not of unit length");
              break;
            }
          }
        }
        if (name == "TEXCOORD_0" &&
            (acc->value("type", std::string()) != "VEC2" || acc->value("componentType", 0) != 5126))
          P.push_back(pw + " TEXCOORD_0: not a float VEC2");
      }
      if (prim.contains("indices")) {
        const json* acc = accessor(prim["indices"]);
        if (!acc) {
          P.push_back(pw + ": indices accessor out of range");
        } else {
          const int t = acc->value("componentType", 0);
          if (acc->value("type", std::string()) != "SCALAR" || (t != 5121 && t != 5123 && t != 5125))
            P.push_back(pw + ": indices not an unsigned SCALAR");
          if (acc->value("count", 0ull) % 3 != 0) P.push_back(pw + ": triangle indices not a multiple of 3");
          const auto& v = data[prim["indices"].get<std::size_t>()];
          for (std::size_t k = 0; v && k < v->size(); ++k)
            if ((*v)[k] >= double(vertices)) {
              P.push_back(pw + ": index " + std::to_string((*v)[k]) + " >= vertex count");
              break;
            }
        }
      }
      if (prim.value("mode", 4) != 4) P.push_back(pw + ": not triangles");
      if (prim.contains("material") && !is_index(prim["material"], size_of(d, "materials")))
        P.push_back(pw + ": material out of range");
      const std::size_t t = prim.value("targets", json::array()).size();
      if (targets && *targets != t) P.push_back(w + ": primitives have different numbers of morph targets");
      targets = t;
      for (std::size_t k = 0; k < t; ++k) {
        const json& target = prim["targets"][k];
        if (!target.contains("POSITION")) continue;
        float_vec3_with_bounds(target["POSITION"], pw + " target " + std::to_string(k));
        const json* acc = accessor(target["POSITION"]);
        if (acc && acc->value("count", 0ull) != vertices)
          P.push_back(pw + " target: count differs from POSITION's");
      }
    }
    const std::size_t t = targets.value_or(0);
    mesh_targets.push_back(t);
    if (mesh.contains("weights") && mesh["weights"].size() != t)
      P.push_back(w + ": weights length differs from the number of targets");
    if (mesh.contains("extras") && mesh["extras"].contains("targetNames") &&
        mesh["extras"]["targetNames"].size() != t)
      P.push_back(w + ": extras.targetNames length differs from the number of targets");
  }
  for (std::size_t m = 0; m < size_of(d, "materials"); ++m) {
    const json& mat = d["materials"][m];
    if (mat.contains("pbrMetallicRoughness") && mat["pbrMetallicRoughness"].contains("baseColorFactor")) {
      const json& c = mat["pbrMetallicRoughness"]["baseColorFactor"];
      if (c.size() != 4) P.push_back("material baseColorFactor is not 4 numbers");
      for (const json& x : c)
        if (x.get<double>() < 0 || x.get<double>() > 1) P.push_back("material baseColorFactor outside 0..1");
    }
  }

  // Animations.
  for (std::size_t an = 0; an < size_of(d, "animations"); ++an) {
    const json& anim = d["animations"][an];
    const std::string w = "animation " + std::to_string(an);
    const json samplers = anim.value("samplers", json::array());
    for (std::size_t s = 0; s < samplers.size(); ++s) {
      const json& sampler = samplers[s];
      const std::string interpolation = sampler.value("interpolation", std::string("LINEAR"));
      if (interpolation != "LINEAR" && interpolation != "STEP" && interpolation != "CUBICSPLINE")
        P.push_back(w + ": bad interpolation");
      const json* in = accessor(sampler["input"]);
      if (!in) {
        P.push_back(w + ": input accessor out of range");
        continue;
      }
      if (in->value("componentType", 0) != 5126 || in->value("type", std::string()) != "SCALAR")
        P.push_back(w + ": input is not a float SCALAR");
      if (!in->contains("min") || !in->contains("max")) P.push_back(w + ": input without min/max");
      const auto& t = data[sampler["input"].get<std::size_t>()];
      for (std::size_t k = 0; t && k < t->size(); ++k) {
        if ((*t)[k] < 0) P.push_back(w + ": negative input time");
        if (k > 0 && !((*t)[k] > (*t)[k - 1])) {
          P.push_back(w + ": input times not strictly increasing");
          break;
        }
      }
      if (!accessor(sampler["output"])) P.push_back(w + ": output accessor out of range");
    }
    for (const json& ch : anim.value("channels", json::array())) {
      if (!is_index(ch["sampler"], samplers.size())) {
        P.push_back(w + ": channel sampler out of range");
        continue;
      }
      const json& target = ch["target"];
      if (!is_index(target["node"], size_of(d, "nodes"))) {
        P.push_back(w + ": channel node out of range");
        continue;
      }
      if (target["path"] != "weights") continue;
      const json& node = d["nodes"][target["node"].get<std::size_t>()];
      const std::size_t t = node.contains("mesh") ? mesh_targets.at(node["mesh"].get<std::size_t>()) : 0;
      if (t == 0) P.push_back(w + ": weights channel on a node without morph targets");
      const json& sampler = samplers[ch["sampler"].get<std::size_t>()];
      const json* in = accessor(sampler["input"]);
      const json* out = accessor(sampler["output"]);
      if (in && out) {
        const std::uint64_t per =
            sampler.value("interpolation", std::string("LINEAR")) == "CUBICSPLINE" ? 3 : 1;
        if (out->value("count", 0ull) != in->value("count", 0ull) * t * per)
          P.push_back(w + ": weights output count is not input count x targets");
      }
    }
  }
  return a;
}

}  // namespace fae::testing
