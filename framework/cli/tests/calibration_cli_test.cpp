// `fae fdp extract`, `fae fdp targets`, `fae calibrate` and `fae decode --fdp` as a user runs
// them: files written and loadable, reports, exit codes (0 success, 1 bad input, 2 bad usage).
#include <gtest/gtest.h>

#include "fae/calibration/fdp.hpp"
#include "fae/model/model_io.hpp"
#include "testing.hpp"

namespace fae {
namespace {

using Run = testing::CommandRun;
using testing::has;

Run fae(const std::string& args) { return testing::run_command(std::string(FAE_EXE) + " " + args); }

TEST(CalibrationCli, FdpExtractOfAModelAndOfATarget) {
  testing::TempDir tmp;
  const std::string model_fdp = (tmp.path() / "head.yaml").string();
  auto r = fae("fdp extract builtin:2000 -o " + model_fdp);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "84 feature points")) << r.out;
  auto fdp = read_fdp(model_fdp);
  ASSERT_TRUE(fdp) << fdp.error().message;
  EXPECT_EQ(fdp->points.size(), 84u);
  EXPECT_FALSE(fdp->has_texture());

  const std::string target = (tmp.path() / "t" / "broad.yaml").string();
  r = fae("fdp extract --target broad --texture-size 128 -o " + target);
  ASSERT_EQ(r.code, 0) << r.out;
  auto t = read_fdp(target);
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_TRUE(t->has_texture());
  EXPECT_EQ(t->texture, std::filesystem::path("broad.png"));
  EXPECT_TRUE(std::filesystem::exists(t->texture_path())) << t->texture_path();

  r = fae("fdp targets");
  EXPECT_EQ(r.code, 0);
  for (const char* name : {"broad", "narrow", "long_nose", "close_set", "full_lips", "extreme", "quad"})
    EXPECT_TRUE(has(r.out, name)) << r.out;
  EXPECT_EQ(fae("fdp extract --target martian -o " + target).code, 2);
  EXPECT_EQ(fae("fdp extract").code, 2);
}

TEST(CalibrationCli, CalibrateWritesAModelThatChecksAndDecodes) {
  testing::TempDir tmp;
  const std::string fdp = (tmp.path() / "broad.yaml").string();
  ASSERT_EQ(fae("fdp extract --target broad --texture-size 64 -o " + fdp).code, 0);
  const std::string dir = (tmp.path() / "out").string();
  auto r = fae("calibrate --model builtin:2000 --fdp " + fdp + " -o " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "calibrated to 84 feature points")) << r.out;
  EXPECT_TRUE(has(r.out, "0 UV folds")) << r.out;
  EXPECT_TRUE(std::filesystem::exists(tmp.path() / "out" / "texture.png"));
  Diagnostics diag;
  auto model = load_model(tmp.path() / "out" / "model.yaml", diag);
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(model->mesh.has_uv());
  auto target = read_fdp(fdp);
  ASSERT_TRUE(target);
  for (const FdpPoint& p : target->points)  // OBJ keeps every double
    EXPECT_LE((model->mesh.V.row(model->vertex_of(p.id)).transpose() - p.position).norm(), 1e-6 * 300)
        << p.id.str();

  auto check = fae("model check " + dir + "/model.yaml");
  EXPECT_EQ(check.code, 0) << check.out;
  EXPECT_TRUE(has(check.out, "model check passed")) << check.out;
  auto render = fae("render " + dir + "/model.yaml --texture " + dir +
                    "/texture.png --width 64 --height 64 -o " + dir + "/front.png");
  EXPECT_EQ(render.code, 0) << render.out;
  auto decode = fae("decode --model " + dir +
                    "/model.yaml --frames 2 --obj --no-png --no-sheet --no-mp4 --no-gltf -o " + dir + "/dec");
  EXPECT_EQ(decode.code, 0) << decode.out;
  EXPECT_TRUE(std::filesystem::exists(tmp.path() / "out" / "dec" / "obj"));
}

TEST(CalibrationCli, KernelsLevelsAndTargets) {
  testing::TempDir tmp;
  const std::string dir = (tmp.path() / "o").string();
  auto r =
      fae("calibrate --model builtin:2000 --fdp target:extreme --kernel linear --single-level -o " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "1 level,")) << r.out;
  r = fae("calibrate --model quad --fdp target:narrow --levels 3 --no-texture -o " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "3 levels")) << r.out;
  EXPECT_FALSE(has(r.out, "texture:")) << r.out;
  EXPECT_EQ(fae("calibrate --fdp target:extreme --single-level --levels 2 -o " + dir).code, 2);
  EXPECT_EQ(fae("calibrate --fdp target:extreme --kernel nope -o " + dir).code, 1);
}

TEST(CalibrationCli, BadFdpsExitWith1AndSayWhere) {
  testing::TempDir tmp;
  const auto bad = tmp.write("bad.yaml", "fdp: 1\nfeature_points:\n  2.1: [0, 0, 0]\n  2.1: [1, 0, 0]\n");
  auto r = fae("calibrate --fdp " + bad.string() + " -o " + (tmp.path() / "o").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(has(r.out, "bad.yaml:4: feature point 2.1 given twice (first on line 3)")) << r.out;
  const auto flat = tmp.write("flat.yaml",
                              "feature_points:\n  2.1: [0, -100, 0]\n  3.5: [30, 0, 0]\n  3.6: [-30, 0, 0]\n"
                              "  9.3: [0, -40, 0]\n  11.4: [0, 90, 0]\n");
  r = fae("calibrate --model builtin:2000 --fdp " + flat.string() + " -o " + (tmp.path() / "o").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(has(r.out, "lie on one plane")) << r.out;
  r = fae("calibrate --fdp " + (tmp.path() / "missing.yaml").string() + " -o " + (tmp.path() / "o").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(has(r.out, "missing.yaml: cannot open")) << r.out;
}

TEST(CalibrationCli, DecodeWithAnFdpCalibratesFirst) {
  testing::TempDir tmp;
  auto r = fae(
      "decode --model builtin:2000 --fdp target:quad --frames 2 --no-png --no-sheet --no-mp4 --no-gltf -o " +
      (tmp.path() / "d").string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "decoded 2 frames")) << r.out;
  r = fae("decode --model builtin:2000 --fdp " + (tmp.path() / "none.yaml").string() + " --frames 1 -o " +
          (tmp.path() / "d").string());
  EXPECT_EQ(r.code, 1) << r.out;
}

}  // namespace
}  // namespace fae
