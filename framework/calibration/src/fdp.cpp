#include "fae/calibration/fdp.hpp"

#include <yaml-cpp/yaml.h>

#include <fmt/format.h>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace fae {
namespace {

constexpr int kFdpVersion = 1;

int line_of(const YAML::Node& node) { return node.Mark().line < 0 ? 0 : node.Mark().line + 1; }

Error at(const std::string& source, const YAML::Node& node, const std::string& what) {
  const int line = line_of(node);
  return make_error(ErrorCode::parse, line ? fmt::format("{}:{}: {}", source, line, what)
                                           : fmt::format("{}: {}", source, what));
}

Expected<double> number(const std::string& source, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) return at(source, node, fmt::format("{}: expected a number", what));
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    return at(source, node, fmt::format("{}: expected a number, got '{}'", what, node.Scalar()));
  }
  if (!std::isfinite(v))
    return at(source, node, fmt::format("{}: expected a finite number, got '{}'", what, node.Scalar()));
  return v;
}

// A list of `size` finite numbers.
Expected<Eigen::VectorXd> numbers(const std::string& source, const YAML::Node& node, int size,
                                  const std::string& what, const char* shape, const char* axes) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != size)
    return at(source, node, fmt::format("{}: expected {}", what, shape));
  Eigen::VectorXd v(size);
  for (int k = 0; k < size; ++k) {
    auto c = number(source, node[k], fmt::format("{} {}", what, axes[k]));
    if (!c) return c.error();
    v[k] = *c;
  }
  return v;
}

Expected<FeaturePointId> feature_point_key(const std::string& source, const YAML::Node& key) {
  auto id = parse_feature_point(key.Scalar());
  if (!id)
    return at(
        source, key,
        fmt::format("'{}' is not an MPEG-4 feature point (expected a name like 2.1 .. 11.6)", key.Scalar()));
  return *id;
}

}  // namespace

const char* to_string(TextureProjection projection) {
  return projection == TextureProjection::planar ? "planar" : "cylindrical";
}

std::optional<TextureProjection> parse_texture_projection(std::string_view name) {
  if (name == "cylindrical") return TextureProjection::cylindrical;
  if (name == "planar") return TextureProjection::planar;
  return std::nullopt;
}

std::filesystem::path Fdp::texture_path() const {
  if (texture.empty()) return {};
  return texture.is_absolute() || directory.empty() ? texture : directory / texture;
}

const FdpPoint* Fdp::point(FeaturePointId id) const {
  for (const FdpPoint& p : points)
    if (p.id == id) return &p;
  return nullptr;
}

Expected<Fdp> parse_fdp(std::string_view text, const std::string& source,
                        const std::filesystem::path& directory) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::parse, fmt::format("{}:{}: {}", source, e.mark.line + 1, e.msg));
  }
  if (!root.IsMap())
    return at(source, root, "expected a map with feature_points (and optionally name, texture)");
  Fdp fdp;
  fdp.source = source;
  fdp.directory = directory;
  try {
    for (const auto& kv : root) {
      const std::string key = kv.first.Scalar();
      const YAML::Node& value = kv.second;
      if (key == "fdp") {
        auto v = number(source, value, "fdp (the format version)");
        if (!v) return v.error();
        if (*v != kFdpVersion)
          return at(source, value,
                    fmt::format("fdp: expected format version {}, got {}", kFdpVersion, value.Scalar()));
      } else if (key == "name") {
        if (!value.IsScalar()) return at(source, value, "name: expected text");
        fdp.name = value.Scalar();
      } else if (key == "feature_points") {
        if (value.IsNull()) continue;  // none: validate_fdp says so
        if (!value.IsMap()) return at(source, value, "feature_points: expected a map '2.1: [x, y, z]'");
        std::map<FeaturePointId, int> seen;
        for (const auto& p : value) {
          auto id = feature_point_key(source, p.first);
          if (!id) return id.error();
          if (auto it = seen.find(*id); it != seen.end())
            return at(source, p.first,
                      fmt::format("feature point {} given twice (first on line {})", id->str(), it->second));
          seen[*id] = line_of(p.first);
          auto v = numbers(source, p.second, 3, "feature point " + id->str(), "[x, y, z]", "xyz");
          if (!v) return v.error();
          fdp.points.push_back({*id, Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]), line_of(p.first)});
        }
      } else if (key == "texture") {
        if (!value.IsMap())
          return at(source, value, "texture: expected a map with image, projection, coordinates");
        for (const auto& t : value) {
          const std::string tk = t.first.Scalar();
          if (tk == "image") {
            if (!t.second.IsScalar() || t.second.Scalar().empty())
              return at(source, t.second, "texture image: expected a file name");
            fdp.texture = t.second.Scalar();
          } else if (tk == "projection") {
            auto pr = t.second.IsScalar() ? parse_texture_projection(t.second.Scalar()) : std::nullopt;
            if (!pr)
              return at(source, t.second,
                        fmt::format("texture projection: expected cylindrical or planar, got '{}'",
                                    t.second.IsScalar() ? t.second.Scalar() : std::string("a list or map")));
            fdp.projection = *pr;
          } else if (tk == "coordinates") {
            if (!t.second.IsMap())
              return at(source, t.second, "texture coordinates: expected a map '2.1: [u, v]'");
            std::map<FeaturePointId, int> seen;
            for (const auto& p : t.second) {
              auto id = feature_point_key(source, p.first);
              if (!id) return id.error();
              if (auto it = seen.find(*id); it != seen.end())
                return at(source, p.first,
                          fmt::format("texture coordinates of {} given twice (first on line {})", id->str(),
                                      it->second));
              seen[*id] = line_of(p.first);
              auto v = numbers(source, p.second, 2, "texture coordinates of " + id->str(), "[u, v]", "uv");
              if (!v) return v.error();
              fdp.texture_coordinates.push_back({*id, Eigen::Vector2d((*v)[0], (*v)[1]), line_of(p.first)});
            }
          } else {
            return at(source, t.first,
                      fmt::format("texture: unknown key '{}' (expected image, projection, coordinates)", tk));
          }
        }
      } else {
        return at(source, kv.first,
                  fmt::format("unknown key '{}' (expected fdp, name, feature_points, texture)", key));
      }
    }
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::parse, fmt::format("{}:{}: {}", source, e.mark.line + 1, e.msg));
  }
  if (fdp.points.empty() && !root["feature_points"])
    return at(source, root, "no feature_points: expected a map '2.1: [x, y, z]'");
  if (!fdp.texture.empty() && fdp.texture_coordinates.empty())
    return at(source, root["texture"],
              "texture: an image without coordinates (expected coordinates: {2.1: [u, v], ...})");
  return fdp;
}

