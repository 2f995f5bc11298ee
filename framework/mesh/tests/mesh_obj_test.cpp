// OBJ reading: every feature of the format FAE reads (one test each), every kind of
// malformed input (its message checked), and the part rule.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "fae/mesh/mesh_geometry.hpp"
#include "fae/mesh/mesh_io.hpp"
#include "mesh_test_util.hpp"
#include "testing.hpp"

namespace fae {
namespace {

using testing::has;
using testing::warned;

Expected<Mesh> obj(const std::string& text, Diagnostics& d) { return parse_obj(text, "t.obj", d); }

Mesh obj_ok(const std::string& text, Diagnostics& d) {
  auto m = obj(text, d);
  EXPECT_TRUE(m) << m.error().message;
  return m ? *m : Mesh{};
}

std::string obj_error(const std::string& text) {
  Diagnostics d;
  auto m = obj(text, d);
  EXPECT_FALSE(m) << "expected an error for:\n" << text;
  return m ? std::string() : m.error().message;
}

const char* kSquare =
    "v 0 0 0\n"
    "v 1 0 0\n"
    "v 1 1 0\n"
    "v 0 1 0\n";

TEST(ObjRead, TrianglesKeepFileIndicesZeroBased) {
  Diagnostics d;
  Mesh m = obj_ok(std::string(kSquare) + "f 1 2 3\nf 1 3 4\n", d);
  ASSERT_EQ(m.V.rows(), 4);
  ASSERT_EQ(m.F.rows(), 2);
  EXPECT_EQ(m.V.row(2), Eigen::RowVector3d(1, 1, 0));
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_FALSE(m.has_uv());
  EXPECT_FALSE(m.has_normals());
  EXPECT_TRUE(d.empty());
}

TEST(ObjRead, VertexWeightAndColoursAreIgnored) {
  Diagnostics d;
  Mesh m = obj_ok("v 1 2 3 1.0\nv 4 5 6 0.5 0.25 1\nv 7 8 9 0.5 0.5 0.5 1\nf 1 2 3\n", d);
  EXPECT_EQ(m.V.row(0), Eigen::RowVector3d(1, 2, 3));
  EXPECT_EQ(m.V.row(1), Eigen::RowVector3d(4, 5, 6));
  EXPECT_EQ(m.V.row(2), Eigen::RowVector3d(7, 8, 9));
}

TEST(ObjRead, EveryCornerForm) {
  Diagnostics d;
  Mesh m = obj_ok(std::string(kSquare) +
                      "vt 0.1 0.2\nvt 0.3\nvt 0.5 0.6 0.7\nvt 0.8 0.9\n"
                      "vn 0 0 1\nvn 0 1 0\n"
                      "f 1/1/1 2/2/1 3/3/2\n"
                      "f 1 3 4/4\n"
                      "f 4//2 1//1 3//2\n",
                  d);
  ASSERT_TRUE(m.has_uv());
  ASSERT_TRUE(m.has_normals());
  EXPECT_EQ(m.UV.row(0), Eigen::RowVector2d(0.1, 0.2));
  EXPECT_EQ(m.UV.row(1), Eigen::RowVector2d(0.3, 0.0));  // v defaults to 0
  EXPECT_EQ(m.UV.row(2), Eigen::RowVector2d(0.5, 0.6));  // w ignored
  EXPECT_EQ(m.UV.row(3), Eigen::RowVector2d(0.8, 0.9));
  EXPECT_EQ(m.N.row(0), Eigen::RowVector3d(0, 0, 1));
  EXPECT_EQ(m.N.row(2), Eigen::RowVector3d(0, 1, 0));
  EXPECT_EQ(m.N.row(3), Eigen::RowVector3d(0, 1, 0));
  EXPECT_EQ(m.F.rows(), 3);
}

TEST(ObjRead, NegativeIndicesCountBackFromTheLineTheyAreOn) {
  Diagnostics d;
  Mesh m = obj_ok(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "f -3 -2 -1\n"
      "v 5 5 5\n"
      "vt 0.5 0.5\n"
      "f -1/-1 -2/-1 -3/-1\n",
      d);
  ASSERT_EQ(m.F.rows(), 2);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(3, 2, 1));
  EXPECT_EQ(m.UV.row(3), Eigen::RowVector2d(0.5, 0.5));
}

TEST(ObjRead, ForwardIndicesAreAcceptedOnceTheFileIsRead) {
  Diagnostics d;
  Mesh m = obj_ok("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", d);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
}

TEST(ObjRead, ConvexPolygonIsFannedKeepingItsWinding) {
  Diagnostics d;
  Mesh m = obj_ok("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 2 2 0\nv 0 2 0\nf 1 2 3 4 5\n", d);
  ASSERT_EQ(m.F.rows(), 3);
  const MatrixX3d n = face_normals(m);
  for (Eigen::Index f = 0; f < 3; ++f) {
    EXPECT_EQ(m.F(f, 0), 0) << "fan from the first corner";
    EXPECT_NEAR(n(f, 2), 1.0, 1e-12);
  }
  EXPECT_NEAR(face_areas(m).sum(), 5.0, 1e-12);
}

// A convex quad is split along its shorter diagonal, whichever corner the file lists first, so a
// mirrored quad (x -> -x, corners reversed to keep the winding) is split along the mirrored
// diagonal; a square (a tie) is split from its first corner.
TEST(ObjRead, ConvexQuadIsSplitAlongItsShorterDiagonal) {
  auto diagonal = [](const Mesh& m) {  // the edge both triangles share, as sorted vertex indices
    std::array<int, 3> a{m.F(0, 0), m.F(0, 1), m.F(0, 2)}, b{m.F(1, 0), m.F(1, 1), m.F(1, 2)};
    std::vector<int> common;
    for (int x : a)
      if (std::find(b.begin(), b.end(), x) != b.end()) common.push_back(x);
    std::sort(common.begin(), common.end());
    return common;
  };
  Diagnostics d;
  // A kite whose diagonal 2-4 (0-based 1-3) is the shorter: 2 against 4.
  const std::string kite = "v 0 0 0\nv 2 -1 0\nv 4 0 0\nv 2 1 0\n";
  for (const char* face : {"f 1 2 3 4\n", "f 2 3 4 1\n", "f 3 4 1 2\n", "f 4 1 2 3\n"}) {
    const Mesh m = obj_ok(kite + face, d);
    ASSERT_EQ(m.F.rows(), 2) << face;
    EXPECT_EQ(diagonal(m), (std::vector<int>{1, 3})) << face;
    const MatrixX3d n = face_normals(m);
    EXPECT_NEAR(n(0, 2), 1.0, 1e-12) << face << " keeps the winding";
    EXPECT_NEAR(n(1, 2), 1.0, 1e-12) << face;
    EXPECT_NEAR(face_areas(m).sum(), 4.0, 1e-12) << face;
  }
  // Its mirror image, corners reversed: the mirrored (again the shorter) diagonal.
  const Mesh mirrored = obj_ok("v 0 0 0\nv -2 -1 0\nv -4 0 0\nv -2 1 0\nf 4 3 2 1\n", d);
  EXPECT_EQ(diagonal(mirrored), (std::vector<int>{1, 3}));
  EXPECT_NEAR(face_normals(mirrored)(0, 2), 1.0, 1e-12);
  // A tie: from the first corner.
  const Mesh square = obj_ok(std::string(kSquare) + "f 2 3 4 1\n", d);
  EXPECT_EQ(diagonal(square), (std::vector<int>{1, 3}));
}

// A U shape: fanning from its first corner would cover the notch with a flipped triangle.
std::vector<Eigen::Vector3d> u_shape() {
  return {{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {2, 3, 0}, {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}};
}

void expect_tiles_u_shape(const Mesh& m, const Eigen::Vector3d& normal, const Eigen::Matrix3d& to_plane) {
  ASSERT_EQ(m.F.rows(), 6) << "n - 2 triangles";
  const MatrixX3d n = face_normals(m);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    EXPECT_NEAR(n.row(f).dot(normal), 1.0, 1e-9) << "face " << f << " keeps the polygon's winding";
    // The centroid, back in the U's own plane, is inside the U (not in the notch).
    const Eigen::Vector3d c =
        to_plane * ((m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3.0);
    const bool in_notch = c.x() > 1 && c.x() < 2 && c.y() > 1;
    EXPECT_FALSE(in_notch) << "face " << f << " covers the notch";
  }
  EXPECT_NEAR(face_areas(m).sum(), 7.0, 1e-9);
}

TEST(ObjRead, ConcavePolygonIsEarClipped) {
  std::string text;
  for (const auto& p : u_shape()) text += fmt::format("v {} {} {}\n", p.x(), p.y(), p.z());
  text += "f 1 2 3 4 5 6 7 8\n";
  Diagnostics d;
  Mesh m = obj_ok(text, d);
  expect_tiles_u_shape(m, Eigen::Vector3d::UnitZ(), Eigen::Matrix3d::Identity());
  EXPECT_TRUE(d.empty());
}

TEST(ObjRead, ConcavePolygonInATiltedPlaneIsClippedInThatPlane) {
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  std::string text;
  for (const auto& p : u_shape()) {
    const Eigen::Vector3d q = r * p + Eigen::Vector3d(5, -2, 1);
    text += fmt::format("v {} {} {}\n", q.x(), q.y(), q.z());
  }
  text += "f 1 2 3 4 5 6 7 8\n";
  Diagnostics d;
  Mesh m = obj_ok(text, d);
  Mesh back = m;  // positions in the U's plane, for the notch test
  for (Eigen::Index v = 0; v < back.V.rows(); ++v)
    back.V.row(v) = (r.transpose() * (m.V.row(v).transpose() - Eigen::Vector3d(5, -2, 1))).transpose();
  expect_tiles_u_shape(back, Eigen::Vector3d::UnitZ(), Eigen::Matrix3d::Identity());
}

TEST(ObjRead, GroupWinsThenObjectThenMaterialThenDefault) {
  Diagnostics d;
  Mesh m = obj_ok(std::string(kSquare) +
                      "f 1 2 3\n"               // before any naming statement: "default"
                      "usemtl skin\nf 1 2 3\n"  // material
                      "o Head\nf 1 2 3\n"       // object beats material
                      "g lips\nf 1 2 3\n"       // group beats both
                      "usemtl red\nf 1 2 3\n"   // still the group
                      "g\nf 1 2 3\n"            // no group: the object again
                      "o Eye\nusemtl white\ng eye left\nf 1 2 3\n"
                      "g lips\nf 1 3 4\n",  // a name met again is the same part
                  d);
  ASSERT_EQ(m.F.rows(), 8);
  EXPECT_EQ(m.part_names, (std::vector<std::string>{"default", "skin", "Head", "lips", "eye left"}));
  std::vector<int> parts(m.face_part.data(), m.face_part.data() + m.face_part.size());
  EXPECT_EQ(parts, (std::vector<int>{0, 1, 2, 3, 3, 2, 4, 3}));
}

TEST(ObjRead, ObjectStartsWithNoGroup) {
  Diagnostics d;
  Mesh m = obj_ok(std::string(kSquare) + "g a\nf 1 2 3\no B\nf 1 3 4\n", d);
  EXPECT_EQ(m.part_names, (std::vector<std::string>{"a", "B"}));
}

TEST(ObjRead, NoNamingStatementMeansOneUnnamedPart) {
  Diagnostics d;
  Mesh m = obj_ok(std::string(kSquare) + "f 1 2 3\nf 1 3 4\n", d);
  EXPECT_TRUE(m.part_names.empty());
  EXPECT_EQ(m.face_part.size(), 0);
}

TEST(ObjRead, TextureSeamKeepsTheFirstUvAndWarnsOnceWithACount) {
  Diagnostics d;
  Mesh m = obj_ok(std::string(kSquare) +
                      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\nvt 0.25 0.25\n"
                      "f 1/1 2/2 3/3\n"
                      "f 1/5 3/6 4/4\n",  // vertices 1 and 3 again, with other UVs
                  d);
  ASSERT_EQ(m.V.rows(), 4) << "vertices are never split";
  EXPECT_EQ(m.UV.row(0), Eigen::RowVector2d(0, 0));
  EXPECT_EQ(m.UV.row(2), Eigen::RowVector2d(1, 1));
  EXPECT_EQ(m.UV.row(3), Eigen::RowVector2d(0, 1));
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_TRUE(has(d.items()[0].message, "2 vertices are used with several different texture coordinates"))
      << d.items()[0].message;
}

TEST(ObjRead, SameUvThroughAnotherVtIsNoSeam) {
  Diagnostics d;
  obj_ok(std::string(kSquare) + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0 0\nf 1/1 2/2 3/3\nf 1/5 3/3 4/4\n", d);
  EXPECT_TRUE(d.empty());
}

TEST(ObjRead, HardEdgeNormalsKeepTheFirstAndWarn) {
  Diagnostics d;
  Mesh m = obj_ok(std::string(kSquare) + "vn 0 0 1\nvn 1 0 0\nf 1//1 2//1 3//1\nf 1//2 3//1 4//2\n", d);
  EXPECT_EQ(m.N.row(0), Eigen::RowVector3d(0, 0, 1));
  EXPECT_TRUE(warned(d, "1 vertices are used with several different normals"));
}

TEST(ObjRead, CornersWithoutUvGetZeroAndAWarning) {
  Diagnostics d;
  Mesh m = obj_ok(std::string(kSquare) + "vt 0.5 0.5\nf 1/1 2/1 3/1\nf 1 3 4\n", d);
  EXPECT_EQ(m.UV.row(3), Eigen::RowVector2d(0, 0));
  EXPECT_TRUE(warned(d, "1 vertices used by faces get no texture coordinates"));
}

TEST(ObjRead, CrlfGivesTheSameMesh) {
  const std::string lf = std::string(kSquare) + "vt 0 0\ng a\nf 1/1 2/1 3/1\nf 1 3 4\n";
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  Diagnostics d1, d2;
  Mesh a = obj_ok(lf, d1), b = obj_ok(crlf, d2);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.F, b.F);
  EXPECT_EQ(a.part_names, b.part_names);
  EXPECT_EQ(a.part_names[0], "a") << "no CR in names";
}

TEST(ObjRead, BackslashContinuesALine) {
  Diagnostics d;
  Mesh m = obj_ok("v 0 0 0\nv 1 \\\n 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 \\  \r\n 4 \\\n 3\nf 1 2 3\n", d);
  ASSERT_EQ(m.V.rows(), 4);
  EXPECT_EQ(m.V.row(1), Eigen::RowVector3d(1, 0, 0));
  EXPECT_EQ(m.F.rows(), 3) << "the quad on lines 6-8 and the triangle on line 9";
  EXPECT_NEAR(face_areas(m).sum(), 1.5, 1e-12);
  // A later error names its physical line.
  EXPECT_TRUE(has(obj_error("v 0 0 0\nf 1 \\\n 1 1\nf 1 2 9\n"), "t.obj:4:"));
}

TEST(ObjRead, CommentsBlankLinesAndIgnoredStatements) {
  Diagnostics d;
  Mesh m = obj_ok(
      "# a comment\n\n   \t\nmtllib face.mtl\ns 1\ns off\n"
      "v 0 0 0 # the origin\nv 1 0 0\nv 0 1 0\n"
      "#f 9 9 9\n"
      "f 1 2 3 # one face\n",
      d);
  EXPECT_EQ(m.F.rows(), 1);
  EXPECT_TRUE(d.empty());
}

TEST(ObjRead, LinesPointsAndUnknownStatementsAreCountedInWarnings) {
  Diagnostics d;
  Mesh m = obj_ok(std::string(kSquare) + "l 1 2\nl 2 3 4\np 1\nf 1 2 3\ncurv 0 1 1 2\ncurv 0 1 2 3\n", d);
  EXPECT_EQ(m.F.rows(), 1);
  EXPECT_TRUE(warned(d, "ignored 2 line ('l') and 1 point ('p') elements"));
  EXPECT_TRUE(warned(d, "ignored 2 'curv' statements"));
}

TEST(ObjRead, FileOnDiskThroughReadMesh) {
  testing::TempDir dir;
  Diagnostics d;
  auto m = read_mesh(dir.write("Face.OBJ", std::string(kSquare) + "f 1 2 3 4\n"), d);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->F.rows(), 2);
}

// ---------------------------------------------------------------- malformed input

TEST(ObjMalformed, IndexOutOfRangeNamesTheLine) {
  const std::string e = obj_error(std::string(kSquare) + "f 1 2 3\nf 1 2 7\n");
  EXPECT_TRUE(has(e, "t.obj:6:")) << e;
  EXPECT_TRUE(has(e, "vertex index 7 is out of range: the file has 4 vertices")) << e;
}

TEST(ObjMalformed, NegativeIndexBeforeTheFirstVertex) {
  const std::string e = obj_error("v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n");
  EXPECT_TRUE(has(e, "t.obj:3: corner 3: vertex index -3 is out of range: only 2 precede this line")) << e;
}

TEST(ObjMalformed, IndexZero) {
  EXPECT_TRUE(has(obj_error(std::string(kSquare) + "f 0 1 2\n"), "t.obj:5: corner 1 '0': vertex index 0"));
}

TEST(ObjMalformed, TextureAndNormalIndicesOutOfRange) {
  EXPECT_TRUE(
      has(obj_error(std::string(kSquare) + "vt 0 0\nf 1/1 2/2 3/1\n"),
          "t.obj:6: corner 2: texture coordinate index 2 is out of range: the file has 1 'vt' lines"));
  EXPECT_TRUE(has(obj_error(std::string(kSquare) + "f 1//1 2//1 3//1\n"),
                  "t.obj:5: corner 1: normal index 1 is out of range: the file has 0 'vn' lines"));
}

TEST(ObjMalformed, NanNamesTheVertex) {
  const std::string e = obj_error("v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_TRUE(has(e, "t.obj:2: vertex 1 (OBJ index 2): coordinate y is 'nan': expected a finite number"))
      << e;
  EXPECT_TRUE(
      has(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 inf\nf 1 2 3\n"), "vertex 2 (OBJ index 3): coordinate z"));
  EXPECT_TRUE(has(obj_error("v 0 0 0\nvt nan 0\n"), "t.obj:2: texture coordinate 0 (OBJ index 1)"));
}

TEST(ObjMalformed, TruncatedFaceLine) {
  const std::string e = obj_error(std::string(kSquare) + "f 1 2\n");
  EXPECT_TRUE(has(e, "t.obj:5: face has 2 corners: expected at least 3")) << e;
  EXPECT_TRUE(has(obj_error("v 0 0\n"), "t.obj:1: 'v' has 2 values: expected x y z"));
  EXPECT_TRUE(has(obj_error("vn 0 1\n"), "t.obj:1: 'vn' needs x y z, got 2 values"));
}

TEST(ObjMalformed, NonNumericToken) {
  EXPECT_TRUE(has(obj_error("v 0 zero 0\n"), "t.obj:1: token 3 'zero': expected a number"));
  EXPECT_TRUE(has(obj_error("v 1.5.2 0 0\n"), "token 2 '1.5.2'"));
  EXPECT_TRUE(
      has(obj_error(std::string(kSquare) + "f 1 2/x 3\n"),
          "t.obj:5: corner 2 '2/x': expected 'v', 'v/vt', 'v//vn' or 'v/vt/vn' with integer indices"));
  EXPECT_TRUE(has(obj_error(std::string(kSquare) + "f 1 2/1/1/1 3\n"), "corner 2 '2/1/1/1'"));
}

TEST(ObjMalformed, EmptyFile) {
  EXPECT_TRUE(has(obj_error(""), "t.obj: file is empty"));
  EXPECT_TRUE(has(obj_error("# only a comment\n\n"), "t.obj: file is empty"));
}

TEST(ObjMalformed, NoVerticesOrNoFaces) {
  EXPECT_TRUE(has(obj_error("g head\n"), "t.obj: no vertices"));
  EXPECT_TRUE(
      has(obj_error(std::string(kSquare) + "l 1 2\n"),
          "t.obj: no faces: expected 'f' lines (the file has 4 vertices and only line or point elements"));
}

TEST(ObjMalformed, BinaryGarbage) {
  std::string garbage = "v 0 0 0\n";
  for (int i = 0; i < 256; ++i) garbage += static_cast<char>((i * 37 + 11) & 0xff);
  const std::string e = obj_error(garbage);
  EXPECT_TRUE(has(e, "is not text: expected an OBJ text file")) << e;
  EXPECT_TRUE(has(e, "t.obj:2:")) << e;
  EXPECT_TRUE(has(obj_error(std::string("v 0 0 0\0 1", 10)), "t.obj:1: column 8: byte 0x00 is not text"));
}

TEST(ObjMalformed, MissingFileNamesIt) {
  Diagnostics d;
  auto m = read_obj("/nonexistent/dir/face.obj", d);
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().code, ErrorCode::io);
  EXPECT_TRUE(has(m.error().message, "/nonexistent/dir/face.obj: cannot open")) << m.error().message;
}

}  // namespace
}  // namespace fae
