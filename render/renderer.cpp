#include "render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <deque>
#include <numbers>
#include <stdexcept>

#include "render/edge_filter.h"
#include "render/ground.h"
#include "render/rut_terrain.h"
#include "render/sun.h"
#include "stb_easy_font.h"

namespace offroad::render {

namespace {

constexpr double kPi = std::numbers::pi;

// The sky: a pale horizon turning to a blue zenith, by the sine of the elevation (its square root:
// most of the change in the first tens of degrees, as a clear sky looks).
constexpr Rgb kHorizon{0.74f, 0.84f, 0.95f};
constexpr Rgb kZenith{0.28f, 0.48f, 0.85f};
// The ring of the dome below the horizon reaches this far down, under whatever the ground leaves.
constexpr double kSkyBelowHorizon_deg = 10.0;

// Grass beyond the detailed extent.
constexpr Rgb kApron{0.47f, 0.52f, 0.33f};
// The apron starts this far inside the extent's edge (the extent's ground hides the overlap), so
// that no seam opens between them, and lies this much lower so that the extent wins there.
constexpr double kApronOverlap_m = 1.0;
constexpr double kApronDrop_m = 0.02;

// Mesh building in a local frame.
void add_vertex(std::vector<float>& p, std::vector<float>& n, std::vector<float>& c, const Eigen::Vector3d& at,
                const Eigen::Vector3d& normal, Rgb colour) {
  p.insert(p.end(), {float(at.x()), float(at.y()), float(at.z())});
  n.insert(n.end(), {float(normal.x()), float(normal.y()), float(normal.z())});
  c.insert(c.end(), {colour.r, colour.g, colour.b});
}

// Ear clipping of a simple polygon (either winding): index triples into `poly`.
std::vector<std::array<unsigned, 3>> triangulate(const std::vector<Eigen::Vector2d>& poly) {
  std::vector<std::array<unsigned, 3>> out;
  std::vector<unsigned> left(poly.size());
  for (unsigned i = 0; i < poly.size(); ++i) left[i] = i;
  double area = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  const double orientation = area >= 0.0 ? 1.0 : -1.0;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  while (left.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < left.size(); ++k) {
      const unsigned ia = left[(k + left.size() - 1) % left.size()], ib = left[k], ic = left[(k + 1) % left.size()];
      if (orientation * cross(poly[ia], poly[ib], poly[ic]) <= 0.0) continue;  // reflex corner
      bool empty = true;
      for (unsigned j : left) {
        if (j == ia || j == ib || j == ic) continue;
        if (orientation * cross(poly[ia], poly[ib], poly[j]) >= 0.0 && orientation * cross(poly[ib], poly[ic], poly[j]) >= 0.0 &&
            orientation * cross(poly[ic], poly[ia], poly[j]) >= 0.0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({ia, ib, ic});
      left.erase(left.begin() + static_cast<long>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;  // degenerate polygon: what is left is not drawn
  }
  if (left.size() == 3) out.push_back({left[0], left[1], left[2]});
  return out;
}

}  // namespace

// Meshes of the tractor's parts, built once.
namespace {

struct PartMesh {
  std::vector<float> positions, normals, colours;
  std::vector<unsigned> indices;
  Eigen::AlignedBox3d bounds;  // of the positions, in the part's frame (seal())

  void seal() {
    bounds.setEmpty();
    for (std::size_t i = 0; i < positions.size(); i += 3)
      bounds.extend(Eigen::Vector3d(positions[i], positions[i + 1], positions[i + 2]));
  }

  unsigned next() const { return static_cast<unsigned>(positions.size() / 3); }
  void quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
            Rgb colour) {
    const Eigen::Vector3d normal = (b - a).cross(d - a).normalized();
    const unsigned i = next();
    for (const auto* v : {&a, &b, &c, &d}) add_vertex(positions, normals, colours, *v, normal, colour);
    indices.insert(indices.end(), {i, i + 1, i + 2, i, i + 2, i + 3});
  }
  // An axis-aligned box between corners lo and hi.
  void box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Rgb colour) {
    const double x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
    using V = Eigen::Vector3d;
    quad(V(x0, y0, z1), V(x1, y0, z1), V(x1, y1, z1), V(x0, y1, z1), colour);  // top
    quad(V(x0, y1, z0), V(x1, y1, z0), V(x1, y0, z0), V(x0, y0, z0), colour);  // bottom
    quad(V(x1, y0, z0), V(x1, y1, z0), V(x1, y1, z1), V(x1, y0, z1), colour);  // front
    quad(V(x0, y1, z0), V(x0, y0, z0), V(x0, y0, z1), V(x0, y1, z1), colour);  // back
    quad(V(x0, y0, z0), V(x1, y0, z0), V(x1, y0, z1), V(x0, y0, z1), colour);  // right (-y)
    quad(V(x1, y1, z0), V(x0, y1, z0), V(x0, y1, z1), V(x1, y1, z1), colour);  // left (+y)
  }
  void draw() const {
    if (indices.empty()) return;
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    glColorPointer(3, GL_FLOAT, 0, colours.data());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, indices.data());
  }
};

// A tyre of radius r and width w about the local y axis (the axle), with tread lugs so that its
// rotation shows, and a coloured rim on both faces.
PartMesh make_wheel(double r, double w) {
  PartMesh m;
  constexpr int kSegments = 32;
  constexpr int kLugs = 18;
  const Rgb rubber{0.10f, 0.10f, 0.11f}, rim{0.85f, 0.70f, 0.10f};
  const double hw = 0.5 * w, lug_h = 0.04 * r, rim_r = 0.62 * r;
  for (int i = 0; i < kSegments; ++i) {
    const double a0 = 2 * kPi * i / kSegments, a1 = 2 * kPi * (i + 1) / kSegments;
    const Eigen::Vector3d p0(r * std::sin(a0), 0, -r * std::cos(a0)), p1(r * std::sin(a1), 0, -r * std::cos(a1));
    const Eigen::Vector3d y(0, hw, 0);
    m.quad(p0 - y, p1 - y, p1 + y, p0 + y, rubber);  // tread surface
    // sidewalls as fans from the rim radius
    const Eigen::Vector3d q0 = p0 * (rim_r / r), q1 = p1 * (rim_r / r);
    m.quad(p1 + y, p0 + y, q0 + y, q1 + y, rubber);
    m.quad(p0 - y, p1 - y, q1 - y, q0 - y, rubber);
    m.quad(q1 + y * 1.01, q0 + y * 1.01, Eigen::Vector3d(0, hw * 1.01, 0), Eigen::Vector3d(0, hw * 1.01, 0), rim);
    m.quad(q0 - y * 1.01, q1 - y * 1.01, Eigen::Vector3d(0, -hw * 1.01, 0), Eigen::Vector3d(0, -hw * 1.01, 0), rim);
  }
  // Lugs: short bars across the tread, alternating halves (a chevron pattern seen from the side).
  for (int i = 0; i < kLugs; ++i) {
    const double a = 2 * kPi * i / kLugs;
    const double half = (i % 2 == 0) ? 1.0 : -1.0;
    const double a_span = 0.05;
    const double y0 = half > 0 ? 0.0 : -hw, y1 = half > 0 ? hw : 0.0;
    const auto at = [&](double ang, double rad, double y) {
      return Eigen::Vector3d(rad * std::sin(ang), y, -rad * std::cos(ang));
    };
    const double ra = r, rb = r + lug_h;
    m.quad(at(a, rb, y0), at(a + a_span, rb, y0), at(a + a_span, rb, y1), at(a, rb, y1), {0.18f, 0.18f, 0.19f});
    m.quad(at(a, ra, y0), at(a, rb, y0), at(a, rb, y1), at(a, ra, y1), {0.18f, 0.18f, 0.19f});
    m.quad(at(a + a_span, rb, y0), at(a + a_span, ra, y0), at(a + a_span, ra, y1), at(a + a_span, rb, y1),
           {0.18f, 0.18f, 0.19f});
  }
  return m;
}

// The same tyre as the sun sees it, for the shadow: a plain prism (the lugs' shadow is too fine to
// show), a tenth of the triangles.
PartMesh make_wheel_caster(double r, double w) {
  PartMesh m;
  constexpr int kSegments = 16;
  const Rgb rubber{0.10f, 0.10f, 0.11f};
  const Eigen::Vector3d y(0, 0.5 * w, 0);
  for (int i = 0; i < kSegments; ++i) {
    const double a0 = 2 * kPi * i / kSegments, a1 = 2 * kPi * (i + 1) / kSegments;
    const Eigen::Vector3d p0(r * std::sin(a0), 0, -r * std::cos(a0)), p1(r * std::sin(a1), 0, -r * std::cos(a1));
    m.quad(p0 - y, p1 - y, p1 + y, p0 + y, rubber);
    m.quad(p1 + y, p0 + y, y, y, rubber);
    m.quad(p0 - y, p1 - y, -y, -y, rubber);
  }
  return m;
}

// The body in the chassis frame (origin mid rear axle, x forward): rear housing, hood and grille
// over the engine, fuel tank, a two-post safety frame with a roof, and the seat.
PartMesh make_body(double wheelbase, double width) {
  PartMesh m;
  const Rgb paint{0.78f, 0.12f, 0.10f}, dark{0.20f, 0.20f, 0.22f}, frame{0.15f, 0.15f, 0.15f}, seat{0.05f, 0.05f, 0.05f};
  const double hw = 0.5 * width;
  using V = Eigen::Vector3d;
  m.box(V(-0.35, -0.45 * width, -0.25), V(0.45, 0.45 * width, 0.35), dark);                   // transmission housing
  m.box(V(0.35, -0.32 * width, 0.05), V(wheelbase + 0.55, 0.32 * width, 0.75), paint);         // hood
  m.box(V(wheelbase + 0.50, -0.30 * width, 0.0), V(wheelbase + 0.62, 0.30 * width, 0.70), dark);  // grille
  m.box(V(0.40, -0.26 * width, -0.20), V(wheelbase + 0.35, 0.26 * width, 0.10), dark);          // engine block
  m.box(V(-0.15, -0.18, 0.35), V(0.30, 0.18, 0.45), seat);                                      // seat
  m.box(V(-0.20, -0.18, 0.45), V(-0.10, 0.18, 0.85), seat);                                     // backrest
  // safety frame: two posts beside the seat and a roof
  m.box(V(-0.35, hw - 0.08, 0.30), V(-0.27, hw, 1.85), frame);
  m.box(V(-0.35, -hw, 0.30), V(-0.27, -hw + 0.08, 1.85), frame);
  m.box(V(-0.60, -hw - 0.05, 1.85), V(0.55, hw + 0.05, 1.93), paint);
  // exhaust stack
  m.box(V(wheelbase - 0.10, 0.12 * width, 0.75), V(wheelbase - 0.03, 0.12 * width + 0.07, 1.45), frame);
  return m;
}

PartMesh make_cone() {
  PartMesh m;
  constexpr int kSegments = 16;
  const double r = 0.15, h = 0.7;
  const Rgb orange{1.0f, 0.45f, 0.05f};
  for (int i = 0; i < kSegments; ++i) {
    const double a0 = 2 * kPi * i / kSegments, a1 = 2 * kPi * (i + 1) / kSegments;
    const Eigen::Vector3d b0(r * std::cos(a0), r * std::sin(a0), 0), b1(r * std::cos(a1), r * std::sin(a1), 0);
    const Eigen::Vector3d top(0, 0, h);
    m.quad(b0, b1, top, top, orange);
  }
  m.box(Eigen::Vector3d(-0.2, -0.2, 0.0), Eigen::Vector3d(0.2, 0.2, 0.03), orange);
  return m;
}

// A drawbar (the tractor's, a trailer's) as a thick dark line between two points.
void draw_bar(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  glLineWidth(4.0f);
  glColor3f(0.1f, 0.1f, 0.1f);
  glBegin(GL_LINES);
  glVertex3d(from.x(), from.y(), from.z());
  glVertex3d(to.x(), to.y(), to.z());
  glEnd();
}

void multiply(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix4d m = pose.matrix();
  glMultMatrixd(m.data());  // column-major, as GL wants
}

Eigen::Isometry3d wheel_pose(const WheelView& w) {
  // Wheel frame: x forward, y along the axle (left), z up; spun about y by the rotation angle.
  Eigen::Matrix3d r;
  const Eigen::Vector3d y = w.axle_left_world.normalized();
  Eigen::Vector3d x = (w.forward_world - w.forward_world.dot(y) * y);
  if (x.norm() < 1e-9) x = y.unitOrthogonal();
  x.normalize();
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r * Eigen::AngleAxisd(w.spin_angle_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = w.centre_world;
  return pose;
}

}  // namespace

struct Renderer::PartCache {
  PartMesh cone = make_cone();
  struct Sized {
    double a, b;  // the sizes the mesh was built for
    PartMesh mesh;
    double c = 0.0;  // a third size (the implements' boxes)
  };
  std::deque<Sized> wheels, wheel_casters, bodies, beams, implement_boxes;  // a deque: a frame's placed parts point into it
  std::deque<Sized> trailer_boxes;  // by length and width (one trailer a run: its heights stay)
  PartMesh implement;

