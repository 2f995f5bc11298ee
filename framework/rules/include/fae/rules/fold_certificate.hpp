#pragma once
// The fold certificate: how far a rule can go, alone, before a face of the mesh turns over, in
// closed form instead of a sweep (docs/movements.md, "The certificate").
//
// A face folds when its normal turns more than 90 degrees from its neutral normal n0. Along n0,
// a face's doubled area is A(F) = n0 . ((p_b - p_a) x (p_c - p_a)) at FAP value F. Within one
// interval of a displacement rule every vertex moves linearly in F, so A is a quadratic in F
// there (linear when the face's vertices move in one direction, as translate_axis's do: the
// quadratic term is n0 . (g1 x g2) with g1, g2 parallel); the first value, outward from 0, where
// A falls to margin x A(0) is a root, found per face and interval with one square root. The
// certified range is where no face of the rule reaches it.
//
// A rotation rule turns a face's vertices about one axis by angles linear in F per interval; a
// face whose vertices turn together turns rigidly and does not fold. The others are measured
// against their neutral normal turned by the mean of their vertices' angles (the margin), and
// against their neutral normal itself (within 75 degrees of it), sampled along F (64 values
// a side, each failure bisected), as is the suites' neighbour test over the range found. Both
// samplings read only the faces that bounds over the range (FaceBound, TurnAngles) leave room to
// fail: the others pass at every value.
#include <array>
#include <vector>

#include "fae/mesh/mesh.hpp"
#include "fae/rules/rule.hpp"
#include "fae/rules/sound_mesh.hpp"

namespace fae {

struct FoldOptions {
  // A face may keep, along its neutral normal, no less than this fraction of its neutral area:
  // the head-room for FAPs sent together and for the neighbour test.
  double margin = 0.2;
  int rotation_samples = 64;  // values a side where a rotation rule is sampled
  // Values a side where the range found is sampled with the suites' neighbour test (a face whose
  // normal opposes the sum of its neighbours': fae/rules/sound_mesh.hpp), which the area misses
  // at a crease; 0: not.
  int neighbour_samples = 16;
};

struct CertifiedRange {
  double low = 0, high = 0;  // no face of the rule reaches the margin between them
  int face_low = -1;         // the face that limits each side; -1 when none does within the search
  int face_high = -1;
  bool neighbour_low = false, neighbour_high = false;  // the neighbour test limits that side instead
};

// What bounds one face of a displacement rule over every value on one side of 0 up to an end,
// whatever other FAPs sent with it do: the certificate's neighbour test samples, and a joint's
// rays read (fae/rules/joint_limit.hpp), only the faces these bounds leave room to fold. Along the face's
// neutral unit normal n0 its doubled area is A = n0 . ((E1 + G1) x (E2 + G2)), E1, E2 its neutral edges from
// its first vertex and G1, G2 what the FAPs together add to them, each the sum of what each FAP adds: A is
// the neutral area plus each FAP's change of it alone plus, per two FAPs j != k, n0 . (G1_j x G2_k), at most
// |G1_j across n0| |G2_k across n0| in size; and E1 x E2 changes by at most |E1| G2 + G1 |E2| + G1 G2
// (G1, G2 the largest |G1|, |G2| summed over the FAPs), which turns the normal by at most the
// arcsine of that over |E1 x E2|.
// The room the bounds keep above what they bound, far above the certificate's rounding (relative to a
// face's area; absolute in a sum of cosines).
inline constexpr double kBoundSlack = 1e-6;
struct FaceBound {
  double drop = 0;        // the least change of A by the rule alone (<= 0)
  double t1 = 0, t2 = 0;  // the largest |G1|, |G2| across n0
  double c1 = 0, c2 = 0;  // the largest |G1|, |G2|
};
// Face f's bounds for values from 0 to `end`, its vertices' indices in the rule in `slot` (-1: not
// in it, not moved).
FaceBound face_bound(const Rule& rule, const Mesh& mesh, int f, const std::array<int, 3>& slot, double end);

// The neutral mesh's faces around each vertex, its normals and areas, for the certificate.
class FoldCertifier {
 public:
  explicit FoldCertifier(const Mesh& neutral);

  // The certified range of one rule alone, searched over [search_low, search_high] (<= 0 <= ).
  CertifiedRange certify(const Rule& rule, double search_low, double search_high,
                         const FoldOptions& options = {}) const;
  // The same over the given faces only (sorted; each with its vertices, in the rule or not).
  CertifiedRange certify(const Rule& rule, const std::vector<int>& faces, double search_low,
                         double search_high, const FoldOptions& options = {}) const;
  // The same with the area read over `faces` and the neighbour test over `tested` (sorted; the
  // rule moving every vertex their neighbours have that moves), where a caller has shown the
  // others cannot fold (the joints' box bounds: fae/rules/joint_limit.hpp).
  CertifiedRange certify(const Rule& rule, const std::vector<int>& faces, const std::vector<int>& tested,
                         double search_low, double search_high, const FoldOptions& options = {}) const;

  const Mesh& mesh() const { return mesh_; }
  const SoundMesh& sound() const { return sound_; }
  // Face f's doubled neutral area, |(p_b - p_a) x (p_c - p_a)|.
  double area0(int f) const { return area0_[static_cast<std::size_t>(f)]; }

