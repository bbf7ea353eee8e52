#include "render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "render/edge_filter.h"
#include "stb_easy_font.h"

namespace offroad::render {

namespace {

constexpr double kPi = std::numbers::pi;

struct Rgb {
  float r, g, b;
};

// Soil colours by index (the terrain's soil list): soft soils in earth tones, hard surfaces grey.
Rgb soil_colour(const tyre::Soil& soil, int index) {
  if (soil.is_hard) return {0.55f, 0.55f, 0.56f};
  static constexpr Rgb kEarth[] = {{0.55f, 0.42f, 0.27f}, {0.43f, 0.50f, 0.26f}, {0.62f, 0.53f, 0.36f},
                                   {0.40f, 0.31f, 0.22f}, {0.68f, 0.64f, 0.50f}, {0.50f, 0.36f, 0.30f}};
  return kEarth[index % 6];
}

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
  };
  std::vector<Sized> wheels, bodies, beams;
  PartMesh implement;

  // The mesh for sizes (a, b), built by `make` the first time.
  template <class Make>
  const PartMesh& get(std::vector<Sized>& list, double a, double b, Make make) {
    for (const Sized& s : list)
      if (s.a == a && s.b == b) return s.mesh;
    list.push_back({a, b, make()});
    return list.back().mesh;
  }
};

Renderer::Renderer(const sim::Terrain& terrain, RenderSettings settings)
    : settings_(settings), context_(settings.size, settings.antialiasing, settings.samples), parts_(std::make_unique<PartCache>()) {
  build_terrain(terrain);
  upload(terrain_);
  upload(apron_);
  if (!zones_.indices.empty()) upload(zones_);
  parts_->implement.box(Eigen::Vector3d(-1.8, -1.1, -0.6), Eigen::Vector3d(-0.3, 1.1, 0.1), {0.15f, 0.35f, 0.65f});
}

Renderer::~Renderer() = default;