  // The mesh for sizes (a, b), built by `make` the first time.
  template <class Make>
  const PartMesh& get(std::deque<Sized>& list, double a, double b, Make make, double c = 0.0) {
    for (const Sized& s : list)
      if (s.a == a && s.b == b && s.c == c) return s.mesh;
    list.push_back({a, b, make(), c});
    list.back().mesh.seal();
    return list.back().mesh;
  }
};

// A solid part of the tractor where it stands in this frame, and the mesh it casts its shadow with.
struct Renderer::PlacedPart {
  const PartMesh* mesh;
  const PartMesh* caster;
  Eigen::Isometry3d pose;
};

Renderer::Renderer(const sim::Terrain& terrain, RenderSettings settings)
    : settings_(settings),
      context_(settings.size, settings.antialiasing, settings.samples),
      terrain_ref_(terrain),
      parts_(std::make_unique<PartCache>()) {
  if (settings_.shadows && (settings_.shadow_map_side < 64 || settings_.shadow_map_side > 4096))
    throw std::runtime_error("render: the shadow map's side must be in [64, 4096] pixels");
  sun_ = std::make_unique<Sun>(settings_.shadows, settings_.shadow_map_side);
  build_terrain(terrain);
  build_sky();
  if (!terrain_.indices.empty()) upload(terrain_);
  upload(apron_);
  if (!zones_.indices.empty()) upload(zones_);
  parts_->implement.box(Eigen::Vector3d(-1.8, -1.1, -0.6), Eigen::Vector3d(-0.3, 1.1, 0.1), {0.15f, 0.35f, 0.65f});
  parts_->implement.seal();
  check_gl("building the scene");
}

Renderer::~Renderer() {
  // The tiles and the sun free their objects in this context. Binding an existing context to its
  // own buffer does not fail in practice; should it, the context's destruction frees them anyway.
  try {
    context_.make_current();
  } catch (const std::runtime_error&) {
  }
  rut_terrain_.reset();
  sun_.reset();
}

long Renderer::tiles_uploaded() const { return rut_terrain_ ? rut_terrain_->tiles_uploaded() : 0; }
long Renderer::rut_triangles() const { return rut_terrain_ ? rut_terrain_->triangles_drawn() : 0; }

void Renderer::build_terrain(const sim::Terrain& terrain) {
  const TerrainExtent& e = settings_.extent;
  const int nx = std::max(2, static_cast<int>(std::ceil((e.x_max_m - e.x_min_m) / e.spacing_m)) + 1);
  const int ny = std::max(2, static_cast<int>(std::ceil((e.y_max_m - e.y_min_m) / e.spacing_m)) + 1);
  const bool planar = terrain.shape() != sim::Terrain::Shape::heightfield;
  if (planar) {
    // A plane is exact in a few rectangles (draw_plane); the soil zones are drawn over it as
    // polygons of their own, so their edges are sharp and the mesh stays tiny (llvmpipe's cost is
    // per vertex).
    for (const sim::SoilZone& z : terrain.zones().zones()) {
      const Rgb zc = soil_colour(terrain.soils()[z.soil], z.soil);
      const unsigned first = static_cast<unsigned>(zones_.positions.size() / 3);
      ZoneRange range{zones_.indices.size(), 0, {}};
      for (const Eigen::Vector2d& v : z.polygon) {
        const sim::GroundPoint g = terrain.query(v.x(), v.y());
        add_vertex(zones_.positions, zones_.normals, zones_.colours, Eigen::Vector3d(v.x(), v.y(), g.height_m),
                   g.normal_world, zc);
        range.box.extend(v);
      }
      for (const auto& [a, b, c3] : triangulate(z.polygon)) zones_.indices.insert(zones_.indices.end(), {first + a, first + b, first + c3});
      range.count = zones_.indices.size() - range.first;
      zone_ranges_.push_back(range);
    }
  } else {
    // A heightfield: a grid over the extent, coloured by the soil at each node.
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const double x = e.x_min_m + (e.x_max_m - e.x_min_m) * i / (nx - 1), y = e.y_min_m + (e.y_max_m - e.y_min_m) * j / (ny - 1);
        const sim::GroundPoint g = terrain.query(x, y);
        add_vertex(terrain_.positions, terrain_.normals, terrain_.colours, Eigen::Vector3d(x, y, g.height_m), g.normal_world,
                   soil_colour(terrain.soils()[g.soil], g.soil));
      }
    }
    for (int j = 0; j + 1 < ny; ++j) {
      for (int i = 0; i + 1 < nx; ++i) {
        const unsigned a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
        terrain_.indices.insert(terrain_.indices.end(), {a, b, d, a, d, c});
      }
    }
  }
  // The apron: the same surface out to 3 km, coarse, as a ring around the extent. llvmpipe shades
  // hidden ground as dearly as visible ground, so the two overlap only along a narrow strip at the
  // extent's edge, where the apron lies a little lower and the extent wins.
  const double cx = 0.5 * (e.x_min_m + e.x_max_m), cy = 0.5 * (e.y_min_m + e.y_max_m);
  const int nodes = planar ? 2 : 61;  // a plane needs no more than its corners
  const double ax0 = cx - 3000.0, ay0 = cy - 3000.0, span = 6000.0 / (nodes - 1);
  for (int j = 0; j < nodes; ++j) {
    for (int i = 0; i < nodes; ++i) {
      const sim::GroundPoint g = terrain.query(ax0 + i * span, ay0 + j * span);
      add_vertex(apron_.positions, apron_.normals, apron_.colours,
                 Eigen::Vector3d(ax0 + i * span, ay0 + j * span, g.height_m - kApronDrop_m), g.normal_world, kApron);
    }
  }
  const double ix0 = e.x_min_m + kApronOverlap_m, ix1 = e.x_max_m - kApronOverlap_m;
  const double iy0 = e.y_min_m + kApronOverlap_m, iy1 = e.y_max_m - kApronOverlap_m;
  for (int j = 0; j + 1 < nodes; ++j) {
    for (int i = 0; i + 1 < nodes; ++i) {
      const unsigned a = j * nodes + i, b = a + 1, c = a + nodes, d = c + 1;
      const double x0 = ax0 + i * span, x1 = x0 + span, y0 = ay0 + j * span, y1 = y0 + span;
      if (x1 <= ix0 || x0 >= ix1 || y1 <= iy0 || y0 >= iy1) {
        apron_.indices.insert(apron_.indices.end(), {a, b, d, a, d, c});
        continue;
      }
      // A cell over the extent keeps what lies outside it: up to four rectangles on the cell's
      // bilinear surface, so that their edges stay on the neighbouring cells' edges.
      auto height = [&](double x, double y) {
        const double tx = (x - x0) / span, ty = (y - y0) / span;
        return (1 - ty) * ((1 - tx) * apron_.positions[3 * a + 2] + tx * apron_.positions[3 * b + 2]) +
               ty * ((1 - tx) * apron_.positions[3 * c + 2] + tx * apron_.positions[3 * d + 2]);
      };
      auto piece = [&](double px0, double px1, double py0, double py1) {
        if (px1 <= px0 || py1 <= py0) return;
        const unsigned first = static_cast<unsigned>(apron_.positions.size() / 3);
        for (const auto& [x, y] : {std::pair{px0, py0}, std::pair{px1, py0}, std::pair{px1, py1}, std::pair{px0, py1}})
          add_vertex(apron_.positions, apron_.normals, apron_.colours, Eigen::Vector3d(x, y, height(x, y)),
                     terrain.query(x, y).normal_world, kApron);
        apron_.indices.insert(apron_.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
      };
      const double lo = std::max(y0, iy0), hi = std::min(y1, iy1);
      piece(x0, x1, y0, std::min(y1, iy0));
      piece(x0, x1, std::max(y0, iy1), y1);
      piece(x0, std::min(x1, ix0), lo, hi);
      piece(std::max(x0, ix1), x1, lo, hi);
    }
  }
  // On a plane a grid line is straight: its two ends are enough.
  const double along = planar ? std::max(e.x_max_m - e.x_min_m, e.y_max_m - e.y_min_m) : e.spacing_m;
  append_ground_grid(
      grid_lines_, e.x_min_m, e.x_max_m, e.y_min_m, e.y_max_m, along,
      [&](double x, double y) { return terrain.query(x, y).height_m; }, [](double, double) { return true; });
  const int base = terrain.zones().default_soil();
  const Rgb ground = soil_colour(terrain.soils()[base], base);
  ground_clear_[0] = ground.r;
  ground_clear_[1] = ground.g;
  ground_clear_[2] = ground.b;
}

void Renderer::build_sky() {
  // Rings of the dome by elevation, closer together near the horizon where the colour changes.
  static constexpr double kRings_deg[] = {-kSkyBelowHorizon_deg, 0.0, 3.0, 8.0, 15.0, 25.0, 40.0, 60.0, 90.0};
  constexpr int kAzimuths = 16;
  auto colour = [](double elevation) {
    const float t = static_cast<float>(std::sqrt(std::max(0.0, std::sin(elevation))));
    return Rgb{kHorizon.r + (kZenith.r - kHorizon.r) * t, kHorizon.g + (kZenith.g - kHorizon.g) * t,
               kHorizon.b + (kZenith.b - kHorizon.b) * t};
  };
  auto vertex = [&](double elevation, int azimuth) {
    const double a = 2 * kPi * azimuth / kAzimuths;
    sky_positions_.insert(sky_positions_.end(), {float(std::cos(elevation) * std::cos(a)),
                                                 float(std::cos(elevation) * std::sin(a)), float(std::sin(elevation))});
    const Rgb c = colour(elevation);
    sky_colours_.insert(sky_colours_.end(), {c.r, c.g, c.b});
  };
  for (std::size_t r = 0; r + 1 < std::size(kRings_deg); ++r) {
    const double e0 = kRings_deg[r] * kPi / 180.0, e1 = kRings_deg[r + 1] * kPi / 180.0;
    for (int k = 0; k < kAzimuths; ++k) {
      vertex(e0, k), vertex(e0, k + 1), vertex(e1, k + 1);
      if (r + 2 < std::size(kRings_deg)) vertex(e0, k), vertex(e1, k + 1), vertex(e1, k);  // the top ring is a fan
    }
  }
}

void Renderer::upload(Mesh& mesh) {
  // The terrain does not change: its arrays live in GL buffers, so no frame re-sends them.
  const std::size_t n = mesh.positions.size() * sizeof(float);
  glGenBuffers(1, &mesh.vertex_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertex_buffer);
  glBufferData(GL_ARRAY_BUFFER, 3 * n, nullptr, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, n, mesh.positions.data());
  glBufferSubData(GL_ARRAY_BUFFER, n, n, mesh.normals.data());
  glBufferSubData(GL_ARRAY_BUFFER, 2 * n, n, mesh.colours.data());
  glGenBuffers(1, &mesh.index_buffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.index_buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(unsigned), mesh.indices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  mesh.index_count = mesh.indices.size();
  mesh.vertex_bytes = n;
}

void Renderer::draw_mesh(const Mesh& mesh) const {
  draw_indexed_blocks(mesh.vertex_buffer, mesh.index_buffer, mesh.vertex_bytes, mesh.index_count);
}

void Renderer::extend_ruts(const TractorView& t) {
  // A new rut point when the wheel has moved 10 cm since the last one: dense enough for a smooth
  // strip, sparse enough that a long run stays small.
  constexpr double kStep = 0.10;
  for (vehicle::Wheel wheel : vehicle::all_wheels) {
    const WheelView& w = t.wheels[wheel];
    // No rut where the wheel leaves none: off the ground, or on a surface it does not sink into
    // (2 mm: below that a rut would not show at any camera distance).
    constexpr double kVisibleSinkage = 0.002;
    if (!w.in_contact || w.sinkage_m < kVisibleSinkage) {
      if (!ruts_[wheel].empty() && ruts_[wheel].back().shade >= 0.0) ruts_[wheel].push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), -1.0f});  // a break in the strip
      continue;
    }
    const Eigen::Vector3d side = 0.5 * w.width_m * w.axle_left_world.normalized();
    const Eigen::Vector3d at = w.contact_world + Eigen::Vector3d(0, 0, 0.005);
    auto& rut = ruts_[wheel];
    if (!rut.empty() && rut.back().shade >= 0.0 && (0.5 * (rut.back().left + rut.back().right) - at).norm() < kStep) continue;
    // Shade: a 10 cm rut is as dark as it gets.
    const float shade = static_cast<float>(std::clamp(0.25 + w.sinkage_m / 0.10, 0.25, 1.0));
    rut.push_back({at + side, at - side, shade});
  }
}

