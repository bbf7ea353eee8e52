// A scenario: what to run, as plain data in SI units, filled by scenarios/scenario_file.h from a
// `kind: scenario` YAML file (keys in docs/scenarios.md) and compiled by scenarios/spec/compiled_scenario.h for the run loop (scenarios/run/run_loop.h).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "render/camera.h"
#include "render/gl_context.h"
#include "scenarios/spec/timeline.h"
#include "scenarios/io/yaml_reader.h"
#include "vehicle/drawbar.h"
#include "vehicle/implement.h"

namespace offroad::scenarios {

struct ZoneSpec {
  std::string name;
  std::string soil;                       // soil name or file
  std::vector<Eigen::Vector2d> polygon;   // world (x, y), >= 3 vertices (a rectangle gives 4)
  Origin soil_origin, polygon_origin;
};

struct TerrainSpec {
  enum class Shape { flat, plane, heightfield, tilt_table } shape = Shape::flat;
  double slope_rad = 0.0;            // plane: slope; in [0, 60 deg]
  // plane and tilt_table: direction of rise from +x towards +y (default +y: a sideslope for a
  // tractor heading +x, its left side uphill)
  double uphill_azimuth_rad = 1.5707963267948966;
  // tilt_table: a flat hard platform, level for the hold, then tilting at the rate up to the
  // largest angle, where it stays (scenarios/run/tilt_table.h; docs/models.md 13.3)
  double tilt_rate_radps = 0.008726646259971648;  // 0.5 deg/s
  double tilt_hold_s = 2.0;
  double tilt_max_rad = 0.8726646259971648;       // 50 deg
  std::string heightfield_file;      // heightfield: .png or .csv
  double heightfield_spacing_m = 1.0;
  double heightfield_z_min_m = 0.0, heightfield_z_max_m = 1.0;  // png: black and white
  std::string soil = "sandy-loam-table-4.1";  // everywhere outside the zones
  std::vector<ZoneSpec> zones;
  // Soil that remembers (sim/soil_state.h): ruts and pre-compaction kept per cell where wheels
  // have been; hard surfaces keep none. Off: every wheel on fresh soil at every instant.
  bool memory = true;
  double cell_size_m = 0.05;  // the memory's cell side; a 0.2 m tyre covers 4
  Origin soil_origin, file_origin, memory_origin;
};

struct InitialState {
  double x_m = 0.0, y_m = 0.0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
};

// Open-loop inputs; an empty timeline leaves the quantity to a driver or its default.
struct InputTimelines {
  Timeline steer_rad, throttle, gear, brake_left, brake_right, service_brake, parking_brake, diff_lock, drawbar_pull_N;
  Timeline front_drive;  // > 0.5 engages the front axle drive (a tractor with front_drive_available)
  Timeline trailer_brake;  // 0..1 of the trailer's brake capacity (a scenario with a trailer)
  Timeline lift_m, front_lift_m;  // the linkages' lift above the working position (implements); absent: 0
};

// Mounted implements (vehicle/implement.h), by file name or path; empty: none.
struct ImplementsSpec {
  std::string rear;   // on the three-point hitch
  std::string front;  // on the front linkage
  Origin rear_origin, front_origin;
  vehicle::DraftControl draft_control;  // of the rear implement; on when set_draft > 0
};

struct SpeedDriverSpec {
  bool enabled = false;
  Timeline target_mps;            // the speed to hold
  double proportional_per_mps = 0.4;
  double integral_per_m = 0.15;
};

struct PathDriverSpec {
  bool enabled = false;
  bool stanley = false;                    // law: pure pursuit (default) or Stanley
  double stanley_gain = 1.5;               // 1/s
  std::vector<Eigen::Vector2d> waypoints;  // world (x, y); from the course when empty and a course is given
  double preview_m = 6.0;
};

struct Cone {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

struct CourseSpec {
  enum class Kind { none, iso3888_1, cones, circle } kind = Kind::none;
  double start_x_m = 10.0;        // iso3888_1: entry of section 1, on y = start_y
  double start_y_m = 0.0;
  double vehicle_width_m = 2.1;   // b of the ISO lane widths
  double offset_m = 3.5;          // lateral offset of section 2's lane
  double radius_m = 20.0;         // circle: radius (> 0 turns left, < 0 right), entered at start heading +x
  int laps = 3;                   // circle: laps of centreline
  std::vector<Cone> cones;        // kind cones: given; iso3888_1: generated
  std::vector<Eigen::Vector2d> centreline;  // generated for iso3888_1; the path driver's default
};

struct StopSpec {
  bool stall = false;
  double stall_speed_mps = 0.1;      // forward speed below this ...
  double stall_slip = 0.9;           // ... while the driven wheels' mean slip is above this ...
  double stall_hold_s = 1.0;         // ... for this long
  bool stop_on_stall = true;
  double rollover_roll_rad = 0.6108652381980153;  // 35 deg of roll, or the uphill wheels unloaded
  // The roll rule records its rollover event and the run goes on, to the first ground contact of
  // the tractor's hull (stop reason "ground contact"); off: the roll rule ends the run.
  bool rollover_to_ground_contact = false;
  bool off_course = false;
  double off_course_m = 5.0;         // distance from the course centreline
  bool stop_on_cone_hit = false;
};

struct VideoSpec {
  int fps = 30;
  int width = 1280, height = 720;
  render::CameraMode camera = render::CameraMode::chase;
  bool force_arrows = false;
  render::Antialiasing antialiasing = render::Antialiasing::edge_filter;
  int samples = 4;  // with multisample
};

struct Scenario {
  std::string name;
  std::string description;
  std::string tractor = "default-2wd";
  Origin tractor_origin;
  std::vector<Override> tractor_overrides;  // from the file's `tractor_set` and --set tractor.*
  std::string trailer;                      // trailer file name or path; empty: no trailer
  Origin trailer_origin;
  std::vector<Override> trailer_overrides;  // from the file's `trailer_set` and --set trailer.*
  TerrainSpec terrain;
  InitialState initial;
  double duration_s = 10.0;
  double time_step_s = 1e-3;
  double output_rate_hz = 100.0;
  InputTimelines inputs;
  SpeedDriverSpec speed_driver;
  PathDriverSpec path_driver;
  vehicle::DrawbarSpec drawbar;   // its kind; the pull may follow inputs.drawbar_pull_N
  ImplementsSpec implements;
  CourseSpec course;
  StopSpec stop;
  VideoSpec video;
};

}  // namespace offroad::scenarios
