// A head FAE did not make (quad_head.cpp: another generator, mostly quads, another vertex order),
// written scaled by 1000 and turned so that its up is +z and its front -y, with its feature points
// given only as positions: `fae semantics` derives every body and FAP from it, `fae model check`
// passes with the FAPU ratios of the unturned, unscaled head, loading the model puts it back in the
// standard frame, and bad feature-point files are rejected with the file, line and problem.
#include <gtest/gtest.h>

#include <memory>
#include <set>

#include <fmt/format.h>

#include "fae/model/model_io.hpp"
#include "fae/model/quad_head.hpp"
#include "testing.hpp"

namespace fae {
namespace {

using FaeRun = testing::CommandRun;
using testing::has;

FaeRun fae(const std::string& args) { return testing::run_command(std::string(FAE_EXE) + " " + args); }

std::string quoted(const std::filesystem::path& p) { return fmt::format("'{}'", p.string()); }

FeaturePointId fp(int group, int index) {
  return {static_cast<std::uint8_t>(group), static_cast<std::uint8_t>(index)};
}

// The lines of `fae model check` output that give a FAPU ratio ("ok    ES0/MW0   1.323 (...)").
std::vector<std::string> ratio_lines(const std::string& out) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < out.size()) {
    std::size_t end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    const std::string line = out.substr(start, end - start);
    for (const char* name : {"ES0/MW0", "ENS0/MNS0", "IRISD0/ES0"})
      if (has(line, name)) lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

// The head written twice into a temporary directory: turned and scaled by 1000 (quad.obj,
// quad_fp.yaml), and as generated (plain.obj, plain_fp.yaml); `fae semantics` run on both.
class ThirdPartyModel : public ::testing::Test {
 protected:
  static constexpr double kScale = 1000;

  static void SetUpTestSuite() {
    head_ = std::make_unique<QuadHead>(build_quad_head());
    dir_ = std::make_unique<testing::TempDir>();
    const QuadHeadFrame turned{kScale, true}, plain{};
    dir_->write("quad.obj", quad_head_obj(*head_, turned));
    dir_->write("quad_fp.yaml", quad_head_feature_points(*head_, turned));
    dir_->write("plain.obj", quad_head_obj(*head_, plain));
    dir_->write("plain_fp.yaml", quad_head_feature_points(*head_, plain));
    semantics_ =
        std::make_unique<FaeRun>(fae("semantics " + quoted(path("quad.obj")) + " --feature-points " +
                                     quoted(path("quad_fp.yaml")) + " -o " + quoted(path("model.yaml"))));
    plain_semantics_ = std::make_unique<FaeRun>(fae("semantics " + quoted(path("plain.obj")) +
                                                    " --feature-points " + quoted(path("plain_fp.yaml")) +
                                                    " -o " + quoted(path("plain_model.yaml"))));
  }
  static void TearDownTestSuite() {
    semantics_.reset();
    plain_semantics_.reset();
    dir_.reset();
    head_.reset();
  }

  static std::filesystem::path path(const std::string& name) { return dir_->path() / name; }
  static int vertex(FeaturePointId id) {
    return head_->feature[static_cast<std::size_t>(feature_point_slot(id))];
  }
  // The vertices of the generator's faces in the named groups, sorted.
  static std::vector<int> group_vertices(std::initializer_list<const char*> names) {
    std::set<int> wanted_groups, out;
    for (std::size_t g = 0; g < head_->groups.size(); ++g)
      for (const char* n : names)
        if (head_->groups[g] == n) wanted_groups.insert(static_cast<int>(g));
    for (std::size_t f = 0; f < head_->faces.size(); ++f)
      if (wanted_groups.count(head_->face_group[f]))
        for (int v : head_->faces[f]) out.insert(v);
    return {out.begin(), out.end()};
  }
  static FaceModel load(const std::string& name) {
    Diagnostics diag;
    auto model = load_model(path(name), diag);
    EXPECT_TRUE(model.has_value()) << (model ? "" : model.error().message);
    return model ? std::move(*model) : FaceModel{};
  }

  static std::unique_ptr<QuadHead> head_;
  static std::unique_ptr<testing::TempDir> dir_;
  static std::unique_ptr<FaeRun> semantics_, plain_semantics_;
};
std::unique_ptr<QuadHead> ThirdPartyModel::head_;
std::unique_ptr<testing::TempDir> ThirdPartyModel::dir_;
std::unique_ptr<FaeRun> ThirdPartyModel::semantics_, ThirdPartyModel::plain_semantics_;

TEST_F(ThirdPartyModel, TheGeneratorMakesACoarseQuadHeadWithEveryFeaturePointOnItsOwnVertex) {
  const QuadHead& h = *head_;
  EXPECT_EQ(h.problem, "");
  EXPECT_GE(h.vertices.size(), 1500u);
  EXPECT_LE(h.vertices.size(), 3000u);
  std::size_t quads = 0;
  for (const auto& f : h.faces) {
    EXPECT_TRUE(f.size() == 3 || f.size() == 4) << f.size() << " sides";
    quads += f.size() == 4;
  }
  EXPECT_GT(double(quads), 0.85 * double(h.faces.size())) << quads << " quads of " << h.faces.size();
  std::set<int> distinct;
  for (const FeaturePointInfo& info : feature_points()) {
    const int v = vertex(info.id);
    ASSERT_GE(v, 0) << info.id.str();
    ASSERT_LT(v, static_cast<int>(h.vertices.size())) << info.id.str();
    distinct.insert(v);
  }
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kFeaturePointCount));
  // The mouth is a slit: the lips' middles are different vertices, less than a millimetre apart.
  const double lips = (h.vertices[static_cast<std::size_t>(vertex(fp(2, 2)))] -
                       h.vertices[static_cast<std::size_t>(vertex(fp(2, 3)))])
                          .norm();
  EXPECT_GT(lips, 0.0);
  EXPECT_LT(lips, 1.0);
}

