#pragma once
// SampleHead: the procedural head that `mocapblend make-sample` ships as the bundled sample, with its blendshapes.
//
// Conventions (the AnimFace/ICT ones): centimetres, Y up, the face looks toward +Z, the subject's left is +X.
// The head is about 23 cm from chin to crown, centred near the origin, with a neck stub cut at y = -17.
//
// Parts, in vertex and face order:
//   skin      material "M_Face" (paintable), vertices [0, skin_vertex_count). A grid of rings (neck cut -> crown)
//             by columns (around the head) sampling a smooth analytic surface, triangulated, counter-clockwise
//             seen from outside. The mouth line and the two eye fissures are slits: their vertices are duplicated
//             so that the lips can part and the lids can close. The surface is open at the neck cut, the eye
//             fissures and the mouth line, and closed elsewhere.
//   eyeballs  material "M_Eyes" (not paintable), two spheres in the eye sockets; no blendshape moves them.
//   mouth     material "M_Mouth" (not paintable), a closed bag behind the lips, seen when the mouth opens; its
//             lower half turns with the jaw.
//
// M_Face UV layout: u runs around the head (u = 0 and u = 1 at the back midline, u = 0.5 at the front midline,
// u > 0.5 on the subject's left = +X), v runs up (v = 0 at the neck cut, v = 1 at the crown). The layout is the
// grid's own parameter domain, so it has no overlaps; the face (|azimuth| < 75 degrees, chin to hairline) gets
// most of it. It is mirror symmetric: the vertex at (x, y, z) with UV (u, v) has a partner at (-x, y, z) with UV
// (1 - u, v). Seen in an image whose top row is v = 1 the face appears as in a photograph of the subject:
// the subject's left on the right-hand side.
#include <string>
#include <vector>

#include "engine/project/mesh.h"

namespace engine {

struct SampleHeadOptions {
  int columns = 136;             // skin columns around the head: even, >= 64 (the face gets about two thirds of them)
  int rings = 100;               // skin rings from the neck cut to the crown pole: >= 48
  int eye_stacks = 14;           // eyeball rings from front pole to back pole: >= 4
  int eye_slices = 24;           // eyeball segments around the gaze axis: even, >= 8
  double jaw_open_degrees = 8.5; // jawOpen turns the jaw this far about the hinge axis (0 < angle <= 30)
  double jaw_side_cm = 0.8;      // jawLeft / jawRight move the chin this far sideways (0 < shift <= 3)
};

struct SampleHead {
  Mesh neutral; // the rest pose; materials {"M_Face", "M_Eyes", "M_Mouth"}
  // Full blendshapes as absolute meshes with the topology of `neutral` (#V by 3, cm).
  // shapes[0, symmetric_shape_count) are mirror symmetric: the delta at the mirrored vertex is the mirrored delta.
  // The rest (jawLeft, jawRight) are asymmetric extras, mirror images of each other.
  std::vector<std::string> shape_names;
  std::vector<Mesh::RowsX3f> shapes;
  int symmetric_shape_count = 0;
  // Halves of each symmetric shape, "<name>_L" (subject's left, +X) then "<name>_R", as absolute meshes:
  // delta_L = delta * s(x) and delta_R = delta * (1 - s(x)), s a smoothstep from 0 at x = -1.5 cm to 1 at
  // x = +1.5 cm, so that (L - neutral) + (R - neutral) == shape - neutral up to float rounding.
  std::vector<std::string> half_shape_names;
  std::vector<Mesh::RowsX3f> half_shapes;
  std::vector<int> half_shape_source; // #half shapes: index into shape_names
  std::vector<int> mirror_vertex;     // #V: the vertex at the mirrored position (x -> -x); itself on the midline
  int skin_vertex_count = 0;          // vertices [0, skin_vertex_count) are the M_Face skin
  float nose_base_v = 0.0f;           // v of the nose base (subnasale ring) in the M_Face layout
  float mouth_v = 0.0f;               // v of the mouth line
  float eye_v = 0.0f;                 // v of the eye fissures' ring

  int shapeIndex(const std::string& name) const; // index into shape_names, -1 when absent
};

// Builds the sample head and its blendshapes.
// Deterministic: the same options give bit-identical results (no random numbers, no global state).
// @param[in] options  resolution and the size of the jaw motions (preconditions as documented on the fields;
//                     the defaults give 13,640 skin vertices and 14,450 in all; 96 by 72 gives 7,748 in all)
// @return the head; symmetric shapes jawOpen, smile, mouthFrown, mouthStretch, upperLipRaise, pucker, lipsFunnel,
//         cheekPuff, noseWrinkle, blink, eyeSquint, eyeWide, browRaise, browFrown, then jawLeft and jawRight.
SampleHead makeSampleHead(const SampleHeadOptions& options = {});

} // namespace engine
