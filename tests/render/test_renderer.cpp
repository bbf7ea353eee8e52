#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "render/image_io.h"
#include "tests/support/shipped.h"

using namespace offroad;

namespace {

sim::Terrain field() {
  sim::Terrain t = sim::Terrain::flat({test::table41_soil(), test::shipped_soil("concrete-dry")});
  t.zones().add_rectangle("road", -20, -6, 120, -2, 1);
  return t;
}

render::RenderSettings small() {
  render::RenderSettings s;
  s.size = {320, 180};
  s.antialiasing = render::Antialiasing::multisample;
  s.samples = 4;
  s.extent = {-20, 60, -20, 20, 1.0};
  return s;
}

// A tractor standing at (x, y) heading along +x, with the default 2WD proportions.
render::TractorView tractor_at(double x, double y) {
  render::TractorView t;
  t.chassis_world.translation() = Eigen::Vector3d(x, y, 0.775);
  const vehicle::PerWheel<Eigen::Vector3d> centre{{Eigen::Vector3d(2.3, 0.75, -0.355), Eigen::Vector3d(2.3, -0.75, -0.355),
                                                    Eigen::Vector3d(0, 0.8, 0), Eigen::Vector3d(0, -0.8, 0)}};
  for (vehicle::Wheel wheel : vehicle::all_wheels) {
    render::WheelView& w = t.wheels[wheel];
    w.radius_m = vehicle::is_front(wheel) ? 0.42 : 0.775;
    w.width_m = vehicle::is_front(wheel) ? 0.19 : 0.345;
    w.centre_world = t.chassis_world * centre[wheel];
    w.contact_world = w.centre_world - Eigen::Vector3d(0, 0, w.radius_m);
  }
  return t;
}

int differing_pixels(const render::Frame& a, const render::Frame& b) {
  int n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (std::abs(a.pixel(x, y)[0] - b.pixel(x, y)[0]) + std::abs(a.pixel(x, y)[1] - b.pixel(x, y)[1]) +
              std::abs(a.pixel(x, y)[2] - b.pixel(x, y)[2]) > 30)
        ++n;
  return n;
}

bool is_sky(const std::uint8_t* p) { return p[2] > 200 && p[2] > p[0] + 40; }  // the clear colour (158, 194, 235)

}  // namespace

TEST(Renderer, SkyAboveTheHorizonGroundBelow) {
  // Eye 1.8 m above flat ground looking level: the horizon is the frame's middle row (the apron
  // reaches 3 km, where the ground is 0.03 deg below the horizontal: under a pixel).
  const sim::Terrain terrain = field();
  render::Renderer r(terrain, small());
  render::SceneView scene;
  scene.tractor = tractor_at(500, 500);  // out of sight
  render::Camera cam;
  cam.eye_world = {0, 0, 1.8};
  cam.target_world = {100, 0, 1.8};
  render::Frame f;
  r.render(scene, cam, f);
  const int mid = f.height / 2;
  for (int x = 0; x < f.width; x += 16) {
    EXPECT_TRUE(is_sky(f.pixel(x, mid - 3))) << "x=" << x;
    EXPECT_FALSE(is_sky(f.pixel(x, mid + 3))) << "x=" << x;
  }
}

TEST(Renderer, TheTractorIsWhereTheCameraLooks) {
  const sim::Terrain terrain = field();
  render::Camera cam;
  cam.eye_world = {-6, 0, 3};
  cam.target_world = {1.2, 0, 0.8};  // the middle of the wheelbase
  render::Frame with, without;
  {
    render::Renderer r(terrain, small());
    render::SceneView scene;
    scene.tractor = tractor_at(0, 0);
    r.render(scene, cam, with);
  }
  {
    render::Renderer r(terrain, small());
    render::SceneView scene;
    scene.tractor = tractor_at(500, 500);
    r.render(scene, cam, without);
  }
  // At the target, the middle of the frame, the tractor hides the ground.
  const auto* a = with.pixel(with.width / 2, with.height / 2);
  const auto* b = without.pixel(with.width / 2, with.height / 2);
  EXPECT_GT(std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]), 30);
  // And it covers a fair part of the frame, but not all of it.
  const int n = differing_pixels(with, without);
  EXPECT_GT(n, with.width * with.height / 20);
  EXPECT_LT(n, with.width * with.height / 2);
}

TEST(Renderer, FramesAreDeterministic) {
  const sim::Terrain terrain = field();
  render::SceneView scene;
  scene.tractor = tractor_at(0, 0);
  scene.hud_lines = {"t = 1.00 s", "v = 10.0 km/h"};
  scene.force_arrows = true;
  scene.cones = {{{8, 2, 0}, false}, {{10, -2, 0}, true}};
  render::CameraRig rig({});
  const render::Camera cam = rig.update(scene.tractor, 0.0);
  render::Frame a, b;
  render::Renderer(terrain, small()).render(scene, cam, a);
  render::Renderer(terrain, small()).render(scene, cam, b);
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(Renderer, EveryAntialiasingModeDrawsTheSameSceneAndSmoothsEdges) {
  // The same scene in the three modes: the picture agrees away from edges, and the smoothed ones
  // have more distinct colours along the edges (blends) than the aliased one.
  const sim::Terrain terrain = field();
  render::SceneView scene;
  scene.tractor = tractor_at(0, 0);
  render::Camera cam;
  cam.eye_world = {-6, -2, 3};
  cam.target_world = {1.2, 0, 0.8};
  auto frame_with = [&](render::Antialiasing aa) {
    render::RenderSettings s = small();
    s.antialiasing = aa;
    render::Frame f;
    render::Renderer(terrain, s).render(scene, cam, f);
    return f;
  };
  const render::Frame none = frame_with(render::Antialiasing::none);
  const render::Frame edge = frame_with(render::Antialiasing::edge_filter);
  const render::Frame msaa = frame_with(render::Antialiasing::multisample);
  auto colours = [](const render::Frame& f) {
    std::set<int> c;
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) c.insert((f.pixel(x, y)[0] << 16) | (f.pixel(x, y)[1] << 8) | f.pixel(x, y)[2]);
    return c.size();
  };
  EXPECT_GT(colours(edge), colours(none));
  EXPECT_GT(colours(msaa), colours(none));
  // Most pixels are untouched by edges: within a few per cent of the frame differ.
  EXPECT_LT(differing_pixels(none, edge), none.width * none.height / 10);
  EXPECT_LT(differing_pixels(none, msaa), none.width * none.height / 10);
}

TEST(Renderer, PngRoundTripsItsSize) {
  render::Frame f;
  f.width = 4;
  f.height = 2;
  f.rgb.assign(4 * 2 * 3, 128);
  const std::string path = testing::TempDir() + "frame.png";
  render::write_png(f, path);
  FILE* in = std::fopen(path.c_str(), "rb");
  ASSERT_NE(in, nullptr);
  unsigned char header[24];
  ASSERT_EQ(std::fread(header, 1, 24, in), 24u);
  std::fclose(in);
  EXPECT_EQ(header[1], 'P');
  // IHDR width and height, big-endian at bytes 16 and 20.
  EXPECT_EQ(header[19], 4);
  EXPECT_EQ(header[23], 2);
}
