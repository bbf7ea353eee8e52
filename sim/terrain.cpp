#include "sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO_OVERRIDE
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace offroad::sim {

namespace {
void check_field(const Heightfield& f, const std::string& what) {
  if (f.columns < 2 || f.rows < 2) throw std::runtime_error(what + ": a heightfield needs at least 2 x 2 points");
  if (!(f.spacing_m > 0.0)) throw std::runtime_error(what + ": grid spacing must be > 0 m");
  if (f.heights_m.size() != static_cast<std::size_t>(f.rows) * f.columns)
    throw std::runtime_error(what + ": rows have different lengths");
  for (double h : f.heights_m)
    if (!std::isfinite(h)) throw std::runtime_error(what + ": a height is not a finite number");
}
bool is_png_path(const std::string& path) { return path.size() > 4 && path.substr(path.size() - 4) == ".png"; }
}  // namespace

void check_heightfield_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error("no such file '" + path + "'");
  if (is_png_path(path)) {
    int w = 0, h = 0, channels = 0;
    if (stbi_info(path.c_str(), &w, &h, &channels) == 0)
      throw std::runtime_error(std::string("cannot read PNG: ") + stbi_failure_reason());
    if (w > kMaxHeightfieldSide || h > kMaxHeightfieldSide)
      throw std::runtime_error("a PNG of " + std::to_string(w) + " x " + std::to_string(h) + " pixels: at most " +
                               std::to_string(kMaxHeightfieldSide) + " x " + std::to_string(kMaxHeightfieldSide));
    return;
  }
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec || bytes > kMaxHeightfieldCsvBytes)
    throw std::runtime_error("a CSV file of more than " + std::to_string(kMaxHeightfieldCsvBytes >> 20) + " MiB");
}

Heightfield heightfield_from_png(const std::string& path, double spacing_m, double z_min_m, double z_max_m,
                                 Eigen::Vector2d origin_m) {
  try {
    check_heightfield_file(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  int w = 0, h = 0, channels = 0;
  Heightfield f;
  f.spacing_m = spacing_m;
  f.origin_m = origin_m;
  if (stbi_is_16_bit(path.c_str())) {
    stbi_us* data = stbi_load_16(path.c_str(), &w, &h, &channels, 1);
    if (data == nullptr) throw std::runtime_error(path + ": cannot read PNG: " + stbi_failure_reason());
    f.heights_m.resize(static_cast<std::size_t>(w) * h);
    for (std::size_t i = 0; i < f.heights_m.size(); ++i) f.heights_m[i] = z_min_m + (z_max_m - z_min_m) * data[i] / 65535.0;
    stbi_image_free(data);
  } else {
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 1);
    if (data == nullptr) throw std::runtime_error(path + ": cannot read PNG: " + stbi_failure_reason());
    f.heights_m.resize(static_cast<std::size_t>(w) * h);
    for (std::size_t i = 0; i < f.heights_m.size(); ++i) f.heights_m[i] = z_min_m + (z_max_m - z_min_m) * data[i] / 255.0;
    stbi_image_free(data);
  }
  f.columns = w;
  f.rows = h;
  check_field(f, path);
  return f;
}

Heightfield heightfield_from_csv(const std::string& path, double spacing_m, Eigen::Vector2d origin_m) {
  try {
    check_heightfield_file(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  Heightfield f;
  f.spacing_m = spacing_m;
  f.origin_m = origin_m;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::stringstream cells(line);
    std::string cell;
    int count = 0;
    while (std::getline(cells, cell, ',')) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || cell.find_first_not_of(" \t\r", used) != std::string::npos)
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": error: '" + cell + "' is not a height in metres");
      if (count >= kMaxHeightfieldSide || f.rows >= kMaxHeightfieldSide)
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": error: more than " +
                                 std::to_string(kMaxHeightfieldSide) + " heights in a row or rows in the grid");
      f.heights_m.push_back(v);
      ++count;
    }
    if (f.rows == 0) f.columns = count;
    else if (count != f.columns)
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": error: row has " + std::to_string(count) +
                               " values, the first row has " + std::to_string(f.columns));
    ++f.rows;
  }
  check_field(f, path);
  return f;
}