void Renderer::draw_ruts() const {
  for (const auto& rut : ruts_) {
    if (rut.size() < 2) continue;
    glBegin(GL_TRIANGLE_STRIP);
    glNormal3f(0, 0, 1);
    for (const RutPoint& p : rut) {
      if (p.shade < 0.0f) {  // the wheel left the soil here: end this strip, start the next
        glEnd();
        glBegin(GL_TRIANGLE_STRIP);
        continue;
      }
      const float k = 1.0f - 0.6f * p.shade;
      glColor3f(0.35f * k, 0.26f * k, 0.17f * k);
      glVertex3d(p.left.x(), p.left.y(), p.left.z());
      glVertex3d(p.right.x(), p.right.y(), p.right.z());
    }
    glEnd();
  }
}

void Renderer::place_tractor(const TractorView& t) {
  placed_.clear();
  const PartMesh* body =
      &parts_->get(parts_->bodies, t.wheelbase_m, t.body_width_m, [&] { return make_body(t.wheelbase_m, t.body_width_m); });
  placed_.push_back({body, body, t.chassis_world});
  // Front axle beam, turned about its pivot by the axle's oscillation.
  const WheelView& fl = t.wheels[vehicle::Wheel::front_left];
  const WheelView& fr = t.wheels[vehicle::Wheel::front_right];
  const double half_track = 0.5 * (fl.centre_world - fr.centre_world).norm();
  const Eigen::Isometry3d beam_pose = t.chassis_world *
                                      Eigen::Translation3d(t.wheelbase_m, 0.0, t.front_pivot_height_m) *
                                      Eigen::AngleAxisd(t.front_axle_roll_rad, Eigen::Vector3d::UnitX());
  const PartMesh* beam = &parts_->get(parts_->beams, half_track, 0.0, [&] {
    PartMesh m;
    m.box(Eigen::Vector3d(-0.08, -half_track + 0.1, -0.08), Eigen::Vector3d(0.08, half_track - 0.1, 0.05),
          {0.2f, 0.2f, 0.22f});
    return m;
  });
  placed_.push_back({beam, beam, beam_pose});
  for (const WheelView& w : t.wheels) place_wheel(w);
  for (int k = 0; k < t.implement_count; ++k) {
    const ImplementView& iv = t.implements[static_cast<std::size_t>(k)];
    const Eigen::Vector3d half = 0.5 * iv.size;
    const PartMesh* box = &parts_->get(
        parts_->implement_boxes, iv.size.x(), iv.size.y(),
        [&] {
          PartMesh m;
          m.box(-half, half, {0.72f, 0.16f, 0.12f});
          return m;
        },
        iv.size.z());
    placed_.push_back({box, box, iv.pose});
  }
  if (t.has_drawbar) {
    Eigen::Isometry3d implement = t.chassis_world;
    implement.translation() = t.hitch_world;
    placed_.push_back({&parts_->implement, &parts_->implement, implement});
  }
}

