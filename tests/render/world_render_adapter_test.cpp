// The world adapter on the paper's rig: every visual becomes a draw item at its link's pose, and a
// headless EGL render shows the held object where the camera maths puts it.

#include "engine/render/world_render_adapter.h"

#include <gtest/gtest.h>

#include "engine/render/camera.h"
#include "engine/render/null_renderer.h"
#include "engine/sim/slip_rig.h"

namespace slip {
namespace {

SlipRigConfig RigConfig() {
  SlipRigConfig c;
  c.object_urdf = ResolveObjectUrdf("train_b");
  return c;
}

TEST(WorldRenderAdapter, EveryVisualIsDrawnAndMeshesAreShared) {
  SlipRig rig(RigConfig());
  NullRenderer renderer;
  const auto adapter_ptr = MakeRigRenderAdapter(rig, renderer);
  const WorldRenderAdapter& adapter = *adapter_ptr;
  int visuals = 0;
  for (int b = 0; b < rig.world().num_bodies(); ++b)
    for (const LinkModel& l : rig.world().model(b).links) visuals += static_cast<int>(l.visuals.size());
  for (const LinkModel& l : rig.arm_model().links) visuals += static_cast<int>(l.visuals.size());  // kinematic
  EXPECT_GT(visuals, 15);
  EXPECT_EQ(adapter.visual_count(), visuals);
  EXPECT_LT(renderer.mesh_count(), visuals);  // the two fingers and pads share their meshes
  std::vector<DrawItem> items;
  adapter.Collect(rig.world(), items);
  EXPECT_EQ(static_cast<int>(items.size()), visuals);
}

TEST(WorldRenderAdapter, ItemsFollowTheirLinks) {
  SlipRig rig(RigConfig());
  NullRenderer renderer;
  auto adapter_ptr = MakeRigRenderAdapter(rig, renderer);
  WorldRenderAdapter& adapter = *adapter_ptr;
  const int object = rig.object_body();
  const Eigen::AlignedBox3d before = adapter.BodyBounds(rig.world(), object);
  ASSERT_FALSE(before.isEmpty());
  Eigen::Isometry3d X = rig.world().LinkPose(object, rig.world().model(object).root);
  X.translation() += Eigen::Vector3d(0.1, 0, 0);
  rig.world().ResetBodyPose(object, X);
  const Eigen::AlignedBox3d after = adapter.BodyBounds(rig.world(), object);
  EXPECT_NEAR((after.center() - before.center()).x(), 0.1, 1e-9);
  // the arm's links are where the rig says
  std::vector<DrawItem> all;
  adapter.Collect(rig.world(), all);
  const int wrist = rig.arm_model().FindLink("wrist_3_link");
  ASSERT_GE(wrist, 0);
  ASSERT_FALSE(rig.arm_model().links[wrist].visuals.empty());
  const Eigen::Isometry3d expected = rig.ArmLinkPose(wrist) * rig.arm_model().links[wrist].visuals[0].X_LS;
  bool found = false;
  for (const DrawItem& item : all) found |= item.X_WM.isApprox(expected, 1e-12);
  EXPECT_TRUE(found);
  adapter.SetBodyVisible(object, false);
  std::vector<DrawItem> items;
  adapter.Collect(rig.world(), items);
  EXPECT_EQ(static_cast<int>(items.size()), adapter.visual_count() - 1);
}

TEST(WorldRenderAdapter, HeadlessRenderShowsTheHeldObjectWhereTheCameraPutsIt) {
  SlipRig rig(RigConfig());
  const int w = 320, h = 240;
  auto renderer = CreateHeadlessRenderer("egl", w, h);
  auto adapter_ptr = MakeRigRenderAdapter(rig, *renderer);
  WorldRenderAdapter& adapter = *adapter_ptr;
  const int object = rig.object_body();
  adapter.SetBodyColour(object, Eigen::Vector4f(0.1f, 0.85f, 0.1f, 1.0f));
  const Eigen::AlignedBox3d box = adapter.BodyBounds(rig.world(), object);

  // look at the object from the side (across the grasp axis), slightly from above
  OrbitCamera camera;
  camera.target = box.center();
  camera.yaw = M_PI / 2 + 0.3;
  camera.pitch = 0.25;
  camera.distance = 0.5;
  RenderView view;
  view.width = w;
  view.height = h;
  view.view = camera.ViewMatrix().cast<float>();
  view.projection = camera.ProjectionMatrix(static_cast<double>(w) / h).cast<float>();
  view.eye = camera.Eye().cast<float>();
  std::vector<DrawItem> items;
  adapter.Collect(rig.world(), items);
  renderer->Draw(view, items);
  Image image;
  renderer->ReadPixels(image);

  // green pixels: their centroid near the projected centre, all inside the projected box
  Eigen::AlignedBox2d projected;
  for (int c = 0; c < 8; ++c)
    projected.extend(camera.Project(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)), w, h)->head<2>());
  projected.extend(projected.min() - Eigen::Vector2d(2, 2));
  projected.extend(projected.max() + Eigen::Vector2d(2, 2));
  int green = 0, outside = 0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = image.At(x, y);
      if (!(p[1] > 80 && p[0] < p[1] / 2 && p[2] < p[1] / 2)) continue;
      ++green;
      sum += Eigen::Vector2d(x + 0.5, y + 0.5);
      outside += !projected.contains(Eigen::Vector2d(x + 0.5, y + 0.5));
    }
  ASSERT_GT(green, 500);
  EXPECT_EQ(outside, 0);
  const Eigen::Vector2d centroid = sum / green;
  const Eigen::Vector2d centre = camera.Project(box.center(), w, h)->head<2>();
  EXPECT_LT((centroid - centre).norm(), 0.15 * projected.sizes().maxCoeff()) << centroid.transpose() << " vs "
                                                                            << centre.transpose();
}

}  // namespace
}  // namespace slip