TEST_F(ThirdPartyModel, SemanticsDerivesEveryBodyAndEveryFap) {
  ASSERT_EQ(semantics_->code, 0) << semantics_->out;
  EXPECT_TRUE(has(semantics_->out, "wrote " + path("model.yaml").string())) << semantics_->out;
  EXPECT_FALSE(has(semantics_->out, "not derived")) << semantics_->out;
  EXPECT_FALSE(has(semantics_->out, "is on the skin")) << semantics_->out;
  const FaceModel model = load("model.yaml");

  // Each body is exactly the closed piece the generator made for it.
  const std::pair<const char*, std::vector<int>> bodies[] = {
      {"eye_l", group_vertices({"eye_l", "iris_l", "pupil_l"})},
      {"eye_r", group_vertices({"eye_r", "iris_r", "pupil_r"})},
      {"teeth_upper", group_vertices({"teeth_upper"})},
      {"teeth_lower", group_vertices({"teeth_lower"})},
      {"tongue", group_vertices({"tongue"})},
      {"spine", group_vertices({"spine"})}};
  for (const auto& [name, vertices] : bodies) {
    const RigidPart* body = model.rigid_part(name);
    ASSERT_NE(body, nullptr) << name << " not derived:\n" << semantics_->out;
    EXPECT_EQ(body->vertices, vertices) << name;
    EXPECT_EQ(body->rigid, std::string(name) != "tongue") << name;
  }
  // The eyes turn about their sphere's centre (generated at z = 70 mm, so 70000 here).
  const Eigen::Vector3d eye_centre = kScale * head_->vertices[static_cast<std::size_t>(vertex(fp(3, 5)))] -
                                     Eigen::Vector3d(0, 0, 12 * kScale);
  EXPECT_LT((model.rigid_part("eye_l")->pivot - eye_centre).norm(), 1e-6 * kScale);

  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    const FapSemantics& s = model.fap[static_cast<std::size_t>(n)];
    EXPECT_TRUE(s.defined) << "FAP " << n;
    EXPECT_TRUE(
        std::binary_search(s.domain.begin(), s.domain.end(), model.vertex_of(fap_info(n).feature_point)))
        << "FAP " << n << " domain does not hold its feature point";
  }
  // The slits keep the lips and lids apart: each FAP moves its own side only.
  auto moves = [&](int fap, FeaturePointId id) {
    const auto& d = model.fap[static_cast<std::size_t>(fap)].domain;
    return std::binary_search(d.begin(), d.end(), model.vertex_of(id));
  };
  EXPECT_TRUE(moves(4, fp(2, 2)));
  EXPECT_FALSE(moves(4, fp(2, 3)));
  EXPECT_TRUE(moves(5, fp(2, 3)));
  EXPECT_FALSE(moves(5, fp(2, 2)));
  EXPECT_TRUE(moves(3, fp(2, 10)));  // the jaw takes the chin, not the upper lip
  EXPECT_FALSE(moves(3, fp(2, 2)));
  EXPECT_TRUE(moves(19, fp(3, 1)));
  EXPECT_FALSE(moves(19, fp(3, 3)));
  EXPECT_TRUE(moves(21, fp(3, 3)));
  EXPECT_FALSE(moves(21, fp(3, 1)));
  // An ear's FAPs move that ear alone, and the jaw carries the lower teeth and the tongue.
  EXPECT_EQ(model.fap[65].domain, group_vertices({"ear_l"}));
  EXPECT_EQ(model.fap[66].domain, group_vertices({"ear_r"}));
  EXPECT_EQ(model.fap[3].carries, (std::vector<std::string>{"teeth_lower", "tongue"}));
}

