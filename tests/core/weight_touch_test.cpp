// touch() (core/doc/document.h): the ranges of changed vertices the GPU side uploads. A dab's
// vertices go up cluster by cluster (a mirrored dab: its two sides, not what lies between);
// changes over most of the primitive go up as one range over all of it.
#include <gtest/gtest.h>

#include "core/doc/document.h"
#include "core/rig/generate.h"

namespace skin {
namespace {

std::vector<paint::VertexChange> changesAt(const std::vector<uint32_t>& vertices) {
  std::vector<paint::VertexChange> out;
  for (uint32_t v : vertices) {
    paint::VertexChange c;
    c.vertex = v;
    out.push_back(c);
  }
  return out;
}

TEST(WeightTouch, ClustersApartGoUpApartAndMostOfTheMeshGoesUpWhole) {
  Document doc;
  doc.model = makeCandyWrapperRig();
  const Primitive& prim = doc.model.meshes[0].primitives[0];
  const uint32_t n = static_cast<uint32_t>(prim.vertexCount());
  ASSERT_GT(n, 600u);
  const int slots = prim.influences;

  touch(doc, 0, 0, changesAt({3, 1, 2, n - 1, n - 3}), slots);
  ASSERT_EQ(doc.touched.size(), 2u);
  EXPECT_EQ(doc.touched[0].first, 1u);
  EXPECT_EQ(doc.touched[0].last, 3u);
  EXPECT_EQ(doc.touched[1].first, n - 3);
  EXPECT_EQ(doc.touched[1].last, n - 1);
  EXPECT_FALSE(doc.touched[0].layoutChanged);

  doc.touched.clear();
  // All but the first and a run of 300 in the middle: two clusters by the gap rule, but most
  // of the mesh.
  std::vector<uint32_t> most;
  for (uint32_t v = 1; v < n; ++v)
    if (v < n / 4 || v >= n / 4 + 300) most.push_back(v);
  ASSERT_GE(2 * most.size(), n);
  touch(doc, 0, 0, changesAt(most), slots);
  ASSERT_EQ(doc.touched.size(), 1u);
  EXPECT_EQ(doc.touched[0].first, 0u);
  EXPECT_EQ(doc.touched[0].last, n - 1);
}

}  // namespace
}  // namespace skin
