#pragma once

// The chromosome's layout (ga.h): the weight genes, in
// RewardShaping::kWeightNames order, the form genes, then the
// hyper-parameters. One definition for the search (ga.cpp) and the files
// it writes (ga_outputs.cpp); a namespace of its own, since the names are
// short.

#include <cstddef>

#include "tuning/ga/ga.h"

namespace hydestoc::ga_genes {

inline constexpr std::size_t kWeightCount = 13, kFormCount = 6,
                             kRsfGeneCount = kWeightCount + kFormCount;
inline constexpr std::size_t kHyperCount = kHyperLadders.size(),
                             kGeneCount = kRsfGeneCount + kHyperCount;
// Weight genes (RewardShaping::kWeightNames order).
inline constexpr std::size_t kPos = 0, kVel = 3, kMain = 10, kSide = 11;

}  // namespace hydestoc::ga_genes
