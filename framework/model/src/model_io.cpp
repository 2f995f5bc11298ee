#include "fae/model/model_io.hpp"

#include <yaml-cpp/yaml.h>

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "fae/mesh/mesh_io.hpp"
#include "fae/model/xface_fdp.hpp"

namespace fae {
namespace {

constexpr int kFormatVersion = 1;

std::string where(const std::filesystem::path& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return file.string();
  return fmt::format("{}:{}", file.string(), m.line + 1);
}

Error yaml_error(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  return make_error(ErrorCode::parse, fmt::format("{}: {}", where(file, node), what));
}

template <class T>
Expected<T> scalar(const std::filesystem::path& file, const YAML::Node& node, const char* what) {
  if (!node.IsScalar()) return yaml_error(file, node, fmt::format("expected {}", what));
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    return yaml_error(file, node, fmt::format("expected {}, got '{}'", what, node.Scalar()));
  }
}

Expected<Eigen::Vector3d> vec3(const std::filesystem::path& file, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 3) return yaml_error(file, node, "expected [x, y, z]");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    auto c = scalar<double>(file, node[k], "a number");
    if (!c) return c.error();
    if (!std::isfinite(*c)) return yaml_error(file, node[k], "expected a finite number");
    v[k] = *c;
  }
  return v;
}

