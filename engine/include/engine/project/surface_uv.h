#pragma once
// surfaceUv: the paintable-layout UV of a point on a mesh triangle (a ray hit), or none when the triangle is not on
// the paintable layout (eyes, teeth, the back of the head of a rig with mask materials).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "engine/project/mesh.h"
#include "engine/project/mesh_ray_cast.h"

namespace engine {

// uv = sum_c barycentric[c] * UV(FUV(face, c)).
// @param[in] mesh             UV #UV by 2 and FUV #F by 3
// @param[in] paintable_faces  #F flags (Rig::paintable_faces); empty = every face is paintable
// @param[in] hit              a hit on `mesh` (face in [0, #F)) or no hit
// @return the UV (u right, v up), or nullopt for no hit or a face that is not paintable
std::optional<Eigen::Vector2f> surfaceUv(const Mesh& mesh, const std::vector<bool>& paintable_faces, const RayHit& hit);

} // namespace engine
