// Heads that behave like third-party ones (issue 13): the built-in head without its eyeballs,
// teeth and tongue (separate meshes in other tools), in other units (0.01 and 40 times), moved and
// turned, with a feature-point file of 20 to 45 points holding placeholders (9.4 .. 9.15 on one
// vertex, ear points on vertex 0, the pupils on the lower-lid points) and points never placed
// (behind the head); the same as an Xface .fdp file. `fae semantics` sets the placeholders and far
// points aside, estimates the rest from the built-in head, derives at least 50 of the 66
// low-level FAPs (the eyeball and tongue FAPs do not apply), `fae model check` passes, and a
// stream sending the FAPs that do not apply decodes.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <map>
#include <set>

#include "fae/mesh/mesh_io.hpp"
#include "fae/model/head.hpp"
#include "fae/model/model_check.hpp"
#include "fae/model/model_io.hpp"
#include "fae/model/quad_head.hpp"
#include "fae/model/semantics.hpp"
#include "fae/model/xface_fdp.hpp"
#include "testing.hpp"

namespace fae {
namespace {

using testing::has;

testing::CommandRun fae(const std::string& args) {
  return testing::run_command(std::string(FAE_EXE) + " " + args);
}
std::string quoted(const std::filesystem::path& p) { return fmt::format("'{}'", p.string()); }

const FaceModel& builtin() {
  static const FaceModel m = [] {
    HeadOptions o;
    o.vertices = 4000;
    auto h = build_head(o);
    EXPECT_TRUE(h) << (h ? "" : h.error().message);
    return h ? *h : FaceModel{};
  }();
  return m;
}

// The built-in head's mesh without the parts other tools keep apart; `old_to_new` maps vertices.
Mesh without_inner_parts(const FaceModel& head, std::vector<int>& old_to_new) {
  return without_parts(
      head.mesh,
      {"eye_l", "iris_l", "pupil_l", "eye_r", "iris_r", "pupil_r", "teeth_upper", "teeth_lower", "tongue"},
      &old_to_new);
}

// The points a real file gives: 40 of the 84, of the skin.
const std::vector<FeaturePointId>& given_points() {
  static const std::vector<FeaturePointId> ids = [] {
    std::vector<FeaturePointId> v;
    for (const char* s : {"2.1",  "2.2",  "2.3", "2.4", "2.5", "2.6",  "2.7",  "2.8",  "2.9",  "2.10",
                          "2.11", "2.12", "3.1", "3.2", "3.3", "3.4",  "3.7",  "3.8",  "3.11", "3.12",
                          "4.1",  "4.2",  "4.3", "4.4", "4.5", "4.6",  "5.3",  "5.4",  "8.1",  "8.2",
                          "8.3",  "8.4",  "9.1", "9.2", "9.3", "9.15", "10.7", "10.8", "11.1", "11.2"})
      v.push_back(*parse_feature_point(s));
    return v;
  }();
  return ids;
}

struct Placement {
  const char* name;
  double scale;
  double degrees;  // about y
  Eigen::Vector3d shift;
};

// A foreign head written into `dir`: NAME.obj, NAME_fp.yaml (placeholders and a far point), NAME.fdp
// (the same as Xface writes it); the true vertex of every feature point the head has.
struct Foreign {
  std::filesystem::path obj, yaml, xface;
  std::map<FeaturePointId, int> truth;  // all 84 but the pupils' and the teeth's and tongue's
  double height = 0;
};

Foreign write_foreign(const testing::TempDir& dir, const Placement& p) {
  const FaceModel& head = builtin();
  std::vector<int> map;
  Mesh mesh = without_inner_parts(head, map);
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(p.degrees * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    mesh.V.row(v) = (p.scale * rot * mesh.V.row(v).transpose() + p.shift).transpose();
  Foreign f;
  f.height = p.scale * (head.mesh.V.col(1).maxCoeff() - head.mesh.V.col(1).minCoeff());
  f.obj = dir.path() / fmt::format("{}.obj", p.name);
  EXPECT_TRUE(write_mesh(mesh, f.obj));
  for (const FeaturePointInfo& fp : feature_points())
    if (const int v = head.vertex_of(fp.id); v >= 0 && map[static_cast<std::size_t>(v)] >= 0)
      f.truth[fp.id] = map[static_cast<std::size_t>(v)];
  // Behind the head: the vertex farthest back.
  Eigen::Index back = 0;
  (mesh.V * (rot * Eigen::Vector3d::UnitZ())).minCoeff(&back);
  std::string yaml = "# a foreign head's feature points: placeholders, a point never placed\n";
  XfaceFdp x;
  x.mesh = f.obj.filename();
  auto put = [&](FeaturePointId id, int v) {
    yaml += fmt::format("\"{}\": {}\n", id.str(), v);
    x.points.push_back({id, v, fmt::format("{}.obj", p.name), {}, {}, 0});
  };
  for (FeaturePointId id : given_points()) {
    if (id == FeaturePointId{4, 5})
      put(id, int(back));  // never placed
    else
      put(id, f.truth.at(id));
  }
  // Placeholders: 9.4 .. 9.14 on one vertex (the tool's default), ear tops on vertex 0, the pupils
  // on the lower-lid points.
  for (int i = 4; i <= 14; ++i) put({9, std::uint8_t(i)}, f.truth.at({9, 4}));
  put({10, 1}, 0);
  put({10, 2}, 0);
  put({3, 5}, f.truth.at({3, 3}));
  put({3, 6}, f.truth.at({3, 4}));
  f.yaml = dir.write(fmt::format("{}_fp.yaml", p.name), yaml);
  f.xface = dir.write(fmt::format("{}.fdp", p.name), format_xface_fdp(x));
  return f;
}

void PrintTo(const Placement& p, std::ostream* os) { *os << p.name; }

class ForeignHead : public ::testing::TestWithParam<Placement> {};

TEST_P(ForeignHead, SemanticsSetsAsideEstimatesAndDerivesAndTheModelChecks) {
  const Placement& p = GetParam();
  testing::TempDir dir;
  const Foreign f = write_foreign(dir, p);
  for (const auto& points : {f.yaml, f.xface}) {
    const auto model_file =
        dir.path() / (points.stem().string() + points.extension().string().substr(1) + ".yaml");
    const auto sem = fae("semantics " + quoted(f.obj) + " --feature-points " + quoted(points) + " -o " +
                         quoted(model_file));
    ASSERT_EQ(sem.code, 0) << sem.out;
    // The placeholders and the point behind the head are set aside, loudly.
    EXPECT_TRUE(has(sem.out, "feature point 9.4 set aside: on vertex")) << sem.out;
    EXPECT_TRUE(has(sem.out, "set aside 10.1")) << sem.out;
    EXPECT_TRUE(has(sem.out, "set aside 3.5")) << sem.out;
    EXPECT_TRUE(has(sem.out, "set aside 4.5 (vertex")) << sem.out;
    EXPECT_TRUE(has(sem.out, "not estimated 3.5: the head has no eye_l")) << sem.out;
    EXPECT_TRUE(has(sem.out, "not applicable FAP 23")) << sem.out;
    EXPECT_TRUE(has(sem.out, "not applicable FAP 43")) << sem.out;

    Diagnostics diag;
    auto model = load_model(model_file, diag);
    ASSERT_TRUE(model) << model.error().message;
    // Estimated points: marked, and near the true ones (skin points; within 6% of the head).
    int estimated = 0;
    for (const FeaturePointInfo& fp : feature_points()) {
      if (!model->estimated(fp.id)) continue;
      ++estimated;
      auto t = f.truth.find(fp.id);
      ASSERT_NE(t, f.truth.end()) << fp.id.str() << " estimated on a part the head does not have\n"
                                  << sem.out;
      if (fp.id == FeaturePointId{7, 1}) continue;  // the spine: inside the neck, on its skin here
      const double miss = (model->mesh.V.row(model->vertex_of(fp.id)) - model->mesh.V.row(t->second)).norm();
      EXPECT_LE(miss, 0.06 * f.height) << p.name << " " << fp.id.str();
    }
    EXPECT_GE(estimated, 30) << sem.out;
    // The placeholders of the nose are estimated; those of the teeth (9.8 .. 9.11) are not: the
    // head has none.
    for (int i = 4; i <= 14; ++i)
      EXPECT_EQ(model->estimated({9, std::uint8_t(i)}), i < 8 || i > 11) << "9." << i << "\n" << sem.out;
    EXPECT_TRUE(has(sem.out, "not estimated 9.8: the head has no teeth_upper")) << sem.out;
    EXPECT_EQ(model->vertex_of({3, 5}), -1);
    // Given points keep their vertices.
    EXPECT_EQ(model->vertex_of({2, 1}), f.truth.at({2, 1}));
    EXPECT_FALSE(model->estimated({2, 1}));

    int derived = 0;
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n)
      derived += model->fap[static_cast<std::size_t>(n)].defined;
    EXPECT_GE(derived, 50) << sem.out;
    for (int n : {23, 24, 25, 26, 27, 28, 29, 30, 43, 44, 45, 46, 47})
      EXPECT_FALSE(model->fap[static_cast<std::size_t>(n)].defined) << "FAP " << n;

    const auto check = fae("model check " + quoted(model_file));
    EXPECT_EQ(check.code, 0) << check.out;
    EXPECT_TRUE(has(check.out, "model check passed")) << check.out;
  }
  // The built-in sequence sends eyeball FAPs (23 .. 26): it decodes on the head that has none.
  const auto model_file = dir.path() / (f.yaml.stem().string() + "yaml.yaml");
  const auto dec = fae("decode --model " + quoted(model_file) + " --no-obj --no-png --no-mp4 --no-gltf -o " +
                       quoted(dir.path() / "out"));
  EXPECT_EQ(dec.code, 0) << dec.out;
  EXPECT_TRUE(has(dec.out, "decoded 250 frames")) << dec.out;
}

INSTANTIATE_TEST_SUITE_P(Placements, ForeignHead,
                         ::testing::Values(Placement{"hundredth", 0.01, 0, {0.3, -0.2, 0.1}},
                                           Placement{"forty_turned", 40, 15, {100, 2000, -50}}),
                         [](const auto& info) { return std::string(info.param.name); });

// A head without eyeballs: its FAPU take the eye openings' centres for the pupils, and they equal
// those of the same head with its eyeballs within a tenth (the pupils sit at the openings'
// centres, give or take the lids' shape).
TEST(ForeignHeadFapu, WithoutPupilsTheEyeOpeningsGiveTheFapu) {
  FaceModel head = builtin();
  auto with = head.fapu();
  ASSERT_TRUE(with) << with.error().message;
  head.feature_vertex[static_cast<std::size_t>(feature_point_slot({3, 5}))] = -1;
  head.feature_vertex[static_cast<std::size_t>(feature_point_slot({3, 6}))] = -1;
  auto without = head.fapu();
  ASSERT_TRUE(without) << without.error().message;
  EXPECT_NEAR(without->es0 / with->es0, 1, 0.1);
  EXPECT_NEAR(without->ens0 / with->ens0, 1, 0.1);
  EXPECT_DOUBLE_EQ(without->mw0, with->mw0);
  EXPECT_DOUBLE_EQ(without->irisd0, with->irisd0);
  // Without the eye corners there is no eye opening either: an error naming 3.5.
  head.feature_vertex[static_cast<std::size_t>(feature_point_slot({3, 7}))] = -1;
  auto none = head.fapu();
  ASSERT_FALSE(none);
  EXPECT_TRUE(has(none.error().message, "3.5")) << none.error().message;
}

// --strict keeps the refusal; an Xface index past the mesh names the file, line and index.
TEST(ForeignHeadErrors, StrictRefusesPlaceholdersAndBadIndicesAreNamed) {
  testing::TempDir dir;
  const Foreign f = write_foreign(dir, Placement{"plain", 1, 0, {0, 0, 0}});
  const auto strict = fae("semantics " + quoted(f.obj) + " --strict --feature-points " + quoted(f.yaml) +
                          " -o " + quoted(dir.path() / "m.yaml"));
  EXPECT_NE(strict.code, 0);
  EXPECT_TRUE(has(strict.out, "are the same vertex")) << strict.out;
  XfaceFdp x;
  x.points.push_back({{2, 1}, 99999999, "", {}, {}, 0});
  const auto bad = dir.write("bad.fdp", format_xface_fdp(x));
  const auto r = fae("semantics " + quoted(f.obj) + " --feature-points " + quoted(bad) + " -o " +
                     quoted(dir.path() / "m.yaml"));
  EXPECT_NE(r.code, 0);
  const std::string text = testing::read_file(bad);
  const auto line = 1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(text.find("<fdp ")), '\n');
  EXPECT_TRUE(has(r.out, fmt::format("bad.fdp:{}: feature point 2.1: index 99999999 is past the mesh", line)))
      << r.out;
  // Too few points to estimate from.
  const auto few = dir.write(
      "few.yaml", fmt::format("\"2.1\": {}\n\"8.3\": {}\n", f.truth.at({2, 1}), f.truth.at({8, 3})));
  const auto r2 = fae("semantics " + quoted(f.obj) + " --feature-points " + quoted(few) + " -o " +
                      quoted(dir.path() / "m.yaml"));
  EXPECT_NE(r2.code, 0);
  EXPECT_TRUE(has(r2.out, "cannot estimate the missing feature points without 8.4, 9.3, two eye points"))
      << r2.out;
}

// Domains stay in their region: a brow whose reach is measured to a wrong point (4.3 behind the
// head) is capped at max_reach_es ES0, and `fae model check` fails a domain larger than its region
// with the figure.
TEST(ForeignHeadDomains, AWrongPointDoesNotTakeTheWholeHeadAndTooLargeADomainFails) {
  FaceModel head = builtin();
  auto fapu = head.fapu();
  ASSERT_TRUE(fapu);
  Eigen::Index back = 0;
  head.mesh.V.col(2).minCoeff(&back);
  head.feature_vertex[static_cast<std::size_t>(feature_point_slot({4, 3}))] = int(back);
  head.fap[31] = FapSemantics{};
  auto report = derive_semantics(head);
  ASSERT_TRUE(report) << report.error().message;
  const FapSemantics& brow = head.fap[31];
  ASSERT_TRUE(brow.defined);
  const Eigen::RowVector3d at = head.mesh.V.row(head.vertex_of({4, 1}));
  double far = 0;
  for (int v : brow.domain) far = std::max(far, (head.mesh.V.row(v) - at).norm());
  EXPECT_LE(far, max_reach_es(31) * fapu->es0 * (1 + 1e-9));
  EXPECT_LT(brow.domain.size(), head.mesh.V.rows() / 10) << "the brow took " << brow.domain.size();

  // A domain given by hand that reaches across the head.
  FaceModel big = builtin();
  std::vector<int> all;
  const auto pieces = big.mesh.V.rows();
  for (int v : big.fap[33].domain) all.push_back(v);
  for (Eigen::Index v = 0; v < pieces; ++v)
    if (std::find(all.begin(), all.end(), int(v)) == all.end() &&
        std::none_of(big.rigid_parts.begin(), big.rigid_parts.end(), [&](const RigidPart& b) {
          return std::find(b.vertices.begin(), b.vertices.end(), int(v)) != b.vertices.end();
        }))
      all.push_back(int(v));
  std::sort(all.begin(), all.end());
  big.fap[33].domain = all;
  const ModelReport check = check_model(big);
  EXPECT_FALSE(check.ok());
  bool flagged = false;
  for (const ModelCheck& c : check.checks)
    flagged |= !c.ok && has(c.name, "FAP 33") && has(c.detail, "larger than its region (at most 1 ES0)");
  EXPECT_TRUE(flagged) << to_text(check);
}

// A conformance run in each profile on a foreign head: `fae model check` passes (above), the Simple
// suite passes for the FAPs that apply, and calibration from it (to a built-in target in the
// built-in head's units, 100 times its size) and to it (the built-in head onto its FDP: the points
// given and estimated) passes, the calibrated models checked.
TEST(ForeignHeadSuites, TheSimpleSuiteAndCalibrationToAndFromItPass) {
  testing::TempDir dir;
  const Foreign f = write_foreign(dir, Placement{"hundredth", 0.01, 0, {0.3, -0.2, 0.1}});
  const auto model = dir.path() / "foreign.yaml";
  const auto sem =
      fae("semantics " + quoted(f.obj) + " --feature-points " + quoted(f.yaml) + " -o " + quoted(model));
  ASSERT_EQ(sem.code, 0) << sem.out;
  FAE_REQUIRE_CORPUS();
  const auto simple = fae("conformance --profile simple --weighting fae_bounds --failures --model " +
                          quoted(model) + " --corpus " + quoted(testing::corpus_dir()));
  EXPECT_EQ(simple.code, 0) << simple.out;
  EXPECT_TRUE(has(simple.out, " 0 elsewhere)")) << simple.out;  // none but the known-open cases' (issue 12)

  const auto from =
      fae("calibrate --model " + quoted(model) + " --fdp target:broad -o " + quoted(dir.path() / "from"));
  EXPECT_EQ(from.code, 0) << from.out;
  EXPECT_TRUE(has(from.out, "has no vertex for, left out: 3.5, 3.6")) << from.out;
  EXPECT_TRUE(has(from.out, "similarity: scale 10"))
      << from.out;  // about 100: the target is in the built-in units
  const auto check_from = fae("model check " + quoted(dir.path() / "from" / "model.yaml"));
  EXPECT_EQ(check_from.code, 0) << check_from.out;

  const auto fdp = dir.path() / "foreign_fdp.yaml";
  const auto extract = fae("fdp extract " + quoted(model) + " -o " + quoted(fdp));
  ASSERT_EQ(extract.code, 0) << extract.out;
  const auto to =
      fae("calibrate --model builtin:2000 --fdp " + quoted(fdp) + " -o " + quoted(dir.path() / "to"));
  EXPECT_EQ(to.code, 0) << to.out;
  EXPECT_TRUE(has(to.out, "similarity: scale 0.0")) << to.out;  // about 0.01
  const auto check_to = fae("model check " + quoted(dir.path() / "to" / "model.yaml"));
  EXPECT_EQ(check_to.code, 0) << check_to.out;
}

// An Xface .fdp file with its OBJ as the FDP of `fae calibrate`: each point at its vertex,
// placeholders left out with a warning; the built-in head lands on the points.
TEST(ForeignHeadXface, AnXfaceFdpWithItsObjCalibrates) {
  testing::TempDir dir;
  const Foreign f = write_foreign(dir, Placement{"plain", 1, 0, {0, 0, 0}});
  // Without the point never placed (an FDP's far point is an error of its own, tested elsewhere).
  XfaceFdp x;
  x.mesh = f.obj.filename();
  for (FeaturePointId id : given_points())
    if (id != FeaturePointId{4, 5}) x.points.push_back({id, f.truth.at(id), "", {}, {}, 0});
  x.points.push_back({{9, 4}, f.truth.at({9, 4}), "", {}, {}, 0});
  x.points.push_back({{9, 5}, f.truth.at({9, 4}), "", {}, {}, 0});
  const auto file = dir.write("head.fdp", format_xface_fdp(x));
  const auto r =
      fae("calibrate --model builtin:2000 --fdp " + quoted(file) + " -o " + quoted(dir.path() / "out"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "feature point 9.4 left out: on vertex")) << r.out;
  EXPECT_TRUE(has(r.out, "calibrated to 39 feature points")) << r.out;
  Diagnostics diag;
  auto calibrated = load_model(dir.path() / "out" / "model.yaml", diag);
  ASSERT_TRUE(calibrated) << calibrated.error().message;
  Mesh mesh;
  {
    auto m = read_mesh(f.obj, diag);
    ASSERT_TRUE(m) << m.error().message;
    mesh = std::move(*m);
  }
  for (FeaturePointId id : given_points()) {
    if (id == FeaturePointId{4, 5}) continue;
    EXPECT_LE((calibrated->mesh.V.row(calibrated->vertex_of(id)) - mesh.V.row(f.truth.at(id))).norm(),
              1e-6 * f.height)
        << id.str();
  }
}

// A head of quads with texture seams, its eyeballs, teeth and tongue left out: the quad head (another
// generator, mostly quads) written as OBJ with cylindrical texture coordinates, a seam down the
// back (the faces across it take texture coordinates of their own, so the reader splits their
// vertices: one position, two vertices), 35 of its feature points given as positions (in
// millimetres of another origin) with placeholders. `fae semantics` derives 50 FAPs or more and
// `fae model check` passes.
TEST(ForeignHeadQuads, AQuadHeadWithTextureSeamsAndPlaceholdersDerivesAndChecks) {
  const QuadHead head = build_quad_head();
  ASSERT_EQ(head.problem, "");
  const std::set<std::string> gone = {"eye_l",   "eye_r",       "iris_l",      "iris_r", "pupil_l",
                                      "pupil_r", "teeth_upper", "teeth_lower", "tongue"};
  const Eigen::Vector3d shift(120, -40, 300);
  std::string obj = "# quads with a texture seam\n";
  for (const auto& v : head.vertices)
    obj += fmt::format("v {} {} {}\n", v.x() + shift.x(), v.y() + shift.y(), v.z() + shift.z());
  // Texture coordinates per face corner: u from the angle about the vertical axis, v the height.
  double lo = 1e30, hi = -1e30;
  for (const auto& v : head.vertices) lo = std::min(lo, v.y()), hi = std::max(hi, v.y());
  int vt = 0, seam_faces = 0;
  std::string faces;
  int group = -1;
  for (std::size_t f = 0; f < head.faces.size(); ++f) {
    if (gone.count(head.groups[static_cast<std::size_t>(head.face_group[f])])) continue;
    if (head.face_group[f] != group) {
      group = head.face_group[f];
      faces += "g " + head.groups[static_cast<std::size_t>(group)] + "\n";
    }
    std::vector<double> u;
    for (int v : head.faces[f]) {
      const auto& p = head.vertices[static_cast<std::size_t>(v)];
      u.push_back(std::atan2(p.x(), p.z()) / (2 * M_PI) + 0.5);
    }
    const bool across = *std::max_element(u.begin(), u.end()) - *std::min_element(u.begin(), u.end()) > 0.5;
    seam_faces += across;
    faces += "f";
    for (std::size_t k = 0; k < u.size(); ++k) {
      const auto& p = head.vertices[static_cast<std::size_t>(head.faces[f][k])];
      obj += fmt::format("vt {} {}\n", across && u[k] < 0.5 ? u[k] + 1 : u[k], (p.y() - lo) / (hi - lo));
      faces += fmt::format(" {}/{}", head.faces[f][k] + 1, ++vt);
    }
    faces += "\n";
  }
  ASSERT_GT(seam_faces, 0);
  testing::TempDir dir;
  const auto mesh_file = dir.write("quads.obj", obj + faces);
  std::string fp = "# positions, millimetres, another origin\n";
  int given = 0;
  for (const FeaturePointInfo& info : feature_points()) {
    const int slot = feature_point_slot(info.id);
    if (info.id.group == 3 && (info.id.index == 5 || info.id.index == 6)) continue;  // no eyeballs
    if (info.id.group == 6 || (info.id.group == 9 && info.id.index >= 8 && info.id.index <= 11)) continue;
    if (info.id.group == 10 && info.id.index <= 2) continue;  // placeholders below
    const bool core = info.id.group == 8 || info.id == FeaturePointId{2, 1} ||
                      info.id == FeaturePointId{9, 3} || info.id == FeaturePointId{3, 7} ||
                      info.id == FeaturePointId{3, 8};
    if (!core && slot % 2) continue;  // every other point
    const Eigen::Vector3d p =
        head.vertices[static_cast<std::size_t>(head.feature[static_cast<std::size_t>(slot)])] + shift;
    fp += fmt::format("\"{}\": [{}, {}, {}]\n", info.id.str(), p.x(), p.y(), p.z());
    ++given;
  }
  // Placeholders: two ear points on one place.
  const Eigen::Vector3d ear = head.vertices[static_cast<std::size_t>(
                                  head.feature[static_cast<std::size_t>(feature_point_slot({10, 5}))])] +
                              shift;
  fp += fmt::format("\"10.1\": [{}, {}, {}]\n\"10.2\": [{}, {}, {}]\n", ear.x(), ear.y(), ear.z(), ear.x(),
                    ear.y(), ear.z());
  EXPECT_GE(given, 30);
  EXPECT_LE(given, 45);
  const auto points = dir.write("quads_fp.yaml", fp);
  const auto model = dir.path() / "quads.yaml";
  const auto sem =
      fae("semantics " + quoted(mesh_file) + " --feature-points " + quoted(points) + " -o " + quoted(model));
  ASSERT_EQ(sem.code, 0) << sem.out;
  EXPECT_TRUE(has(sem.out, "set aside 10.1")) << sem.out;
  // The eye margin's points not given go onto the border of the eye opening (no eyeballs).
  EXPECT_TRUE(has(sem.out, "on the eye opening's border")) << sem.out;
  Diagnostics diag;
  auto m = load_model(model, diag);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_GT(m->mesh.V.rows(), Eigen::Index(head.vertices.size()) / 2) << "the seam's vertices split";
  int derived = 0;
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) derived += m->fap[static_cast<std::size_t>(n)].defined;
  EXPECT_GE(derived, 50) << sem.out;
  const auto check = fae("model check " + quoted(model));
  EXPECT_EQ(check.code, 0) << check.out;
}

}  // namespace
}  // namespace fae
