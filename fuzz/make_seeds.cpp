// Writes the seed corpora of the fuzz targets into a directory, one folder a target, and the
// mesh fuzz_semantics needs in semantics-mesh/ (run by fuzz/run.sh into a temporary directory;
// seeds are never committed). From the shared corpus:
// its .fap files, and each converted to .fba at two settings. From what the tests build: the
// built-in head as OBJ, PLY (ASCII and binary) and VRML, its semantics file, its feature
// points (by vertex and by position) and its FDP, small
// hand-made streams with visemes and expressions, body data, time codes and old start codes.
//   make_seeds OUT_DIR CORPUS_DIR
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fae/calibration/fdp.hpp"
#include "fae/core/feature_point.hpp"
#include "fae/mesh/mesh_io.hpp"
#include "fae/model/head.hpp"
#include "fae/model/model_io.hpp"
#include "fae/model/xface_fdp.hpp"
#include "fae/rules/rule_cache.hpp"
#include "fae/stream/fap_source.hpp"
#include "fba_test_util.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_fap_text();
}

namespace {

namespace fs = std::filesystem;
using namespace fae;

void put(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::vector<FapFrame> read_fap(const fs::path& file) {
  auto text = std::unique_ptr<FapSource>(static_cast<FapSource*>(builtin_descriptor_fap_text().create()));
  Diagnostics diag;
  std::vector<FapFrame> frames;
  auto reader = text->open(std::make_unique<std::ifstream>(file, std::ios::binary), file.string(), {}, diag);
  if (!reader) return frames;
  FapFrame f;
  for (auto more = (*reader)->next(f); more && *more; more = (*reader)->next(f)) frames.push_back(f);
  return frames;
}

// A VRML97 file of a mesh: one Transform holding a DEF'd shape, and a USE of it.
std::string vrml_of(const Mesh& m) {
  std::string s =
      "#VRML V2.0 utf8\nTransform { translation 0 1 0 rotation 0 1 0 0.3 scale 1 1 1 children [\n";
  s += "DEF Skin Shape { appearance Appearance { material Material { diffuseColor 1 0.8 0.7 } }\n";
  s += "geometry IndexedFaceSet { coord Coordinate { point [\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    s += fmt::format("{} {} {},\n", m.V(i, 0), m.V(i, 1), m.V(i, 2));
  s += "] }\ncoordIndex [\n";
  for (Eigen::Index i = 0; i < m.F.rows(); ++i)
    s += fmt::format("{} {} {} -1,\n", m.F(i, 0), m.F(i, 1), m.F(i, 2));
  s += "] } }\n] }\nTransform { translation 5 0 0 children [ USE Skin ] }\n";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_seeds OUT_DIR CORPUS_DIR\n");
    return 2;
  }
  const fs::path out = argv[1], corpus = argv[2];

  // fap_text and fba: the corpus, and the corpus converted.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(corpus / "fap", ec)) {
    if (e.path().extension() != ".fap") continue;
    fs::create_directories(out / "fap_text");
    fs::copy_file(e.path(), out / "fap_text" / e.path().filename(), fs::copy_options::overwrite_existing, ec);
    const auto frames = read_fap(e.path());
    for (const char* q : {"1", "31"}) {
      auto bytes =
          fba_test::write_fba(frames, 25, {{"fap_quant", q}, {"plane_start_codes", q[1] ? "true" : "false"}});
      if (bytes) put(out / "fba" / (e.path().stem().string() + "-q" + q + ".fba"), *bytes);
    }
  }
  // fba: visemes and expressions, as the encoder writes them.
  std::vector<FapFrame> high(40);
  for (std::size_t i = 0; i < high.size(); ++i) {
    FapFrame& f = high[i];
    f.number = std::int64_t(2 * i);
    f.mask.set(1).set(2);
    f.viseme = {int(i % 15), int((i * 7) % 15), int((i * 5) % 64), i % 3 == 0};
    f.expression = {int(i % 7),         int((i * 9) % 64), int((i * 3) % 7),
                    int((i * 11) % 64), i % 5 == 0,        i % 2 == 0};
    f.set(3, double(i * 8));
  }
  if (auto bytes = fba_test::write_fba(high, 25, {{"fap_quant", "2"}, {"intra_period", "10"}}))
    put(out / "fba" / "visemes.fba", *bytes);
  // fba: hand-made streams, as syntax_test builds them: old start codes, a time code, body data.
  {
    fba_test::Bits b;
    b.u(0x00000101, 32)
        .b("1 01 1")
        .u(25, 8)
        .b("0000 0")
        .b("1")
        .u(0, 5)
        .u(1, 6)
        .b("1")
        .u(10, 6)
        .b("0")
        .u(1, 5);
    for (int g = 0; g < 10; ++g) b.b("1 00");
    b.b("0 0 0000 01");
    b.stuff().u(0x00000103, 32).b("0 01 0 01").end();
    put(out / "fba" / "old-time-code.fba", b.bytes());
  }
  {
    fba_test::Bits b;
    b.u(0x000001BA, 32).b("1 11 1").u(25, 8).b("0000 0 0 0").u(1, 5);
    for (int g = 0; g < 10; ++g) b.b("1 00");
    b.b("0 0 0000 01").u(0, 5);
    for (int g = 0; g < 24; ++g) b.b(g == 0 ? "1 11" : "1 00");
    b.b("0 0 1111");
    const int baps_in_group[24] = {3,  4,  4,  6,  6,  5,  5, 7,  7,  12, 15, 18,
                                   18, 12, 16, 16, 13, 13, 6, 22, 22, 22, 22, 22};
    for (int set = 0; set < 4; ++set)
      for (int g = 0; g < 24; ++g)
        for (int j = 0; j < baps_in_group[g]; ++j) {
          if (j % 4 == 0) b.b("1");
          if (g == 0) b.u(set == 1 ? 0 : 1, 5);
        }
    fba_test::TinyCoder c(b);
    for (int k : {0, 60, 0}) c.code(fba_test::uniform_cum(61), k);
    c.flush();
    b.b("0 10 0");
    fba_test::TinyCoder p(b);
    for (int i = 0; i < 3; ++i) p.code(fba_test::TinyTable(121).cum(), 60);
    p.flush();
    b.b("0 01 0 01").end();
    put(out / "fba" / "body.fba", b.bytes());
  }

