// The OpenGL backend through a headless EGL context (llvmpipe on a CPU-only machine): a known
// scene shows its objects at the pixels the camera maths predicts.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "engine/render/camera.h"
#include "engine/render/render_primitives.h"
#include "engine/render/renderer.h"

namespace slip {
namespace {

constexpr int kW = 320, kH = 240;

RenderView ViewOf(const OrbitCamera& c) {
  RenderView v;
  v.width = kW;
  v.height = kH;
  v.view = c.ViewMatrix().cast<float>();
  v.projection = c.ProjectionMatrix(static_cast<double>(kW) / kH).cast<float>();
  v.eye = c.Eye().cast<float>();
  return v;
}

bool IsRed(const uint8_t* p) { return p[0] > 90 && p[1] < 60 && p[2] < 60; }
bool IsBlue(const uint8_t* p) { return p[2] > 90 && p[0] < 60 && p[1] < 60; }

// pixels whose centres fall inside the convex hull of the box's projected corners
std::vector<bool> ExpectedMask(const OrbitCamera& c, const Eigen::Isometry3d& X, const Eigen::Vector3d& size) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner(size.x() * ((i & 1) ? 0.5 : -0.5), size.y() * ((i & 2) ? 0.5 : -0.5),
                                 size.z() * ((i & 4) ? 0.5 : -0.5));
    pts.push_back(c.Project(X * corner, kW, kH)->head<2>());
  }
  // monotone chain hull
  std::sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(16);
  int k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (int i = static_cast<int>(pts.size()) - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  std::vector<bool> mask(kW * kH, false);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      bool inside = true;
      for (size_t i = 0; i < hull.size() && inside; ++i) inside = cross(hull[i], hull[(i + 1) % hull.size()], p) >= 0;
      mask[y * kW + x] = inside;
    }
  return mask;
}

// both target paths: plain (0) and multisampled + resolved (4)
class HeadlessRendererTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    renderer_ = CreateHeadlessRenderer("egl", kW, kH, GetParam());
    box_ = renderer_->AddMesh(BoxRenderMesh(Eigen::Vector3d::Ones()));
    camera_.target = Eigen::Vector3d(0, 0, 0.1);
    camera_.yaw = 0.6;
    camera_.pitch = 0.45;
    camera_.distance = 1.2;
  }
  std::unique_ptr<Renderer> renderer_;
  int box_ = -1;
  OrbitCamera camera_;
};

TEST_P(HeadlessRendererTest, DescribesAnOpenGlCoreContextThroughEgl) {
  const std::string d = renderer_->Describe();
  EXPECT_NE(d.find("Core Profile"), std::string::npos) << d;
  EXPECT_NE(d.find("EGL"), std::string::npos) << d;
}

TEST_P(HeadlessRendererTest, ABoxCoversTheProjectedSilhouette) {
  // a red box turned about z and x, seen from above at an angle
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.05, -0.03, 0.15);
  X.linear() = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  const Eigen::Vector3d size(0.3, 0.2, 0.1);
  DrawItem item;
  item.mesh = box_;
  item.X_WM = X;
  item.scale = size;
  item.rgba = Eigen::Vector4f(0.9f, 0.05f, 0.05f, 1.0f);
  renderer_->Draw(ViewOf(camera_), {item});
  Image image;
  renderer_->ReadPixels(image);
  ASSERT_EQ(image.width, kW);
  ASSERT_EQ(image.height, kH);

  // intersection over union of the red pixels and the projected hull; boundary pixels may go either way
  const std::vector<bool> expected = ExpectedMask(camera_, X, size);
  int both = 0, either = 0, red = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool r = IsRed(image.At(x, y)), e = expected[y * kW + x];
      both += r && e;
      either += r || e;
      red += r;
    }
  EXPECT_GT(red, 2000);
  EXPECT_GT(static_cast<double>(both) / either, 0.95) << "red " << red << " overlap " << both << " union " << either;
}

TEST_P(HeadlessRendererTest, NearerBoxesHideFartherOnesAndTheFloorShows) {
  // a blue box behind a red one on the view axis: only red at the centre, blue beside it
  const Eigen::Vector3d eye = camera_.Eye(), dir = (camera_.target - eye).normalized();
  auto box_at = [&](double along, Eigen::Vector4f rgba, double size) {
    DrawItem item;
    item.mesh = box_;
    item.X_WM.translation() = eye + along * dir;
    item.scale = Eigen::Vector3d::Constant(size);
    item.rgba = rgba;
    return item;
  };
  const std::vector<DrawItem> items{box_at(0.6, {0.9f, 0.05f, 0.05f, 1.0f}, 0.05),
                                    box_at(1.0, {0.05f, 0.05f, 0.9f, 1.0f}, 0.3)};
  renderer_->Draw(ViewOf(camera_), items);
  Image image;
  renderer_->ReadPixels(image);
  EXPECT_TRUE(IsRed(image.At(kW / 2, kH / 2)));
  const auto edge = camera_.Project(eye + 1.0 * dir + camera_.ViewMatrix().block<1, 3>(0, 0).transpose() * 0.1, kW, kH);
  ASSERT_TRUE(edge);
  EXPECT_TRUE(IsBlue(image.At(static_cast<int>(edge->x()), static_cast<int>(edge->y()))));
  // the bottom rows see the grey checkered floor, the top row the background gradient
  const uint8_t* floor = image.At(kW / 2, kH - 2);
  EXPECT_NEAR(floor[0], floor[2], 20);
  EXPECT_GT(floor[0], 60);
}

TEST_P(HeadlessRendererTest, RendersTheSameFrameTwice) {
  DrawItem item;
  item.mesh = box_;
  item.scale = Eigen::Vector3d::Constant(0.2);
  renderer_->Draw(ViewOf(camera_), {item});
  Image a, b;
  renderer_->ReadPixels(a);
  renderer_->Draw(ViewOf(camera_), {item});
  renderer_->ReadPixels(b);
  EXPECT_EQ(a.rgba, b.rgba);
}

// the fallback of EGL implementations without surfaceless contexts: a pbuffer, then the same pixels
TEST(HeadlessRendererPbuffer, RendersThroughAPbufferContext) {
  setenv("SLIPSIM_EGL_PBUFFER", "1", 1);
  auto renderer = CreateHeadlessRenderer("egl", kW, kH);
  unsetenv("SLIPSIM_EGL_PBUFFER");
  EXPECT_NE(renderer->Describe().find("pbuffer"), std::string::npos) << renderer->Describe();
  OrbitCamera camera;
  camera.distance = 1.0;
  DrawItem item;
  item.mesh = renderer->AddMesh(BoxRenderMesh(Eigen::Vector3d::Constant(0.2)));
  item.rgba = Eigen::Vector4f(0.9f, 0.05f, 0.05f, 1.0f);
  renderer->Draw(ViewOf(camera), {item});
  Image image;
  renderer->ReadPixels(image);
  EXPECT_TRUE(IsRed(image.At(kW / 2, kH / 2)));
}

INSTANTIATE_TEST_SUITE_P(Antialiasing, HeadlessRendererTest, ::testing::Values(0, 4));

}  // namespace
}  // namespace slip
