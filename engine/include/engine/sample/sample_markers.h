#pragma once
// The marker layout of the bundled sample: which vertices of the sample head carry the mocap markers.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/sample/sample_head.h"

namespace engine {

struct SampleMarker {
  std::string name;   // anatomical: "<Place>_L" (subject's left, +X), "<Place>_R" (mirror), "<Place>_M" (midline)
  int vertex = -1;    // index into head.neutral.V, an M_Face (skin) vertex
  Eigen::Vector2f uv; // that vertex's M_Face UV
  bool rigid = false; // on the rigid part of the head (forehead top, temples, crown): no blendshape moves it
};

// The sample's marker layout: 43 face markers (19 symmetric pairs over the brows, forehead, lids, eye corners,
// cheeks, nose, nasolabial folds, lips, mouth corners, chin and jaw, plus 5 on the midline) followed by 4 rigid
// head markers (HeadFront_M, HeadTemple_L, HeadTemple_R, HeadTop_M) for stabilisation.
// Each "_R" marker sits on the mirror vertex of its "_L" partner, each "_M" marker on a midline vertex (x = 0).
// @param[in] head  a head from makeSampleHead (any resolution)
// @return the markers, face markers first; names are unique, vertices distinct
std::vector<SampleMarker> sampleMarkerVertices(const SampleHead& head);

} // namespace engine