void Renderer::build_terrain(const sim::Terrain& terrain) {
  const TerrainExtent& e = settings_.extent;
  const int nx = std::max(2, static_cast<int>(std::ceil((e.x_max_m - e.x_min_m) / e.spacing_m)) + 1);
  const int ny = std::max(2, static_cast<int>(std::ceil((e.y_max_m - e.y_min_m) / e.spacing_m)) + 1);
  auto fill = [&](Mesh& mesh, double x0, double x1, double y0, double y1, int cols, int rows, double drop, bool zones) {
    for (int j = 0; j < rows; ++j) {
      for (int i = 0; i < cols; ++i) {
        const double x = x0 + (x1 - x0) * i / (cols - 1), y = y0 + (y1 - y0) * j / (rows - 1);
        const sim::GroundPoint g = terrain.query(x, y);
        Rgb c = zones ? soil_colour(terrain.soils()[g.soil], g.soil) : Rgb{0.47f, 0.52f, 0.33f};
        add_vertex(mesh.positions, mesh.normals, mesh.colours, Eigen::Vector3d(x, y, g.height_m - drop), g.normal_world, c);
      }
    }
    for (int j = 0; j + 1 < rows; ++j) {
      for (int i = 0; i + 1 < cols; ++i) {
        const unsigned a = j * cols + i, b = a + 1, c = a + cols, d = c + 1;
        mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
      }
    }
  };
  const bool planar = terrain.shape() != sim::Terrain::Shape::heightfield;
  if (planar) {
    // A plane is exact in two triangles; the soil zones are drawn over it as polygons of their
    // own, so their edges are sharp and the mesh stays tiny (llvmpipe's cost is per vertex).
    fill(terrain_, e.x_min_m, e.x_max_m, e.y_min_m, e.y_max_m, 2, 2, 0.0, false);
    const int base = terrain.zones().default_soil();
    const Rgb c = soil_colour(terrain.soils()[base], base);
    for (std::size_t i = 0; i < terrain_.colours.size(); i += 3) {
      terrain_.colours[i] = c.r;
      terrain_.colours[i + 1] = c.g;
      terrain_.colours[i + 2] = c.b;
    }
    for (const sim::SoilZone& z : terrain.zones().zones()) {
      const Rgb zc = soil_colour(terrain.soils()[z.soil], z.soil);
      const unsigned first = static_cast<unsigned>(zones_.positions.size() / 3);
      for (const Eigen::Vector2d& v : z.polygon) {
        const sim::GroundPoint g = terrain.query(v.x(), v.y());
        add_vertex(zones_.positions, zones_.normals, zones_.colours, Eigen::Vector3d(v.x(), v.y(), g.height_m),
                   g.normal_world, zc);
      }
      for (const auto& [a, b, c3] : triangulate(z.polygon)) zones_.indices.insert(zones_.indices.end(), {first + a, first + b, first + c3});
    }
  } else {
    fill(terrain_, e.x_min_m, e.x_max_m, e.y_min_m, e.y_max_m, nx, ny, 0.0, true);
  }
  // The apron reaches 3 km out; 2 cm lower than the detailed mesh so that the latter wins where both lie.
  const double cx = 0.5 * (e.x_min_m + e.x_max_m), cy = 0.5 * (e.y_min_m + e.y_max_m);
  const int apron_nodes = planar ? 2 : 61;  // a plane needs no more than its corners
  fill(apron_, cx - 3000.0, cx + 3000.0, cy - 3000.0, cy + 3000.0, apron_nodes, apron_nodes, 0.02, false);
  // Ground grid every 5 m, 1 cm above the ground, so that motion and slope are visible. On a plane
  // a grid line is straight: its two ends are enough.
  constexpr double kGrid = 5.0;
  const double along = planar ? std::max(e.x_max_m - e.x_min_m, e.y_max_m - e.y_min_m) : e.spacing_m;
  for (double x = std::ceil(e.x_min_m / kGrid) * kGrid; x <= e.x_max_m; x += kGrid) {
    for (double y = e.y_min_m; y < e.y_max_m - 1e-9; y += along) {
      for (double yy : {y, std::min(y + along, e.y_max_m)}) {
        grid_lines_.insert(grid_lines_.end(), {float(x), float(yy), float(terrain.query(x, yy).height_m + 0.01)});
      }
    }
  }
  for (double y = std::ceil(e.y_min_m / kGrid) * kGrid; y <= e.y_max_m; y += kGrid) {
    for (double x = e.x_min_m; x < e.x_max_m - 1e-9; x += along) {
      for (double xx : {x, std::min(x + along, e.x_max_m)}) {
        grid_lines_.insert(grid_lines_.end(), {float(xx), float(y), float(terrain.query(xx, y).height_m + 0.01)});
      }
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
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertex_buffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.index_buffer);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glNormalPointer(GL_FLOAT, 0, reinterpret_cast<const void*>(mesh.vertex_bytes));
  glColorPointer(3, GL_FLOAT, 0, reinterpret_cast<const void*>(2 * mesh.vertex_bytes));
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.index_count), GL_UNSIGNED_INT, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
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

void Renderer::draw_wheel(const WheelView& w) {
  const PartMesh& mesh =
      parts_->get(parts_->wheels, w.radius_m, w.width_m, [&] { return make_wheel(w.radius_m, w.width_m); });
  glPushMatrix();
  multiply(wheel_pose(w));
  mesh.draw();
  glPopMatrix();
}

void Renderer::draw_tractor(const TractorView& t) {
  glPushMatrix();
  multiply(t.chassis_world);
  parts_->get(parts_->bodies, t.wheelbase_m, t.body_width_m, [&] { return make_body(t.wheelbase_m, t.body_width_m); })
      .draw();
  // Front axle beam, turned about its pivot by the axle's oscillation.
  const WheelView& fl = t.wheels[vehicle::Wheel::front_left];
  const WheelView& fr = t.wheels[vehicle::Wheel::front_right];
  const Eigen::Vector3d pivot(t.wheelbase_m, 0.0, t.front_pivot_height_m);
  glTranslated(pivot.x(), pivot.y(), pivot.z());
  glRotated(t.front_axle_roll_rad * 180.0 / kPi, 1, 0, 0);
  const double half_track = 0.5 * (fl.centre_world - fr.centre_world).norm();
  parts_->get(parts_->beams, half_track, 0.0, [&] {
    PartMesh beam;
    beam.box(Eigen::Vector3d(-0.08, -half_track + 0.1, -0.08), Eigen::Vector3d(0.08, half_track - 0.1, 0.05),
             {0.2f, 0.2f, 0.22f});
    return beam;
  }).draw();
  glPopMatrix();
  for (const WheelView& w : t.wheels) draw_wheel(w);
  if (t.has_drawbar) {
    // The drawbar from the rear of the chassis to the hitch, and an implement block behind it.
    const Eigen::Vector3d from = t.chassis_world * Eigen::Vector3d(-0.35, 0, -0.1);
    glDisable(GL_LIGHTING);
    glLineWidth(4.0f);
    glColor3f(0.1f, 0.1f, 0.1f);
    glBegin(GL_LINES);
    glVertex3d(from.x(), from.y(), from.z());
    glVertex3d(t.hitch_world.x(), t.hitch_world.y(), t.hitch_world.z());
    glEnd();
    glEnable(GL_LIGHTING);
    Eigen::Isometry3d implement = t.chassis_world;
    implement.translation() = t.hitch_world;
    glPushMatrix();
    multiply(implement);
    parts_->implement.draw();
    glPopMatrix();
  }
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
  glDisable(GL_LIGHTING);
  glLineWidth(2.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINE_STRIP);
  for (const Eigen::Vector3d& p : course) glVertex3d(p.x(), p.y(), p.z() + 0.02);
  glEnd();
  glEnable(GL_LIGHTING);
}

void Renderer::draw_force_arrows(const TractorView& t) const {
  // 1 m of arrow per 5 kN: a 5.2 kN wheel load stands about a metre tall.
  constexpr double kMetresPerNewton = 1.0 / 5000.0;
  glDisable(GL_LIGHTING);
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
  glEnable(GL_LIGHTING);
}

void Renderer::draw_hud(const std::vector<std::string>& lines) {
  if (lines.empty()) return;
  const FrameSize s = context_.size();
  // stb_easy_font draws 7 px high glyphs on a 12 px line; scaled to stay legible on large frames.
  const double scale = std::max(1.0, s.height / 360.0);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, s.width / scale, s.height / scale, 0, -1, 1);  // y down, as the font's coordinates
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  int widest = 0;
  for (const std::string& l : lines) widest = std::max(widest, stb_easy_font_width(const_cast<char*>(l.c_str())));
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.0f, 0.0f, 0.0f, 0.55f);
  glBegin(GL_QUADS);
  glVertex2d(4, 4);
  glVertex2d(12 + widest, 4);
  glVertex2d(12 + widest, 10 + 12.0 * lines.size());
  glVertex2d(4, 10 + 12.0 * lines.size());
  glEnd();
  glDisable(GL_BLEND);
  glColor3f(1.0f, 1.0f, 1.0f);
  glEnableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int quads = stb_easy_font_print(8.0f, 8.0f + 12.0f * i, const_cast<char*>(lines[i].c_str()), nullptr,
                                          hud_buffer_.data(), static_cast<int>(hud_buffer_.size()));
    glVertexPointer(2, GL_FLOAT, 16, hud_buffer_.data());
    glDrawArrays(GL_QUADS, 0, quads * 4);
  }
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
}

