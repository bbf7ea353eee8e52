// Draws a SceneView with OpenGL into an off-screen frame: lit terrain coloured by soil zone with a
// ground grid, the tractor (body, bonnet, safety frame, oscillating front axle, lugged wheels turned
// by the steer angle and spun by their rotation), ruts behind the wheels, cones and the course,
// the drawbar and a towed implement block, optional force arrows, and a text HUD.
#pragma once

#include <memory>
#include <vector>

#include "render/camera.h"
#include "render/gl_context.h"
#include "render/scene.h"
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
};

class Renderer {
 public:
  // Builds the terrain mesh once. Throws std::runtime_error when the GL context cannot be made.
  Renderer(const sim::Terrain& terrain, RenderSettings settings);
  ~Renderer();

  // Draws `scene` as seen by `camera` into `out`, edge filter included when chosen. The ruts of
  // the wheels in contact are extended from this scene on (the renderer's own memory of the run,
  // not simulation state).
  void render(const SceneView& scene, const Camera& camera, Frame& out);
  // The same without the edge filter, for a caller that applies it elsewhere (the video sink does
  // on its own thread, while the next frame is drawn).
  void render_unfiltered(const SceneView& scene, const Camera& camera, Frame& out);
  bool edge_filter() const { return settings_.antialiasing == Antialiasing::edge_filter; }

  FrameSize size() const { return context_.size(); }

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

  void build_terrain(const sim::Terrain& terrain);
  static void upload(Mesh& mesh);
  void draw_mesh(const Mesh& mesh) const;
  void draw_tractor(const TractorView& t);
  void draw_wheel(const WheelView& w);
  void draw_ruts() const;
  void draw_cones(const std::vector<ConeView>& cones) const;
  void draw_course(const std::vector<Eigen::Vector3d>& course) const;
  void draw_force_arrows(const TractorView& t) const;
  void draw_hud(const std::vector<std::string>& lines);
  void extend_ruts(const TractorView& t);

  RenderSettings settings_;
  OffscreenContext context_;
  Mesh terrain_;
  Mesh apron_;
  Mesh zones_;  // soil zones over a planar terrain
  std::vector<float> grid_lines_;  // x y z pairs of GL_LINES
  vehicle::PerWheel<std::vector<RutPoint>> ruts_;
  struct PartCache;  // meshes of the tractor's parts by size, built on first use
  std::unique_ptr<PartCache> parts_;
  Frame unfiltered_;         // render()'s frame before the edge filter
  std::vector<float> luma_;  // the edge filter's scratch
  std::vector<char> hud_buffer_ = std::vector<char>(1 << 16);  // stb_easy_font's quads, 64 KiB: ~250 chars a line
};

}  // namespace offroad::render