Expected<std::vector<int>> vertex_list(const std::filesystem::path& file, const YAML::Node& node,
                                       Eigen::Index nv) {
  std::vector<int> out;
  if (node.IsScalar()) {
    auto r = parse_vertex_ranges(node.Scalar());
    if (!r) return yaml_error(file, node, r.error().message);
    out = std::move(*r);
  } else if (node.IsSequence()) {
    for (const auto& item : node) {
      auto v = scalar<long long>(file, item, "a vertex index");
      if (!v) return v.error();
      out.push_back(static_cast<int>(std::clamp<long long>(*v, -1, std::numeric_limits<int>::max())));
      if (*v < 0 || *v > std::numeric_limits<int>::max()) out.back() = -1;
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  } else {
    return yaml_error(file, node, "expected vertex indices: a list, or ranges such as \"0-12 15\"");
  }
  for (int v : out)
    if (v < 0 || v >= nv)
      return yaml_error(file, node, fmt::format("vertex {} is not in the mesh (it has {} vertices)", v, nv));
  return out;
}

Expected<void> apply_orientation(FaceModel& model, const std::filesystem::path& file) {
  auto R = model.orientation.rotation();
  if (!R) return R.error().with_context(file.string());
  if (!model.orientation.is_identity()) {
    model.mesh.V = (model.mesh.V * R->transpose()).eval();
    if (model.mesh.has_normals()) model.mesh.N = (model.mesh.N * R->transpose()).eval();
  }
  return {};
}

Expected<void> read_orientation(FaceModel& model, const std::filesystem::path& file, const YAML::Node& node) {
  if (!node) return {};
  if (!node.IsMap()) return yaml_error(file, node, "orientation: expected {up: +y, front: +z}");
  if (node["up"]) {
    auto u = scalar<std::string>(file, node["up"], "an axis such as +y");
    if (!u) return u.error();
    model.orientation.up = *u;
  }
  if (node["front"]) {
    auto f = scalar<std::string>(file, node["front"], "an axis such as +z");
    if (!f) return f.error();
    model.orientation.front = *f;
  }
  if (auto r = model.orientation.rotation(); !r) return yaml_error(file, node, r.error().message);
  return {};
}

// A feature point as a file gives it.
struct ReadPoint {
  FeaturePointId id;
  int vertex;
  int line;           // 1-based
  std::string where;  // "file:line"
};

// Sets the points' vertices. The points sharing one vertex are, when `tolerant`, set aside into
// `reading` (with a warning each), else the first such pair is an error.
Expected<void> place_feature_points(FaceModel& model, const std::vector<ReadPoint>& read, bool tolerant,
                                    Diagnostics& diag, FeaturePointReading* reading) {
  std::vector<int> first_at(static_cast<std::size_t>(model.mesh.V.rows()), -1);  // index into read
  std::vector<char> shared(read.size(), 0);
  for (std::size_t i = 0; i < read.size(); ++i) {
    int& first = first_at[static_cast<std::size_t>(read[i].vertex)];
    if (first >= 0 && !tolerant)
      return make_error(
          ErrorCode::parse,
          fmt::format("{}: feature points {} and {} are the same vertex {}: each must have its own",
                      read[i].where, read[static_cast<std::size_t>(first)].id.str(), read[i].id.str(),
                      read[i].vertex));
    if (first >= 0)
      shared[i] = shared[static_cast<std::size_t>(first)] = 1;
    else
      first = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < read.size(); ++i) {
    const ReadPoint& r = read[i];
    if (shared[i]) {
      std::vector<std::string> others;
      for (std::size_t j = 0; j < read.size(); ++j)
        if (j != i && read[j].vertex == r.vertex) others.push_back(read[j].id.str());
      const std::string reason = fmt::format("on vertex {} with {}: a placeholder, not a point of its own",
                                             r.vertex, fmt::join(others, ", "));
      diag.warn(r.where, fmt::format("feature point {} set aside: {}", r.id.str(), reason));
      if (reading) reading->set_aside.push_back({r.id, r.vertex, r.line, reason});
      continue;
    }
    model.feature_vertex[static_cast<std::size_t>(feature_point_slot(r.id))] = r.vertex;
    if (reading) reading->given.push_back(r.id);
  }
  return {};
}

// Reads a map of feature points. In a semantics file (`positions_allowed` false) every problem is
// an error. In a feature-point file the points sharing one vertex are, unless `strict`, set aside
// into `reading` (with a warning each) instead; `reading` lists the points kept.
Expected<void> read_feature_map(FaceModel& model, const std::filesystem::path& file, const YAML::Node& node,
                                bool positions_allowed, Diagnostics& diag, bool strict = true,
                                FeaturePointReading* reading = nullptr) {
  if (!node.IsMap()) return yaml_error(file, node, "feature_points: expected a map such as \"2.1\": 1234");
  std::vector<ReadPoint> read;
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    if (name == "orientation") continue;  // beside the points in a feature-point file
    auto id = parse_feature_point(name);
    if (!id)
      return yaml_error(file, kv.first,
                        fmt::format("'{}' is not an MPEG-4 feature point (2.1 .. 11.6)", name));
    int vertex = -1;
    if (kv.second.IsSequence() && positions_allowed) {
      auto p = vec3(file, kv.second);
      if (!p) return p.error();
      if (model.mesh.V.rows() == 0) return yaml_error(file, kv.second, "the mesh has no vertices");
      // Nearest vertex to the given position (in the file's frame, as the mesh is now).
      Eigen::Index best = 0;
      (model.mesh.V.rowwise() - p->transpose()).rowwise().squaredNorm().minCoeff(&best);
      vertex = static_cast<int>(best);
      const double d = (model.mesh.V.row(best).transpose() - *p).norm();
      diag.warn(where(file, kv.second),
                fmt::format("feature point {} given as a position: vertex {} is the nearest ({:.3g} away)",
                            name, vertex, d));
    } else {
      auto v = scalar<long long>(file, kv.second,
                                 positions_allowed ? "a vertex index or [x, y, z]" : "a vertex index");
      if (!v) return v.error();
      if (*v < 0 || *v >= model.mesh.V.rows())
        return yaml_error(file, kv.second,
                          fmt::format("feature point {}: vertex {} is not in the mesh (it has {} vertices)",
                                      name, *v, model.mesh.V.rows()));
      vertex = static_cast<int>(*v);
    }
    if (std::any_of(read.begin(), read.end(), [&](const ReadPoint& r) { return r.id == *id; }))
      return yaml_error(file, kv.first, fmt::format("feature point {} is given twice", name));
    read.push_back({*id, vertex, kv.second.Mark().line + 1, where(file, kv.second)});
  }
  return place_feature_points(model, read, positions_allowed && !strict, diag, reading);
}

