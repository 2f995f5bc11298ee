#pragma once
// Facial Definition Parameters for calibration (docs/calibration.md): the feature points of a
// particular face (any subset of the 84, by MPEG-4 name "2.1"), and optionally a texture image
// with the texture coordinates of feature points and the projection that maps the model onto
// it. Positions are in the decoder model's frame and units (y up, z toward the viewer, x toward
// the face's own left); texture coordinates are normalised, u to the right, v up (v = 0 is the
// image's bottom row), as in Mesh::UV.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fae/core/error.hpp"
#include "fae/core/feature_point.hpp"
#include "fae/model/face_model.hpp"
#include "fae/model/xface_fdp.hpp"

namespace fae {

// How the model is laid onto the texture before the warp: cylindrical about the vertical axis
// (u from atan2(x, z)), or planar (u from x, v from y; MPEG-4's useOrthoTexture).
enum class TextureProjection { cylindrical, planar };
const char* to_string(TextureProjection projection);
std::optional<TextureProjection> parse_texture_projection(std::string_view name);

struct FdpPoint {
  FeaturePointId id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int line = 0;  // 1-based line in the file it was read from; 0 when made in code
};

struct FdpTexturePoint {
  FeaturePointId id;
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  int line = 0;
};

struct Fdp {
  std::string name;               // free text ("broad"); may be empty
  std::string source;             // where it came from, for messages ("target.yaml", "builtin target broad")
  std::vector<FdpPoint> points;   // file order, each feature point at most once
  std::filesystem::path texture;  // the image as the file names it (relative to the file); may be empty
  std::filesystem::path directory;  // the file's directory: texture paths are relative to it
  TextureProjection projection = TextureProjection::cylindrical;
  std::vector<FdpTexturePoint> texture_coordinates;  // file order, each feature point at most once

  bool has_texture() const { return !texture_coordinates.empty(); }
  // The texture image's path to open (directory / texture), empty when there is none.
  std::filesystem::path texture_path() const;
  const FdpPoint* point(FeaturePointId id) const;
};

// Reads an FDP file. Errors name the file and line and what was expected: not YAML, an unknown
// key, an unknown feature point name, a position that is not three finite numbers (NaN,
// infinity), a feature point given twice, texture coordinates that are not two finite numbers,
// an unknown projection.
Expected<Fdp> read_fdp(const std::filesystem::path& file);
// The same from text; `source` names it in messages and `directory` resolves the texture.
Expected<Fdp> parse_fdp(std::string_view text, const std::string& source,
                        const std::filesystem::path& directory = {});

// The file form (shortest round-trip decimals: reading it back gives the same doubles).
std::string format_fdp(const Fdp& fdp);
Expected<void> write_fdp(const Fdp& fdp, const std::filesystem::path& file);

// The FDP of an Xface .fdp file (fae/model/xface_fdp.hpp) and the head's mesh it indexes (in the
// mesh file's frame, as read): each point at its vertex's position. Points sharing a vertex with
// another (placeholders) are left out, each with a line in `left_out`. Errors: an index past the
// mesh (naming the file, line and index), no point left.
Expected<Fdp> fdp_from_xface(const XfaceFdp& xface, const Mesh& mesh,
                             std::vector<std::string>* left_out = nullptr);

// The FDP of an annotated model: every feature point it has, at its vertex; no texture.
Fdp extract_fdp(const FaceModel& model);

}  // namespace fae
