#pragma once
// Weight families: FAPs that move neighbouring feature points along one axis (a brow's inner,
// middle and outer raise; the lips' vertical FAPs, inner and outer; a lip corner's inner and
// outer stretch). Where their domains overlap, a vertex's weights would add up: sent together
// with one value, the FAPs would move the overlap further than any feature point and fold the
// face. share_families makes each family a partition of the strongest weight there instead
// (docs/movements.md, "Weight families").
#include <array>
#include <span>
#include <vector>

#include "fae/core/fap_table.hpp"
#include "fae/model/face_model.hpp"

namespace fae {

// The families, by FAP number.
std::span<const std::vector<int>> weight_families();

// weights[n] holds FAP n's weights over domains[n] (its domain as reach() grew it; empty when it
// has none). Within
// each family, a vertex in the domains of several members keeps, in all, the largest of their
// weights E there, shared among those members in proportion to w_k / d_k^2 (d_k: the
// distance to member k's feature point; the whole of it at a member's own feature point).
// Each member stays 1 at its feature point and 0 at the others'; a vertex in one member's
// domain only keeps its weight; sent together with one value, the family moves each vertex
// by E times it.
void share_families(const FaceModel& model, const std::array<std::vector<int>, kFapCount + 1>& domains,
                    std::array<std::vector<float>, kFapCount + 1>& weights);

}  // namespace fae