// An Xface .fdp file's points (fae/model/xface_fdp.hpp), as a feature-point file's.
Expected<void> read_xface_points(FaceModel& model, const std::filesystem::path& file, Diagnostics& diag,
                                 bool strict, FeaturePointReading& reading) {
  auto x = read_xface_fdp(file);
  if (!x) return x.error();
  if (auto r = check_xface_indices(*x, model.mesh.V.rows()); !r) return r.error();
  std::vector<ReadPoint> read;
  for (const XfacePoint& p : x->points)
    read.push_back({p.id, p.vertex, p.line, fmt::format("{}:{}", file.string(), p.line)});
  return place_feature_points(model, read, !strict, diag, &reading);
}

}  // namespace

std::string format_vertex_ranges(const std::vector<int>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    if (!out.empty()) out += ' ';
    out += j > i ? fmt::format("{}-{}", v[i], v[j]) : fmt::format("{}", v[i]);
    i = j + 1;
  }
  return out;
}

Expected<std::vector<int>> parse_vertex_ranges(std::string_view text) {
  std::vector<int> out;
  std::size_t i = 0;
  auto number = [&](long long& n) {
    auto r = std::from_chars(text.data() + i, text.data() + text.size(), n);
    if (r.ec != std::errc{}) return false;
    i = static_cast<std::size_t>(r.ptr - text.data());
    return true;
  };
  while (i < text.size()) {
    if (text[i] == ' ' || text[i] == ',' || text[i] == '\t' || text[i] == '\n') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    long long a = 0, b = 0;
    if (!number(a) || a < 0)
      return make_error(ErrorCode::parse, fmt::format("vertex ranges: expected a vertex index at '{}'",
                                                      text.substr(start, 12)));
    b = a;
    if (i < text.size() && text[i] == '-') {
      ++i;
      if (!number(b) || b < a)
        return make_error(ErrorCode::parse,
                          fmt::format("vertex ranges: bad range at '{}'", text.substr(start, 12)));
    }
    if (b > std::numeric_limits<int>::max() || b - a > 100000000)
      return make_error(ErrorCode::parse,
                        fmt::format("vertex ranges: range too large at '{}'", text.substr(start, 12)));
    for (long long k = a; k <= b; ++k) out.push_back(static_cast<int>(k));
    if (i < text.size() && !(text[i] == ' ' || text[i] == ',' || text[i] == '\t' || text[i] == '\n'))
      return make_error(ErrorCode::parse, fmt::format("vertex ranges: unexpected '{}'", text.substr(i, 12)));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Expected<FaceModel> load_model(const std::filesystem::path& file, Diagnostics& diag) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    return make_error(ErrorCode::io, file.string() + ": cannot open for reading");
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::parse, fmt::format("{}:{}: {}", file.string(), e.mark.line + 1, e.msg));
  }
  if (!root.IsMap())
    return yaml_error(file, root, "expected a FAE semantics file (a map with fae_semantics: 1)");
  if (!root["fae_semantics"])
    return yaml_error(file, root, "not a FAE semantics file: the key fae_semantics is missing");
  auto version = scalar<int>(file, root["fae_semantics"], "the format version");
  if (!version) return version.error();
  if (*version != kFormatVersion)
    return yaml_error(
        file, root["fae_semantics"],
        fmt::format("format version {} is not {} (the one this FAE reads)", *version, kFormatVersion));
  FaceModel model;
  if (root["name"]) model.name = root["name"].Scalar();
  if (!root["mesh"]) return yaml_error(file, root, "the key mesh (the mesh file) is missing");
  auto mesh_name = scalar<std::string>(file, root["mesh"], "a mesh file name");
  if (!mesh_name) return mesh_name.error();
  model.mesh_file = *mesh_name;
  const std::filesystem::path mesh_path = file.parent_path() / model.mesh_file;
  auto mesh = read_mesh(mesh_path, diag);
  if (!mesh) return mesh.error();
  model.mesh = std::move(*mesh);
  if (auto r = read_orientation(model, file, root["orientation"]); !r) return r.error();
  if (auto r = apply_orientation(model, file); !r) return r.error();
  if (const YAML::Node wrap = root["uv_wraps_u"]) {
    auto w = scalar<bool>(file, wrap, "true or false (the texture wraps around in u)");
    if (!w) return w.error();
    if (*w && !model.mesh.has_uv())
      return yaml_error(file, wrap, "uv_wraps_u: true, but the mesh has no texture coordinates");
    model.mesh.uv_wraps_u = *w;
  }
  const Eigen::Index nv = model.mesh.V.rows();

  if (root["feature_points"])
    if (auto r = read_feature_map(model, file, root["feature_points"], false, diag); !r) return r.error();
  if (const YAML::Node est = root["estimated_feature_points"]) {
    if (!est.IsMap())
      return yaml_error(file, est, "estimated_feature_points: expected a map such as \"3.7\": 0.12");
    for (const auto& kv : est) {
      auto id = parse_feature_point(kv.first.Scalar());
      if (!id)
        return yaml_error(
            file, kv.first,
            fmt::format("'{}' is not an MPEG-4 feature point (2.1 .. 11.6)", kv.first.Scalar()));
      const auto slot = static_cast<std::size_t>(feature_point_slot(*id));
      if (model.feature_vertex[slot] < 0)
        return yaml_error(
            file, kv.first,
            fmt::format("estimated feature point {} is not among the feature_points", id->str()));
      auto u = scalar<double>(file, kv.second, "its uncertainty (a distance, model units)");
      if (!u) return u.error();
      if (!(*u >= 0) || !std::isfinite(*u))
        return yaml_error(file, kv.second, "expected an uncertainty: a finite distance of 0 or more");
      model.feature_uncertainty[slot] = *u;
    }
  }

  if (const YAML::Node bodies = root["bodies"]) {
    if (!bodies.IsMap()) return yaml_error(file, bodies, "bodies: expected a map of body name to its fields");
    for (const auto& kv : bodies) {
      RigidPart part;
      part.name = kv.first.Scalar();
      const YAML::Node& b = kv.second;
      if (!b.IsMap()) return yaml_error(file, b, fmt::format("body {}: expected a map", part.name));
      if (b["rigid"]) {
        auto r = scalar<bool>(file, b["rigid"], "true or false");
        if (!r) return r.error();
        part.rigid = *r;
      }
      if (b["parts"]) {
        if (!b["parts"].IsSequence())
          return yaml_error(file, b["parts"], "parts: expected a list of mesh part names");
        for (const auto& p : b["parts"]) {
          if (model.mesh.part_index(p.Scalar()) < 0)
            return yaml_error(file, p,
                              fmt::format("body {}: the mesh has no part '{}'", part.name, p.Scalar()));
          part.parts.push_back(p.Scalar());
        }
        part.vertices = model.part_vertices(part.parts);
      }
      if (b["vertices"]) {
        auto v = vertex_list(file, b["vertices"], nv);
        if (!v) return v.error();
        part.vertices = std::move(*v);
      }
      if (part.vertices.empty())
        return yaml_error(file, b, fmt::format("body {}: give its parts or its vertices", part.name));
      if (!b["pivot"])
        return yaml_error(file, b, fmt::format("body {}: its pivot [x, y, z] is missing", part.name));
      auto pivot = vec3(file, b["pivot"]);
      if (!pivot) return pivot.error();
      // The pivot is given in the mesh file's frame, like the mesh.
      auto R = model.orientation.rotation();
      part.pivot = *R * *pivot;
      model.rigid_parts.push_back(std::move(part));
    }
  }

  if (const YAML::Node faps = root["faps"]) {
    if (!faps.IsMap()) return yaml_error(file, faps, "faps: expected a map of FAP number to its fields");
    for (const auto& kv : faps) {
      auto n = scalar<int>(file, kv.first, "a FAP number 3..68");
      if (!n) return n.error();
      if (*n < kFirstLowLevelFap || *n > kFapCount)
        return yaml_error(file, kv.first, fmt::format("FAP {}: expected a FAP number 3..68", *n));
      const YAML::Node& f = kv.second;
      FapSemantics& s = model.fap[static_cast<std::size_t>(*n)];
      if (!f.IsMap()) return yaml_error(file, f, fmt::format("FAP {}: expected a map", *n));
      if (f["name"] && f["name"].Scalar() != fap_info(*n).name)
        return yaml_error(file, f["name"],
                          fmt::format("FAP {} is {}, not '{}'", *n, fap_info(*n).name, f["name"].Scalar()));
      s.defined = true;
      if (f["movement"]) s.movement = f["movement"].Scalar();
      if (f["weighting"]) s.weighting = f["weighting"].Scalar();
      if (f["domain"]) {
        auto d = vertex_list(file, f["domain"], nv);
        if (!d) return d.error();
        s.domain = std::move(*d);
      }
      if (f["bounds"]) {
        auto d = vertex_list(file, f["bounds"], nv);
        if (!d) return d.error();
        s.bounds = std::move(*d);
      }
      if (f["carries"]) {
        if (!f["carries"].IsSequence())
          return yaml_error(file, f["carries"], "carries: expected a list of body names");
        for (const auto& c : f["carries"]) s.carries.push_back(c.Scalar());
      }
      if (f["params"]) {
        if (!f["params"].IsMap())
          return yaml_error(file, f["params"], "params: expected a map of name to number");
        for (const auto& p : f["params"]) {
          auto v = scalar<double>(file, p.second, "a number");
          if (!v) return v.error();
          s.params[p.first.Scalar()] = *v;
        }
      }
    }
  }
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n)
    for (const auto& c : model.fap[static_cast<std::size_t>(n)].carries)
      if (!model.rigid_part(c))
        return make_error(ErrorCode::invalid_model,
                          fmt::format("{}: FAP {} carries body '{}', which is not defined under bodies",
                                      file.string(), n, c));
  return model;
}