void Renderer::place_wheel(const WheelView& w) {
  const PartMesh* wheel =
      &parts_->get(parts_->wheels, w.radius_m, w.width_m, [&] { return make_wheel(w.radius_m, w.width_m); });
  const PartMesh* caster = &parts_->get(parts_->wheel_casters, w.radius_m, w.width_m,
                                        [&] { return make_wheel_caster(w.radius_m, w.width_m); });
  placed_.push_back({wheel, caster, wheel_pose(w)});
}

void Renderer::place_trailer(const TrailerView& t) {
  if (!t.present) return;
  const double length = t.box_front_m - t.box_rear_m;
  // The box's mesh in its own frame (its rear, its middle, its bottom), placed at the trailer's.
  const PartMesh* box = &parts_->get(parts_->trailer_boxes, length, t.box_width_m, [&] {
    PartMesh m;
    m.box(Eigen::Vector3d(0.0, -0.5 * t.box_width_m, 0.0), Eigen::Vector3d(length, 0.5 * t.box_width_m, t.box_top_m - t.box_bottom_m),
          {0.55f, 0.2f, 0.12f});
    return m;
  });
  placed_.push_back({box, box, t.body_world * Eigen::Translation3d(t.box_rear_m, 0.0, t.box_bottom_m)});
  for (const WheelView& w : t.wheels) place_wheel(w);
}

