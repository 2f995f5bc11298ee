// The rig as a glTF 2.0 file (docs/rig.md, docs/formats/outputs.md): the neutral mesh (one
// primitive per part) with one sparse morph target per RigTarget, a skin over the joint nodes, and
// optionally one animation: the morph weights and the joints' rotations at every frame (LINEAR).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fae/rig/rig.hpp"
#include "fae/sinks/gltf_builder.hpp"
#include "fae/sinks/human_bytes.hpp"

namespace fae {

using gltf::Json;

Expected<std::string> write_rig(const Rig& rig, const Mesh& neutral, const RigFileOptions& options,
                                const RigAnimation* animation) {
  const std::string where = options.file.string();
  try {
    if (options.file.filename().empty())
      return make_error(ErrorCode::invalid_argument, "rig: expected a file name");
    if (rig.skin_joints.size() != static_cast<std::size_t>(neutral.vertex_count()))
      return make_error(ErrorCode::invalid_argument,
                        fmt::format("{}: the rig is for {} vertices, the mesh has {}", where,
                                    rig.skin_joints.size(), neutral.vertex_count()));
    if (animation) {
      if (animation->times.size() != animation->values.size())
        return make_error(ErrorCode::invalid_argument,
                          fmt::format("{}: {} frame times for {} frames", where, animation->times.size(),
                                      animation->values.size()));
      for (std::size_t i = 0; i < animation->times.size(); ++i)
        if (!std::isfinite(animation->times[i]) || animation->times[i] < 0 ||
            (i && !(animation->times[i] > animation->times[i - 1])))
          return make_error(
              ErrorCode::invalid_argument,
              fmt::format("{}: frame {}: time {} s, expected a time >= 0 after the previous frame's "
                          "(glTF animation times must increase)",
                          where, i, animation->times[i]));
    }
    std::vector<std::uint8_t> bin;
    gltf::Builder b(
        [&bin](const void* data, std::size_t bytes) {
          const auto* p = static_cast<const std::uint8_t*>(data);
          bin.insert(bin.end(), p, p + bytes);
        },
        "FAE fae_rig");
    const gltf::NeutralMesh mesh = gltf::make_neutral_mesh(neutral, options.part_colours);
    const std::size_t nv = mesh.vertex_count();
    Json primitives = b.add_neutral(mesh);

    // The skin, when anything turns.
    const bool skinned = rig.joints.size() > 1;
    if (skinned) {
      std::vector<std::uint16_t> joints(4 * nv);
      std::vector<float> weights(4 * nv);
      for (std::size_t v = 0; v < nv; ++v)
        for (std::size_t k = 0; k < 4; ++k) {
          joints[4 * v + k] = rig.skin_joints[mesh.source(v)][k];
          weights[4 * v + k] = rig.skin_weights[mesh.source(v)][k];
        }
      const int ja = b.accessor({{"bufferView", b.view(joints.data(), joints.size() * 2, gltf::kArrayBuffer)},
                                 {"componentType", gltf::kUnsignedShort},
                                 {"count", nv},
                                 {"type", "VEC4"}});
      const int wa = b.floats(weights, "VEC4", false, gltf::kArrayBuffer);
      for (auto& p : primitives) {
        p["attributes"]["JOINTS_0"] = ja;
        p["attributes"]["WEIGHTS_0"] = wa;
      }
    }

    // The morph targets, the rig's then the stream's: sparse over the glTF vertices that show a
    // moved mesh vertex.
    const RigStreamTargets* own =
        animation && !animation->times.empty() ? &animation->stream_targets : nullptr;
    if (own && own->weights.size() != own->targets.size() * animation->times.size())
      return make_error(ErrorCode::invalid_argument,
                        fmt::format("{}: {} stream target weights for {} targets and {} frames", where,
                                    own->weights.size(), own->targets.size(), animation->times.size()));
    std::vector<const RigTarget*> all;
    for (const RigTarget& t : rig.targets) all.push_back(&t);
    if (own)
      for (const RigTarget& t : own->targets) all.push_back(&t);
    Json targets = Json::array(), names = Json::array(), described = Json::array();
    for (const RigTarget* target : all) {
      const RigTarget& t = *target;
      std::vector<std::pair<std::uint32_t, std::size_t>> at;  // glTF vertex, index in t.vertices
      for (std::size_t i = 0; i < t.vertices.size(); ++i)
        for (std::uint32_t c : mesh.copies_of(t.vertices[i])) at.emplace_back(c, i);
      std::sort(at.begin(), at.end());
      std::vector<std::uint32_t> index;
      std::vector<float> value;
      for (const auto& [v, i] : at) {
        index.push_back(v);
        value.insert(value.end(), t.delta.begin() + std::ptrdiff_t(3 * i),
                     t.delta.begin() + std::ptrdiff_t(3 * i + 3));
      }
      std::array<float, 3> lo{0, 0, 0}, hi{0, 0, 0};  // the unmoved vertices' zeros count
      for (std::size_t i = 0; i < value.size(); ++i) {
        lo[i % 3] = std::min(lo[i % 3], value[i]);
        hi[i % 3] = std::max(hi[i % 3], value[i]);
      }
      const int iv = b.view(index.data(), index.size() * 4);
      const int vv = b.view(value.data(), value.size() * 4);
      const int a = b.accessor({{"componentType", gltf::kFloat},
                                {"count", nv},
                                {"type", "VEC3"},
                                {"min", lo},
                                {"max", hi},
                                {"name", t.name},
                                {"sparse",
                                 {{"count", index.size()},
                                  {"indices", {{"bufferView", iv}, {"componentType", gltf::kUnsignedInt}}},
                                  {"values", {{"bufferView", vv}}}}}});
      targets.push_back({{"POSITION", a}});
      names.push_back(t.name);
      Json d = {{"fap", t.fap}, {"from", t.from}, {"to", t.to}};
      if (t.fap == 0) d = {{"stream", "contact"}};  // weighted by the animation alone
      if (t.open_below) d["open_below"] = true;
      if (t.open_above) d["open_above"] = true;
      described.push_back(std::move(d));
    }
    Json m = {{"name", options.name}, {"primitives", primitives}};
    if (!all.empty()) {
      for (auto& p : m["primitives"]) p["targets"] = targets;
      m["weights"] = std::vector<float>(all.size(), 0.0f);
      m["extras"] = {{"targetNames", names}, {"fae_targets", described}};
    }
    b.doc["meshes"] = Json::array({m});

    // Nodes: the mesh, then the joints (the root first).
    Json nodes = Json::array();
    Json mesh_node = {{"name", options.name}, {"mesh", 0}};
    if (skinned) mesh_node["skin"] = 0;
    nodes.push_back(mesh_node);
    const int first_joint = 1;
    std::vector<Json> joint_nodes;
    for (std::size_t j = 0; j < rig.joints.size() && skinned; ++j) {
      const RigJoint& J = rig.joints[j];
      const Eigen::Vector3f parent =
          J.parent >= 0 ? rig.joints[std::size_t(J.parent)].pivot : Eigen::Vector3f::Zero();
      const Eigen::Vector3f t = J.pivot - parent;
      Json n = {{"name", J.name}};
      if (t != Eigen::Vector3f::Zero()) n["translation"] = {t.x(), t.y(), t.z()};
      if (!J.turns.empty()) {
        Json turns = Json::array();
        for (const auto& tr : J.turns)
          turns.push_back({{"fap", tr.fap},
                           {"axis", {tr.axis.x(), tr.axis.y(), tr.axis.z()}},
                           {"borders", tr.borders},
                           {"angles", tr.angles}});
        n["extras"] = {{"fae_turns", turns}};
      }
      joint_nodes.push_back(std::move(n));
    }
    for (std::size_t j = 0; j < joint_nodes.size(); ++j) {
      Json children = Json::array();
      for (std::size_t c = 0; c < rig.joints.size(); ++c)
        if (rig.joints[c].parent == static_cast<int>(j)) children.push_back(first_joint + int(c));
      if (!children.empty()) joint_nodes[j]["children"] = children;
      nodes.push_back(joint_nodes[j]);
    }
    b.doc["nodes"] = nodes;
    Json scene_nodes = Json::array({0});
    if (skinned) {
      scene_nodes.push_back(first_joint);
      std::vector<float> inverse_bind;
      for (const RigJoint& J : rig.joints) {
        const float mtx[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -J.pivot.x(), -J.pivot.y(), -J.pivot.z(),
                               1};
        inverse_bind.insert(inverse_bind.end(), mtx, mtx + 16);
      }
      Json joints = Json::array();
      for (std::size_t j = 0; j < rig.joints.size(); ++j) joints.push_back(first_joint + int(j));
      b.doc["skins"] = Json::array({{{"name", options.name},
                                     {"joints", joints},
                                     {"skeleton", first_joint},
                                     {"inverseBindMatrices", b.floats(inverse_bind, "MAT4", false)}}});
    }
    b.doc["scene"] = 0;
    b.doc["scenes"] = Json::array({{{"name", options.name}, {"nodes", scene_nodes}}});
    b.doc["asset"]["extras"] = {
        {"fae_rig",
         "A morph target's weight is the part of its FAP's value (FAP units) inside [from, to] "
         "(mesh extras fae_targets); a joint turns by its FAPs' angle laws (node extras fae_turns). "
         "docs/rig.md"},
        {"fapu_base_distances",
         {{"IRISD0", rig.fapu.irisd0},
          {"ES0", rig.fapu.es0},
          {"ENS0", rig.fapu.ens0},
          {"MNS0", rig.fapu.mns0},
          {"MW0", rig.fapu.mw0}}}};

    // The animation.
    std::size_t frames = 0;
    if (animation && !animation->times.empty()) {
      frames = animation->times.size();
      const std::size_t R = rig.targets.size(), S = own->targets.size(), T = R + S, J = rig.joints.size();
      std::vector<float> weights(frames * T), w(R);
      std::vector<std::vector<float>> turns(J);
      std::vector<Eigen::Quaternionf> q(J);
      for (std::size_t f = 0; f < frames; ++f) {
        rig.pose(animation->values[f], w, q);
        std::copy(w.begin(), w.end(), weights.begin() + std::ptrdiff_t(f * T));
        std::copy_n(own->weights.begin() + std::ptrdiff_t(f * S), S,
                    weights.begin() + std::ptrdiff_t(f * T + R));
        for (std::size_t j = 0; j < J; ++j)
          turns[j].insert(turns[j].end(), {q[j].x(), q[j].y(), q[j].z(), q[j].w()});
      }
      const int input = b.floats(animation->times, "SCALAR", true);
      Json channels = Json::array(), samplers = Json::array();
      if (T > 0) {
        samplers.push_back(
            {{"input", input}, {"output", b.floats(weights, "SCALAR", false)}, {"interpolation", "LINEAR"}});
        channels.push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}});
      }
      for (std::size_t j = 0; j < J && skinned; ++j) {
        if (rig.joints[j].turns.empty()) continue;
        samplers.push_back(
            {{"input", input}, {"output", b.floats(turns[j], "VEC4", false)}, {"interpolation", "LINEAR"}});
        channels.push_back({{"sampler", samplers.size() - 1},
                            {"target", {{"node", first_joint + int(j)}, {"path", "rotation"}}}});
      }
      if (!channels.empty())
        b.doc["animations"] =
            Json::array({{{"name", animation->name.empty() ? std::string("stream") : animation->name},
                          {"channels", channels},
                          {"samplers", samplers}}});
    }

    if (const auto dir = options.file.parent_path(); !dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec)
        return make_error(ErrorCode::io, fmt::format("{}: cannot create directory {}: {}", where,
                                                     dir.string(), ec.message()));
    }
    b.text();  // pads the buffer to 4 bytes
    if (auto ok = gltf::write_file(options.file, b, bin); !ok) return ok.error();
    std::error_code ec;
    std::uintmax_t bytes = std::filesystem::file_size(options.file, ec);
    if (!gltf::is_glb(options.file)) bytes += bin.size();
    std::size_t faps = 0;
    for (std::size_t t = 0; t < rig.targets.size(); ++t)
      faps += t == 0 || rig.targets[t].fap != rig.targets[t - 1].fap;
    const std::size_t contact = own ? own->targets.size() : 0;
    return fmt::format("{}: glTF 2.0 rig, {} vertices, {} morph targets for {} FAPs, {} joints{}{}, {}",
                       where, nv, rig.targets.size(), faps, skinned ? rig.joints.size() : 0,
                       frames ? fmt::format(", an animation of {} frames", frames) : std::string(),
                       contact ? fmt::format(" and {} contact targets of its own (within {:.2g} units)",
                                             contact, own->largest_error)
                               : std::string(),
                       human_bytes(bytes));
  } catch (const std::exception& e) {
    return make_error(ErrorCode::internal, fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace fae