Expected<void> save_model(const FaceModel& model, const std::filesystem::path& file,
                          const std::filesystem::path& mesh_file) {
  YAML::Emitter out;
  out << YAML::Comment("FAE model semantics (docs/formats/semantics.md)");
  out << YAML::BeginMap;
  out << YAML::Key << "fae_semantics" << YAML::Value << kFormatVersion;
  if (!model.name.empty()) out << YAML::Key << "name" << YAML::Value << model.name;
  const bool write_mesh_too = !mesh_file.empty();
  const std::filesystem::path mesh_name = write_mesh_too
                                              ? std::filesystem::path(mesh_file).lexically_relative(
                                                    file.parent_path().empty() ? "." : file.parent_path())
                                              : model.mesh_file;
  out << YAML::Key << "mesh" << YAML::Value << mesh_name.string();
  const Orientation o = write_mesh_too ? Orientation{} : model.orientation;
  out << YAML::Key << "orientation" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "up"
      << YAML::Value << o.up << YAML::Key << "front" << YAML::Value << o.front << YAML::EndMap;
  if (model.mesh.uv_wraps_u) out << YAML::Key << "uv_wraps_u" << YAML::Value << true;
  auto R = o.rotation();
  if (!R) return R.error();
  const Eigen::Matrix3d back = R->transpose();  // standard frame -> file frame

  out << YAML::Key << "feature_points" << YAML::Value << YAML::BeginMap;
  for (const FeaturePointInfo& fp : feature_points()) {
    const int v = model.vertex_of(fp.id);
    if (v >= 0) out << YAML::Key << fp.id.str() << YAML::Value << v;
  }
  out << YAML::EndMap;
  if (std::any_of(feature_points().begin(), feature_points().end(),
                  [&](const FeaturePointInfo& fp) { return model.estimated(fp.id); })) {
    // Estimated from the others (fae semantics), with their uncertainty in model units.
    out << YAML::Key << "estimated_feature_points" << YAML::Value << YAML::BeginMap;
    for (const FeaturePointInfo& fp : feature_points())
      if (model.estimated(fp.id))
        out << YAML::Key << fp.id.str() << YAML::Value
            << model.feature_uncertainty[static_cast<std::size_t>(feature_point_slot(fp.id))];
    out << YAML::EndMap;
  }

  out << YAML::Key << "bodies" << YAML::Value << YAML::BeginMap;
  for (const RigidPart& b : model.rigid_parts) {
    out << YAML::Key << b.name << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "rigid" << YAML::Value << b.rigid;
    if (!b.parts.empty())
      out << YAML::Key << "parts" << YAML::Value << YAML::Flow << b.parts;
    else
      out << YAML::Key << "vertices" << YAML::Value << format_vertex_ranges(b.vertices);
    const Eigen::Vector3d p = back * b.pivot;
    out << YAML::Key << "pivot" << YAML::Value << YAML::Flow << std::vector<double>{p.x(), p.y(), p.z()};
    out << YAML::EndMap;
  }
  out << YAML::EndMap;

  out << YAML::Key << "faps" << YAML::Value << YAML::BeginMap;
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    const FapSemantics& s = model.fap[static_cast<std::size_t>(n)];
    if (!s.defined) continue;
    out << YAML::Key << n << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << fap_info(n).name;
    if (!s.movement.empty()) out << YAML::Key << "movement" << YAML::Value << s.movement;
    if (!s.weighting.empty()) out << YAML::Key << "weighting" << YAML::Value << s.weighting;
    out << YAML::Key << "domain" << YAML::Value << format_vertex_ranges(s.domain);
    out << YAML::Key << "bounds" << YAML::Value << YAML::Flow << s.bounds;
    if (!s.carries.empty()) out << YAML::Key << "carries" << YAML::Value << YAML::Flow << s.carries;
    if (!s.params.empty()) {
      out << YAML::Key << "params" << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (const auto& [k, v] : s.params) out << YAML::Key << k << YAML::Value << v;
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::EndMap;

  if (write_mesh_too)
    if (auto r = write_mesh(model.mesh, mesh_file); !r) return r;
  std::ofstream f(file);
  if (!f) return make_error(ErrorCode::io, file.string() + ": cannot open for writing");
  f << out.c_str() << "\n";
  if (!f) return make_error(ErrorCode::io, file.string() + ": write failed");
  return {};
}

Expected<FeaturePointReading> read_feature_points(FaceModel& model, const std::filesystem::path& file,
                                                  Diagnostics& diag, bool strict) {
  if (is_xface_fdp(file)) {
    FeaturePointReading reading;
    if (auto r = read_xface_points(model, file, diag, strict, reading); !r) return r.error();
    return reading;
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    return make_error(ErrorCode::io, file.string() + ": cannot open for reading");
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::parse, fmt::format("{}:{}: {}", file.string(), e.mark.line + 1, e.msg));
  }
  if (!root.IsMap()) return yaml_error(file, root, "expected a map of feature points");
  if (auto r = read_orientation(model, file, root["orientation"]); !r) return r.error();
  const YAML::Node fps = root["feature_points"] ? root["feature_points"] : root;
  FeaturePointReading reading;
  if (auto r = read_feature_map(model, file, fps, true, diag, strict, &reading); !r) return r.error();
  if (auto r = apply_orientation(model, file); !r) return r.error();
  return reading;
}

}  // namespace fae