Expected<Fdp> read_fdp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return make_error(ErrorCode::io, file.string() + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_fdp(text.str(), file.string(), file.parent_path());
}

std::string format_fdp(const Fdp& fdp) {
  std::string out =
      "# FAE facial definition parameters (docs/calibration.md): model units, y up, z toward the viewer\n";
  out += fmt::format("fdp: {}\n", kFdpVersion);
  if (!fdp.name.empty()) {
    std::string name;
    for (char c : fdp.name) {
      if (c == '"' || c == '\\') name += '\\';
      if (c != '\n' && c != '\r') name += c;
    }
    out += fmt::format("name: \"{}\"\n", name);
  }
  out += "feature_points:\n";
  for (const FdpPoint& p : fdp.points)
    out +=
        fmt::format("  \"{}\": [{}, {}, {}]\n", p.id.str(), p.position.x(), p.position.y(), p.position.z());
  if (fdp.has_texture() || !fdp.texture.empty()) {
    out += "texture:\n";
    if (!fdp.texture.empty()) out += fmt::format("  image: \"{}\"\n", fdp.texture.generic_string());
    out += fmt::format("  projection: {}\n", to_string(fdp.projection));
    out += "  coordinates:\n";
    for (const FdpTexturePoint& t : fdp.texture_coordinates)
      out += fmt::format("    \"{}\": [{}, {}]\n", t.id.str(), t.uv.x(), t.uv.y());
  }
  return out;
}

Expected<void> write_fdp(const Fdp& fdp, const std::filesystem::path& file) {
  std::ofstream f(file, std::ios::binary);
  if (!f) return make_error(ErrorCode::io, file.string() + ": cannot open for writing");
  f << format_fdp(fdp);
  if (!f) return make_error(ErrorCode::io, file.string() + ": write failed");
  return {};
}

Fdp extract_fdp(const FaceModel& model) {
  Fdp fdp;
  fdp.name = model.name;
  fdp.source = model.name.empty() ? "model" : model.name;
  for (const FeaturePointInfo& info : feature_points())
    if (auto p = model.feature_point(info.id)) fdp.points.push_back({info.id, *p, 0});
  return fdp;
}

Expected<Fdp> fdp_from_xface(const XfaceFdp& xface, const Mesh& mesh, std::vector<std::string>* left_out) {
  Fdp fdp;
  fdp.source = xface.source;
  fdp.directory = xface.directory;
  if (auto r = check_xface_indices(xface, mesh.V.rows()); !r) return r.error();
  for (const XfacePoint& p : xface.points) {
    std::vector<std::string> sharing;
    for (const XfacePoint& q : xface.points)
      if (&q != &p && q.vertex == p.vertex) sharing.push_back(q.id.str());
    if (!sharing.empty()) {
      if (left_out)
        left_out->push_back(
            fmt::format("{}:{}: feature point {} left out: on vertex {} with {} (a placeholder)",
                        xface.source, p.line, p.id.str(), p.vertex, fmt::join(sharing, ", ")));
      continue;
    }
    fdp.points.push_back({p.id, mesh.V.row(p.vertex).transpose(), p.line});
  }
  if (fdp.points.empty())
    return make_error(ErrorCode::parse,
                      fmt::format("{}: no feature point of its own vertex to calibrate to", xface.source));
  return fdp;
}

}  // namespace fae
