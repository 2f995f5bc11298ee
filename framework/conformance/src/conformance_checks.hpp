#pragma once
// The conformance runner's checks (private to the library).
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "fae/animation/animator.hpp"
#include "fae/calibration/calibration.hpp"
#include "fae/calibration/fdp.hpp"
#include "fae/conformance/conformance.hpp"
#include "fae/model/face_model.hpp"
#include "fae/rules/rule_generation.hpp"
#include "fae/rules/sound_mesh.hpp"

namespace fae::conformance {

// A model with its rules for one weighting plugin, and what the checks measure it against.
struct Subject {
  std::string model_spec, weighting;
  FaceModel model;
  RuleSet rules;
  std::unique_ptr<Animator> animator;
  std::unique_ptr<Animator> rules_alone;  // without lip contact: what each rule itself does
  Fapu fapu;
  std::vector<float> neutral;                                // 3 floats a vertex
  std::unique_ptr<SoundMesh> sound_mesh;                     // folds and strain, as rule generation sees them
  std::vector<int> all_faces, all_edges;                     // every face and edge of the mesh
  std::array<std::vector<char>, kFapCount + 1> moved;        // per FAP: domain and carried bodies
  std::array<std::array<double, 2>, kFapCount + 1> exact{};  // per FAP: the rules' exact range
  // An eyeball: its vertices, neutral centre and mean radius; the eyelid vertices with their
  // neutral distance from that centre (a lid may not get nearer than min(radius, that)).
  struct Eye {
    std::vector<int> vertices;
    Eigen::Vector3d centre;
    double radius = 0;
    std::vector<double> lid_distance;  // per lid_vertices entry
  };
  std::vector<Eye> eyes;
  std::vector<int> lid_vertices;  // domains of the eyelid FAPs
  // Inner lip contour pairs (2.2/2.3, 2.6/2.8, 2.7/2.9): upper and lower vertex, neutral gap.
  struct LipPair {
    int upper, lower;
    double gap;
  };
  std::vector<LipPair> lip_pairs;
  std::string label() const { return model_spec + " " + weighting; }
};

// What the sound-face checks found on one frame.
struct Soundness {
  bool finite = true;
  int folds = 0;            // faces folded over their neighbours (and not at neutral)
  int turned = 0;           // faces turned more than 90 degrees from their neutral normal
  double lid_depth = 0;     // deepest lid vertex inside an eyeball (nearer its centre than
                            // min(radius, neutral distance)), of the radius
  double lip_crossing = 0;  // how far an upper inner lip point went below its lower one (beyond
                            // any overlap at neutral), of MNS0
  double strain = 0;        // largest |edge length / neutral length - 1|
};

class Runner {
 public:
  Runner(const Registry& registry, const ConformanceProfile& profile, const ConformanceOptions& options,
         std::function<void(ConformanceLine)> emit);
  Expected<void> run(const ConformanceCase& c);

 private:
  Expected<Subject*> subject(const std::string& model, const std::string& weighting);
  // Runs `check` on every (model, weighting) subject in turn; the first error ends it.
  Expected<void> each_subject(const std::function<Expected<void>(const Subject&)>& check);
  // A model by its spec: one prepared by an earlier check (a calibrated one), or loaded.
  Expected<FaceModel> model(const std::string& spec) const;
  std::vector<std::string> models() const;
  std::vector<std::string> weightings() const;
  void line(const ConformanceCase& c, const std::string& subject, bool pass, std::string figure);

  Expected<void> neutral(const ConformanceCase& c);
  Expected<void> translation(const ConformanceCase& c);
  Expected<void> working_range_exact(const ConformanceCase& c);
  Expected<void> rotation(const ConformanceCase& c);
  Expected<void> outside_domain(const ConformanceCase& c);
  Expected<void> sweep(const ConformanceCase& c);
  Expected<void> corpus(const ConformanceCase& c);
  Expected<void> mirror(const ConformanceCase& c);
  Expected<void> hold(const ConformanceCase& c);
  Expected<void> viseme_blend(const ConformanceCase& c);
  Expected<void> expression_blend(const ConformanceCase& c);
  Expected<void> high_level_full(const ConformanceCase& c);

  // The Calibration profile's checks (calibration_checks.cpp).
  using CalibratedBody = std::function<void(const std::string& subject, const FaceModel& model,
                                            const Fdp& target, const Calibration& result)>;
  Expected<void> each_calibration(const ConformanceCase& c, bool with_projection, const CalibratedBody& body);
  Expected<void> calibration_exact(const ConformanceCase& c);
  Expected<void> calibration_subsets(const ConformanceCase& c);
  Expected<void> calibration_inversion(const ConformanceCase& c);
  Expected<void> calibration_distortion(const ConformanceCase& c);
  Expected<void> calibration_rigid(const ConformanceCase& c);
  Expected<void> calibration_eyeballs(const ConformanceCase& c);
  Expected<void> calibration_texture(const ConformanceCase& c);
  Expected<void> calibration_simple(const ConformanceCase& c);
  Expected<void> calibration_degenerate(const ConformanceCase& c);
  std::vector<std::vector<std::string>> kernel_sets() const;

  // The Calibration profile's FIT cases (fit_checks.cpp), each on every fit plugin that
  // evaluates tables (kFitEvaluatesTables).
  Expected<void> each_table_plugin(const ConformanceCase& c,
                                   const std::function<Expected<void>(const std::string& id)>& check);
  Expected<void> fit_hand_worked(const ConformanceCase& c);  // the case's check names the table
  Expected<void> fit_refused(const ConformanceCase& c);
  Expected<void> fit_shipped_corpus(const ConformanceCase& c);

  const Registry& registry_;
  const ConformanceProfile& profile_;
  const ConformanceOptions& options_;
  std::function<void(ConformanceLine)> emit_;
  std::map<std::string, std::unique_ptr<Subject>> subjects_;
  // Models a check made or loaded (calibrated ones, and the ones they started from), by spec:
  // subject() takes them before loading, and
  // models() returns model_override_ when it is set.
  std::map<std::string, FaceModel> prepared_;
  std::vector<std::string> model_override_;
  std::map<std::string, Fdp> targets_;  // built-in calibration targets made so far, by name
};

Soundness soundness(const Subject& s, std::span<const float> positions, const FapValues& values);
// Sound within a case's bounds (strain, lips_tolerance, eyelid_tolerance).
bool sound(const Soundness& q, const ConformanceCase& c);
std::string describe(const Soundness& q);

}  // namespace fae::conformance
