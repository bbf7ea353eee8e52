// Draws a SceneView with OpenGL into an off-screen frame: a sky graded from a pale horizon to a
// blue zenith; lit terrain coloured by soil zone with a ground grid; the tractor (body, bonnet,
// safety frame, oscillating front axle, lugged wheels turned by the steer angle and spun by their
// rotation) casting a shadow from the sun onto the ground and itself (render/sun.h); the ruts
// (real geometry from the soil state when the scene has one, render/rut_terrain.h, else bands
// painted behind the wheels); cones and the course, the drawbar and a towed implement block,
// optional force arrows, and a text HUD.
#pragma once

#include <memory>
#include <vector>

#include "render/camera.h"
#include "render/gl_context.h"
#include "render/scene.h"
#include "sim/soil_state.h"
#include "sim/terrain.h"

namespace offroad::render {

// The part of the world worth drawing in detail (the course and its surroundings); beyond it a coarse
// apron of the same surface reaches the horizon.
struct TerrainExtent {
  double x_min_m = -20.0, x_max_m = 120.0;
  double y_min_m = -30.0, y_max_m = 30.0;
  double spacing_m = 0.5;  // mesh spacing in the extent; > 0
};

struct RenderSettings {
  FrameSize size;
  Antialiasing antialiasing = Antialiasing::edge_filter;
  int samples = 4;  // with multisampling: samples a pixel, 2-8
  TerrainExtent extent;
  bool shadows = true;        // the tractor's shadow (render/sun.h)
  int shadow_map_side = 512;  // pixels; in [64, 4096]: 512 is about a centimetre a texel
};

class RutTerrain;
class Sun;

class Renderer {
 public:
  // Builds the terrain mesh once. `terrain` must outlive the renderer (the rut tiles read it as
  // they appear). Throws std::runtime_error when the GL context cannot be made or the settings are
  // out of range.
  Renderer(const sim::Terrain& terrain, RenderSettings settings);
  ~Renderer();

  // Draws `scene` as seen by `camera` into `out`, edge filter included when chosen. With a soil
  // state in the scene its ruts are drawn as geometry, brought up to date first; the renderer keeps
  // the addresses of the state's tiles, so the state must outlive the frames drawn from it (a scene
  // with another state starts over). Without one, the ruts of the wheels in contact are painted
  // bands extended from this scene on (the renderer's own memory of the run).
  void render(const SceneView& scene, const Camera& camera, Frame& out);
  // The same without the edge filter, for a caller that applies it elsewhere (the video sink does
  // on its own thread, while the next frame is drawn).
  void render_unfiltered(const SceneView& scene, const Camera& camera, Frame& out);
  bool edge_filter() const { return settings_.antialiasing == Antialiasing::edge_filter; }

  FrameSize size() const { return context_.size(); }
  // Rut tiles meshed and uploaded since the scene's soil state was first drawn (each new or
  // changed tile once a frame; 0 without a soil state), and the triangles of tiles in the last
  // frame: for tests and benchmarks.
  long tiles_uploaded() const;
  long rut_triangles() const;

 private:
  struct Mesh {  // interleaved arrays for glDrawElements
    std::vector<float> positions, normals, colours;
    std::vector<unsigned> indices;
    unsigned vertex_buffer = 0, index_buffer = 0;  // GL buffers, after upload()
    std::size_t index_count = 0, vertex_bytes = 0;
  };
  struct RutPoint {
    Eigen::Vector3d left, right;  // the rut's two edges on the ground
    float shade;                  // 0 light .. 1 dark (deep); < 0 marks a break in the rut
  };

  struct PlacedPart;
  struct ZoneRange {  // one zone's triangles in zones_, and its bounding box
    std::size_t first = 0, count = 0;
    Eigen::AlignedBox2d box;
  };

  void build_terrain(const sim::Terrain& terrain);
  void build_sky();
  static void upload(Mesh& mesh);
  void draw_mesh(const Mesh& mesh) const;
  // The plane of a planar terrain over the extent: the rectangle within `area` (inside) or the
  // rectangles around it.
  void draw_plane(const Eigen::AlignedBox2d& area, bool inside) const;
  void draw_zones(const Eigen::AlignedBox2d& area, bool inside) const;
  void draw_sky(const Camera& camera) const;
  void draw_ground(const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection, const Camera& camera);
  void place_tractor(const TractorView& t);  // fills placed_
  void place_trailer(const TrailerView& t);  // adds to placed_
  void place_wheel(const WheelView& w);      // adds to placed_: the tyre and its caster mesh
  void draw_trailer_drawbar(const TrailerView& t) const;
  void draw_tractor(bool casters) const;  // the casters' meshes for the shadow pass
  void draw_drawbar(const TractorView& t) const;
  void shadow_pass(const TractorView& t);  // and sets shadow_area_
  void draw_ruts() const;
  void draw_cones(const std::vector<ConeView>& cones) const;
  void draw_course(const std::vector<Eigen::Vector3d>& course) const;
  void draw_force_arrows(const TractorView& t) const;
  void paint_hud(const std::vector<std::string>& lines, Frame& out);
  void extend_ruts(const TractorView& t);

  RenderSettings settings_;
  OffscreenContext context_;  // first: the GL objects below are made and freed in it
  const sim::Terrain& terrain_ref_;
  std::unique_ptr<Sun> sun_;
  Mesh terrain_;  // a heightfield over the extent (a plane is drawn by draw_plane)
  Mesh apron_;  // a ring around the extent out to the horizon
  Mesh zones_;  // soil zones over a planar terrain
  std::vector<ZoneRange> zone_ranges_;
  // Where the tractor's shadow can fall this frame (world x, y; empty without shadows): only what
  // lies there is drawn with the shadow lookup, which costs llvmpipe as much as the rest of a pixel.
  Eigen::AlignedBox2d shadow_area_;
  std::vector<float> grid_lines_;  // x y z pairs of GL_LINES
  std::vector<float> sky_positions_, sky_colours_;  // GL_TRIANGLES of the dome, a unit sphere about the eye
  float ground_clear_[3] = {0, 0, 0};  // behind the ground: the default soil, should a seam let it through
  vehicle::PerWheel<std::vector<RutPoint>> ruts_;
  std::unique_ptr<RutTerrain> rut_terrain_;  // with a soil state
  std::vector<PlacedPart> placed_;  // the tractor's solid parts in this frame, for both passes
  struct PartCache;  // meshes of the tractor's parts by size, built on first use
  std::unique_ptr<PartCache> parts_;
  Frame unfiltered_;         // render()'s frame before the edge filter
  std::vector<std::uint8_t> luma_;  // the edge filter's scratch
  std::vector<char> hud_buffer_ = std::vector<char>(1 << 16);  // stb_easy_font's quads, 64 KiB: ~250 chars a line
};

}  // namespace offroad::render