void Renderer::draw_trailer_drawbar(const TrailerView& t) const {
  if (!t.present) return;
  draw_bar(t.body_world * Eigen::Vector3d(t.box_front_m, 0.0, t.box_bottom_m), t.eye_world);
}

void Renderer::draw_tractor(bool casters) const {
  for (const PlacedPart& p : placed_) {
    glPushMatrix();
    multiply(p.pose);
    (casters ? p.caster : p.mesh)->draw();
    glPopMatrix();
  }
}

void Renderer::draw_drawbar(const TractorView& t) const {
  // From the rear of the chassis to the hitch (the implement block is a placed part).
  if (!t.has_drawbar) return;
  draw_bar(t.chassis_world * Eigen::Vector3d(-0.35, 0, -0.1), t.hitch_world);
}

void Renderer::shadow_pass(const TractorView& t) {
  // The casters' sphere: around the corners of every placed part's box.
  Eigen::AlignedBox3d box;
  for (const PlacedPart& p : placed_) {
    for (int k = 0; k < 8; ++k)
      box.extend(p.pose * p.mesh->bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
  }
  if (t.has_drawbar) box.extend(t.hitch_world);
  const double radius = std::max(0.5 * box.diagonal().norm(), 0.1);
  sun_->begin_shadow_pass(box.center(), radius);
  draw_tractor(true);
  sun_->end_shadow_pass();
  // Where the shadow falls: the box's corners carried along the sun's rays down to the tangent
  // plane of the ground under the tractor, with the box's own footprint, and a margin for ground
  // that bends away from that plane.
  const Eigen::Vector3d sun = sunlight().towards_sun;
  const sim::GroundPoint g = terrain_ref_.query(box.center().x(), box.center().y());
  const Eigen::Vector3d ground(box.center().x(), box.center().y(), g.height_m);
  const double along = sun.dot(g.normal_world);
  shadow_area_.setEmpty();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    shadow_area_.extend(p.head<2>());
    // A sun within a few degrees of the slope casts far: the shadow is then looked up everywhere.
    const double t = along > 0.05 ? std::max(0.0, (p - ground).dot(g.normal_world) / along) : 1e4;
    shadow_area_.extend((p - t * sun).head<2>());
  }
  const double margin = terrain_ref_.shape() == sim::Terrain::Shape::heightfield ? 2.0 : 0.5;
  shadow_area_.min().array() -= margin;
  shadow_area_.max().array() += margin;
}