TEST_F(ThirdPartyModel, ModelCheckPassesWithTheFapuRatiosOfTheUnturnedUnscaledHead) {
  ASSERT_EQ(semantics_->code, 0) << semantics_->out;
  ASSERT_EQ(plain_semantics_->code, 0) << plain_semantics_->out;
  const FaeRun check = fae("model check " + quoted(path("model.yaml")));
  EXPECT_EQ(check.code, 0) << check.out;
  EXPECT_TRUE(has(check.out, "model check passed")) << check.out;
  const FaeRun plain = fae("model check " + quoted(path("plain_model.yaml")));
  EXPECT_EQ(plain.code, 0) << plain.out;
  const auto ratios = ratio_lines(check.out);
  EXPECT_EQ(ratios.size(), 3u) << check.out;
  EXPECT_EQ(ratios, ratio_lines(plain.out));

  // FAE assumes no size: every base distance is exactly 1000 times the unscaled one.
  const auto fapu = load("model.yaml").fapu(), plain_fapu = load("plain_model.yaml").fapu();
  ASSERT_TRUE(fapu.has_value() && plain_fapu.has_value());
  const std::pair<double, double> distances[] = {{fapu->irisd0, plain_fapu->irisd0},
                                                 {fapu->es0, plain_fapu->es0},
                                                 {fapu->ens0, plain_fapu->ens0},
                                                 {fapu->mns0, plain_fapu->mns0},
                                                 {fapu->mw0, plain_fapu->mw0}};
  for (const auto& [scaled, unscaled] : distances) {
    EXPECT_GT(unscaled, 0);
    EXPECT_NEAR(scaled / unscaled, kScale, 1e-9 * kScale);
  }
}

TEST_F(ThirdPartyModel, LoadingTheModelTurnsTheMeshIntoTheStandardFrame) {
  ASSERT_EQ(semantics_->code, 0) << semantics_->out;
  const FaceModel model = load("model.yaml");
  ASSERT_EQ(model.mesh.V.rows(), static_cast<Eigen::Index>(head_->vertices.size()));
  auto at = [&](FeaturePointId id) { return model.feature_point(id).value_or(Eigen::Vector3d::Zero()); };
  EXPECT_GT(at(fp(3, 5)).x(), at(fp(3, 6)).x());   // the face's left is +x
  EXPECT_GT(at(fp(11, 4)).y(), at(fp(2, 1)).y());  // up is +y
  EXPECT_GT(at(fp(9, 3)).z(), at(fp(7, 1)).z());   // the front is +z
  // Every vertex is where the generator put it, times the scale.
  double worst = 0;
  for (std::size_t v = 0; v < head_->vertices.size(); ++v)
    worst = std::max(
        worst,
        (model.mesh.V.row(static_cast<Eigen::Index>(v)).transpose() - kScale * head_->vertices[v]).norm());
  EXPECT_LT(worst, 1e-9 * kScale);
  // The feature points are the vertices their positions named.
  for (const FeaturePointInfo& info : feature_points()) EXPECT_EQ(model.vertex_of(info.id), vertex(info.id));
}

