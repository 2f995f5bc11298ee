// Model files: the semantics YAML beside its mesh, written and read back; bad files named.
#include "fae/model/model_io.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "fae/mesh/mesh_io.hpp"
#include "fae/model/head.hpp"
#include "fae/model/xface_fdp.hpp"
#include "testing.hpp"

namespace fae {
namespace {

using testing::has;

TEST(VertexRanges, WriteAndRead) {
  const std::vector<int> v{0, 1, 2, 3, 7, 9, 10, 42};
  EXPECT_EQ(format_vertex_ranges(v), "0-3 7 9-10 42");
  auto back = parse_vertex_ranges("0-3 7 9-10 42");
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, v);
  EXPECT_EQ(*parse_vertex_ranges("5, 3 4"), (std::vector<int>{3, 4, 5}));
  EXPECT_FALSE(parse_vertex_ranges("1-x"));
  EXPECT_FALSE(parse_vertex_ranges("4-2"));
  EXPECT_FALSE(parse_vertex_ranges("-3"));
  EXPECT_FALSE(parse_vertex_ranges("3a"));
}

TEST(ModelFile, BuiltInHeadWritesAndReadsBack) {
  auto head = build_head({2000, {}});
  ASSERT_TRUE(head);
  testing::TempDir tmp;
  ASSERT_TRUE(save_model(*head, tmp.path() / "model.yaml", tmp.path() / "head.obj"));
  Diagnostics diag;
  auto back = load_model(tmp.path() / "model.yaml", diag);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->mesh.V, head->mesh.V);
  EXPECT_EQ(back->mesh.F, head->mesh.F);
  EXPECT_EQ(back->mesh.part_names, head->mesh.part_names);
  EXPECT_EQ(back->mesh.face_part, head->mesh.face_part);
  EXPECT_EQ(back->feature_vertex, head->feature_vertex);
  ASSERT_EQ(back->rigid_parts.size(), head->rigid_parts.size());
  for (std::size_t i = 0; i < head->rigid_parts.size(); ++i) {
    EXPECT_EQ(back->rigid_parts[i].name, head->rigid_parts[i].name);
    EXPECT_EQ(back->rigid_parts[i].vertices, head->rigid_parts[i].vertices);
    EXPECT_EQ(back->rigid_parts[i].rigid, head->rigid_parts[i].rigid);
    EXPECT_LT((back->rigid_parts[i].pivot - head->rigid_parts[i].pivot).norm(), 1e-9);
  }
  for (int f = kFirstLowLevelFap; f <= kFapCount; ++f) {
    const FapSemantics &a = head->fap[f], &b = back->fap[f];
    EXPECT_EQ(a.defined, b.defined);
    EXPECT_EQ(a.movement, b.movement);
    EXPECT_EQ(a.domain, b.domain) << f;
    EXPECT_EQ(a.bounds, b.bounds) << f;
    EXPECT_EQ(a.carries, b.carries) << f;
    EXPECT_EQ(a.params, b.params) << f;
  }
}

TEST(ModelFile, OrientationTurnsTheMeshIntoTheStandardFrame) {
  testing::TempDir tmp;
  // One triangle in a file whose up is +z and front is -y.
  tmp.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 -2 3\nf 1 2 3\n");
  tmp.write("m.yaml", "fae_semantics: 1\nmesh: t.obj\norientation: {up: +z, front: -y}\n");
  Diagnostics diag;
  auto m = load_model(tmp.path() / "m.yaml", diag);
  ASSERT_TRUE(m) << m.error().message;
  // File (0, -2, 3): up 3, front 2, left = up x front = +z x -y = +x -> 0.
  EXPECT_NEAR(m->mesh.V(2, 0), 0, 1e-12);
  EXPECT_NEAR(m->mesh.V(2, 1), 3, 1e-12);
  EXPECT_NEAR(m->mesh.V(2, 2), 2, 1e-12);
  EXPECT_NEAR(m->mesh.V(1, 0), 1, 1e-12);
}

// uv_wraps_u is written when set and read back; absent, it is false.
TEST(ModelFile, TextureWrappingInUWritesAndReadsBack) {
  auto head = build_head({2000, {}});
  ASSERT_TRUE(head);
  head->mesh.UV = head->mesh.V.leftCols(2) / 1000.0;  // any texture coordinates
  testing::TempDir tmp;
  for (bool wraps : {true, false}) {
    head->mesh.uv_wraps_u = wraps;
    ASSERT_TRUE(save_model(*head, tmp.path() / "model.yaml", tmp.path() / "head.obj"));
    Diagnostics diag;
    auto back = load_model(tmp.path() / "model.yaml", diag);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->mesh.uv_wraps_u, wraps);
  }
}