void Renderer::render(const SceneView& scene, const Camera& camera, Frame& out) {
  if (!edge_filter()) {
    render_unfiltered(scene, camera, out);
    return;
  }
  render_unfiltered(scene, camera, unfiltered_);
  smooth_edges(unfiltered_.rgb, unfiltered_.width, unfiltered_.height, luma_, out);
}

void Renderer::render_unfiltered(const SceneView& scene, const Camera& camera, Frame& out) {
  extend_ruts(scene.tractor);
  context_.begin_frame();
  const FrameSize s = context_.size();
  glClearColor(0.62f, 0.76f, 0.92f, 1.0f);  // sky
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // the meshes are not all closed and consistently wound
  glShadeModel(GL_SMOOTH);

  // Projection: perspective with a near plane at 0.2 m and the far one beyond the apron.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double near_m = 0.2, far_m = 6000.0;
  const double top = near_m * std::tan(0.5 * camera.vertical_fov_deg * kPi / 180.0);
  const double right = top * s.width / s.height;
  glFrustum(-right, right, -top, top, near_m, far_m);

  // View: look from the eye at the target with world z up.
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const Eigen::Vector3d f = (camera.target_world - camera.eye_world).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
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
  glMultMatrixd(view.data());

  // Light: a sun from the south-west, high, plus ambient.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat sun[] = {-0.4f, -0.5f, 0.77f, 0.0f};
  const GLfloat diffuse[] = {0.8f, 0.8f, 0.78f, 1.0f};
  const GLfloat ambient[] = {0.35f, 0.35f, 0.38f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, sun);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_NORMALIZE);

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  draw_mesh(apron_);
  draw_mesh(terrain_);
  if (!zones_.indices.empty()) {
    // Zones lie in the plane of the ground: pulled towards the camera in depth so that they win.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -2.0f);
    draw_mesh(zones_);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisable(GL_LIGHTING);
  glColor3f(0.25f, 0.22f, 0.18f);
  glLineWidth(1.0f);
  glVertexPointer(3, GL_FLOAT, 0, grid_lines_.data());
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(grid_lines_.size() / 3));
  glEnable(GL_LIGHTING);
  draw_ruts();
  draw_course(scene.course_world);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  draw_cones(scene.cones);
  draw_tractor(scene.tractor);
  if (scene.force_arrows) draw_force_arrows(scene.tractor);
  draw_hud(scene.hud_lines);
  check_gl("drawing the scene");
  context_.read_frame(out);
}

}  // namespace offroad::render