TEST_F(ThirdPartyModel, BadFeaturePointFilesGiveTheFileLineAndProblem) {
  const std::string good = testing::read_file(path("quad_fp.yaml"));
  ASSERT_FALSE(good.empty());
  // Lines of the good file: 1 the orientation, then the feature points in standard order (2.1 on
  // line 2, 2.2 on 3, 2.3 on 4), 85 in all.
  auto line_of = [&](const std::string& key) {
    const std::size_t at = good.find("\n" + key + ": ");
    return at == std::string::npos ? std::string() : good.substr(at + 1, good.find('\n', at + 1) - at - 1);
  };
  auto replace = [&](const std::string& key, const std::string& with) {
    std::string text = good;
    const std::string old = line_of(key);
    text.replace(text.find(old), old.size(), with);
    return text;
  };
  const std::string position_of_2_2 = line_of("2.2").substr(5);
  struct Case {
    const char* file;
    std::string text;
    std::string expected;  // after "<file>:"
    const char* flags = "";
  };
  const Case cases[] = {
      {"unknown.yaml", good + "12.1: [0, 0, 0]\n", "86: '12.1' is not an MPEG-4 feature point"},
      {"same_vertex.yaml", replace("2.3", "2.3: " + position_of_2_2),
       fmt::format("4: feature points 2.2 and 2.3 are the same vertex {}", vertex(fp(2, 2))), " --strict"},
      {"orientation.yaml", "orientation: {up: +z, front: +z}" + good.substr(good.find('\n')),
       "1: orientation: up '+z' and front '+z' must be different axes"},
      {"out_of_range.yaml", replace("2.1", fmt::format("2.1: {}", head_->vertices.size())),
       fmt::format("2: feature point 2.1: vertex {} is not in the mesh (it has {} vertices)",
                   head_->vertices.size(), head_->vertices.size())},
  };
  ASSERT_EQ(position_of_2_2.front(), '[');
  for (const Case& c : cases) {
    const auto file = dir_->write(c.file, c.text);
    const FaeRun r = fae("semantics " + quoted(path("quad.obj")) + c.flags + " --feature-points " +
                         quoted(file) + " -o " + quoted(path("bad_model.yaml")));
    EXPECT_EQ(r.code, 1) << c.file << ":\n" << r.out;
    EXPECT_TRUE(has(r.out, file.string() + ":" + c.expected)) << c.file << ":\n" << r.out;
    EXPECT_FALSE(std::filesystem::exists(path("bad_model.yaml"))) << c.file;
  }
  // Without --strict, two points on one vertex are placeholders: both set aside with a warning
  // naming the file and line, then estimated.
  const auto file = dir_->write("same_vertex.yaml", replace("2.3", "2.3: " + position_of_2_2));
  const FaeRun r = fae("semantics " + quoted(path("quad.obj")) + " --feature-points " + quoted(file) +
                       " -o " + quoted(path("tolerant_model.yaml")));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, file.string() + ":4: feature point 2.3 set aside: on vertex")) << r.out;
  EXPECT_TRUE(has(r.out, file.string() + ":3: feature point 2.2 set aside: on vertex")) << r.out;
  EXPECT_TRUE(has(r.out, "estimated 2.2 at vertex")) << r.out;
  EXPECT_TRUE(has(r.out, "estimated 2.3 at vertex")) << r.out;
}

}  // namespace
}  // namespace fae
