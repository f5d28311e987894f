#pragma once
// Suggested region masks: a first mask set computed from the rig's own deformation, for the artist to paint over.
// See docs/SUGGESTED_MASKS.md for the method and its parameters.
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/mask/mask_image.h"
#include "engine/mask/region_side.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/rig.h"
#include "engine/suggest/mirror_plane.h"

namespace engine {

// Whether regions come in left/right pairs split along the mirror plane.
enum class SideSplit {
  automatic, // split when the number of regions is even
  split,     // always (an odd count keeps one region across the middle)
  none,      // never: the regions are clustered over the whole face
};
const char* sideSplitName(SideSplit sides);
bool parseSideSplit(const std::string& text, SideSplit& out);

struct MaskSuggestionOptions {
  int regions = 4; // K, from 1 to kMaxSuggestedRegions
  SideSplit sides = SideSplit::automatic;
  // Width of the blend across region boundaries (10% to 90%), as a fraction of the larger side of the paintable UV
  // layout's bounding box; 0 gives hard edges (still soft along triangles whose corners are in different regions).
  // 0.08 was the most accurate on the ICT rig's Figure 2 (docs/SUGGESTED_MASKS.md): shapes that straddle a
  // boundary (a smile lifts the cheek) are then shared by both regions.
  double feather = 0.08;
  int width = 1024; // mask resolution in texels
  int height = 1024;
  // A vertex counts as moved when some shape moves it by at least this share of that shape's largest motion;
  // unmoved vertices (scalp, neck) join the nearest region on the surface instead of being clustered.
  double min_motion = 0.05;
  // How much position counts against the motion profile in the clustering: 0 groups by motion alone (regions may
  // then be scattered before the connectivity step), larger values give rounder regions.
  double compactness = 0.5;
};

constexpr int kMaxSuggestedRegions = 32;

struct SuggestedRegion {
  std::string name; // "<part>_<side>" (brow_left, mouth_right) or "<part>" without a side
  FaceSide side = FaceSide::none;
  std::string top_shape; // the rig shape that moves most in the region (by its share of that shape's motion)
  int vertices = 0;      // paintable vertices in the region
};

struct MaskSuggestion {
  MirrorPlane mirror;              // found from the neutral's paintable vertices (reported even without a split)
  bool split = false;              // regions come in left/right pairs
  bool left_on_normal_side = true; // the performer's left is where mirror.normal points
  std::string left_evidence;       // how that was decided, for the report
  std::vector<SuggestedRegion> regions;
  std::vector<int> vertex_region; // #V: each paintable vertex's region; other vertices take their sampling source's
  MaskImage masks;                // options.width x options.height, one plane per region, normalized
  std::vector<std::string> notes; // things the user should know (a cluster that came out empty, ...)
};

// Suggests K region masks for a rig.
//
// 1. Each paintable vertex v gets its motion profile m(v) = (|delta_i(v)| / max_w |delta_i(w)|)_i over the shapes;
//    vertices where every entry is below min_motion are "unmoved".
// 2. With a split, the face is folded along the mirror plane: a vertex on the normal's side gets m(v) + m(v'),
//    v' its mirror partner, so that left and right shapes count alike; the other side is labelled afterwards
//    from the partners, so the pairs are exact mirror images.
// 3. The moved vertices are clustered by k-means (k-means++ seeding from a fixed seed, best of several restarts)
//    on their unit-length profiles plus `compactness` times their position over the mesh's RMS radius.
// 4. The unmoved vertices take the cluster nearest along the surface's edges (vertices no edge reaches take the
//    nearest in 3D); then each cluster keeps its largest connected piece, and the other pieces join their neighbours.
// 5. Regions are ordered top to bottom (by mean v in UV), left before right, and named after the part of the face
//    that their most-moving shapes belong to (brow, eye, cheek, nose, mouth, jaw, else the shape's name).
// 6. The labels are rasterized into the UV layout at the masks' resolution, blurred by `feather` and normalized,
//    so the masks sum to 1 per texel.
// Deterministic. ICT-FaceKit at 2048^2 takes about a second (docs/BENCHMARKS.md).
// @return ok, or a failure (no paintable vertex, no shape moves the face, K out of range, a bad size).
Status suggestMasks(const Rig& rig, const VertexMaskSampling& sampling, const MaskSuggestionOptions& options,
                    MaskSuggestion& out);

} // namespace engine
