#pragma once
// Basis diagnostics: what the basis lets the solver tell apart, and what each region can observe.
//  - near-duplicate poses: two shapes whose pose displacements (S_i - S_0) are nearly parallel over all face markers,
//    or over one region's weighted markers. The solver cannot tell them apart there and puts the weight on either:
//    the trap of a split L/R rig (eyeBlink_L, eyeBlink_R) given one symmetric frame.
//  - shapes given the very same frames of the same take.
//  - per region, the shapes whose pose moves the region's weighted markers by less than a noise level: the region's
//    markers do not observe them, so their weights there are not constrained by the data.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "engine/project/project.h"

namespace engine {

struct BasisDiagnosticsOptions {
  double duplicate_cosine = 0.98; // pose displacements at least this parallel are near-duplicates
  double noise_mm = 0.5;          // a pose moving a region's weighted markers less than this is not observed there
};

struct NearDuplicatePoses {
  int a = 0, b = 0; // shape indices, a < b
  int region = -1;  // -1: over all face markers; else the region (column of A)
  double cosine = 0.0;
};

struct RegionObservation {
  int region = 0;
  int weighted_markers = 0;    // markers with m_k(q) >= 0.5
  std::vector<int> unobserved; // shapes whose largest weighted marker motion m_k(q) |S_i(q) - S_0(q)| < noise_mm
};

struct BasisDiagnostics {
  std::vector<NearDuplicatePoses> near_duplicates;
  std::vector<std::pair<int, int>> same_frames; // shape index pairs with identical captured poses
  std::vector<BasisFrames> poses;               // #shapes the poses as given (copied for the messages)
  std::vector<RegionObservation> regions;       // one per column of A
  double noise_mm = 0.5;
};

// @param[in] S  3*#markers by (#shapes+1): the basis, neutral first (mm)
// @param[in] A  #markers by #regions: m_k(q), or ones for the global solve
// @param[in] poses  #shapes the poses as given (for identical frames); may be empty
BasisDiagnostics basisDiagnostics(const Eigen::MatrixXd& S, const Eigen::MatrixXd& A,
                                  const std::vector<BasisFrames>& poses, const BasisDiagnosticsOptions& options = {});

// Warnings a user acts on: the near-duplicate and same-frame pairs, named, with what to do.
std::vector<std::string> basisWarnings(const BasisDiagnostics& diagnostics, const std::vector<std::string>& shapes,
                                       const std::vector<std::string>& regions);

// Per region, one line naming the shapes its markers barely observe (the marker-layout report).
std::vector<std::string> observationReport(const BasisDiagnostics& diagnostics, const std::vector<std::string>& shapes,
                                           const std::vector<std::string>& regions);

} // namespace engine
