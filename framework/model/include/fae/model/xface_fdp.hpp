#pragma once
// Xface's `.fdp` files (XML; docs/formats/xface-fdp.md): the feature points of a head made for
// Xface, each a vertex of its mesh, with the vertices of its region of influence. FAE reads them
// as feature points for `fae semantics` and, with the head's mesh, as an FDP for `fae calibrate`.
// Vertex indices are 0-based into the whole mesh's vertex list (FAE's readers keep the file's
// order); an index past the mesh is an error naming it.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fae/core/error.hpp"
#include "fae/core/feature_point.hpp"

namespace fae {

struct XfaceInfluence {
  int fap = 0;       // 1-based FAP number (the file's fap attribute is 0-based)
  std::string type;  // "RaisedCosInfluenceWaveY", ...
  double weight = 0;
};

struct XfacePoint {
  FeaturePointId id;
  int vertex = -1;           // the file's index
  std::string affects;       // the submesh the point is on, as the file names it
  std::vector<int> indices;  // the region of influence, as given
  std::vector<XfaceInfluence> influences;
  int line = 0;  // 1-based line of its <fdp> element
};

struct XfaceFdp {
  std::string source;               // the file, for messages
  std::filesystem::path directory;  // the file's directory: the mesh path is relative to it
  std::string version;              // <file version="..">
  std::filesystem::path mesh;       // the neutral ("Rest") entity's mesh file; may be empty
  std::vector<XfacePoint> points;   // file order; each feature point at most once
};

// Reads an Xface .fdp file. Errors name the file and line: not XML, no <xfdp> root, an <fdp> without
// a name or index, a name that is not an MPEG-4 feature point, an index that is not a non-negative
// integer, a feature point given twice, an influence whose fap is not 0 .. 67 or whose weight is
// not a finite number.
Expected<XfaceFdp> read_xface_fdp(const std::filesystem::path& file);
Expected<XfaceFdp> parse_xface_fdp(std::string_view text, const std::string& source,
                                   const std::filesystem::path& directory = {});

// Every point's index against a mesh of `vertex_count` vertices: an index past it is an error
// naming the file, the line, the point and the index.
Expected<void> check_xface_indices(const XfaceFdp& fdp, long long vertex_count);

// The file form (for tests and seeds): <xfdp> with <head><file version>, the Rest entity's mesh,
// and one <fdp> per point with its indices and influences (fap written 0-based).
std::string format_xface_fdp(const XfaceFdp& fdp);

// Whether a path names an Xface file (extension .fdp, any case).
bool is_xface_fdp(const std::filesystem::path& file);

}  // namespace fae