void Renderer::draw_plane(const Eigen::AlignedBox2d& area, bool inside) const {
  const TerrainExtent& e = settings_.extent;
  const Eigen::AlignedBox2d extent(Eigen::Vector2d(e.x_min_m, e.y_min_m), Eigen::Vector2d(e.x_max_m, e.y_max_m));
  const Eigen::AlignedBox2d in = area.intersection(extent);
  const Eigen::Vector3d n = terrain_ref_.query(e.x_min_m, e.y_min_m).normal_world;
  glNormal3d(n.x(), n.y(), n.z());
  glColor3f(ground_clear_[0], ground_clear_[1], ground_clear_[2]);
  glBegin(GL_QUADS);
  auto rect = [&](double x0, double x1, double y0, double y1) {
    if (x1 <= x0 || y1 <= y0) return;
    for (const auto& [x, y] : {std::pair{x0, y0}, std::pair{x1, y0}, std::pair{x1, y1}, std::pair{x0, y1}})
      glVertex3d(x, y, terrain_ref_.query(x, y).height_m);
  };
  if (in.isEmpty()) {
    if (!inside) rect(e.x_min_m, e.x_max_m, e.y_min_m, e.y_max_m);
  } else if (inside) {
    rect(in.min().x(), in.max().x(), in.min().y(), in.max().y());
  } else {
    rect(e.x_min_m, e.x_max_m, e.y_min_m, in.min().y());
    rect(e.x_min_m, e.x_max_m, in.max().y(), e.y_max_m);
    rect(e.x_min_m, in.min().x(), in.min().y(), in.max().y());
    rect(in.max().x(), e.x_max_m, in.min().y(), in.max().y());
  }
  glEnd();
}

