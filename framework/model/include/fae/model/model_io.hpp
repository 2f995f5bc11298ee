#pragma once
// Face models on disk: a semantics file (YAML, docs/formats/semantics.md) beside the mesh it
// names. Loading reads the mesh, turns it into the standard frame by the file's orientation,
// and checks every vertex and feature point the semantics refer to.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fae/core/diagnostics.hpp"
#include "fae/model/face_model.hpp"

namespace fae {

Expected<FaceModel> load_model(const std::filesystem::path& semantics_file, Diagnostics& diagnostics);

// Writes the semantics file; when `mesh_file` is given the mesh is written there too (in the
// standard frame, and the semantics then name it with orientation +y/+z), else the semantics
// name model.mesh_file with model.orientation.
Expected<void> save_model(const FaceModel& model, const std::filesystem::path& semantics_file,
                          const std::filesystem::path& mesh_file = {});

// Feature points given alone (for `fae semantics`): a YAML map "2.1: 1234" (a vertex) or
// "2.1: [x, y, z]" (a position; the nearest vertex is taken and reported), optionally with
// `orientation: {up: +z, front: -y}`. Fills model.feature_vertex and model.orientation; the
// model's mesh must already be loaded in the file's frame (it is rotated here).
// Placeholders are read tolerantly: points that share one vertex (several groups on vertex 0,
// 9.4 .. 9.15 on one vertex, pupils on the lid points) are each warned about with the file, line
// and point, and set aside (left out, to be estimated like a missing one); with `strict` the first
// such pair is an error, as is every other problem in any case.
struct SetAsideFeaturePoint {
  FeaturePointId id;
  int vertex = -1;  // the vertex the file gave
  int line = 0;     // 1-based line in the file; 0 when not from a file
  std::string reason;
};
struct FeaturePointReading {
  std::vector<FeaturePointId> given;  // kept, in file order
  std::vector<SetAsideFeaturePoint> set_aside;
};
Expected<FeaturePointReading> read_feature_points(FaceModel& model, const std::filesystem::path& file,
                                                  Diagnostics& diagnostics, bool strict = false);

// "0-3 7 9-10": sorted vertex lists written compactly, and read back.
std::string format_vertex_ranges(const std::vector<int>& vertices);
Expected<std::vector<int>> parse_vertex_ranges(std::string_view text);

}  // namespace fae