struct BadCase {
  const char* yaml;
  std::vector<const char*> expect;
};

TEST(ModelFile, BadFilesNameTheFileLineAndProblem) {
  testing::TempDir tmp;
  tmp.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n");
  const std::vector<BadCase> cases = {
      {"mesh: t.obj\n", {"the key fae_semantics is missing"}},
      {"fae_semantics: 7\nmesh: t.obj\n", {"m.yaml:1", "format version 7"}},
      {"fae_semantics: 1\n", {"the key mesh"}},
      {"fae_semantics: 1\nmesh: nope.obj\n", {"nope.obj"}},
      {"fae_semantics: 1\nmesh: t.obj\nfeature_points:\n  \"12.1\": 0\n",
       {"m.yaml:4", "'12.1' is not an MPEG-4"}},
      {"fae_semantics: 1\nmesh: t.obj\nfeature_points:\n  \"2.1\": 9\n",
       {"m.yaml:4", "vertex 9 is not in the mesh"}},
      {"fae_semantics: 1\nmesh: t.obj\nfeature_points:\n  \"2.1\": 1\n  \"2.2\": 1\n",
       {"m.yaml:5", "2.1 and 2.2 are the same vertex 1"}},
      {"fae_semantics: 1\nmesh: t.obj\norientation: {up: +z, front: +z}\n", {"m.yaml:3", "different axes"}},
      {"fae_semantics: 1\nmesh: t.obj\norientation: {up: z, front: +x}\n", {"axis 'z'"}},
      {"fae_semantics: 1\nmesh: t.obj\nfaps:\n  70: {domain: \"0\"}\n", {"m.yaml:4", "FAP 70"}},
      {"fae_semantics: 1\nmesh: t.obj\nfaps:\n  3:\n    name: open_mouth\n",
       {"m.yaml:5", "FAP 3 is open_jaw"}},
      {"fae_semantics: 1\nmesh: t.obj\nfaps:\n  3:\n    domain: \"0-12\"\n",
       {"m.yaml:5", "vertex 4 is not in the mesh"}},
      {"fae_semantics: 1\nmesh: t.obj\nfaps:\n  3:\n    domain: \"0-1\"\n    carries: [jaw]\n",
       {"body 'jaw'"}},
      {"fae_semantics: 1\nmesh: t.obj\nbodies:\n  eye_l: {parts: [eyeball]}\n",
       {"m.yaml:4", "no part 'eyeball'"}},
      {"fae_semantics: 1\nmesh: t.obj\nbodies:\n  eye_l: {vertices: \"0-3\"}\n", {"pivot"}},
      {"fae_semantics: [1\n", {"m.yaml:"}},
      {"fae_semantics: 1\nmesh: t.obj\nuv_wraps_u: true\n", {"m.yaml:3", "no texture coordinates"}},
      {"fae_semantics: 1\nmesh: t.obj\nuv_wraps_u: often\n", {"m.yaml:3", "true or false"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.yaml);
    tmp.write("m.yaml", c.yaml);
    Diagnostics diag;
    auto m = load_model(tmp.path() / "m.yaml", diag);
    ASSERT_FALSE(m);
    for (const char* part : c.expect) EXPECT_TRUE(has(m.error().message, part)) << m.error().message;
  }
}

TEST(FeaturePointFile, ByVertexOrByPosition) {
  testing::TempDir tmp;
  tmp.write("fp.yaml", "orientation: {up: +y, front: +z}\n\"2.1\": 1\n\"3.5\": [0.1, 0.9, 0.0]\n");
  FaceModel m;
  Diagnostics diag;
  auto mesh = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj", diag);
  ASSERT_TRUE(mesh);
  m.mesh = *mesh;
  ASSERT_TRUE(read_feature_points(m, tmp.path() / "fp.yaml", diag));
  EXPECT_EQ(m.vertex_of({2, 1}), 1);
  EXPECT_EQ(m.vertex_of({3, 5}), 2);
  ASSERT_EQ(diag.items().size(), 1u);
  EXPECT_TRUE(has(diag.items()[0].message, "vertex 2 is the nearest"));
}

// ---- Xface .fdp files ------------------------------------------------------------------------

TEST(XfaceFdp, ReadsPointsIndicesAndInfluencesWithTheFapOneBased) {
  const std::string text =
      "<xfdp>\n"
      "  <head><file version=\"0.2\"/></head>\n"
      "  <source><entity alias=\"Rest\" category=\"Expression\"><mesh file=\"alice.wrl\" "
      "format=\"wrl\"/></entity></source>\n"
      "  <fdp name=\"2.1\" index=\"17\" affects=\"alice.wrl_0\">\n"
      "    <indices>17 18 19</indices>\n"
      "    <influence fap=\"2\" type=\"RaisedCosInfluenceWaveY\" weight=\"-0.25\"/>\n"
      "  </fdp>\n"
      "  <fdp name=\"4.1\" index=\"0\" affects=\"alice.wrl_0\"/>\n"
      "</xfdp>\n";
  auto x = parse_xface_fdp(text, "alice.fdp", "/faces");
  ASSERT_TRUE(x) << x.error().message;
  EXPECT_EQ(x->version, "0.2");
  EXPECT_EQ(x->mesh, "alice.wrl");
  ASSERT_EQ(x->points.size(), 2u);
  EXPECT_EQ(x->points[0].id.str(), "2.1");
  EXPECT_EQ(x->points[0].vertex, 17);
  EXPECT_EQ(x->points[0].line, 4);
  EXPECT_EQ(x->points[0].indices, (std::vector<int>{17, 18, 19}));
  ASSERT_EQ(x->points[0].influences.size(), 1u);
  EXPECT_EQ(x->points[0].influences[0].fap, 3);  // fap="2" is FAP 3, open_jaw
  EXPECT_DOUBLE_EQ(x->points[0].influences[0].weight, -0.25);
  EXPECT_EQ(x->points[1].vertex, 0);
  EXPECT_EQ(x->points[1].line, 8);
  // Written and read back: the same.
  auto back = parse_xface_fdp(format_xface_fdp(*x), "again.fdp");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->points.size(), 2u);
  EXPECT_EQ(back->points[0].indices, x->points[0].indices);
  EXPECT_EQ(back->points[0].influences[0].fap, 3);
  EXPECT_EQ(back->mesh, "alice.wrl");
}

