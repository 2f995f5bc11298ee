#pragma once
// FAE's default semantics per FAP, and their derivation from a mesh and its feature points.
//
// Each FAP's domain is described by a rule in terms of feature points only: which connected
// piece of the mesh it lies on (the piece holding its feature point, or all of them), how far
// from the feature point it reaches (a multiple of a distance between two feature points, or
// of a FAPU base distance), and up to two planes through feature points that it does not
// cross (the lip line, the eye line, the midline). The domain is then the set of vertices
// within that reach, inside the planes, connected to the feature point through the mesh's
// edges. Derivation applies the rules knowing only the mesh and its feature points; the
// built-in head applies them with what its builder knows besides (which parts each FAP may
// move).
#include <array>
#include <span>
#include <string>
#include <vector>

#include "fae/core/diagnostics.hpp"
#include "fae/mesh/mesh_topology.hpp"
#include "fae/model/face_model.hpp"

namespace fae {

enum class DomainKind {
  disc,        // vertices of the feature point's piece within the reach
  piece,       // the whole connected piece holding the feature point (eyeball, tongue, ear)
  everything,  // every vertex (head rotation)
};

// A plane through feature points: `a` and `b` span it with `direction` ("x", "y" or "z"); the
// domain keeps the side where `keep` (a feature point) lies.
struct PlaneRule {
  FeaturePointId a, b;
  char direction = 'z';
  FeaturePointId keep;
  bool valid() const { return a.valid(); }
};

struct FapRule {
  int fap = 0;
  const char* movement = "";  // default movement plugin id
  DomainKind kind = DomainKind::disc;
  // Reach = factor * |from - to|, or factor * the FAPU base distance `unit` when set.
  FeaturePointId reach_from, reach_to;
  FapuKind unit = FapuKind::none;
  double factor = 1.0;
  std::array<PlaneRule, 2> planes{};
  std::array<FeaturePointId, 4> bounds{};  // bounding feature points (weighting)
  std::array<const char*, 2> carries{};    // rigid parts the FAP moves with it
};

// The rule of FAP n (3..68); FAP 1 and 2 (visemes, expressions) have none.
const FapRule* fap_rule(int fap);
std::span<const FapRule> fap_rules();

struct DeriveReport {
  std::vector<std::string> derived;  // what was filled in, one line each
  std::vector<std::string> kept;     // what the model already defined and was kept
  // FAPs of parts the head does not have (eyeballs 23 .. 30 without eyeballs, tongue 43 .. 47
  // without a tongue): left out, not an error; a stream sending them still decodes.
  std::vector<int> not_applicable;
  std::vector<std::string> not_applicable_why;  // one line each, as not_applicable
};

// Whether FAP n moves a part of its own (an eyeball, the tongue): a body apart from the skin
// holding its feature point. Such a FAP does not apply to a head without that part.
bool fap_needs_body(int fap);

// Fills what the model does not define: its bodies — the connected pieces at the eyes (3.5, 3.6),
// the teeth (9.10, 9.11) and the spine (7.1), rigid, each turning about its centroid (a sphere's
// centre for the eyes), and the tongue's piece (6.1), not rigid — and, for every FAP, its domain, bounds and
// movement from fap_rule(). Values already in the model win. Errors name a missing feature point a rule
// needs.
Expected<DeriveReport> derive_semantics(FaceModel& model);

// The domain a disc rule gives: vertices within the rule's reach of its feature point (straight
// line), inside its planes, for which `allowed` is true, and connected to the feature point
// through mesh edges between such vertices. Sorted.
Expected<std::vector<int>> disc_domain(const FaceModel& model, const FapRule& rule,
                                       const VertexAdjacency& adjacency, const std::vector<char>& allowed);

// The farthest FAP n's derived domain may reach from its feature point, in ES0: the jaw's region
// (FAPs 3, 14, 15) 2.5, an ear's (65 .. 68) 1.3, every other 1.0 — about 1.3 to 1.5 times the
// most the rules reach on the built-in head in its shapes and on the quad head (1.94, 1.04, 0.66:
// docs/formats/semantics.md). A rule's reach is capped there (a reach measured between wrong
// feature points would take the whole head), and `fae model check` fails a domain reaching
// farther (but head rotation's, and a body's own).
double max_reach_es(int fap);

// The reach of FAP n's rule on this model, in model units (at most max_reach_es ES0 when the
// model has FAPU).
Expected<double> rule_reach(const FaceModel& model, const FapRule& rule);
// Whether point p is on the kept side of every plane of the rule.
bool inside_planes(const FaceModel& model, const FapRule& rule, const Eigen::Vector3d& p);

}  // namespace fae