void Renderer::draw_zones(const Eigen::AlignedBox2d& area, bool inside) const {
  if (zone_ranges_.empty()) return;
  // Zones lie in the plane of the ground: pulled towards the camera in depth so that they win.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -2.0f);
  glBindBuffer(GL_ARRAY_BUFFER, zones_.vertex_buffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, zones_.index_buffer);
  point_arrays_at_blocks(zones_.vertex_bytes);
  for (const ZoneRange& z : zone_ranges_) {
    if (area.intersects(z.box) != inside) continue;
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(z.count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(z.first * sizeof(unsigned)));
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::draw_sky(const Camera& camera) const {
  // Drawn first, under everything and without depth; a dome of 1 km about the eye.
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glPushMatrix();
  glTranslated(camera.eye_world.x(), camera.eye_world.y(), camera.eye_world.z());
  if (camera.up_world != Eigen::Vector3d::UnitZ()) {
    // The dome's zenith turned onto the camera's up.
    const Eigen::AngleAxisd turn(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), camera.up_world));
    glRotated(turn.angle() * 180.0 / kPi, turn.axis().x(), turn.axis().y(), turn.axis().z());
  }
  glScaled(1000.0, 1000.0, 1000.0);
  // Every enabled array must cover the draw (a stale normal pointer is read past its end).
  glDisableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, sky_positions_.data());
  glColorPointer(3, GL_FLOAT, 0, sky_colours_.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(sky_positions_.size() / 3));
  glEnableClientState(GL_NORMAL_ARRAY);
  glPopMatrix();
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
}

void Renderer::draw_cones(const std::vector<ConeView>& cones) const {
  for (const ConeView& c : cones) {
    glPushMatrix();
    glTranslated(c.base_world.x(), c.base_world.y(), c.base_world.z());
    if (c.hit) glRotated(80.0, 1, 0, 0);  // a hit cone lies on its side
    parts_->cone.draw();
    glPopMatrix();
  }
}

void Renderer::draw_course(const std::vector<Eigen::Vector3d>& course) const {
  if (course.size() < 2) return;
  glLineWidth(2.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINE_STRIP);
  for (const Eigen::Vector3d& p : course) glVertex3d(p.x(), p.y(), p.z() + 0.02);
  glEnd();
}

void Renderer::draw_force_arrows(const TractorView& t) const {
  // 1 m of arrow per 5 kN: a 5.2 kN wheel load stands about a metre tall.
  constexpr double kMetresPerNewton = 1.0 / 5000.0;
  glLineWidth(3.0f);
  glBegin(GL_LINES);
  for (const WheelView& w : t.wheels) {
    if (!w.in_contact) continue;
    const Eigen::Vector3d x = w.forward_world.normalized(), y = w.axle_left_world.normalized(), z = x.cross(y);
    const Eigen::Vector3d parts[3] = {x * w.force_world.dot(x), y * w.force_world.dot(y), z * w.force_world.dot(z)};
    const Rgb colours[3] = {{0.9f, 0.1f, 0.1f}, {0.1f, 0.8f, 0.1f}, {0.2f, 0.3f, 1.0f}};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d tip = w.contact_world + parts[k] * kMetresPerNewton;
      glColor3f(colours[k].r, colours[k].g, colours[k].b);
      glVertex3d(w.contact_world.x(), w.contact_world.y(), w.contact_world.z() + 0.03);
      glVertex3d(tip.x(), tip.y(), tip.z() + 0.03);
    }
  }
  glEnd();
}

void Renderer::paint_hud(const std::vector<std::string>& lines, Frame& out) {
  // On the CPU, into the finished frame: stb_easy_font's glyphs are axis-aligned rectangles, a few
  // thousand a HUD, which llvmpipe would set up as triangles at a cost of milliseconds.
  out.unfiltered = {};
  if (lines.empty()) return;
  // stb_easy_font draws 7 px high glyphs on a 12 px line; scaled to stay legible on large frames.
  const double scale = std::max(1.0, out.height / 360.0);
  // The pixels whose centres a rectangle [a, b) of font units covers, as a rasteriser takes them.
  auto first = [&](double v, int limit) { return std::clamp(static_cast<int>(std::ceil(v * scale - 0.5)), 0, limit); };
  auto fill = [&](double x0, double y0, double x1, double y1, auto paint) {
    const int px1 = first(x1, out.width), py1 = first(y1, out.height);
    for (int y = first(y0, out.height); y < py1; ++y)
      for (int x = first(x0, out.width); x < px1; ++x) paint(out.pixel(x, y));
  };
  int widest = 0;
  for (const std::string& l : lines) widest = std::max(widest, stb_easy_font_width(const_cast<char*>(l.c_str())));
  // A black box at 55 % opacity under the text.
  const double box_x1 = 12.0 + widest, box_y1 = 10.0 + 12.0 * lines.size();
  fill(4.0, 4.0, box_x1, box_y1, [](std::uint8_t* p) {
    for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>((p[c] * 115 + 127) / 255);
  });
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int quads = stb_easy_font_print(8.0f, 8.0f + 12.0f * i, const_cast<char*>(lines[i].c_str()), nullptr,
                                          hud_buffer_.data(), static_cast<int>(hud_buffer_.size()));
    // A vertex is x, y, z as floats and a colour, 16 bytes; a quad's corners 0 and 2 are opposite.
    for (int q = 0; q < quads; ++q) {
      float v0[2], v2[2];
      std::memcpy(v0, hud_buffer_.data() + (4 * q + 0) * 16, sizeof v0);
      std::memcpy(v2, hud_buffer_.data() + (4 * q + 2) * 16, sizeof v2);
      fill(v0[0], v0[1], v2[0], v2[1], [](std::uint8_t* p) { p[0] = p[1] = p[2] = 255; });
    }
  }
  out.unfiltered = {first(4.0, out.width), first(4.0, out.height), first(box_x1, out.width), first(box_y1, out.height)};
}