  // Meshes, semantics and FDP of the built-in head (the semantics target writes the same head).
  HeadOptions options;
  options.vertices = 1000;
  auto head = build_head(options);
  if (!head) {
    std::fprintf(stderr, "make_seeds: %s\n", head.error().message.c_str());
    return 1;
  }
  if (auto obj = format_obj(head->mesh)) put(out / "obj" / "head.obj", *obj);
  put(out / "obj" / "quad.obj",
      "# a quad with texture coordinates\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\ng skin\nf 1/1 2/2 3/3 4/4\n");
  if (auto ply = format_ply(head->mesh, {PlyEncoding::ascii, PlyScalar::float64}))
    put(out / "ply" / "ascii.ply", *ply);
  if (auto ply = format_ply(head->mesh, {PlyEncoding::binary_little_endian, PlyScalar::float32}))
    put(out / "ply" / "binary.ply", *ply);
  put(out / "vrml" / "head.wrl", vrml_of(head->mesh));
  fs::create_directories(out / "semantics");
  const fs::path scratch = out / "semantics-scratch";
  fs::create_directories(scratch);
  if (auto r = save_model(*head, scratch / "model.yaml", scratch / "head.obj"); !r) {
    std::fprintf(stderr, "make_seeds: %s\n", r.error().message.c_str());
    return 1;
  }
  fs::copy_file(scratch / "model.yaml", out / "semantics" / "model.yaml",
                fs::copy_options::overwrite_existing);
  fs::create_directories(out / "semantics-mesh");  // the mesh fuzz_semantics puts beside its input
  fs::copy_file(scratch / "head.obj", out / "semantics-mesh" / "head.obj",
                fs::copy_options::overwrite_existing);
  fs::remove_all(scratch);
  put(out / "fdp" / "head.yaml", format_fdp(extract_fdp(*head)));
  // A small rule cache under the key fuzz_rule_cache reads with: a displacement and a turn on a
  // few vertices, lip and lid contact, a joint limit.
  {
    fae::RuleSet r;
    r.vertex_count = 8;
    fae::Rule d;
    d.fap = 31;
    d.borders = {-100, 0, 100};
    d.vertices = {0, 1, 2};
    d.table.assign(3 * 2 * 3, 0.01f);
    d.low = -100, d.high = 100;
    fae::Rule t = d;
    t.fap = 3;
    t.kind = fae::RuleKind::rotation;
    t.stage = fae::RuleStage::rigid_parts;
    t.vertices = {3, 4};
    t.table.assign(2 * 2, 1e-4f);
    r.rules = {t, d};
    r.count[3] = r.count[31] = 1;
    r.lip_contact.knots = {{-1, 5, 6, 0}, {1, 6, 7, 0}};
    r.lip_contact.followers = {{5, 1, 0, 0.5f, 1}};
    r.lid_contact.eyes = {{19, 21, 1.0, -100, 100, -100, 100}};
    fae::JointLimits::Joint j;
    j.a = 31, j.b = 33, j.a_low = -100, j.a_high = 100, j.b_low = -100, j.b_high = 100;
    j.reach.fill(0.8f);
    r.joints.joints = {j};
    put(out / "rule_cache" / "small.bin", fae::write_rule_cache(r, "fuzz", fae::Diagnostics{}));
  }
  // The head's feature points for `fae semantics`: every other one by vertex, the rest by
  // position (moved a little off their vertex); and all by position, the file saying its axes
  // are turned (fuzz_feature_points reads them against the head as built).
  {
    std::string by_vertex = "orientation: {up: +y, front: +z}\n",
                turned = "orientation: {up: +z, front: -y}\n";
    for (const auto& fp : feature_points()) {
      const int v = head->vertex_of(fp.id);
      if (v < 0) continue;
      const Eigen::RowVector3d p = head->mesh.V.row(v);
      if (feature_point_slot(fp.id) % 2)
        by_vertex += fmt::format("\"{}\": {}\n", fp.id.str(), v);
      else
        by_vertex += fmt::format("\"{}\": [{}, {}, {}]\n", fp.id.str(), p.x() + 0.01, p.y(), p.z());
      turned += fmt::format("\"{}\": [{}, {}, {}]\n", fp.id.str(), p.x(), p.y(), p.z());
    }
    put(out / "feature_points" / "head.yaml", by_vertex);
    put(out / "feature_points" / "turned.yaml", turned);
  }
  // The head's feature points as an Xface .fdp file, with a region of influence and influences.
  {
    XfaceFdp x;
    x.mesh = "head.obj";
    for (const auto& fp : feature_points()) {
      const int v = head->vertex_of(fp.id);
      if (v < 0) continue;
      XfacePoint p;
      p.id = fp.id;
      p.vertex = v;
      p.affects = "head.obj";
      p.indices = {v, v + 1, v + 2};
      p.influences = {{4, "RaisedCosInfluenceWaveY", 0.25}, {31, "RaisedCosInfluenceSph", -0.5}};
      x.points.push_back(std::move(p));
    }
    put(out / "xface_fdp" / "head.fdp", format_xface_fdp(x));
  }
  return 0;
}
