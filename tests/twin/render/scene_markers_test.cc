#include "twin/render/scene_markers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ddp::twin::render {
namespace {

// a scene with room for `room` geoms, `used` of them taken; no model or GL needed
class SceneMarkersTest : public ::testing::Test {
 protected:
  void MakeScene(int room, int used = 0) {
    geoms_.assign(room, mjvGeom{});
    mjv_defaultScene(&scene_);
    scene_.geoms = geoms_.data();
    scene_.maxgeom = room;
    scene_.ngeom = used;
    for (int i = 0; i < used; ++i) geoms_[i].type = mjGEOM_BOX;
  }
  std::vector<mjvGeom> geoms_;
  mjvScene scene_;
};

Polyline Line(std::vector<std::array<double, 2>> xy, Rgba colour = {0.1f, 0.9f, 0.2f, 0.7f}) {
  return {std::move(xy), colour, 3.0f, 0.05};
}

TEST_F(SceneMarkersTest, EachSegmentIsOneLineGeomFromItsStartToItsEnd) {
  MakeScene(10);
  const Polyline line = Line({{0.0, 0.0}, {3.0, 4.0}, {3.0, 6.0}});
  EXPECT_EQ(AppendPolylines({line}, 2.0f, &scene_), 0);
  ASSERT_EQ(scene_.ngeom, 2);
  for (int i = 0; i < 2; ++i) {
    const mjvGeom& g = geoms_[i];
    EXPECT_EQ(g.type, mjGEOM_LINE);
    EXPECT_EQ(g.category, mjCAT_DECOR);
    EXPECT_EQ(g.objid, -1);
    EXPECT_FLOAT_EQ(g.emission, 1.0f);  // unlit: the colour as given
    EXPECT_FLOAT_EQ(g.rgba[0], 0.1f);
    EXPECT_FLOAT_EQ(g.rgba[1], 0.9f);
    EXPECT_FLOAT_EQ(g.rgba[2], 0.2f);
    EXPECT_FLOAT_EQ(g.rgba[3], 0.7f);
    EXPECT_FLOAT_EQ(g.size[0], 6.0f);  // 3 px times the width scale
    const auto& from = line.xy[i];
    const auto& to = line.xy[i + 1];
    EXPECT_FLOAT_EQ(g.pos[0], static_cast<float>(from[0])) << i;
    EXPECT_FLOAT_EQ(g.pos[1], static_cast<float>(from[1])) << i;
    EXPECT_FLOAT_EQ(g.pos[2], 0.05f) << i;  // at the line's height
    const double length = std::hypot(to[0] - from[0], to[1] - from[1]);
    EXPECT_FLOAT_EQ(g.size[2], static_cast<float>(length)) << i;
    // the geom's z axis (third column of mat) points along the segment
    EXPECT_NEAR(g.mat[2], (to[0] - from[0]) / length, 1e-6) << i;
    EXPECT_NEAR(g.mat[5], (to[1] - from[1]) / length, 1e-6) << i;
    EXPECT_NEAR(g.mat[8], 0.0, 1e-6) << i;
  }
}

TEST_F(SceneMarkersTest, LinesOfFewerThanTwoPointsAddNothing) {
  MakeScene(4);
  EXPECT_EQ(AppendPolylines({Line({}), Line({{1.0, 2.0}})}, 1.0f, &scene_), 0);
  EXPECT_EQ(scene_.ngeom, 0);
  EXPECT_EQ(AppendPolylines({}, 1.0f, &scene_), 0);
  EXPECT_EQ(scene_.ngeom, 0);
}

TEST_F(SceneMarkersTest, SegmentsFollowTheScenesGeomsInOrder) {
  MakeScene(8, 3);
  const Rgba red{1.0f, 0.0f, 0.0f, 1.0f}, blue{0.0f, 0.0f, 1.0f, 1.0f};
  EXPECT_EQ(AppendPolylines({Line({{0, 0}, {1, 0}, {2, 0}}, red), Line({{0, 1}, {0, 2}}, blue)},
                            1.0f, &scene_),
            0);
  ASSERT_EQ(scene_.ngeom, 6);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(geoms_[i].type, mjGEOM_BOX) << "the scene's own geoms";
  EXPECT_FLOAT_EQ(geoms_[3].rgba[0], 1.0f);
  EXPECT_FLOAT_EQ(geoms_[4].pos[0], 1.0f);
  EXPECT_FLOAT_EQ(geoms_[5].rgba[2], 1.0f);
  EXPECT_FLOAT_EQ(geoms_[5].pos[1], 1.0f);
}

TEST_F(SceneMarkersTest, SegmentsBeyondTheScenesRoomAreDroppedAndCounted) {
  MakeScene(5, 2);
  const Polyline five_segments = Line({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}});
  EXPECT_EQ(AppendPolylines({five_segments, Line({{0, 1}, {1, 1}})}, 1.0f, &scene_), 3);
  EXPECT_EQ(scene_.ngeom, 5);
  EXPECT_FLOAT_EQ(geoms_[4].pos[0], 2.0f);  // the first three segments made it
  // a full scene takes nothing more and stays valid
  EXPECT_EQ(AppendPolylines({Line({{0, 0}, {1, 0}})}, 1.0f, &scene_), 1);
  EXPECT_EQ(scene_.ngeom, 5);
}

}  // namespace
}  // namespace ddp::twin::render