TEST(XfaceFdp, EveryMalformedFileIsNamedWithItsLine) {
  const std::string head = "<xfdp>\n";
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"<xfdp><fdp name=", "x.fdp:1: not XML"},
      {"<other/>", "x.fdp: not an Xface FDP file: no <xfdp> element"},
      {head + "</xfdp>", "x.fdp: no <fdp> feature points in the file"},
      {head + "<fdp index=\"3\"/></xfdp>", "x.fdp:2: <fdp> without a name"},
      {head + "<fdp name=\"12.1\" index=\"3\"/></xfdp>", "x.fdp:2: '12.1' is not an MPEG-4 feature point"},
      {head + "<fdp name=\"2.1\"/></xfdp>", "x.fdp:2: feature point 2.1: index '' is not a vertex index"},
      {head + "<fdp name=\"2.1\" index=\"-4\"/></xfdp>", "index '-4' is not a vertex index"},
      {head + "<fdp name=\"2.1\" index=\"4x\"/></xfdp>", "index '4x' is not a vertex index"},
      {head + "<fdp name=\"2.1\" index=\"4\"/>\n<fdp name=\"2.1\" index=\"5\"/></xfdp>",
       "x.fdp:3: feature point 2.1 is given twice"},
      {head + "<fdp name=\"2.1\" index=\"4\"><indices>1 b 3</indices></fdp></xfdp>",
       "feature point 2.1: 'b' in <indices> is not a vertex index"},
      {head + "<fdp name=\"2.1\" index=\"4\">\n<influence fap=\"68\" weight=\"1\"/></fdp></xfdp>",
       "x.fdp:3: feature point 2.1: influence fap '68' is not a FAP index 0 .. 67"},
      {head + "<fdp name=\"2.1\" index=\"4\"><influence fap=\"3\" weight=\"nan\"/></fdp></xfdp>",
       "influence weight 'nan' is not a finite number"},
  };
  for (const Case& c : cases) {
    auto x = parse_xface_fdp(c.text, "x.fdp");
    ASSERT_FALSE(x) << c.text;
    EXPECT_TRUE(has(x.error().message, c.expected)) << c.text << "\n" << x.error().message;
  }
}

}  // namespace
}  // namespace fae