  // How far face f's normal can turn when its edges E1, E2 change by at most g1, g2 (FaceBound's c1,
  // c2, summed over the FAPs sent together): the arcsine of |E1| g2 + g1 |E2| + g1 g2 over |E1 x E2|,
  // or pi where that reaches |E1 x E2| (or the face is degenerate).
  double turn_bound(int f, double g1, double g2) const;
  // Whether face f passes the neighbour test whatever its and its neighbours' normals do within
  // `turn` (per mesh face; 0 for a face that does not move): the sum of the cosines of their neutral
  // angles to it widened by both turns stays above 0 with room far above rounding. A face the test
  // passes over (SoundMesh::left_out) passes.
  bool keeps_neighbours(int f, const std::vector<double>& turn) const;

  // A turn's vertices each turn about one axis by an angle piecewise linear in the value: a face's
  // vertices turned by the mean of their angles is the face turned rigidly, and each vertex is off
  // that by its angle's difference from the mean times its distance from the axis at most, so the
  // face's edges change from the rigid turn's by at most what that gives (turn_bound: its normal is
  // within that of its neutral normal turned by its mean angle). Two neighbours' normals are then
  // apart by at most their neutral angle, both turns and the difference of their mean angles (the
  // rigid turns are about one axis). Every difference is piecewise linear in the value, largest at
  // a border or an end: the values TurnAngles reads, between two values.
  class TurnAngles {
   public:
    TurnAngles(const Rule& rule, double low, double high);
    struct Offsets {
      std::array<double, 3> off{};  // each corner's largest |angle - the face's mean angle|
    };
    Offsets offsets(const std::array<int, 3>& corners) const;  // corners: rule indices, -1 none
    // The largest difference of two faces' mean angles.
    double apart(const std::array<int, 3>& f, const std::array<int, 3>& g) const;
    double radius(const Eigen::Vector3d& p) const;  // p's distance from the axis

   private:
    double scale_of(int q) const { return q < 0 ? 0.0 : rule_.table[static_cast<std::size_t>(q)]; }
    double angle(int q, std::size_t s) const {
      if (q < 0) return 0.0;
      return separable_ ? scale_of(q) * profile_turn_[s]
                        : angle_[static_cast<std::size_t>(q) * values_.size() + s];
    }
    const Rule& rule_;
    Eigen::Vector3d axis_, pivot_;
    bool separable_;
    std::vector<double> values_, profile_turn_, angle_;
    double rounding(const std::array<int, 3>& corners) const;  // a separable rule's float entries' error
    double most_turn_ = 0,
           most_size_ = 0;  // a separable rule's largest |profile turn|, and of its parts' sizes
  };

 private:
  // The faces touching any of the rule's vertices, and each vertex's index in the rule (-1: none).
  void touched(const Rule& rule, std::vector<int>& faces) const;
  CertifiedRange certify_displacement(const Rule& rule, const std::vector<int>& faces, double search_low,
                                      double search_high, double margin) const;
  CertifiedRange certify_rotation(const Rule& rule, const std::vector<int>& faces, double search_low,
                                  double search_high, const FoldOptions& options) const;
  // Narrows each side of `range` to where the neighbour test of the faces `tested` holds at its
  // samples.
  void neighbour_test(const Rule& rule, const std::vector<int>& tested, const FoldOptions& options,
                      CertifiedRange& range) const;
  // The faces of `tested` that the rule's bounds over `range` leave room to fold by the neighbour
  // test (the rule's vertices in slot_; `faces`: every face they touch).
  std::vector<int> may_fold(const Rule& rule, const std::vector<int>& faces, const std::vector<int>& tested,
                            const CertifiedRange& range) const;
  std::vector<int> may_fold_turning(const Rule& rule, const std::vector<int>& faces,
                                    const std::vector<int>& tested, const CertifiedRange& range) const;
  // turn_bound of face f's edges off its rigid turn.
  double face_turn(const TurnAngles& angles, int f) const;
  std::array<int, 3> corners(int f) const;  // face f's vertices' indices in the rule (slot_)
  // keeps_neighbours with `apart(f, g)` bounding how much further apart two neighbours' normals
  // turn than their own turns say (a turn's faces turn rigidly by different angles).
  template <class Apart>
  bool keeps_neighbours(int f, const std::vector<double>& turn, Apart apart) const;

  const Mesh& mesh_;
  std::vector<int> vertex_face_offsets_, vertex_faces_;
  std::vector<Eigen::Vector3d> cross0_;   // each face's (p_b - p_a) x (p_c - p_a) at neutral
  std::vector<double> area0_;             // its norm
  std::vector<Eigen::Vector3d> normal0_;  // and direction (0 for a degenerate face)
  mutable std::vector<int> slot_;         // vertex -> its index in the rule being certified, or -1
  SoundMesh sound_;
  mutable MatrixX3d posed_;              // neutral but for the rule being sampled
  std::vector<double> neighbour_angle_;  // each face's neutral angle to each neighbour, as sound_ lists them
  std::vector<std::array<double, 2>> edge_;  // each face's |E1|, |E2| at neutral
  mutable std::vector<double> turn_;         // may_fold's scratch: a bound per face, 0 but for its faces
};

// The first t in [0, length] where alpha + beta t + gamma t^2 <= threshold (alpha > threshold),
// or a negative value when there is none: the certificate's root, exposed for its test.
double first_crossing(double alpha, double beta, double gamma, double threshold, double length);

}  // namespace fae