void Renderer::render(const SceneView& scene, const Camera& camera, Frame& out) {
  if (!edge_filter()) {
    render_unfiltered(scene, camera, out);
    return;
  }
  render_unfiltered(scene, camera, unfiltered_);
  smooth_edges(unfiltered_, luma_, out);
}

void Renderer::draw_ground(const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection, const Camera& camera) {
  const bool planar = terrain_ref_.shape() != sim::Terrain::Shape::heightfield;
  TileView tiles;
  if (rut_terrain_) {
    // Frustum planes from the rows of projection x view (Gribb and Hartmann).
    const Eigen::Matrix4d clip = projection * view;
    const Eigen::Vector4d r0 = clip.row(0), r1 = clip.row(1), r2 = clip.row(2), r3 = clip.row(3);
    tiles.planes = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2};
    tiles.eye_world = camera.eye_world;
    tiles.pixel_angle_rad = 2.0 * std::tan(0.5 * camera.vertical_fov_deg * kPi / 180.0) / context_.size().height;
  }
  auto unlit_lines = [&](const std::vector<float>& lines) {
    glVertexPointer(3, GL_FLOAT, 0, lines.data());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size() / 3));
  };
  auto grid_colour = [] {
    glColor3f(0.25f, 0.22f, 0.18f);
    glLineWidth(1.0f);
  };
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  // The apron lies beyond where the tractor's shadow can fall; of the rest, what lies outside
  // shadow_area_ is drawn without the lookup, then what lies inside with it.
  sun_->begin_lit(view, false);
  draw_mesh(apron_);
  const bool rut_base = rut_terrain_ && rut_terrain_->replaces_base();
  for (bool inside : {false, true}) {
    sun_->begin_lit(view, inside);
    if (planar) {
      draw_plane(shadow_area_, inside);
      draw_zones(shadow_area_, inside);
    } else if (inside) {  // a heightfield is one mesh: looked up throughout
      if (rut_base) rut_terrain_->draw_base();
      else draw_mesh(terrain_);
    }
  }
  sun_->end_lit();
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  grid_colour();
  if (rut_base) rut_terrain_->draw_base_grid();
  else unlit_lines(grid_lines_);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  if (rut_terrain_) {
    if (planar) rut_terrain_->punch(tiles);
    for (bool inside : {false, true}) {
      sun_->begin_lit(view, inside);
      rut_terrain_->draw(tiles, shadow_area_, inside);
    }
    sun_->end_lit();
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    grid_colour();
    rut_terrain_->draw_grid();
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
  } else {
    sun_->begin_lit(view, true);
    draw_ruts();
    sun_->end_lit();
  }
}

void Renderer::render_unfiltered(const SceneView& scene, const Camera& camera, Frame& out) {
  context_.make_current();
  if (scene.soil_state == nullptr) {
    rut_terrain_.reset();
    extend_ruts(scene.tractor);
  } else {
    if (!rut_terrain_ || &rut_terrain_->state() != scene.soil_state)
      rut_terrain_ = std::make_unique<RutTerrain>(terrain_ref_, settings_.extent, *scene.soil_state);
    rut_terrain_->update();
  }
  const FrameSize s = context_.size();
  glDisable(GL_LIGHTING);  // lit geometry goes through the sun's program
  glDisable(GL_CULL_FACE);  // the meshes are not all closed and consistently wound
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  place_tractor(scene.tractor);
  place_trailer(scene.trailer);
  shadow_area_.setEmpty();
  if (sun_->shadows()) shadow_pass(scene.tractor);

  context_.begin_frame();
  // Behind the sky and the ground there is nothing; should a seam between ground meshes let a
  // pixel through, it shows soil.
  glClearColor(ground_clear_[0], ground_clear_[1], ground_clear_[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // Projection: perspective with a near plane at 0.2 m and the far one beyond the apron.
  const double near_m = 0.2, far_m = 6000.0;
  const double top = near_m * std::tan(0.5 * camera.vertical_fov_deg * kPi / 180.0);
  const double right = top * s.width / s.height;
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();  // glFrustum's matrix
  projection(0, 0) = near_m / right;
  projection(1, 1) = near_m / top;
  projection(2, 2) = -(far_m + near_m) / (far_m - near_m);
  projection(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  projection(3, 2) = -1.0;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());

  // View: look from the eye at the target with the camera's up (world z but on a tilt table) up.
  const Eigen::Vector3d f = (camera.target_world - camera.eye_world).normalized();
  Eigen::Vector3d up = camera.up_world;
  if (std::abs(f.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();  // looking straight down
  const Eigen::Vector3d side = f.cross(up).normalized();
  const Eigen::Vector3d u = side.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = side.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -side.dot(camera.eye_world);
  view(1, 3) = -u.dot(camera.eye_world);
  view(2, 3) = f.dot(camera.eye_world);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());

  draw_sky(camera);
  draw_ground(view, projection, camera);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  draw_course(scene.course_world);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  sun_->begin_lit(view, true);
  draw_cones(scene.cones);
  draw_tractor(false);
  sun_->end_lit();
  draw_drawbar(scene.tractor);
  draw_trailer_drawbar(scene.trailer);
  if (scene.force_arrows) draw_force_arrows(scene.tractor);
  check_gl("drawing the scene");
  context_.read_frame(out);
  paint_hud(scene.hud_lines, out);
}

}  // namespace offroad::render