Terrain::Terrain(Shape shape, std::vector<tyre::Soil> soils) : shape_(shape), soils_(std::move(soils)) {
  if (soils_.empty()) throw std::invalid_argument("Terrain: at least one soil is needed");
}

Terrain Terrain::flat(std::vector<tyre::Soil> soils, double height_m) {
  Terrain t(Shape::flat, std::move(soils));
  t.flat_height_m_ = height_m;
  return t;
}

Terrain Terrain::plane(std::vector<tyre::Soil> soils, double slope_rad, double uphill_azimuth_rad) {
  if (!(slope_rad >= 0.0 && slope_rad < 1.5707963267948966)) throw std::invalid_argument("Terrain: slope must be in [0, 90) deg");
  Terrain t(Shape::plane, std::move(soils));
  const double g = std::tan(slope_rad);
  t.plane_dzdx_ = g * std::cos(uphill_azimuth_rad);
  t.plane_dzdy_ = g * std::sin(uphill_azimuth_rad);
  return t;
}

Terrain Terrain::heightfield(std::vector<tyre::Soil> soils, Heightfield field) {
  check_field(field, "heightfield");
  Terrain t(Shape::heightfield, std::move(soils));
  t.field_ = std::move(field);
  return t;
}

double Terrain::height_and_gradient(double x, double y, double& dzdx, double& dzdy) const {
  switch (shape_) {
    case Shape::flat:
      dzdx = dzdy = 0.0;
      return flat_height_m_;
    case Shape::plane:
      dzdx = plane_dzdx_;
      dzdy = plane_dzdy_;
      return plane_dzdx_ * x + plane_dzdy_ * y;
    case Shape::heightfield: break;
  }
  const Heightfield& f = field_;
  // A point whose position has gone non-finite has no height: NaN, for the caller's numerical
  // checks to report (and no float-to-int conversion of a NaN below, which is undefined).
  if (!std::isfinite(x) || !std::isfinite(y)) {
    dzdx = dzdy = std::numeric_limits<double>::quiet_NaN();
    return std::numeric_limits<double>::quiet_NaN();
  }
  // Grid coordinates: u along columns (x), v along rows counted from the southern edge (y).
  const double u = std::clamp((x - f.origin_m.x()) / f.spacing_m, 0.0, f.columns - 1.0);
  const double v = std::clamp((y - f.origin_m.y()) / f.spacing_m, 0.0, f.rows - 1.0);
  const int i = std::min(static_cast<int>(u), f.columns - 2);
  const int j = std::min(static_cast<int>(v), f.rows - 2);
  const double a = u - i, b = v - j;
  const int row0 = f.rows - 1 - j;  // southern row of the cell
  const int row1 = row0 - 1;        // northern row
  const double h00 = f.at(i, row0), h10 = f.at(i + 1, row0), h01 = f.at(i, row1), h11 = f.at(i + 1, row1);
  // Outside the grid the height is constant, so the slope there is zero in that direction.
  const bool inside_x = (x - f.origin_m.x()) / f.spacing_m > 0.0 && (x - f.origin_m.x()) / f.spacing_m < f.columns - 1.0;
  const bool inside_y = (y - f.origin_m.y()) / f.spacing_m > 0.0 && (y - f.origin_m.y()) / f.spacing_m < f.rows - 1.0;
  dzdx = inside_x ? ((h10 - h00) * (1 - b) + (h11 - h01) * b) / f.spacing_m : 0.0;
  dzdy = inside_y ? ((h01 - h00) * (1 - a) + (h11 - h10) * a) / f.spacing_m : 0.0;
  return h00 * (1 - a) * (1 - b) + h10 * a * (1 - b) + h01 * (1 - a) * b + h11 * a * b;
}

GroundPoint Terrain::query(double x, double y) const {
  GroundPoint p;
  double gx = 0.0, gy = 0.0;
  p.height_m = height_and_gradient(x, y, gx, gy);
  p.normal_world = Eigen::Vector3d(-gx, -gy, 1.0).normalized();  // normal of z = h(x, y)
  p.soil = zones_.soil_at(x, y);
  return p;
}

}  // namespace offroad::sim
