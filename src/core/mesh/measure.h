#pragma once
// Measurements of deformed meshes: the numbers the artifact tests (and later the viewer's
// metrics panel) report.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace skin {

// Volume enclosed by a closed, consistently wound triangle mesh (divergence theorem).
double enclosedVolume(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& triangles);

// Area of the cross-section of a closed mesh with the plane through `point` with normal `normal`
// (the triangles' winding orients the section's outline, so holes subtract).
double crossSectionArea(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& triangles,
                        const glm::vec3& point, const glm::vec3& normal);

// True when, after welding vertices at equal positions, every edge is shared by exactly two
// triangles in opposite directions (so enclosedVolume means something).
bool isClosedManifold(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& triangles);

}  // namespace skin
